/**
 * Breakable joints (a bitphys design; Box2D v3 only reports a joint past its force threshold).
 *
 * A joint with a finite breakForce or breakTorque (src/joints.js; tagged JointBreakable, so the
 * check walks only those) breaks when its reaction, as jointForce reports it (the last substep's
 * accumulated impulse over the substep), passes either: |force| > breakForce (N; a distance or
 * rope joint's axial force, any other's point force) or |torque| > breakTorque (N·m).
 *
 * Where in the step: the joint solver's storeImpulses stage, once after the last substep (and
 * the restitution pass), checks every breakable joint that was solved this step (one with an
 * awake body: a sleeping joint's force does not change, and it does not break). Each joint past
 * its limit, in the breakable query's order, is listed in world.events.jointBreak; then, for
 * each in that order, the jointBreak hooks run and the joint is removed (removeJoint: with the
 * step locked, applied at the step's structural point, the end of the PostSolve phase after the
 * sleep update, before the Events phase; src/structure.js). So when step() returns the joint is
 * gone, its bodies are awake and collide again (unless another joint joins them), and it is not
 * solved again; a hook that removes one of its bodies, or the joint itself, is applied at the
 * same point, in call order, and whichever comes second finds nothing left to do.
 */
import { pushJointBreak } from '../collision/events.js'
import { jointForce, removeJoint } from '../joints.js'

/** @typedef {import('../world.js').PhysicsWorld} PhysicsWorld */

/**
 * The last step's breaks are forgotten (every step the joint solver runs).
 * @param {PhysicsWorld} world
 */
export function clearJointBreaks(world) {
  world.events.jointBreak.count = 0
}

/**
 * After the substeps: list the breakable joints past their limits, then run the jointBreak
 * hooks and remove each (see the module comment). The reaction is jointForce's own, so any
 * joint type it knows breaks on what it reports.
 * @param {PhysicsWorld} world @param {{ x: number, y: number, torque: number }} out scratch
 */
export function breakJoints(world, out) {
  const J = world.components.Joint
  const ids = world.q.breakable.dense
  const awake = world.q.awake
  for (let i = 0; i < ids.length; i++) {
    const e = ids[i]
    const a = J.a[e],
      b = J.b[e]
    if (!awake.has(a) && !awake.has(b)) continue
    jointForce(world, e, out)
    const force = Math.sqrt(out.x * out.x + out.y * out.y),
      torque = Math.abs(out.torque)
    if (force > J.breakForce[e] || torque > J.breakTorque[e])
      pushJointBreak(world.events, e, a, b, force, torque)
  }
  // hooks and removals after the walk: a hook may change the breakable set (setJointBreak)
  const list = world.events.jointBreak
  const hooks = world.pipeline ? world.pipeline.hooks.jointBreak : []
  for (let k = 0; k < list.count; k++) {
    const e = list.joint[k]
    const gen = world.generation[e]
    for (let i = 0; i < hooks.length; i++)
      hooks[i](world, e, list.a[k], list.b[k], list.force[k], list.torque[k])
    // a hook may have removed it (or one of its bodies) already: with the step locked both wait
    // for its end (and the second finds nothing to do); a pipeline without a Detect phase holds
    // no lock, and a hook's removal was immediate
    if (world.generation[e] === gen) removeJoint(world, e)
  }
}
