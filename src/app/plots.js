/**
 * Live plots of a scene's metrics against simulated time, drawn with uPlot (a small, well-kept
 * time-series chart library; a gallery dependency only: the library never imports this file).
 *
 * A scene lists its plots as `plots: [{ title, unit, series: [metric names] }]` (src/scene.js
 * PlotSpec); labels come from its metricsSpec. Samples are taken at most every SAMPLE_S of
 * simulated time and the last WINDOW_S seconds are kept in preallocated ring buffers, so a
 * long run costs the same as a short one. A reset (the clock going back) clears the plots.
 */
import uPlot from 'uplot'
import 'uplot/dist/uPlot.min.css'

/** s of simulated time between samples, and the window shown */
const SAMPLE_S = 1 / 20
const WINDOW_S = 20
const CAPACITY = Math.ceil(WINDOW_S / SAMPLE_S) + 2
const COLORS = ['#4fc3f7', '#ffb74d', '#81c784', '#e57373', '#ba68c8']

/**
 * @typedef {object} LivePlots
 * @property {(world: import('../world.js').PhysicsWorld, metrics: Record<string, any> | undefined) => void} sample
 * @property {boolean} active  the scene has plots
 * @property {() => number} drawn  samples shown in the first plot (tests read it)
 * @property {() => void} resize
 * @property {() => void} dispose
 */

/**
 * @param {HTMLElement} container
 * @param {import('../scene.js').Scene} scene
 * @returns {LivePlots}
 */
export function createPlots(container, scene) {
  container.textContent = ''
  const specs = scene.plots ?? []
  container.hidden = specs.length === 0
  // the sidebar heading above the plots goes with them
  const heading = container.previousElementSibling
  if (heading instanceof HTMLElement && heading.tagName === 'H2') heading.hidden = specs.length === 0
  const labels = scene.metricsSpec ?? {}
  /** @type {{ u: uPlot, series: readonly string[], t: Float64Array, y: Float64Array[], n: number }[]} */
  const charts = []
  const width = () => Math.max(160, container.clientWidth || 200)
  for (const spec of specs) {
    const box = document.createElement('figure')
    box.className = 'plot'
    container.appendChild(box)
    const u = new uPlot(
      {
        title: spec.unit ? `${spec.title} (${spec.unit})` : spec.title,
        width: width(),
        height: 120,
        pxAlign: false,
        cursor: { show: false },
        legend: { show: true, live: false },
        scales: { x: { time: false } },
        axes: [
          { stroke: '#9aa3ad', grid: { stroke: '#2a3038' }, ticks: { stroke: '#2a3038' }, size: 28 },
          { stroke: '#9aa3ad', grid: { stroke: '#2a3038' }, ticks: { stroke: '#2a3038' }, size: 52 },
        ],
        series: [
          { label: 't (s)' },
          ...spec.series.map((name, i) => ({
            label: labels[name]?.label ?? name,
            stroke: COLORS[i % COLORS.length],
            width: 1.5,
          })),
        ],
      },
      [[], ...spec.series.map(() => [])],
      box,
    )
    charts.push({
      u,
      series: spec.series,
      t: new Float64Array(CAPACITY),
      y: spec.series.map(() => new Float64Array(CAPACITY)),
      n: 0,
    })
  }
  let lastT = Number.NEGATIVE_INFINITY

  return {
    active: charts.length > 0,
    sample(world, metrics) {
      if (charts.length === 0 || !metrics) return
      const t = world.time
      if (t < lastT) {
        for (const c of charts) c.n = 0 // the scene was reset
        lastT = Number.NEGATIVE_INFINITY
      }
      if (t - lastT < SAMPLE_S) return
      lastT = t
      for (const c of charts) {
        // drop the oldest sample when the window is full (copyWithin: no allocation)
        if (c.n === CAPACITY) {
          c.t.copyWithin(0, 1)
          for (const y of c.y) y.copyWithin(0, 1)
          c.n--
        }
        c.t[c.n] = t
        for (let k = 0; k < c.series.length; k++) {
          const v = Number(metrics[c.series[k]])
          c.y[k][c.n] = Number.isFinite(v) ? v : Number.NaN
        }
        c.n++
        // uPlot takes typed-array views; a NaN is drawn as a gap
        c.u.setData(/** @type {any} */ ([c.t.subarray(0, c.n), ...c.y.map((y) => y.subarray(0, c.n))]))
      }
    },
    drawn: () => charts[0]?.n ?? 0,
    resize() {
      for (const c of charts) c.u.setSize({ width: width(), height: 120 })
    },
    dispose() {
      for (const c of charts) c.u.destroy()
      container.textContent = ''
    },
  }
}
