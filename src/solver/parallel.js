/**
 * The parallel contact solve (settings.workers; docs/architecture.md, "Parallel solve").
 *
 * The contact rows are solved in graph-colour order (systems/solve-contacts.js orderRows: no two
 * rows of a colour share a dynamic body), so the rows of one colour can be swept in any order,
 * and by any number of threads, with the same result to the last bit: each row reads and writes
 * only its own slots and its two bodies' velocities, which no other row of its colour writes
 * (static and kinematic bodies are read, and written back unchanged: v − 0·λ is v). A team of
 * `workers − 1` helper threads (Web Workers in the browser, worker_threads in Node) and the
 * thread that steps the world split each colour's rows into equal ranges, with a barrier between
 * colours; the overflow colour (rows whose bodies had every colour) and small colours are swept
 * by the stepping thread alone. How the rows are split never changes what is computed, so the
 * result is bit-identical for every worker count, 1 included, and for a team that is still
 * starting (its rows are then swept by the stepping thread).
 *
 * Shared memory: the rows, their flags and tangent speeds, the softness, the velocities and the
 * solver bodies' step displacements live on SharedArrayBuffers (the world allocates them there
 * when settings.workers > 1). When the rows grow, the team is sent the new buffers before its next
 * job. The threads wait on a small Int32Array of control words: spinning first (a colour's
 * barrier is microseconds away), then Atomics.wait, except the stepping thread, which only spins
 * (the browser's main thread may not block).
 */

import { checkWorld } from '../validate.js'

/** jobs: the three contact sweeps (systems/solve-contacts.js runRows), then team commands */
export const JOB_WARM_START = 1
export const JOB_SOLVE = 2
export const JOB_RELAX = 3
const JOB_RELOAD = 8
const JOB_QUIT = 9

// control words (Int32Array slots)
const GEN = 0 // job generation: bumped by the stepping thread to start a job
const JOB = 1 // the job
const COUNT = 2 // threads arrived at the current barrier
const EPOCH = 3 // barriers passed
const VERSION = 4 // the buffers' version last sent to the helpers
const COLOURS = 5 // colours in the row order (the last one is the overflow)
const THREADS = 6 // threads sharing the rows of a colour, the stepping thread included
const SPIN = 7 // spins at a barrier before sleeping (SPINS, or few when threads outnumber cores)
const ACK = 8 // ACK + i: the buffers' version helper i holds (and runs with)
/** the most threads a team has (settings.workers is checked against it) */
export const MAX_THREADS = 64
const CTL_WORDS = ACK + MAX_THREADS

/** rows a thread takes at the least: below threads × this, the stepping thread sweeps a colour alone */
const MIN_SHARE = 48
/**
 * spins before a thread sleeps in Atomics.wait (about a millisecond): a sleeping thread takes tens
 * of microseconds to wake, more than a colour's sweep, so the threads spin through a step's
 * sweeps (measured on pyramid 60, 2 threads: 2,000 spins left the sweeps no faster than one
 * thread, 10⁶ made them 1.4× faster) and sleep between steps
 */
const SPINS = 1000000
/**
 * spins before an idle helper (waiting for the next sweep) sleeps: short, as between steps the
 * stepping thread detects contacts, and a spinning thread slows it where the two cores share
 * execution units (measured: detection 15–20 % slower beside a helper spinning 10⁶ times)
 */
const IDLE_SPINS = 30000
/** how long the stepping thread waits at a barrier before it blames a helper, ms */
const STALL_MS = 3000
/** whether the stepping thread may block in Atomics.wait: not a browser page's main thread */
const CAN_BLOCK = typeof (/** @type {any} */ (globalThis).document) === 'undefined'

/**
 * @typedef {object} RowBuffers  what a sweep reads and writes (all shared when the team runs)
 * @property {Float64Array} rows @property {Int32Array} ints @property {Float64Array} soft
 * @property {Float64Array} tsp @property {Int32Array} colourEnd  each colour's end row
 * @property {Float64Array} vx @property {Float64Array} vy @property {Float64Array} w
 * @property {Float64Array} dpx @property {Float64Array} dpy @property {Float64Array} dqc
 * @property {Float64Array} dqs
 * @typedef {(B: RowBuffers, job: number, from: number, to: number) => void} RowRunner
 */

/**
 * @typedef {object} RowTeam
 * @property {number} threads      threads wanted, the stepping thread included (settings.workers)
 * @property {Int32Array} ctl      control words
 * @property {any[]} helpers       the helper threads (Worker or worker_threads Worker)
 * @property {boolean} ready       every helper runs and holds the current buffers
 * @property {boolean} booted      every helper has run once (so a new version is taken at once)
 * @property {RowBuffers | null} sent  the buffers last sent
 * @property {number} version      their version
 * @property {number} jobs         sweeps the team has run together (a count for tests and the bench)
 * @property {string} error        why the team stopped ('' while it runs); the rows are then swept in-thread
 * @property {Promise<number>} started  resolves with the threads in use once the helpers run
 */

/** Whether this runtime can share memory between threads (SharedArrayBuffer and Atomics). */
export function canShareMemory() {
  return typeof SharedArrayBuffer === 'function' && typeof Atomics === 'object'
}

/**
 * Whether a world with these settings keeps what the solve's threads share on SharedArrayBuffers
 * (settings.workers > 1 where the runtime has them): decided once, read by the world and the
 * contact solver alike.
 * @param {{ workers: number }} settings
 */
export function sharesMemory(settings) {
  return settings.workers > 1 && canShareMemory()
}

/**
 * The array makers of a world: shared (sharesMemory) or plain.
 * @param {boolean} shared
 * @returns {{ f64: (n: number) => Float64Array, i32: (n: number) => Int32Array }}
 */
export function arrayMakers(shared) {
  return shared
    ? { f64: sharedFloat64, i32: sharedInt32 }
    : { f64: (n) => new Float64Array(n), i32: (n) => new Int32Array(n) }
}

/** @param {number} n @returns {Float64Array} */
export function sharedFloat64(n) {
  return new Float64Array(new SharedArrayBuffer(8 * Math.max(1, n)))
}

/** @param {number} n @returns {Int32Array} */
export function sharedInt32(n) {
  return new Int32Array(new SharedArrayBuffer(4 * Math.max(1, n)))
}

/**
 * Start a team of threads - 1 helpers. The world steps on meanwhile, sweeping in-thread.
 * @param {number} threads settings.workers (≥ 2)
 * @returns {RowTeam}
 */
export function createRowTeam(threads) {
  /** @type {RowTeam} */
  const team = {
    threads,
    ctl: sharedInt32(CTL_WORDS),
    helpers: [],
    ready: false,
    booted: false,
    jobs: 0,
    sent: null,
    version: 0,
    error: '',
    started: Promise.resolve(1),
  }
  team.started = startHelpers(team).then(
    () => team.threads,
    (/** @type {unknown} */ e) => {
      stopTeam(team, `the helper threads did not start: ${e instanceof Error ? e.message : String(e)}`)
      return 1
    },
  )
  return team
}

/**
 * Start the helpers; resolves when every one has loaded its module and said so.
 * @param {RowTeam} team
 */
async function startHelpers(team) {
  const make = await helperFactory()
  // more threads than cores: a spinning thread would hold the core a working one needs
  const cores = await coreCount()
  team.ctl[SPIN] = team.threads > cores ? 100 : SPINS
  /** @type {Promise<void>[]} */
  const loaded = []
  for (let i = 1; i < team.threads; i++) {
    const h = make()
    team.helpers.push(h)
    loaded.push(
      new Promise((resolve, reject) => {
        const fail = (/** @type {any} */ e) => {
          reject(e)
          if (!team.error) stopTeam(team, `a helper thread failed: ${e?.message ?? e}`)
        }
        if (typeof h.on === 'function') {
          h.on('error', fail)
          // a helper that exits while the team runs (terminated, out of memory) stops the team
          h.on('exit', (/** @type {number} */ code) => {
            if (!team.error) stopTeam(team, `a helper thread exited (code ${code})`)
          })
          // once loaded, a helper must not keep a Node process alive (until then its 'ready'
          // message is what solverThreads waits for)
          h.once('message', () => {
            h.unref()
            resolve()
          })
        } else {
          h.onerror = fail
          h.onmessage = () => resolve()
        }
      }),
    )
    h.postMessage({ ctl: team.ctl, index: i })
  }
  await Promise.all(loaded)
}

/** @returns {Promise<() => any>} */
async function helperFactory() {
  if (typeof Worker === 'function') {
    // written inline so that bundlers (Vite, webpack) see the pattern and bundle the helper
    return () => new Worker(new URL('./row-helper.js', import.meta.url), { type: 'module' })
  }
  const wt = await import(/* @vite-ignore */ ['node', 'worker_threads'].join(':'))
  const url = new URL(HELPER, import.meta.url)
  return () => new wt.Worker(url)
}
const HELPER = './row-helper.js'

/** The processor's logical cores (Infinity when the runtime does not say). */
async function coreCount() {
  const n = /** @type {any} */ (globalThis).navigator?.hardwareConcurrency
  if (typeof n === 'number' && n > 0) return n
  try {
    const os = await import(/* @vite-ignore */ ['node', 'os'].join(':'))
    return os.availableParallelism?.() ?? os.cpus().length
  } catch {
    return Number.POSITIVE_INFINITY
  }
}

/**
 * Stop the team's helpers; the rows are swept in-thread from then on (the same result).
 * @param {RowTeam} team @param {string} why
 */
export function stopTeam(team, why) {
  team.error = why
  team.ready = false
  Atomics.store(team.ctl, JOB, JOB_QUIT)
  Atomics.add(team.ctl, GEN, 1)
  Atomics.notify(team.ctl, GEN)
  for (const h of team.helpers) h.terminate?.()
  team.helpers.length = 0
}

/**
 * Run a sweep over rows [0, colourEnd[colours − 1]) in colour order: with the team when it is
 * ready, else in this thread (the same result either way).
 * @param {RowTeam | null} team @param {RowBuffers} B @param {number} job @param {number} colours
 * @param {RowRunner} run
 */
export function runSweep(team, B, job, colours, run) {
  if (
    team !== null &&
    team.error === '' &&
    team.helpers.length > 0 &&
    anyShared(B.colourEnd, colours, team.threads) &&
    syncBuffers(team, B)
  ) {
    const ctl = team.ctl
    team.jobs++
    ctl[COLOURS] = colours
    ctl[THREADS] = team.threads
    Atomics.store(ctl, JOB, job)
    Atomics.add(ctl, GEN, 1)
    Atomics.notify(ctl, GEN)
    try {
      sweepShare(ctl, B, job, colours, 0, team.threads, run, true)
    } catch (e) {
      stopTeam(team, e instanceof Error ? e.message : String(e))
      throw e
    }
    return
  }
  const n = colours > 0 ? B.colourEnd[colours - 1] : 0
  if (n > 0) run(B, job, 0, n)
}

/**
 * Give the helpers the current buffers if they changed; whether the team is ready to run.
 * @param {RowTeam} team @param {RowBuffers} B
 */
function syncBuffers(team, B) {
  const sent = team.sent
  if (
    sent === null ||
    sent.rows !== B.rows ||
    sent.ints !== B.ints ||
    sent.tsp !== B.tsp ||
    sent.vx !== B.vx
  ) {
    // a new version: each helper returns to its event loop (JOB_RELOAD), takes the message, acks
    const ctl = team.ctl
    const v = ++team.version
    Atomics.store(ctl, VERSION, v)
    const msg = { buffers: { ...B }, version: v }
    for (const h of team.helpers) h.postMessage(msg)
    Atomics.store(ctl, JOB, JOB_RELOAD)
    Atomics.add(ctl, GEN, 1)
    Atomics.notify(ctl, GEN)
    team.sent = msg.buffers
    team.ready = false
    // running helpers take it within microseconds to milliseconds; a team still starting takes
    // it when it has started, and this thread sweeps alone until then (the same result)
    if (team.booted) {
      const t0 = Date.now()
      while (!acked(team) && Date.now() - t0 < 1000) {}
    }
  }
  if (!team.ready && acked(team)) team.ready = team.booted = true
  return team.ready
}

/** Whether every helper holds the buffers' last version. @param {RowTeam} team */
function acked(team) {
  for (let i = 1; i <= team.helpers.length; i++) {
    if (Atomics.load(team.ctl, ACK + i) !== team.version) return false
  }
  return true
}

/**
 * One thread's part of a sweep: for each colour its range of the rows, then the barrier.
 * @param {Int32Array} ctl @param {RowBuffers} B @param {number} job @param {number} colours
 * @param {number} t this thread (0: the stepping thread) @param {number} T threads
 * @param {RowRunner} run @param {boolean} stepping whether this thread may not block
 */
export function sweepShare(ctl, B, job, colours, t, T, run, stepping) {
  const ends = B.colourEnd
  let start = 0
  // a barrier between two colours unless both are solo (thread 0 runs those back to back): a
  // colour's rows may touch the bodies any earlier colour wrote
  let last = 0 // the last colour run: 0 none, 1 solo, 2 shared
  for (let c = 0; c < colours; c++) {
    const end = ends[c]
    const len = end - start
    if (len > 0) {
      if (!sharedColour(c, colours, len, T)) {
        // the overflow colour (its rows may share bodies) and small colours: thread 0 alone
        if (last === 2) barrier(ctl, T, stepping)
        if (t === 0) run(B, job, start, end)
        last = 1
      } else {
        if (last !== 0) barrier(ctl, T, stepping)
        const lo = start + Math.floor((len * t) / T),
          hi = start + Math.floor((len * (t + 1)) / T)
        if (hi > lo) run(B, job, lo, hi)
        last = 2
      }
    }
    start = end
  }
  barrier(ctl, T, stepping)
}

/**
 * Whether colour c (len rows) is split across the threads.
 * @param {number} c @param {number} colours @param {number} len @param {number} T
 */
function sharedColour(c, colours, len, T) {
  return c < colours - 1 && len >= T * MIN_SHARE
}

/**
 * Whether any colour of the row order is split across T threads (else a sweep runs in-thread).
 * @param {Int32Array} ends @param {number} colours @param {number} T
 */
function anyShared(ends, colours, T) {
  let start = 0
  for (let c = 0; c < colours - 1; c++) {
    if (sharedColour(c, colours, ends[c] - start, T)) return true
    start = ends[c]
  }
  return false
}

/**
 * A reusable barrier: the last thread to arrive resets the count and opens the next epoch.
 * @param {Int32Array} ctl @param {number} T @param {boolean} stepping
 */
function barrier(ctl, T, stepping) {
  const epoch = Atomics.load(ctl, EPOCH)
  if (Atomics.add(ctl, COUNT, 1) === T - 1) {
    Atomics.store(ctl, COUNT, 0)
    Atomics.add(ctl, EPOCH, 1)
    Atomics.notify(ctl, EPOCH)
    return
  }
  let spins = 0
  let since = 0
  const limit = ctl[SPIN]
  while (Atomics.load(ctl, EPOCH) === epoch) {
    const sleeping = ++spins > limit && (!stepping || CAN_BLOCK)
    if (sleeping) Atomics.wait(ctl, EPOCH, epoch, 100)
    // a helper that died mid-sweep never arrives: the stepping thread gives up after STALL_MS
    // (the clock is read at every sleep, and every 65,536 spins)
    if (stepping && (sleeping || (spins & 0xffff) === 0)) {
      const now = Date.now()
      if (since === 0) since = now
      else if (now - since > STALL_MS) {
        throw new Error(
          `step: parallel solve (settings.workers ${T}): a helper thread did not reach the barrier within ${STALL_MS} ms`,
        )
      }
    }
  }
}

/**
 * A helper's loop: wait for a job, take its share, until told to reload or quit. Returns to the
 * helper's event loop on JOB_RELOAD (the new buffers are the next message) and JOB_QUIT.
 * @param {Int32Array} ctl @param {RowBuffers} B @param {number} index this helper (1..T−1)
 * @param {RowRunner} run @param {number} gen the generation read when the buffers were acked
 * @param {number} version the buffers' version
 * @returns {'reload' | 'quit'}
 */
export function helperLoop(ctl, B, index, run, gen, version) {
  for (;;) {
    let spins = 0
    const limit = Math.min(IDLE_SPINS, ctl[SPIN])
    while (Atomics.load(ctl, GEN) === gen) {
      if (++spins > limit) Atomics.wait(ctl, GEN, gen, 1000)
    }
    gen = Atomics.load(ctl, GEN)
    const job = Atomics.load(ctl, JOB)
    // a reload of the version this helper already holds (its message arrived before the bump
    // that announces it) is not waited for again: there is no message behind it
    if (job === JOB_RELOAD) {
      if (Atomics.load(ctl, VERSION) !== version) return 'reload'
      continue
    }
    if (job === JOB_QUIT) return 'quit'
    sweepShare(ctl, B, job, ctl[COLOURS], index, ctl[THREADS], run, false)
  }
}

/**
 * A helper took the buffers of `version`: whether it should run its loop now (false when a newer
 * version is on its way, as its next message). It reads the job generation before it acks, so
 * no job started after its ack is missed.
 * @param {Int32Array} ctl @param {number} index @param {number} version
 * @returns {number} the job generation to wait past, or −1 when a newer version is coming
 */
export function ackBuffers(ctl, index, version) {
  // the generation first: the stepping thread writes VERSION before it bumps GEN for a reload,
  // so a reload this helper's wait would miss shows here as a newer version
  const gen = Atomics.load(ctl, GEN)
  if (Atomics.load(ctl, VERSION) !== version) return -1
  Atomics.store(ctl, ACK + index, version)
  return gen
}

/**
 * The threads the world's contact solve uses once its helpers have started: 1 for
 * settings.workers 1, without SharedArrayBuffer, or when the helpers failed (team.error says why).
 * The steps before that are solved in-thread, with the same result.
 * @param {import('../world.js').PhysicsWorld} world
 * @returns {Promise<number>}
 */
export function solverThreads(world) {
  checkWorld('solverThreads', world)
  const team = world.resources.contactSolver?.team
  return team ? team.started.then(() => (team.error === '' ? team.threads : 1)) : Promise.resolve(1)
}
