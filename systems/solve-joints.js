import {
  JOINT_DISTANCE,
  JOINT_MOTOR,
  JOINT_POINTER,
  JOINT_PRISMATIC,
  JOINT_REVOLUTE,
  JOINT_ROPE,
  JOINT_WELD,
  JOINT_WHEEL,
  REVOLUTE_LIMIT,
  REVOLUTE_MOTOR,
  REVOLUTE_SPRING,
} from '../components/joint.js'
import { spawnWeldJoint } from '../src/joints.js'
import { defineSystem, Phase } from '../src/pipeline.js'
import { warnLongSubstep, writeSoftness } from '../src/solver/softness.js'
import {
  createSliderRows,
  solveSliders,
  storeSliders,
  warmStartSliders,
  writeSliderRow,
} from '../src/solver/prismatic.js'
import { solveMotor, writeMotorRow } from '../src/solver/motor-joint.js'
import { breakJoints, clearJointBreaks } from '../src/solver/joint-break.js'

/**
 * Joints on the soft-step solver (Box2D v3's joint solver): distance (rigid rod or implicit
 * spring), revolute (shared point), weld (shared point and angle) and pointer (soft drag); the
 * prismatic and wheel joints' own rows and loops are src/solver/prismatic.js's.
 *
 * Same sequence as the contacts: prepare once per step, then each substep warm start →
 * biased solve → [positions] → relax. The position error is measured from the displacement and
 * rotation since the step began (world.solverBodies), so a rigid joint's error correction is a
 * soft constraint at the world's jointHertz (clamped to ¼ of the substep rate) that the relax
 * pass strips of its velocity. Springs (hertz > 0) and the pointer joint are physical forces: the
 * pointer and the revolute joint's angular spring act in both passes, the distance joint's spring
 * (like the prismatic and wheel joints') in the biased pass only (docs/physics.md, "Soft
 * constraints": applied again in the relax pass it sagged short and lost amplitude twice over).
 *
 * Also welds Sticky bodies on first touch (the stickyTouch hook), which makes a perfectly inelastic
 * collision that stays together: the weld's impulses are equal and opposite, so momentum is
 * conserved.
 * Layout (Box2D v3's solver arrays): prepare copies every active joint into a row of one
 * Float64Array (anchors, centre offset, the bodies' inverse masses, softness, impulses; ROW
 * fields below), in the order the joints are solved, with the two body ids in a parallel
 * Int32Array; consecutive joints of one type form a segment that one type-specific loop solves,
 * so the substeps read one array per joint instead of twenty, branch on type once per segment
 * and keep the order (and so the arithmetic) of a per-joint dispatch. The impulses live in the
 * rows during the step and go back to the Joint store after the substeps (storeImpulses).
 * Reads Joint, Mass, Position, Angle; writes Velocity, AngularVelocity, Joint impulses.
 */
export const solveJoints = defineSystem({
  name: 'solveJoints',
  phase: Phase.Substep,
  provides: ['joints'],
  hooks: { stickyTouch: weldOnTouch },
  setup(world) {
    warnLongSubstep(world)
    const cap = world.settings.capacity
    const c = world.components
    const sb = world.solverBodies
    world.resources.jointSolver = {
      /** the world's rigid-joint softness this step: biasRate, massScale, impulseScale, and the
       * fastest a pin to a fixed body corrects its error (m/s, FIXED_PIN_PUSH) */
      jointSoft: new Float64Array(4),
      /** the inputs jointSoft was computed for: jointHertz, jointDampingRatio, substep, lengthUnit (NaN: none yet) */
      jointSoftIn: new Float64Array(4).fill(Number.NaN),
      /** ROW doubles per active joint, in solve order */
      rows: new Float64Array(ROW * 64),
      /** bodies a, b of each row */
      ab: new Int32Array(2 * 64),
      /** joint entity of each row */
      ents: new Int32Array(64),
      /** XROW doubles per revolute joint with a motor, limits or a spring (angular rows), and the
       * row each one belongs to; xCount of them this step */
      xrows: new Float64Array(XROW * 64),
      xList: new Int32Array(64),
      xCount: 0,
      /** the prismatic and wheel joints' own rows (src/solver/prismatic.js) */
      sliders: createSliderRows(),
      /** segments: rows [segStart[s], segStart[s + 1]) are all of type segType[s] */
      segType: new Uint8Array(64),
      segStart: new Int32Array(65),
      segCount: 0,
      /** rows this step (the joints with an awake body) */
      activeCount: 0,
      /** per-body cos, sin of the angle at step start (prepare scratch, stamped by generation) */
      trig: new Float64Array(2 * cap),
      trigGen: new Uint32Array(cap),
      gen: 0,
      /** per-body sum of the rigid joints' stiffness (limitJointStiffness scratch) */
      kSum: new Float64Array(cap),
      trees: createWeldTrees(cap),
      /** the break check's jointForce scratch (src/solver/joint-break.js) */
      breakOut: { x: 0, y: 0, torque: 0 },
      // every body array the solvers touch, hoisted once (component stores never reallocate)
      vx: c.Velocity.x,
      vy: c.Velocity.y,
      w: c.AngularVelocity.value,
      ang: c.Angle.value,
      jointType: c.Joint.type,
      im: c.Mass.invMass,
      ii: c.Mass.invInertia,
      dpx: sb.dpx,
      dpy: sb.dpy,
      dqc: sb.dqc,
      dqs: sb.dqs,
    }
  },
  stages: {
    prepare: prepareJoints,
    warmStart: warmStartJoints,
    solve(world, h) {
      solveAll(world, h, true)
    },
    finishVelocities(world) {
      const R = jointSolverShape(world)
      if (R.xCount > 0) projectLimits(R.xrows, R.xList, R.xCount, R.rows, R.ab, R.ang, R.dqc, R.dqs)
    },
    relax(world, h) {
      solveAll(world, h, false)
    },
    storeImpulses: storeJointImpulses,
  },
})

/**
 * @typedef {{ jointSoft: Float64Array, jointSoftIn: Float64Array, rows: Float64Array, ab: Int32Array, ents: Int32Array,
 *   xrows: Float64Array, xList: Int32Array, xCount: number,
 *   sliders: import('../src/solver/prismatic.js').SliderRows,
 *   segType: Uint8Array, segStart: Int32Array, segCount: number, activeCount: number,
 *   trig: Float64Array, trigGen: Uint32Array, gen: number, kSum: Float64Array, trees: WeldTrees,
 *   breakOut: { x: number, y: number, torque: number },
 *   vx: Float64Array, vy: Float64Array, w: Float64Array, ang: Float64Array,
 *   jointType: Uint8Array, im: Float64Array, ii: Float64Array, dpx: Float64Array, dpy: Float64Array, dqc: Float64Array, dqs: Float64Array }} JointSolver
 */
/** @param {PW} world @returns {JointSolver} */
function jointSolverShape(world) {
  return world.resources.jointSolver
}
/** @typedef {import('../src/world.js').PhysicsWorld} PW */

// Row fields (doubles per joint). Anchors and the centre offset are world-frame at step start.
const ROW = 22
const RAX = 0,
  RAY = 1,
  RBX = 2,
  RBY = 3,
  DCX = 4,
  DCY = 5,
  MA = 6,
  MB = 7,
  IA = 8,
  IB = 9,
  BR = 10,
  MS = 11,
  IS = 12,
  PX = 13,
  PY = 14,
  PAX = 15,
  PANG = 16,
  LEN = 17,
  SPRING = 18,
  REF = 19,
  // the pointer joint's force limit (N); for a revolute or weld joint, the largest bias of its
  // point (m/s; Infinity: none), FIXED_PIN_PUSH for a tethered rope's pin to a fixed body (the
  // field is free there, and a row of its own cost the joint grid its stride)
  MAXF = 20,
  TREE = 21

/**
 * The row layout, for the joint types solved in files of their own (src/solver/motor-joint.js
 * reads it once a call; the loops here keep their module constants).
 */
export const ROW_FIELDS = Object.freeze({
  ROW,
  RAX,
  RAY,
  RBX,
  RBY,
  DCX,
  DCY,
  MA,
  MB,
  IA,
  IB,
  BR,
  PX,
  PY,
  PANG,
  LEN,
  REF,
  MAXF,
})

// Angular row fields (R.xrows, doubles per revolute joint with a motor, limits or a spring; a
// joint without them has none, so the joint grid's rows and loops are as they were)
const XROW = 14
const XBITS = 0, // REVOLUTE_* bits in effect (a spring of 0 Hz is none)
  XAXM = 1, // axial mass 1/(I_A⁻¹ + I_B⁻¹)
  XSPD = 2, // motor speed, rad/s
  XMAXI = 3, // the motor's largest impulse per substep, maxMotorTorque·h
  XLO = 4,
  XHI = 5,
  XSBR = 6, // spring softness: bias rate, mass scale, impulse scale
  XSMS = 7,
  XSIS = 8,
  XPMOT = 9, // accumulated impulses: motor, spring, lower, upper
  XPSPR = 10,
  XPLO = 11,
  XPHI = 12,
  XINVH = 13 // 1/h, the speculative limits' bias

/** the row fields the prismatic and wheel joints' loops read (src/solver/prismatic.js) */
const SLIDER_FIELDS = { ROW, RAX, RAY, RBX, RBY, DCX, DCY, MA, MB, IA, IB, BR, MS, IS, REF }

/**
 * @param {import('../src/world.js').PhysicsWorld} world @param {number} a @param {number} b @param {number} i manifold index
 */
function weldOnTouch(world, a, b, i) {
  const C = world.contacts
  const x = world.components.Position.x[a] + C.anchorAx[2 * i]
  const y = world.components.Position.y[a] + C.anchorAy[2 * i]
  spawnWeldJoint(world, { a, b, x, y })
}

/**
 * The fastest a tethered rope's pin to a fixed body (the world, a static or a kinematic body)
 * corrects its position error, m/s per length unit (the contacts' push-out limit,
 * settings.maxPushout, has the same default). The soft bias is biasRate·C, about 105/s × C at
 * jointHertz 60. A rope pulled past its length by a kinematic hand cannot be satisfied (no pin
 * can move the hand or the anchor): its pins asked for up to 200 m/s, moved the end links by more
 * than their length in one substep, and threw the links about at up to 35 m/s for as long as the
 * hand held still. Capped, the pin to the hand gives way instead (README, "Known limits"; it
 * stays stretched between the hand and the end link) and the rope hangs on at its length. Errors
 * under 3 cm are untouched. Only a tethered rope's pins: its tethers carry its load, its pins only
 * keep the links together. A pin that carries a load must not be capped: capped, the pins of a
 * hand-built chain (or of a rope without tethers) could not hold a load much heavier than their
 * links (2 m of 7 g links under a 3 kg crate crept on, 9 m in 10 s, where uncapped they stretch
 * about 2 m), nor a crate left on the last two pins of its rope (0.14 m/s).
 */
const FIXED_PIN_PUSH = 3

/** Largest frequency, as a fraction of the substep rate, at which rigid joints may hold one body. */
const JOINT_BUDGET = 0.25

/**
 * The rows' arrays, grown (doubling) to hold n joints.
 * @param {JointSolver} R @param {number} n
 */
function reserveRows(R, n) {
  if (R.ents.length >= n) return
  let m = R.ents.length
  while (m < n) m *= 2
  R.rows = new Float64Array(ROW * m)
  R.ab = new Int32Array(2 * m)
  R.ents = new Int32Array(m)
  R.xrows = new Float64Array(XROW * m)
  R.xList = new Int32Array(m)
  R.segType = new Uint8Array(m)
  R.segStart = new Int32Array(m + 1)
}

/**
 * cos and sin of body e's angle at step start, computed once per body per step (a body held by
 * four joints of a grid needed them four times).
 * @param {JointSolver} R @param {Float64Array} ang @param {number} e
 */
function bodyTrig(R, ang, e) {
  if (R.trigGen[e] !== R.gen) {
    R.trigGen[e] = R.gen
    R.trig[2 * e] = Math.cos(ang[e])
    R.trig[2 * e + 1] = Math.sin(ang[e])
  }
}

/** @param {import('../src/world.js').PhysicsWorld} world @param {number} h */
function prepareJoints(world, h) {
  const J = world.components.Joint
  const c = world.components
  const px = c.Position.x,
    py = c.Position.y,
    ang = c.Angle.value,
    lcx = c.LocalCenter.x,
    lcy = c.LocalCenter.y
  const im = c.Mass.invMass,
    ii = c.Mass.invInertia
  const S = world.settings
  const R = jointSolverShape(world)
  const ids = world.q.joints.dense
  R.sliders.count = 0
  if (ids.length === 0) {
    // the last joint gone: nothing of last step's may be solved (its weld tree, angular rows)
    R.activeCount = R.segCount = R.xCount = R.trees.nodeCount = 0
    return
  }
  const js = R.jointSoft
  reserveRows(R, ids.length)
  const { rows, ab, ents, segType, segStart, trig } = R
  R.gen = (R.gen + 1) >>> 0 || 1
  const warm = S.warmStarting
  // no double is loaded or computed here: until V8 compiles this once-a-step function, the
  // interpreter would box each (docs/architecture.md, "Hot loops")
  // A joint none of whose bodies is awake is not solved (Box2D v3 keeps it in the sleeping
  // set): solving it pushed its sleeping bodies' velocities away from zero (warm start), which
  // they carried when they woke. Its impulses stay for the warm start after waking.
  R.segCount = 0
  R.xCount = 0
  const n = writeJointRows(
    S,
    R.jointSoftIn,
    J,
    ids,
    world.q.awake,
    R,
    rows,
    ab,
    ents,
    segType,
    segStart,
    trig,
    js,
    px,
    py,
    ang,
    lcx,
    lcy,
    im,
    ii,
    warm,
    h,
  )
  segStart[R.segCount] = n
  R.activeCount = n
  limitJointStiffness(world, h, n)
  buildWeldTrees(R, n)
}

/**
 * prepareJoints's loop, alone in its function (docs/architecture.md, "Hot loops"): a row per
 * joint with an awake body, segments by type (their count in R.segCount), and the world's
 * rigid-joint softness (js); returns the rows.
 * @param {import('../src/settings.js').WorldSettings} S @param {Float64Array} jsIn js's inputs
 * @param {import('../src/world.js').PhysicsWorld['components']['Joint']} J @param {ArrayLike<number>} ids
 * @param {{ has(e: number): boolean }} awake @param {JointSolver} R @param {Float64Array} rows
 * @param {Int32Array} ab @param {Int32Array} ents @param {Uint8Array} segType @param {Int32Array} segStart
 * @param {Float64Array} trig @param {Float64Array} js @param {Float64Array} px @param {Float64Array} py
 * @param {Float64Array} ang @param {Float64Array} lcx @param {Float64Array} lcy each body's centre
 * of mass from its origin (LocalCenter) @param {Float64Array} im @param {Float64Array} ii
 * @param {boolean} warm @param {number} h
 */
function writeJointRows(
  S,
  jsIn,
  J,
  ids,
  awake,
  R,
  rows,
  ab,
  ents,
  segType,
  segStart,
  trig,
  js,
  px,
  py,
  ang,
  lcx,
  lcy,
  im,
  ii,
  warm,
  h,
) {
  let n = 0
  let segs = 0
  let lastType = -1
  for (let i = 0; i < ids.length; i++) {
    // the world's rigid-joint softness, recomputed when its inputs change (a settings change); in
    // the loop, not before the call (see prepareJoints), and at every joint, as systems/solve-contacts.js's writeRows
    if (
      jsIn[0] !== S.jointHertz ||
      jsIn[1] !== S.jointDampingRatio ||
      jsIn[2] !== h ||
      jsIn[3] !== S.lengthUnit
    ) {
      jsIn[0] = S.jointHertz
      jsIn[1] = S.jointDampingRatio
      jsIn[2] = h
      jsIn[3] = S.lengthUnit
      writeSoftness(js, 0, Math.min(S.jointHertz, 0.25 / h), S.jointDampingRatio, h)
      js[3] = FIXED_PIN_PUSH * S.lengthUnit
    }
    const e = ids[i]
    const a = J.a[e],
      b = J.b[e]
    if (!awake.has(a) && !awake.has(b)) continue
    const type = J.type[e]
    if (type !== lastType) {
      segType[segs] = type
      segStart[segs++] = n
      R.segCount = segs
      lastType = type
    }
    const o = ROW * n
    ents[n] = e
    ab[2 * n] = a
    ab[2 * n + 1] = b
    n++
    bodyTrig(R, ang, a)
    bodyTrig(R, ang, b)
    const ca = trig[2 * a],
      sa = trig[2 * a + 1],
      cb = trig[2 * b],
      sb = trig[2 * b + 1]
    // anchors are stored from each body's origin (components/joint.js); the solver's arms run
    // from the centre of mass: r = R·(local − LocalCenter), made here once a step. The world (0)
    // and a body with its own shape have LocalCenter 0, and x − 0 is x to the bit.
    const lax = J.localAx[e] - lcx[a],
      lay = J.localAy[e] - lcy[a],
      lbx = J.localBx[e] - lcx[b],
      lby = J.localBy[e] - lcy[b]
    const rAx = ca * lax - sa * lay,
      rAy = sa * lax + ca * lay,
      rBx = cb * lbx - sb * lby,
      rBy = sb * lbx + cb * lby
    // the world (a = 0) sits at the origin with its anchor stored as a world point; the pointer
    // measures from its target
    const pointer = type === JOINT_POINTER
    const dcx = pointer ? px[b] - J.targetX[e] : px[b] - px[a],
      dcy = pointer ? py[b] - J.targetY[e] : py[b] - py[a]
    // also kept on the Joint store (its documented solver state)
    J.rAx[e] = rAx
    J.rAy[e] = rAy
    J.rBx[e] = rBx
    J.rBy[e] = rBy
    J.dcx[e] = dcx
    J.dcy[e] = dcy
    rows[o + RAX] = rAx
    rows[o + RAY] = rAy
    rows[o + RBX] = rBx
    rows[o + RBY] = rBy
    rows[o + DCX] = dcx
    rows[o + DCY] = dcy
    rows[o + MA] = im[a]
    rows[o + MB] = im[b]
    rows[o + IA] = ii[a]
    rows[o + IB] = ii[b]
    const hz = J.hertz[e]
    if (hz > 0) writeSoftness(rows, o + BR, hz, J.dampingRatio[e], h)
    else {
      rows[o + BR] = js[0]
      rows[o + MS] = js[1]
      rows[o + IS] = js[2]
    }
    if (!warm) J.impulseX[e] = J.impulseY[e] = J.impulseAxial[e] = J.impulseAngular[e] = 0
    rows[o + PX] = J.impulseX[e]
    rows[o + PY] = J.impulseY[e]
    rows[o + PAX] = J.impulseAxial[e]
    rows[o + PANG] = J.impulseAngular[e]
    rows[o + LEN] = J.length[e]
    rows[o + SPRING] = hz > 0 ? 1 : 0
    rows[o + REF] = J.referenceAngle[e]
    // a tethered rope's pin (Joint.rope: spawnRope marks them) to a fixed body: see FIXED_PIN_PUSH
    rows[o + MAXF] = pointer
      ? J.maxForce[e]
      : J.rope[e] !== 0 && (im[a] === 0 || im[b] === 0)
        ? js[3]
        : Number.POSITIVE_INFINITY
    rows[o + TREE] = 0
    if (type === JOINT_REVOLUTE && J.revolute[e] !== 0) writeAngularRow(R, J, e, n - 1, warm, h)
    else if (type === JOINT_PRISMATIC || type === JOINT_WHEEL)
      writeSliderRow(R.sliders, J, e, n - 1, rows, SLIDER_FIELDS, ca, sa, type === JOINT_WHEEL, warm, h)
    else if (type === JOINT_MOTOR) writeMotorRow(rows, o, J, e, h)
  }
  return n
}

/**
 * The angular row of revolute joint e (row r) with a motor, limits or a spring, and its
 * accumulated impulses; the row's PANG is their sum (the warm start applies it).
 * @param {JointSolver} R @param {import('../src/world.js').PhysicsWorld['components']['Joint']} J
 * @param {number} e @param {number} r @param {boolean} warm @param {number} h
 */
function writeAngularRow(R, J, e, r, warm, h) {
  const k = R.xCount++
  R.xList[k] = r
  const x = XROW * k,
    xr = R.xrows,
    o = ROW * r
  const iSum = R.rows[o + IA] + R.rows[o + IB]
  let bits = J.revolute[e]
  if (J.springHertz[e] === 0) bits &= ~REVOLUTE_SPRING
  if (!warm) J.motorImpulse[e] = J.springImpulse[e] = J.lowerImpulse[e] = J.upperImpulse[e] = 0
  xr[x + XBITS] = bits
  xr[x + XAXM] = iSum > 0 ? 1 / iSum : 0
  xr[x + XSPD] = J.motorSpeed[e]
  xr[x + XMAXI] = J.maxMotorTorque[e] * h
  xr[x + XLO] = J.lowerAngle[e]
  xr[x + XHI] = J.upperAngle[e]
  writeSoftness(xr, x + XSBR, J.springHertz[e], J.springDampingRatio[e], h)
  xr[x + XPMOT] = bits & REVOLUTE_MOTOR ? J.motorImpulse[e] : 0
  xr[x + XPSPR] = bits & REVOLUTE_SPRING ? J.springImpulse[e] : 0
  xr[x + XPLO] = bits & REVOLUTE_LIMIT ? J.lowerImpulse[e] : 0
  xr[x + XPHI] = bits & REVOLUTE_LIMIT ? J.upperImpulse[e] : 0
  xr[x + XINVH] = 1 / h
  R.rows[o + PANG] = xr[x + XPMOT] + xr[x + XPSPR] + xr[x + XPLO] - xr[x + XPHI]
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
  const R = jointSolverShape(world)
  const S = world.settings
  // each loop alone in its function (docs/architecture.md, "Hot loops")
  clearStiffness(R.ab, R.kSum, n)
  if (sumStiffness(J, R.ents, R.ab, im, R.kSum, S, h, n))
    scaleStiffness(J, R.ents, R.ab, im, R.kSum, R.rows, S, h, n)
}

/** @param {Int32Array} ab @param {Float64Array} kSum @param {number} n */
function clearStiffness(ab, kSum, n) {
  for (let r = 0; r < n; r++) {
    kSum[ab[2 * r]] = 0
    kSum[ab[2 * r + 1]] = 0
  }
}

/**
 * Each body's sum of its rigid joints' stiffness per unit mass at jointHertz; whether any body
 * is past that of a single joint (crowded).
 * @param {import('../src/world.js').PhysicsWorld['components']['Joint']} J @param {Int32Array} ents
 * @param {Int32Array} ab @param {Float64Array} im @param {Float64Array} kSum
 * @param {import('../src/settings.js').WorldSettings} S @param {number} h @param {number} n
 */
function sumStiffness(J, ents, ab, im, kSum, S, h, n) {
  let crowded = false
  for (let r = 0; r < n; r++) {
    const f0 = Math.min(S.jointHertz, 0.25 / h)
    const e = ents[r]
    // the pointer and motor joints are bounded forces, not rigid constraints
    if (J.hertz[e] > 0 || J.type[e] === JOINT_POINTER || J.type[e] === JOINT_MOTOR) continue
    const a = ab[2 * r],
      b = ab[2 * r + 1]
    const mSum = im[a] + im[b]
    if (mSum === 0) continue
    const k = (f0 * f0) / mSum
    kSum[a] += k
    kSum[b] += k
    if (kSum[a] * im[a] > f0 * f0 || kSum[b] * im[b] > f0 * f0) crowded = true
  }
  return crowded
}

/**
 * Lower each rigid joint's frequency until, on each of its bodies, √(Σk/m) ≤ JOINT_BUDGET × the
 * substep rate.
 * @param {import('../src/world.js').PhysicsWorld['components']['Joint']} J @param {Int32Array} ents
 * @param {Int32Array} ab @param {Float64Array} im @param {Float64Array} kSum @param {Float64Array} rows
 * @param {import('../src/settings.js').WorldSettings} S @param {number} h @param {number} n
 */
function scaleStiffness(J, ents, ab, im, kSum, rows, S, h, n) {
  for (let r = 0; r < n; r++) {
    const f0 = Math.min(S.jointHertz, 0.25 / h)
    const lim = (JOINT_BUDGET / h) * (JOINT_BUDGET / h)
    const e = ents[r]
    // the pointer and motor joints are bounded forces, not rigid constraints
    if (J.hertz[e] > 0 || J.type[e] === JOINT_POINTER || J.type[e] === JOINT_MOTOR) continue
    const a = ab[2 * r],
      b = ab[2 * r + 1]
    let sc = 1
    if (im[a] > 0 && kSum[a] * im[a] > lim) sc = Math.min(sc, lim / (kSum[a] * im[a]))
    if (im[b] > 0 && kSum[b] * im[b] > lim) sc = Math.min(sc, lim / (kSum[b] * im[b]))
    if (sc < 1) writeSoftness(rows, ROW * r + BR, f0 * Math.sqrt(sc), S.jointDampingRatio, h)
  }
}

/**
 * After the substeps: the accumulated impulses back to the Joint store (next step's warm start,
 * snapshots), then the break check on them (src/solver/joint-break.js: the breakable joints
 * whose reaction passed their limit raise jointBreak and are removed at the step's end).
 * @param {import('../src/world.js').PhysicsWorld} world
 */
function storeJointImpulses(world) {
  const R = jointSolverShape(world)
  storeJointRows(world.components.Joint, R.rows, R.ents, R.activeCount)
  if (R.xCount > 0) storeAngularRows(world.components.Joint, R.xrows, R.xList, R.ents, R.xCount)
  const S = R.sliders
  if (S.count > 0) storeSliders(world.components.Joint, S.rows, S.list, R.ents, R.ab, S.count, R.dqc, R.dqs)
  clearJointBreaks(world)
  if (world.q.breakable.dense.length > 0) breakJoints(world, R.breakOut)
}

/**
 * The angular rows' impulses back to the Joint store.
 * @param {import('../src/world.js').PhysicsWorld['components']['Joint']} J @param {Float64Array} xr
 * @param {Int32Array} xList @param {Int32Array} ents @param {number} n
 */
function storeAngularRows(J, xr, xList, ents, n) {
  for (let k = 0; k < n; k++) {
    const e = ents[xList[k]],
      x = XROW * k
    J.motorImpulse[e] = xr[x + XPMOT]
    J.springImpulse[e] = xr[x + XPSPR]
    J.lowerImpulse[e] = xr[x + XPLO]
    J.upperImpulse[e] = xr[x + XPHI]
  }
}

/**
 * storeJointImpulses's loop, alone in its function (docs/architecture.md, "Hot loops").
 * @param {import('../src/world.js').PhysicsWorld['components']['Joint']} J @param {Float64Array} rows
 * @param {Int32Array} ents @param {number} n
 */
function storeJointRows(J, rows, ents, n) {
  for (let r = 0; r < n; r++) {
    const e = ents[r],
      o = ROW * r
    J.impulseX[e] = rows[o + PX]
    J.impulseY[e] = rows[o + PY]
    J.impulseAxial[e] = rows[o + PAX]
    J.impulseAngular[e] = rows[o + PANG]
  }
}

/** @param {import('../src/world.js').PhysicsWorld} world */
function warmStartJoints(world) {
  const R = jointSolverShape(world)
  const { rows, ab, segType, segStart, vx, vy, w, dpx, dpy, dqc, dqs } = R
  for (let s = 0; s < R.segCount; s++) {
    // prismatic and wheel joints: warmStartSliders below
    if (segType[s] === JOINT_PRISMATIC || segType[s] === JOINT_WHEEL) continue
    // a rope joint's impulse is axial, as a distance joint's
    const distance = segType[s] === JOINT_DISTANCE || segType[s] === JOINT_ROPE
    warmStartRows(rows, ab, vx, vy, w, dpx, dpy, dqc, dqs, segStart[s], segStart[s + 1], distance)
  }
  const S = R.sliders
  if (S.count > 0)
    warmStartSliders(S.rows, S.list, S.count, rows, ab, SLIDER_FIELDS, vx, vy, w, dpx, dpy, dqc, dqs)
}

/**
 * warmStartJoints's loop over rows [r0, r1) of one segment, alone in its function
 * (docs/architecture.md, "Hot loops").
 * @param {Float64Array} rows @param {Int32Array} ab @param {Float64Array} vx @param {Float64Array} vy
 * @param {Float64Array} w @param {Float64Array} dpx @param {Float64Array} dpy @param {Float64Array} dqc
 * @param {Float64Array} dqs @param {number} r0 @param {number} r1 @param {boolean} distance
 */
function warmStartRows(rows, ab, vx, vy, w, dpx, dpy, dqc, dqs, r0, r1, distance) {
  for (let r = r0; r < r1; r++) {
    const o = ROW * r
    const a = ab[2 * r],
      b = ab[2 * r + 1]
    const rAx = dqc[a] * rows[o + RAX] - dqs[a] * rows[o + RAY],
      rAy = dqs[a] * rows[o + RAX] + dqc[a] * rows[o + RAY]
    const rBx = dqc[b] * rows[o + RBX] - dqs[b] * rows[o + RBY],
      rBy = dqs[b] * rows[o + RBX] + dqc[b] * rows[o + RBY]
    let Px = rows[o + PX],
      Py = rows[o + PY]
    if (distance) {
      const dx = dpx[b] - dpx[a] + rows[o + DCX] + rBx - rAx,
        dy = dpy[b] - dpy[a] + rows[o + DCY] + rBy - rAy
      const len = Math.sqrt(dx * dx + dy * dy)
      const ax = len > 1e-12 ? dx / len : 1,
        ay = len > 1e-12 ? dy / len : 0
      Px = rows[o + PAX] * ax
      Py = rows[o + PAX] * ay
    }
    const L = rows[o + PANG]
    const mA = rows[o + MA],
      mB = rows[o + MB],
      iA = rows[o + IA],
      iB = rows[o + IB]
    vx[a] -= mA * Px
    vy[a] -= mA * Py
    w[a] -= iA * (rAx * Py - rAy * Px + L)
    vx[b] += mB * Px
    vy[b] += mB * Py
    w[b] += iB * (rBx * Py - rBy * Px + L)
  }
}

/** Angle a limit may be past before projectLimits turns it back, rad (¼°). */
const LIMIT_SLOP = Math.PI / 720
/** Largest correction projectLimits makes to one joint in one substep, rad (8°: Box2D v2's maxAngularCorrection). */
const MAX_LIMIT_CORRECTION = (30 * Math.PI) / 180

/**
 * Limits at the position level, after each substep's positions (a bitphys decision, Box2D v2's
 * position pass for the revolute limit). The velocity rows keep a limit from being approached
 * too fast, but a light limb between a heavy body and a contact (a ragdoll's shin landing under
 * its torso, a head hitting a step) is pushed past its limit by what the other rows do after
 * its own (the soft step solves each row once per substep, in turn): 8–20° on a ragdoll
 * tumbling down stairs. So a joint past its limit by more than LIMIT_SLOP is turned back to
 * within it: the error C (rad) is split between the two bodies by their inverse inertias
 * (θ_a −= C·I_a⁻¹/(I_a⁻¹ + I_b⁻¹), θ_b += C·I_b⁻¹/(I_a⁻¹ + I_b⁻¹)), each about its centre of
 * mass, at most MAX_LIMIT_CORRECTION a substep. Only positions move, not velocities, so it adds
 * no kinetic energy; the rotation since the step began (dqc, dqs) moves with the angle, so the
 * other rows measure their errors from the corrected pose.
 * @param {Float64Array} xr @param {Int32Array} xList @param {number} n @param {Float64Array} rows
 * @param {Int32Array} ab @param {Float64Array} ang @param {Float64Array} dqc @param {Float64Array} dqs
 */
function projectLimits(xr, xList, n, rows, ab, ang, dqc, dqs) {
  for (let k = 0; k < n; k++) {
    const x = XROW * k
    if (!(xr[x + XBITS] & REVOLUTE_LIMIT) || xr[x + XAXM] === 0) continue
    const r = xList[k],
      o = ROW * r
    const a = ab[2 * r],
      b = ab[2 * r + 1]
    const th = ang[b] - ang[a] - rows[o + REF]
    // the turn of θ_b − θ_a that brings the joint back to its slop inside the limit
    let C = 0
    if (th < xr[x + XLO] - LIMIT_SLOP) C = xr[x + XLO] - LIMIT_SLOP - th
    else if (th > xr[x + XHI] + LIMIT_SLOP) C = xr[x + XHI] + LIMIT_SLOP - th
    if (C === 0) continue
    if (C > MAX_LIMIT_CORRECTION) C = MAX_LIMIT_CORRECTION
    else if (C < -MAX_LIMIT_CORRECTION) C = -MAX_LIMIT_CORRECTION
    const iA = rows[o + IA],
      iB = rows[o + IB]
    const f = C / (iA + iB)
    turn(ang, dqc, dqs, a, -iA * f)
    turn(ang, dqc, dqs, b, iB * f)
  }
}

/**
 * Turns body e by da (rad) about its centre of mass: its angle and its rotation since the step
 * began (a unit complex number, integratePositions' update).
 * @param {Float64Array} ang @param {Float64Array} dqc @param {Float64Array} dqs @param {number} e @param {number} da
 */
function turn(ang, dqc, dqs, e, da) {
  if (da === 0) return
  ang[e] += da
  const c = dqc[e],
    s = dqs[e]
  const c2 = c - da * s,
    s2 = s + da * c
  const inv = 1 / Math.sqrt(c2 * c2 + s2 * s2)
  dqc[e] = c2 * inv
  dqs[e] = s2 * inv
}

/** @param {import('../src/world.js').PhysicsWorld} world @param {number} h @param {boolean} useBias */
function solveAll(world, h, useBias) {
  const R = jointSolverShape(world)
  const { segType, segStart, rows, ab, vx, vy, w, ang, dpx, dpy, dqc, dqs } = R
  if (R.trees.nodeCount > 0) solveWeldTrees(R, useBias)
  if (R.xCount > 0) solveAngular(R.xrows, R.xList, R.xCount, rows, ab, w, ang, useBias)
  const S = R.sliders
  if (S.count > 0)
    solveSliders(
      S.rows,
      S.list,
      S.count,
      rows,
      ab,
      SLIDER_FIELDS,
      vx,
      vy,
      w,
      ang,
      dpx,
      dpy,
      dqc,
      dqs,
      useBias,
    )
  // each type's loop alone in its function, handed its arrays (docs/architecture.md, "Hot loops")
  for (let s = 0; s < R.segCount; s++) {
    const t = segType[s],
      r0 = segStart[s],
      r1 = segStart[s + 1]
    if (t === JOINT_DISTANCE) solveDistance(rows, ab, vx, vy, w, dpx, dpy, dqc, dqs, r0, r1, useBias)
    else if (t === JOINT_REVOLUTE || t === JOINT_WELD) {
      const weld = t === JOINT_WELD
      if (useBias) solvePoint(rows, ab, vx, vy, w, ang, dpx, dpy, dqc, dqs, r0, r1, weld)
      else relaxPoint(rows, ab, vx, vy, w, ang, dpx, dpy, dqc, dqs, r0, r1, weld)
    } else if (t === JOINT_POINTER) solvePointer(rows, ab, vx, vy, w, dpx, dpy, dqc, dqs, r0, r1, h)
    else if (t === JOINT_ROPE) solveRope(rows, ab, vx, vy, w, dpx, dpy, dqc, dqs, r0, r1, h, useBias)
    else if (t === JOINT_MOTOR) solveMotor(rows, ab, vx, vy, w, ang, dpx, dpy, dqc, dqs, r0, r1)
  }
}

/**
 * The revolute joints' motors, springs and limits (their angular rows), before the point
 * constraints, in Box2D v3's order: spring, motor, lower limit, upper limit, each a 1-D
 * constraint on ω_b − ω_a with the axial mass 1/(I_A⁻¹ + I_B⁻¹), accumulated and warm-started
 * (their sum is the row's PANG). With θ = θ_b − θ_a − θ_ref:
 * - spring: the soft constraint θ = 0 at its own hertz and ζ, in both passes (a force);
 * - motor: ω_b − ω_a = motorSpeed, the accumulated impulse clamped to ±maxMotorTorque·h, in both
 *   passes;
 * - limits, one-sided (lower: θ − lo ≥ 0, the impulse ≥ 0; upper: hi − θ ≥ 0): short of the
 *   limit speculative (bias C/h: it may close the gap in this substep, not more); past it, the
 *   pin's soft correction in the biased pass and rigid in the relax pass.
 * @param {Float64Array} xr @param {Int32Array} xList @param {number} n @param {Float64Array} rows
 * @param {Int32Array} ab @param {Float64Array} w @param {Float64Array} ang @param {boolean} useBias
 */
function solveAngular(xr, xList, n, rows, ab, w, ang, useBias) {
  for (let k = 0; k < n; k++) {
    const x = XROW * k,
      r = xList[k],
      o = ROW * r
    const axm = xr[x + XAXM]
    if (axm === 0) continue
    const a = ab[2 * r],
      b = ab[2 * r + 1]
    const iA = rows[o + IA],
      iB = rows[o + IB]
    const bits = xr[x + XBITS]
    let sum = 0
    if (bits & REVOLUTE_SPRING) {
      const C = ang[b] - ang[a] - rows[o + REF]
      const imp = -axm * xr[x + XSMS] * (w[b] - w[a] + xr[x + XSBR] * C) - xr[x + XSIS] * xr[x + XPSPR]
      xr[x + XPSPR] += imp
      w[a] -= iA * imp
      w[b] += iB * imp
      sum += imp
    }
    if (bits & REVOLUTE_MOTOR) {
      const old = xr[x + XPMOT],
        max = xr[x + XMAXI]
      const acc = Math.max(-max, Math.min(max, old - axm * (w[b] - w[a] - xr[x + XSPD])))
      const imp = acc - old
      xr[x + XPMOT] = acc
      w[a] -= iA * imp
      w[b] += iB * imp
      sum += imp
    }
    if (bits & REVOLUTE_LIMIT) {
      const th = ang[b] - ang[a] - rows[o + REF]
      for (let side = 0; side < 2; side++) {
        // lower: C = θ − lo, Ċ = ω_b − ω_a; upper: C = hi − θ, Ċ = ω_a − ω_b
        const sg = side === 0 ? 1 : -1
        const C = side === 0 ? th - xr[x + XLO] : xr[x + XHI] - th
        let bias = 0,
          ms = 1,
          is = 0
        if (C > 0) bias = C * xr[x + XINVH]
        else if (useBias) {
          bias = rows[o + BR] * C
          ms = rows[o + MS]
          is = rows[o + IS]
        }
        const f = x + XPLO + side
        const old = xr[f]
        const acc = Math.max(0, old - axm * ms * (sg * (w[b] - w[a]) + bias) - is * old)
        const imp = sg * (acc - old)
        xr[f] = acc
        w[a] -= iA * imp
        w[b] += iB * imp
        sum += imp
      }
    }
    rows[o + PANG] += sum
  }
}

/**
 * Distance joints of rows [r0, r1), along the current axis u = d/|d|, d = (x_B + r_B) − (x_A + r_A):
 * λ = −m_eff·s_m·(u·Δv + bias) − s_i·λ_acc, m_eff = 1/(m_A⁻¹ + m_B⁻¹ + I_A⁻¹(r_A×u)² + I_B⁻¹(r_B×u)²).
 * @param {Float64Array} rows @param {Int32Array} ab @param {Float64Array} vx @param {Float64Array} vy
 * @param {Float64Array} w @param {Float64Array} dpx @param {Float64Array} dpy @param {Float64Array} dqc
 * @param {Float64Array} dqs @param {number} r0 @param {number} r1 @param {boolean} useBias
 */
function solveDistance(rows, ab, vx, vy, w, dpx, dpy, dqc, dqs, r0, r1, useBias) {
  for (let r = r0; r < r1; r++) {
    const o = ROW * r
    // a spring acts in the biased pass only (see the header)
    if (!useBias && rows[o + SPRING] !== 0) continue
    const a = ab[2 * r],
      b = ab[2 * r + 1]
    const mA = rows[o + MA],
      mB = rows[o + MB],
      iA = rows[o + IA],
      iB = rows[o + IB]
    const rAx = dqc[a] * rows[o + RAX] - dqs[a] * rows[o + RAY],
      rAy = dqs[a] * rows[o + RAX] + dqc[a] * rows[o + RAY]
    const rBx = dqc[b] * rows[o + RBX] - dqs[b] * rows[o + RBY],
      rBy = dqs[b] * rows[o + RBX] + dqc[b] * rows[o + RBY]
    const dx = dpx[b] - dpx[a] + rows[o + DCX] + rBx - rAx,
      dy = dpy[b] - dpy[a] + rows[o + DCY] + rBy - rAy
    const len = Math.sqrt(dx * dx + dy * dy)
    if (len < 1e-12) continue
    const ux = dx / len,
      uy = dy / len
    const crA = rAx * uy - rAy * ux,
      crB = rBx * uy - rBy * ux
    const k = mA + mB + iA * crA * crA + iB * crB * crB
    if (k === 0) continue
    let bias = 0
    let ms = 1
    let is = 0
    if (rows[o + SPRING] !== 0 || useBias) {
      bias = rows[o + BR] * (len - rows[o + LEN])
      ms = rows[o + MS]
      is = rows[o + IS]
    }
    const vr = (vx[b] - w[b] * rBy - vx[a] + w[a] * rAy) * ux + (vy[b] + w[b] * rBx - vy[a] - w[a] * rAx) * uy
    const lambda = (-ms * (vr + bias)) / k - is * rows[o + PAX]
    rows[o + PAX] += lambda
    const Px = lambda * ux,
      Py = lambda * uy
    vx[a] -= mA * Px
    vy[a] -= mA * Py
    w[a] -= iA * (rAx * Py - rAy * Px)
    vx[b] += mB * Px
    vy[b] += mB * Py
    w[b] += iB * (rBx * Py - rBy * Px)
  }
}

/**
 * Rope joints of rows [r0, r1) (one-sided distance): C = |d| − L ≤ 0, the accumulated impulse
 * only pulls (λ ≤ 0). Taut (C > 0) it is the rigid distance constraint (soft bias in the biased
 * pass, none in the relax pass); slack (C < 0) it is speculative, bias C/h, so the anchors may
 * close up to the limit in this substep but not past it (Box2D v3's distance-joint limits). Ropes
 * use it as a long-range tether from the rope's anchor to every link (src/rope.js): the load then
 * hangs on one constraint with the anchor instead of on a chain of light links, whose pins alone
 * stretch under a heavy end (mass ratio).
 * @param {Float64Array} rows @param {Int32Array} ab @param {Float64Array} vx @param {Float64Array} vy
 * @param {Float64Array} w @param {Float64Array} dpx @param {Float64Array} dpy @param {Float64Array} dqc
 * @param {Float64Array} dqs @param {number} r0 @param {number} r1 @param {number} h @param {boolean} useBias
 */
function solveRope(rows, ab, vx, vy, w, dpx, dpy, dqc, dqs, r0, r1, h, useBias) {
  for (let r = r0; r < r1; r++) {
    const o = ROW * r
    const a = ab[2 * r],
      b = ab[2 * r + 1]
    const mA = rows[o + MA],
      mB = rows[o + MB],
      iA = rows[o + IA],
      iB = rows[o + IB]
    const rAx = dqc[a] * rows[o + RAX] - dqs[a] * rows[o + RAY],
      rAy = dqs[a] * rows[o + RAX] + dqc[a] * rows[o + RAY]
    const rBx = dqc[b] * rows[o + RBX] - dqs[b] * rows[o + RBY],
      rBy = dqs[b] * rows[o + RBX] + dqc[b] * rows[o + RBY]
    const dx = dpx[b] - dpx[a] + rows[o + DCX] + rBx - rAx,
      dy = dpy[b] - dpy[a] + rows[o + DCY] + rBy - rAy
    const len = Math.sqrt(dx * dx + dy * dy)
    if (len < 1e-12) continue
    const ux = dx / len,
      uy = dy / len
    const crA = rAx * uy - rAy * ux,
      crB = rBx * uy - rBy * ux
    const k = mA + mB + iA * crA * crA + iB * crB * crB
    if (k === 0) continue
    const C = len - rows[o + LEN]
    let bias = 0
    let ms = 1
    let is = 0
    if (C < 0) bias = C / h
    else if (useBias) {
      bias = rows[o + BR] * C
      ms = rows[o + MS]
      is = rows[o + IS]
    }
    const vr = (vx[b] - w[b] * rBy - vx[a] + w[a] * rAy) * ux + (vy[b] + w[b] * rBx - vy[a] - w[a] * rAx) * uy
    const old = rows[o + PAX]
    const acc = Math.min(0, old + (-ms * (vr + bias)) / k - is * old)
    const lambda = acc - old
    rows[o + PAX] = acc
    const Px = lambda * ux,
      Py = lambda * uy
    vx[a] -= mA * Px
    vy[a] -= mA * Py
    w[a] -= iA * (rAx * Py - rAy * Px)
    vx[b] += mB * Px
    vy[b] += mB * Py
    w[b] += iB * (rBx * Py - rBy * Px)
  }
}

/**
 * Point constraints of rows [r0, r1) (revolute; with weld = true also the relative angle): solve
 * the 2×2 system K·λ = −(Δv + bias) for the shared point,
 * K = (m_A⁻¹ + m_B⁻¹)·1 + I_A⁻¹·[r_A]ₓ² + I_B⁻¹·[r_B]ₓ²; the biased pass (soft, with the
 * joint's bias rate and mass and impulse scales). The relax pass is relaxPoint: the same solve with
 * no bias and no softness, a loop of its own so V8 compiles each pass's loop without the other's
 * branches (the 100 × 100 joint grid 5% faster a step; docs/architecture.md, "Hot loops").
 * @param {Float64Array} rows @param {Int32Array} ab @param {Float64Array} vx @param {Float64Array} vy
 * @param {Float64Array} w @param {Float64Array} ang @param {Float64Array} dpx @param {Float64Array} dpy
 * @param {Float64Array} dqc @param {Float64Array} dqs @param {number} r0 @param {number} r1
 * @param {boolean} weld
 */
function solvePoint(rows, ab, vx, vy, w, ang, dpx, dpy, dqc, dqs, r0, r1, weld) {
  for (let r = r0; r < r1; r++) {
    const o = ROW * r
    // a weld of a tree was solved exactly by solveWeldTrees
    if (weld && rows[o + TREE] !== 0) continue
    const a = ab[2 * r],
      b = ab[2 * r + 1]
    const mA = rows[o + MA],
      mB = rows[o + MB],
      iA = rows[o + IA],
      iB = rows[o + IB]
    const br = rows[o + BR],
      ms = rows[o + MS],
      is = rows[o + IS]
    if (weld && iA + iB > 0) {
      // angular part first (Box2D's weld order): C = θ_B − θ_A − θ_ref
      const C = ang[b] - ang[a] - rows[o + REF]
      const cdot = w[b] - w[a]
      const lambda = (-ms * (cdot + br * C)) / (iA + iB) - is * rows[o + PANG]
      rows[o + PANG] += lambda
      w[a] -= iA * lambda
      w[b] += iB * lambda
    }
    const rAx = dqc[a] * rows[o + RAX] - dqs[a] * rows[o + RAY],
      rAy = dqs[a] * rows[o + RAX] + dqc[a] * rows[o + RAY]
    const rBx = dqc[b] * rows[o + RBX] - dqs[b] * rows[o + RBY],
      rBy = dqs[b] * rows[o + RBX] + dqc[b] * rows[o + RBY]
    const wA = w[a],
      wB = w[b]
    const cx = vx[b] - wB * rBy - vx[a] + wA * rAy
    const cy = vy[b] + wB * rBx - vy[a] - wA * rAx
    const sx = dpx[b] - dpx[a] + rows[o + DCX] + rBx - rAx
    const sy = dpy[b] - dpy[a] + rows[o + DCY] + rBy - rAy
    // the bias br·s, its length capped at the row's MAXF (tested squared: no root unless it is
    // past it; Infinity for every joint but a tethered rope's pin to a fixed body)
    let ex = br * sx,
      ey = br * sy
    const e2 = ex * ex + ey * ey
    const cap = rows[o + MAXF]
    if (e2 > cap * cap) {
      const f = cap / Math.sqrt(e2)
      ex *= f
      ey *= f
    }
    const bx = cx + ex,
      by = cy + ey
    const k11 = mA + mB + rAy * rAy * iA + rBy * rBy * iB
    const k12 = -rAy * rAx * iA - rBy * rBx * iB
    const k22 = mA + mB + rAx * rAx * iA + rBx * rBx * iB
    let det = k11 * k22 - k12 * k12
    if (det === 0) continue
    det = 1 / det
    const lx = -ms * det * (k22 * bx - k12 * by) - is * rows[o + PX]
    const ly = -ms * det * (k11 * by - k12 * bx) - is * rows[o + PY]
    rows[o + PX] += lx
    rows[o + PY] += ly
    vx[a] -= mA * lx
    vy[a] -= mA * ly
    w[a] = wA - iA * (rAx * ly - rAy * lx)
    vx[b] += mB * lx
    vy[b] += mB * ly
    w[b] = wB + iB * (rBx * ly - rBy * lx)
  }
}

/**
 * Point constraints of rows [r0, r1) in the relax pass (solvePoint's, rigid: no bias, no softness).
 * @param {Float64Array} rows @param {Int32Array} ab @param {Float64Array} vx @param {Float64Array} vy
 * @param {Float64Array} w @param {Float64Array} ang @param {Float64Array} dpx @param {Float64Array} dpy
 * @param {Float64Array} dqc @param {Float64Array} dqs @param {number} r0 @param {number} r1
 * @param {boolean} weld
 */
function relaxPoint(rows, ab, vx, vy, w, ang, dpx, dpy, dqc, dqs, r0, r1, weld) {
  for (let r = r0; r < r1; r++) {
    const o = ROW * r
    // a weld of a tree was solved exactly by solveWeldTrees
    if (weld && rows[o + TREE] !== 0) continue
    const a = ab[2 * r],
      b = ab[2 * r + 1]
    const mA = rows[o + MA],
      mB = rows[o + MB],
      iA = rows[o + IA],
      iB = rows[o + IB]
    if (weld && iA + iB > 0) {
      // angular part first (Box2D's weld order)
      const lambda = -(w[b] - w[a]) / (iA + iB)
      rows[o + PANG] += lambda
      w[a] -= iA * lambda
      w[b] += iB * lambda
    }
    const rAx = dqc[a] * rows[o + RAX] - dqs[a] * rows[o + RAY],
      rAy = dqs[a] * rows[o + RAX] + dqc[a] * rows[o + RAY]
    const rBx = dqc[b] * rows[o + RBX] - dqs[b] * rows[o + RBY],
      rBy = dqs[b] * rows[o + RBX] + dqc[b] * rows[o + RBY]
    const wA = w[a],
      wB = w[b]
    const cx = vx[b] - wB * rBy - vx[a] + wA * rAy
    const cy = vy[b] + wB * rBx - vy[a] - wA * rAx
    const k11 = mA + mB + rAy * rAy * iA + rBy * rBy * iB
    const k12 = -rAy * rAx * iA - rBy * rBx * iB
    const k22 = mA + mB + rAx * rAx * iA + rBx * rBx * iB
    let det = k11 * k22 - k12 * k12
    if (det === 0) continue
    det = 1 / det
    const lx = -det * (k22 * cx - k12 * cy)
    const ly = -det * (k11 * cy - k12 * cx)
    rows[o + PX] += lx
    rows[o + PY] += ly
    vx[a] -= mA * lx
    vy[a] -= mA * ly
    w[a] = wA - iA * (rAx * ly - rAy * lx)
    vx[b] += mB * lx
    vy[b] += mB * ly
    w[b] = wB + iB * (rBx * ly - rBy * lx)
  }
}

/**
 * Pointer joints of rows [r0, r1): a soft spring (its own hertz/damping) from the grabbed point
 * to the target, with the accumulated impulse clamped to maxForce·h.
 * @param {Float64Array} rows @param {Int32Array} ab @param {Float64Array} vx @param {Float64Array} vy
 * @param {Float64Array} w @param {Float64Array} dpx @param {Float64Array} dpy @param {Float64Array} dqc
 * @param {Float64Array} dqs @param {number} r0 @param {number} r1 @param {number} h
 */
function solvePointer(rows, ab, vx, vy, w, dpx, dpy, dqc, dqs, r0, r1, h) {
  for (let r = r0; r < r1; r++) {
    const o = ROW * r
    const b = ab[2 * r + 1]
    const mB = rows[o + MB],
      iB = rows[o + IB]
    if (mB === 0) continue
    const rBx = dqc[b] * rows[o + RBX] - dqs[b] * rows[o + RBY],
      rBy = dqs[b] * rows[o + RBX] + dqc[b] * rows[o + RBY]
    const br = rows[o + BR],
      ms = rows[o + MS],
      is = rows[o + IS]
    const cx = vx[b] - w[b] * rBy,
      cy = vy[b] + w[b] * rBx
    // grabbed point minus target: (x_B0 − target) + Δp_B + r_B
    const sx = rows[o + DCX] + dpx[b] + rBx,
      sy = rows[o + DCY] + dpy[b] + rBy
    const bx = cx + br * sx,
      by = cy + br * sy
    const k11 = mB + rBy * rBy * iB,
      k12 = -rBy * rBx * iB,
      k22 = mB + rBx * rBx * iB
    const det = 1 / (k11 * k22 - k12 * k12)
    const ox = rows[o + PX],
      oy = rows[o + PY]
    let lx = -ms * det * (k22 * bx - k12 * by) - is * ox
    let ly = -ms * det * (k11 * by - k12 * bx) - is * oy
    let nx = ox + lx,
      ny = oy + ly
    const maxImpulse = rows[o + MAXF] * h
    const mag = Math.sqrt(nx * nx + ny * ny)
    if (mag > maxImpulse) {
      nx *= maxImpulse / mag
      ny *= maxImpulse / mag
    }
    lx = nx - ox
    ly = ny - oy
    rows[o + PX] = nx
    rows[o + PY] = ny
    vx[b] += mB * lx
    vy[b] += mB * ly
    w[b] += iB * (rBx * ly - rBy * lx)
  }
}

/**
 * @typedef {{ uf: Int32Array, ground: Uint8Array, stamp: Uint32Array, gen: number,
 *   nodeOf: Int32Array, head: Int32Array, next: Int32Array, kind: Int32Array, parent: Int32Array,
 *   D: Float64Array, E: Float64Array, L: Float64Array, y: Float64Array, x: Float64Array,
 *   anc: Float64Array, inv: Float64Array, nodeCount: number }} WeldTrees
 */

/** @param {number} cap @returns {WeldTrees} */
function createWeldTrees(cap) {
  return {
    uf: new Int32Array(cap),
    ground: new Uint8Array(cap),
    stamp: new Uint32Array(cap),
    gen: 0,
    nodeOf: new Int32Array(cap),
    head: new Int32Array(cap),
    next: new Int32Array(128),
    kind: new Int32Array(192),
    parent: new Int32Array(192),
    D: new Float64Array(9 * 192),
    E: new Float64Array(9 * 192),
    L: new Float64Array(9 * 192),
    y: new Float64Array(3 * 192),
    x: new Float64Array(3 * 192),
    anc: new Float64Array(4 * 192),
    inv: new Float64Array(9),
    nodeCount: 0,
  }
}

/** @param {WeldTrees} T @param {number} n rows */
function reserveTrees(T, n) {
  if (T.next.length < 2 * n) T.next = new Int32Array(4 * n)
  const m = 3 * n
  if (T.kind.length >= m) return
  const k = 2 * m
  T.kind = new Int32Array(k)
  T.parent = new Int32Array(k)
  T.D = new Float64Array(9 * k)
  T.E = new Float64Array(9 * k)
  T.L = new Float64Array(9 * k)
  T.y = new Float64Array(3 * k)
  T.x = new Float64Array(3 * k)
  T.anc = new Float64Array(4 * k)
}

/** union-find root of body e (entries stamped by T.gen) @param {WeldTrees} T @param {number} e */
function findRoot(T, e) {
  if (T.stamp[e] !== T.gen) {
    T.stamp[e] = T.gen
    T.uf[e] = e
    T.ground[e] = 0
    T.head[e] = -1
    T.nodeOf[e] = -1
  }
  let r = e
  while (T.uf[r] !== r) r = T.uf[r]
  while (T.uf[e] !== r) {
    const up = T.uf[e]
    T.uf[e] = r
    e = up
  }
  return r
}

/**
 * Welds solved exactly, as trees (a bitphys decision). A weld locks all three relative degrees
 * of freedom, so its Gauss–Seidel solve is a chain of 3×3 soft springs k = m_eff·ω²; a beam of
 * welded boxes bends by its bending moment over that stiffness (ten 1 m × 0.2 m boxes: 138 mm at
 * midspan at jointHertz 60) whatever the substeps, and without the springs' impulse feedback
 * (the soft constraint's impulseScale) the sweeps do not converge on a beam (its stiffness matrix
 * has a condition number growing as n⁴) and the beam oscillated to metres. Welds whose bodies
 * form a tree are instead solved together, exactly, each pass: the velocity change Δv and weld
 * impulses λ solve [M −Jᵀ; −J 0]·(Δv, λ) = (0, m_s·(J·v + bias)), eliminated leaves first over
 * the body–weld tree (Baraff's linear-time sparse factorisation; no fill-in on a tree), so each
 * weld ends with J·v = −bias and the static load is carried with no deflection. The position
 * error is still corrected softly (bias rate and mass scale of jointHertz), but without the
 * impulse feedback that made each weld a spring. A tree may hang from at most one fixed body (a
 * weld to a static or kinematic body is its root); welds that close a loop, a second fixed
 * attachment, or touch a body with only one of mass or rotation fixed stay on the Gauss–Seidel
 * path.
 * @param {JointSolver} R @param {number} n active rows
 */
function buildWeldTrees(R, n) {
  const T = R.trees
  T.nodeCount = 0
  const { rows, ab } = R
  T.gen = (T.gen + 1) >>> 0 || 1
  // the loop every step runs, alone in its function (docs/architecture.md, "Hot loops"); the
  // rest runs only when welds form trees
  if (!markTreeWelds(R, T, rows, ab, R.ents, n)) return
  reserveTrees(T, n)
  // adjacency: entry 2r + side on its (dynamic) body's list
  for (let r = 0; r < n; r++) {
    if (rows[ROW * r + TREE] === 0) continue
    for (let side = 0; side < 2; side++) {
      const e = ab[2 * r + side]
      if (rows[ROW * r + (side ? MB : MA)] === 0) continue
      T.next[2 * r + side] = T.head[e]
      T.head[e] = 2 * r + side
    }
  }
  // roots: the fixed attachments first, then any body of the trees left
  for (let r = 0; r < n; r++) {
    const o = ROW * r
    if (rows[o + TREE] === 1 && (rows[o + MA] === 0 || rows[o + MB] === 0)) placeTree(R, -1 - r)
  }
  for (let r = 0; r < n; r++) if (rows[ROW * r + TREE] === 1) placeTree(R, ab[2 * r])
}

/**
 * buildWeldTrees's first loop: marks each rigid weld that joins a tree (rows[o + TREE] = 1),
 * grouping bodies by union-find with at most one fixed attachment a tree; whether any did.
 * @param {JointSolver} R @param {WeldTrees} T @param {Float64Array} rows @param {Int32Array} ab
 * @param {Int32Array} ents @param {number} n
 */
function markTreeWelds(R, T, rows, ab, ents, n) {
  let any = false
  for (let r = 0; r < n; r++) {
    const o = ROW * r
    if (rows[o + SPRING] !== 0 || rowType(R, ents[r]) !== JOINT_WELD) continue
    const fa = rows[o + MA] === 0 && rows[o + IA] === 0,
      fb = rows[o + MB] === 0 && rows[o + IB] === 0
    const da = rows[o + MA] > 0 && rows[o + IA] > 0,
      db = rows[o + MB] > 0 && rows[o + IB] > 0
    if (!(fa || da) || !(fb || db) || (fa && fb)) continue
    if (fa || fb) {
      const g = findRoot(T, fa ? ab[2 * r + 1] : ab[2 * r])
      if (T.ground[g]) continue
      T.ground[g] = 1
    } else {
      const ra = findRoot(T, ab[2 * r]),
        rb = findRoot(T, ab[2 * r + 1])
      if (ra === rb || (T.ground[ra] && T.ground[rb])) continue
      T.uf[rb] = ra
      T.ground[ra] |= T.ground[rb]
    }
    rows[o + TREE] = 1
    any = true
  }
  return any
}

/** @param {JointSolver} R @param {number} e joint entity */
function rowType(R, e) {
  return R.jointType[e]
}

/**
 * Breadth-first from root node kind (body entity ≥ 0, or −1 − row for a weld): appends the tree's
 * nodes, parents before children.
 * @param {JointSolver} R @param {number} rootKind
 */
function placeTree(R, rootKind) {
  const T = R.trees
  const { rows, ab } = R
  let q = T.nodeCount
  addNode(R, rootKind, -1)
  while (q < T.nodeCount) {
    const k = T.kind[q]
    if (k < 0) {
      const r = -1 - k
      for (let side = 0; side < 2; side++) {
        const e = ab[2 * r + side]
        if (rows[ROW * r + (side ? MB : MA)] > 0 && T.nodeOf[e] < 0) addNode(R, e, q)
      }
    } else {
      for (let j = T.head[k]; j >= 0; j = T.next[j]) {
        const r = j >> 1
        if (rows[ROW * r + TREE] === 1) addNode(R, -1 - r, q)
      }
    }
    q++
  }
}

/** @param {JointSolver} R @param {number} kind @param {number} parent */
function addNode(R, kind, parent) {
  const T = R.trees
  const i = T.nodeCount++
  T.kind[i] = kind
  T.parent[i] = parent
  if (kind >= 0) T.nodeOf[kind] = i
  else R.rows[ROW * (-1 - kind) + TREE] = 2
}

/**
 * Writes into T.E[9i..] the block −J of weld row r on body e (rows: point x, point y, angle;
 * columns: vx, vy, ω), transposed when the node i is the body: J = ±[1 0 −r_y; 0 1 r_x; 0 0 1],
 * + for body b. Anchors from T.anc of the weld's node.
 * @param {WeldTrees} T @param {number} i @param {number} jn weld node @param {number} side 0 = a, 1 = b @param {boolean} transpose
 */
function writeEdge(T, i, jn, side, transpose) {
  const s = side ? -1 : 1 // −J
  const rx = T.anc[4 * jn + 2 * side],
    ry = T.anc[4 * jn + 2 * side + 1]
  const E = T.E,
    o = 9 * i
  E[o] = s
  E[o + 4] = s
  E[o + 8] = s
  if (!transpose) {
    E[o + 1] = 0
    E[o + 2] = -s * ry
    E[o + 3] = 0
    E[o + 5] = s * rx
    E[o + 6] = 0
    E[o + 7] = 0
  } else {
    E[o + 1] = 0
    E[o + 2] = 0
    E[o + 3] = 0
    E[o + 5] = 0
    E[o + 6] = -s * ry
    E[o + 7] = s * rx
  }
}

/** 3×3 inverse of A[a..a+8] into out (cofactors) @param {Float64Array} A @param {number} a @param {Float64Array} out */
function invert3(A, a, out) {
  const m00 = A[a],
    m01 = A[a + 1],
    m02 = A[a + 2],
    m10 = A[a + 3],
    m11 = A[a + 4],
    m12 = A[a + 5],
    m20 = A[a + 6],
    m21 = A[a + 7],
    m22 = A[a + 8]
  const c00 = m11 * m22 - m12 * m21,
    c01 = m12 * m20 - m10 * m22,
    c02 = m10 * m21 - m11 * m20
  const det = m00 * c00 + m01 * c01 + m02 * c02
  const d = det !== 0 ? 1 / det : 0
  out[0] = c00 * d
  out[1] = (m02 * m21 - m01 * m22) * d
  out[2] = (m01 * m12 - m02 * m11) * d
  out[3] = c01 * d
  out[4] = (m00 * m22 - m02 * m20) * d
  out[5] = (m02 * m10 - m00 * m12) * d
  out[6] = c02 * d
  out[7] = (m01 * m20 - m00 * m21) * d
  out[8] = (m00 * m11 - m01 * m10) * d
}

/**
 * One pass over the weld trees (see buildWeldTrees): assemble, eliminate leaves first, back
 * substitute, apply Δv to the bodies and λ to the welds' accumulated impulses.
 * @param {JointSolver} R @param {boolean} useBias
 */
function solveWeldTrees(R, useBias) {
  const T = R.trees
  const { rows, ab, vx, vy, w, ang, im, ii, dpx, dpy, dqc, dqs } = R
  const N = T.nodeCount
  const { kind, parent, D, E, L, y, x, anc, inv } = T
  for (let i = 0; i < N; i++) {
    const k = kind[i],
      o9 = 9 * i,
      o3 = 3 * i
    for (let c = 0; c < 9; c++) D[o9 + c] = 0
    if (k >= 0) {
      D[o9] = D[o9 + 4] = 1 / im[k]
      D[o9 + 8] = 1 / ii[k]
      y[o3] = y[o3 + 1] = y[o3 + 2] = 0
      if (parent[i] >= 0) {
        const r = -1 - kind[parent[i]]
        writeEdge(T, i, parent[i], ab[2 * r + 1] === k ? 1 : 0, true)
      }
      continue
    }
    const r = -1 - k,
      o = ROW * r
    const a = ab[2 * r],
      b = ab[2 * r + 1]
    const rAx = dqc[a] * rows[o + RAX] - dqs[a] * rows[o + RAY],
      rAy = dqs[a] * rows[o + RAX] + dqc[a] * rows[o + RAY]
    const rBx = dqc[b] * rows[o + RBX] - dqs[b] * rows[o + RBY],
      rBy = dqs[b] * rows[o + RBX] + dqc[b] * rows[o + RBY]
    anc[4 * i] = rAx
    anc[4 * i + 1] = rAy
    anc[4 * i + 2] = rBx
    anc[4 * i + 3] = rBy
    const br = useBias ? rows[o + BR] : 0
    const ms = useBias ? rows[o + MS] : 1
    const cx = vx[b] - w[b] * rBy - vx[a] + w[a] * rAy
    const cy = vy[b] + w[b] * rBx - vy[a] - w[a] * rAx
    const cw = w[b] - w[a]
    const sx = dpx[b] - dpx[a] + rows[o + DCX] + rBx - rAx
    const sy = dpy[b] - dpy[a] + rows[o + DCY] + rBy - rAy
    const sw = ang[b] - ang[a] - rows[o + REF]
    y[o3] = ms * (cx + br * sx)
    y[o3 + 1] = ms * (cy + br * sy)
    y[o3 + 2] = ms * (cw + br * sw)
    if (parent[i] >= 0) writeEdge(T, i, i, kind[parent[i]] === b ? 1 : 0, false)
  }
  // eliminate children into parents (children come after their parent in the node order)
  for (let i = N - 1; i >= 0; i--) {
    const p = parent[i]
    if (p < 0) continue
    const o9 = 9 * i,
      o3 = 3 * i,
      p9 = 9 * p,
      p3 = 3 * p
    invert3(D, o9, inv)
    // L = D⁻¹·E, y ← D⁻¹·y
    for (let rr = 0; rr < 3; rr++)
      for (let cc = 0; cc < 3; cc++)
        L[o9 + 3 * rr + cc] =
          inv[3 * rr] * E[o9 + cc] + inv[3 * rr + 1] * E[o9 + 3 + cc] + inv[3 * rr + 2] * E[o9 + 6 + cc]
    const y0 = y[o3],
      y1 = y[o3 + 1],
      y2 = y[o3 + 2]
    y[o3] = inv[0] * y0 + inv[1] * y1 + inv[2] * y2
    y[o3 + 1] = inv[3] * y0 + inv[4] * y1 + inv[5] * y2
    y[o3 + 2] = inv[6] * y0 + inv[7] * y1 + inv[8] * y2
    // D_p −= Eᵀ·L, y_p −= Eᵀ·y
    for (let rr = 0; rr < 3; rr++) {
      for (let cc = 0; cc < 3; cc++)
        D[p9 + 3 * rr + cc] -=
          E[o9 + rr] * L[o9 + cc] + E[o9 + 3 + rr] * L[o9 + 3 + cc] + E[o9 + 6 + rr] * L[o9 + 6 + cc]
      y[p3 + rr] -= E[o9 + rr] * y[o3] + E[o9 + 3 + rr] * y[o3 + 1] + E[o9 + 6 + rr] * y[o3 + 2]
    }
  }
  // back substitution, parents first: x = D⁻¹·y at a root, x = y − L·x_parent below
  for (let i = 0; i < N; i++) {
    const p = parent[i],
      o3 = 3 * i,
      o9 = 9 * i
    if (p < 0) {
      invert3(D, o9, inv)
      const y0 = y[o3],
        y1 = y[o3 + 1],
        y2 = y[o3 + 2]
      x[o3] = inv[0] * y0 + inv[1] * y1 + inv[2] * y2
      x[o3 + 1] = inv[3] * y0 + inv[4] * y1 + inv[5] * y2
      x[o3 + 2] = inv[6] * y0 + inv[7] * y1 + inv[8] * y2
    } else {
      const p3 = 3 * p
      for (let rr = 0; rr < 3; rr++)
        x[o3 + rr] =
          y[o3 + rr] -
          L[o9 + 3 * rr] * x[p3] -
          L[o9 + 3 * rr + 1] * x[p3 + 1] -
          L[o9 + 3 * rr + 2] * x[p3 + 2]
    }
    const k = kind[i]
    if (k >= 0) {
      vx[k] += x[o3]
      vy[k] += x[o3 + 1]
      w[k] += x[o3 + 2]
    } else {
      const o = ROW * (-1 - k)
      rows[o + PX] += x[o3]
      rows[o + PY] += x[o3 + 1]
      rows[o + PANG] += x[o3 + 2]
    }
  }
}
