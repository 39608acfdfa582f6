/**
 * Throughput vs peer engines: the same scene descriptions (bench/lib/scenes.js) built by every
 * adapter in bench/peers/, stepped at dt = 1/60 with sleeping off, each engine × scene in a node
 * process of its own (bench/lib/child.js explains why one shared process inflated the ratios).
 * Reports, per engine and scene, the median single step over the whole window and the mean of its
 * last half (the settled pile costs more than the free fall), each the median of up to 5 rounds
 * (runRounds: every engine once per round, so two engines' same-round figures make a paired ratio),
 * with the scene's quality figure, so a fast engine that collapses the pyramid or lets circles
 * escape shows it in the same row. Pyramid 20 is run a second time with the engines in reverse
 * order, to show that the order does not matter.
 */
import os from 'node:os'
import {
  machineInfo,
  mapPool,
  medianOfKeys,
  runInChild,
  runInChildAsync,
  spread,
  writeResult,
} from './lib/harness.js'
import { discPile, jointGrid, pendulums, pyramid, rain } from './lib/scenes.js'
import { ENGINES } from './peers/index.js'

/**
 * @typedef {object} BenchOptions
 * @property {boolean} [quick]   the < 2 minute subset
 * @property {boolean} [tiny]    a few steps of tiny scenes (the smoke test)
 * @property {string} [outDir]   where to write JSON (default bench/results)
 * @property {boolean} [write]   write the JSON file (default true)
 * @property {number[]} [sizes]  scaling only: re-measure these sizes, keep the others (bench/scaling.js)
 */

/**
 * Scene list and step counts per mode. Every throughput scene runs 600 steps (10 s) in full mode
 * and reports the last 300 separately: rain 4000's top row, 83 m up, lands at about 4.1 s, so only
 * the last 300 steps time the settled pile; the joint grid swings out in its first 2 s and hangs
 * after. Quick mode runs 120 steps (last 60 reported separately), tiny mode 6 (last 3).
 * `scene` is the builder call the child process repeats (a description holds functions, which
 * cannot cross a process boundary).
 * @param {BenchOptions} o
 * @returns {{ desc: import('./lib/scenes.js').SceneDesc, scene: { fn: string, args: unknown[] }, steps: number, settledSteps: number, label: string }[]}
 */
export function throughputCases(o) {
  /** @type {[string, unknown[], string][]} */
  let list
  let steps
  if (o.tiny) {
    steps = 6
    list = [
      ['pyramid', [3], 'pyramid 3'],
      ['rain', [20], 'rain 20'],
      ['jointGrid', [4], 'joint grid 4×4'],
      ['pendulums', [3], 'pendulums 3'],
    ]
  } else if (o.quick) {
    steps = 120
    list = [
      ['pyramid', [20], 'pyramid 20'],
      ['rain', [1000], 'rain 1000'],
      ['jointGrid', [20], 'joint grid 20×20'],
      ['pendulums', [300], 'pendulums 300'],
    ]
  } else {
    steps = 600
    list = [
      ['pyramid', [20], 'pyramid 20'],
      ['pyramid', [60], 'pyramid 60'],
      ['rain', [1000], 'rain 1000'],
      // rain 4000's bodies exactly (a 40 m box): the deep pile still settling in its first 10 s
      ['discPile', [4000], 'disc pile 4000'],
      ['jointGrid', [100], 'joint grid 100×100'],
      ['pendulums', [1000], 'pendulums 1000'],
    ]
  }
  /** @type {Record<string, (...a: any[]) => import('./lib/scenes.js').SceneDesc>} */
  const builders = { pyramid, rain, discPile, jointGrid, pendulums }
  return list.map(([fn, args, label]) => ({
    desc: builders[fn](...args),
    scene: { fn, args },
    steps,
    settledSteps: steps / 2,
    label,
  }))
}

/**
 * The child job that times one engine on one case: one run after one warm-up run, in a fresh
 * process (the rounds of runRounds give the repeats).
 * @param {string} engine
 * @param {ReturnType<typeof throughputCases>[number]} c
 * @param {{ dt: number, substeps: number, sleep: boolean }} build
 * @param {BenchOptions} o
 * @param {{ presteps?: number, budgetMs?: number }} [x] untimed steps first (no warm-up run then:
 *   it would repeat them) and another time budget
 */
export function caseJob(engine, c, build, o, x = {}) {
  const presteps = x.presteps ?? 0
  return {
    task: 'throughput',
    engine,
    scene: c.scene,
    build,
    steps: c.steps,
    settledSteps: c.settledSteps,
    runs: 1,
    presteps,
    warmup: o.tiny || presteps > 0 ? 0 : 1,
    warmupSteps: Math.min(60, c.steps),
    // steps are cut only past twice the budget (see timeRuns); rounds are cut to fit it (runRounds)
    budgetMs: o.tiny ? null : (x.budgetMs ?? budgetMs(o)),
  }
}

/** Time budget per engine × scene over all its rounds, ms. @param {BenchOptions} o */
const budgetMs = (o) => (o.quick ? 12000 : 120000)

/**
 * Rounds per engine × scene: each a fresh process, the engines' order alternating. Five in a full
 * run: one process's figure can sit 30% off the others' (Rapier's pyramid 20 read 1.20 ms in one
 * round of a quick run and 1.80–1.82 in the other two), so the median needs more than three.
 * @param {BenchOptions} o
 */
const roundCount = (o) => (o.tiny ? 1 : o.quick ? 3 : 5)

/**
 * Time every engine on one case in rounds. Each round runs each engine once, in a process of its
 * own, the order forward in even rounds and reversed in odd ones. The engines of one round ran
 * within a minute of each other, so the ratio of two engines' figures in the same round holds
 * when the shared machine's speed drifts between rounds (it moved one engine's figure by up to 2×
 * within minutes, runs done back to back by one engine first and then the other read it as a
 * ratio). An engine whose runs would overrun the time budget runs fewer rounds.
 * @param {ReturnType<typeof throughputCases>[number]} c
 * @param {{ dt: number, substeps: number, sleep: boolean }} build
 * @param {BenchOptions} o
 * @param {{ engines?: string[], rounds?: number, budgetMs?: number, presteps?: number }} [x]
 *   another engine list, round count, time budget or untimed steps first (bench/scaling.js)
 * @returns {any[]} one merged row per engine, in the order of the engine list (mergeRounds)
 */
export function runRounds(c, build, o, x = {}) {
  const names = x.engines ?? ENGINES.map((e) => e.name)
  /** @type {Record<string, any[]>} */
  const got = Object.fromEntries(names.map((n) => [n, []]))
  /** @type {Record<string, number>} */
  const spent = Object.fromEntries(names.map((n) => [n, 0]))
  const budget = x.budgetMs ?? budgetMs(o)
  const rounds = x.rounds ?? roundCount(o)
  for (let round = 0; round < rounds; round++) {
    const order = round % 2 === 0 ? names : [...names].reverse()
    for (const name of order) {
      const runs = got[name]
      // another run like the last one would overrun the budget: stop with what was measured
      if (runs.length > 0) {
        const last = runs[runs.length - 1]
        if (spent[name] + last.msPerStep.median * last.steps > budget) continue
      }
      const r = runInChild(caseJob(name, c, build, o, x))
      spent[name] += r.msPerStep.median * r.steps
      runs.push({ ...r, round })
    }
  }
  return names.map((n) => mergeRounds(got[n]))
}

/**
 * One engine's rounds as one row: each timing the spread over the rounds (median, min, max), the
 * quality the median of the rounds', and `rounds` the per-round figures (for same-round ratios,
 * bench/report.js pairedRatio).
 * @param {any[]} runs child answers, each with its round
 */
function mergeRounds(runs) {
  const last = runs[runs.length - 1]
  /** @param {string} key */
  const over = (key) => spread(runs.map((r) => r[key].median))
  const qualityRuns = runs.flatMap((r) => r.qualityRuns)
  return {
    pid: last.pid,
    pids: runs.map((r) => r.pid),
    engine: last.engine,
    version: last.version,
    settings: last.settings,
    loadAverage: last.loadAverage,
    msPerStep: over('msPerStep'),
    medianStep: over('medianStep'),
    settled: over('settled'),
    settledMedian: over('settledMedian'),
    steps: Math.min(...runs.map((r) => r.steps)),
    runs: runs.length,
    settledSteps: last.settledSteps,
    truncated: runs.some((r) => r.truncated),
    quality: medianOfKeys(qualityRuns),
    qualityRuns,
    rounds: runs.map((r) => ({
      round: r.round,
      all: r.medianStep.median,
      settled: r.settled.median,
      settledMedian: r.settledMedian.median,
    })),
  }
}

/**
 * Run jobs one after the other, each in a fresh process (timed: nothing else may share the
 * cores). In tiny mode, whose figures are never read as timings, one process per engine runs that
 * engine's jobs, and the engines run side by side, to keep the smoke test short.
 * @param {Record<string, any>[]} jobs
 * @param {BenchOptions} o
 * @returns {Promise<any[]>}
 */
async function runJobs(jobs, o) {
  if (!o.tiny) return jobs.map((j) => runInChild(j))
  const engines = [...new Set(jobs.map((j) => j.engine))]
  const answers = await mapPool(engines, Math.max(2, os.availableParallelism()), (engine) =>
    runInChildAsync({ task: 'batch', jobs: jobs.filter((j) => j.engine === engine) }),
  )
  const queues = answers.map((a) => [...a.results])
  return jobs.map((j) => queues[engines.indexOf(j.engine)].shift())
}

/**
 * Relative difference of two timings, |a − b| / min(a, b).
 * @param {number} a @param {number} b
 */
const relDiff = (a, b) => Math.abs(a - b) / Math.min(a, b)

/**
 * @param {BenchOptions} [o]
 * @returns {Promise<Record<string, any>>}
 */
export async function run(o = {}) {
  const machine = machineInfo()
  const build = { dt: 1 / 60, substeps: 4, sleep: false }
  const cases = throughputCases(o)
  const first = cases[0]
  // the order check's pass: up to 3 runs in one process per engine (as throughput ran before the rounds)
  const reverseJobs = [...ENGINES]
    .reverse()
    .map((eng) => ({ ...caseJob(eng.name, first, build, o), runs: o.tiny ? 1 : 3 }))
  // tiny mode: every job up front (one process per engine); otherwise scene by scene
  const tinyAll = o.tiny
    ? await runJobs(
        [...cases.flatMap((c) => ENGINES.map((eng) => caseJob(eng.name, c, build, o))), ...reverseJobs],
        o,
      )
    : []
  const scenes = []
  for (const [ci, c] of cases.entries()) {
    const rows = o.tiny
      ? tinyAll
          .slice(ci * ENGINES.length, (ci + 1) * ENGINES.length)
          .map((r) => mergeRounds([{ ...r, round: 0 }]))
      : runRounds(c, build, o)
    for (const r of rows) {
      if (!o.tiny) {
        const q = Object.entries(r.quality)
          .map(([k, v]) => `${k} ${Number(Number(v).toPrecision(3))}`)
          .join(', ')
        console.log(
          `  ${c.label.padEnd(20)} ${r.engine.padEnd(16)} ${r.medianStep.median.toFixed(3).padStart(8)} ms/step, settled mean ${r.settled.median.toFixed(3).padStart(8)} median ${r.settledMedian.median.toFixed(3).padStart(8)}  (${r.runs} rounds, load ${r.loadAverage[0]})  ${q}`,
        )
      }
    }
    scenes.push({
      scene: c.desc.name,
      label: c.label,
      bodies: c.desc.bodies.length,
      joints: c.desc.joints.length,
      steps: c.steps,
      settledSteps: c.settledSteps,
      simulatedSeconds: c.steps * build.dt,
      runs: roundCount(o),
      results: rows,
    })
    if (o.write !== false && !o.tiny)
      writeResult('throughput', { bench: 'throughput', partial: true, scenes }, o.outDir, machine)
  }
  // Order check: the first scene again, engines in reverse order. With one process per engine ×
  // scene the order can only matter through the machine (load, clocks), not through V8.
  const reversed = o.tiny ? tinyAll.slice(cases.length * ENGINES.length) : await runJobs(reverseJobs, o)
  const rows = scenes[0].results.map((/** @type {any} */ a) => {
    const b = reversed.find((x) => x.engine === a.engine)
    // Within noise: the two passes' run ranges (min–max of "all") overlap, or they differ by at
    // most 10%. The shared 2-core machine moves one engine's figure by tens of percent between
    // runs when other work starts, so the runs' own spread is the noise yardstick.
    const overlap = a.medianStep.min <= b.medianStep.max && b.medianStep.min <= a.medianStep.max
    const d = relDiff(a.medianStep.median, b.medianStep.median)
    return {
      engine: a.engine,
      firstPass: a.medianStep.median,
      firstRange: [a.medianStep.min, a.medianStep.max],
      reversedPass: b.medianStep.median,
      reversedRange: [b.medianStep.min, b.medianStep.max],
      relDiff: d,
      agree: overlap || d <= 0.1,
    }
  })
  const maxRelDiff = Math.max(...rows.map((/** @type {any} */ r) => r.relDiff))
  const orderCheck = {
    scene: first.label,
    firstOrder: ENGINES.map((e) => e.name),
    reversedOrder: [...ENGINES].reverse().map((e) => e.name),
    rows,
    maxRelDiff,
    rule: "per engine: the passes' run ranges overlap, or the medians differ by ≤ 10%",
    agree: rows.every((/** @type {any} */ r) => r.agree),
  }
  if (!o.tiny)
    console.log(
      `  order check (${first.label}, reversed): largest difference ${(100 * maxRelDiff).toFixed(1)}%`,
    )
  const result = {
    bench: 'throughput',
    mode: o.tiny ? 'tiny' : o.quick ? 'quick' : 'full',
    settings: {
      ...build,
      note: 'same dt for every engine; each engine × scene in its own node --expose-gc process; timing covers only the steps, from a freshly built scene; "all" = median single step over every step, "settled" = mean of the last half of the steps, and its median (a pause of the shared machine moves the mean, not the median); quality read after the last step; each engine × scene runs in 5 rounds (quick: 3), a fresh process each (one warm-up run, one timed run), the engines in forward order in odd rounds and reversed in even ones; the figures are the medians over the rounds, and a ratio of two engines (bench/report.js) is the median of their same-round ratios; a slow engine runs fewer rounds to fit the time budget (full 120 s, quick 12 s per engine × scene), and only past twice the budget fewer steps (marked truncated)',
    },
    engines: ENGINES.map((e) => ({ name: e.name, version: e.version, settings: e.describe(build) })),
    scenes,
    orderCheck,
  }
  if (o.write !== false) writeResult('throughput', result, o.outDir, machine)
  return result
}
