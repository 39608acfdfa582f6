/**
 * Worker mode of the gallery (`#/<scene>?worker=1`, or the panel's "physics in a worker"): the
 * scene steps in a Web Worker (src/worker/, bitphys/worker) and the main thread only draws a
 * mirror of it (src/worker/mirror.js) whose poses the worker writes every step. The gallery's
 * input (held keys, taps, the pointer and the body it drags) goes to the worker every frame.
 *
 * Only the scenes in WORKER_SCENES run this way. The others keep state the main thread would
 * have to draw but the mirror is not sent (what their own systems keep besides poses and the
 * world.resources entries listed here: the maze's joystick and board, the pendulums' ghosts and
 * traces, the ropes' and mechanisms' joint readouts), or were not checked in Worker mode; the
 * toggle says so for them.
 */
import { createMirror } from '../worker/mirror.js'
import { createWorkerWorld } from '../worker/client.js'

/**
 * Scene ids that run in Worker mode, and the world.resources entries their draw and camera hooks
 * read, sent with every frame: a game's score, lives and aim (src/worker/client.js `resources`).
 * @type {Readonly<Record<string, readonly string[]>>}
 */
export const WORKER_SCENES = Object.freeze({
  rain: [],
  pyramid: [],
  platformer: ['platformer'],
  slingshot: ['slingshot'],
})

/**
 * Does the location ask for Worker mode (`?worker=1` after the scene's hash), and may poses use
 * shared memory (`&shared=0` forces the transferred copies)?
 * @param {string} hash
 * @returns {{ worker: boolean, shared: boolean }}
 */
export function workerFlags(hash) {
  const q = new URLSearchParams(hash.split('?')[1] ?? '')
  return { worker: q.get('worker') === '1', shared: q.get('shared') !== '0' }
}

/**
 * @param {string} id
 * @returns {boolean}
 */
export function runsInWorker(id) {
  return Object.hasOwn(WORKER_SCENES, id)
}

/**
 * Start `scene` in a worker and a mirror of it for drawing.
 * @param {import('../scene.js').Scene} scene
 * @param {{ params: Record<string, unknown>, settings: Record<string, unknown>, systems: readonly import('../pipeline.js').System[],
 *   paused: boolean, timeScale: number, shared: boolean, onWorld: (world: import('../world.js').PhysicsWorld) => void }} o
 *   systems: the main thread's (render, debug draw); onWorld: the mirror was rebuilt
 */
export async function startInWorker(scene, o) {
  const worker = new Worker(new URL('./physics-worker.js', import.meta.url), { type: 'module' })
  const ww = await createWorkerWorld({
    scene: scene.id,
    params: o.params,
    settings: o.settings,
    paused: o.paused,
    shared: o.shared && globalThis.crossOriginIsolated === true,
    metrics: true,
    resources: WORKER_SCENES[scene.id] ?? [],
    worker,
  })
  if (o.timeScale !== 1) await ww.setTimeScale(o.timeScale)
  // the HUD and plots read the worker's metrics (the mirror's resources and contacts are not
  // kept step by step)
  const shown = Object.freeze({ ...scene, metrics: () => ww.metrics ?? {} })
  const mirror = createMirror(ww, shown, { systems: o.systems, onRebuild: o.onWorld })
  let paused = o.paused
  let timeScale = o.timeScale
  let seen = ww.stepCount
  /** @type {unknown} */
  let reported = null
  const loop = {
    ww,
    get world() {
      return mirror.world
    },
    get paused() {
      return paused
    },
    set paused(v) {
      if (v === paused) return
      paused = v
      ;(v ? ww.pause() : ww.play()).catch(() => {})
    },
    get timeScale() {
      return timeScale
    },
    set timeScale(v) {
      timeScale = v
      ww.setTimeScale(v).catch(() => {})
    },
    alpha: 1,
    accumulator: 0,
    lastStepMs: 0,
    lastSteps: 0,
    lastDropped: 0,
    dropped: 0,
    /** Send this frame's input, take the worker's latest poses; no stepping here. */
    advance() {
      if (ww.error && ww.error !== reported) {
        reported = ww.error
        paused = true
        throw ww.error
      }
      const inp = mirror.world.input
      ww.input({
        pointerX: inp.pointerX,
        pointerY: inp.pointerY,
        pointerPx: inp.pointerPx,
        pointerPy: inp.pointerPy,
        pointerDown: inp.pointerDown,
        dragTarget: inp.dragTarget,
        keys: [...inp.keys],
        taps: [...inp.taps],
      }).catch(() => {
        // the dragged body was removed in the worker meanwhile: the next frame sends 0
        mirror.world.input.dragTarget = 0
      })
      inp.taps.clear()
      loop.alpha = mirror.sync()
      loop.lastSteps = ww.stepCount - seen
      loop.lastStepMs = ww.stepMs * loop.lastSteps
      seen = ww.stepCount
      return loop.lastSteps
    },
    singleStep() {
      paused = true
      ww.step(1).catch(() => {})
    },
    dispose() {
      mirror.dispose()
      ww.terminate()
    },
  }
  return loop
}
