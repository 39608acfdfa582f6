/**
 * The parallel contact solve (settings.workers; src/solver/parallel.js): throughput in one
 * thread and in two, and the Amdahl model of more cores from the measured stage times.
 *
 *   npm run bench:parallel                 pyramid 60, disc pile 4000, joint grid 100 (3 rounds)
 *   npm run bench:parallel -- --rounds 5 --steps 600
 *
 * Each run is a fresh process stepping one bench scene 600 steps (dt 1/60, 4 substeps, sleeping
 * off), timing the last 300. Per round, in this order: workers 1 (the one-thread sweep order),
 * workers 2 solved in this thread alone (the graph-colour order, its helper stopped), workers 2
 * with its helper. Ratios are medians of the same round's pairs, so slow drift of the machine
 * cancels. A profiled workers-1 run gives the stage times: the parallel fraction p is the
 * contact sweeps' share (warm start, solve, relax: what the team splits), and Amdahl's law
 * S(n) = 1 / ((1 − p) + p / n) bounds what n cores give with only those stages split.
 * Results: bench/results/parallel.json and a markdown table on stdout.
 */
import { spawnSync } from 'node:child_process'
import { writeFileSync } from 'node:fs'
import os from 'node:os'
import { join } from 'node:path'
import { fileURLToPath } from 'node:url'
import { spread } from './lib/harness.js'

const HERE = fileURLToPath(new URL('.', import.meta.url))
/** @type {[string, string, number][]} label, scene function, its argument */
const CASES = [
  ['pyramid 60', 'pyramid', 60],
  ['disc pile 4000', 'discPile', 4000],
  ['joint grid 100×100', 'jointGrid', 100],
]
/** the contact solver's stages the team splits (world.profile's solveContacts.<stage> tasks) */
const SPLIT = ['warmStart', 'solve', 'relax']

/**
 * One run in this process: 'one' (workers 1), 'alone' (workers 2, helper stopped), 'two'
 * (workers 2), 'profile' (workers 1, settings.profile: the stage times).
 * @param {string} fn @param {number} arg @param {string} mode @param {number} steps
 */
async function child(fn, arg, mode, steps) {
  const scenes = await import('./lib/scenes.js')
  const { bitphys } = await import('./peers/bitphys.js')
  const { solverThreads } = await import('../src/index.js')
  const { stopTeam } = await import('../src/solver/parallel.js')
  const workers = mode === 'alone' || mode === 'two' ? 2 : 1
  const make = /** @type {any} */ (scenes)[fn]
  const b = bitphys.build(make(arg), { settings: { workers, profile: mode === 'profile' } })
  const w = b.world
  const team = w.resources.contactSolver.team
  if (mode === 'alone' && team) stopTeam(team, 'bench: swept in-thread')
  const threads = await solverThreads(w)
  const half = Math.floor(steps / 2)
  for (let i = 0; i < half; i++) b.step()
  /** @type {Record<string, number>} */
  const stages = {}
  const t0 = performance.now()
  for (let i = half; i < steps; i++) {
    b.step()
    if (mode === 'profile') {
      // the whole step, and the contact solver's share of each split stage (the joints solve in
      // the same stages, on the stepping thread)
      stages.step = (stages.step ?? 0) + /** @type {any} */ (w.stepProfile).total
      for (const k of SPLIT) stages[k] = (stages[k] ?? 0) + (w.profile[`solveContacts.${k}`] ?? 0)
    }
  }
  const ms = (performance.now() - t0) / (steps - half)
  for (const k of Object.keys(stages)) stages[k] /= steps - half
  return { ms, threads, jobs: team ? team.jobs : 0, stages }
}

/** @param {number[]} a */
const median = (a) => spread(a).median

/** @param {number} x @param {number} [d] */
const f = (x, d = 3) => (Number.isFinite(x) ? x.toPrecision(d) : '—')

async function main() {
  const argv = process.argv.slice(2)
  if (argv[0] === '--child') {
    const r = await child(argv[1], Number(argv[2]), argv[3], Number(argv[4]))
    process.stdout.write(JSON.stringify(r))
    process.exit(0)
  }
  const opt = (/** @type {string} */ name, /** @type {number} */ dflt) => {
    const i = argv.indexOf(name)
    return i >= 0 ? Number(argv[i + 1]) : dflt
  }
  const rounds = opt('--rounds', 3)
  const steps = opt('--steps', 600)
  /** @param {string} fn @param {number} arg @param {string} mode */
  const run = (fn, arg, mode) => {
    const r = spawnSync(
      process.execPath,
      [join(HERE, 'parallel.js'), '--child', fn, String(arg), mode, String(steps)],
      {
        encoding: 'utf8',
        maxBuffer: 1 << 24,
      },
    )
    if (r.status !== 0) throw new Error(`bench parallel: ${fn} ${arg} ${mode} failed: ${r.stderr}`)
    return JSON.parse(r.stdout)
  }
  const rows = []
  for (const [label, fn, arg] of CASES) {
    /** @type {Record<string, number[]>} */
    const ms = { one: [], alone: [], two: [] }
    const pair = { colour: /** @type {number[]} */ ([]), speedup: /** @type {number[]} */ ([]) }
    let threads = 0
    let jobs = 0
    for (let k = 0; k < rounds; k++) {
      const one = run(fn, arg, 'one'),
        alone = run(fn, arg, 'alone'),
        two = run(fn, arg, 'two')
      ms.one.push(one.ms)
      ms.alone.push(alone.ms)
      ms.two.push(two.ms)
      pair.colour.push(alone.ms / one.ms)
      pair.speedup.push(one.ms / two.ms)
      threads = two.threads
      jobs = two.jobs
      process.stderr.write(`${label} round ${k + 1}: ${f(one.ms)} / ${f(alone.ms)} / ${f(two.ms)} ms\n`)
    }
    const prof = run(fn, arg, 'profile')
    const total = prof.stages.step
    const split = SPLIT.reduce((s, k) => s + (prof.stages[k] ?? 0), 0)
    const p = total > 0 ? split / total : 0
    const amdahl = (/** @type {number} */ n) => 1 / (1 - p + p / n)
    rows.push({
      label,
      ms: { one: median(ms.one), alone: median(ms.alone), two: median(ms.two) },
      colourCost: median(pair.colour),
      speedup: median(pair.speedup),
      threads,
      jobs,
      stages: prof.stages,
      parallelFraction: p,
      amdahl: { 2: amdahl(2), 4: amdahl(4), 8: amdahl(8) },
    })
  }
  const machine = { cpus: os.cpus().length, model: os.cpus()[0]?.model ?? '', node: process.version }
  const out = { bench: 'parallel', date: new Date().toISOString(), rounds, steps, machine, rows }
  writeFileSync(join(HERE, 'results', 'parallel.json'), `${JSON.stringify(out, null, 1)}\n`)
  const md = [
    `| scene | workers 1 | workers 2, one thread | workers 2, two threads | colour order's cost in one thread | speedup at 2 threads | parallel fraction p | Amdahl 2 / 4 / 8 cores |`,
    '|---|---|---|---|---|---|---|---|',
    ...rows.map(
      (r) =>
        `| ${r.label} | ${f(r.ms.one)} | ${f(r.ms.alone)} | ${f(r.ms.two)} | ${f(r.colourCost)}× | ${f(r.speedup)}× | ${f(r.parallelFraction, 2)} | ${f(r.amdahl[2])} / ${f(r.amdahl[4])} / ${f(r.amdahl[8])} |`,
    ),
  ]
  process.stdout.write(`${md.join('\n')}\n`)
}

await main()
