import { defineSystem, Phase, Stage } from '../src/pipeline.js'

/**
 * Semi-implicit Euler, velocity half: v += (F/m + g·scale)·h, ω += τ/I·h for every awake
 * dynamic body, then linear and angular drag as an implicit (unconditionally stable) decay
 * v ← v / (1 + h·c/m), the exact backward-Euler step of m·v' = −c·v.
 * Reads Force, Mass, Drag, GravityScale; writes Velocity, AngularVelocity.
 */
export const integrateVelocities = defineSystem({
  name: 'integrateVelocities',
  phase: Phase.Substep,
  stage: Stage.IntegrateVelocities,
  provides: ['velocityIntegration'],
  run(world, h) {
    const { Velocity, AngularVelocity, Force, Mass, Drag, GravityScale } = world.components
    const vx = Velocity.x,
      vy = Velocity.y,
      w = AngularVelocity.value
    const fx = Force.x,
      fy = Force.y,
      tq = Force.torque
    const im = Mass.invMass,
      ii = Mass.invInertia,
      dl = Drag.linear,
      da = Drag.angular,
      gs = GravityScale.value
    const gx = world.gravity.x * h,
      gy = world.gravity.y * h
    const ids = world.q.awake.dense
    for (let i = 0; i < ids.length; i++) {
      const e = ids[i]
      const m1 = im[e]
      const s = gs[e]
      const lin = 1 / (1 + h * dl[e] * m1)
      vx[e] = (vx[e] + fx[e] * m1 * h + gx * s) * lin
      vy[e] = (vy[e] + fy[e] * m1 * h + gy * s) * lin
      w[e] = (w[e] + tq[e] * ii[e] * h) / (1 + h * da[e] * ii[e])
    }
  },
})
