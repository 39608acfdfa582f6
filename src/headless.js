/**
 * Run a scene without a browser: for tests, benchmarks and the `sim` CLI.
 */
import { applyMinSubsteps, loadScene } from './scene.js'
import { step } from './loop.js'

/**
 * @typedef {object} RunOptions
 * @property {number} [steps]      how many fixed steps (or give seconds)
 * @property {number} [seconds]    simulated seconds, rounded to whole steps
 * @property {number} [dt]         overrides the scene's dt
 * @property {number} [substeps]   overrides the scene's substeps
 * @property {Record<string, unknown>} [params]
 * @property {Partial<import('./settings.js').WorldSettings>} [settings]
 * @property {boolean} [minSubsteps]  raise substeps to the scene's stability floor (scene.minSubsteps)
 *   as the gallery does (default true); false keeps exactly the substeps asked for, to step past it
 * @property {(world: import('./world.js').PhysicsWorld, stepIndex: number) => void} [onStep]  called after every step
 */

/**
 * @typedef {object} RunResult
 * @property {import('./world.js').PhysicsWorld} world
 * @property {Record<string, number | string | boolean>} metrics
 * @property {number} steps
 * @property {number} simTime   simulated seconds (world.time)
 * @property {number} wallMs
 * @property {number} substeps  substeps in force
 * @property {{ from: number, to: number } | null} substepsRaised  set when the scene's floor raised them
 */

/**
 * @param {import('./scene.js').Scene} scene
 * @param {RunOptions} [options]
 * @returns {RunResult}
 */
export function runScene(scene, options = {}) {
  const settings = { ...(options.settings ?? {}) }
  if (options.dt !== undefined) settings.dt = options.dt
  if (options.substeps !== undefined) settings.substeps = options.substeps
  const world = loadScene(scene, { params: options.params, settings })
  // the same substep floor the gallery applies (src/scene.js applyMinSubsteps): a stiff rope
  // (k = 1e7) at the default 4 substeps is past its stability limit and ends in NaN
  const asked = world.settings.substeps
  const substeps = options.minSubsteps === false ? asked : applyMinSubsteps(world)
  const substepsRaised = substeps > asked ? { from: asked, to: substeps } : null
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
  const metrics = scene.metrics ? scene.metrics(world) : {}
  return { world, metrics, steps, simTime: world.time, wallMs, substeps, substepsRaised }
}
