/**
 * A mirror: a main-thread world that draws what a Worker-hosted world simulates. It is never
 * stepped; it is rebuilt from the worker's snapshot whenever the worker's structure changed
 * (spawns, removals, a reload or restore: the worker sends one with that frame) and every frame
 * gets the latest poses, velocities and Renderable flags written into its arrays (and the
 * world.resources entries the worker was told to send), so the render systems (bitphys/render)
 * and a scene's draw and camera hooks read it as they read an in-thread world.
 */
import { restore } from '../snapshot.js'
import { unloadScene } from '../scene.js'
import { checkOptions, show } from '../validate.js'

/**
 * @typedef {object} Mirror
 * @property {import('../world.js').PhysicsWorld} world  the current mirror world (replaced when
 *   the structure changes: read it again after sync)
 * @property {number} version  the worker's structure version the world was built from
 * @property {() => number} sync  rebuild if needed, write the latest poses, return the render's
 *   interpolation factor (0..1)
 * @property {() => void} dispose  the systems' teardown (the render frees its objects)
 */

/**
 * @param {import('./client.js').WorkerWorld} ww
 * @param {import('../scene.js').Scene} scene  the scene the worker runs (imported here too)
 * @param {{ systems?: readonly import('../pipeline.js').System[], onRebuild?: (world: import('../world.js').PhysicsWorld) => void }} [options]
 *   systems: besides the scene's, the main thread's own (render, debug draw); onRebuild: told
 *   the new world when the mirror is rebuilt
 * @returns {Mirror}
 */
export function createMirror(ww, scene, options = {}) {
  const W = 'createMirror'
  checkOptions(W, options, ['systems', 'onRebuild'])
  if (!ww || typeof ww.readPoses !== 'function')
    throw new Error(`${W}: ww must be a world createWorkerWorld made, got ${show(ww)}`)
  const systems = [...scene.systems, ...(options.systems ?? [])]
  const build = () => restore(ww.structure.snapshot, { scene, systems })
  let frames = -1
  /** @type {Mirror} */
  const m = {
    world: build(),
    version: ww.structure.version,
    sync() {
      const rebuilt = ww.structure.version !== m.version
      if (ww.structure.version !== m.version) {
        const next = build()
        // the input is this thread's (the page writes it, the worker gets a copy): a key held
        // down before the rebuild is still held after it
        next.input = m.world.input
        unloadScene(m.world)
        m.world = next
        m.version = ww.structure.version
        options.onRebuild?.(next)
      }
      if (ww.readPoses(m.world, m.version)) {
        m.world.stepCount = ww.stepCount
        m.world.time = ww.time
        // queries on the mirror see these poses (a teleport while paused keeps the step count)
        m.world.queryVersion++
      }
      if (rebuilt || ww.frames !== frames) {
        frames = ww.frames
        Object.assign(m.world.resources, ww.resources)
      }
      return ww.alpha()
    },
    dispose() {
      if (m.world.pipeline) unloadScene(m.world)
    },
  }
  return m
}
