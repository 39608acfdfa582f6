/**
 * One bench job in a process of its own:
 *
 *   node --expose-gc bench/lib/child.js '<job as JSON>'   → one line of JSON on stdout
 *
 * Why: V8 shares hidden classes and inline caches across everything a process runs, so an engine
 * timed after another runs on call sites and object shapes the first one left polluted. Measured
 * before this file existed: planck's pyramid 20 took 2.3–2.5 ms/step alone but 8.7–10 after
 * bitphys in the same process, matter-js 0.6–0.9 vs 1.4–1.7; creating a single
 * { x: Float64Array, y: Float64Array } object before planck was enough to slow it 4×. So the
 * parent (bench/lib/harness.js runInChild) spawns a fresh node per engine × scene, and this file
 * imports only the one adapter the job names (the adapters share only bench/peers/format.js).
 *
 * Jobs:
 *   { task: 'throughput', engine, scene: { fn, args }, build, steps, runs, warmup, warmupSteps, presteps,
 *     budgetMs, settledSteps }   timeRuns (bench/lib/harness.js) on a bench/lib/scenes.js scene
 *   { task: 'rigidPendulum', engine, build, seconds, copies, timedSteps, runs, warmup }
 *                                 error figures of one pendulum and the cost of a batch of them
 *   { task: 'batch', jobs: [...] }   several jobs of one engine, in order (tiny smoke mode only)
 *   { task: 'hash', scene, params, settings, steps }   a bundled bitphys scene stepped `steps`
 *                                 times, then a hash of every Float64 component store (the
 *                                 cross-process determinism test)
 */
import { createHash } from 'node:crypto'
import os from 'node:os'
import { medianOfKeys, spread, timeRuns, toJson } from './harness.js'

/** Adapter module and export name per engine name (one import per child). */
const ADAPTERS = Object.freeze({
  bitphys: ['../peers/bitphys.js', 'bitphys'],
  'rapier2d-simd-compat': ['../peers/rapier.js', 'rapierSimd'],
  'rapier2d-compat': ['../peers/rapier.js', 'rapier'],
  planck: ['../peers/planck.js', 'planckAdapter'],
  'matter-js': ['../peers/matter.js', 'matter'],
  'p2-es': ['../peers/p2.js', 'p2Adapter'],
})

/**
 * @param {string} name
 * @returns {Promise<import('../peers/bitphys.js').EngineAdapter>}
 */
async function loadAdapter(name) {
  const entry = ADAPTERS[/** @type {keyof typeof ADAPTERS} */ (name)]
  if (!entry)
    throw new Error(`bench child: unknown engine '${name}'; choose from ${Object.keys(ADAPTERS).join(', ')}`)
  const mod = await import(entry[0])
  const eng = mod[entry[1]]
  await eng.init()
  return eng
}

/**
 * @param {{ fn: string, args: unknown[] }} spec
 * @returns {Promise<import('./scenes.js').SceneDesc>}
 */
async function loadDesc(spec) {
  const scenes = /** @type {Record<string, (...a: any[]) => import('./scenes.js').SceneDesc>} */ (
    /** @type {unknown} */ (await import('./scenes.js'))
  )
  const make = scenes[spec.fn]
  if (typeof make !== 'function') throw new Error(`bench child: unknown scene builder '${spec.fn}'`)
  return make(...spec.args)
}

/**
 * Dynamic bodies with any velocity left (0 in a fully asleep world: every engine here zeroes a
 * sleeping body's velocity).
 * @param {Float64Array} state @param {import('./scenes.js').SceneDesc} desc
 */
function movingBodies(state, desc) {
  let n = 0
  for (let i = 0; i < desc.bodies.length; i++) {
    if (desc.bodies[i].isStatic) continue
    if (state[6 * i + 3] !== 0 || state[6 * i + 4] !== 0 || state[6 * i + 5] !== 0) n++
  }
  return n
}

/** @param {any} job */
async function throughput(job) {
  const eng = await loadAdapter(job.engine)
  const desc = await loadDesc(job.scene)
  const state = new Float64Array(6 * desc.bodies.length)
  const r = timeRuns(
    () => {
      const b = eng.build(desc, job.build)
      // untimed steps before the timed ones (the asleep cases: the scene settles and sleeps first)
      for (let i = 0; i < (job.presteps ?? 0); i++) b.step()
      return {
        step: b.step,
        quality: () => {
          b.read(state)
          const q = desc.quality(state, desc)
          return job.presteps ? { ...q, moving: movingBodies(state, desc) } : q
        },
        dispose: b.dispose,
      }
    },
    {
      steps: job.steps,
      runs: job.runs,
      warmup: job.warmup,
      warmupSteps: job.warmupSteps,
      budgetMs: job.budgetMs ?? undefined,
      settledSteps: job.settledSteps,
    },
  )
  return {
    engine: eng.name,
    version: eng.version,
    settings: eng.describe(job.build),
    loadAverage: os.loadavg().map((x) => Math.round(x * 100) / 100), // other work on the machine
    msPerStep: r.msPerStep,
    medianStep: r.medianStep,
    settled: r.settled,
    settledMedian: r.settledMedian,
    steps: r.steps,
    runs: r.runs,
    settledSteps: r.settledSteps,
    truncated: r.truncated,
    quality: medianOfKeys(r.quality),
    qualityRuns: r.quality,
  }
}

/** @param {any} job */
async function rigidPendulum(job) {
  const eng = await loadAdapter(job.engine)
  const { rigidPendulumErrors } = await import('./rigid-pendulum.js')
  const { pendulums } = await import('./scenes.js')
  const errors = rigidPendulumErrors(eng, job.build, job.seconds)
  const batch = pendulums(job.copies)
  const r = timeRuns(() => eng.build(batch, job.build), {
    steps: job.timedSteps,
    runs: job.runs,
    warmup: job.warmup,
    warmupSteps: Math.min(60, job.timedSteps),
  })
  const perSimSecond = 1 / ((job.build.dt ?? 1 / 60) * job.copies)
  return {
    engine: eng.name,
    settings: eng.describe(job.build),
    errors,
    timing: spread(r.msPerStep.values.map((v) => v * perSimSecond)),
  }
}

/** @param {any} job */
async function hash(job) {
  const { SCENES } = await import('../../scenes/index.js')
  const { loadScene } = await import('../../src/scene.js')
  const { step } = await import('../../src/loop.js')
  const entry = SCENES.find((s) => s.id === job.scene)
  if (!entry) throw new Error(`bench child: unknown scene '${job.scene}'`)
  const scene = (await entry.load()).default
  const world = loadScene(scene, { params: job.params ?? {}, settings: job.settings ?? {} })
  for (let i = 0; i < job.steps; i++) step(world)
  const h = createHash('sha256')
  let bytes = 0
  for (const [cname, comp] of Object.entries(world.components)) {
    for (const [fname, arr] of Object.entries(/** @type {Record<string, unknown>} */ (comp))) {
      if (!(arr instanceof Float64Array)) continue
      h.update(`${cname}.${fname}`)
      h.update(new Uint8Array(arr.buffer, arr.byteOffset, arr.byteLength))
      bytes += arr.byteLength
    }
  }
  return { scene: job.scene, steps: job.steps, bytes, time: world.time, hash: h.digest('hex') }
}

/**
 * Several jobs of one engine in one process, in order: the tiny smoke mode only, whose timings
 * mean nothing and where Rapier's WebAssembly compile (about 2 s per process) would dominate.
 * Engines still never share a process.
 * @param {any} job
 */
async function batch(job) {
  const results = []
  for (const j of job.jobs)
    results.push({ pid: process.pid, .../** @type {object} */ (await TASKS[j.task](j)) })
  return { results }
}

/** @type {Record<string, (job: any) => Promise<unknown>>} */
const TASKS = { throughput, rigidPendulum, hash, batch }

const job = JSON.parse(process.argv[2] ?? '{}')
const task = TASKS[job.task]
if (!task) {
  console.error(`bench child: unknown task '${job.task}'; choose from ${Object.keys(TASKS).join(', ')}`)
  process.exit(2)
}
task(job).then(
  (out) => process.stdout.write(`${toJson({ pid: process.pid, .../** @type {object} */ (out) })}\n`),
  (err) => {
    console.error(err)
    process.exit(1)
  },
)
