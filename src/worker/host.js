/**
 * The worker side of a Worker-hosted world (docs/architecture.md, "Physics in a Worker"):
 * loads a scene module, steps its world at the fixed dt on its own clock, applies the caller's
 * commands between steps, and publishes every step's poses and events.
 *
 * Scenes are code and functions do not cross a thread boundary, so the worker imports the scene
 * module itself: by default `import(specifier)` (a URL the worker can load), or through the
 * `resolve` a custom worker module gives hostWorld (a bundler then bundles the scenes it imports).
 * The module's default export is the scene; an optional named export `commands` (functions
 * `(world, ...args)`) adds the game's own commands to the library functions a caller may call.
 *
 * A command that the library refuses throws its own message and leaves the world as it was (the
 * API checks a call whole before it writes). A command that passes but breaks the next step (a
 * NaN the guard catches) is undone too: while running, the worker keeps a snapshot from before
 * the tick's first command, restores it when a step throws, rejects those commands with the
 * step's message and the entity it blames, and pauses; a step command restores the snapshot it
 * took before stepping. A failure no command caused pauses the world where it failed, as the
 * in-thread gallery does, and is reported the same way.
 */
import * as lib from '../index.js'
import { applyMinSubsteps, loadSceneAs } from '../scene.js'
import { checkOptions, show } from '../validate.js'
import {
  CALLABLE,
  H_ACC,
  H_AT,
  H_N,
  H_SEQ,
  H_STEP,
  H_TIME,
  H_VERSION,
  HEADER_BYTES,
  INPUT_KEYS,
  LOAD_OPTION_KEYS,
  POSE_STRIDE,
  copyEvents,
  epochMs,
  structureSignature,
  usedIds,
  writePoses,
} from './protocol.js'

/** Wall time of a frame beyond which the worker drops the rest (a stall, a debugger), s. */
const MAX_FRAME = 0.25
/** Wall ms of stepping per tick after which no further step starts (src/loop.js createLoop). */
const BUDGET_MS = 12

/**
 * @typedef {object} Port
 * @property {(msg: any, transfer?: ArrayBuffer[]) => void} post
 * @property {(fn: (msg: any) => void) => void} listen
 */

/**
 * @typedef {object} HostOptions
 * @property {(specifier: string) => unknown} [resolve]  the scene module for a specifier (a
 *   module namespace with a default export, or a scene); default: import(specifier)
 * @property {{ postMessage(message: unknown, transfer?: readonly object[]): void, on?(event: string, fn: (value: never) => void): unknown,
 *   addEventListener?(event: string, fn: (ev: { data: unknown }) => void): void }} [port]  where
 *   the commands come from (default: the worker's own: `self` in a Web Worker, parentPort in Node)
 */

/**
 * Serve a world to the thread that started this worker. Call it once at the top of a worker
 * module (src/worker/worker-entry.js does, for createWorkerWorld's default worker).
 * @param {HostOptions} [options]
 * @returns {Promise<void>} once it listens
 */
export async function hostWorld(options = {}) {
  checkOptions('hostWorld', options, ['resolve', 'port'])
  if (options.resolve !== undefined && typeof options.resolve !== 'function')
    throw new Error(
      `hostWorld: resolve must be a function (specifier) => module, got ${show(options.resolve)}`,
    )
  const port = options.port ? wrapPort(options.port) : await ownPort()
  const host = createHost(port, options.resolve ?? ((s) => import(/* @vite-ignore */ s)))
  port.listen((msg) => {
    receive(host, msg).catch((err) => port.post({ type: 'fatal', message: String(err?.stack ?? err) }))
  })
  port.post({ type: 'ready' })
}

/** @returns {Promise<Port>} */
async function ownPort() {
  const g = /** @type {any} */ (globalThis)
  if (typeof g.WorkerGlobalScope === 'function' && g.self instanceof g.WorkerGlobalScope)
    return wrapPort(g.self)
  const wt = await import(/* @vite-ignore */ ['node', 'worker_threads'].join(':'))
  if (!wt.parentPort) throw new Error('hostWorld: not in a worker (no parentPort); pass options.port')
  return wrapPort(wt.parentPort)
}

/** @param {any} p @returns {Port} */
function wrapPort(p) {
  if (typeof p.postMessage !== 'function')
    throw new Error(`hostWorld: port must have postMessage, got ${show(p)}`)
  return {
    post: (msg, transfer) => p.postMessage(msg, transfer ?? []),
    listen: (fn) => {
      if (typeof p.on === 'function') p.on('message', fn)
      else p.addEventListener('message', (/** @type {MessageEvent} */ e) => fn(e.data))
    },
  }
}

/**
 * The host's state: the world, its clock, what it publishes, the commands waiting for a step.
 * @param {Port} port @param {(s: string) => unknown} resolve
 */
function createHost(port, resolve) {
  return {
    port,
    resolve,
    /** @type {import('../world.js').PhysicsWorld | null} */
    world: null,
    /** @type {import('../scene.js').Scene | null} */
    scene: null,
    /** @type {Record<string, Function>} */
    commands: {},
    paused: true,
    timeScale: 1,
    acc: 0,
    last: 0,
    /** @type {unknown} the pending tick (a number in browsers, a Timeout in Node) */
    timer: /** @type {unknown} */ (null),
    events: true,
    metrics: false,
    syncEvery: 0,
    sinceSync: 0,
    /** @type {string[]} world.resources keys sent with every frame */
    resources: /** @type {string[]} */ ([]),
    signature: '',
    version: 0,
    /** @type {SharedArrayBuffer | null} */
    sab: null,
    wantShared: false,
    /** @type {ArrayBuffer[]} pose buffers the main thread gave back */
    pool: /** @type {ArrayBuffer[]} */ ([]),
    /** commands applied while running, answered after the next step */
    /** @type {{ id: number, value: unknown }[]} */
    awaiting: [],
    /** @type {unknown} the world before `awaiting`'s commands */
    checkpoint: null,
    /** @type {{ stepCount: number, events: unknown }[]} */
    steps: [],
    stepMs: 0,
  }
}

/** @typedef {ReturnType<typeof createHost>} Host */

/** @param {Host} H @param {number} id @param {unknown} value */
function reply(H, id, value) {
  H.port.post({ type: 'reply', id, ok: true, value })
}

/** @param {Host} H @param {number} id @param {unknown} err */
function fail(H, id, err) {
  H.port.post({ type: 'reply', id, ok: false, ...errorInfo(H, err) })
}

/** @param {Host} H @param {unknown} err @returns {{ message: string, entity: number }} */
function errorInfo(H, err) {
  const message = String(/** @type {any} */ (err)?.message ?? err)
  const w = H.world
  return { message, entity: w?.failed ? w.failedEntity : 0 }
}

/**
 * The world, or the error a command before load gets.
 * @param {Host} H
 */
function world(H) {
  if (!H.world) throw new Error('WorkerWorld: no scene is loaded')
  return H.world
}

/** @param {Host} H @param {import('../world.js').PhysicsWorld} w */
function replaceWorld(H, w) {
  H.world = w
  H.signature = ''
  H.checkpoint = null
  ensureShared(H)
}

/** @param {Host} H */
function ensureShared(H) {
  const w = H.world
  if (!w || !H.wantShared) return
  const bytes = HEADER_BYTES + 8 * POSE_STRIDE * w.settings.capacity
  if (H.sab && H.sab.byteLength === bytes) return
  H.sab = new SharedArrayBuffer(bytes)
}

/**
 * Step once, keeping the step's events. Throws what step throws.
 * @param {Host} H
 */
function stepOnce(H) {
  const w = world(H)
  lib.step(w)
  H.sinceSync++
  if (H.events) H.steps.push({ stepCount: w.stepCount, events: copyEvents(w.events) })
}

/**
 * Send the latest poses (shared block or a transferred copy), the steps' events since the last
 * frame and, when the structure changed (or syncEvery steps passed), a snapshot for the mirror.
 * @param {Host} H
 * @param {boolean} [forceSnapshot]
 */
function publish(H, forceSnapshot = false) {
  const w = H.world
  if (!w) return
  const sig = structureSignature(w)
  const resync = forceSnapshot || sig !== H.signature || (H.syncEvery > 0 && H.sinceSync >= H.syncEvery)
  /** @type {unknown} */
  let snap
  if (resync) {
    H.signature = sig
    H.sinceSync = 0
    H.version++
    snap = lib.snapshot(w)
  }
  const n = usedIds(w)
  const at = epochMs()
  /** @type {ArrayBuffer[]} */
  const transfer = []
  /** @type {Float64Array | null} */
  let poses = null
  if (H.sab) {
    const head = new Int32Array(H.sab, 0, 2)
    const meta = new Float64Array(H.sab, 0, HEADER_BYTES / 8)
    Atomics.add(head, H_SEQ, 1)
    meta[H_STEP] = w.stepCount
    meta[H_TIME] = w.time
    meta[H_ACC] = H.acc
    meta[H_AT] = at
    meta[H_N] = n
    writePoses(w, new Float64Array(H.sab, HEADER_BYTES), n, w.settings.capacity)
    Atomics.store(head, H_VERSION, H.version)
    Atomics.add(head, H_SEQ, 1)
  } else {
    const need = n * POSE_STRIDE
    const k = H.pool.findIndex((b) => b.byteLength >= need * 8)
    const buf = k >= 0 ? H.pool.splice(k, 1)[0] : new ArrayBuffer(need * 8)
    poses = new Float64Array(buf, 0, need)
    writePoses(w, poses, n, n)
    transfer.push(buf)
  }
  /** @type {Record<string, unknown> | null} */
  let metrics = null
  if (H.metrics && H.scene?.metrics) {
    try {
      metrics = H.scene.metrics(w)
    } catch {
      metrics = null
    }
  }
  /** @type {Record<string, unknown> | null} */
  let resources = null
  if (H.resources.length > 0) {
    resources = {}
    const R = /** @type {Record<string, unknown>} */ (w.resources)
    for (const k of H.resources) resources[k] = R[k]
  }
  H.port.post(
    {
      type: 'frame',
      version: H.version,
      stepCount: w.stepCount,
      time: w.time,
      acc: H.acc,
      at,
      n,
      paused: H.paused,
      timeScale: H.timeScale,
      stepMs: H.stepMs,
      steps: H.steps,
      poses,
      shared: H.sab,
      snapshot: snap,
      metrics,
      resources,
    },
    transfer,
  )
  H.steps = []
}

/**
 * A step threw: undo the commands that led to it (if any), pause, report.
 * @param {Host} H
 * @param {unknown} err
 * @returns {{ message: string, entity: number }}
 */
function stepFailed(H, err) {
  const info = errorInfo(H, err)
  let undone = false
  if (H.checkpoint !== null) {
    const sc = /** @type {import('../scene.js').Scene} */ (H.scene)
    const systems = /** @type {import('../pipeline.js').Pipeline} */ (world(H).pipeline).systems
    try {
      replaceWorld(H, lib.restore(/** @type {any} */ (H.checkpoint), { scene: sc, systems }))
      undone = true
    } catch {
      // a checkpoint the world had already broken (a NaN no step had run on yet) cannot be
      // restored: the world stays where it failed, as an in-thread one would
    }
  }
  for (const a of H.awaiting) H.port.post({ type: 'reply', id: a.id, ok: false, ...info })
  H.awaiting = []
  H.checkpoint = null
  pause(H)
  H.steps = []
  H.port.post({ type: 'error', ...info, undone })
  publish(H, true)
  return info
}

/** @param {Host} H */
function pause(H) {
  H.paused = true
  if (H.timer !== null) clearTimeout(/** @type {any} */ (H.timer))
  H.timer = null
  for (const a of H.awaiting) reply(H, a.id, a.value)
  H.awaiting = []
}

/** @param {Host} H */
function play(H) {
  if (!H.paused) return
  H.paused = false
  H.last = epochMs()
  H.acc = 0
  schedule(H, 0)
}

/** @param {Host} H @param {number} ms */
function schedule(H, ms) {
  if (H.timer !== null) clearTimeout(/** @type {any} */ (H.timer))
  H.timer = setTimeout(() => tick(H), ms)
}

/**
 * The worker's own clock: whole fixed steps for the wall time that passed (src/loop.js).
 * @param {Host} H
 */
function tick(H) {
  H.timer = null
  if (H.paused || !H.world) return
  const dt = H.world.settings.dt
  const now = epochMs()
  H.acc += Math.min((now - H.last) / 1000, MAX_FRAME) * H.timeScale
  H.last = now
  let steps = 0
  const t0 = performance.now()
  try {
    while (H.acc >= dt && (steps === 0 || performance.now() - t0 < BUDGET_MS)) {
      stepOnce(H)
      H.acc -= dt
      steps++
    }
  } catch (err) {
    stepFailed(H, err)
    return
  }
  if (H.acc >= dt) H.acc = 0 // over budget: the rest is dropped, never run later
  if (steps > 0) {
    H.stepMs = (performance.now() - t0) / steps
    for (const a of H.awaiting) reply(H, a.id, a.value)
    H.awaiting = []
    H.checkpoint = null
    publish(H)
  }
  schedule(H, Math.max(1, ((dt - H.acc) / H.timeScale) * 1000))
}

/** @param {Host} H @param {any} m */
async function load(H, m) {
  checkOptions('createWorkerWorld', m.options, LOAD_OPTION_KEYS)
  const o = m.options
  const mod = /** @type {any} */ (await H.resolve(o.scene))
  const scene = mod?.default ?? mod
  if (!scene || typeof scene.setup !== 'function' || typeof scene.id !== 'string')
    throw new Error(
      `createWorkerWorld: scene '${o.scene}' must be a module whose default export is a scene (defineScene), got ${show(scene)}`,
    )
  const commands = mod?.commands ?? {}
  if (typeof commands !== 'object' || !Object.values(commands).every((f) => typeof f === 'function'))
    throw new Error(`createWorkerWorld: scene module '${o.scene}': commands must be an object of functions`)
  const w = loadSceneAs('createWorkerWorld', scene, { params: o.params, settings: o.settings })
  applyMinSubsteps(w)
  pause(H)
  H.scene = scene
  H.commands = commands
  H.events = o.events !== false
  H.metrics = o.metrics === true
  H.syncEvery = Number.isInteger(o.syncEvery) && o.syncEvery > 0 ? o.syncEvery : 0
  H.resources = Array.isArray(o.resources) ? o.resources.map(String) : []
  H.wantShared = o.shared === true && typeof SharedArrayBuffer === 'function'
  replaceWorld(H, w)
  publish(H, true)
  if (o.paused !== true) play(H)
  return {
    sceneId: scene.id,
    dt: w.settings.dt,
    substeps: w.settings.substeps,
    capacity: w.settings.capacity,
    shared: H.sab !== null,
    commands: Object.keys(commands),
  }
}

/** @param {Host} H @param {string} fn @param {unknown[]} args */
function call(H, fn, args) {
  const w = world(H)
  if (!Array.isArray(args))
    throw new Error(`WorkerWorld.call(${fn}): args must be an array, got ${show(args)}`)
  const f = CALLABLE.includes(fn) ? /** @type {any} */ (lib)[fn] : H.commands[fn]
  if (typeof f !== 'function')
    throw new Error(
      `WorkerWorld.call: unknown function '${String(fn)}'; callable are the library's ${CALLABLE.join(', ')}` +
        `${Object.keys(H.commands).length ? ` and the scene's ${Object.keys(H.commands).join(', ')}` : ''}`,
    )
  return f(w, ...args)
}

/**
 * world.input from the caller's plain copy, checked whole before it is written. @param {any} v
 * @param {Host} H
 */
function input(H, v) {
  const w = world(H)
  const W = 'WorkerWorld.input'
  checkOptions(W, v, /** @type {any} */ (INPUT_KEYS), 'input')
  for (const k of ['pointerX', 'pointerY', 'pointerPx', 'pointerPy']) {
    if (v[k] !== undefined && !(typeof v[k] === 'number' && Number.isFinite(v[k])))
      throw new Error(`${W}: ${k} must be a finite number, got ${show(v[k])}`)
  }
  if (v.pointerDown !== undefined && typeof v.pointerDown !== 'boolean')
    throw new Error(`${W}: pointerDown must be true or false, got ${show(v.pointerDown)}`)
  if (v.dragTarget !== undefined && v.dragTarget !== 0 && !lib.isAlive(w, v.dragTarget))
    throw new Error(`${W}: dragTarget must be 0 or a live body, got ${show(v.dragTarget)}`)
  for (const k of ['keys', 'taps']) {
    if (
      v[k] !== undefined &&
      !(Array.isArray(v[k]) && v[k].every((/** @type {unknown} */ s) => typeof s === 'string'))
    )
      throw new Error(`${W}: ${k} must be an array of KeyboardEvent.code strings, got ${show(v[k])}`)
  }
  const inp = w.input
  for (const k of ['pointerX', 'pointerY', 'pointerPx', 'pointerPy', 'pointerDown', 'dragTarget'])
    if (v[k] !== undefined) /** @type {any} */ (inp)[k] = v[k]
  if (v.keys) inp.keys = new Set(v.keys)
  // taps accumulate until the next step reads them (src/actions.js)
  for (const t of v.taps ?? []) inp.taps.add(t)
}

/**
 * Exactly n steps, paused; a step that throws is undone with the commands before it.
 * @param {Host} H
 * @param {number} id @param {unknown} n
 */
function stepCommand(H, id, n) {
  const w = world(H)
  if (!(Number.isInteger(n) && /** @type {number} */ (n) >= 0))
    throw new Error(`WorkerWorld.step: count must be an integer >= 0, got ${show(n)}`)
  pause(H)
  if (H.checkpoint === null) H.checkpoint = lib.snapshot(w)
  try {
    for (let i = 0; i < /** @type {number} */ (n); i++) stepOnce(H)
  } catch (err) {
    // the world is back where the step command (or the commands before it) found it
    H.port.post({ type: 'reply', id, ok: false, ...stepFailed(H, err) })
    return
  }
  H.checkpoint = null
  H.acc = 0
  publish(H)
  reply(H, id, w.stepCount)
}

/**
 * One command from the caller.
 * @param {Host} H
 * @param {any} m
 */
async function receive(H, m) {
  if (m?.type === 'recycle') {
    if (H.pool.length < 3 && m.buffer instanceof ArrayBuffer) H.pool.push(m.buffer)
    return
  }
  const id = m?.id
  try {
    switch (m?.type) {
      case 'load':
        reply(H, id, await load(H, m))
        return
      case 'call': {
        // the world before the first command since the last good step: a step these commands
        // break is undone to it
        if (H.checkpoint === null) H.checkpoint = lib.snapshot(world(H))
        const value = call(H, m.fn, m.args)
        // while running, the answer waits for the next step, so a command that breaks it is
        // refused; paused, it is answered now (the step command that fails says so)
        if (!H.paused) H.awaiting.push({ id, value })
        else {
          publish(H)
          reply(H, id, value)
        }
        return
      }
      case 'input':
        input(H, m.input)
        reply(H, id, null)
        return
      case 'play':
        world(H)
        play(H)
        reply(H, id, null)
        return
      case 'pause':
        world(H)
        pause(H)
        publish(H)
        reply(H, id, null)
        return
      case 'step':
        stepCommand(H, id, m.count)
        return
      case 'timeScale': {
        const s = m.value
        if (!(typeof s === 'number' && s > 0 && s <= 64))
          throw new Error(`WorkerWorld.setTimeScale: scale must be a number in (0, 64], got ${show(s)}`)
        H.timeScale = s
        reply(H, id, null)
        return
      }
      case 'reload': {
        const sc = H.scene
        if (!sc) throw new Error('WorkerWorld: no scene is loaded')
        const o = m.options ?? {}
        checkOptions('WorkerWorld.reload', o, ['params', 'settings'])
        const w = loadSceneAs('WorkerWorld.reload', sc, { params: o.params, settings: o.settings })
        applyMinSubsteps(w)
        const wasPaused = H.paused
        pause(H)
        replaceWorld(H, w)
        publish(H, true)
        if (!wasPaused) play(H)
        reply(H, id, null)
        return
      }
      case 'snapshot':
        reply(H, id, lib.snapshot(world(H)))
        return
      case 'restore': {
        const sc = /** @type {import('../scene.js').Scene} */ (H.scene)
        const systems = /** @type {import('../pipeline.js').Pipeline} */ (world(H).pipeline).systems
        const w = lib.restore(m.snapshot, { scene: sc, systems })
        const wasPaused = H.paused
        pause(H)
        replaceWorld(H, w)
        publish(H, true)
        if (!wasPaused) play(H)
        reply(H, id, w.stepCount)
        return
      }
      default:
        throw new Error(`WorkerWorld: unknown message type ${show(m?.type)}`)
    }
  } catch (err) {
    fail(H, id, err)
  }
}
