/**
 * The shape of world.resources (types only: this module exports nothing at run time).
 *
 * A resource is per-world state that is not per entity: created by its owner's setup (a system)
 * or on first use (a module), and saved by its owner's `state` declaration when it outlives a step
 * (docs/architecture.md, "State and snapshots"). Every key has a type: the engine's own here
 * (EngineResources, each with the type its owner defines); any other key is `unknown` until its
 * owner names it (the bundled scenes through scenes/resources.js sceneResources).
 * A game names its own with WorldWith<{ level: Level }> (exported by 'bitphys' as a type): a
 * world cast to it has resources.level typed as Level, next to the engine's own. The browser
 * render's entries are `unknown` here (their types are PixiJS's, which headless users need not
 * install); the render modules give them their types.
 */

/**
 * The sleep system's islands and timers (systems/update-sleep.js).
 * @typedef {object} SleepState
 * @property {Float64Array} sleepTime  s each body has been slow
 * @property {Int32Array} parent       union-find scratch of the island search
 * @property {Float64Array} islandMin  per island root: the shortest sleep time of its members
 * @property {Int32Array} first        sleeping islands: first member, by root (0 ends)
 * @property {Int32Array} next         next member of the same sleeping island (0 ends)
 * @property {Int32Array} root         the island root each sleeping body belongs to
 * @property {number[]} toSleep        scratch: islands falling asleep this step
 * @property {number[]} toWake         sleeping bodies woken at the end of the run
 */

/**
 * The contact solver's per-world buffers (systems/solve-contacts.js).
 * @typedef {object} ContactSolverState
 * @property {ReturnType<typeof import('./solver/support.js').createSupport>} support
 * @property {Int32Array} deep
 * @property {Float64Array} pushScale
 * @property {Float64Array} soft
 * @property {Float64Array} softIn
 * @property {Float64Array} rows
 * @property {Int32Array} ints
 * @property {Uint32Array} colorMask
 * @property {Int32Array} rowOf
 * @property {Int32Array} manifoldOf
 * @property {Int32Array} colorStart
 * @property {Float64Array} tsp
 * @property {Int32Array} idCount
 * @property {Int32Array} byId
 * @property {{ f64: (n: number) => Float64Array, i32: (n: number) => Int32Array }} alloc
 * @property {import('./solver/parallel.js').RowBuffers} B
 * @property {boolean} coloured
 * @property {import('./solver/parallel.js').RowTeam | null} team
 */

/**
 * The period tracker's crossing log (systems/track-pendulum-period.js).
 * @typedef {{ prevTheta: Float64Array, first: Float64Array, last: Float64Array, crossings: Uint32Array }} PeriodLog
 */

/**
 * The angle-space pendulum integrator's buffers (systems/pendulum-motion.js).
 * @typedef {object} PendulumIntegration
 * @property {ReturnType<typeof import('./integrators/index.js').getIntegrator>} stepper
 * @property {string} integrator  the settings.integrator the stepper was taken for
 * @property {Float64Array} x
 * @property {Float64Array} v
 * @property {{ n: number, gOverL: Float64Array }} ctx
 * @property {ReturnType<typeof import('./integrators/index.js').createIntegratorScratch>} scratch
 * @property {number} evaluations  right-hand-side evaluations so far
 */

/**
 * The particle integrator's buffers (systems/integrate-particles.js).
 * @typedef {object} ParticleIntegration
 * @property {ReturnType<typeof import('./integrators/index.js').getIntegrator>} stepper
 * @property {string} integrator
 * @property {Int32Array} slot
 * @property {Float64Array} x
 * @property {Float64Array} v
 * @property {ReturnType<typeof import('./integrators/index.js').createIntegratorScratch>} scratch
 * @property {{ count: number, nSprings: number, im: Float64Array, gx: Float64Array, gy: Float64Array,
 *   fx: Float64Array, fy: Float64Array, drag: Float64Array, ia: Int32Array, ib: Int32Array,
 *   k: Float64Array, rest: Float64Array, damp: Float64Array }} ctx  the acceleration's context
 * @property {number} evaluations
 */

/**
 * The character controller's per-world cast scratch (systems/control-characters.js).
 * @typedef {object} CharacterScratch
 * @property {number} self
 * @property {import('./query.js').QueryShape} shape
 * @property {Point} pose
 * @property {Point} tr
 * @property {{ entity: number, x: number, y: number, nx: number, ny: number, fraction: number }} hit
 * @property {import('./contacts.js').Ground} ground
 * @property {Point} to
 * @property {{ filter: (o: number) => boolean }} opts
 */

/** @typedef {{ x: number, y: number }} Point */

/**
 * The engine's own resources, by owner; other keys are a scene's or the app's (untyped: see the
 * module comment for WorldWith).
 * @typedef {EngineResources & { [name: string]: unknown }} Resources
 */

/**
 * @typedef {{
 *   sleep: SleepState,
 *   drag: { joint: number, body: number },
 *   contactSolver: ContactSolverState,
 *   jointSolver: import('../systems/solve-joints.js').JointSolver,
 *   velocityIntegration: import('../systems/integrate-velocities.js').VelocityIntegration,
 *   impactResolver: import('../systems/resolve-impacts.js').ImpactResolver,
 *   periods: PeriodLog,
 *   pendulums: PendulumIntegration,
 *   appearance?: import('./appearance.js').AppearanceTable,
 *   actions?: import('./actions.js').ActionState,
 *   characterControl: CharacterScratch,
 *   particles: ParticleIntegration,
 *   render?: unknown,
 *   renderGrid?: unknown,
 *   renderDebug?: unknown,
 *   jointDraw?: { count: number, ax: ArrayLike<number>, ay: ArrayLike<number>, bx: ArrayLike<number>, by: ArrayLike<number> },
 * }} EngineResources
 */

/**
 * A world whose resources include a game's own, typed: `WorldWith<{ level: Level }>`.
 * @template {Record<string, unknown>} R
 * @typedef {import('./world.js').PhysicsWorld & { resources: Resources & R }} WorldWith
 */

export {}
