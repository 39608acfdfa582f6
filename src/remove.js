/**
 * Removing bodies, joints and springs: every reference to the id dropped at once (its contacts,
 * sensor overlaps, joints, no-collide pairs, vertex slots, the systems' own state through their
 * bodyRemoved hooks), the id's generation bumped, and, while the world is locked (a step between
 * its detection and its sleep update, or another removal), queued for the lock's end
 * (src/structure.js). Spawning is src/body.js; a compound's parts are removed with src/compound.js
 * removeShape.
 */
import { commitRemovals, hasComponent, removeEntity } from 'bitecs'
import { JOINT_REVOLUTE, JOINT_ROPE } from '../components/joint.js'
import { entityId, wakeBody } from './body.js'
import { pairKey, removeManifoldsOf } from './collision/contact-store.js'
import {
  cancelPendingEnds,
  dropSensorPairs,
  dropStepEventsOf,
  pushEvent,
  remapBeginManifolds,
} from './collision/events.js'
import { defer, isLocked, lock, unlock } from './structure.js'

/** @typedef {import('./world.js').PhysicsWorld} PhysicsWorld */

/**
 * Remove a body (or a spring/joint entity), given its id or handle. Systems that keep per-body
 * state are told first, through their bodyRemoved hooks (the sleep system wakes the island the
 * body belonged to and what touched it; the pointer drag lets go). Then every reference to the
 * id is dropped, so an id recycled by the next spawn starts with no history: its manifolds in
 * both contact buffers (each touching one raises `end` in the next step's events, naming the
 * removed id), its sensor overlaps (`sensorEnd` likewise), the joints and springs holding it
 * and their no-collide pairs, and its polygon's vertex slots (reused by the next polygon of the
 * same vertex count). The id's generation is bumped: handles to it go stale.
 *
 * Called while a step is between its detection and its sleep update (from a preSolve, wake or
 * sleep hook, or a Detect, Substep or PostSolve system) or from a bodyRemoved hook, the removal
 * is queued and applied at the end of the PostSolve phase (or of the removal); until then the
 * body takes part in the step (src/structure.js). A second request meanwhile is a no-op.
 * @param {PhysicsWorld} world
 * @param {number} e
 */
export function removeBody(world, e) {
  e = entityId(world, 'removeBody', 'e', e)
  const c = world.components
  if (hasComponent(world, e, c.Part))
    throw new Error(
      `removeBody: e ${e} is a shape of compound body ${c.Shape.body[e]}, not a body; remove the body`,
    )
  if (isLocked(world)) {
    // inside a step (a hook, a system) or another removal: applied at the lock's end
    // (src/structure.js); a second request for the same body is a no-op
    const S = world.structure
    if (S.removing.has(e)) return
    S.removing.add(e)
    const gen = world.generation[e]
    defer(world, () => {
      if (world.generation[e] === gen) removeBodyNow(world, e)
    })
    return
  }
  removeBodyNow(world, e)
}

/**
 * Remove a live body, joint or spring now (removeBody's work, under the structure lock so that
 * what its hooks remove waits until it is done).
 * @param {PhysicsWorld} world @param {number} e a live id
 */
function removeBodyNow(world, e) {
  lock(world, false)
  try {
    removeLocked(world, e)
  } finally {
    unlock(world, false)
  }
}

/**
 * @param {PhysicsWorld} world @param {number} e a live id
 */
function removeLocked(world, e) {
  const c = world.components
  if (hasComponent(world, e, c.Joint) && !hasComponent(world, e, c.Body)) {
    removeJointEntity(world, e)
    return
  }
  // removed at the end of its step: that step's begin events of the body go (src/structure.js)
  const dropped = world.structure.endOfStep ? dropStepEventsOf(world.events, e) : null
  const removed = world.pipeline ? world.pipeline.hooks.bodyRemoved : []
  for (let i = 0; i < removed.length; i++) removed[i](world, e)
  const pending = world.pendingEvents
  // events of this step keep naming their own manifold (or none) across the compaction
  remapBeginManifolds(world.events, world.contacts, e, false)
  removeManifoldsOf(world.contacts, e, (a, b, sa, sb, cid) => {
    pushEvent(pending, 'end', a, b, -1, sa, sb, cid)
  })
  removeManifoldsOf(world.contactsPrev, e, null)
  if (world.broadphase) dropSensorPairs(world.broadphase.sensors, pending, e, c.Shape.body)
  if (dropped !== null) cancelPendingEnds(pending, dropped)
  const free = world.shapes.free
  if (hasComponent(world, e, c.Polygon)) {
    const n = c.Polygon.count[e]
    ;(free[n] ??= []).push(c.Polygon.start[e])
  }
  if (hasComponent(world, e, c.Compound)) {
    // the parts go with their body: vertex slots freed, ids recycled, handles stale
    for (let p = c.Compound.first[e]; p !== 0; ) {
      const next = c.Shape.next[p]
      if (hasComponent(world, p, c.Polygon)) {
        const n = c.Polygon.count[p]
        ;(free[n] ??= []).push(c.Polygon.start[p])
      }
      world.generation[p]++
      removeEntity(world, p)
      p = next
    }
  }
  // springs and joints that hold this body go with it (their ids would otherwise point at a
  // recycled entity)
  const attached = []
  for (const s of world.q.springs.dense) if (c.Spring.a[s] === e || c.Spring.b[s] === e) attached.push(s)
  for (const j of world.q.joints.dense) if (c.Joint.a[j] === e || c.Joint.b[j] === e) attached.push(j)
  // a rope cut here frees what hangs below: its tethers across the removed pins go too
  for (let k = 0, n = attached.length; k < n; k++) cutTethers(world, attached[k], attached)
  for (const x of attached) {
    for (let i = 0; i < removed.length; i++) removed[i](world, x)
    world.generation[x]++
    removeEntity(world, x)
  }
  // no-collide pairs naming e (joint pairs, and any a scene added)
  if (world.noCollide.size > 0) {
    const cap = world.settings.capacity
    for (const key of world.noCollide) {
      if (key % cap === e || Math.floor(key / cap) === e) world.noCollide.delete(key)
    }
  }
  world.generation[e]++
  world.queryVersion++
  removeEntity(world, e)
  commitRemovals(world) // queries drop the removed ids now, not at the next step
}

/**
 * Remove a joint entity: its bodies may collide again (unless another joint still joins them)
 * and wake. Shared by removeBody and removeJoint (src/joints.js).
 * @param {PhysicsWorld} world @param {number} e a live joint id
 */
export function removeJointEntity(world, e) {
  const J = world.components.Joint
  const a = J.a[e],
    b = J.b[e]
  /** @type {number[]} */
  const cut = []
  cutTethers(world, e, cut)
  const gens = cut.map((t) => world.generation[t])
  const removed = world.pipeline ? world.pipeline.hooks.bodyRemoved : []
  for (let i = 0; i < removed.length; i++) removed[i](world, e)
  world.generation[e]++
  removeEntity(world, e)
  commitRemovals(world)
  if (a !== 0 && b !== 0) {
    let still = false
    for (const j of world.q.joints.dense) {
      if ((J.a[j] === a && J.b[j] === b) || (J.a[j] === b && J.b[j] === a)) still = true
    }
    if (!still) {
      const cap = world.settings.capacity
      world.noCollide.delete(pairKey(a, b, cap))
      world.noCollide.delete(pairKey(b, a, cap))
    }
  }
  if (a !== 0) wakeBody(world, a)
  if (b !== 0) wakeBody(world, b)
  // the rope's tethers across a removed pin (cutTethers); each is a rope joint, which cuts nothing
  // (unless a bodyRemoved hook removed one meanwhile)
  for (let k = 0; k < cut.length; k++)
    if (world.generation[cut[k]] === gens[k]) removeJointEntity(world, cut[k])
}

/**
 * A rope's tethers (src/rope.js) tie each link to the rope's pinned end past the pins between
 * them, so a rope whose pin goes (removeJoint, or removeBody of a link, which drops its pins)
 * would still hang everything below the cut from the tethers that span it. Those tethers go
 * with the pin: appended to `out` (once) when j is a pin of a rope (Joint.rope, ropeLo: the
 * pin's point), every live tether of the same rope whose span [ropeLo, ropeHi] holds that point.
 * @param {PhysicsWorld} world @param {number} j a live joint id @param {number[]} out
 */
function cutTethers(world, j, out) {
  const J = world.components.Joint
  // (an id of the attached list may be a spring's, whose Joint slots are stale)
  if (!hasComponent(world, j, world.components.Joint)) return
  const key = J.rope[j]
  if (key === 0 || J.type[j] !== JOINT_REVOLUTE) return
  const p = J.ropeLo[j]
  for (const t of world.q.joints.dense) {
    if (J.rope[t] !== key || J.type[t] !== JOINT_ROPE || J.ropeLo[t] > p || J.ropeHi[t] < p) continue
    if (!out.includes(t)) out.push(t)
  }
}
