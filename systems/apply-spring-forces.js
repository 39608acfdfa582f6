import { defineSystem, Phase, Stage } from '../src/pipeline.js'

/**
 * Hooke springs for the rigid-body path, applied every substep as velocity changes (the
 * semi-implicit Euler kick of the spring force): on a from b,
 *   F = −k·(|d| − rest)·n − c·((v_a − v_b)·n)·n,   d = x_a − x_b, n = d/|d|,
 * and −F on b. List it before integrateVelocities. Particle scenes use integrateParticles
 * instead, which evaluates the same force inside the chosen integrator.
 * Reads Spring, Position, Velocity, Mass; writes Velocity.
 */
export const applySpringForces = defineSystem({
  name: 'applySpringForces',
  phase: Phase.Substep,
  stage: Stage.IntegrateVelocities,
  run(world, h) {
    const { Spring, Position, Velocity, Mass } = world.components
    const sa = Spring.a,
      sb = Spring.b,
      sk = Spring.k,
      sr = Spring.restLength,
      sc = Spring.damping
    const px = Position.x,
      py = Position.y,
      vx = Velocity.x,
      vy = Velocity.y,
      im = Mass.invMass
    const ids = world.q.springs.dense
    for (let i = 0; i < ids.length; i++) {
      const s = ids[i]
      const a = sa[s],
        b = sb[s]
      const dx = px[a] - px[b],
        dy = py[a] - py[b]
      const len = Math.sqrt(dx * dx + dy * dy)
      if (len < 1e-12) continue // coincident ends: direction undefined, no force
      const nx = dx / len,
        ny = dy / len
      const vrel = (vx[a] - vx[b]) * nx + (vy[a] - vy[b]) * ny
      const f = (-sk[s] * (len - sr[s]) - sc[s] * vrel) * h
      vx[a] += f * nx * im[a]
      vy[a] += f * ny * im[a]
      vx[b] -= f * nx * im[b]
      vy[b] -= f * ny * im[b]
    }
  },
})
