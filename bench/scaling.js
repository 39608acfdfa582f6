/**
 * Speed at scale: how the cost of a step grows with the world, and what a world asleep costs.
 *
 * Scaling series: the same deep disc pile (bench/lib/scenes.js discPile: 91 rows of discs dropped
 * onto a pile about 34 m deep, in a box count/100 m wide) at 1k, 2k, 4k, 8k and 16k discs, every
 * engine, 600 steps (the first 10 s: the fall, the landing and the settling). The box grows with
 * the count, so every disc does the same work at every size; an engine whose cost per body grows
 * along the series pays for the size itself (a broad phase that scales worse than n, a working set
 * that leaves the cache).
 *
 * Asleep: pyramid 20 and 60 and rain 1000 with sleeping on, stepped 900 steps (15 s) untimed so
 * they settle and sleep, then 300 steps timed; the quality figure `moving` counts the dynamic
 * bodies with any velocity left (0: the whole world is asleep). Only bitphys and the two Rapier
 * builds: the other peers' sleep is not what the target is about, and their awake pyramid 60
 * costs tens of seconds to settle in every round.
 *
 * Both use throughput's rounds (bench/throughput.js runRounds: each engine once per round in a
 * fresh process, the order reversed every other round; same-round ratios).
 */
import { existsSync, readFileSync } from 'node:fs'
import { join } from 'node:path'
import { machineInfo, RESULTS_DIR, writeResult } from './lib/harness.js'
import { discPile, pyramid, rain } from './lib/scenes.js'
import { ENGINES } from './peers/index.js'
import { runRounds } from './throughput.js'

/** @param {import('./throughput.js').BenchOptions} o */
function seriesSizes(o) {
  return o.tiny ? [100] : o.quick ? [1000, 2000, 4000] : [1000, 2000, 4000, 8000, 16000]
}

/**
 * The last full scaling.json of the output folder (what --sizes re-measures part of).
 * @param {import('./throughput.js').BenchOptions} o
 */
function lastResult(o) {
  const path = join(o.outDir ?? RESULTS_DIR, 'scaling.json')
  if (!existsSync(path))
    throw new Error(`bench scaling: --sizes re-measures part of ${path}, which does not exist yet`)
  const last = JSON.parse(readFileSync(path, 'utf8'))
  // a run stopped after some sizes (partial) is continued: its sizes are kept, then the asleep part runs
  if (!last.series) throw new Error(`bench scaling: ${path} holds no scaling series`)
  return last
}

/**
 * The engines to time at n discs: those whose one round, predicted from the largest smaller size
 * measured (ms/step × n / its n × steps: linear, which flatters the slow peers), fits in twice
 * the budget. A single round cannot be cut short, and planck's at 16,000 discs would take most of
 * an hour; an engine left out shows as '—' at that size (bench/report.js).
 * @param {any[]} done the sizes measured so far @param {number} n @param {number} steps
 * @param {number | undefined} budgetMs
 * @returns {string[] | undefined} undefined: every engine
 */
function withinBudget(done, n, steps, budgetMs) {
  const below = done.filter((s) => s.dynamicBodies < n).sort((a, b) => b.dynamicBodies - a.dynamicBodies)[0]
  if (!below || budgetMs === undefined) return undefined
  return ENGINES.map((e) => e.name).filter((name) => {
    const r = below.results.find((/** @type {any} */ x) => x.engine === name)
    if (!r) return false
    return r.medianStep.median * (n / below.dynamicBodies) * steps <= 2 * budgetMs
  })
}

/** The engines of tiny mode (the smoke test), one child process each per case. */
const TINY_ENGINES = ['bitphys', 'rapier2d-simd-compat']

/** Engines of the asleep cases. */
const ASLEEP_ENGINES = ['bitphys', 'rapier2d-simd-compat', 'rapier2d-compat']

/**
 * @param {string} label
 * @param {{ fn: string, args: unknown[] }} scene
 * @param {import('./lib/scenes.js').SceneDesc} desc
 * @param {number} steps
 */
function makeCase(label, scene, desc, steps) {
  return { desc, scene, steps, settledSteps: Math.max(1, Math.floor(steps / 2)), label }
}

/**
 * @param {any} c the case @param {any[]} rows @param {{ dt: number }} build @param {number} rounds
 */
function sceneResult(c, rows, build, rounds) {
  for (const r of rows) {
    const q = Object.entries(r.quality)
      .map(([k, v]) => `${k} ${Number(Number(v).toPrecision(3))}`)
      .join(', ')
    console.log(
      `  ${c.label.padEnd(22)} ${r.engine.padEnd(20)} ${r.medianStep.median.toFixed(4).padStart(9)} ms/step, last half mean ${r.settled.median.toFixed(4).padStart(9)}  (${r.runs} rounds${r.truncated ? `, ${r.steps} steps` : ''})  ${q}`,
    )
  }
  return {
    scene: c.desc.name,
    label: c.label,
    bodies: c.desc.bodies.length,
    dynamicBodies: c.desc.bodies.filter((/** @type {any} */ b) => !b.isStatic).length,
    steps: c.steps,
    settledSteps: c.settledSteps,
    simulatedSeconds: c.steps * build.dt,
    runs: rounds,
    results: rows,
  }
}

/**
 * @param {import('./throughput.js').BenchOptions} [o]
 * @returns {Promise<Record<string, any>>}
 */
export async function run(o = {}) {
  const machine = machineInfo()
  const awake = { dt: 1 / 60, substeps: 4, sleep: false }
  const sleeping = { dt: 1 / 60, substeps: 4, sleep: true }
  const steps = o.tiny ? 6 : o.quick ? 120 : 600
  const rounds = o.tiny ? 1 : 3
  // per engine × case over its rounds; a slow peer at 16k discs runs one round, cut to 2× this
  const budgetMs = o.tiny ? undefined : o.quick ? 10000 : 60000
  // --sizes: only those are measured again; the last run's other sizes and its asleep cases stay
  const last = o.sizes ? lastResult(o) : null
  /** @type {any[]} */
  const series = []
  for (const n of o.sizes ?? seriesSizes(o)) {
    const c = makeCase(`disc pile ${n}`, { fn: 'discPile', args: [n] }, discPile(n), steps)
    // (the smoke test's tiny mode: two engines, to keep it short)
    const engines = o.tiny
      ? TINY_ENGINES
      : withinBudget(last ? [...last.series, ...series] : series, n, steps, budgetMs)
    const rows = runRounds(c, awake, o, { engines, rounds, budgetMs })
    series.push({ ...sceneResult(c, rows, awake, rounds), measuredAt: new Date().toISOString() })
    if (o.write !== false && !o.tiny && !last)
      writeResult('scaling', { bench: 'scaling', partial: true, series }, o.outDir, machine)
  }
  /** the sizes this run added to a stopped one, and where (the summary says so) */
  let continued = null
  if (last?.partial) {
    // a stopped run continued: its sizes, then these; the asleep part below completes it
    const again = new Set(series.map((s) => s.dynamicBodies))
    const kept = last.series.filter((/** @type {any} */ s) => !again.has(s.dynamicBodies))
    series.splice(0, series.length, ...[...kept, ...series].sort((a, b) => a.dynamicBodies - b.dynamicBodies))
    continued = { sizes: [...again], at: new Date().toISOString(), machine }
  } else if (last) {
    const again = new Set(series.map((s) => s.dynamicBodies))
    const kept = last.series.filter((/** @type {any} */ s) => !again.has(s.dynamicBodies))
    const merged = [...kept, ...series].sort((a, b) => a.dynamicBodies - b.dynamicBodies)
    const result = {
      ...last,
      series: merged,
      remeasured: { sizes: [...again], at: new Date().toISOString(), machine },
    }
    if (o.write !== false) writeResult('scaling', result, o.outDir, last.machine)
    return result
  }
  const presteps = o.tiny ? 3 : 900
  const timed = o.tiny ? 3 : o.quick ? 60 : 300
  /** @type {[string, unknown[], string, import('./lib/scenes.js').SceneDesc][]} */
  const asleepList = o.tiny
    ? [['pyramid', [3], 'pyramid 3 asleep', pyramid(3)]]
    : [
        ['pyramid', [20], 'pyramid 20 asleep', pyramid(20)],
        ['pyramid', [60], 'pyramid 60 asleep', pyramid(60)],
        ['rain', [1000], 'rain 1000 asleep', rain(1000)],
      ]
  const asleep = []
  for (const [fn, args, label, desc] of asleepList) {
    const c = makeCase(label, { fn, args }, desc, timed)
    const engines = o.tiny ? TINY_ENGINES : ASLEEP_ENGINES
    const rows = runRounds(c, sleeping, o, { engines, rounds, budgetMs, presteps })
    asleep.push({ ...sceneResult(c, rows, sleeping, rounds), presteps })
  }
  const result = {
    bench: 'scaling',
    mode: o.tiny ? 'tiny' : o.quick ? 'quick' : 'full',
    settings: {
      awake,
      sleeping,
      note: `series: discPile(n), ${steps} steps, sleeping off, every engine; asleep: sleeping on, ${presteps} untimed steps then ${timed} timed, ${ASLEEP_ENGINES.join(', ')}; each engine × case in ${rounds} rounds of a fresh process (throughput's runRounds), a slow engine fewer to fit ${budgetMs ?? '∞'} ms`,
    },
    engines: ENGINES.map((e) => ({ name: e.name, version: e.version, settings: e.describe(awake) })),
    series,
    asleep,
    ...(continued ? { remeasured: continued } : {}),
  }
  // a continued run keeps the first part's machine line (its commit and date), and says what was added
  if (o.write !== false) writeResult('scaling', result, o.outDir, continued ? last.machine : machine)
  return result
}
