/**
 * Structural changes at a defined point (docs/architecture.md, "Structural changes").
 *
 * A step holds indices into the world's arrays from its first system to its last: the narrow
 * phase writes manifolds while the contact store is being filled, the solver's rows name store
 * slots, events name manifolds. A removal compacts those arrays, so one made in the middle of a
 * step (from a preSolve hook, a solver-phase system, a wake or sleep hook) used to leave dead ids
 * in the contacts and shifted indices under the loops that held them. So while the world is
 * locked the changes that drop entities are queued and applied in call order at the lock's end.
 * The step holds the lock from the start of its Detect phase to the end of its PostSolve phase
 * (the sleep update): the defined point is there, before the Events phase. A removal holds it
 * too while it runs (its bodyRemoved hooks may remove more: they are applied after it). Until
 * the lock's end the body takes part in the step as before (isAlive says so, its contacts are
 * solved). Systems of the Input and Forces phases (a level restart, a game's control) and of
 * the Events phase (a game scoring this step's events) run unlocked: their removals apply at
 * once, as between steps.
 *
 * What is deferred: removeBody, removeJoint, removeShape, setBodyType (every change that drops
 * entities or moves a body between the type and sleep queries the step is iterating). Spawning
 * is immediate (a new body is appended to the queries and first detected in the next step).
 *
 * A body removed at the step's defined point leaves no trace in that step's events:
 * its begin and sensorBegin events are dropped, and with them the end events its removal would
 * raise for those same pairs (a touch that began and was removed in one step is not reported);
 * pairs it touched before the step end in the next step's events, naming its old id, as for a
 * removal between steps. Between steps a removal is immediate and never edits the events a game
 * may be reading: they keep their own copy of every value (src/collision/events.js).
 */

/**
 * @typedef {object} StructureState
 * @property {number} lock          depth of locks held (a step's detect-to-postSolve span, removals)
 * @property {number} steps         of those, how many are a step's
 * @property {Array<() => void>} queue changes waiting for the lock's end, in call order
 * @property {Set<number>} removing bodies queued for removal (a second request is a no-op)
 * @property {boolean} endOfStep    true while a step's queue is being applied
 * @property {boolean} flushing     true while a queue is being applied (changes queued then are
 *                                  appended to it and applied by the same walk)
 */

/** @returns {StructureState} */
export function createStructureState() {
  return { lock: 0, steps: 0, queue: [], removing: new Set(), endOfStep: false, flushing: false }
}

/**
 * Whether a change must wait for the lock's end (a step between its detection and its sleep
 * update, or a removal in progress).
 * @param {{ structure: StructureState }} world
 */
export function isLocked(world) {
  return world.structure.lock > 0
}

/**
 * Queue a change for the lock's end.
 * @param {{ structure: StructureState }} world @param {() => void} change
 */
export function defer(world, change) {
  world.structure.queue.push(change)
}

/**
 * Take the lock (a step's, with `step` true, or a removal's).
 * @param {{ structure: StructureState }} world @param {boolean} step
 */
export function lock(world, step) {
  const S = world.structure
  S.lock++
  if (step) S.steps++
}

/**
 * Release the lock; the outermost release applies the queued changes in call order (a change
 * that queues more, a removal whose hook removes another body, has them applied after it).
 * @param {{ structure: StructureState }} world @param {boolean} step
 */
export function unlock(world, step) {
  const S = world.structure
  S.lock--
  if (step) S.steps--
  if (S.lock > 0 || S.flushing || S.queue.length === 0) return
  S.flushing = true
  // applied one by one, unlocked: each may lock again (a removal) and queue more, which this walk
  // reaches as the queue grows
  try {
    for (let i = 0; i < S.queue.length; i++) {
      S.endOfStep = step
      S.queue[i]()
    }
  } finally {
    S.endOfStep = false
    S.flushing = false
    S.queue.length = 0
    S.removing.clear()
  }
}
