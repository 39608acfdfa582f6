import { defineSystem, Phase } from '../src/pipeline.js'

/**
 * Velocity half of the substep, for every awake dynamic body.
 *
 * The bodies of a joint group (bodies joined by joints, to each other or to the world) without a
 * contact manifold this step integrate gravity and the step's force by velocity Verlet
 * (leapfrog): half the kick, (F/m + g·scale)·h/2, at the start of the substep (stage
 * integrateVelocities), the other half after integratePositions has moved the bodies (stage
 * finishVelocities), before the relax pass. Their substep is then kick(h/2) → solve → drift(h) →
 * kick(h/2) → relax, the shape of RATTLE for constrained motion: the biased solve corrects the
 * positions the drift reaches, the relax pass projects the end-of-substep velocity (second half
 * kick included) onto the joints, so a pendulum bob's velocity stays tangent. The energy then no
 * longer runs half a substep ahead of the position: the rigid pendulum's end-of-step energy swung
 * by ±0.45 % of its swing energy in every swing at 4 substeps, with the split it stays within
 * 0.08 % over 60 s (docs/physics.md, "Rigid pendulum energy"). The force is split with gravity
 * because both are constant over the step (forces are set once per step, before the substeps):
 * split differently, a force that cancels gravity does not cancel it within the substep (a
 * character held on a 30° slope crept 1 cm/s).
 *
 * Every other body keeps symplectic Euler, v += (F/m + g·scale)·h before the solve. A group with
 * a contact: a pile carries its weight through the warm-started biased solve, and with half the
 * kick left to the relax pass (one Gauss–Seidel sweep, nothing warm-started for it) a 20-box
 * pyramid crept 3.3 cm from 10 s to 30 s (bound 1 cm) and a box on a slope with μ > tan θ slid
 * 1.9 mm in 5 s (bound 1 mm). A body without joints: with every contact-free body on velocity
 * Verlet (free flight exact), 2 of 24 seeded rain-1000 piles never slept in 60 s (symplectic
 * Euler: all asleep by 9.6 s). Symplectic Euler is the same leapfrog with the velocity kept half
 * a substep earlier, so the rule is chosen once per step (stage prepare, chooseRule) and a body
 * that changes rule has its velocity shifted by half a kick; either way the velocity a step adds
 * is (F/m + g·scale)·dt.
 *
 * Torque is applied whole in the first stage, then linear and angular drag as an implicit
 * (unconditionally stable) decay v ← v / (1 + h·c/m), the exact backward-Euler step of
 * m·v' = −c·v.
 * Reads Force, Mass, Drag, GravityScale, Joint (a, b), world.contacts and world.contactsPrev (the
 * bodies of this step's and last step's manifolds); writes Velocity, AngularVelocity.
 */
export const integrateVelocities = defineSystem({
  name: 'integrateVelocities',
  phase: Phase.Substep,
  provides: ['velocityIntegration'],
  setup(world) {
    const cap = world.settings.capacity
    world.resources.velocityIntegration = {
      /** touched[e] === gen: body e takes the symplectic Euler rule this step */
      touched: new Uint32Array(cap),
      /** union-find over the joints of awake bodies: parent of each awake body */
      parent: new Int32Array(cap),
      /** per group root: === gen when a body of the group has a manifold now / had one last step */
      now: new Uint32Array(cap),
      before: new Uint32Array(cap),
      /** per group root: === gen when the group has a joint */
      jointed: new Uint32Array(cap),
      /** === gen for the bodies awake this step */
      awake: new Uint32Array(cap),
      gen: 0,
      /** this step has no joints: every awake body takes symplectic Euler (chooseRule) */
      allEuler: true,
    }
  },
  stages: {
    prepare: chooseRule,
    integrateVelocities: kickAndForces,
    finishVelocities: finishKick,
  },
})

/**
 * @typedef {{ touched: Uint32Array, parent: Int32Array, now: Uint32Array, before: Uint32Array, jointed: Uint32Array, awake: Uint32Array, gen: number, allEuler: boolean }} VelocityIntegration
 * @param {import('../src/world.js').PhysicsWorld} world @returns {VelocityIntegration}
 */
function state(world) {
  return /** @type {VelocityIntegration} */ (world.resources.velocityIntegration)
}

/**
 * Once per step, after detection: which rule each awake body takes. The awake bodies are
 * grouped along their joints (union-find; one rule per group, as a joint between a body whose
 * velocity is leapfrog's, at the substep's end, and one whose velocity is symplectic Euler's,
 * half a substep earlier, would couple two instants); a group takes velocity Verlet when it has a
 * joint and none of its bodies has a contact manifold (speculative and sleeping ones included).
 * The same is found for last step from world.contactsPrev (the store detectContacts has just
 * swapped out; after a restore it is the snapshot's, so the rule survives snapshots), and every
 * body whose group changes rule has its velocity shifted by half a kick. Symplectic Euler's
 * velocity is leapfrog's at the half substep (after v += a·h, x += v·h the stored v is
 * v(t − h/2) at the substep's end t; a = F/m + g·scale), so a body that takes symplectic Euler
 * gives back a·h/2 and one that leaves it takes a·h/2: the two rules are one leapfrog across the
 * switch. Unshifted, every switch changed the energy by (h/2)·a·v per unit mass, of one sign at
 * landing and take-off (Newton's cradle, whose end balls leave and rejoin their neighbours,
 * drifted 0.13 % in 60 s).
 * @param {import('../src/world.js').PhysicsWorld} world
 * @param {number} h substep (s)
 */
function chooseRule(world, h) {
  const S = state(world)
  // no joints: every body is free, so every one takes symplectic Euler and none switches (the
  // grouping below would find exactly that); a scene without joints pays nothing for the rule
  S.allEuler = world.q.joints.dense.length === 0
  if (S.allEuler) return
  S.gen = (S.gen + 1) >>> 0 || 1
  const gen = S.gen
  const ids = world.q.awake.dense
  const J = world.components.Joint
  const joints = world.q.joints.dense
  // each loop alone in its function (docs/architecture.md, "Hot loops"); awake[e] === gen: e is
  // awake (a typed-array test in the loops, not a set lookup)
  markAwake(ids, S.parent, S.awake, gen)
  joinGroups(J.a, J.b, joints, S.awake, S.parent, gen)
  markJointed(J.a, J.b, joints, S.awake, S.parent, S.jointed, gen)
  stampGroups(world.contacts, S.awake, S.parent, S.now, gen)
  stampGroups(world.contactsPrev, S.awake, S.parent, S.before, gen)
  const { Velocity, Force, Mass, GravityScale } = world.components
  shiftRules(
    ids,
    h,
    world.gravity,
    S.parent,
    S.jointed,
    S.now,
    S.before,
    S.touched,
    gen,
    Velocity.x,
    Velocity.y,
    Force.x,
    Force.y,
    Mass.invMass,
    GravityScale.value,
  )
}

/**
 * Each awake body its own group, marked awake.
 * @param {ArrayLike<number>} ids @param {Int32Array} parent @param {Uint32Array} awake @param {number} gen
 */
function markAwake(ids, parent, awake, gen) {
  for (let i = 0; i < ids.length; i++) {
    parent[ids[i]] = ids[i]
    awake[ids[i]] = gen
  }
}

/**
 * Union along the joints between awake bodies (the smaller root id becomes the root).
 * @param {Int32Array} ja @param {Int32Array} jb
 * @param {ArrayLike<number>} joints @param {Uint32Array} awake @param {Int32Array} parent @param {number} gen
 */
function joinGroups(ja, jb, joints, awake, parent, gen) {
  for (let i = 0; i < joints.length; i++) {
    const a = ja[joints[i]],
      b = jb[joints[i]]
    if (awake[a] !== gen || awake[b] !== gen) continue
    const ra = findRoot(parent, a),
      rb = findRoot(parent, b)
    if (ra !== rb) parent[ra < rb ? rb : ra] = ra < rb ? ra : rb
  }
}

/**
 * Stamp the group of every awake body of a joint.
 * @param {Int32Array} ja @param {Int32Array} jb
 * @param {ArrayLike<number>} joints @param {Uint32Array} awake @param {Int32Array} parent
 * @param {Uint32Array} jointed @param {number} gen
 */
function markJointed(ja, jb, joints, awake, parent, jointed, gen) {
  for (let i = 0; i < joints.length; i++) {
    const a = ja[joints[i]],
      b = jb[joints[i]]
    if (awake[a] === gen) jointed[findRoot(parent, a)] = gen
    if (awake[b] === gen) jointed[findRoot(parent, b)] = gen
  }
}

/**
 * Each awake body's rule for this step (touched[e] === gen: symplectic Euler), and the half kick
 * a body gives back or takes when its rule changed from last step's.
 * @param {ArrayLike<number>} ids @param {number} h @param {{ x: number, y: number }} g
 * @param {Int32Array} parent @param {Uint32Array} jointed @param {Uint32Array} nowMark @param {Uint32Array} beforeMark (S.now, S.before)
 * @param {Uint32Array} touched @param {number} gen @param {Float64Array} vx @param {Float64Array} vy
 * @param {Float64Array} fx @param {Float64Array} fy @param {Float64Array} im @param {Float64Array} gs
 */
function shiftRules(ids, h, g, parent, jointed, nowMark, beforeMark, touched, gen, vx, vy, fx, fy, im, gs) {
  for (let i = 0; i < ids.length; i++) {
    const e = ids[i]
    const r = findRoot(parent, e)
    const free = jointed[r] !== gen
    const now = free || nowMark[r] === gen,
      was = free || beforeMark[r] === gen
    touched[e] = now ? gen : 0
    if (now === was) continue
    const k = (now ? -0.5 : 0.5) * h
    vx[e] += (fx[e] * im[e] + g.x * gs[e]) * k
    vy[e] += (fy[e] * im[e] + g.y * gs[e]) * k
  }
}

/**
 * Root of e's group, halving the path on the way.
 * @param {Int32Array} parent @param {number} e
 */
function findRoot(parent, e) {
  while (parent[e] !== e) {
    parent[e] = parent[parent[e]]
    e = parent[e]
  }
  return e
}

/**
 * Stamp the group of every awake body of the store's manifolds.
 * @param {import('../src/collision/contact-store.js').ContactStore} C
 * @param {Uint32Array} awake  === gen for the awake bodies
 * @param {Int32Array} parent @param {Uint32Array} mark @param {number} gen
 */
function stampGroups(C, awake, parent, mark, gen) {
  stampBodies(C.bodyA, C.bodyB, C.count, awake, parent, mark, gen)
}

/**
 * stampGroups's loop, alone in its function (docs/architecture.md, "Hot loops").
 * @param {Int32Array} A @param {Int32Array} B @param {number} n @param {Uint32Array} awake
 * @param {Int32Array} parent @param {Uint32Array} mark @param {number} gen
 */
function stampBodies(A, B, n, awake, parent, mark, gen) {
  for (let i = 0; i < n; i++) {
    if (awake[A[i]] === gen) mark[findRoot(parent, A[i])] = gen
    if (awake[B[i]] === gen) mark[findRoot(parent, B[i])] = gen
  }
}

/**
 * v += (F/m + g·scale)·h (body with a contact) or ·h/2 (without), ω += τ/I·h, then the drag decay.
 * @param {import('../src/world.js').PhysicsWorld} world
 * @param {number} h substep (s)
 */
function kickAndForces(world, h) {
  const { Velocity, AngularVelocity, Force, Mass, Drag, GravityScale } = world.components
  const S = state(world)
  kick(
    world.q.awake.dense,
    h,
    world.gravity,
    S.touched,
    S.gen,
    S.allEuler,
    Velocity.x,
    Velocity.y,
    AngularVelocity.value,
    Force.x,
    Force.y,
    Force.torque,
    Mass.invMass,
    Mass.invInertia,
    Drag.linear,
    Drag.angular,
    GravityScale.value,
  )
}

/**
 * kickAndForces's loop, alone in its function (docs/architecture.md, "Hot loops").
 * @param {ArrayLike<number>} ids @param {number} h @param {{ x: number, y: number }} g
 * @param {Uint32Array} touched @param {number} gen @param {boolean} allEuler (VelocityIntegration's)
 * @param {Float64Array} vx @param {Float64Array} vy
 * @param {Float64Array} w @param {Float64Array} fx @param {Float64Array} fy @param {Float64Array} tq
 * @param {Float64Array} im @param {Float64Array} ii @param {Float64Array} dl @param {Float64Array} da
 * @param {Float64Array} gs
 */
function kick(ids, h, g, touched, gen, allEuler, vx, vy, w, fx, fy, tq, im, ii, dl, da, gs) {
  for (let i = 0; i < ids.length; i++) {
    const e = ids[i]
    const m1 = im[e]
    const s = gs[e]
    // the whole kick or half of it, as a product (a choice between h itself and 0.5·h would
    // box the latter at every body: h arrives boxed)
    const k = (allEuler || touched[e] === gen ? 1 : 0.5) * h
    const lin = 1 / (1 + h * dl[e] * m1)
    vx[e] = (vx[e] + (fx[e] * m1 + g.x * s) * k) * lin
    vy[e] = (vy[e] + (fy[e] * m1 + g.y * s) * k) * lin
    w[e] = (w[e] + tq[e] * ii[e] * h) / (1 + h * da[e] * ii[e])
  }
}

/**
 * The second half kick, v += (F/m + g·scale)·h/2, at the positions the drift reached, for the
 * bodies without a contact manifold.
 * @param {import('../src/world.js').PhysicsWorld} world
 * @param {number} h substep (s)
 */
function finishKick(world, h) {
  const S = state(world)
  if (S.allEuler) return
  const { Velocity, Force, Mass, GravityScale } = world.components
  halfKick(
    world.q.awake.dense,
    h,
    world.gravity,
    S.touched,
    S.gen,
    Velocity.x,
    Velocity.y,
    Force.x,
    Force.y,
    Mass.invMass,
    GravityScale.value,
  )
}

/**
 * finishKick's loop, alone in its function (docs/architecture.md, "Hot loops").
 * @param {ArrayLike<number>} ids @param {number} h @param {{ x: number, y: number }} g
 * @param {Uint32Array} touched @param {number} gen (VelocityIntegration's)
 * @param {Float64Array} vx @param {Float64Array} vy
 * @param {Float64Array} fx @param {Float64Array} fy @param {Float64Array} im @param {Float64Array} gs
 */
function halfKick(ids, h, g, touched, gen, vx, vy, fx, fy, im, gs) {
  for (let i = 0; i < ids.length; i++) {
    const e = ids[i]
    if (touched[e] === gen) continue
    const m1 = im[e],
      s = gs[e]
    vx[e] += (fx[e] * m1 + g.x * s) * (0.5 * h)
    vy[e] += (fy[e] * m1 + g.y * s) * (0.5 * h)
  }
}
