// Sleep of slowly turning bodies: a body counts as slow when it turns slower than
// sleepAngularSpeed, or when its farthest point moves slower than sleepLinearSpeed by its turning
// (|ω| × bounding radius, Box2D v3's rule). Rolling has no resistance, so a small ball rolling at
// 1 cm/s (0.05 rad/s for r = 0.2 m, above 2°/s) kept rolling and never slept, and it kept the
// pile it touched awake with it.
import { describe, expect, it } from 'vitest'
import { spawnBox, spawnCircle, step } from '../src/index.js'
import { rigidWorld } from './helpers/rigid.js'

describe('sleep and slow turning', () => {
  it('a small ball rolling at 1 cm/s falls asleep (its rim moves slower than sleepLinearSpeed)', () => {
    const world = rigidWorld()
    spawnBox(world, { x: 0, y: 1, width: 40, height: 2, type: 'static', friction: 0.6 })
    const b = spawnCircle(world, { x: 0, y: -0.2, radius: 0.2, friction: 0.6 })
    for (let s = 0; s < 30; s++) step(world)
    world.components.Velocity.x[b] = 0.01
    world.components.AngularVelocity.value[b] = 0.05 // rolling: v = ω·r
    let asleepAt = -1
    for (let s = 1; s <= 120 && asleepAt < 0; s++) {
      step(world)
      if (world.q.sleeping.has(b)) asleepAt = s
    }
    // sleepTime 0.5 s = 30 steps
    expect(asleepAt).toBeGreaterThan(0)
    expect(asleepAt).toBeLessThanOrEqual(40)
  })

  it('a 10 m plank turning at 0.01 rad/s (tips at 5 cm/s) is slow only by the angular limit, a faster one stays awake', () => {
    const run = (/** @type {number} */ w) => {
      const world = rigidWorld({ gravity: { x: 0, y: 0 } })
      const p = spawnBox(world, { x: 0, y: 0, width: 10, height: 0.2 })
      world.components.AngularVelocity.value[p] = w
      for (let s = 0; s < 90; s++) step(world)
      return world.q.sleeping.has(p)
    }
    expect(run(0.01)).toBe(true) // below 2°/s
    expect(run(0.05)).toBe(false) // above 2°/s, and its tips move 25 cm/s
  })

  it('a big wheel turning at 0.05 rad/s (rim 25 cm/s) stays awake', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 } })
    const b = spawnCircle(world, { x: 0, y: 0, radius: 5 })
    world.components.AngularVelocity.value[b] = 0.05
    for (let s = 0; s < 120; s++) step(world)
    expect(world.q.sleeping.has(b)).toBe(false)
  })
})
