import { describe, expect, it } from 'vitest'
import { attachPipeline, createPhysicsWorld, spawnCircle, step } from '../src/index.js'
import { integratePositions } from '../systems/integrate-positions.js'
import { integrateVelocities } from '../systems/integrate-velocities.js'

/**
 * Drop a ball for `steps` steps and return its state.
 * @param {number} dt
 * @param {number} substeps
 * @param {number} steps
 */
function drop(dt, substeps, steps) {
  const world = createPhysicsWorld({ dt, substeps, gravity: { x: 0, y: 9.81 } })
  attachPipeline(world, [integrateVelocities, integratePositions])
  const e = spawnCircle(world, { x: 0, y: 0, radius: 0.1 })
  for (let i = 0; i < steps; i++) step(world)
  return { y: world.components.Position.y[e], vy: world.components.Velocity.y[e], t: world.time }
}

describe('free fall (semi-implicit Euler, the rigid-body path)', () => {
  it('matches the discrete closed form y_N = g·h²·N(N+1)/2, v_N = g·h·N', () => {
    const g = 9.81
    for (const [dt, sub, steps] of [
      [1 / 60, 4, 120],
      [1 / 30, 1, 45],
      [0.01, 3, 200],
    ]) {
      const { y, vy } = drop(dt, sub, steps)
      const h = dt / sub
      const N = steps * sub
      expect(vy).toBeCloseTo(g * h * N, 10)
      expect(Math.abs(y - (g * h * h * N * (N + 1)) / 2) / y).toBeLessThan(1e-12)
    }
  })

  it('converges to ½·g·t² as dt → 0, with first-order error', () => {
    const g = 9.81
    const T = 2
    const errs = [1 / 30, 1 / 60, 1 / 120, 1 / 240].map((dt) => {
      const { y, t } = drop(dt, 1, Math.round(T / dt))
      expect(t).toBeCloseTo(T, 9)
      return Math.abs(y - 0.5 * g * T * T)
    })
    for (let i = 1; i < errs.length; i++) expect(errs[i - 1] / errs[i]).toBeCloseTo(2, 1)
    expect(errs[errs.length - 1]).toBeLessThan(0.05)
  })
})
