import { describe, expect, it } from 'vitest'
import { runScene } from '../src/headless.js'
import pendulum from '../scenes/pendulum.js'

/**
 * Bytes of every Float64 store of the world, concatenated.
 * @param {import('../src/world.js').PhysicsWorld} world
 */
function stateBytes(world) {
  const parts = []
  for (const comp of Object.values(world.components)) {
    for (const arr of Object.values(comp))
      if (arr instanceof Float64Array) parts.push(...new Uint8Array(arr.buffer))
  }
  return Uint8Array.from(parts)
}

describe('determinism', () => {
  it('the same scene twice gives bit-identical Float64 state', () => {
    for (const integrator of ['verlet', 'rk4']) {
      const a = runScene(pendulum, {
        seconds: 20,
        params: { theta0: 120 },
        settings: { integrator, capacity: 64 },
      })
      const b = runScene(pendulum, {
        seconds: 20,
        params: { theta0: 120 },
        settings: { integrator, capacity: 64 },
      })
      expect(Buffer.compare(stateBytes(a.world), stateBytes(b.world))).toBe(0)
    }
  })

  it('the comparison detects a one-ulp difference', () => {
    const a = runScene(pendulum, { steps: 10, settings: { capacity: 64 } })
    const b = runScene(pendulum, { steps: 10, settings: { capacity: 64 } })
    const e = a.world.resources.pendulum.bob
    const th = a.world.components.Pendulum.theta
    th[e] = th[e] + Math.abs(th[e]) * Number.EPSILON
    expect(Buffer.compare(stateBytes(a.world), stateBytes(b.world))).not.toBe(0)
  })
})
