/**
 * Systems and the order they run in.
 *
 * A step runs the phases in this order; inside a phase, systems run in the order the scene
 * lists them. The Substep phase is split into stages: `prepare` once, then `substeps` times the
 * soft-step sequence (integrate velocities → warm start → solve → integrate positions → finish
 * velocities → relax), then `restitution` and `storeImpulses` once; every stage gets h = dt / substeps. A system that
 * takes part in several stages (the contact solver) gives a `stages` map instead of a single
 * `run`. buildPipeline turns the list into one schedule (Pipeline.schedule) that step() and
 * the profiled step both walk, and collects the systems' hooks (Hooks).
 */
import { profileStageOf } from './profile.js'
import { checkWorld, num, show } from './validate.js'

export const Phase = Object.freeze({
  Input: 'input',
  Forces: 'forces',
  Detect: 'detect',
  Substep: 'substep',
  PostSolve: 'postSolve',
  Events: 'events',
  Render: 'render',
})

/** Order of the once-per-step phases around the substep loop. */
export const PHASE_ORDER = Object.freeze([
  'input',
  'forces',
  'detect',
  'substep',
  'postSolve',
  'events',
  'render',
])

/**
 * Stages of the Substep phase. `prepare` runs once per step before the substeps (constraint
 * setup from the detected contacts and the current poses), the next six run `substeps` times
 * (the soft-step sequence), and `restitution` and `storeImpulses` run once after the last
 * substep (the restitution pass; impulses kept for warm starting, touching decided, events).
 * `finishVelocities` sits between the position integration and the relax pass: the second half
 * of the substep's gravity kick (velocity Verlet, systems/integrate-velocities.js), at the new
 * positions, so the relax pass projects it onto the constraints. Every substep runs the same
 * sequence: no system needs to ask which substep it is in.
 */
export const Stage = Object.freeze({
  Prepare: 'prepare',
  IntegrateVelocities: 'integrateVelocities',
  WarmStart: 'warmStart',
  Solve: 'solve',
  IntegratePositions: 'integratePositions',
  FinishVelocities: 'finishVelocities',
  Relax: 'relax',
  Restitution: 'restitution',
  StoreImpulses: 'storeImpulses',
})

export const STAGE_ORDER = Object.freeze([
  'prepare',
  'integrateVelocities',
  'warmStart',
  'solve',
  'integratePositions',
  'finishVelocities',
  'relax',
  'restitution',
  'storeImpulses',
])

/** Stages run once per step before the substep loop, in it (repeated), and after it. */
const STAGES_BEFORE = Object.freeze(['prepare'])
const STAGES_REPEATED = Object.freeze([
  'integrateVelocities',
  'warmStart',
  'solve',
  'integratePositions',
  'finishVelocities',
  'relax',
])
const STAGES_AFTER = Object.freeze(['restitution', 'storeImpulses'])

/**
 * Hooks: library events a system reacts to, declared in its definition and collected by
 * buildPipeline (nothing patches the world at run time).
 * - wake(world, eid): a body must wake (a touch, a force, a joint, the pointer). Without any wake
 *   hook the body's Sleeping tag is cleared (src/body.js wakeBody); the sleep system wakes the
 *   whole island instead.
 * - bodyRemoved(world, eid): called just before an entity is removed: a body, or a joint or
 *   spring (removeBody, removeJoint; the sleep system wakes what a body touched, the pointer drag
 *   lets go of a removed body or joint).
 * - stickyTouch(world, a, b, manifold): a Sticky body touched another for the first time (the
 *   joint solver welds the pair).
 * - preSolve(world, a, b, nx, ny, separation, shapeA, shapeB) → boolean: called by detectContacts for every
 *   contact manifold it finds this step (not sensors, not the kept contacts of sleeping bodies),
 *   before the solver sees it, in the broad phase's pair order (deterministic: it depends only on
 *   the state); a, b are the manifold's bodies (normal (nx, ny) from a to b: test both orders),
 *   shapeA, shapeB their shapes (the body ids themselves unless a compound's part touched),
 *   separation the closest point's gap (m, < 0 overlapping). Returning false disables the
 *   contact for this step: no impulse, no waking, and it counts as not touching (a pair that
 *   touched last step raises `end`, and `begin` when it is next let through). One-way platforms
 *   return false while the other body is below the platform's top or moving up. While it runs,
 *   setContactFriction, setContactRestitution and setContactTangentSpeed (src/contacts.js) change
 *   this contact for this step only (a conveyor belt, an icy patch; docs/physics.md, "Contact
 *   modification"); a disabled contact drops them.
 * - sleep(world, eid): the game asked for body eid to sleep now (src/control.js putToSleep; the
 *   sleep system puts its whole island to sleep).
 * - jointBreak(world, joint, a, b, force, torque): joint (between bodies a and b, 0 the world)
 *   broke this step: its reaction, force N and torque N·m, passed its breakForce or breakTorque
 *   (src/solver/joint-break.js). Called after the substeps, with the step locked: the joint is
 *   removed at the step's end, as is whatever the hook removes (src/structure.js). The same
 *   breaks are listed in world.events.jointBreak after the step.
 * @typedef {object} Hooks
 * @property {(world: import('./world.js').PhysicsWorld, eid: number) => void} [wake]
 * @property {(world: import('./world.js').PhysicsWorld, eid: number) => void} [bodyRemoved]
 * @property {(world: import('./world.js').PhysicsWorld, a: number, b: number, manifold: number) => void} [stickyTouch]
 * @property {(world: import('./world.js').PhysicsWorld, eid: number) => void} [sleep]
 * @property {(world: import('./world.js').PhysicsWorld, a: number, b: number, nx: number, ny: number, separation: number, shapeA: number, shapeB: number) => boolean} [preSolve]
 * @property {(world: import('./world.js').PhysicsWorld, joint: number, a: number, b: number, force: number, torque: number) => void} [jointBreak]
 */
const HOOK_NAMES = Object.freeze(['wake', 'bodyRemoved', 'stickyTouch', 'sleep', 'preSolve', 'jointBreak'])

/**
 * @typedef {(world: import('./world.js').PhysicsWorld, h: number) => void} RunFn  h = dt for once-per-step phases, dt/substeps for every Substep stage
 * @typedef {object} SystemSpec
 * @property {string} name
 * @property {string} phase        one of Phase
 * @property {RunFn} [run]         the work (once per step, or at `stage` of the Substep phase)
 * @property {string} [stage]      Substep only: which stage `run` belongs to (default 'solve')
 * @property {Partial<Record<string, RunFn>>} [stages]  Substep only: several stages at once
 * @property {string[]} [requires] capabilities another listed system must provide
 * @property {string[]} [provides] capabilities this system provides (its name is always one)
 * @property {Hooks} [hooks]       library events this system reacts to (see Hooks)
 * @property {(world: import('./world.js').PhysicsWorld) => void} [setup]     called once when the pipeline is attached to a world
 * @property {(world: import('./world.js').PhysicsWorld) => void} [teardown]  called once when the scene is unloaded
 * @property {SystemState} [state]  what the system keeps from step to step, for snapshots (see SystemState)
 * @typedef {Readonly<Omit<SystemSpec, 'provides' | 'requires'>> & { readonly provides: readonly string[], readonly requires: readonly string[] }} System
 */

/**
 * What a system keeps from one step to the next, declared with the system so that snapshots need
 * no knowledge of its layout (src/snapshot.js saves every listed system's state under its name
 * and gives it back to the same system on restore). save(world, ctx) returns plain JSON (typed arrays
 * through src/snapshot-codec.js pack); load(world, data, ctx) runs after the restored world's
 * setup, with the components, contacts and the other world state already in place, and must
 * check what it reads (the codec's readers throw naming the field; ctx.liveId checks an id).
 * A system whose state is rebuilt from the components every step (scratch) declares none.
 * @typedef {object} SystemState
 * @property {(world: import('./world.js').PhysicsWorld, ctx: import('./snapshot-codec.js').SaveContext) => unknown} save
 * @property {(world: import('./world.js').PhysicsWorld, data: unknown, ctx: import('./snapshot-codec.js').RestoreContext) => void} load
 */

const PHASES = new Set(Object.values(Phase))
const STAGES = new Set(STAGE_ORDER)

/**
 * A state declaration (a system's or a scene's): { save(world, ctx), load(world, data, ctx) }.
 * @param {string} where @param {unknown} st
 */
export function checkState(where, st) {
  const o = /** @type {any} */ (st)
  if (o === null || typeof o !== 'object' || typeof o.save !== 'function' || typeof o.load !== 'function')
    throw new Error(`${where}: state must be { save(world), load(world, data, ctx) }, got ${String(st)}`)
}

/**
 * Validate and freeze a system definition.
 * @param {SystemSpec} spec
 * @returns {System}
 */
export function defineSystem(spec) {
  if (!spec || typeof spec.name !== 'string' || spec.name === '') {
    throw new Error(`defineSystem: name must be a non-empty string, got ${spec ? String(spec.name) : spec}`)
  }
  const where = `defineSystem(${spec.name})`
  if (!PHASES.has(/** @type {any} */ (spec.phase))) {
    throw new Error(`${where}: phase must be one of ${[...PHASES].join(', ')}, got '${spec.phase}'`)
  }
  if (spec.stages) {
    if (spec.phase !== Phase.Substep) throw new Error(`${where}: stages are only for the substep phase`)
    if (spec.run) throw new Error(`${where}: give either run or stages, not both`)
    for (const [k, fn] of Object.entries(spec.stages)) {
      if (!STAGES.has(k))
        throw new Error(`${where}: unknown stage '${k}'; stages are ${STAGE_ORDER.join(', ')}`)
      if (typeof fn !== 'function') throw new Error(`${where}: stage ${k} must be a function`)
    }
  } else if (typeof spec.run !== 'function') {
    throw new Error(`${where}: run must be a function`)
  }
  if (spec.stage !== undefined && (spec.phase !== Phase.Substep || !STAGES.has(spec.stage))) {
    throw new Error(
      `${where}: stage '${spec.stage}' needs phase substep and one of ${STAGE_ORDER.join(', ')}`,
    )
  }
  if (spec.hooks !== undefined) {
    if (spec.hooks === null || typeof spec.hooks !== 'object')
      throw new Error(`${where}: hooks must be an object, got ${String(spec.hooks)}`)
    for (const [k, fn] of Object.entries(spec.hooks)) {
      if (!HOOK_NAMES.includes(k))
        throw new Error(`${where}: unknown hook '${k}'; hooks are ${HOOK_NAMES.join(', ')}`)
      if (typeof fn !== 'function') throw new Error(`${where}: hook ${k} must be a function`)
    }
  }
  if (spec.state !== undefined) checkState(where, spec.state)
  const provides = [spec.name, ...(spec.provides ?? [])]
  return Object.freeze({
    ...spec,
    provides: Object.freeze(provides),
    requires: Object.freeze([...(spec.requires ?? [])]),
  })
}

/**
 * @typedef {{name: string, fn: RunFn, stage: import('./profile.js').ProfileStage | ''}} Task  stage: where the
 *   profiled step adds its time (src/profile.js; '' for the Render phase, which no step runs)
 * @typedef {object} Segment  one run of tasks in the step's schedule
 * @property {string} name        phase (or substep part) name, for profiles and errors
 * @property {Task[]} tasks
 * @property {boolean} substep    true: the tasks get h = dt/substeps instead of dt
 * @property {boolean} repeat     true: the segment runs `substeps` times
 * @typedef {object} Pipeline
 * @property {readonly System[]} systems
 * @property {Record<string, Task[]>} phases   once-per-step phases (render included)
 * @property {Segment[]} schedule              the whole step, in order (render excluded)
 * @property {(number | null)[]} lengths         the step and substep lengths handed to the tasks,
 *   [dt, h, null]: a generic array holds its numbers boxed, so passing one allocates nothing (a
 *   double passed to a call V8 does not inline, as every task call is, is boxed at each call:
 *   16 B a call, about 50 calls a step); runSchedule refreshes them when the settings change
 * @property {{ wake: NonNullable<Hooks['wake']>[], bodyRemoved: NonNullable<Hooks['bodyRemoved']>[], stickyTouch: NonNullable<Hooks['stickyTouch']>[], sleep: NonNullable<Hooks['sleep']>[], preSolve: NonNullable<Hooks['preSolve']>[], jointBreak: NonNullable<Hooks['jointBreak']>[] }} hooks
 */

/**
 * Order the systems by phase (and stage), check every `requires` is provided by a listed system.
 * Throws at load time, naming the system and the missing capability.
 * @param {readonly System[]} systems
 * @returns {Pipeline}
 */
export function buildPipeline(systems) {
  return pipelineAs('buildPipeline', systems)
}

/**
 * buildPipeline for a public function `where` (buildPipeline, attachPipeline, loadScene,
 * restore): its errors name `where`.
 * @param {string} where @param {readonly System[]} systems
 * @returns {Pipeline}
 */
function pipelineAs(where, systems) {
  if (!Array.isArray(systems)) throw new Error(`${where}: systems must be an array, got ${show(systems)}`)
  const provided = new Map()
  const names = new Set()
  systems.forEach((s, i) => {
    if (!s || !Array.isArray(s.provides) || !Object.isFrozen(s)) {
      throw new Error(`${where}: systems[${i}] is not a system made by defineSystem`)
    }
    if (names.has(s.name)) throw new Error(`${where}: system '${s.name}' is listed twice`)
    names.add(s.name)
    for (const p of s.provides) provided.set(p, s.name)
  })
  for (const s of systems) {
    for (const r of s.requires) {
      if (!provided.has(r)) {
        throw new Error(
          `${where}: system '${s.name}' requires '${r}', which no listed system provides; add the system that provides '${r}' to the scene's systems`,
        )
      }
    }
  }
  /** @type {Record<string, Task[]>} */
  const phases = {}
  for (const p of PHASE_ORDER) phases[p] = []
  for (const s of systems) {
    if (s.phase !== Phase.Substep && s.run)
      phases[s.phase].push({ name: s.name, fn: s.run, stage: profileStageOf(s.phase, undefined, s.provides) })
  }
  /** @param {readonly string[]} stages @returns {Task[]} */
  const substepTasks = (stages) => {
    /** @type {Task[]} */
    const tasks = []
    for (const stage of stages) {
      for (const s of systems) {
        if (s.phase !== Phase.Substep) continue
        const fn = s.stages ? s.stages[stage] : (s.stage ?? Stage.Solve) === stage ? s.run : undefined
        if (fn)
          tasks.push({
            name: s.stages ? `${s.name}.${stage}` : s.name,
            fn,
            stage: profileStageOf(Phase.Substep, stage, s.provides),
          })
      }
    }
    return tasks
  }
  /** @param {string} name @param {Task[]} tasks @returns {Segment} */
  const once = (name, tasks) => ({ name, tasks, substep: false, repeat: false })
  /** @type {Segment[]} */
  const schedule = [
    once('input', phases.input),
    once('forces', phases.forces),
    once('detect', phases.detect),
    { name: 'substep.before', tasks: substepTasks(STAGES_BEFORE), substep: true, repeat: false },
    { name: 'substep', tasks: substepTasks(STAGES_REPEATED), substep: true, repeat: true },
    { name: 'substep.after', tasks: substepTasks(STAGES_AFTER), substep: true, repeat: false },
    once('postSolve', phases.postSolve),
    once('events', phases.events),
  ].filter((seg) => seg.tasks.length > 0)
  /** @type {Pipeline['hooks']} */
  const hooks = { wake: [], bodyRemoved: [], stickyTouch: [], sleep: [], preSolve: [], jointBreak: [] }
  for (const s of systems) {
    if (s.hooks?.wake) hooks.wake.push(s.hooks.wake)
    if (s.hooks?.bodyRemoved) hooks.bodyRemoved.push(s.hooks.bodyRemoved)
    if (s.hooks?.stickyTouch) hooks.stickyTouch.push(s.hooks.stickyTouch)
    if (s.hooks?.sleep) hooks.sleep.push(s.hooks.sleep)
    if (s.hooks?.preSolve) hooks.preSolve.push(s.hooks.preSolve)
    if (s.hooks?.jointBreak) hooks.jointBreak.push(s.hooks.jointBreak)
  }
  return { systems: Object.freeze([...systems]), phases, schedule, hooks, lengths: [0, 0, null] }
}

/**
 * Build the pipeline for `systems`, attach it to the world and run each system's setup once.
 * @param {import('./world.js').PhysicsWorld} world
 * @param {readonly System[]} systems
 * @returns {Pipeline}
 */
export function attachPipeline(world, systems) {
  return attachPipelineAs('attachPipeline', world, systems)
}

/**
 * attachPipeline for a public function `where` (attachPipeline, loadScene, restore).
 * @param {string} where @param {import('./world.js').PhysicsWorld} world
 * @param {readonly System[]} systems
 * @returns {Pipeline}
 */
export function attachPipelineAs(where, world, systems) {
  checkWorld(where, world)
  const pipeline = pipelineAs(where, systems)
  world.pipeline = pipeline
  for (const s of pipeline.systems) s.setup?.(world)
  return pipeline
}

/**
 * Run the Render phase once (browser frame), with the loop's interpolation factor.
 * @param {import('./world.js').PhysicsWorld} world
 * @param {number} alpha 0..1 between the previous and the current step
 */
export function renderFrame(world, alpha) {
  checkWorld('renderFrame', world)
  num('renderFrame', 'alpha', alpha, 0, 1)
  const list = world.pipeline?.phases.render ?? []
  for (let i = 0; i < list.length; i++) list[i].fn(world, alpha)
}
