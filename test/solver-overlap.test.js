// Bodies spawned on top of each other separate at the push-out speed, not at n times it (issue:
// 10 / 100 / 1000 coincident circles reached 11.6 / 99.6 / 558 m/s within a second and were
// thrown 460 m up). Target: no body faster than 2·maxPushout + g·t while they separate.
import { describe, expect, it } from 'vitest'
import { spawnCircle, step } from '../src/index.js'
import { rigidWorld } from './helpers/rigid.js'

describe('coincident bodies', () => {
  it.each([10, 100, 1000])('%i circles spawned at one point: |v| ≤ 2·maxPushout + g·t for 1 s', (n) => {
    const world = rigidWorld({ enableSleep: false })
    const ids = []
    for (let i = 0; i < n; i++) ids.push(spawnCircle(world, { x: 0, y: -30, radius: 0.2 }))
    const V = world.components.Velocity,
      P = world.components.Position
    const push = world.settings.maxPushout,
      g = world.gravity.y
    let excess = 0
    let highest = Infinity
    for (let s = 1; s <= 60; s++) {
      step(world)
      const t = s / 60
      for (const e of ids) {
        excess = Math.max(excess, Math.hypot(V.x[e], V.y[e]) - (2 * push + g * t))
        highest = Math.min(highest, P.y[e])
      }
    }
    expect(excess).toBeLessThanOrEqual(0)
    // nothing is thrown up: within a couple of metres of where they were spawned (push-out only)
    expect(highest).toBeGreaterThan(-32)
  })
})
