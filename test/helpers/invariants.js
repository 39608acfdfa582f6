import { hasComponent } from 'bitecs'
import { isAlive } from '../../src/index.js'

/**
 * The world's structural invariants, checked between steps (issue: a persistent core): no
 * contact, begin event, joint, spring or sleeping body names a dead entity; every contact's
 * shapes belong to its bodies; a sleeping body is at rest and touches nothing awake.
 * Throws an Error naming the first broken invariant.
 * @param {import('../../src/world.js').PhysicsWorld} world
 * @param {ReadonlySet<number>} [removedInEvents] entities an Events-phase system removed this
 *   step: that step's events may still name them (the Events phase runs unlocked and a removal
 *   there leaves the events the game is reading, docs/architecture.md "Structural changes")
 */
export function checkWorldInvariants(world, removedInEvents) {
  const c = world.components
  const live = (/** @type {number} */ e) => e === 0 || isAlive(world, e)
  const awake = world.q.awake
  {
    const name = 'contacts'
    const C = world.contacts
    for (let i = 0; i < C.count; i++) {
      const a = C.bodyA[i],
        b = C.bodyB[i]
      for (const [k, e] of /** @type {[string, number][]} */ ([
        ['bodyA', a],
        ['bodyB', b],
        ['shapeA', C.shapeA[i]],
        ['shapeB', C.shapeB[i]],
      ]))
        if (!live(e)) throw new Error(`${name}[${i}].${k} names dead entity ${e}`)
      if (C.shapeA[i] !== 0 && c.Shape.body[C.shapeA[i]] !== a)
        throw new Error(`${name}[${i}]: shape ${C.shapeA[i]} is not a shape of body ${a}`)
      if (C.shapeB[i] !== 0 && c.Shape.body[C.shapeB[i]] !== b)
        throw new Error(`${name}[${i}]: shape ${C.shapeB[i]} is not a shape of body ${b}`)
      if (C.touching[i]) {
        const sa = world.q.sleeping.has(a),
          sb = world.q.sleeping.has(b)
        if ((sa && awake.has(b)) || (sb && awake.has(a)))
          throw new Error(`${name}[${i}]: sleeping body ${sa ? a : b} touches awake body ${sa ? b : a}`)
      }
    }
  }
  for (const kind of /** @type {const} */ (['begin', 'sensorBegin'])) {
    const l = world.events[kind]
    for (let k = 0; k < l.count; k++) {
      for (const [f, e] of /** @type {[string, number][]} */ ([
        ['a', l.a[k]],
        ['b', l.b[k]],
        ['shapeA', l.shapeA[k]],
        ['shapeB', l.shapeB[k]],
      ]))
        if (!live(e) && !removedInEvents?.has(e))
          throw new Error(`events.${kind}[${k}].${f} names dead entity ${e}`)
    }
  }
  for (const j of world.q.joints.dense) {
    if (!live(c.Joint.a[j]) || !live(c.Joint.b[j]))
      throw new Error(`joint ${j} names a dead body (${c.Joint.a[j]}, ${c.Joint.b[j]})`)
  }
  for (const s of world.q.springs.dense) {
    if (!live(c.Spring.a[s]) || !live(c.Spring.b[s]))
      throw new Error(`spring ${s} names a dead body (${c.Spring.a[s]}, ${c.Spring.b[s]})`)
  }
  const V = c.Velocity,
    W = c.AngularVelocity
  for (const e of world.q.sleeping.dense) {
    if (!isAlive(world, e)) throw new Error(`sleeping body ${e} is dead`)
    if (!hasComponent(world, e, c.Dynamic)) continue
    if (V.x[e] !== 0 || V.y[e] !== 0 || W.value[e] !== 0)
      throw new Error(`sleeping body ${e} moves (v ${V.x[e]}, ${V.y[e]}, w ${W.value[e]})`)
  }
}
