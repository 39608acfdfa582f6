import { JOINT_DISTANCE, JOINT_POINTER, JOINT_REVOLUTE, JOINT_ROPE, JOINT_WELD } from '../components/joint.js'
import { spawnWeldJoint } from '../src/joints.js'
import { defineSystem, Phase } from '../src/pipeline.js'
import { softness, warnLongSubstep, writeSoftness } from '../src/solver/softness.js'

/**
 * Joints on the soft-step solver (Box2D v3's joint solver): distance (rigid rod or implicit
 * spring), revolute (shared point), weld (shared point and angle) and pointer (soft drag).
 *
 * Same sequence as the contacts: prepare once per step, then each substep warm start →
 * biased solve → [positions] → relax. The position error is measured from the displacement and
 * rotation since the step began (world.solverBodies), so a rigid joint's error correction is a
 * soft constraint at the world's jointHertz (clamped to ¼ of the substep rate) that the relax
 * pass strips of its velocity. Springs (hertz > 0) and the pointer joint are physical forces and
 * act in both passes.
 *
 * Also welds Sticky bodies on first touch (the stickyTouch hook), which makes a perfectly inelastic
 * collision that stays together: the weld's impulses are equal and opposite, so momentum is
 * conserved.
 * Reads Joint, Mass, Position, Angle; writes Velocity, AngularVelocity, Joint impulses.
 */
export const solveJoints = defineSystem({
  name: 'solveJoints',
  phase: Phase.Substep,
  provides: ['joints'],
  hooks: { stickyTouch: weldOnTouch },
  setup(world) {
    warnLongSubstep(world)
    const soft = new Float64Array(3 * world.settings.capacity)
    const c = world.components
    const sb = world.solverBodies
    world.resources.jointSolver = {
      jointSoft: [0, 1, 0],
      soft,
      /** this step's joints with an awake body (prepare lists them; the substeps solve them) */
      active: new Int32Array(world.settings.capacity),
      /** per-body sum of the rigid joints' stiffness (limitJointStiffness scratch) */
      kSum: new Float64Array(world.settings.capacity),
      activeCount: 0,
      // every array the solvers touch, hoisted once (component stores never reallocate)
      ctx: {
        J: c.Joint,
        vx: c.Velocity.x,
        vy: c.Velocity.y,
        w: c.AngularVelocity.value,
        ang: c.Angle.value,
        im: c.Mass.invMass,
        ii: c.Mass.invInertia,
        dpx: sb.dpx,
        dpy: sb.dpy,
        dqc: sb.dqc,
        dqs: sb.dqs,
        soft,
      },
    }
  },
  stages: {
    prepare: prepareJoints,
    warmStart: warmStartJoints,
    solve(world, h) {
      solveAll(world, h, true)
    },
    relax(world, h) {
      solveAll(world, h, false)
    },
  },
})

/**
 * @param {import('../src/world.js').PhysicsWorld} world @param {number} a @param {number} b @param {number} i manifold index
 */
function weldOnTouch(world, a, b, i) {
  const C = world.contacts
  const x = world.components.Position.x[a] + C.anchorAx[2 * i]
  const y = world.components.Position.y[a] + C.anchorAy[2 * i]
  spawnWeldJoint(world, { a, b, x, y })
}

/** Largest frequency, as a fraction of the substep rate, at which rigid joints may hold one body. */
const JOINT_BUDGET = 0.25

/** @param {import('../src/world.js').PhysicsWorld} world @param {number} h */
function prepareJoints(world, h) {
  const J = world.components.Joint
  const c = world.components
  const px = c.Position.x,
    py = c.Position.y,
    ang = c.Angle.value
  const S = world.settings
  const R = world.resources.jointSolver
  R.jointSoft = softness(Math.min(S.jointHertz, 0.25 / h), S.jointDampingRatio, h)
  const soft = R.soft
  const ids = world.q.joints.dense
  // A joint none of whose bodies is awake is not solved (Box2D v3 keeps it in the sleeping
  // set): solving it pushed its sleeping bodies' velocities away from zero (warm start), which
  // they carried when they woke. Its impulses stay for the warm start after waking.
  const awake = world.q.awake
  const active = R.active
  let n = 0
  for (let i = 0; i < ids.length; i++) {
    const e = ids[i]
    const a = J.a[e],
      b = J.b[e]
    if (!awake.has(a) && !awake.has(b)) continue
    active[n++] = e
    const ca = Math.cos(ang[a]),
      sa = Math.sin(ang[a]),
      cb = Math.cos(ang[b]),
      sb = Math.sin(ang[b])
    J.rAx[e] = ca * J.localAx[e] - sa * J.localAy[e]
    J.rAy[e] = sa * J.localAx[e] + ca * J.localAy[e]
    J.rBx[e] = cb * J.localBx[e] - sb * J.localBy[e]
    J.rBy[e] = sb * J.localBx[e] + cb * J.localBy[e]
    // the world (a = 0) sits at the origin with its anchor stored as a world point
    J.dcx[e] = px[b] - px[a]
    J.dcy[e] = py[b] - py[a]
    if (J.type[e] === JOINT_POINTER) {
      J.dcx[e] = px[b] - J.targetX[e]
      J.dcy[e] = py[b] - J.targetY[e]
    }
    const hz = J.hertz[e]
    if (hz > 0) writeSoftness(soft, 3 * e, hz, J.dampingRatio[e], h)
    else {
      soft[3 * e] = R.jointSoft[0]
      soft[3 * e + 1] = R.jointSoft[1]
      soft[3 * e + 2] = R.jointSoft[2]
    }
    if (!S.warmStarting) J.impulseX[e] = J.impulseY[e] = J.impulseAxial[e] = J.impulseAngular[e] = 0
  }
  R.activeCount = n
  limitJointStiffness(world, h, n)
}

/**
 * Per-body stiffness budget for the rigid joints (a bitphys decision). Each rigid joint is a
 * soft constraint at jointHertz, a spring k = m_eff·ω² on both its bodies; a light body held by
 * several of them (a star welded from four parts around one tip) feels their sum, and at
 * jointHertz = ¼ of the substep rate that sum is past what the soft step integrates stably: the
 * welded star dropped on a floor reached 65 m/s at 4 substeps. So each joint's frequency is
 * lowered until, on each of its bodies, √(Σk/m) ≤ JOINT_BUDGET × substep rate; a body held by a
 * single joint keeps jointHertz.
 * @param {import('../src/world.js').PhysicsWorld} world @param {number} h @param {number} n active joints
 */
function limitJointStiffness(world, h, n) {
  const J = world.components.Joint
  const im = world.components.Mass.invMass
  const R = world.resources.jointSolver
  const S = world.settings
  const { active, soft, kSum } = R
  const beta = JOINT_BUDGET
  const f0 = Math.min(S.jointHertz, 0.25 / h)
  for (let i = 0; i < n; i++) {
    const e = active[i]
    kSum[J.a[e]] = 0
    kSum[J.b[e]] = 0
  }
  let crowded = false
  for (let i = 0; i < n; i++) {
    const e = active[i]
    if (J.hertz[e] > 0 || J.type[e] === JOINT_POINTER) continue
    const a = J.a[e],
      b = J.b[e]
    const mSum = im[a] + im[b]
    if (mSum === 0) continue
    const k = (f0 * f0) / mSum
    kSum[a] += k
    kSum[b] += k
    if (kSum[a] * im[a] > f0 * f0 || kSum[b] * im[b] > f0 * f0) crowded = true
  }
  if (!crowded) return
  const lim = (beta / h) * (beta / h)
  for (let i = 0; i < n; i++) {
    const e = active[i]
    if (J.hertz[e] > 0 || J.type[e] === JOINT_POINTER) continue
    const a = J.a[e],
      b = J.b[e]
    let sc = 1
    if (im[a] > 0 && kSum[a] * im[a] > lim) sc = Math.min(sc, lim / (kSum[a] * im[a]))
    if (im[b] > 0 && kSum[b] * im[b] > lim) sc = Math.min(sc, lim / (kSum[b] * im[b]))
    if (sc < 1) writeSoftness(soft, 3 * e, f0 * Math.sqrt(sc), S.jointDampingRatio, h)
  }
}

/** @param {import('../src/world.js').PhysicsWorld} world */
function warmStartJoints(world) {
  const J = world.components.Joint
  const c = world.components
  const vx = c.Velocity.x,
    vy = c.Velocity.y,
    w = c.AngularVelocity.value
  const im = c.Mass.invMass,
    ii = c.Mass.invInertia
  const { dpx, dpy, dqc, dqs } = world.solverBodies
  const R = world.resources.jointSolver
  const ids = R.active
  for (let i = 0; i < R.activeCount; i++) {
    const e = ids[i]
    const a = J.a[e],
      b = J.b[e]
    const rAx = dqc[a] * J.rAx[e] - dqs[a] * J.rAy[e],
      rAy = dqs[a] * J.rAx[e] + dqc[a] * J.rAy[e]
    const rBx = dqc[b] * J.rBx[e] - dqs[b] * J.rBy[e],
      rBy = dqs[b] * J.rBx[e] + dqc[b] * J.rBy[e]
    let Px = J.impulseX[e],
      Py = J.impulseY[e]
    if (J.type[e] === JOINT_DISTANCE || J.type[e] === JOINT_ROPE) {
      const dx = dpx[b] - dpx[a] + J.dcx[e] + rBx - rAx,
        dy = dpy[b] - dpy[a] + J.dcy[e] + rBy - rAy
      const len = Math.sqrt(dx * dx + dy * dy)
      const ax = len > 1e-12 ? dx / len : 1,
        ay = len > 1e-12 ? dy / len : 0
      Px = J.impulseAxial[e] * ax
      Py = J.impulseAxial[e] * ay
    }
    const L = J.impulseAngular[e]
    vx[a] -= im[a] * Px
    vy[a] -= im[a] * Py
    w[a] -= ii[a] * (rAx * Py - rAy * Px + L)
    vx[b] += im[b] * Px
    vy[b] += im[b] * Py
    w[b] += ii[b] * (rBx * Py - rBy * Px + L)
  }
}

/** @param {import('../src/world.js').PhysicsWorld} world @param {number} h @param {boolean} useBias */
function solveAll(world, h, useBias) {
  const R = world.resources.jointSolver
  const ctx = R.ctx
  const type = ctx.J.type
  const ids = R.active
  for (let i = 0; i < R.activeCount; i++) {
    const e = ids[i]
    const t = type[e]
    if (t === JOINT_DISTANCE) solveDistance(ctx, e, useBias)
    else if (t === JOINT_REVOLUTE) solvePoint(ctx, e, useBias, false)
    else if (t === JOINT_WELD) solvePoint(ctx, e, useBias, true)
    else if (t === JOINT_POINTER) solvePointer(ctx, e, h)
    else if (t === JOINT_ROPE) solveRope(ctx, e, h, useBias)
  }
}

/**
 * @typedef {{J: any, vx: Float64Array, vy: Float64Array, w: Float64Array, ang: Float64Array, im: Float64Array,
 *   ii: Float64Array, dpx: Float64Array, dpy: Float64Array, dqc: Float64Array, dqs: Float64Array, soft: Float64Array}} JointCtx
 */

/**
 * Distance joint along the current axis u = d/|d|, d = (x_B + r_B) − (x_A + r_A):
 * λ = −m_eff·s_m·(u·Δv + bias) − s_i·λ_acc, m_eff = 1/(m_A⁻¹ + m_B⁻¹ + I_A⁻¹(r_A×u)² + I_B⁻¹(r_B×u)²).
 * @param {JointCtx} ctx @param {number} e @param {boolean} useBias
 */
function solveDistance(ctx, e, useBias) {
  const { J, vx, vy, w, im, ii, dpx, dpy, dqc, dqs, soft } = ctx
  const a = J.a[e],
    b = J.b[e]
  const mA = im[a],
    mB = im[b],
    iA = ii[a],
    iB = ii[b]
  const rAx = dqc[a] * J.rAx[e] - dqs[a] * J.rAy[e],
    rAy = dqs[a] * J.rAx[e] + dqc[a] * J.rAy[e]
  const rBx = dqc[b] * J.rBx[e] - dqs[b] * J.rBy[e],
    rBy = dqs[b] * J.rBx[e] + dqc[b] * J.rBy[e]
  const dx = dpx[b] - dpx[a] + J.dcx[e] + rBx - rAx,
    dy = dpy[b] - dpy[a] + J.dcy[e] + rBy - rAy
  const len = Math.sqrt(dx * dx + dy * dy)
  if (len < 1e-12) return
  const ux = dx / len,
    uy = dy / len
  const crA = rAx * uy - rAy * ux,
    crB = rBx * uy - rBy * ux
  const k = mA + mB + iA * crA * crA + iB * crB * crB
  if (k === 0) return
  const spring = J.hertz[e] > 0
  let bias = 0
  let ms = 1
  let is = 0
  if (spring || useBias) {
    bias = soft[3 * e] * (len - J.length[e])
    ms = soft[3 * e + 1]
    is = soft[3 * e + 2]
  }
  const vr = (vx[b] - w[b] * rBy - vx[a] + w[a] * rAy) * ux + (vy[b] + w[b] * rBx - vy[a] - w[a] * rAx) * uy
  const lambda = (-ms * (vr + bias)) / k - is * J.impulseAxial[e]
  J.impulseAxial[e] += lambda
  const Px = lambda * ux,
    Py = lambda * uy
  vx[a] -= mA * Px
  vy[a] -= mA * Py
  w[a] -= iA * (rAx * Py - rAy * Px)
  vx[b] += mB * Px
  vy[b] += mB * Py
  w[b] += iB * (rBx * Py - rBy * Px)
}

/**
 * Rope joint (one-sided distance): C = |d| − L ≤ 0, the accumulated impulse only pulls (λ ≤ 0).
 * Taut (C > 0) it is the rigid distance constraint (soft bias in the biased pass, none in the
 * relax pass); slack (C < 0) it is speculative, bias C/h, so the anchors may close up to the
 * limit in this substep but not past it (Box2D v3's distance-joint limits). Ropes use it as a
 * long-range tether from the rope's anchor to every link (src/rope.js): the load then hangs on
 * one constraint with the anchor instead of on a chain of light links, whose pins alone stretch
 * under a heavy end (mass ratio).
 * @param {JointCtx} ctx @param {number} e @param {number} h @param {boolean} useBias
 */
function solveRope(ctx, e, h, useBias) {
  const { J, vx, vy, w, im, ii, dpx, dpy, dqc, dqs, soft } = ctx
  const a = J.a[e],
    b = J.b[e]
  const mA = im[a],
    mB = im[b],
    iA = ii[a],
    iB = ii[b]
  const rAx = dqc[a] * J.rAx[e] - dqs[a] * J.rAy[e],
    rAy = dqs[a] * J.rAx[e] + dqc[a] * J.rAy[e]
  const rBx = dqc[b] * J.rBx[e] - dqs[b] * J.rBy[e],
    rBy = dqs[b] * J.rBx[e] + dqc[b] * J.rBy[e]
  const dx = dpx[b] - dpx[a] + J.dcx[e] + rBx - rAx,
    dy = dpy[b] - dpy[a] + J.dcy[e] + rBy - rAy
  const len = Math.sqrt(dx * dx + dy * dy)
  if (len < 1e-12) return
  const ux = dx / len,
    uy = dy / len
  const crA = rAx * uy - rAy * ux,
    crB = rBx * uy - rBy * ux
  const k = mA + mB + iA * crA * crA + iB * crB * crB
  if (k === 0) return
  const C = len - J.length[e]
  let bias = 0
  let ms = 1
  let is = 0
  if (C < 0) bias = C / h
  else if (useBias) {
    bias = soft[3 * e] * C
    ms = soft[3 * e + 1]
    is = soft[3 * e + 2]
  }
  const vr = (vx[b] - w[b] * rBy - vx[a] + w[a] * rAy) * ux + (vy[b] + w[b] * rBx - vy[a] - w[a] * rAx) * uy
  const old = J.impulseAxial[e]
  const acc = Math.min(0, old + (-ms * (vr + bias)) / k - is * old)
  const lambda = acc - old
  J.impulseAxial[e] = acc
  const Px = lambda * ux,
    Py = lambda * uy
  vx[a] -= mA * Px
  vy[a] -= mA * Py
  w[a] -= iA * (rAx * Py - rAy * Px)
  vx[b] += mB * Px
  vy[b] += mB * Py
  w[b] += iB * (rBx * Py - rBy * Px)
}

/**
 * Point constraint (revolute; with weld = true also the relative angle): solve the 2×2 system
 * K·λ = −(Δv + bias) for the shared point, K = (m_A⁻¹ + m_B⁻¹)·1 + I_A⁻¹·[r_A]ₓ² + I_B⁻¹·[r_B]ₓ².
 * @param {JointCtx} ctx @param {number} e @param {boolean} useBias @param {boolean} weld
 */
function solvePoint(ctx, e, useBias, weld) {
  const { J, vx, vy, w, ang, im, ii, dpx, dpy, dqc, dqs, soft } = ctx
  const a = J.a[e],
    b = J.b[e]
  const mA = im[a],
    mB = im[b],
    iA = ii[a],
    iB = ii[b]
  const br = useBias ? soft[3 * e] : 0
  const ms = useBias ? soft[3 * e + 1] : 1
  const is = useBias ? soft[3 * e + 2] : 0
  if (weld && iA + iB > 0) {
    // angular part first (Box2D's weld order): C = θ_B − θ_A − θ_ref
    const C = ang[b] - ang[a] - J.referenceAngle[e]
    const cdot = w[b] - w[a]
    const lambda = (-ms * (cdot + br * C)) / (iA + iB) - is * J.impulseAngular[e]
    J.impulseAngular[e] += lambda
    w[a] -= iA * lambda
    w[b] += iB * lambda
  }
  const rAx = dqc[a] * J.rAx[e] - dqs[a] * J.rAy[e],
    rAy = dqs[a] * J.rAx[e] + dqc[a] * J.rAy[e]
  const rBx = dqc[b] * J.rBx[e] - dqs[b] * J.rBy[e],
    rBy = dqs[b] * J.rBx[e] + dqc[b] * J.rBy[e]
  const cx = vx[b] - w[b] * rBy - vx[a] + w[a] * rAy
  const cy = vy[b] + w[b] * rBx - vy[a] - w[a] * rAx
  const sx = dpx[b] - dpx[a] + J.dcx[e] + rBx - rAx
  const sy = dpy[b] - dpy[a] + J.dcy[e] + rBy - rAy
  const bx = cx + br * sx,
    by = cy + br * sy
  const k11 = mA + mB + rAy * rAy * iA + rBy * rBy * iB
  const k12 = -rAy * rAx * iA - rBy * rBx * iB
  const k22 = mA + mB + rAx * rAx * iA + rBx * rBx * iB
  let det = k11 * k22 - k12 * k12
  if (det === 0) return
  det = 1 / det
  const lx = -ms * det * (k22 * bx - k12 * by) - is * J.impulseX[e]
  const ly = -ms * det * (k11 * by - k12 * bx) - is * J.impulseY[e]
  J.impulseX[e] += lx
  J.impulseY[e] += ly
  vx[a] -= mA * lx
  vy[a] -= mA * ly
  w[a] -= iA * (rAx * ly - rAy * lx)
  vx[b] += mB * lx
  vy[b] += mB * ly
  w[b] += iB * (rBx * ly - rBy * lx)
}

/**
 * Pointer joint: a soft spring (its own hertz/damping) from the grabbed point to the target,
 * with the accumulated impulse clamped to maxForce·h.
 * @param {JointCtx} ctx @param {number} e @param {number} h
 */
function solvePointer(ctx, e, h) {
  const { J, vx, vy, w, im, ii, dpx, dpy, dqc, dqs, soft } = ctx
  const b = J.b[e]
  const mB = im[b],
    iB = ii[b]
  if (mB === 0) return
  const rBx = dqc[b] * J.rBx[e] - dqs[b] * J.rBy[e],
    rBy = dqs[b] * J.rBx[e] + dqc[b] * J.rBy[e]
  const br = soft[3 * e],
    ms = soft[3 * e + 1],
    is = soft[3 * e + 2]
  const cx = vx[b] - w[b] * rBy,
    cy = vy[b] + w[b] * rBx
  // grabbed point minus target: (x_B0 − target) + Δp_B + r_B
  const sx = J.dcx[e] + dpx[b] + rBx,
    sy = J.dcy[e] + dpy[b] + rBy
  const bx = cx + br * sx,
    by = cy + br * sy
  const k11 = mB + rBy * rBy * iB,
    k12 = -rBy * rBx * iB,
    k22 = mB + rBx * rBx * iB
  const det = 1 / (k11 * k22 - k12 * k12)
  let lx = -ms * det * (k22 * bx - k12 * by) - is * J.impulseX[e]
  let ly = -ms * det * (k11 * by - k12 * bx) - is * J.impulseY[e]
  const ox = J.impulseX[e],
    oy = J.impulseY[e]
  let nx = ox + lx,
    ny = oy + ly
  const maxImpulse = J.maxForce[e] * h
  const mag = Math.sqrt(nx * nx + ny * ny)
  if (mag > maxImpulse) {
    nx *= maxImpulse / mag
    ny *= maxImpulse / mag
  }
  lx = nx - ox
  ly = ny - oy
  J.impulseX[e] = nx
  J.impulseY[e] = ny
  vx[b] += mB * lx
  vy[b] += mB * ly
  w[b] += iB * (rBx * ly - rBy * lx)
}
