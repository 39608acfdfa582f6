// Fast flat impacts with restitution 0 (issue: boxes falling flat at 1,000–100,000 m/s left
// upward at up to 3,719 m/s with spin). Target: upward speed < 1 m/s and spin < 1 rad/s after
// the impact, at rest near the landing point, for boxes and capsules, with and without bullet.
import { describe, expect, it } from 'vitest'
import { spawnBox, spawnCapsule, step } from '../src/index.js'
import { rigidWorld } from './helpers/rigid.js'

describe('fast flat bodies stop on the ground (restitution 0)', () => {
  const cases = []
  for (const shape of ['box', 'capsule'])
    for (const bullet of [false, true]) for (const v of [1e3, 1e4, 1e5]) cases.push({ shape, bullet, v })
  it.each(cases)(
    '$shape at $v m/s (bullet $bullet): no rebound, no spin, rests where it landed',
    ({ shape, bullet, v }) => {
      const world = rigidWorld({ enableSleep: false })
      spawnBox(world, { x: 0, y: 1, width: 40, height: 2, type: 'static' }) // top face at y = 0
      const e =
        shape === 'box'
          ? spawnBox(world, { x: 0, y: -5, vy: v, bullet, width: 1, height: 0.5 })
          : spawnCapsule(world, { x1: -0.5, y1: -5, x2: 0.5, y2: -5, radius: 0.2, vy: v, bullet })
      const restY = shape === 'box' ? -0.25 : -0.2
      const V = world.components.Velocity,
        W = world.components.AngularVelocity,
        P = world.components.Position
      let up = 0
      let spin = 0
      for (let s = 0; s < 120; s++) {
        step(world)
        up = Math.max(up, -V.y[e])
        spin = Math.max(spin, Math.abs(W.value[e]))
      }
      expect(up).toBeLessThan(1)
      expect(spin).toBeLessThan(1)
      expect(Math.abs(P.x[e])).toBeLessThan(0.05)
      expect(Math.abs(P.y[e] - restY)).toBeLessThan(0.02)
    },
  )
})
