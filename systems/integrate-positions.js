import { defineSystem, Phase, Stage } from '../src/pipeline.js'

/**
 * Semi-implicit Euler, position half: x += v·h, θ += ω·h for awake dynamic and for kinematic
 * bodies. Also accumulates the displacement and rotation since the start of the step
 * (world.solverBodies) that the contact solver uses to measure current separation; the rotation
 * is integrated as a unit complex number q ← normalize(q + h·ω·perp(q)) (Box2D v3's
 * b2IntegrateRotation), which needs no trigonometry.
 * Reads Velocity, AngularVelocity; writes Position, Angle, solverBodies.
 */
export const integratePositions = defineSystem({
  name: 'integratePositions',
  phase: Phase.Substep,
  stage: Stage.IntegratePositions,
  provides: ['positionIntegration'],
  run(world, h) {
    const { Position, Angle, Velocity, AngularVelocity } = world.components
    const { dpx, dpy, dqc, dqs } = world.solverBodies
    const px = Position.x,
      py = Position.y,
      a = Angle.value,
      vx = Velocity.x,
      vy = Velocity.y,
      w = AngularVelocity.value
    drift(world.q.awake.dense, h, px, py, a, vx, vy, w, dpx, dpy, dqc, dqs)
    drift(world.q.kinematic.dense, h, px, py, a, vx, vy, w, dpx, dpy, dqc, dqs)
  },
})

/**
 * x += v·h, θ += ω·h for bodies ids, alone in its function (docs/architecture.md, "Hot loops").
 * @param {ArrayLike<number>} ids @param {number} h @param {Float64Array} px @param {Float64Array} py
 * @param {Float64Array} a @param {Float64Array} vx @param {Float64Array} vy @param {Float64Array} w
 * @param {Float64Array} dpx @param {Float64Array} dpy @param {Float64Array} dqc @param {Float64Array} dqs
 */
function drift(ids, h, px, py, a, vx, vy, w, dpx, dpy, dqc, dqs) {
  for (let i = 0; i < ids.length; i++) {
    const e = ids[i]
    const dx = vx[e] * h,
      dy = vy[e] * h,
      da = w[e] * h
    px[e] += dx
    py[e] += dy
    a[e] += da
    dpx[e] += dx
    dpy[e] += dy
    const c = dqc[e],
      s = dqs[e]
    const c2 = c - da * s,
      s2 = s + da * c
    const inv = 1 / Math.sqrt(c2 * c2 + s2 * s2)
    dqc[e] = c2 * inv
    dqs[e] = s2 * inv
  }
}
