/**
 * World settings: defaults, validation and documentation in one table. Everything that changes
 * the arithmetic of a step is here, so a scene, a test and a benchmark that pass the same
 * settings run the same numbers.
 */
import { LINEAR_SLOP } from './math/tolerances.js'
import { MAX_THREADS } from './solver/parallel.js'
import { INTEGRATORS } from './integrators/index.js'
import { bool, callerName, num as checkNum, positive as checkPositive } from './validate.js'

/** @typedef {'sqrt' | 'min' | 'max' | 'mean'} MixRule */

/**
 * @typedef {object} WorldSettings
 * @property {number} dt                   fixed step, s
 * @property {number} substeps             solver substeps per step (soft step)
 * @property {{x: number, y: number}} gravity  m/s², +y down
 * @property {string} integrator           'euler' | 'semi-implicit' | 'verlet' | 'rk4' (particle and pendulum systems)
 * @property {number} capacity             entity ids the component stores hold; spawning beyond throws
 * @property {number} contactHertz         soft contact stiffness, Hz (clamped to ¼ of the substep rate, like Box2D v3)
 * @property {number} contactDampingRatio  soft contact damping ratio ζ
 * @property {number} jointHertz           soft joint stiffness for "rigid" joints, Hz
 * @property {number} jointDampingRatio    soft joint damping ratio
 * @property {number} maxPushout           max speed at which overlap is resolved, m/s
 * @property {number} restitutionThreshold relative normal speed below which restitution is ignored, m/s (0 = always)
 * @property {number} linearSlop           allowed overlap, m (contacts settle at this depth instead of jittering);
 *   the default is LINEAR_SLOP (src/math/tolerances.js), which the kernels share
 * @property {number} speculativeDistance  contacts are created this far before touching, m
 * @property {number} manifoldReuse        a pair of non-disc shapes whose relative pose moved less than this
 *   since its kernel ran (translation plus rotation times the size of shape B, m) rebuilds its
 *   manifold from the kept kernel output instead of colliding again; 0 = always collide
 *   (docs/architecture.md, "Manifold reuse")
 * @property {number} lengthUnit           the size of a typical body, m (default 1: bodies of 5 cm to 50 m). Like
 *   Box2D's length units per metre, it scales the defaults of every length tolerance (linearSlop,
 *   speculativeDistance, maxPushout, restitutionThreshold, sleepLinearSpeed ∝ L), the soft
 *   stiffness (contactHertz, jointHertz ∝ 1/√L, so a resting stack sinks the same fraction of
 *   its size: the static deflection is g/ω²) and the substeps that stiffness needs; a value
 *   given explicitly wins over the scaled default (docs/physics.md, "Length unit")
 * @property {'sap' | 'grid'} broadphase  sort-and-sweep (default) or uniform grid
 * @property {number} gridCellSize         grid cell, m (0 = automatic: twice the mean box of the dynamic bodies)
 * @property {MixRule} frictionMixing      how two frictions combine (default sqrt(a·b))
 * @property {'max' | 'min' | 'mean'} restitutionMixing  how two restitutions combine (default max)
 * @property {boolean} warmStarting        reuse last step's impulses
 * @property {boolean} massScaling         contacts solve a weight-carrying body with its supported mass added (stacks, heavy on light)
 * @property {boolean} enableSleep         islands of slow bodies go to sleep
 * @property {number} sleepTime            s below the sleep speeds before an island sleeps
 * @property {number} sleepLinearSpeed     m/s
 * @property {number} sleepAngularSpeed    rad/s; a body also counts as turning slowly when its farthest point moves
 *   slower than sleepLinearSpeed by its rotation (|ω| × bounding radius: a small rolling ball)
 * @property {boolean} enableContinuous    sweep fast bodies against static geometry (and bullets against dynamic)
 * @property {boolean} nanGuard            check the moving (awake and kinematic) bodies for NaN/Infinity after each step and throw with the culprit
 * @property {number} workers             threads that share the contact solve, the stepping thread included
 *   (default 1). Above 1, the world's velocities and solver rows live on SharedArrayBuffers and
 *   workers − 1 helper threads take equal shares of each graph colour (src/solver/parallel.js);
 *   the result is bit-identical for every count, so a replay or a lockstep peer may use another.
 *   Needs SharedArrayBuffer (Node; a cross-origin isolated page); without it the step runs in one
 *   thread, with the same result
 * @property {boolean} profile             time each system (world.profile) and each stage of the step (world.stepProfile: src/profile.js), off by default
 */

/** @type {Readonly<WorldSettings>} */
export const DEFAULT_SETTINGS = Object.freeze({
  dt: 1 / 60,
  substeps: 4,
  gravity: Object.freeze({ x: 0, y: 9.81 }),
  integrator: 'semi-implicit',
  capacity: 16384,
  contactHertz: 30,
  contactDampingRatio: 10,
  jointHertz: 60,
  jointDampingRatio: 1,
  maxPushout: 3,
  restitutionThreshold: 1,
  linearSlop: LINEAR_SLOP,
  speculativeDistance: 0.02,
  manifoldReuse: 0.004 * LINEAR_SLOP,
  lengthUnit: 1,
  broadphase: 'sap',
  gridCellSize: 0,
  frictionMixing: 'sqrt',
  restitutionMixing: 'max',
  warmStarting: true,
  massScaling: true,
  enableSleep: true,
  sleepTime: 0.5,
  sleepLinearSpeed: 0.05,
  sleepAngularSpeed: (2 * Math.PI) / 180,
  enableContinuous: true,
  nanGuard: true,
  profile: false,
  workers: 1,
})

const MIX = ['sqrt', 'min', 'max', 'mean']

/** the defaults that are lengths (or speeds: lengths per second) and scale with lengthUnit */
const LENGTH_SCALED = /** @type {const} */ ([
  'linearSlop',
  'speculativeDistance',
  'manifoldReuse',
  'maxPushout',
  'restitutionThreshold',
  'sleepLinearSpeed',
])
/** the defaults that are stiffnesses and scale with 1/√lengthUnit */
const STIFFNESS_SCALED = /** @type {const} */ (['contactHertz', 'jointHertz'])

/**
 * The defaults a world of length unit L gets. Under gravity g a resting contact of stiffness ω
 * sinks g/ω² (docs/physics.md, "Length unit"); keeping that a fixed fraction of the body size
 * L needs ω ∝ 1/√L, and the soft step needs a substep rate of at least 4ω/2π (stiffness is
 * clamped to ¼ of it), so the default substeps rise to that too. Only keys the user did not
 * give are returned.
 * @param {number} L
 * @param {Partial<WorldSettings>} given
 * @param {string} where
 * @returns {Partial<WorldSettings>}
 */
function scaledDefaults(L, given, where) {
  /** @type {Record<string, number>} */
  const out = {}
  for (const k of LENGTH_SCALED) if (given[k] === undefined) out[k] = DEFAULT_SETTINGS[k] * L
  for (const k of STIFFNESS_SCALED) if (given[k] === undefined) out[k] = DEFAULT_SETTINGS[k] / Math.sqrt(L)
  if (given.substeps === undefined) {
    const hz = given.contactHertz ?? out.contactHertz
    const dt = given.dt ?? DEFAULT_SETTINGS.dt
    // 1e-9: 4·hz·dt that is an integer up to rounding must not ask for one more substep
    const need = Math.max(DEFAULT_SETTINGS.substeps, Math.ceil(4 * hz * dt - 1e-9))
    if (need > 64) {
      throw new Error(
        `${where}: lengthUnit ${L} m needs ${need} substeps at dt ${dt} s (at most 64): ` +
          `use dt <= ${(64 / (4 * hz)).toPrecision(3)} s or set contactHertz and substeps yourself`,
      )
    }
    out.substeps = need
  }
  return out
}

/**
 * @param {string} where
 * @param {string} key
 * @param {unknown} v
 * @param {number} [min] inclusive lower bound
 * @param {boolean} [positive] require > 0
 */
function num(where, key, v, min, positive) {
  if (positive) checkPositive(where, key, v)
  else checkNum(where, key, v, min)
}

/**
 * Merge overrides onto the defaults and validate every field. Unknown keys are an error (a typo
 * must not silently fall back to a default).
 * @param {Partial<WorldSettings>} [overrides]
 * @param {string} [where] name used in error messages
 * @returns {WorldSettings}
 */
export function resolveSettings(overrides = {}, where = 'resolveSettings') {
  where = callerName('resolveSettings', where)
  if (overrides === null || typeof overrides !== 'object')
    throw new Error(`${where}: settings must be an object, got ${String(overrides)}`)
  for (const key of Object.keys(overrides)) {
    // own keys only: 'toString' or '__proto__' are in every object, not settings
    if (!Object.hasOwn(DEFAULT_SETTINGS, key)) {
      throw new Error(
        `${where}: unknown setting '${key}'; valid settings are ${Object.keys(DEFAULT_SETTINGS).join(', ')}`,
      )
    }
  }
  const g = overrides.gravity
  if (g !== undefined) {
    if (g === null || typeof g !== 'object' || Array.isArray(g))
      throw new Error(`${where}: gravity must be an {x, y} object of finite numbers (m/s²), got ${String(g)}`)
    for (const k of Object.keys(g)) {
      if (k !== 'x' && k !== 'y')
        throw new Error(`${where}: gravity: unknown key '${k}'; gravity has x and y`)
    }
    num(where, 'gravity.x', g.x)
    num(where, 'gravity.y', g.y)
  }
  const L = overrides.lengthUnit ?? 1
  num(where, 'lengthUnit', L, undefined, true)
  if (L < 1e-4 || L > 1e4) throw new Error(`${where}: lengthUnit must be in 1e-4..1e4 m, got ${L}`)
  /** @type {WorldSettings} */
  const s = {
    ...DEFAULT_SETTINGS,
    ...(L === 1 ? {} : scaledDefaults(L, overrides, where)),
    ...overrides,
    gravity: g === undefined ? { ...DEFAULT_SETTINGS.gravity } : { x: g.x, y: g.y },
  }
  // a step of more than 1 s is no longer a simulation step; one below 1 µs would make every
  // duration given in seconds (runScene's, a loop's) billions of steps
  checkPositive(where, 'dt', s.dt, 1)
  if (s.dt < 1e-6) throw new Error(`${where}: dt must be at least 1e-6 s, got ${s.dt}`)
  if (!Number.isInteger(s.substeps) || s.substeps < 1 || s.substeps > 64) {
    throw new Error(`${where}: substeps must be an integer in 1..64, got ${s.substeps}`)
  }
  num(where, 'gravity.x', s.gravity.x)
  num(where, 'gravity.y', s.gravity.y)
  if (!INTEGRATORS.includes(s.integrator)) {
    throw new Error(
      `${where}: integrator: unknown '${s.integrator}'; expected one of ${INTEGRATORS.join(', ')}`,
    )
  }
  if (!Number.isInteger(s.capacity) || s.capacity < 2 || s.capacity > 1 << 22) {
    throw new Error(`${where}: capacity must be an integer in 2..${1 << 22}, got ${s.capacity}`)
  }
  num(where, 'contactHertz', s.contactHertz, undefined, true)
  num(where, 'contactDampingRatio', s.contactDampingRatio, 0)
  num(where, 'jointHertz', s.jointHertz, undefined, true)
  num(where, 'jointDampingRatio', s.jointDampingRatio, 0)
  num(where, 'maxPushout', s.maxPushout, 0)
  num(where, 'restitutionThreshold', s.restitutionThreshold, 0)
  num(where, 'linearSlop', s.linearSlop, 0)
  num(where, 'speculativeDistance', s.speculativeDistance, 0)
  num(where, 'manifoldReuse', s.manifoldReuse, 0)
  if (s.broadphase !== 'sap' && s.broadphase !== 'grid')
    throw new Error(`${where}: broadphase must be 'sap' or 'grid', got '${s.broadphase}'`)
  num(where, 'gridCellSize', s.gridCellSize, 0)
  if (!MIX.includes(s.frictionMixing))
    throw new Error(`${where}: frictionMixing must be one of ${MIX.join(', ')}, got '${s.frictionMixing}'`)
  if (!['max', 'min', 'mean'].includes(s.restitutionMixing)) {
    throw new Error(`${where}: restitutionMixing must be one of max, min, mean, got '${s.restitutionMixing}'`)
  }
  bool(where, 'warmStarting', s.warmStarting)
  bool(where, 'massScaling', s.massScaling)
  bool(where, 'enableSleep', s.enableSleep)
  num(where, 'sleepTime', s.sleepTime, 0)
  num(where, 'sleepLinearSpeed', s.sleepLinearSpeed, 0)
  num(where, 'sleepAngularSpeed', s.sleepAngularSpeed, 0)
  bool(where, 'enableContinuous', s.enableContinuous)
  bool(where, 'nanGuard', s.nanGuard)
  bool(where, 'profile', s.profile)
  if (!Number.isInteger(s.workers) || s.workers < 1 || s.workers > MAX_THREADS) {
    throw new Error(`${where}: workers must be an integer in 1..${MAX_THREADS}, got ${s.workers}`)
  }
  return s
}
