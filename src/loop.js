/**
 * The fixed step, and the browser's accumulator around it.
 *
 * Every caller (browser, tests, benchmarks) advances the world only through step(), so they
 * all run the same arithmetic: dt fixed, `substeps` solver substeps inside it.
 */
import { commitRemovals } from 'bitecs'
import { EDIT_ACTIVE, clearContactEdit } from './collision/contact-edit.js'
import { syncMovedParts } from './compound-mass.js'
import { PROFILE_STAGES, endProfile } from './profile.js'
import { lock, unlock } from './structure.js'
import { checkOptions, checkWorld, integer, positive } from './validate.js'

/**
 * Advance the world by exactly one fixed step (settings.dt).
 * @param {import('./world.js').PhysicsWorld} world
 */
export function step(world) {
  checkWorld('step', world)
  const pipeline = world.pipeline
  if (!pipeline)
    throw new Error('step: the world has no pipeline; load a scene (loadScene) or call attachPipeline first')
  commitRemovals(world)
  // settings.profile: no clock is read unless it is on (src/profile.js)
  const profiling = world.settings.profile
  const t0 = profiling ? performance.now() : 0
  try {
    beginStep(world)
    world.nanOrigin = ''
    runSchedule(world, pipeline.schedule, profiling ? world.profile : null)
    endStep(world)
    if (profiling) endProfile(world.stepProfile, performance.now() - t0, world.stepCount)
  } finally {
    // a step that threw between detection and the sleep update still applies what it queued
    if (world.structure.steps > 0) unlock(world, true)
    // and a preSolve hook that threw leaves no contact edit open (src/collision/contact-edit.js)
    if (world.contactEdit[EDIT_ACTIVE] !== 0) clearContactEdit(world.contactEdit)
  }
}

/**
 * Advance `count` steps.
 * @param {import('./world.js').PhysicsWorld} world
 * @param {number} count
 */
export function stepN(world, count) {
  checkWorld('stepN', world)
  integer('stepN', 'count', count, 0, Number.MAX_SAFE_INTEGER)
  if (count > 0 && !world.pipeline)
    throw new Error('stepN: the world has no pipeline; load a scene (loadScene) or call attachPipeline first')
  for (let i = 0; i < count; i++) step(world)
}

/**
 * Walk the pipeline's schedule once: every segment with h = dt (once-per-step phases) or
 * h = dt/substeps (substep stages; the substep loop repeats its segment `substeps` times).
 * With `prof`, each task's wall time is added to prof[task name] (ms, summed over substeps) and
 * to its stage in world.stepProfile (src/profile.js); the same loop serves both, so the profiled
 * step cannot drift from the plain one.
 * @param {import('./world.js').PhysicsWorld} world
 * @param {readonly import('./pipeline.js').Segment[]} schedule
 * @param {Record<string, number> | null} prof
 */
function runSchedule(world, schedule, prof) {
  const dt = world.settings.dt
  const n = world.settings.substeps
  const h = dt / n
  // the lengths the tasks get, boxed once (Pipeline.lengths), re-boxed only when they change
  const lengths = /** @type {import('./pipeline.js').Pipeline} */ (world.pipeline).lengths
  if (lengths[0] !== dt || lengths[1] !== h) {
    lengths[0] = dt
    lengths[1] = h
  }
  const stages = world.stepProfile.stages
  if (prof) {
    for (const k of Object.keys(prof)) prof[k] = 0
    for (const k of PROFILE_STAGES) stages[k] = 0
  }
  const guard = world.settings.nanGuard
  for (let s = 0; s < schedule.length; s++) {
    const seg = schedule[s]
    // NaN blame: before detection couples the bodies (contacts, joints), a non-finite body was
    // made so directly (by an input or forces system): remember the first, one sum per step
    if (guard && seg.name === 'detect' && !stateFinite(world)) recordOrigin(world)
    // from detection to the sleep update, loops and hooks hold indices into the contact store
    // and the queries: structural changes wait for the end of postSolve (src/structure.js)
    if (seg.name === 'detect') lock(world, true)
    const tasks = seg.tasks
    const hh = /** @type {number} */ (seg.substep ? lengths[1] : lengths[0])
    const reps = seg.repeat ? n : 1
    for (let r = 0; r < reps; r++) {
      for (let j = 0; j < tasks.length; j++) {
        if (prof === null) tasks[j].fn(world, hh)
        else {
          const t0 = performance.now()
          tasks[j].fn(world, hh)
          const ms = performance.now() - t0
          const name = tasks[j].name
          prof[name] = (prof[name] ?? 0) + ms
          const stage = tasks[j].stage
          if (stage !== '') stages[stage] += ms
        }
      }
    }
    if (seg.name === 'postSolve') unlock(world, true)
  }
}

/**
 * Store the pose the render system interpolates from, and reset the solver's per-step
 * displacement accumulators, for the bodies that may move: awake and kinematic ones. A sleeping
 * or static body costs nothing here: its previous pose already is its pose (the sleep system
 * writes it when the body falls asleep, setBodyType when a body becomes static, teleport and
 * spawn with the pose).
 * @param {import('./world.js').PhysicsWorld} world
 */
function beginStep(world) {
  const { Position, PrevPosition, Angle, PrevAngle } = world.components
  const px = Position.x,
    py = Position.y,
    qx = PrevPosition.x,
    qy = PrevPosition.y
  const a = Angle.value,
    qa = PrevAngle.value
  const { dpx, dpy, dqc, dqs } = world.solverBodies
  // kinematic bodies too: integratePositions accumulates their displacement as well, and the
  // contact and joint solvers measure separations from it (left to grow across steps, a joint to
  // a moving kinematic body pulled its dynamic body along at twice the kinematic's speed)
  for (let pass = 0; pass < 2; pass++) {
    const ids = pass === 0 ? world.q.awake.dense : world.q.kinematic.dense
    for (let i = 0; i < ids.length; i++) {
      const e = ids[i]
      qx[e] = px[e]
      qy[e] = py[e]
      qa[e] = a[e]
      dpx[e] = 0
      dpy[e] = 0
      dqc[e] = 1
      dqs[e] = 0
    }
  }
}

/** @param {import('./world.js').PhysicsWorld} world */
function endStep(world) {
  world.time += world.settings.dt
  world.stepCount++
  // a compound's parts where the step left their body, for the game reading them after step()
  syncMovedParts(world)
  // checked before the forces are cleared: a non-finite force names its body
  if (world.settings.nanGuard) guardFinite(world)
  if (world.forcesDirty) {
    const F = world.components.Force
    F.x.fill(0)
    F.y.fill(0)
    F.torque.fill(0)
    world.forcesDirty = false
  }
}

/**
 * Whether every moving body's state is finite: the sum over the awake and kinematic bodies is
 * finite (one NaN or ∞ makes it not). Sleeping and static bodies are left out: the step does not
 * change them (a NaN that reaches a static body through a contact or joint came from an awake
 * one, which the sum holds), and a sleeping world then costs nothing here. A boolean, not the
 * sum: a double returned by a call V8 does not inline is boxed.
 * @param {import('./world.js').PhysicsWorld} world
 */
function stateFinite(world) {
  const { Position, Velocity, Angle, AngularVelocity } = world.components
  const px = Position.x,
    py = Position.y,
    vx = Velocity.x,
    vy = Velocity.y,
    a = Angle.value,
    w = AngularVelocity.value
  let sum = 0
  for (let pass = 0; pass < 2; pass++) {
    const ids = pass === 0 ? world.q.awake.dense : world.q.kinematic.dense
    for (let i = 0; i < ids.length; i++) {
      const e = ids[i]
      sum += px[e] + py[e] + vx[e] + vy[e] + a[e] + w[e]
    }
  }
  return Number.isFinite(sum)
}

/**
 * @param {import('./world.js').PhysicsWorld} world
 * @returns {[string, Float64Array][]}
 */
function stateFields(world) {
  const { Position, Velocity, Angle, AngularVelocity } = world.components
  return [
    ['Position.x', Position.x],
    ['Position.y', Position.y],
    ['Velocity.x', Velocity.x],
    ['Velocity.y', Velocity.y],
    ['Angle.value', Angle.value],
    ['AngularVelocity.value', AngularVelocity.value],
  ]
}

/**
 * The first (entity, field) in `ids` order whose value is not finite, among `fields`.
 * @param {readonly number[]} ids @param {[string, Float64Array][]} fields
 * @param {((e: number) => boolean) | null} only
 * @returns {{ e: number, name: string, value: number } | null}
 */
function firstNonFinite(ids, fields, only) {
  for (let i = 0; i < ids.length; i++) {
    const e = ids[i]
    if (only && !only(e)) continue
    for (const [name, arr] of fields) if (!Number.isFinite(arr[e])) return { e, name, value: arr[e] }
  }
  return null
}

/**
 * Remember which body was non-finite before detection (world.nanOrigin, world.failedEntity).
 * @param {import('./world.js').PhysicsWorld} world
 */
function recordOrigin(world) {
  if (world.nanOrigin !== '') return
  const hit = firstNonFinite(world.q.bodies.dense, stateFields(world), null)
  if (!hit) return
  world.failedEntity = hit.e
  world.nanOrigin = `${hit.name} = ${hit.value} on entity ${hit.e} before detection (written by an input or forces system)`
}

/**
 * NaN guard: one pass summing the state of moving bodies (stateFinite); only when the sum is not finite do we
 * search for the culprit, so the common case costs a few additions per body.
 *
 * Blame: a NaN spreads within a substep to every body coupled to the first one (a contact or a
 * joint multiplies it into both bodies, and 0·NaN = NaN reaches even static ones), so the first
 * non-finite body in id order is often not the cause. The body named (world.failedEntity) is, in
 * order: a body whose own inputs are non-finite (Force, Mass, Drag, GravityScale: nothing couples
 * into those); else the body that was non-finite before detection this step (recorded by the
 * step); else the first dynamic, then kinematic, body (static bodies never start a NaN: only
 * spawn writes their state), reported as having diverged inside the solver.
 * @param {import('./world.js').PhysicsWorld} world
 */
export function checkFinite(world) {
  checkWorld('checkFinite', world)
  guardFinite(world)
}

/** checkFinite for the step (its world is known). @param {import('./world.js').PhysicsWorld} world */
function guardFinite(world) {
  if (stateFinite(world)) return
  const c = world.components
  const ids = world.q.bodies.dense
  const fields = stateFields(world)
  const after = `after step ${world.stepCount} (t = ${world.time.toFixed(4)} s)`
  /** @type {[string, Float64Array][]} */
  const inputs = [
    ['Force.x', c.Force.x],
    ['Force.y', c.Force.y],
    ['Force.torque', c.Force.torque],
    ['Mass.invMass', c.Mass.invMass],
    ['Mass.invInertia', c.Mass.invInertia],
    ['Drag.linear', c.Drag.linear],
    ['Drag.angular', c.Drag.angular],
    ['GravityScale.value', c.GravityScale.value],
  ]
  world.failed = true
  const input = firstNonFinite(ids, inputs, null)
  /** @type {string} */
  let cause
  let culprit = 0
  if (input) {
    culprit = input.e
    cause = `the cause: non-finite ${input.name} = ${input.value} on entity ${input.e}`
  } else if (world.nanOrigin !== '') {
    culprit = world.failedEntity
    cause = `it first appeared in ${world.nanOrigin}`
  } else {
    const q = world.q
    const hit =
      firstNonFinite(ids, fields, (e) => q.dynamic.has(e)) ??
      firstNonFinite(ids, fields, (e) => q.kinematic.has(e))
    culprit = hit ? hit.e : 0
    cause = hit ? `it appeared inside the step's solve, first on entity ${hit.e}` : ''
  }
  const own = culprit ? firstNonFinite([culprit], fields, null) : null
  const shown = own ?? firstNonFinite(ids, fields, null)
  if (shown) {
    world.failedEntity = culprit || shown.e
    throw new Error(
      `step: non-finite ${shown.name} = ${shown.value} on entity ${shown.e} ${after}` +
        `${cause ? `; ${cause}` : ''}; ` +
        'the simulation diverged (step too large for the stiffness, or a bad force); fix the settings and reload',
    )
  }
  // The sum overflowed although every value is finite (|values| near 1e308): report that too.
  throw new Error(`step: state magnitude overflowed after step ${world.stepCount}; the simulation diverged`)
}

/**
 * Browser driver: turns variable frame times into whole fixed steps.
 * Accumulator with a clamp on the frame delta (no spiral of death after a stall or a hidden
 * tab), a budget of wall time spent stepping per frame, time scale, pause and single step;
 * `alpha` ∈ [0, 1) tells the renderer how far the wall clock is between the previous and the
 * current step.
 *
 * The budget keeps the page responsive when the physics costs more than a frame: once `budgetMs`
 * of stepping has passed in one advance(), no further step starts and the accumulated time left
 * over is dropped (at least one step runs whenever one is due, so the simulation always moves).
 * The simulation then runs slower than real time; `lastDropped` and `dropped` say by how much.
 * A capped frame only drops wall time: every step is the same fixed dt, so the same number of
 * steps gives the same state whatever the frame times were.
 * @param {import('./world.js').PhysicsWorld} world
 * @param {{ maxFrame?: number, maxStepsPerFrame?: number, budgetMs?: number, now?: () => number }} [options]
 *   maxFrame in s (default 0.25); budgetMs: wall ms of stepping per frame (default 12); now: the
 *   clock in ms (default performance.now; tests inject their own)
 */
export function createLoop(world, options = {}) {
  const where = 'createLoop'
  checkWorld(where, world)
  checkOptions(where, options, ['maxFrame', 'maxStepsPerFrame', 'budgetMs', 'now'])
  const maxFrame = positive(where, 'maxFrame', options.maxFrame ?? 0.25, 60)
  const maxSteps = integer(where, 'maxStepsPerFrame', options.maxStepsPerFrame ?? 64, 1, 1 << 16)
  const budgetMs = positive(where, 'budgetMs', options.budgetMs ?? 12, 60000)
  if (options.now !== undefined && typeof options.now !== 'function')
    throw new TypeError(`${where}: options.now must be a function returning ms, got ${typeof options.now}`)
  const now = options.now ?? (() => performance.now())
  const loop = {
    world,
    paused: false,
    timeScale: 1,
    accumulator: 0,
    alpha: 0,
    /** wall-clock ms spent stepping during the last advance() */
    lastStepMs: 0,
    /** steps taken during the last advance() */
    lastSteps: 0,
    /** simulated s the last advance() dropped (frame clamp, step cap or budget): 0 in real time */
    lastDropped: 0,
    /** simulated s dropped since the loop was made */
    dropped: 0,
    /**
     * @param {number} frameSeconds wall time since the previous frame
     * @returns {number} steps taken
     */
    advance(frameSeconds) {
      if (!(frameSeconds >= 0)) frameSeconds = 0
      loop.lastDropped = 0
      if (loop.paused) {
        loop.lastSteps = 0
        return 0
      }
      const scale = loop.timeScale
      if (frameSeconds > maxFrame) loop.lastDropped = (frameSeconds - maxFrame) * scale
      loop.accumulator += Math.min(frameSeconds, maxFrame) * scale
      const dt = loop.world.settings.dt
      let steps = 0
      const t0 = now()
      let t = t0
      while (loop.accumulator >= dt && steps < maxSteps && (steps === 0 || t - t0 < budgetMs)) {
        step(loop.world)
        loop.accumulator -= dt
        steps++
        t = now()
      }
      // capped (steps or budget) with whole steps still due: drop them, never run them later
      if (loop.accumulator >= dt || steps === maxSteps) {
        loop.lastDropped += loop.accumulator
        loop.accumulator = 0
      }
      loop.dropped += loop.lastDropped
      loop.lastStepMs = t - t0
      loop.lastSteps = steps
      loop.alpha = loop.accumulator / dt
      return steps
    },
    /** Advance exactly one dt (used while paused). */
    singleStep() {
      step(loop.world)
      loop.alpha = 0
      loop.accumulator = 0
    },
  }
  return loop
}
