/**
 * Prismatic and wheel joints on the soft-step joint solver (systems/solve-joints.js), in Box2D
 * v3's formulation. Both keep b's anchor on a line through a's anchor along an axis fixed in a
 * (u: the axis turned by a's rotation; p = u turned by +90°); with d = (x_B + r_B) − (x_A + r_A)
 * the anchors' separation, the translation is t = u·d and
 * - the line constraint p·d = 0 (both), Jacobian (−p, −(d + r_A)×p, p, r_B×p);
 * - the prismatic joint also locks the angle θ_B − θ_A − θ_ref = 0, solved with the line as one
 *   2×2 block; the wheel joint turns freely, its motor drives ω_B − ω_A;
 * - along the axis (Jacobian (−u, −(d + r_A)×u, u, r_B×u), the axial mass m_u at step start):
 *   the prismatic joint's motor (relative speed to motorSpeed, m/s, impulse within
 *   ±maxMotorForce·h, in both passes), the spring (soft t = 0 at its hertz and ζ on m_u) and the
 *   limits (one-sided, speculative short of the limit, as the revolute's).
 * The spring acts in the biased pass only (a bitphys decision; Box2D, and this engine's distance
 * and revolute springs, apply it in the relax pass too). Applied again in the relax pass, after
 * the positions moved and the second half of the gravity kick, its static sag came out short by
 * the factor a2/(2(1 + a2)), a2 = hω(2ζ + hω) (1.8 % at 1 Hz, ζ 0.7, 4 substeps; 5.2 % at 3 Hz),
 * and its free oscillation lost amplitude twice over (44 % left after five periods at 1 Hz,
 * against 66 % in the biased pass alone). In the biased pass alone the sag is m·g/k exactly and
 * the period is closer (docs/physics.md, "Prismatic and wheel joints").
 * Rigid parts (line, angle, limits past them) use the world's jointHertz softness from the
 * joint's row in the biased pass and no bias in the relax pass.
 *
 * Layout: one SROW row of doubles per prismatic or wheel joint (R.sliders.rows), beside the
 * joint's ordinary row (anchors, masses, softness; systems/solve-joints.js ROW fields, whose
 * offsets are handed in as `F`), listed in sList; all of them are solved in one loop each pass,
 * before the other joints, like the revolute's angular rows. Joints of other types have none, so
 * their rows and arithmetic are untouched.
 */

import { SLIDER_LIMIT, SLIDER_MOTOR, SLIDER_SPRING } from '../../components/joint.js'
import { writeSoftness } from './softness.js'

export const SROW = 20
const SAXX = 0, // the axis in the world at step start (a's rotation then)
  SAXY = 1,
  SBITS = 2, // SLIDER_* bits in effect (a spring of 0 Hz is none)
  SAXM = 3, // axial mass m_u at step start
  SMM = 4, // the wheel's motor mass 1/(I_A⁻¹ + I_B⁻¹)
  SSPD = 5, // motor speed (m/s prismatic, rad/s wheel)
  SMAXI = 6, // the motor's largest impulse per substep (force·h or torque·h)
  SLO = 7,
  SHI = 8,
  SSBR = 9, // spring softness: bias rate, mass scale, impulse scale
  SSMS = 10,
  SSIS = 11,
  SPMOT = 12, // accumulated impulses: motor, spring, lower, upper, line, angle
  SPSPR = 13,
  SPLO = 14,
  SPHI = 15,
  SPPERP = 16,
  SPANG = 17,
  SINVH = 18,
  SWHEEL = 19 // 1: a wheel joint, 0: prismatic

/**
 * The ordinary row's field offsets the slider loops read (systems/solve-joints.js hands its own).
 * @typedef {{ ROW: number, RAX: number, RAY: number, RBX: number, RBY: number, DCX: number, DCY: number,
 *   MA: number, MB: number, IA: number, IB: number, BR: number, MS: number, IS: number, REF: number }} RowFields
 */

/** @typedef {{ rows: Float64Array, list: Int32Array, count: number }} SliderRows */

/** @returns {SliderRows} */
export function createSliderRows() {
  return { rows: new Float64Array(SROW * 16), list: new Int32Array(16), count: 0 }
}

/**
 * Appends the slider row of joint e (ordinary row r, already written) for this step.
 * @param {SliderRows} S @param {import('../world.js').PhysicsWorld['components']['Joint']} J
 * @param {number} e @param {number} r @param {Float64Array} rows the ordinary rows @param {RowFields} F
 * @param {number} ca cos of a's angle at step start @param {number} sa its sin
 * @param {boolean} wheel @param {boolean} warm @param {number} h
 */
export function writeSliderRow(S, J, e, r, rows, F, ca, sa, wheel, warm, h) {
  const k = S.count++
  if (S.list.length <= k) {
    const m = 2 * S.list.length
    const nr = new Float64Array(SROW * m)
    nr.set(S.rows)
    const nl = new Int32Array(m)
    nl.set(S.list)
    S.rows = nr
    S.list = nl
  }
  S.list[k] = r
  const s = SROW * k,
    x = S.rows,
    o = F.ROW * r
  const ux = ca * J.axisX[e] - sa * J.axisY[e],
    uy = sa * J.axisX[e] + ca * J.axisY[e]
  const mA = rows[o + F.MA],
    mB = rows[o + F.MB],
    iA = rows[o + F.IA],
    iB = rows[o + F.IB]
  // d + r_A = (x_B − x_A) + r_B at step start
  const ex = rows[o + F.DCX] + rows[o + F.RBX],
    ey = rows[o + F.DCY] + rows[o + F.RBY]
  const a1 = ex * uy - ey * ux,
    a2 = rows[o + F.RBX] * uy - rows[o + F.RBY] * ux
  const ku = mA + mB + iA * a1 * a1 + iB * a2 * a2
  let bits = J.slider[e]
  if (J.springHertz[e] === 0) bits &= ~SLIDER_SPRING
  if (!warm)
    J.motorImpulse[e] = J.springImpulse[e] = J.lowerImpulse[e] = J.upperImpulse[e] = J.perpImpulse[e] = 0
  x[s + SAXX] = ux
  x[s + SAXY] = uy
  x[s + SBITS] = bits
  x[s + SAXM] = ku > 0 ? 1 / ku : 0
  x[s + SMM] = iA + iB > 0 ? 1 / (iA + iB) : 0
  x[s + SSPD] = J.motorSpeed[e]
  x[s + SMAXI] = (wheel ? J.maxMotorTorque[e] : J.maxMotorForce[e]) * h
  x[s + SLO] = J.lowerTranslation[e]
  x[s + SHI] = J.upperTranslation[e]
  writeSoftness(x, s + SSBR, J.springHertz[e], J.springDampingRatio[e], h)
  x[s + SPMOT] = bits & SLIDER_MOTOR ? J.motorImpulse[e] : 0
  x[s + SPSPR] = bits & SLIDER_SPRING ? J.springImpulse[e] : 0
  x[s + SPLO] = bits & SLIDER_LIMIT ? J.lowerImpulse[e] : 0
  x[s + SPHI] = bits & SLIDER_LIMIT ? J.upperImpulse[e] : 0
  x[s + SPPERP] = warm ? J.perpImpulse[e] : 0
  x[s + SPANG] = wheel || !warm ? 0 : J.impulseAngular[e]
  x[s + SINVH] = 1 / h
  x[s + SWHEEL] = wheel ? 1 : 0
}

/**
 * Warm start: each slider's accumulated impulses applied along its current axis and line.
 * @param {Float64Array} x slider rows @param {Int32Array} list @param {number} n
 * @param {Float64Array} rows @param {Int32Array} ab @param {RowFields} F
 * @param {Float64Array} vx @param {Float64Array} vy @param {Float64Array} w @param {Float64Array} dpx
 * @param {Float64Array} dpy @param {Float64Array} dqc @param {Float64Array} dqs
 */
export function warmStartSliders(x, list, n, rows, ab, F, vx, vy, w, dpx, dpy, dqc, dqs) {
  const ROW = F.ROW
  for (let k = 0; k < n; k++) {
    const s = SROW * k,
      r = list[k],
      o = ROW * r
    const a = ab[2 * r],
      b = ab[2 * r + 1]
    const rBx = dqc[b] * rows[o + F.RBX] - dqs[b] * rows[o + F.RBY],
      rBy = dqs[b] * rows[o + F.RBX] + dqc[b] * rows[o + F.RBY]
    const ux = dqc[a] * x[s + SAXX] - dqs[a] * x[s + SAXY],
      uy = dqs[a] * x[s + SAXX] + dqc[a] * x[s + SAXY]
    // d + r_A = (x_B − x_A) + r_B (a's arm cancels)
    const ex = dpx[b] - dpx[a] + rows[o + F.DCX] + rBx,
      ey = dpy[b] - dpy[a] + rows[o + F.DCY] + rBy
    const a1 = ex * uy - ey * ux,
      a2 = rBx * uy - rBy * ux
    const s1 = ex * ux + ey * uy, // (d + r_A)×p with p = (−u_y, u_x)
      s2 = rBx * ux + rBy * uy
    const wheel = x[s + SWHEEL] !== 0
    const ax = (wheel ? 0 : x[s + SPMOT]) + x[s + SPSPR] + x[s + SPLO] - x[s + SPHI]
    const pp = x[s + SPPERP]
    const L = wheel ? x[s + SPMOT] : x[s + SPANG]
    const Px = ax * ux - pp * uy,
      Py = ax * uy + pp * ux
    const mA = rows[o + F.MA],
      mB = rows[o + F.MB],
      iA = rows[o + F.IA],
      iB = rows[o + F.IB]
    vx[a] -= mA * Px
    vy[a] -= mA * Py
    w[a] -= iA * (ax * a1 + pp * s1 + L)
    vx[b] += mB * Px
    vy[b] += mB * Py
    w[b] += iB * (ax * a2 + pp * s2 + L)
  }
}

/**
 * One pass over the sliders (useBias: the biased pass; else the relax pass): motor, spring,
 * limits along the axis, then the line (and the prismatic's angle).
 * @param {Float64Array} x slider rows @param {Int32Array} list @param {number} n
 * @param {Float64Array} rows @param {Int32Array} ab @param {RowFields} F
 * @param {Float64Array} vx @param {Float64Array} vy @param {Float64Array} w @param {Float64Array} ang
 * @param {Float64Array} dpx @param {Float64Array} dpy @param {Float64Array} dqc @param {Float64Array} dqs
 * @param {boolean} useBias
 */
export function solveSliders(x, list, n, rows, ab, F, vx, vy, w, ang, dpx, dpy, dqc, dqs, useBias) {
  const ROW = F.ROW
  for (let k = 0; k < n; k++) {
    const s = SROW * k,
      r = list[k],
      o = ROW * r
    const a = ab[2 * r],
      b = ab[2 * r + 1]
    const mA = rows[o + F.MA],
      mB = rows[o + F.MB],
      iA = rows[o + F.IA],
      iB = rows[o + F.IB]
    const rAx = dqc[a] * rows[o + F.RAX] - dqs[a] * rows[o + F.RAY],
      rAy = dqs[a] * rows[o + F.RAX] + dqc[a] * rows[o + F.RAY]
    const rBx = dqc[b] * rows[o + F.RBX] - dqs[b] * rows[o + F.RBY],
      rBy = dqs[b] * rows[o + F.RBX] + dqc[b] * rows[o + F.RBY]
    const ux = dqc[a] * x[s + SAXX] - dqs[a] * x[s + SAXY],
      uy = dqs[a] * x[s + SAXX] + dqc[a] * x[s + SAXY]
    const ex = dpx[b] - dpx[a] + rows[o + F.DCX] + rBx,
      ey = dpy[b] - dpy[a] + rows[o + F.DCY] + rBy
    // d = e − r_A; translation t = u·d
    const dx = ex - rAx,
      dy = ey - rAy
    const tr = ux * dx + uy * dy
    const a1 = ex * uy - ey * ux,
      a2 = rBx * uy - rBy * ux
    const bits = x[s + SBITS]
    const wheel = x[s + SWHEEL] !== 0
    const axm = x[s + SAXM]
    // along the axis: Ċ = u·(v_B − v_A) + a2·ω_B − a1·ω_A; an impulse λ moves v by ∓m⁻¹λu, ω by ∓I⁻¹λa
    if (bits & SLIDER_MOTOR) {
      const old = x[s + SPMOT],
        max = x[s + SMAXI]
      if (wheel) {
        const acc = Math.max(-max, Math.min(max, old - x[s + SMM] * (w[b] - w[a] - x[s + SSPD])))
        const imp = acc - old
        x[s + SPMOT] = acc
        w[a] -= iA * imp
        w[b] += iB * imp
      } else {
        const cd = ux * (vx[b] - vx[a]) + uy * (vy[b] - vy[a]) + a2 * w[b] - a1 * w[a]
        const acc = Math.max(-max, Math.min(max, old + axm * (x[s + SSPD] - cd)))
        const imp = acc - old
        x[s + SPMOT] = acc
        applyAxial(vx, vy, w, a, b, mA, mB, iA, iB, ux, uy, a1, a2, imp)
      }
    }
    // the spring acts in the biased pass only, whose velocities move the positions (see the top)
    if (bits & SLIDER_SPRING && useBias) {
      const cd = ux * (vx[b] - vx[a]) + uy * (vy[b] - vy[a]) + a2 * w[b] - a1 * w[a]
      const imp = -axm * x[s + SSMS] * (cd + x[s + SSBR] * tr) - x[s + SSIS] * x[s + SPSPR]
      x[s + SPSPR] += imp
      applyAxial(vx, vy, w, a, b, mA, mB, iA, iB, ux, uy, a1, a2, imp)
    }
    if (bits & SLIDER_LIMIT) {
      for (let side = 0; side < 2; side++) {
        // lower: C = t − lo, Ċ = u·Δv; upper: C = hi − t, Ċ = −u·Δv
        const sg = side === 0 ? 1 : -1
        const C = side === 0 ? tr - x[s + SLO] : x[s + SHI] - tr
        let bias = 0,
          ms = 1,
          is = 0
        if (C > 0) bias = C * x[s + SINVH]
        else if (useBias) {
          bias = rows[o + F.BR] * C
          ms = rows[o + F.MS]
          is = rows[o + F.IS]
        }
        const f = s + SPLO + side
        const old = x[f]
        const cd = ux * (vx[b] - vx[a]) + uy * (vy[b] - vy[a]) + a2 * w[b] - a1 * w[a]
        const acc = Math.max(0, old - axm * ms * (sg * cd + bias) - is * old)
        x[f] = acc
        applyAxial(vx, vy, w, a, b, mA, mB, iA, iB, ux, uy, a1, a2, sg * (acc - old))
      }
    }
    solveLine(
      x,
      s,
      rows,
      o,
      F,
      vx,
      vy,
      w,
      ang,
      a,
      b,
      mA,
      mB,
      iA,
      iB,
      ux,
      uy,
      ex,
      ey,
      dx,
      dy,
      rBx,
      rBy,
      wheel,
      useBias,
    )
  }
}

/**
 * An impulse λ along the axis: −λ on a at (d + r_A), +λ on b at r_B (arms a1, a2).
 * @param {Float64Array} vx @param {Float64Array} vy @param {Float64Array} w @param {number} a @param {number} b
 * @param {number} mA @param {number} mB @param {number} iA @param {number} iB @param {number} ux @param {number} uy
 * @param {number} a1 @param {number} a2 @param {number} imp
 */
function applyAxial(vx, vy, w, a, b, mA, mB, iA, iB, ux, uy, a1, a2, imp) {
  vx[a] -= mA * imp * ux
  vy[a] -= mA * imp * uy
  w[a] -= iA * imp * a1
  vx[b] += mB * imp * ux
  vy[b] += mB * imp * uy
  w[b] += iB * imp * a2
}

/**
 * The line constraint p·d = 0 (p = u turned +90°), and for a prismatic joint the angle with it
 * as a 2×2 block K = [m_A⁻¹ + m_B⁻¹ + I_A⁻¹s1² + I_B⁻¹s2², I_A⁻¹s1 + I_B⁻¹s2; ·, I_A⁻¹ + I_B⁻¹].
 * @param {Float64Array} x @param {number} s @param {Float64Array} rows @param {number} o @param {RowFields} F
 * @param {Float64Array} vx @param {Float64Array} vy @param {Float64Array} w @param {Float64Array} ang
 * @param {number} a @param {number} b @param {number} mA @param {number} mB @param {number} iA @param {number} iB
 * @param {number} ux @param {number} uy @param {number} ex (d + r_A) x @param {number} ey
 * @param {number} dx d x @param {number} dy @param {number} rBx @param {number} rBy
 * @param {boolean} wheel @param {boolean} useBias
 */
function solveLine(
  x,
  s,
  rows,
  o,
  F,
  vx,
  vy,
  w,
  ang,
  a,
  b,
  mA,
  mB,
  iA,
  iB,
  ux,
  uy,
  ex,
  ey,
  dx,
  dy,
  rBx,
  rBy,
  wheel,
  useBias,
) {
  const px = -uy,
    py = ux
  const s1 = ex * py - ey * px,
    s2 = rBx * py - rBy * px
  let br = 0,
    ms = 1,
    is = 0
  if (useBias) {
    br = rows[o + F.BR]
    ms = rows[o + F.MS]
    is = rows[o + F.IS]
  }
  const cd1 = px * (vx[b] - vx[a]) + py * (vy[b] - vy[a]) + s2 * w[b] - s1 * w[a]
  const c1 = px * dx + py * dy
  const k11 = mA + mB + iA * s1 * s1 + iB * s2 * s2
  let l1 = 0,
    l2 = 0
  if (wheel) {
    if (k11 === 0) return
    l1 = (-ms * (cd1 + br * c1)) / k11 - is * x[s + SPPERP]
  } else {
    const k12 = iA * s1 + iB * s2
    let k22 = iA + iB
    if (k22 === 0) k22 = 1 // both bodies' rotation fixed: the angle row is void
    const det = k11 * k22 - k12 * k12
    if (det === 0) return
    const b1 = cd1 + br * c1
    const b2 = w[b] - w[a] + br * (ang[b] - ang[a] - rows[o + F.REF])
    l1 = (-ms * (k22 * b1 - k12 * b2)) / det - is * x[s + SPPERP]
    l2 = (-ms * (k11 * b2 - k12 * b1)) / det - is * x[s + SPANG]
    x[s + SPANG] += l2
  }
  x[s + SPPERP] += l1
  const Px = l1 * px,
    Py = l1 * py
  vx[a] -= mA * Px
  vy[a] -= mA * Py
  w[a] -= iA * (l1 * s1 + l2)
  vx[b] += mB * Px
  vy[b] += mB * Py
  w[b] += iB * (l1 * s2 + l2)
}

/**
 * After the substeps: each slider's impulses back to the Joint store (after the ordinary rows',
 * which this overwrites): the scalar impulses for the warm start and snapshots, its linear
 * impulse in the world frame (impulseX, impulseY) and its angular one (impulseAngular: the
 * prismatic's angle lock, the wheel's motor) for jointForce.
 * @param {import('../world.js').PhysicsWorld['components']['Joint']} J @param {Float64Array} x
 * @param {Int32Array} list @param {Int32Array} ents @param {Int32Array} ab @param {number} n
 * @param {Float64Array} dqc @param {Float64Array} dqs
 */
export function storeSliders(J, x, list, ents, ab, n, dqc, dqs) {
  for (let k = 0; k < n; k++) {
    const s = SROW * k,
      r = list[k],
      e = ents[r],
      a = ab[2 * r]
    const ux = dqc[a] * x[s + SAXX] - dqs[a] * x[s + SAXY],
      uy = dqs[a] * x[s + SAXX] + dqc[a] * x[s + SAXY]
    const wheel = x[s + SWHEEL] !== 0
    J.motorImpulse[e] = x[s + SPMOT]
    J.springImpulse[e] = x[s + SPSPR]
    J.lowerImpulse[e] = x[s + SPLO]
    J.upperImpulse[e] = x[s + SPHI]
    J.perpImpulse[e] = x[s + SPPERP]
    const ax = (wheel ? 0 : x[s + SPMOT]) + x[s + SPSPR] + x[s + SPLO] - x[s + SPHI]
    const pp = x[s + SPPERP]
    J.impulseX[e] = ax * ux - pp * uy
    J.impulseY[e] = ax * uy + pp * ux
    J.impulseAxial[e] = 0
    J.impulseAngular[e] = wheel ? x[s + SPMOT] : x[s + SPANG]
  }
}
