/**
 * Run a scene without a browser: for tests, benchmarks and the `sim` CLI.
 */
import { applyMinSubsteps, loadSceneAs } from './scene.js'
import { step } from './loop.js'
import { checkOptions, integer, num, show } from './validate.js'

const RUN_KEYS = ['steps', 'seconds', 'dt', 'substeps', 'params', 'settings', 'minSubsteps', 'onStep']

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
  const where = 'runScene'
  if (scene === null || typeof scene !== 'object' || typeof (/** @type {any} */ (scene).id) !== 'string')
    throw new Error(`${where}: scene must be a scene made by defineScene, got ${show(scene)}`)
  checkOptions(where, options, RUN_KEYS)
  if (options.steps !== undefined) integer(where, 'steps', options.steps, 0, Number.MAX_SAFE_INTEGER)
  else if (options.seconds !== undefined) num(where, 'seconds', options.seconds, 0, 1e9)
  if (options.minSubsteps !== undefined && typeof options.minSubsteps !== 'boolean')
    throw new Error(`${where}: minSubsteps must be true or false, got ${show(options.minSubsteps)}`)
  if (options.onStep !== undefined && typeof options.onStep !== 'function')
    throw new Error(`${where}: onStep must be a function, got ${show(options.onStep)}`)
  if (options.settings !== undefined && (options.settings === null || typeof options.settings !== 'object'))
    throw new Error(`${where}: settings must be an object, got ${show(options.settings)}`)
  const settings = { ...(options.settings ?? {}) }
  if (options.dt !== undefined) settings.dt = options.dt
  if (options.substeps !== undefined) settings.substeps = options.substeps
  const world = loadSceneAs(where, scene, { params: options.params, settings })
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
