/**
 * Run a scene without a browser: for tests, benchmarks and the `sim` CLI.
 */
import { loadScene } from './scene.js'
import { step } from './loop.js'

/**
 * @typedef {object} RunOptions
 * @property {number} [steps]      how many fixed steps (or give seconds)
 * @property {number} [seconds]    simulated seconds, rounded to whole steps
 * @property {number} [dt]         overrides the scene's dt
 * @property {number} [substeps]   overrides the scene's substeps
 * @property {Record<string, unknown>} [params]
 * @property {Partial<import('./settings.js').WorldSettings>} [settings]
 * @property {(world: import('./world.js').PhysicsWorld, stepIndex: number) => void} [onStep]  called after every step
 */

/**
 * @param {import('./scene.js').Scene} scene
 * @param {RunOptions} [options]
 * @returns {{ world: import('./world.js').PhysicsWorld, metrics: Record<string, number | string | boolean>, steps: number, simTime: number, wallMs: number }}
 */
export function runScene(scene, options = {}) {
  const settings = { ...(options.settings ?? {}) }
  if (options.dt !== undefined) settings.dt = options.dt
  if (options.substeps !== undefined) settings.substeps = options.substeps
  const world = loadScene(scene, { params: options.params, settings })
  const dt = world.settings.dt
  let steps
  if (options.steps !== undefined) {
    if (!Number.isInteger(options.steps) || options.steps < 0)
      throw new Error(`runScene: steps must be a non-negative integer, got ${options.steps}`)
    steps = options.steps
  } else if (options.seconds !== undefined) {
    if (!(options.seconds >= 0) || !Number.isFinite(options.seconds))
      throw new Error(`runScene: seconds must be a finite number >= 0, got ${options.seconds}`)
    steps = Math.round(options.seconds / dt)
  } else {
    steps = Math.round(10 / dt)
  }
  const onStep = options.onStep
  const t0 = performance.now()
  for (let i = 0; i < steps; i++) {
    step(world)
    if (onStep) onStep(world, i)
  }
  const wallMs = performance.now() - t0
  return { world, metrics: scene.metrics ? scene.metrics(world) : {}, steps, simTime: world.time, wallMs }
}
