/**
 * The main-thread side of a Worker-hosted world (docs/architecture.md, "Physics in a Worker").
 *
 * createWorkerWorld starts a worker (a Web Worker in the browser, worker_threads in Node) that
 * loads the scene module and steps it at the fixed dt on its own clock. The caller sends
 * commands (the library's functions by name, input, pause, step, reload, snapshot and restore)
 * and gets a promise for each, rejected with the library's own message. Poses come back every
 * step: on a SharedArrayBuffer where the page is cross-origin isolated (and always in Node), else
 * as a transferred copy; `alpha()` says how far the wall clock is between the last two steps.
 * Every step's events arrive as data (onStep). Queries are asynchronous: a round trip answered
 * between two steps against the worker's current world.
 */
import { checkOptions, show } from '../validate.js'
import {
  H_ACC,
  H_AT,
  H_N,
  H_SEQ,
  H_STEP,
  H_TIME,
  H_VERSION,
  HEADER_BYTES,
  LOAD_OPTION_KEYS,
  POSE_FIELDS,
  readPoses,
} from './protocol.js'

/** the default worker module, resolved from this file (not written inline: see defaultWorker) */
const ENTRY = './worker-entry.js'

/**
 * @typedef {object} WorkerWorldOptions
 * @property {string | { href: string }} scene  the scene module: a URL or specifier the worker imports (its
 *   default export is the scene; a named export `commands` adds the game's own commands), or a
 *   name the custom worker's resolve knows
 * @property {Record<string, unknown>} [params]   the scene's parameters
 * @property {Partial<import('../settings.js').WorldSettings>} [settings]
 * @property {boolean} [paused]   start paused (default false: the worker steps in real time)
 * @property {boolean} [shared]   poses on a SharedArrayBuffer (default: where the page is
 *   cross-origin isolated; always in Node); false: a transferred copy per step
 * @property {boolean} [events]   copy every step's events (default true)
 * @property {boolean} [metrics]  the scene's metrics with every frame (default false)
 * @property {number} [syncEvery] also send a snapshot for a mirror every this many steps
 *   (default 0: only when bodies are spawned or removed)
 * @property {readonly string[]} [resources]  world.resources keys sent (structured-cloned) with
 *   every frame: a game's score, lives, aim, for a mirror's draw and camera hooks
 * @property {WorkerLike} [worker]  a worker that runs hostWorld (a Web Worker or a worker_threads
 *   Worker); default: this library's own, which imports the scene by its specifier
 */

/**
 * A Web Worker or a worker_threads Worker (what createWorkerWorld talks to).
 * @typedef {{ postMessage(message: unknown, transfer?: readonly object[]): void, terminate(): unknown }
 *   & ({ on(event: string, fn: (value: never) => void): unknown } | { addEventListener(event: string, fn: (ev: { data: unknown }) => void): void })} WorkerLike
 */

/**
 * @typedef {object} StepEvents  one step's events, as data (the shape of world.events)
 * @property {number} stepCount
 * @property {import('../collision/events.js').Events} events
 */

/**
 * Poses of ids 0..n−1 after the last step the main thread has seen (and from before it: prev*).
 * @typedef {object} Poses
 * @property {number} n @property {number} stepCount @property {number} time @property {number} version
 * @property {Float64Array} prevX @property {Float64Array} prevY @property {Float64Array} prevAngle
 * @property {Float64Array} x @property {Float64Array} y @property {Float64Array} angle
 * @property {Float64Array} vx @property {Float64Array} vy @property {Float64Array} w
 * @property {Float64Array} visible @property {Float64Array} alpha @property {Float64Array} tint  Renderable's
 */

/**
 * An error from the worker: the library's message, and the entity it blames (0: none).
 * @typedef {Error & { entity: number }} WorkerError
 */

/**
 * @typedef {object} WorkerWorld
 * @property {{ sceneId: string, dt: number, substeps: number, capacity: number, shared: boolean, commands: string[] }} info
 * @property {boolean} shared  poses arrive on a SharedArrayBuffer
 * @property {number} stepCount  of the last frame received
 * @property {number} time       simulated s of the last frame received
 * @property {boolean} paused
 * @property {number} stepMs     the worker's wall ms per step, last tick
 * @property {Record<string, number | string | boolean> | null} metrics  the scene's metrics (with options.metrics)
 * @property {Record<string, unknown>} resources  the latest copy of options.resources' entries
 * @property {number} frames  frames received (each carries the resources)
 * @property {WorkerError | null} error  the last failure the worker reported
 * @property {{ version: number, snapshot: unknown }} structure  the latest snapshot the worker
 *   sent (at load, after spawns and removals): what a mirror world is rebuilt from
 * @property {<R = unknown>(fn: string, ...args: unknown[]) => Promise<R>} call  run a library function (or a
 *   scene command) on the worker's world: call('spawnCircle', { x, y, radius }) → the id
 * @property {(e: number) => Promise<unknown>} remove  removeBody
 * @property {(input: Partial<{ pointerX: number, pointerY: number, pointerPx: number, pointerPy: number, pointerDown: boolean, dragTarget: number, keys: string[], taps: string[] }>) => Promise<void>} input
 *   world.input: held keys, taps, the pointer and the body it drags
 * @property {() => Promise<void>} play
 * @property {() => Promise<void>} pause
 * @property {(count?: number) => Promise<number>} step  exactly count dt (pauses); the step count after
 * @property {(scale: number) => Promise<void>} setTimeScale
 * @property {(options?: { params?: Record<string, unknown>, settings?: Partial<import('../settings.js').WorldSettings> }) => Promise<void>} reload
 *   the scene again with these parameters
 * @property {() => Promise<unknown>} snapshot  the library's snapshot (plain data)
 * @property {(snap: unknown) => Promise<number>} restore  the step count restored
 * @property {() => Poses} poses  a copy of the latest poses
 * @property {(world: import('../world.js').PhysicsWorld, version: number) => boolean} readPoses
 *   write the latest poses into a world whose ids are the worker's as of structure `version`
 *   (a mirror); false (nothing written) when the worker's structure has moved on
 * @property {(now?: number) => number} alpha  how far the wall clock is between the last two steps, 0..1
 * @property {(fn: (step: StepEvents) => void) => () => void} onStep  every step's events, in order
 * @property {(fn: (err: WorkerError) => void) => () => void} onError  a step failed (NaN guard, a system threw)
 * @property {() => Promise<void>} terminate
 */

/**
 * Start a world in a worker and load the scene there.
 * @param {WorkerWorldOptions} options
 * @returns {Promise<WorkerWorld>} once the scene is loaded (rejected with the load's error)
 */
export async function createWorkerWorld(options) {
  const W = 'createWorkerWorld'
  checkOptions(W, options, [...LOAD_OPTION_KEYS, 'worker'])
  const given = /** @type {unknown} */ (options.scene)
  const scene = given instanceof URL ? given.href : given
  if (typeof scene !== 'string' || scene === '')
    throw new Error(`${W}: scene must be a module URL or specifier, got ${show(options.scene)}`)
  for (const k of /** @type {const} */ (['paused', 'shared', 'events', 'metrics'])) {
    if (options[k] !== undefined && typeof options[k] !== 'boolean')
      throw new Error(`${W}: ${k} must be true or false, got ${show(options[k])}`)
  }
  const se = options.syncEvery
  if (se !== undefined && !(Number.isInteger(se) && se >= 0))
    throw new Error(`${W}: syncEvery must be an integer >= 0, got ${show(se)}`)
  const res = options.resources
  if (res !== undefined && !(Array.isArray(res) && res.every((k) => typeof k === 'string' && k !== '')))
    throw new Error(`${W}: resources must be an array of world.resources keys, got ${show(res)}`)
  const g = /** @type {any} */ (globalThis)
  const shared =
    options.shared ?? (typeof SharedArrayBuffer === 'function' && g.crossOriginIsolated !== false)
  const worker = options.worker ?? (await defaultWorker())
  const ww = connect(worker)
  await ww.ready
  /** @type {Record<string, unknown>} */
  const load = { scene, shared }
  for (const k of /** @type {const} */ ([
    'params',
    'settings',
    'paused',
    'events',
    'metrics',
    'syncEvery',
    'resources',
  ]))
    if (options[k] !== undefined) load[k] = options[k]
  try {
    ww.api.info = await ww.send({ type: 'load', options: load })
  } catch (err) {
    await ww.api.terminate()
    throw err
  }
  ww.api.shared = ww.api.info.shared
  return ww.api
}

/** @returns {Promise<any>} */
async function defaultWorker() {
  if (typeof Worker === 'function') {
    // written inline so that bundlers (Vite, webpack) see the pattern and bundle the worker
    return new Worker(new URL('./worker-entry.js', import.meta.url), { type: 'module' })
  }
  const wt = await import(/* @vite-ignore */ ['node', 'worker_threads'].join(':'))
  return new wt.Worker(new URL(ENTRY, import.meta.url))
}

/**
 * @param {any} worker
 */
function connect(worker) {
  const node = typeof worker.on === 'function'
  /** @type {(msg: any, transfer?: ArrayBuffer[]) => void} */
  const post = (msg, transfer) => worker.postMessage(msg, transfer ?? [])
  /** @type {Map<number, { resolve: (v: any) => void, reject: (e: unknown) => void }>} */
  const pending = new Map()
  let nextId = 1
  /** @type {((s: StepEvents) => void)[]} */
  const stepFns = []
  /** @type {((e: WorkerError) => void)[]} */
  const errorFns = []
  /** @type {(v?: unknown) => void} */
  let ready = () => {}
  /** @type {(e: unknown) => void} */
  let notReady = () => {}
  const readyP = new Promise((res, rej) => {
    ready = res
    notReady = rej
  })
  const F = frameState()

  /** @param {any} msg @returns {Promise<any>} */
  function send(msg) {
    if (F.terminated) return Promise.reject(new Error('WorkerWorld: the worker was terminated'))
    const id = nextId++
    return new Promise((resolve, reject) => {
      pending.set(id, { resolve, reject })
      post({ ...msg, id })
    })
  }

  /** @type {WorkerWorld} */
  const api = {
    info: { sceneId: '', dt: 0, substeps: 0, capacity: 0, shared: false, commands: [] },
    shared: false,
    stepCount: 0,
    time: 0,
    paused: true,
    stepMs: 0,
    metrics: null,
    resources: {},
    frames: 0,
    error: null,
    structure: { version: 0, snapshot: null },
    call: (fn, ...args) => send({ type: 'call', fn, args }),
    remove: (e) => send({ type: 'call', fn: 'removeBody', args: [e] }),
    input: (input) => send({ type: 'input', input }),
    play: () => send({ type: 'play' }),
    pause: () => send({ type: 'pause' }),
    step: (count = 1) => send({ type: 'step', count }),
    setTimeScale: (value) => send({ type: 'timeScale', value }),
    reload: (options = {}) => send({ type: 'reload', options }),
    snapshot: () => send({ type: 'snapshot' }),
    restore: (snapshot) => send({ type: 'restore', snapshot }),
    poses() {
      /** @type {any} */
      const out = { n: 0, stepCount: F.stepCount, time: F.time, version: F.version }
      /** @param {Float64Array} data @param {number} n @param {number} block */
      const copy = (data, n, block) => {
        out.n = n
        POSE_FIELDS.forEach((f, k) => {
          out[f] = data.slice(k * block, k * block + n)
        })
      }
      if (F.sab) readShared(C, copy)
      else if (F.poses) copy(F.poses, F.n, F.n)
      out.stepCount = F.stepCount
      out.time = F.time
      return out
    },
    readPoses(world, version) {
      if (F.sab) return readShared(C, (data, n, block) => readPoses(data, n, block, world), version)
      if (!F.poses || F.version !== version) return false
      readPoses(F.poses, F.n, F.n, world)
      return true
    },
    alpha(now = performance.timeOrigin + performance.now()) {
      if (F.paused) return 1
      const a = (F.acc + ((now - F.at) / 1000) * F.timeScale) / F.dt
      return a < 0 ? 0 : a > 1 ? 1 : a
    },
    onStep(fn) {
      stepFns.push(fn)
      return () => stepFns.splice(stepFns.indexOf(fn), 1)
    },
    onError(fn) {
      errorFns.push(fn)
      return () => errorFns.splice(errorFns.indexOf(fn), 1)
    },
    async terminate() {
      if (F.terminated) return
      F.terminated = true
      const err = new Error('WorkerWorld: the worker was terminated')
      for (const p of pending.values()) p.reject(err)
      pending.clear()
      await worker.terminate()
    },
  }

  /** @type {Connection} */
  const C = { F, api, pending, stepFns, errorFns, post, ready, notReady }
  if (node) {
    worker.on('message', (/** @type {any} */ m) => receive(C, m))
    worker.on('error', (/** @type {unknown} */ e) => receive(C, { type: 'fatal', message: String(e) }))
  } else {
    worker.addEventListener('message', (/** @type {MessageEvent} */ e) => receive(C, e.data))
    worker.addEventListener('error', (/** @type {ErrorEvent} */ e) => {
      e.preventDefault?.()
      receive(C, { type: 'fatal', message: e.message ?? String(e) })
    })
  }
  return { api, send, ready: readyP }
}

/**
 * What the message handlers share with the WorkerWorld they serve.
 * @typedef {{ F: FrameState, api: WorkerWorld, pending: Map<number, { resolve: (v: any) => void, reject: (e: unknown) => void }>,
 *   stepFns: ((s: StepEvents) => void)[], errorFns: ((e: WorkerError) => void)[],
 *   post: (msg: any, transfer?: ArrayBuffer[]) => void, ready: (v?: unknown) => void, notReady: (e: unknown) => void }} Connection
 */

/** The latest frame's meta and pose buffers, as the main thread last saw them. */
function frameState() {
  return {
    version: 0,
    stepCount: 0,
    time: 0,
    acc: 0,
    at: 0,
    n: 0,
    paused: true,
    timeScale: 1,
    dt: 1 / 60,
    /** @type {Float64Array<ArrayBuffer> | null} the last transferred copy */
    poses: null,
    /** @type {SharedArrayBuffer | null} */
    sab: null,
    capacity: 0,
    terminated: false,
  }
}

/** @typedef {ReturnType<typeof frameState>} FrameState */

/** @param {string} message @param {number} entity @returns {WorkerError} */
function workerError(message, entity) {
  return Object.assign(new Error(message), { entity })
}

/** A message from the worker. @param {Connection} C @param {any} m */
function receive(C, m) {
  switch (m?.type) {
    case 'ready':
      C.ready()
      return
    case 'reply': {
      const p = C.pending.get(m.id)
      if (!p) return
      C.pending.delete(m.id)
      if (m.ok) p.resolve(m.value)
      else p.reject(workerError(m.message, m.entity))
      return
    }
    case 'frame':
      frame(C, m)
      return
    case 'error': {
      const err = workerError(m.message, m.entity)
      C.api.error = err
      for (const fn of C.errorFns) fn(err)
      return
    }
    case 'fatal': {
      const err = workerError(`WorkerWorld: the worker failed: ${m.message}`, 0)
      C.api.error = err
      for (const p of C.pending.values()) p.reject(err)
      C.pending.clear()
      C.notReady(err)
      return
    }
  }
}

/** A published frame: poses, events, the structure's snapshot. @param {Connection} C @param {any} m */
function frame(C, m) {
  if (m.snapshot !== undefined) C.api.structure = { version: m.version, snapshot: m.snapshot }
  C.F.version = m.version
  C.F.stepCount = m.stepCount
  C.F.time = m.time
  C.F.acc = m.acc
  C.F.at = m.at
  C.F.n = m.n
  C.F.paused = m.paused
  C.F.timeScale = m.timeScale
  if (m.snapshot !== undefined) C.F.dt = /** @type {any} */ (m.snapshot).settings.dt
  if (m.shared) {
    C.F.sab = m.shared
    C.F.capacity = (m.shared.byteLength - HEADER_BYTES) / (8 * POSE_FIELDS.length)
  }
  if (m.poses) {
    // the previous copy goes back to the worker's pool
    if (C.F.poses && !C.F.terminated)
      C.post({ type: 'recycle', buffer: C.F.poses.buffer }, [C.F.poses.buffer])
    C.F.poses = m.poses
  }
  C.api.stepCount = m.stepCount
  C.api.time = m.time
  C.api.paused = m.paused
  C.api.stepMs = m.stepMs
  if (m.metrics) C.api.metrics = m.metrics
  if (m.resources) C.api.resources = m.resources
  C.api.frames++
  for (const s of m.steps) for (const fn of C.stepFns) fn(s)
}

/**
 * The shared block's header, read between two equal even sequence numbers; null when the
 * worker kept writing (the caller keeps what it had).
 * @param {(data: Float64Array, n: number, block: number) => void} read
 * @param {Connection} C
 * @param {number} [version] only this structure version
 */
function readShared(C, read, version) {
  const sab = /** @type {SharedArrayBuffer} */ (C.F.sab)
  const head = new Int32Array(sab, 0, 2)
  const meta = new Float64Array(sab, 0, HEADER_BYTES / 8)
  const data = new Float64Array(sab, HEADER_BYTES)
  for (let tries = 0; tries < 8; tries++) {
    const s1 = Atomics.load(head, H_SEQ)
    if ((s1 & 1) === 1) continue
    if (version !== undefined && Atomics.load(head, H_VERSION) !== version) return false
    const n = meta[H_N],
      stepCount = meta[H_STEP],
      time = meta[H_TIME],
      acc = meta[H_ACC],
      at = meta[H_AT]
    read(data, n, C.F.capacity)
    if (Atomics.load(head, H_SEQ) !== s1) continue
    C.F.n = n
    C.F.stepCount = stepCount
    C.F.time = time
    C.F.acc = acc
    C.F.at = at
    C.api.stepCount = stepCount
    C.api.time = time
    return true
  }
  return false
}
