import { describe, expect, it } from 'vitest'
import { runInChildAsync } from '../bench/lib/harness.js'
import { runScene } from '../src/headless.js'
import pendulum from '../scenes/pendulum.js'
import { sceneResources } from '../scenes/resources.js'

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
    const e = sceneResources(a.world).pendulum.bob
    const th = a.world.components.Pendulum.theta
    th[e] = th[e] + Math.abs(th[e]) * Number.EPSILON
    expect(Buffer.compare(stateBytes(a.world), stateBytes(b.world))).not.toBe(0)
  })

  // Contacts, islands, warm starting and sleeping, in two fresh node processes (bench/lib/child.js
  // 'hash' job: sha256 of every Float64 component store after the steps): nothing may depend on
  // what else a process ran before, on hash-map iteration order or on addresses.
  /** @type {{ scene: string, steps: number, params?: Record<string, number>, settings?: Record<string, unknown>, note: string }[]} */
  const cases = [
    // sleeping off: every contact of the settled pyramid is solved (and warm-started) every step
    { scene: 'pyramid', steps: 240, settings: { enableSleep: false }, note: 'sleeping off' },
    // the shipped settings: circles landing, islands falling asleep
    { scene: 'rain', steps: 240, params: { count: 500 }, note: '500 circles, sleeping on' },
  ]
  for (const { scene, steps, params, settings, note } of cases) {
    it(`${scene} (${note}): two child processes reach bit-identical state after ${steps} steps`, async () => {
      const job = { task: 'hash', scene, steps, params, settings }
      const [a, b, fewer] = await Promise.all([
        runInChildAsync(job),
        runInChildAsync(job),
        runInChildAsync({ ...job, steps: steps - 1 }),
      ])
      expect(a.pid).not.toBe(b.pid)
      expect(a.bytes).toBeGreaterThan(0)
      expect(a.hash).toBe(b.hash)
      // the hash sees the state: one step fewer (the bodies are still moving) changes it
      expect(fewer.hash).not.toBe(a.hash)
    })
  }
})
