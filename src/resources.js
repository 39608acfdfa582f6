/**
 * The shape of world.resources (types only: this module exports nothing at run time).
 *
 * A resource is per-world state that is not per entity: created by its owner's setup (a system)
 * or on first use (a module), and saved by its owner's `state` declaration when it outlives a step
 * (docs/architecture.md, "State and snapshots"). The engine's own resources are typed here, each
 * with the type its owner defines. A scene or game registers its own by naming its world's type,
 * WorldWith<{ level: Level }> (exported by 'bitphys' as a type): a world cast to it has
 * resources.level typed as Level, next to the engine's own. Other keys are still accepted untyped (the bundled scenes' and the browser render's own entries;
 * a game should prefer WorldWith).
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
 * The engine's own resources, by owner; other keys are a scene's or the app's (untyped: see the
 * module comment for WorldWith).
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
 *   [name: string]: any,
 * }} Resources
 */

/**
 * A world whose resources include a game's own, typed: `WorldWith<{ level: Level }>`.
 * @template {Record<string, unknown>} R
 * @typedef {import('./world.js').PhysicsWorld & { resources: Resources & R }} WorldWith
 */

export {}
