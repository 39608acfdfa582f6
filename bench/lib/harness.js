/**
 * Bench harness: machine and commit metadata, repeated timed runs with a warm-up, order
 * statistics, and JSON output under bench/results/.
 *
 * Timing rules (DESIGN §9): only the stepping is inside the timer (building a world and reading
 * state back for the quality figure are outside), every figure is the median of ≥ 3 runs in one
 * process after a discarded warm-up run, and the garbage collector runs between runs when node
 * was started with --expose-gc (bench/run.js restarts itself with it).
 */
import { execFileSync } from 'node:child_process'
import { mkdirSync, writeFileSync } from 'node:fs'
import os from 'node:os'
import { dirname, join } from 'node:path'
import { fileURLToPath } from 'node:url'

/** bench/results, next to this folder. */
export const RESULTS_DIR = join(dirname(fileURLToPath(import.meta.url)), '..', 'results')

/** The repository root. */
export const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..', '..')

/**
 * @typedef {object} Spread
 * @property {number} median
 * @property {number} min
 * @property {number} max
 * @property {number} q1   lower quartile (linear interpolation)
 * @property {number} q3   upper quartile
 * @property {number[]} values  every run, in run order
 */

/**
 * Median, quartiles and range of a sample.
 * @param {number[]} values at least one number
 * @returns {Spread}
 */
export function spread(values) {
  const s = [...values].sort((a, b) => a - b)
  /** @param {number} p */
  const q = (p) => {
    const i = p * (s.length - 1)
    const lo = Math.floor(i),
      hi = Math.ceil(i)
    return s[lo] + (s[hi] - s[lo]) * (i - lo)
  }
  return { median: q(0.5), min: s[0], max: s[s.length - 1], q1: q(0.25), q3: q(0.75), values: [...values] }
}

/** Run the garbage collector if node has --expose-gc (so one run's garbage is not billed to the next). */
export function collectGarbage() {
  const g = /** @type {any} */ (globalThis).gc
  if (typeof g === 'function') g()
}

/**
 * Machine, runtime and commit, recorded with every result.
 * @returns {{ cpu: string, cores: number, memoryGiB: number, node: string, v8: string, platform: string, date: string, commit: string, dirty: boolean, gcExposed: boolean, loadAverage: number[] }}
 */
export function machineInfo() {
  const cpus = os.cpus()
  let commit = 'unknown'
  let dirty = false
  try {
    commit = execFileSync('git', ['rev-parse', 'HEAD'], { cwd: ROOT, encoding: 'utf8' }).trim()
    dirty =
      execFileSync('git', ['status', '--porcelain', '--untracked-files=no'], { cwd: ROOT, encoding: 'utf8' })
        .length > 0
  } catch {
    // not a git checkout: keep 'unknown'
  }
  return {
    cpu: cpus[0]?.model?.trim() ?? 'unknown',
    cores: cpus.length,
    memoryGiB: Math.round(os.totalmem() / 2 ** 30),
    node: process.version,
    v8: process.versions.v8,
    platform: `${process.platform}-${process.arch}`,
    date: new Date().toISOString(),
    commit,
    dirty,
    gcExposed: typeof (/** @type {any} */ (globalThis).gc) === 'function',
    loadAverage: os.loadavg().map((x) => Math.round(x * 100) / 100),
  }
}

/**
 * @template T
 * @typedef {object} Instance
 * @property {() => void} step        one fixed step (the only thing timed)
 * @property {() => T} [quality]      read after the timed steps, outside the timer
 * @property {() => void} [dispose]   free native memory (Rapier's WebAssembly heap)
 */

/**
 * Build → step `steps` times (timed) → quality → dispose, `runs` times after `warmup` discarded
 * runs of `warmupSteps` steps. Returns ms/step per run and the spread, plus every run's quality.
 *
 * With `budgetMs`, a slow engine is not allowed to take the whole bench: the warm-up stops once it
 * has used a quarter of the budget, and when its ms/step × steps × runs would exceed the budget,
 * every timed run is cut to the steps that fit (at least 3) and the result says `truncated`.
 * @template T
 * @param {() => Instance<T>} build
 * @param {{ steps: number, runs?: number, warmup?: number, warmupSteps?: number, budgetMs?: number }} o
 * @returns {{ msPerStep: Spread, quality: T[], steps: number, runs: number, warmupSteps: number, truncated: boolean }}
 */
export function timeRuns(build, o) {
  const runs = Math.max(1, o.runs ?? 3)
  const warmup = o.warmup ?? 1
  const warmupSteps = o.warmupSteps ?? Math.min(o.steps, 60)
  const budget = o.budgetMs ?? Number.POSITIVE_INFINITY
  let estimate = 0
  for (let w = 0; w < warmup; w++) {
    const inst = build()
    const t0 = performance.now()
    let done = 0
    while (done < warmupSteps && (done === 0 || performance.now() - t0 < budget / 4)) {
      inst.step()
      done++
    }
    estimate = (performance.now() - t0) / done
    inst.dispose?.()
  }
  let steps = o.steps
  let truncated = false
  if (estimate * steps * runs > budget) {
    steps = Math.max(3, Math.floor(budget / (estimate * runs)))
    truncated = steps < o.steps
  }
  /** @type {number[]} */
  const ms = []
  /** @type {T[]} */
  const quality = []
  for (let r = 0; r < runs; r++) {
    const inst = build()
    collectGarbage()
    const t0 = performance.now()
    for (let i = 0; i < steps; i++) inst.step()
    const t1 = performance.now()
    ms.push((t1 - t0) / Math.max(1, steps))
    if (inst.quality) quality.push(inst.quality())
    inst.dispose?.()
  }
  return { msPerStep: spread(ms), quality, steps, runs, warmupSteps, truncated }
}

/**
 * Time a function that does its own loop: median of `runs` calls after one warm-up call.
 * @param {() => void} fn
 * @param {number} [runs]
 * @returns {Spread} ms per call
 */
export function timeCalls(fn, runs = 3) {
  fn()
  /** @type {number[]} */
  const ms = []
  for (let r = 0; r < runs; r++) {
    collectGarbage()
    const t0 = performance.now()
    fn()
    ms.push(performance.now() - t0)
  }
  return spread(ms)
}

/**
 * Median of each numeric key across runs (the quality figures of a deterministic engine are the
 * same every run; the median guards against one odd run).
 * @param {Record<string, number>[]} runs
 * @returns {Record<string, number>}
 */
export function medianOfKeys(runs) {
  /** @type {Record<string, number>} */
  const out = {}
  if (runs.length === 0) return out
  for (const k of Object.keys(runs[0])) out[k] = spread(runs.map((r) => r[k])).median
  return out
}

/**
 * Write bench/results/<name>.json with the machine block first.
 * @param {string} name file stem
 * @param {Record<string, unknown>} data
 * @param {string} [dir] defaults to RESULTS_DIR
 * @param {ReturnType<typeof machineInfo>} [machine] taken when the bench started (the commit may move on)
 * @returns {string} path written
 */
export function writeResult(name, data, dir = RESULTS_DIR, machine = machineInfo()) {
  mkdirSync(dir, { recursive: true })
  const path = join(dir, `${name}.json`)
  writeFileSync(path, `${JSON.stringify({ machine, ...data }, replacer, 2)}\n`)
  return path
}

/** JSON has no NaN/Infinity: write them as strings so a diverged run stays visible. */
/** @param {string} _k @param {unknown} v */
function replacer(_k, v) {
  if (typeof v === 'number' && !Number.isFinite(v)) return String(v)
  return v
}

/**
 * Round to `digits` significant digits for tables.
 * @param {number} x
 * @param {number} [digits]
 * @returns {string}
 */
export function sig(x, digits = 3) {
  if (typeof x !== 'number') return String(x)
  if (!Number.isFinite(x)) return String(x)
  if (x === 0) return '0'
  const a = Math.abs(x)
  if (a >= 1e-3 && a < 1e6) return Number(x.toPrecision(digits)).toString()
  return x.toExponential(digits - 1)
}
