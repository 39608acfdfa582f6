/**
 * The motor joint's solver (Box2D v3's motor joint; src/joints.js spawnMotorJoint makes them).
 *
 * A motor joint drives body b's pose relative to body a towards a target: b's origin to the
 * point `linearOffset` of a's frame (the joint's anchor on a; its anchor on b is b's origin) and
 * θ_b − θ_a to `angularOffset` (referenceAngle). Each substep (in both passes: it is a bounded
 * force, not a rigid constraint whose error correction the relax pass strips) it asks for
 *   angular:  ω_b − ω_a = −c·C_θ/h,                C_θ = θ_b − θ_a − angularOffset, in (−π, π]
 *   linear:   v_B − v_A (at the anchors) = −c·d/h,  d = (b's origin) − (the target point)
 * with c the correctionFactor (the fraction of the error closed per substep), the angular part
 * first, and clamps each accumulated impulse: |λ_θ| ≤ maxTorque·h and |λ| ≤ maxForce·h (the
 * vector's length, as Box2D). With c = 0 it only resists relative motion with at most those
 * force and torque: top-down friction (docs/physics.md, "Motor joint").
 *
 * Its row is an ordinary joint row of systems/solve-joints.js (anchors, masses, impulses PX, PY,
 * PANG, the target angle REF, warm-started and stored with every joint's); writeMotorRow puts
 * c/h in BR, maxForce·h in MAXF and maxTorque·h in LEN, fields the motor joint does not use
 * otherwise.
 */
import { ROW_FIELDS } from '../../systems/solve-joints.js'

const TWO_PI = 2 * Math.PI

/**
 * Motor joint e's row fields after the common ones (systems/solve-joints.js writeJointRows).
 * @param {Float64Array} rows @param {number} o the row's offset
 * @param {import('../world.js').PhysicsWorld['components']['Joint']} J @param {number} e
 * @param {number} h substep, s
 */
export function writeMotorRow(rows, o, J, e, h) {
  const { BR, MAXF, LEN } = ROW_FIELDS
  rows[o + BR] = J.correctionFactor[e] / h
  rows[o + MAXF] = J.maxForce[e] * h
  rows[o + LEN] = J.maxMotorTorque[e] * h
}

/**
 * Motor joints of rows [r0, r1) (see the module comment), both passes.
 * @param {Float64Array} rows @param {Int32Array} ab @param {Float64Array} vx @param {Float64Array} vy
 * @param {Float64Array} w @param {Float64Array} ang @param {Float64Array} dpx @param {Float64Array} dpy
 * @param {Float64Array} dqc @param {Float64Array} dqs @param {number} r0 @param {number} r1
 */
export function solveMotor(rows, ab, vx, vy, w, ang, dpx, dpy, dqc, dqs, r0, r1) {
  const { ROW, RAX, RAY, RBX, RBY, DCX, DCY, MA, MB, IA, IB, BR, PX, PY, PANG, LEN, REF, MAXF } = ROW_FIELDS
  for (let r = r0; r < r1; r++) {
    const o = ROW * r
    const a = ab[2 * r],
      b = ab[2 * r + 1]
    const mA = rows[o + MA],
      mB = rows[o + MB],
      iA = rows[o + IA],
      iB = rows[o + IB]
    const br = rows[o + BR]
    let wA = w[a],
      wB = w[b]
    if (iA + iB > 0) {
      let C = ang[b] - ang[a] - rows[o + REF]
      if (C > Math.PI || C < -Math.PI) C -= TWO_PI * Math.round(C / TWO_PI)
      const old = rows[o + PANG],
        max = rows[o + LEN]
      const acc = Math.max(-max, Math.min(max, old - (wB - wA + br * C) / (iA + iB)))
      const imp = acc - old
      rows[o + PANG] = acc
      wA -= iA * imp
      wB += iB * imp
    }
    const rAx = dqc[a] * rows[o + RAX] - dqs[a] * rows[o + RAY],
      rAy = dqs[a] * rows[o + RAX] + dqc[a] * rows[o + RAY]
    const rBx = dqc[b] * rows[o + RBX] - dqs[b] * rows[o + RBY],
      rBy = dqs[b] * rows[o + RBX] + dqc[b] * rows[o + RBY]
    const bx = vx[b] - wB * rBy - vx[a] + wA * rAy + br * (dpx[b] - dpx[a] + rows[o + DCX] + rBx - rAx)
    const by = vy[b] + wB * rBx - vy[a] - wA * rAx + br * (dpy[b] - dpy[a] + rows[o + DCY] + rBy - rAy)
    const k11 = mA + mB + rAy * rAy * iA + rBy * rBy * iB
    const k12 = -rAy * rAx * iA - rBy * rBx * iB
    const k22 = mA + mB + rAx * rAx * iA + rBx * rBx * iB
    const det = k11 * k22 - k12 * k12
    if (det === 0) {
      w[a] = wA
      w[b] = wB
      continue
    }
    const ox = rows[o + PX],
      oy = rows[o + PY]
    let nx = ox - (k22 * bx - k12 * by) / det,
      ny = oy - (k11 * by - k12 * bx) / det
    const max = rows[o + MAXF]
    const m2 = nx * nx + ny * ny
    if (m2 > max * max) {
      const f = max / Math.sqrt(m2)
      nx *= f
      ny *= f
    }
    const lx = nx - ox,
      ly = ny - oy
    rows[o + PX] = nx
    rows[o + PY] = ny
    vx[a] -= mA * lx
    vy[a] -= mA * ly
    w[a] = wA - iA * (rAx * ly - rAy * lx)
    vx[b] += mB * lx
    vy[b] += mB * ly
    w[b] = wB + iB * (rBx * ly - rBy * lx)
  }
}
