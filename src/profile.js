/**
 * The step profile (settings.profile) by stage, and the world's counters: what a profiler, like
 * the one in Box2D's samples app, shows of a step.
 *
 * With settings.profile on, step() times every task of the schedule (src/loop.js runSchedule):
 * world.profile holds each task's ms (a system, or system.stage for the Substep phase, summed
 * over substeps) and world.stepProfile adds them up by the stage of the step they belong to,
 * with the whole step's time. The stages, in the order a step runs them:
 *
 * | stage       | what runs there (docs/architecture.md "The step")                                  |
 * |-------------|------------------------------------------------------------------------------------|
 * | input       | the Input and Forces phases: the pointer, actions, a game's controls and forces     |
 * | detect      | the Detect phase: broad phase, narrow phase, warm-start matching, sensor events    |
 * | prepare     | the Substep phase's `prepare` stage: contact and joint rows from this step's poses  |
 * | integrate   | `integrateVelocities`, `integratePositions`, `finishVelocities` (every substep)     |
 * | warmStart   | `warmStart` (every substep)                                                        |
 * | solve       | `solve`: the biased contact and joint solve (every substep)                        |
 * | relax       | `relax`: the solve without bias (every substep)                                    |
 * | restitution | `restitution`, once after the substeps                                             |
 * | store       | `storeImpulses`: impulses kept for warm starting, touching decided, begin/end events |
 * | sleep       | the sleep system (the one providing 'sleep': islands, timers, falling asleep)      |
 * | postSolve   | the other PostSolve systems: chain clamps, a scene's rules and trackers            |
 * | events      | the Events phase: event consumers                                                  |
 *
 * buildPipeline gives every task its stage once (Task.stage), so the profiled step adds each
 * task's time to its stage with no lookup; with the profile off nothing here runs and step()
 * calls no clock.
 */

import { checkWorld } from './validate.js'

/** @type {readonly ProfileStage[]} The profile's stages, in step order. */
export const PROFILE_STAGES = Object.freeze([
  'input',
  'detect',
  'prepare',
  'integrate',
  'warmStart',
  'solve',
  'relax',
  'restitution',
  'store',
  'sleep',
  'postSolve',
  'events',
])

/**
 * @typedef {'input' | 'detect' | 'prepare' | 'integrate' | 'warmStart' | 'solve' | 'relax' | 'restitution' | 'store' | 'sleep' | 'postSolve' | 'events'} ProfileStage
 * @typedef {object} StepProfile  the last profiled step, ms of wall time (settings.profile)
 * @property {number} total   the whole step(): every stage and what runs between them
 * @property {Record<ProfileStage, number>} stages  each stage's tasks, summed over substeps
 * @property {number} step    world.stepCount after the step these times are of (0: none yet)
 */

/** @type {Readonly<Record<string, ProfileStage>>} the Substep phase's stages by their profile stage */
const SUBSTEP_STAGE = Object.freeze({
  prepare: 'prepare',
  integrateVelocities: 'integrate',
  integratePositions: 'integrate',
  finishVelocities: 'integrate',
  warmStart: 'warmStart',
  solve: 'solve',
  relax: 'relax',
  restitution: 'restitution',
  storeImpulses: 'store',
})

/** @returns {StepProfile} all zero */
export function createStepProfile() {
  /** @type {Record<string, number>} */
  const stages = {}
  for (const s of PROFILE_STAGES) stages[s] = 0
  return { total: 0, stages: /** @type {Record<ProfileStage, number>} */ (stages), step: 0 }
}

/**
 * Close a profiled step: its whole time and which step it was.
 * @param {StepProfile} sp @param {number} totalMs @param {number} stepCount world.stepCount after it
 */
export function endProfile(sp, totalMs, stepCount) {
  sp.total = totalMs
  sp.step = stepCount
}

/**
 * The profile stage of a task: its phase, or its substep stage, or (PostSolve) whether its system
 * is the sleep system. The Render phase is not part of a step: '' (never timed).
 * @param {string} phase @param {string | undefined} stage the substep stage
 * @param {readonly string[]} provides the system's capabilities
 * @returns {ProfileStage | ''}
 */
export function profileStageOf(phase, stage, provides) {
  switch (phase) {
    case 'input':
    case 'forces':
      return 'input'
    case 'detect':
      return 'detect'
    case 'substep':
      return SUBSTEP_STAGE[stage ?? 'solve'] ?? 'solve'
    case 'postSolve':
      return provides.includes('sleep') ? 'sleep' : 'postSolve'
    case 'events':
      return 'events'
    default:
      return ''
  }
}

/**
 * @typedef {object} WorldCounters  what the world holds now (Box2D's b2World_GetCounters)
 * @property {number} awakeBodies     dynamic bodies awake
 * @property {number} sleepingBodies  bodies asleep
 * @property {number} staticBodies
 * @property {number} kinematicBodies
 * @property {number} awakeContacts     manifolds the last step solved (an awake body in them, as
 *   detection found them: a body falling asleep in that step counts until the next detection)
 * @property {number} sleepingContacts  manifolds kept for sleeping bodies (with static ones)
 * @property {number} touchingContacts  manifolds touching after the last solve
 * @property {number} joints
 * @property {number | null} awakeIslands     islands of awake bodies the last sleep update
 *   found (its union–find roots among the bodies still awake); null without a sleep system or
 *   with sleeping off
 * @property {number | null} sleepingIslands  islands asleep (each has one root); null as above
 */

/**
 * The world's counters. Reads the queries, the contact store and the sleep system's islands; a
 * pass over the awake and sleeping bodies, for a profiler's display (not for a hot loop).
 * @param {import('./world.js').PhysicsWorld} world
 * @returns {WorldCounters}
 */
export function worldCounters(world) {
  checkWorld('worldCounters', world)
  const q = world.q
  const C = world.contacts
  let touching = 0
  if (C) for (let i = 0; i < C.count; i++) if (C.touching[i]) touching++
  const R = /** @type {any} */ (world.resources).sleep
  const islands =
    R && world.settings.enableSleep && world.pipeline?.systems.some((s) => s.provides.includes('sleep'))
  let awakeIslands = null,
    sleepingIslands = null
  if (islands) {
    awakeIslands = 0
    sleepingIslands = 0
    const parent = /** @type {Int32Array} */ (R.parent),
      root = /** @type {Int32Array} */ (R.root)
    const awake = q.awake.dense,
      sleeping = q.sleeping.dense
    for (let i = 0; i < awake.length; i++) if (parent[awake[i]] === awake[i]) awakeIslands++
    for (let i = 0; i < sleeping.length; i++) if (root[sleeping[i]] === sleeping[i]) sleepingIslands++
  }
  return {
    awakeBodies: q.awake.dense.length,
    sleepingBodies: q.sleeping.dense.length,
    staticBodies: q.bodies.dense.length - q.dynamic.dense.length - q.kinematic.dense.length,
    kinematicBodies: q.kinematic.dense.length,
    awakeContacts: C ? C.awakeCount : 0,
    sleepingContacts: C ? C.count - C.awakeCount : 0,
    touchingContacts: touching,
    joints: q.joints.dense.length,
    awakeIslands,
    sleepingIslands,
  }
}
