import { clearEvents, flushPendingEvents, sensorEnds } from '../src/collision/events.js'
import { broadPhaseState } from '../src/collision/broadphase-state.js'
import { defineSystem, Phase } from '../src/pipeline.js'
import { createBroadPhase, classifyBodies, findPairs, updateBoxes } from '../src/collision/broadphase.js'
import { matchPrevious, narrowPhase } from '../src/collision/manifolds.js'

/**
 * Collision detection, once per step (not per substep), in five phases, the broad phase's in
 * src/collision/broadphase.js (1–3) and the narrow phase's in src/collision/manifolds.js (4–5):
 *   1. classifyBodies  motion class (static / kinematic / awake / sleeping) and flags per collider
 *   2. updateBoxes     transforms and swept AABBs
 *   3. findPairs       broad phase: sort-and-sweep along the axis of largest spread, or a grid
 *   4. matchPrevious   swap the contact buffers; index last step's manifolds by pair key
 *   5. narrowPhase     layer / group / joint filters → kernels → manifolds in world.contacts,
 *                      warm-start impulses carried over by pair key + feature id, sensor overlaps,
 *                      sleeping islands woken by touching bodies
 * Contact begin/end events are raised after the solve (src/collision/events.js), sensor events here.
 *
 * Speculative contacts double as continuous collision: each moving body's AABB is swept by its
 * motion over the step, ext = (|v| + |ω|·boundRadius)·dt, and a pair's contact margin is the
 * speculative distance plus that motion. A speculative point (separation s > 0) lets the solver
 * close at most s in the step, so a fast body stops at the surface instead of tunnelling.
 * Against static and kinematic geometry, and for Bullet bodies, the whole motion is covered;
 * between two ordinary dynamic bodies it is capped at half the smaller body's size (Box2D's rule:
 * bullets pay for full CCD). A manifold whose shapes are apart is kept only where they meet
 * within the step along their paths, and then as found where they meet
 * (src/collision/speculative.js, docs/physics.md "Speculative contacts"): the start-of-step
 * normal of a pair that only passes close would stand across the path as a wall.
 *
 * Reads Position, Angle, Velocity, AngularVelocity, Shape, Circle, Polygon, Capsule, Material,
 * CollisionFilter, Sensor, Sticky, Sleeping; writes world.contacts, world.events (sensor lists),
 * world.broadphase.
 */
export const detectContacts = defineSystem({
  name: 'detectContacts',
  phase: Phase.Detect,
  provides: ['contacts', 'events'],
  state: broadPhaseState, // what snapshots keep of the broad phase (src/collision/broadphase-state.js)
  setup(world) {
    world.broadphase = createBroadPhase(world)
  },
  teardown(world) {
    if (world.broadphase) for (const u of world.broadphase.unobserve) u()
  },
  run(world, dt) {
    const bp = /** @type {BroadPhase} */ (world.broadphase)
    if (atRest(world, bp)) {
      restStep(world, bp)
      return
    }
    classifyBodies(world, bp)
    updateBoxes(world, bp, dt)
    bp.pairCount = findPairs(world, bp)
    const cur = matchPrevious(world, bp)
    const filled = narrowPhase(world, bp, cur)
    bp.memoStore = filled
    bp.memoCount = filled.count
    sensorEnds(
      bp.sensors,
      /** @type {import('../src/collision/events.js').Events} */ (world.events),
      world.stepCount,
      bp.cls,
      world.components.Shape.body,
    )
    world.contactsPrev = world.contacts
    world.contacts = filled
  },
})

/**
 * Whether nothing can move this step: no awake body, no kinematic body moving, the collider set
 * as sorted (no spawn, removal or type change since), and every manifold of the store asleep (the
 * last detection left none to solve). Then every candidate pair of the broad phase is between
 * sleeping and static bodies, which are not tested, and the store already holds this step's
 * manifolds: the sleeping ones, unchanged (restStep). Decided from the world's state alone (the
 * queries, velocities, the broad phase's dirty flag and the store), all of which a snapshot keeps,
 * so a restored world takes the same path as the one it was taken from.
 * @param {import('../src/world.js').PhysicsWorld} world @param {BroadPhase} bp
 */
function atRest(world, bp) {
  const C = /** @type {import('../src/collision/contact-store.js').ContactStore} */ (world.contacts)
  if (world.q.awake.dense.length > 0 || bp.dirty || C.awakeCount !== 0) return false
  const kin = world.q.kinematic.dense
  const c = world.components
  const vx = c.Velocity.x,
    vy = c.Velocity.y,
    w = c.AngularVelocity.value
  for (let i = 0; i < kin.length; i++) {
    const e = kin[i]
    if (vx[e] !== 0 || vy[e] !== 0 || w[e] !== 0) return false
  }
  return true
}

/**
 * A step at rest (atRest): the sleeping manifolds stay where they are, in this step's store, and
 * are neither copied nor walked (Box2D v3 keeps a sleeping island's contacts in its solver set,
 * untouched until it wakes). Only the events are renewed: this step's lists cleared, the ends of
 * removed bodies' pairs raised. The spare store holds no manifold of last step (its count is 0),
 * so no end event is raised from it: every pair of last step persists. Sensor pairs are all
 * between sleeping and static bodies, which keep them (sensorEnds), so they are left as they are.
 * @param {import('../src/world.js').PhysicsWorld} world @param {BroadPhase} bp
 */
function restStep(world, bp) {
  const ev = /** @type {import('../src/collision/events.js').Events} */ (world.events)
  clearEvents(ev)
  flushPendingEvents(ev, world.pendingEvents)
  world.contactsPrev.count = 0
  bp.pairCount = 0
  bp.refits = 0
  bp.woke = 0
  bp.reused = 0
}

/** @typedef {import('../src/collision/broadphase.js').BroadPhase} BroadPhase */
