/**
 * Bench harness: machine and commit metadata, repeated timed runs with a warm-up, order
 * statistics, and JSON output under bench/results/.
 *
 * Timing rules (DESIGN §9): only the stepping is inside the timer (building a world and reading
 * state back for the quality figure are outside), every figure is the median of up to 3 runs after
 * a discarded warm-up run (throughput: of up to 5 rounds, one process per engine each, see
 * bench/throughput.js runRounds), each engine × scene in a process of its own (bench/lib/child.js),
 * and the garbage collector runs between runs when node was started with --expose-gc (bench/run.js
 * restarts itself with it).
 */
import { execFileSync, spawn, spawnSync } from 'node:child_process'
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
 * Whether the working tree differs from HEAD: any tracked change or untracked file (an untracked
 * bench file changes results as much as an edited one), except bench/results itself, which a
 * running bench writes part by part (so a later part would otherwise see its own output).
 * @returns {boolean}
 */
export function treeDirty() {
  const out = execFileSync('git', ['status', '--porcelain', '--', '.', ':(exclude)bench/results'], {
    cwd: ROOT,
    encoding: 'utf8',
  })
  return out.trim().length > 0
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
    dirty = treeDirty()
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
 * Build → step `steps` times (timed step by step) → quality → dispose, `runs` times after `warmup`
 * discarded runs of `warmupSteps` steps. Per run it keeps three figures, each summarised over the
 * runs by a Spread: `msPerStep` the mean (total time ÷ steps, what a batch costs), `medianStep` the
 * median single step (robust to a stray pause of the shared machine), `settled` the mean of
 * the last `settledSteps` steps (the settled pile or the swinging grid, which can cost more than
 * the first steps of a freshly built scene) and `settledMedian` their median (a mean over 300
 * steps of 1 ms is moved by a single 100 ms pause when other work preempts the process, so both
 * are kept: the mean is what a frame budget pays, the median what the engine costs). One performance.now() per step (tens of ns) is
 * negligible against the ≥ 0.1 ms steps timed here.
 *
 * With `budgetMs`, a slow engine is not allowed to take the whole bench: the warm-up stops once it
 * has used a quarter of the budget, then the number of runs is cut (down to one) to fit the budget,
 * and again after every run from what that run really cost (the warm-up times only the first
 * steps, the cheap free fall of a rain scene; the settled pile can cost several times more);
 * only when a single run would take over twice the budget are its steps cut too (at least 3), and
 * the result says `truncated` (its settled window then is not the one the scene asks for).
 * @template T
 * @param {() => Instance<T>} build
 * @param {{ steps: number, runs?: number, warmup?: number, warmupSteps?: number, budgetMs?: number, settledSteps?: number }} o
 * @returns {{ msPerStep: Spread, medianStep: Spread, settled: Spread, settledMedian: Spread, quality: T[], steps: number, runs: number, settledSteps: number, warmupSteps: number, truncated: boolean }}
 */
export function timeRuns(build, o) {
  let runs = Math.max(1, o.runs ?? 3)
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
    runs = Math.max(1, Math.min(runs, Math.floor(budget / (estimate * steps))))
    if (estimate * steps > 2 * budget) {
      steps = Math.max(3, Math.floor((2 * budget) / estimate))
      truncated = steps < o.steps
    }
  }
  const settledSteps = Math.max(1, Math.min(o.settledSteps ?? Math.ceil(steps / 2), steps))
  const times = new Float64Array(steps)
  /** @type {number[]} */
  const mean = []
  /** @type {number[]} */
  const median = []
  /** @type {number[]} */
  const settled = []
  /** @type {number[]} */
  const settledMedian = []
  /** @type {T[]} */
  const quality = []
  const tRuns = performance.now()
  for (let r = 0; r < runs; r++) {
    // another run like the last one would overrun the budget: stop with what was measured
    if (r > 0 && performance.now() - tRuns + mean[r - 1] * steps > budget) {
      runs = r
      break
    }
    const inst = build()
    collectGarbage()
    const t0 = performance.now()
    let t = t0
    for (let i = 0; i < steps; i++) {
      inst.step()
      const t1 = performance.now()
      times[i] = t1 - t
      t = t1
    }
    mean.push((t - t0) / Math.max(1, steps))
    median.push(spread(Array.from(times)).median)
    let tail = 0
    for (let i = steps - settledSteps; i < steps; i++) tail += times[i]
    settled.push(tail / settledSteps)
    settledMedian.push(spread(Array.from(times.subarray(steps - settledSteps))).median)
    if (inst.quality) quality.push(inst.quality())
    inst.dispose?.()
  }
  return {
    msPerStep: spread(mean),
    medianStep: spread(median),
    settled: spread(settled),
    settledMedian: spread(settledMedian),
    quality,
    steps,
    runs,
    settledSteps,
    warmupSteps,
    truncated,
  }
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

/**
 * JSON with ±Infinity and NaN kept as strings (a diverged run stays visible).
 * @param {unknown} data
 * @returns {string}
 */
export function toJson(data) {
  return JSON.stringify(data, replacer)
}

/**
 * Run one job of bench/lib/child.js in a fresh `node --expose-gc` (see there for why) and return
 * its JSON answer. Synchronous on purpose: the parent waits, so two timed children never share
 * the two cores.
 * @param {Record<string, unknown>} job
 * @returns {any}
 */
export function runInChild(job) {
  const r = spawnSync(process.execPath, ['--expose-gc', CHILD, JSON.stringify(job)], {
    encoding: 'utf8',
    maxBuffer: 256 * 2 ** 20,
  })
  const what = `${job.task} ${job.engine ?? ''} ${JSON.stringify(job.scene ?? '')}`
  if (r.status !== 0)
    throw new Error(`runInChild: job ${what} failed (exit ${r.status}): ${r.stderr || r.error?.message}`)
  const line = r.stdout.trim().split('\n').pop() ?? ''
  try {
    return JSON.parse(line)
  } catch {
    throw new Error(`runInChild: job ${what} printed no JSON: ${r.stdout.slice(0, 500)}`)
  }
}

/**
 * runInChild for untimed work (the tiny smoke mode): the same job in a child, without blocking,
 * so several can run at once.
 * @param {Record<string, unknown>} job
 * @returns {Promise<any>}
 */
export function runInChildAsync(job) {
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, ['--expose-gc', CHILD, JSON.stringify(job)])
    let out = ''
    let err = ''
    child.stdout.on('data', (d) => {
      out += d
    })
    child.stderr.on('data', (d) => {
      err += d
    })
    child.on('error', reject)
    child.on('close', (code) => {
      const what = `${job.task} ${job.engine ?? ''} ${JSON.stringify(job.scene ?? '')}`
      if (code !== 0) reject(new Error(`runInChildAsync: job ${what} failed (exit ${code}): ${err}`))
      else {
        try {
          resolve(JSON.parse(out.trim().split('\n').pop() ?? ''))
        } catch {
          reject(new Error(`runInChildAsync: job ${what} printed no JSON: ${out.slice(0, 500)}`))
        }
      }
    })
  })
}

/**
 * Map over `items` with at most `n` promises in flight, results in input order.
 * @template T, U
 * @param {T[]} items @param {number} n @param {(item: T) => Promise<U>} fn
 * @returns {Promise<U[]>}
 */
export async function mapPool(items, n, fn) {
  /** @type {U[]} */
  const out = new Array(items.length)
  let next = 0
  const worker = async () => {
    while (next < items.length) {
      const i = next++
      out[i] = await fn(items[i])
    }
  }
  await Promise.all(Array.from({ length: Math.min(n, items.length) }, worker))
  return out
}

/** bench/lib/child.js, the entry runInChild spawns. */
const CHILD = join(dirname(fileURLToPath(import.meta.url)), 'child.js')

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
