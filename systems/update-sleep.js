import { addComponent, commitRemovals, hasComponent, removeComponent } from 'bitecs'
import { JOINT_POINTER } from '../components/joint.js'
import { syncBodyParts } from '../src/compound-mass.js'
import { defineSystem, Phase } from '../src/pipeline.js'
import { pack, record, unpackInto } from '../src/snapshot-codec.js'
import { resetSolverBody } from '../src/world.js'

/**
 * Sleeping by islands. Bodies linked by touching contacts or joints form an island (union–find
 * over this step's contacts and joints, O(bodies + links)); an island whose every body has been
 * slower than sleepLinearSpeed (and turning slower than sleepAngularSpeed, or than sleepLinearSpeed
 * at its farthest point) for sleepTime seconds falls asleep together:
 * its bodies get the Sleeping tag, so the integrators, the solver and the broad phase skip them
 * (sleeping–sleeping pairs are never tested), and its members are kept on a linked list so that
 * waking one wakes them all, at once. Wakers: a touching awake or kinematic body (detectContacts),
 * applyForce/applyImpulse, a new joint, the pointer, a moving kinematic body it is jointed to,
 * the removal of a neighbour, and any change to a body it rests on (src/wake.js).
 * Reads Velocity, AngularVelocity, world.contacts, Joint; writes Sleeping, Velocity (zeroed on sleep).
 */
export const updateSleep = defineSystem({
  name: 'updateSleep',
  phase: Phase.PostSolve,
  provides: ['sleep'],
  hooks: { wake: wakeIsland, bodyRemoved: onRemoveBody, sleep: sleepIsland },
  state: { save: saveSleep, load: loadSleep },
  setup(world) {
    const n = world.settings.capacity
    const R = {
      sleepTime: new Float64Array(n),
      parent: new Int32Array(n),
      islandMin: new Float64Array(n),
      /** sleeping islands: members linked from first[root] through next[] (0 ends) */
      first: new Int32Array(n),
      next: new Int32Array(n),
      root: new Int32Array(n),
      toSleep: /** @type {number[]} */ ([]),
      /** sleeping bodies jointed to a moving kinematic body, woken at the end of this run */
      toWake: /** @type {number[]} */ ([]),
    }
    world.resources.sleep = R
  },
  run(world, dt) {
    const R = world.resources.sleep
    const S = world.settings
    const c = world.components
    const awake = world.q.awake.dense
    if (!S.enableSleep) {
      if (world.q.sleeping.dense.length > 0) for (const e of [...world.q.sleeping.dense]) wakeIsland(world, e)
      return
    }
    const vx = c.Velocity.x,
      vy = c.Velocity.y,
      w = c.AngularVelocity.value
    const lin = S.sleepLinearSpeed,
      lin2 = lin * lin,
      angMax = S.sleepAngularSpeed
    const { sleepTime, parent, islandMin } = R
    const keep = world.q.keepAwake
    const keeping = keep.dense.length > 0
    const compounds = world.q.compounds
    const shapeReach = c.Shape.boundRadius,
      compoundReach = c.Compound.boundRadius
    for (let i = 0; i < awake.length; i++) {
      const e = awake[i]
      // Turning counts as slow below sleepAngularSpeed, or when no point of the body moves faster
      // than sleepLinearSpeed by it (|ω| × its reach, Box2D v3's rule): a small ball rolling at
      // 1 cm/s turns at 0.05 rad/s, above 2°/s, and without this never slept (rolling has no
      // resistance), keeping its whole island awake
      const wa = Math.abs(w[e])
      const reach = compounds.has(e) ? compoundReach[e] : shapeReach[e]
      const slow =
        vx[e] * vx[e] + vy[e] * vy[e] < lin2 && (wa < angMax || wa * reach < lin) && !(keeping && keep.has(e))
      sleepTime[e] = slow ? sleepTime[e] + dt : 0
      parent[e] = e
      islandMin[e] = Infinity
    }
    const awakeSet = world.q.awake
    const C = world.contacts
    if (C) {
      const kin = world.q.kinematic
      // the awake manifolds only: the ones after awakeCount join sleeping and static bodies (and
      // kinematic ones standing still), which no island of this search holds
      for (let i = 0; i < C.awakeCount; i++) {
        if (!C.touching[i]) continue
        const a = C.bodyA[i],
          b = C.bodyB[i]
        const aw = awakeSet.has(a),
          bw = awakeSet.has(b)
        if (aw && bw) union(parent, a, b)
        // a moving kinematic body keeps what it touches awake
        else if (aw && kin.has(b) && moving(vx, vy, w, b)) sleepTime[a] = 0
        else if (bw && kin.has(a) && moving(vx, vy, w, a)) sleepTime[b] = 0
      }
    }
    const J = c.Joint
    const joints = world.q.joints.dense
    const kinematic = world.q.kinematic
    for (let i = 0; i < joints.length; i++) {
      const a = J.a[joints[i]],
        b = J.b[joints[i]]
      if (awakeSet.has(a) && awakeSet.has(b)) union(parent, a, b)
      else if (a === 0 && awakeSet.has(b) && J.type[joints[i]] === JOINT_POINTER)
        sleepTime[b] = 0 // held by the pointer
      // a moving kinematic body keeps what it is jointed to awake, and wakes it (a rope's hand)
      else if (kinematic.has(a) && moving(vx, vy, w, a)) keepJointed(world, R, b)
      else if (kinematic.has(b) && moving(vx, vy, w, b)) keepJointed(world, R, a)
    }
    for (let i = 0; i < awake.length; i++) {
      const e = awake[i]
      const r = find(parent, e)
      if (sleepTime[e] < islandMin[r]) islandMin[r] = sleepTime[e]
    }
    const toSleep = R.toSleep
    toSleep.length = 0
    for (let i = 0; i < awake.length; i++) {
      const e = awake[i]
      if (islandMin[find(parent, e)] >= S.sleepTime) toSleep.push(e)
    }
    if (toSleep.length > 0) {
      for (const e of toSleep) R.first[find(parent, e)] = 0
      for (const e of toSleep) sleepMember(world, R, e, find(parent, e))
      commitRemovals(world)
    }
    if (R.toWake.length > 0) {
      for (const e of R.toWake) wakeIsland(world, e)
      R.toWake.length = 0
    }
  },
})

/**
 * Put e to sleep as a member of the island rooted at r (zero velocity, Sleeping tag, on r's list).
 * @param {import('../src/world.js').PhysicsWorld} world @param {any} R @param {number} e @param {number} r
 */
function sleepMember(world, R, e, r) {
  const c = world.components
  R.root[e] = r
  R.next[e] = R.first[r]
  R.first[r] = e
  c.Velocity.x[e] = 0
  c.Velocity.y[e] = 0
  c.AngularVelocity.value[e] = 0
  // the render's previous pose is its pose from now on (the step skips sleeping bodies: loop.js)
  c.PrevPosition.x[e] = c.Position.x[e]
  c.PrevPosition.y[e] = c.Position.y[e]
  c.PrevAngle.value[e] = c.Angle.value[e]
  addComponent(world, e, c.Sleeping)
  // its parts at its final pose, at rest (the end-of-step sync, src/loop.js, skips sleepers)
  if (world.q.compounds.has(e)) syncBodyParts(world, e)
}

/**
 * The sleep hook (putToSleep): e's island now, found from e through this step's touching
 * contacts and the joints between awake dynamic bodies (the links the island search of run()
 * uses), goes to sleep at once; its root is its smallest id, as run() makes it. Throws, before
 * anything changes, when a member is kept awake.
 * @param {import('../src/world.js').PhysicsWorld} world @param {number} e
 */
function sleepIsland(world, e) {
  const R = world.resources.sleep
  const awake = world.q.awake
  if (!awake.has(e)) return // asleep already
  const members = [e]
  const seen = new Set(members)
  const C = world.contacts
  const J = world.components.Joint
  const joints = world.q.joints.dense
  for (let k = 0; k < members.length; k++) {
    const m = members[k]
    /** @param {number} o */
    const visit = (o) => {
      if (o !== 0 && !seen.has(o) && awake.has(o)) {
        seen.add(o)
        members.push(o)
      }
    }
    for (let i = 0; i < C.count; i++) {
      if (!C.touching[i]) continue
      if (C.bodyA[i] === m) visit(C.bodyB[i])
      else if (C.bodyB[i] === m) visit(C.bodyA[i])
    }
    for (let i = 0; i < joints.length; i++) {
      const j = joints[i]
      if (J.a[j] === m) visit(J.b[j])
      else if (J.b[j] === m) visit(J.a[j])
    }
  }
  for (const m of members) {
    if (world.q.keepAwake.has(m))
      throw new Error(
        `putToSleep: body ${m} in the island of ${e} is kept awake (keepAwake); release it first`,
      )
  }
  members.sort((a, b) => a - b)
  const r = members[0]
  R.first[r] = 0
  for (const m of members) {
    sleepMember(world, R, m, r)
    R.sleepTime[m] = world.settings.sleepTime
  }
  commitRemovals(world)
}

/**
 * Body e is jointed to a moving kinematic body: restart its sleep timer if awake, wake its island
 * if asleep.
 * @param {import('../src/world.js').PhysicsWorld} world @param {any} R world.resources.sleep @param {number} e
 */
function keepJointed(world, R, e) {
  if (world.q.awake.has(e)) R.sleepTime[e] = 0
  else if (world.q.sleeping.has(e)) R.toWake.push(e) // woken after the island search (run's end)
}

/** @param {Float64Array} vx @param {Float64Array} vy @param {Float64Array} w @param {number} e */
function moving(vx, vy, w, e) {
  return vx[e] !== 0 || vy[e] !== 0 || w[e] !== 0
}

/** @param {Int32Array} parent @param {number} e @returns {number} */
function find(parent, e) {
  while (parent[e] !== e) {
    parent[e] = parent[parent[e]] // path halving
    e = parent[e]
  }
  return e
}

/** @param {Int32Array} parent @param {number} a @param {number} b */
function union(parent, a, b) {
  const ra = find(parent, a),
    rb = find(parent, b)
  // the smaller id becomes the root: deterministic whatever the contact order
  if (ra < rb) parent[rb] = ra
  else if (rb < ra) parent[ra] = rb
}

/**
 * Wake e's whole sleeping island (or, for an awake body, restart its sleep timer).
 * @param {import('../src/world.js').PhysicsWorld} world @param {number} e
 */
function wakeIsland(world, e) {
  const R = world.resources.sleep
  const Sleeping = world.components.Sleeping
  if (!hasComponent(world, e, Sleeping)) {
    R.sleepTime[e] = 0
    return
  }
  const r = R.root[e]
  let m = R.first[r]
  while (m !== 0) {
    const nextM = R.next[m]
    if (hasComponent(world, m, Sleeping)) removeComponent(world, m, Sleeping)
    R.sleepTime[m] = 0
    resetSolverBody(world, m)
    R.next[m] = 0
    m = nextM
  }
  R.first[r] = 0
  // e itself, in case the island list was lost (it always holds e; this is belt and braces)
  if (hasComponent(world, e, Sleeping)) removeComponent(world, e, Sleeping)
  commitRemovals(world)
}

/**
 * Removing a body wakes its island and everything touching it (sleeping contacts are kept in
 * the store, so a sleeping pile on a removed ground is found here).
 * @param {import('../src/world.js').PhysicsWorld} world @param {number} e
 */
function onRemoveBody(world, e) {
  if (!hasComponent(world, e, world.components.Body)) return
  wakeIsland(world, e)
  world.resources.sleep.sleepTime[e] = 0 // a recycled id starts its sleep timer from zero
  const C = world.contacts
  if (!C) return
  for (let i = 0; i < C.count; i++) {
    if (C.bodyA[i] === e && C.bodyB[i] !== 0) wakeIsland(world, C.bodyB[i])
    else if (C.bodyB[i] === e && C.bodyA[i] !== 0) wakeIsland(world, C.bodyA[i])
  }
}

// ---- snapshot state (src/pipeline.js SystemState): what the sleep system keeps between steps --
// the timers and the sleeping islands' member lists; parent, islandMin, toSleep and toWake are
// rebuilt by every run.
const SLEEP_LISTS = /** @type {const} */ (['first', 'next', 'root'])

/**
 * @param {import('../src/world.js').PhysicsWorld} world
 * @param {import('../src/snapshot-codec.js').SaveContext} ctx
 */
function saveSleep(world, { n }) {
  const R = world.resources.sleep
  return {
    sleepTime: pack(R.sleepTime, n),
    first: pack(R.first, n),
    next: pack(R.next, n),
    root: pack(R.root, n),
  }
}

/**
 * @param {import('../src/world.js').PhysicsWorld} world @param {unknown} data
 * @param {import('../src/snapshot-codec.js').RestoreContext} ctx
 */
function loadSleep(world, data, { where, n, maxId }) {
  const R = world.resources.sleep
  const s = record(where, data, ['sleepTime', ...SLEEP_LISTS])
  unpackInto(`${where}.sleepTime`, s.sleepTime, R.sleepTime, n)
  for (const f of SLEEP_LISTS) {
    unpackInto(`${where}.${f}`, s[f], R[f], n)
    for (let e = 0; e < n; e++)
      if (R[f][e] < 0 || R[f][e] > maxId) throw new Error(`${where}.${f}[${e}] is not an id`)
  }
}
