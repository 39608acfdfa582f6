/**
 * The gallery's profiler, after the one in Box2D's samples app: the physics step's time by stage
 * (world.stepProfile, recorded while settings.profile is on: src/profile.js) as a live stacked
 * plot over the last WINDOW_S seconds of simulated time, a table of each stage's current, mean
 * and largest time over that window, and the world's counters (bodies, contacts and islands
 * awake and asleep: worldCounters).
 *
 * The panel's "profiler" checkbox turns it on (src/app/main.js): settings.profile is set on the
 * running world and on every world the scene reloads into, and this overlay is shown over the
 * canvas. Off, the world is stepped without a single clock read, and nothing here runs.
 *
 * One sample a frame that stepped (the last step of the frame: world.stepProfile holds one step);
 * the buffers are preallocated, a reset (the clock going back) or another world clears them.
 */
import uPlot from 'uplot'
import 'uplot/dist/uPlot.min.css'
import { PROFILE_STAGES, worldCounters } from '../profile.js'
import { valueAxis } from './plots.js'
import './profiler.css'

/** s of simulated time shown */
const WINDOW_S = 5
/** samples kept: a frame a sample, up to 4 frames a 60 Hz step apart */
const CAPACITY = 2048
/** ms of wall time between table refreshes */
const TABLE_MS = 250

/** @type {Readonly<Record<string, string>>} what each stage is called on screen */
export const STAGE_LABELS = Object.freeze({
  input: 'input & forces',
  detect: 'detect (collide)',
  prepare: 'prepare',
  integrate: 'integrate',
  warmStart: 'warm start',
  solve: 'solve',
  relax: 'relax',
  restitution: 'restitution',
  store: 'store impulses',
  sleep: 'sleep islands',
  postSolve: 'post-solve',
  events: 'events',
})

const COLORS = [
  '#90a4ae',
  '#4fc3f7',
  '#9575cd',
  '#81c784',
  '#fff176',
  '#ffb74d',
  '#e57373',
  '#f06292',
  '#4db6ac',
  '#aed581',
  '#a1887f',
  '#ba68c8',
]

/**
 * @typedef {object} Profiler
 * @property {(world: import('../world.js').PhysicsWorld | null, now: number) => void} frame  after the frame's steps
 * @property {(on: boolean) => void} show
 * @property {() => boolean} shown
 * @property {() => number} samples  samples in the plot (tests read it)
 * @property {() => void} dispose
 */

/**
 * @param {HTMLElement} parent where the overlay goes (the canvas's stage)
 * @returns {Profiler}
 */
export function createProfiler(parent) {
  const root = document.createElement('section')
  root.id = 'profiler'
  root.setAttribute('aria-label', 'profiler')
  root.hidden = true
  const title = document.createElement('h2')
  // a browser coarsens its clock (Chromium: 0.1 ms unless the page is cross-origin isolated):
  // a stage shorter than that reads 0 or one tick, and only the mean over the window tells
  title.textContent = `Profiler: step time by stage (clock ticks ${formatMs(clockTick())} ms)`
  const figure = document.createElement('figure')
  figure.className = 'plot'
  const stageTable = document.createElement('table')
  stageTable.className = 'prof-stages'
  const countTable = document.createElement('table')
  countTable.className = 'prof-counts'
  root.append(title, figure, stageTable, countTable)
  parent.appendChild(root)

  /** @type {import('../world.js').PhysicsWorld | null} */
  let world = null
  /** @type {uPlot | null} */
  let u = null
  /** the stages this world's pipeline has tasks in, in step order */
  /** @type {import('../profile.js').ProfileStage[]} */
  let stages = []
  const t = new Float64Array(CAPACITY)
  /** ms per stage (then the total), and the stacked sums in s that the plot draws */
  const ms = PROFILE_STAGES.map(() => new Float64Array(CAPACITY))
  const total = new Float64Array(CAPACITY)
  const stacked = PROFILE_STAGES.map(() => new Float64Array(CAPACITY))
  let n = 0
  let lastStep = -1
  let lastTable = Number.NEGATIVE_INFINITY
  /** @type {HTMLTableCellElement[][]} now, mean, max per stage row (the total last) */
  let cells = []
  /** @type {Record<string, HTMLTableCellElement[]>} */
  let counts = {}

  /** Build the plot and the tables for `w`'s stages. @param {import('../world.js').PhysicsWorld} w */
  function rebuild(w) {
    world = w
    n = 0
    lastStep = -1
    lastTable = Number.NEGATIVE_INFINITY
    const used = new Set(w.pipeline?.schedule.flatMap((seg) => seg.tasks.map((task) => task.stage)) ?? [])
    stages = PROFILE_STAGES.filter((s) => used.has(s))
    u?.destroy()
    u = null
    figure.textContent = ''
    figure.removeAttribute('data-axis')
    figure.removeAttribute('data-ticks')
    const width = Math.max(220, root.clientWidth - 16 || 320)
    /** @type {uPlot.Band[]} */
    const bands = []
    for (let k = 1; k < stages.length; k++)
      bands.push({ series: [k + 1, k], fill: `${colorOf(stages[k])}99` })
    u = new uPlot(
      {
        width,
        height: 130,
        pxAlign: false,
        cursor: { show: false },
        legend: { show: true, live: false },
        scales: { x: { time: false }, y: { range: (_u, _min, max) => [0, max > 0 ? max * 1.1 : 1e-3] } },
        axes: [
          { stroke: '#9aa3ad', grid: { stroke: '#2a3038' }, ticks: { stroke: '#2a3038' }, size: 24 },
          valueAxis(figure, 's'),
        ],
        bands,
        series: [
          { label: 't (s)' },
          ...stages.map((s, k) => ({
            label: STAGE_LABELS[s],
            stroke: colorOf(s),
            width: 1,
            fill: k === 0 ? `${colorOf(s)}99` : undefined,
          })),
        ],
      },
      [[], ...stages.map(() => [])],
      figure,
    )
    buildTables()
  }

  function buildTables() {
    stageTable.textContent = ''
    const head = stageTable.createTHead().insertRow()
    for (const h of ['ms', 'now', 'mean', 'max']) {
      const th = document.createElement('th')
      th.textContent = h
      head.appendChild(th)
    }
    const body = stageTable.createTBody()
    cells = []
    /** @type {(import('../profile.js').ProfileStage | 'step')[]} */
    const rows = [...stages, 'step']
    for (const s of rows) {
      const row = body.insertRow()
      row.dataset.stage = s
      const th = document.createElement('th')
      th.scope = 'row'
      th.textContent = s === 'step' ? 'whole step' : STAGE_LABELS[s]
      if (s !== 'step') th.style.setProperty('--swatch', colorOf(s))
      row.appendChild(th)
      cells.push([row.insertCell(), row.insertCell(), row.insertCell()])
    }
    countTable.textContent = ''
    const ch = countTable.createTHead().insertRow()
    for (const h of ['', 'awake', 'asleep']) {
      const th = document.createElement('th')
      th.textContent = h
      ch.appendChild(th)
    }
    const cb = countTable.createTBody()
    counts = {}
    for (const name of ['bodies', 'contacts', 'islands', 'static · kinematic · joints']) {
      const row = cb.insertRow()
      row.dataset.count = name.split(' ')[0]
      const th = document.createElement('th')
      th.scope = 'row'
      th.textContent = name
      row.appendChild(th)
      counts[row.dataset.count] = [row.insertCell(), row.insertCell()]
    }
  }

  /** Take the last step's profile as a sample. @param {import('../world.js').PhysicsWorld} w */
  function sample(w) {
    const sp = w.stepProfile
    if (n > 0 && w.time < t[n - 1]) n = 0 // a reset
    // keep WINDOW_S of samples (and never more than the buffers hold)
    let drop = 0
    while (drop < n && (n - drop >= CAPACITY || t[drop] < w.time - WINDOW_S)) drop++
    if (drop > 0) {
      t.copyWithin(0, drop, n)
      total.copyWithin(0, drop, n)
      for (let k = 0; k < stages.length; k++) {
        ms[k].copyWithin(0, drop, n)
        stacked[k].copyWithin(0, drop, n)
      }
      n -= drop
    }
    t[n] = w.time
    total[n] = sp.total
    let sum = 0
    for (let k = 0; k < stages.length; k++) {
      const v = sp.stages[stages[k]]
      ms[k][n] = v
      sum += v / 1000
      stacked[k][n] = sum
    }
    n++
    u?.setData(/** @type {any} */ ([t.subarray(0, n), ...stages.map((_, k) => stacked[k].subarray(0, n))]))
  }

  function fillTables() {
    if (!world) return
    for (let k = 0; k <= stages.length; k++) {
      const a = k < stages.length ? ms[k] : total
      let max = 0,
        mean = 0
      for (let i = 0; i < n; i++) {
        mean += a[i]
        if (a[i] > max) max = a[i]
      }
      mean = n > 0 ? mean / n : 0
      const [now, avg, top] = cells[k]
      now.textContent = n > 0 ? formatMs(a[n - 1]) : '—'
      avg.textContent = n > 0 ? formatMs(mean) : '—'
      top.textContent = n > 0 ? formatMs(max) : '—'
    }
    const c = worldCounters(world)
    const island = (/** @type {number | null} */ v) => (v === null ? '—' : String(v))
    counts.bodies[0].textContent = String(c.awakeBodies)
    counts.bodies[1].textContent = String(c.sleepingBodies)
    counts.contacts[0].textContent = String(c.awakeContacts)
    counts.contacts[1].textContent = String(c.sleepingContacts)
    counts.islands[0].textContent = island(c.awakeIslands)
    counts.islands[1].textContent = island(c.sleepingIslands)
    const other = counts.static
    other[0].colSpan = 2
    other[0].textContent = `${c.staticBodies} · ${c.kinematicBodies} · ${c.joints}`
    other[1].hidden = true
  }

  return {
    frame(w, now) {
      if (root.hidden || !w) return
      if (w !== world) rebuild(w)
      if (w.stepProfile.step !== lastStep && w.stepProfile.step > 0) {
        lastStep = w.stepProfile.step
        sample(w)
      }
      if (now - lastTable >= TABLE_MS) {
        lastTable = now
        fillTables()
      }
    },
    show(on) {
      root.hidden = !on
      if (!on) {
        // the next time it opens, start afresh on whatever world runs then
        world = null
        u?.destroy()
        u = null
      }
    },
    shown: () => !root.hidden,
    samples: () => n,
    dispose() {
      u?.destroy()
      u = null
      root.remove()
    },
  }
}

/** @param {import('../profile.js').ProfileStage} stage @returns {string} */
function colorOf(stage) {
  return COLORS[PROFILE_STAGES.indexOf(stage) % COLORS.length]
}

/**
 * Milliseconds for the table: three decimals below 10 ms (a stage of a small scene takes a few
 * µs), one above.
 * @param {number} v
 * @returns {string}
 */
export function formatMs(v) {
  if (!Number.isFinite(v)) return '—'
  return v < 10 ? v.toFixed(3) : v.toFixed(1)
}

/**
 * The smallest step performance.now() takes here, ms (the least of three).
 * @returns {number}
 */
function clockTick() {
  let best = Number.POSITIVE_INFINITY
  for (let k = 0; k < 3; k++) {
    const t0 = performance.now()
    let t1 = t0
    // at most 100,000 reads: a clock that never moves is reported as such (∞)
    for (let i = 0; i < 100000 && t1 === t0; i++) t1 = performance.now()
    if (t1 > t0 && t1 - t0 < best) best = t1 - t0
  }
  return best
}
