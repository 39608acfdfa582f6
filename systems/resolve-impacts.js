import { SHAPE_CAPSULE, SHAPE_CIRCLE, SHAPE_POLYGON } from '../components/shape.js'
import { emitContactEvents } from '../src/collision/events.js'
import {
  createImpactBlock,
  I_C,
  I_OX,
  I_OY,
  I_P1X,
  I_P1Y,
  I_P2X,
  I_P2Y,
  I_R,
  I_RC,
  I_S,
  I_TMAX,
  I_VX,
  I_VY,
  I_X,
  I_Y,
  impactTimeDiscCapsuleBlock,
  impactTimeDiscPolygonBlock,
  impactTimeDiscs,
  TOI_NX,
  TOI_NY,
  TOI_SEP,
  TOI_SNX,
  TOI_SNY,
  TOI_SIZE,
  TOI_T,
} from '../src/collide/impact-time.js'
import { defineSystem, Phase } from '../src/pipeline.js'
import { warnOnce } from '../src/world.js'

/** pair kinds the resolver handles */
const DISCS = 1
const DISC_POLYGON = 2
const DISC_CAPSULE = 3

/**
 * Exact, time-ordered impacts (event-driven collision): a scene lists this system instead of
 * solveContacts and integratePositions when it needs collisions to be exact two-body impacts, as
 * a textbook treats them: elastic balls in a box, Newton's cradle. The soft contact solve
 * resolves every contact of a step at once, so when three bodies meet within one step (a ball
 * bounced off a wall into its neighbour) the second impact sees velocities the first has already
 * mixed and is partly inelastic; here every impact happens at its own instant.
 *
 * Per substep h (after gravity and the joints' solve have set the velocities): the time of first
 * contact of every candidate pair under constant velocity (src/collide/impact-time.js) is
 * computed, the earliest impact is taken, its two bodies are moved to that instant (each body
 * keeps its own clock), the impulse J = −(1 + e)·v_n / (1/m_A + 1/m_B) is applied along the
 * normal with Coulomb friction (|J_t| ≤ μ·J), and only the times of the pairs of those two bodies
 * are recomputed; then the next. At the end every body moves on to the end of the substep. Every
 * impact conserves momentum exactly and, at e = 1 without friction, kinetic energy exactly, so a
 * box of elastic balls keeps its energy to round-off (docs/physics.md, "Exact impacts").
 *
 * Candidate pairs are this step's contact manifolds (detectContacts finds every pair within the
 * speculative distance plus the step's motion). Handled: disc–disc (any body types), and a disc
 * against a static or kinematic polygon or capsule (walls, platforms: they do not turn within the
 * substep), each a single-shape body. Other pairs (two dynamic boxes, a compound's parts) are not
 * resolved: a one-time warning names them; such
 * scenes use solveContacts. Resting contact (a pile under gravity: touching pairs approaching
 * slower than 2·g·h) is held by a projected Gauss–Seidel solve at e = 0 (selectResting). A pair
 * struck a third time in a substep joins that solve; an impact passes its blow on to the struck
 * bodies' resting pairs as further impacts where it makes them approach faster than 2·g·h and as
 * a local resting solve elsewhere (afterImpact), and only the pairs of bodies whose velocity
 * changed are retimed, so the work of a substep grows with the contacts, not with contacts times
 * impacts. Past 8 impacts per pair per substep the remaining approaching contacts are stopped
 * (e = 0). Deep overlaps of discs (a body spawned or dragged into another) are separated
 * by moving the bodies apart at most maxPushout·h per substep, without adding velocity.
 *
 * Reads world.contacts (the awake manifolds), Mass, shapes; writes Position, Angle, Velocity,
 * AngularVelocity, world.solverBodies, the manifolds' impulses and world.events (begin/end).
 */
export const resolveImpacts = defineSystem({
  name: 'resolveImpacts',
  phase: Phase.Substep,
  requires: ['contacts'],
  provides: ['positionIntegration', 'exactImpacts'],
  setup(world) {
    const cap = world.settings.capacity
    world.resources.impactResolver = {
      /** candidate pairs of this step: bodies, kind, manifold, time of impact, normal */
      count: 0,
      a: new Int32Array(1024),
      b: new Int32Array(1024),
      kind: new Uint8Array(1024),
      man: new Int32Array(1024),
      toi: new Float64Array(1024),
      nx: new Float64Array(1024),
      ny: new Float64Array(1024),
      /** disc–wall pairs: separation and normal of the closest features at the substep's start */
      sep: new Float64Array(1024),
      snx: new Float64Array(1024),
      sny: new Float64Array(1024),
      /** resting-contact solve: selected pairs, accumulated normal and tangent impulses */
      rest: new Uint8Array(1024),
      hits: new Uint8Array(1024),
      mu: new Float64Array(1024),
      accN: new Float64Array(1024),
      accT: new Float64Array(1024),
      /** the local resting solves: a ring of pairs to solve, in-ring flags, updates per pair this substep */
      ring: new Int32Array(1024),
      inRing: new Uint8Array(1024),
      solves: new Uint8Array(1024),
      /** bodies whose velocity the local resting solve changed (1; 2 once their pairs are retimed) */
      dirty: new Uint8Array(cap),
      dirtyList: new Int32Array(cap),
      dirtyN: 0,
      /**
       * doubles the impact loop hands to its helpers (a double passed to or returned from a call
       * V8 does not inline is boxed): [0] the last pair update's change, [1] vRest, [2] tolV
       */
      scratch: new Float64Array(3),
      /** work done since setup: pair visits (times of impact computed, resting-solve pair updates) */
      visits: 0,
      slop: world.settings.linearSlop,
      /** pairs of each body: head[e] → slot (2p: as a, 2p + 1: as b) → next[slot] → … → −1 */
      head: new Int32Array(cap).fill(-1),
      next: new Int32Array(2048),
      /** pending impacts: a binary min-heap of (time, pair, version); stale entries are skipped */
      ver: new Uint32Array(1024),
      heapT: new Float64Array(4096),
      heapP: new Int32Array(4096),
      heapV: new Uint32Array(4096),
      heapN: 0,
      /** each body's own clock within the substep, s */
      clock: new Float64Array(cap),
      out: new Float64Array(TOI_SIZE),
      /** the wall kernels' inputs (impact block) */
      ib: createImpactBlock(),
    }
  },
  stages: {
    prepare: collectPairs,
    integratePositions: resolveSubstep,
    storeImpulses(world) {
      storeResting(world)
      emitContactEvents(world)
    },
  },
})

/**
 * @typedef {object} ImpactResolver
 * @property {number} count
 * @property {Int32Array} a @property {Int32Array} b @property {Uint8Array} kind
 * @property {Int32Array} man @property {Float64Array} toi
 * @property {Float64Array} nx @property {Float64Array} ny
 * @property {Float64Array} sep @property {Float64Array} snx @property {Float64Array} sny
 * @property {Uint8Array} rest @property {Uint8Array} hits @property {Float64Array} mu
 * @property {Float64Array} accN @property {Float64Array} accT
 * @property {Int32Array} ring @property {Uint8Array} inRing @property {Uint8Array} solves
 * @property {Uint8Array} dirty @property {Int32Array} dirtyList
 * @property {number} dirtyN @property {Float64Array} scratch @property {number} visits
 * @property {number} slop
 * @property {Int32Array} head @property {Int32Array} next @property {Uint32Array} ver
 * @property {Float64Array} heapT @property {Int32Array} heapP @property {Uint32Array} heapV
 * @property {number} heapN
 * @property {Float64Array} clock @property {Float64Array} out @property {Float64Array} ib
 * @property {ImpactContext} [ctx]
 */

/**
 * Once per step: the candidate pairs from this step's awake manifolds, with the disc as body B
 * of a disc–wall pair (normals then point from the wall to the disc, as the kernels give them).
 * @param {import('../src/world.js').PhysicsWorld} world
 */
function collectPairs(world) {
  const R = /** @type {ImpactResolver} */ (world.resources.impactResolver)
  const C = world.contacts
  const type = world.components.Shape.type
  const invMass = world.components.Mass.invMass
  for (let p = 0; p < R.count; p++) R.head[R.a[p]] = R.head[R.b[p]] = -1
  let n = 0
  if (C.awakeCount > R.a.length) grow(R, C.awakeCount)
  for (let i = 0; i < C.awakeCount; i++) {
    C.maxNormalImpulse[2 * i] = C.maxNormalImpulse[2 * i + 1] = 0
    const a = C.bodyA[i],
      b = C.bodyB[i]
    // a compound's part (shape ≠ body) is not resolved: the discs here are whole bodies
    const single = C.shapeA[i] === a && C.shapeB[i] === b
    const ta = single ? type[a] : 0,
      tb = single ? type[b] : 0
    let kind = 0,
      wall = 0,
      disc = 0
    if (ta === SHAPE_CIRCLE && tb === SHAPE_CIRCLE) {
      kind = DISCS
      wall = a
      disc = b
    } else if (ta === SHAPE_CIRCLE || tb === SHAPE_CIRCLE) {
      wall = ta === SHAPE_CIRCLE ? b : a
      disc = ta === SHAPE_CIRCLE ? a : b
      const tw = type[wall]
      if (invMass[wall] === 0)
        kind = tw === SHAPE_POLYGON ? DISC_POLYGON : tw === SHAPE_CAPSULE ? DISC_CAPSULE : 0
    }
    if (kind === 0) {
      warnOnce(
        world,
        'resolveImpacts-pair',
        `resolveImpacts: bodies ${a} and ${b} (shape types ${type[C.shapeA[i]]}, ${type[C.shapeB[i]]}) are not resolved: it handles ` +
          'disc–disc pairs and discs against static or kinematic polygons and capsules (single-shape bodies); use solveContacts for other shapes',
      )
      continue
    }
    R.a[n] = wall
    R.b[n] = disc
    R.kind[n] = kind
    R.man[n] = i
    // the resting solve's impulses, carried from last step by detection's matching (warm start);
    // the store's sign convention is for the manifold's own (A, B) order, which a wall–disc pair keeps
    R.mu[n] = C.friction[i]
    R.accN[n] = C.normalImpulse[2 * i]
    R.accT[n] = a === wall ? C.tangentImpulse[2 * i] : -C.tangentImpulse[2 * i]
    R.next[2 * n] = R.head[wall]
    R.head[wall] = 2 * n
    R.next[2 * n + 1] = R.head[disc]
    R.head[disc] = 2 * n + 1
    n++
  }
  R.count = n
}

/**
 * After the last substep: the resting solve's impulses go back to the store, for next step's
 * warm start (a pile then starts each step already holding its weight).
 * @param {import('../src/world.js').PhysicsWorld} world
 */
function storeResting(world) {
  const R = /** @type {ImpactResolver} */ (world.resources.impactResolver)
  const C = world.contacts
  for (let p = 0; p < R.count; p++) {
    const i = R.man[p]
    if (R.accN[p] > 0) {
      // a resting contact touches (events); its impulse counts once, not once per substep
      C.stepImpulse[2 * i] += R.accN[p]
      if (R.accN[p] > C.maxNormalImpulse[2 * i]) C.maxNormalImpulse[2 * i] = R.accN[p]
    }
    C.normalImpulse[2 * i] = R.accN[p]
    C.tangentImpulse[2 * i] = R.a[p] === C.bodyA[i] ? R.accT[p] : -R.accT[p]
    C.normalImpulse[2 * i + 1] = C.tangentImpulse[2 * i + 1] = 0
  }
}

/** @param {ImpactResolver} R @param {number} need */
function grow(R, need) {
  let m = R.a.length
  while (m < need) m *= 2
  R.a = new Int32Array(m)
  R.b = new Int32Array(m)
  R.kind = new Uint8Array(m)
  R.man = new Int32Array(m)
  R.toi = new Float64Array(m)
  R.nx = new Float64Array(m)
  R.ny = new Float64Array(m)
  R.sep = new Float64Array(m)
  R.snx = new Float64Array(m)
  R.sny = new Float64Array(m)
  R.next = new Int32Array(2 * m)
  R.ver = new Uint32Array(m)
  R.rest = new Uint8Array(m)
  R.hits = new Uint8Array(m)
  R.mu = new Float64Array(m)
  R.accN = new Float64Array(m)
  R.accT = new Float64Array(m)
  R.ring = new Int32Array(m)
  R.inRing = new Uint8Array(m)
  R.solves = new Uint8Array(m)
}

/**
 * The arrays the resolver reads and writes, hoisted once (component stores never reallocate).
 * @typedef {object} ImpactContext
 * @property {Float64Array} px @property {Float64Array} py @property {Float64Array} ang
 * @property {Float64Array} vx @property {Float64Array} vy @property {Float64Array} w
 * @property {Float64Array} im @property {Float64Array} ii
 * @property {Float64Array} radius
 * @property {Uint32Array} pstart @property {Uint8Array} pcount
 * @property {Float64Array} k1x @property {Float64Array} k1y @property {Float64Array} k2x
 * @property {Float64Array} k2y @property {Float64Array} krad
 * @property {Float64Array} verts @property {Float64Array} norms
 * @property {Float64Array} dpx @property {Float64Array} dpy @property {Float64Array} dqc @property {Float64Array} dqs
 * @property {Float64Array} clock
 */

/**
 * @param {import('../src/world.js').PhysicsWorld} world
 * @param {ImpactResolver} R
 * @returns {ImpactContext}
 */
function context(world, R) {
  const c = world.components
  const sb = world.solverBodies
  return {
    px: c.Position.x,
    py: c.Position.y,
    ang: c.Angle.value,
    vx: c.Velocity.x,
    vy: c.Velocity.y,
    w: c.AngularVelocity.value,
    im: c.Mass.invMass,
    ii: c.Mass.invInertia,
    radius: c.Circle.radius,
    pstart: /** @type {Uint32Array} */ (c.Polygon.start),
    pcount: /** @type {Uint8Array} */ (c.Polygon.count),
    k1x: c.Capsule.p1x,
    k1y: c.Capsule.p1y,
    k2x: c.Capsule.p2x,
    k2y: c.Capsule.p2y,
    krad: c.Capsule.radius,
    verts: world.shapes.verts,
    norms: world.shapes.norms,
    dpx: sb.dpx,
    dpy: sb.dpy,
    dqc: sb.dqc,
    dqs: sb.dqs,
    clock: R.clock,
  }
}

/**
 * One substep of length h: impacts in time order, then every body moved to the end.
 * @param {import('../src/world.js').PhysicsWorld} world
 * @param {number} h
 */
function resolveSubstep(world, h) {
  const R = /** @type {ImpactResolver} */ (world.resources.impactResolver)
  const X = (R.ctx ??= context(world, R))
  const C = world.contacts
  const clock = R.clock
  const n = R.count
  const pa = R.a,
    pb = R.b,
    toi = R.toi
  R.rest.fill(0, 0, n)
  R.hits.fill(0, 0, n)
  R.solves.fill(0, 0, n)
  for (let p = 0; p < n; p++) pairTime(R, X, p, h)
  if (n > 0 && separateOverlaps(world, R, X, h)) for (let p = 0; p < n; p++) pairTime(R, X, p, h)
  // resting contacts first: touching pairs that approach no faster than gravity makes them in a
  // substep or two are held by a sequential-impulse solve (e = 0), not bounced one at a time
  const g = world.gravity
  const vRest = 2 * Math.sqrt(g.x * g.x + g.y * g.y) * h
  if (n > 0 && vRest > 0 && selectResting(R, X, vRest)) {
    solveResting(R, X)
    for (let p = 0; p < n; p++) pairTime(R, X, p, h)
  }
  queueAll(R)
  // Bodies pressed together can ask for impacts without end at one instant (a ball dropped on
  // one that rests on the floor: at e < 1 the three bounce back and forth in a geometric series).
  // A pair struck a third time in one substep joins the resting solve instead; past `limit`
  // impacts in all, the rest are stopped (e = 0); past twice that, the substep gives up. After
  // each impact only what it reaches is solved and retimed (afterImpact): a pile's impacts cost
  // their neighbourhoods, not the whole pile each.
  const limit = 8 * n + 8
  R.scratch[1] = vRest
  R.scratch[2] = PASS_ON * vRest
  let impacts = 0
  for (;;) {
    const best = popImpact(R)
    if (best < 0) break
    const tBest = toi[best]
    const a = pa[best],
      b = pb[best]
    advance(X, a, tBest)
    advance(X, b, tBest)
    const m = R.man[best]
    applyImpact(X, C, a, b, R.nx[best], R.ny[best], impacts < limit, m)
    impacts++
    if (impacts > 2 * limit) break // even stopping every contact did not end it: give up here
    const third = ++R.hits[best] > 2
    if (third) {
      R.rest[best] = 1
      R.snx[best] = R.nx[best]
      R.sny[best] = R.ny[best]
      R.accN[best] = R.accT[best] = 0
    }
    afterImpact(R, X, best, third ? 1 : 0, h)
  }
  // every body on to the end of the substep
  for (let pass = 0; pass < 2; pass++) {
    const ids = pass === 0 ? world.q.awake.dense : world.q.kinematic.dense
    for (let i = 0; i < ids.length; i++) {
      const e = ids[i]
      advance(X, e, h)
      clock[e] = 0
    }
  }
  // static bodies are in no list above: their clocks, moved by impacts, go back to 0 here
  for (let p = 0; p < n; p++) clock[pa[p]] = clock[pb[p]] = 0
}

/**
 * After the impact of pair p: the resting pairs of its two bodies that the blow makes approach
 * faster than vRest (R.scratch[1]) carry it on as impacts (a ball dropped on one lying on the
 * floor drives it into the floor; a Newton's cradle passes it down the row), unless `absorb` (p
 * was struck a third time and has joined the resting solve: the blow is then absorbed); the
 * others, with p if it rests, are solved again from there outwards (solveRing). Then only the
 * pairs of the bodies whose velocity changed are retimed: the cost is that of the neighbourhood
 * the impact reaches, not of every pair.
 * @param {ImpactResolver} R @param {ImpactContext} X @param {number} p
 * @param {number} absorb 1 or 0 @param {number} h
 */
function afterImpact(R, X, p, absorb, h) {
  const { vx, vy } = X
  const vRest = R.scratch[1]
  const ring = R.ring,
    inRing = R.inRing
  let size = 0
  if (R.rest[p] === 1) {
    ring[size++] = p
    inRing[p] = 1
  }
  for (let k = 0; k < 2; k++) {
    const e = k === 0 ? R.a[p] : R.b[p]
    markDirty(R, X, e)
    for (let slot = R.head[e]; slot >= 0; slot = R.next[slot]) {
      const q = slot >> 1
      if (R.rest[q] === 0 || inRing[q] === 1) continue
      const a = R.a[q],
        b = R.b[q]
      const vn = (vx[b] - vx[a]) * R.snx[q] + (vy[b] - vy[a]) * R.sny[q]
      if (absorb === 0 && vn < -vRest) R.rest[q] = 0
      else {
        ring[size++] = q
        inRing[q] = 1
      }
    }
  }
  if (size > 0) solveRing(R, X, size)
  retimeDirty(R, X, h)
}

/** @param {ImpactResolver} R  every pair with an impact ahead, into a fresh queue */
function queueAll(R) {
  R.heapN = 0
  for (let p = 0; p < R.count; p++) queue(R, p)
}

/**
 * Queue pair p's current time of impact (a new version: its older entries become stale).
 * @param {ImpactResolver} R @param {number} p
 */
function queue(R, p) {
  const v = ++R.ver[p]
  const t = R.toi[p]
  if (t < 0 || R.rest[p] === 1) return
  if (R.heapN === R.heapT.length) {
    const m = 2 * R.heapN
    const T = new Float64Array(m),
      P = new Int32Array(m),
      V = new Uint32Array(m)
    T.set(R.heapT)
    P.set(R.heapP)
    V.set(R.heapV)
    R.heapT = T
    R.heapP = P
    R.heapV = V
  }
  const T = R.heapT,
    P = R.heapP,
    V = R.heapV
  // sift up; ties by pair index, so the order depends only on the state
  let i = R.heapN++
  while (i > 0) {
    const up = (i - 1) >> 1
    if (T[up] < t || (T[up] === t && P[up] < p)) break
    T[i] = T[up]
    P[i] = P[up]
    V[i] = V[up]
    i = up
  }
  T[i] = t
  P[i] = p
  V[i] = v
}

/**
 * The pair of the earliest pending impact, or −1 (stale entries, superseded by a newer time or
 * a move to the resting solve, are dropped on the way).
 * @param {ImpactResolver} R
 * @returns {number}
 */
function popImpact(R) {
  const T = R.heapT,
    P = R.heapP,
    V = R.heapV
  while (R.heapN > 0) {
    const p = P[0],
      v = V[0]
    // remove the root: the last entry sifts down from the top
    const n = --R.heapN
    const t = T[n],
      q = P[n],
      w = V[n]
    let i = 0
    for (;;) {
      let c = 2 * i + 1
      if (c >= n) break
      if (c + 1 < n && (T[c + 1] < T[c] || (T[c + 1] === T[c] && P[c + 1] < P[c]))) c++
      if (t < T[c] || (t === T[c] && q < P[c])) break
      T[i] = T[c]
      P[i] = P[c]
      V[i] = V[c]
      i = c
    }
    T[i] = t
    P[i] = q
    V[i] = w
    if (v === R.ver[p] && R.rest[p] === 0) return p
  }
  return -1
}

/**
 * Time of impact of candidate p from the later of its two bodies' clocks (each body is where
 * its clock says), written to R.toi[p] as an absolute time in the substep, or −1.
 * @param {ImpactResolver} R @param {ImpactContext} X @param {number} p @param {number} h
 */
function pairTime(R, X, p, h) {
  R.visits++
  const a = R.a[p],
    b = R.b[p]
  const ca = X.clock[a],
    cb = X.clock[b]
  const t0 = ca > cb ? ca : cb
  const tMax = h - t0
  // both bodies at t0
  const ax = X.px[a] + X.vx[a] * (t0 - ca),
    ay = X.py[a] + X.vy[a] * (t0 - ca)
  const bx = X.px[b] + X.vx[b] * (t0 - cb),
    by = X.py[b] + X.vy[b] * (t0 - cb)
  const rvx = X.vx[b] - X.vx[a],
    rvy = X.vy[b] - X.vy[a]
  const out = R.out
  let t = -1
  const kind = R.kind[p]
  if (kind === DISCS) {
    t = impactTimeDiscs(bx - ax, by - ay, rvx, rvy, X.radius[a] + X.radius[b], tMax, out)
  } else {
    // the wall does not turn within the substep: its pose at t0
    const th = X.ang[a] + X.w[a] * (t0 - ca)
    const c = Math.cos(th),
      s = Math.sin(th)
    // the wall kernels read their doubles from the impact block (a dozen scalar arguments to a
    // call V8 does not inline were boxed: 4 KB a step on the circles scene)
    const ib = R.ib
    ib[I_OX] = bx
    ib[I_OY] = by
    ib[I_VX] = rvx
    ib[I_VY] = rvy
    ib[I_R] = X.radius[b]
    ib[I_TMAX] = tMax
    ib[I_X] = ax
    ib[I_Y] = ay
    ib[I_C] = c
    ib[I_S] = s
    if (kind === DISC_POLYGON) {
      impactTimeDiscPolygonBlock(ib, X.verts, X.norms, X.pstart[a], X.pcount[a], out)
    } else {
      ib[I_P1X] = X.k1x[a]
      ib[I_P1Y] = X.k1y[a]
      ib[I_P2X] = X.k2x[a]
      ib[I_P2Y] = X.k2y[a]
      ib[I_RC] = X.krad[a]
      impactTimeDiscCapsuleBlock(ib, out)
    }
    t = out[TOI_T]
  }
  if (kind !== DISCS) {
    R.sep[p] = out[TOI_SEP]
    R.snx[p] = out[TOI_SNX]
    R.sny[p] = out[TOI_SNY]
  }
  if (t < 0) {
    R.toi[p] = -1
    return
  }
  R.toi[p] = t0 + t
  R.nx[p] = out[TOI_NX]
  R.ny[p] = out[TOI_NY]
}

/**
 * The impact of disc b on body a (a disc or a wall) along the unit normal n from a to b, both at
 * the instant of contact: normal impulse J = −(1 + e)·v_n / (1/m_A + 1/m_B) (a disc's surface
 * point along n has no lever arm), e the pair's restitution, or 0 below its threshold or when
 * `bounce` is false; Coulomb friction with the tangential effective mass of the two contact
 * points (lever arms r_A, r_B along the tangent: the radii). Momentum is conserved exactly; at
 * e = 1, μ = 0 so is kinetic energy (docs/physics.md, "Exact impacts").
 * @param {ImpactContext} X
 * @param {import('../src/collision/contact-store.js').ContactStore} C
 * @param {number} a @param {number} b @param {number} nx @param {number} ny
 * @param {boolean} bounce @param {number} m the pair's manifold (material, events)
 */
function applyImpact(X, C, a, b, nx, ny, bounce, m) {
  const { vx, vy, w, im, ii } = X
  const ra = X.radius[a], // a wall's (polygon's) value here is 0 or unrelated: it has no inverse mass
    rb = X.radius[b]
  // contact point offsets: r_A = +ra·n from a's centre (discs; a wall does not move), r_B = −rb·n
  const ma = im[a],
    mb = im[b]
  const ia = ii[a],
    ib = ii[b]
  const rAx = ma > 0 ? ra * nx : 0,
    rAy = ma > 0 ? ra * ny : 0
  const rBx = -rb * nx,
    rBy = -rb * ny
  // relative velocity of the contact points, v_B + ω_B × r_B − v_A − ω_A × r_A
  const dvx = vx[b] - w[b] * rBy - vx[a] + w[a] * rAy
  const dvy = vy[b] + w[b] * rBx - vy[a] - w[a] * rAx
  const vn = dvx * nx + dvy * ny
  if (vn >= 0) return
  const kn = ma + mb
  if (kn === 0) return
  const e = bounce && -vn >= C.restitutionThreshold[m] ? C.restitution[m] : 0
  const jn = (-(1 + e) * vn) / kn
  // tangent t = (n_y, −n_x); its lever arms r × t are the radii (r ∥ n)
  const tx = ny,
    ty = -nx
  const vt = dvx * tx + dvy * ty
  const rtA = rAx * ty - rAy * tx,
    rtB = rBx * ty - rBy * tx
  const kt = ma + mb + ia * rtA * rtA + ib * rtB * rtB
  let jt = kt > 0 ? -vt / kt : 0
  const maxT = C.friction[m] * jn
  jt = jt > maxT ? maxT : jt < -maxT ? -maxT : jt
  const Px = jn * nx + jt * tx,
    Py = jn * ny + jt * ty
  pushPair(X, a, b, Px, Py, rAx, rAy, rBx, rBy)
  C.stepImpulse[2 * m] += jn
  if (jn > C.maxNormalImpulse[2 * m]) C.maxNormalImpulse[2 * m] = jn
}

/** Gauss–Seidel sweeps of the resting-contact solve */
const RESTING_SWEEPS = 8
/**
 * Updates of one resting pair by the local solves after impacts (solveRing), per substep: a
 * budget of twice the sweeps, so those solves cost at most what two resting solves do, however
 * many impacts a pile takes in a substep.
 */
const LOCAL_SOLVES = 2 * RESTING_SWEEPS
/**
 * A local solve passes a change on while it moves a pair's relative velocity by more than this
 * fraction of vRest (what the resting contacts tolerate as approach: selectResting).
 */
const PASS_ON = 0.1

/**
 * Resting contact (a pile under gravity): an exact impact per contact would have to be repeated
 * without end at one instant, since gravity presses every contact of the pile again in every
 * substep. The pairs touching at the substep's start (closest features within linearSlop) whose
 * normal approach is slower than vRest (twice what gravity adds in a substep) are solved together
 * instead, by sequential impulses with accumulated clamping (λ_n ≥ 0, |λ_t| ≤ μ·λ_n: Catto's
 * projected Gauss–Seidel) to zero approach speed, which is what an inelastic touch does, warm
 * started from the last substep's impulses (and last step's, through the contact store). Faster
 * approaches are left to the impacts. selectResting marks the pairs and applies the warm start;
 * it returns whether any pair was marked.
 * @param {ImpactResolver} R @param {ImpactContext} X
 * @param {number} vRest m/s
 * @returns {boolean}
 */
function selectResting(R, X, vRest) {
  const { vx, vy, w, im, ii, radius } = X
  const n = R.count
  let m = 0
  // select: touching now and approaching slowly; the normal from a to b goes to snx/sny
  for (let p = 0; p < n; p++) {
    R.rest[p] = 0
    const a = R.a[p],
      b = R.b[p]
    let nx = 0,
      ny = 0
    if (R.kind[p] === DISCS) {
      const dx = X.px[b] - X.px[a],
        dy = X.py[b] - X.py[a]
      const d = Math.sqrt(dx * dx + dy * dy)
      if (d === 0 || d > radius[a] + radius[b] + R.slop) {
        R.accN[p] = R.accT[p] = 0
        continue
      }
      nx = dx / d
      ny = dy / d
      R.snx[p] = nx
      R.sny[p] = ny
    } else {
      if (R.sep[p] > R.slop) {
        R.accN[p] = R.accT[p] = 0
        continue
      }
      nx = R.snx[p]
      ny = R.sny[p]
    }
    const vn = (vx[b] - vx[a]) * nx + (vy[b] - vy[a]) * ny
    if (vn < -vRest) {
      // a real impact: the time-ordered pass takes it
      R.accN[p] = R.accT[p] = 0
      continue
    }
    R.rest[p] = 1
    m++
  }
  // warm start, once every pair is chosen (it changes the velocities the choice reads): what
  // held each contact in the last substep
  for (let p = 0; p < n; p++) {
    if (R.rest[p] === 0) continue
    const a = R.a[p],
      b = R.b[p]
    const nx = R.snx[p],
      ny = R.sny[p]
    const jn = R.accN[p],
      jt = R.accT[p]
    if (jn === 0 && jt === 0) continue
    const ra = im[a] > 0 ? radius[a] : 0,
      rb = radius[b]
    const tx = ny,
      ty = -nx
    const Px = jn * nx + jt * tx,
      Py = jn * ny + jt * ty
    // lever arms along n: only the tangential part turns the discs (r × P = ±r·jt); pushPair
    // written out (its doubles were boxed here, where V8 does not inline it: 150 KB a step in a
    // 192-ball pile)
    const rAx = ra * nx,
      rAy = ra * ny,
      rBx = -rb * nx,
      rBy = -rb * ny
    vx[a] -= im[a] * Px
    vy[a] -= im[a] * Py
    w[a] -= ii[a] * (rAx * Py - rAy * Px)
    vx[b] += im[b] * Px
    vy[b] += im[b] * Py
    w[b] += ii[b] * (rBx * Py - rBy * Px)
  }
  return m > 0
}

/**
 * The sweeps of the resting solve over the pairs marked rest, normals in snx/sny (from a to b).
 * @param {ImpactResolver} R @param {ImpactContext} X
 */
function solveResting(R, X) {
  const n = R.count
  for (let it = 0; it < RESTING_SWEEPS; it++) {
    for (let p = 0; p < n; p++) if (R.rest[p] === 1) solvePair(R, X, p)
  }
  R.visits += RESTING_SWEEPS * n
}

/**
 * One projected Gauss–Seidel update of resting pair p (normal from a to b in snx/sny): its
 * accumulated normal impulse to zero approach, λ_n ≥ 0, then friction, |λ_t| ≤ μ·λ_n.
 * @param {ImpactResolver} R @param {ImpactContext} X @param {number} p
 * The change of the pair's relative velocity it made, |Δλ_n|·k_n + |Δλ_t|·k_t (m/s), goes to
 * R.scratch[0].
 */
function solvePair(R, X, p) {
  const { vx, vy, w, im, ii, radius } = X
  const a = R.a[p],
    b = R.b[p]
  const nx = R.snx[p],
    ny = R.sny[p]
  const ma = im[a],
    mb = im[b],
    ia = ii[a],
    ib = ii[b]
  const ra = ma > 0 ? radius[a] : 0,
    rb = radius[b]
  const rAx = ra * nx,
    rAy = ra * ny,
    rBx = -rb * nx,
    rBy = -rb * ny
  const dvx = vx[b] - w[b] * rBy - vx[a] + w[a] * rAy
  const dvy = vy[b] + w[b] * rBx - vy[a] - w[a] * rAx
  const kn = ma + mb
  R.scratch[0] = 0
  if (kn === 0) return
  const old = R.accN[p]
  let acc = old - (dvx * nx + dvy * ny) / kn
  acc = acc > 0 ? acc : 0
  const jn = acc - old
  R.accN[p] = acc
  const tx = ny,
    ty = -nx
  const rtA = rAx * ty - rAy * tx,
    rtB = rBx * ty - rBy * tx
  const kt = ma + mb + ia * rtA * rtA + ib * rtB * rtB
  const oldT = R.accT[p]
  const maxT = R.mu[p] * acc
  let accT = kt > 0 ? oldT - (dvx * tx + dvy * ty) / kt : 0
  accT = accT > maxT ? maxT : accT < -maxT ? -maxT : accT
  const jt = accT - oldT
  R.accT[p] = accT
  const Px = jn * nx + jt * tx,
    Py = jn * ny + jt * ty
  pushPair(X, a, b, Px, Py, rAx, rAy, rBx, rBy)
  R.scratch[0] = (jn > 0 ? jn : -jn) * kn + (jt > 0 ? jt : -jt) * kt
}

/**
 * The resting solve from the pairs in R.ring[0, seeds) outwards (the resting pairs of bodies an
 * impact has just changed): Gauss–Seidel on a work list, not sweeps over the whole pile. A pair
 * updated passes the change on to the resting pairs of its two bodies (not through a static or
 * kinematic one, whose velocity it does not change) while the change of its relative velocity
 * exceeds tolV (R.scratch[2]), and no pair is updated more than LOCAL_SOLVES times a substep. The rest of the
 * pile is left as the last solve left it, so the cost is that of the pairs the change reaches;
 * bodies whose velocity changed are marked dirty (retimeDirty).
 * @param {ImpactResolver} R @param {ImpactContext} X @param {number} seeds
 */
function solveRing(R, X, seeds) {
  const tolV = R.scratch[2]
  const n = R.count
  const ring = R.ring,
    inRing = R.inRing,
    solves = R.solves,
    im = X.im
  let first = 0,
    size = seeds
  while (size > 0) {
    const p = ring[first]
    first = first + 1 === n ? 0 : first + 1
    size--
    inRing[p] = 0
    solves[p]++
    solvePair(R, X, p)
    const dv = R.scratch[0]
    R.visits++
    if (dv === 0) continue
    const a = R.a[p],
      b = R.b[p]
    markDirty(R, X, a)
    markDirty(R, X, b)
    if (!(dv > tolV)) continue
    for (let k = 0; k < 2; k++) {
      const e = k === 0 ? a : b
      if (im[e] === 0) continue
      for (let slot = R.head[e]; slot >= 0; slot = R.next[slot]) {
        const q = slot >> 1
        if (R.rest[q] === 0 || inRing[q] === 1 || solves[q] >= LOCAL_SOLVES) continue
        let at = first + size
        if (at >= n) at -= n
        ring[at] = q
        inRing[q] = 1
        size++
      }
    }
  }
}

/** @param {ImpactResolver} R @param {ImpactContext} X @param {number} e */
function markDirty(R, X, e) {
  if (R.dirty[e] !== 0 || X.im[e] === 0) return
  R.dirty[e] = 1
  R.dirtyList[R.dirtyN++] = e
}

/**
 * The times of impact of the pairs of the dirty bodies (their velocities changed), queued anew;
 * the other pairs' queued times still hold. Clears the marks.
 * @param {ImpactResolver} R @param {ImpactContext} X @param {number} h
 */
function retimeDirty(R, X, h) {
  const list = R.dirtyList,
    dirty = R.dirty
  for (let i = 0; i < R.dirtyN; i++) {
    const e = list[i]
    for (let slot = R.head[e]; slot >= 0; slot = R.next[slot]) {
      const p = slot >> 1
      // a pair of two dirty bodies once, by the first of them in the list
      const other = (slot & 1) === 0 ? R.b[p] : R.a[p]
      if (dirty[other] === 2 || R.rest[p] === 1) continue
      pairTime(R, X, p, h)
      queue(R, p)
    }
    dirty[e] = 2
  }
  for (let i = 0; i < R.dirtyN; i++) dirty[list[i]] = 0
  R.dirtyN = 0
}

/**
 * Impulse P on b at r_B and −P on a at r_A (offsets from each centre of mass): the one place
 * the impacts, the warm start and the resting solve change velocities.
 * @param {ImpactContext} X @param {number} a @param {number} b @param {number} Px @param {number} Py
 * @param {number} rAx @param {number} rAy @param {number} rBx @param {number} rBy
 */
function pushPair(X, a, b, Px, Py, rAx, rAy, rBx, rBy) {
  const { vx, vy, w, im, ii } = X
  vx[a] -= im[a] * Px
  vy[a] -= im[a] * Py
  w[a] -= ii[a] * (rAx * Py - rAy * Px)
  vx[b] += im[b] * Px
  vy[b] += im[b] * Py
  w[b] += ii[b] * (rBx * Py - rBy * Px)
}

/**
 * Overlaps deeper than linearSlop (a body spawned or dragged into another, a disc squeezed into a
 * wall by a crowd; exact impacts alone never make them) are undone by moving the bodies apart
 * along the normal of their closest features, by at most maxPushout·h this substep, shared in
 * proportion to the inverse masses; velocities are left alone, so nothing is thrown. Returns
 * whether anything moved (the times of impact are then recomputed).
 * @param {import('../src/world.js').PhysicsWorld} world
 * @param {ImpactResolver} R @param {ImpactContext} X @param {number} h
 * @returns {boolean}
 */
function separateOverlaps(world, R, X, h) {
  const slop = world.settings.linearSlop
  const maxMove = world.settings.maxPushout * h
  let moved = false
  for (let p = 0; p < R.count; p++) {
    const a = R.a[p],
      b = R.b[p]
    let ux = 0,
      uy = 0,
      depth = 0
    if (R.kind[p] === DISCS) {
      const dx = X.px[b] - X.px[a],
        dy = X.py[b] - X.py[a]
      const d = Math.sqrt(dx * dx + dy * dy)
      depth = X.radius[a] + X.radius[b] - slop - d
      if (depth <= 0 || d === 0) continue
      ux = dx / d
      uy = dy / d
    } else {
      depth = -R.sep[p] - slop
      if (depth <= 0) continue
      ux = R.snx[p]
      uy = R.sny[p]
    }
    const k = X.im[a] + X.im[b]
    if (k === 0) continue
    const move = depth < maxMove ? depth : maxMove
    const fa = (move * X.im[a]) / k,
      fb = (move * X.im[b]) / k
    X.px[a] -= fa * ux
    X.py[a] -= fa * uy
    X.px[b] += fb * ux
    X.py[b] += fb * uy
    X.dpx[a] -= fa * ux
    X.dpy[a] -= fa * uy
    X.dpx[b] += fb * ux
    X.dpy[b] += fb * uy
    moved = true
  }
  return moved
}

/**
 * Move body e from its clock to time t at its current velocity, and add the motion to the
 * displacement and rotation since the step began (world.solverBodies, which the joints measure
 * their error from), as integratePositions does.
 * @param {ImpactContext} X @param {number} e @param {number} t
 */
function advance(X, e, t) {
  const dt = t - X.clock[e]
  if (dt <= 0) return
  const dx = X.vx[e] * dt,
    dy = X.vy[e] * dt,
    da = X.w[e] * dt
  X.px[e] += dx
  X.py[e] += dy
  X.ang[e] += da
  X.dpx[e] += dx
  X.dpy[e] += dy
  const c = X.dqc[e],
    s = X.dqs[e]
  const c2 = c - da * s,
    s2 = s + da * c
  const inv = 1 / Math.sqrt(c2 * c2 + s2 * s2)
  X.dqc[e] = c2 * inv
  X.dqs[e] = s2 * inv
  X.clock[e] = t
}
