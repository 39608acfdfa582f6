import { describe, expect, it } from 'vitest'
import { spawnBox, spawnCircle, stepN } from '../src/index.js'
import { rigidWorld } from './helpers/rigid.js'

const ZERO_G = { x: 0, y: 0 }

/**
 * Two circles on the x axis approaching head-on; returns their final x velocities.
 * @param {number} m1
 * @param {number} m2
 * @param {number} v1
 * @param {number} v2
 * @param {number} e
 */
function headOn(m1, m2, v1, v2, e) {
  const world = rigidWorld({ gravity: ZERO_G, restitutionThreshold: 0, enableSleep: false })
  const a = spawnCircle(world, { x: -1, y: 0, radius: 0.25, mass: m1, vx: v1, restitution: e, friction: 0 })
  const b = spawnCircle(world, { x: 1, y: 0, radius: 0.25, mass: m2, vx: v2, restitution: e, friction: 0 })
  stepN(world, 120)
  const V = world.components.Velocity
  return { v1: V.x[a], v2: V.x[b], vy: Math.abs(V.y[a]) + Math.abs(V.y[b]), world, a, b }
}

describe('collision response against closed forms', () => {
  for (const ratio of [1, 3, 100]) {
    it(`elastic head-on, mass ratio ${ratio}: v1' = (v1(m1−m2) + 2m2v2)/(m1+m2) to 1e-9`, () => {
      const m1 = ratio,
        m2 = 1,
        v1 = 2,
        v2 = -1
      const { v1: a, v2: b, vy } = headOn(m1, m2, v1, v2, 1)
      expect(Math.abs(a - (v1 * (m1 - m2) + 2 * m2 * v2) / (m1 + m2))).toBeLessThan(1e-9)
      expect(Math.abs(b - (v2 * (m2 - m1) + 2 * m1 * v1) / (m1 + m2))).toBeLessThan(1e-9)
      expect(vy).toBe(0)
    })
  }

  it('perfectly inelastic (e = 0): both leave with (m1v1 + m2v2)/(m1 + m2) to 1e-9', () => {
    for (const [m1, m2] of [
      [1, 1],
      [2, 5],
    ]) {
      const { v1, v2 } = headOn(m1, m2, 3, -0.5, 0)
      const common = (m1 * 3 + m2 * -0.5) / (m1 + m2)
      expect(Math.abs(v1 - common)).toBeLessThan(1e-9)
      expect(Math.abs(v2 - common)).toBeLessThan(1e-9)
    }
  })

  it('partially elastic: e = 0.5 follows the general 1D formula', () => {
    const m1 = 2,
      m2 = 1,
      v1 = 2,
      v2 = 0,
      e = 0.5
    const { v1: a, v2: b } = headOn(m1, m2, v1, v2, e)
    expect(Math.abs(a - (m1 * v1 + m2 * v2 + m2 * e * (v2 - v1)) / (m1 + m2))).toBeLessThan(1e-9)
    expect(Math.abs(b - (m1 * v1 + m2 * v2 + m1 * e * (v1 - v2)) / (m1 + m2))).toBeLessThan(1e-9)
  })

  it('oblique elastic circles conserve momentum (1e-12 relative) and kinetic energy (1e-9)', () => {
    const world = rigidWorld({ gravity: ZERO_G, restitutionThreshold: 0, enableSleep: false })
    const a = spawnCircle(world, {
      x: -1,
      y: 0.2,
      radius: 0.3,
      mass: 2,
      vx: 3,
      vy: 0.5,
      restitution: 1,
      friction: 0,
    })
    const b = spawnCircle(world, {
      x: 1,
      y: -0.1,
      radius: 0.4,
      mass: 1.5,
      vx: -2,
      vy: 0.2,
      restitution: 1,
      friction: 0,
    })
    const V = world.components.Velocity,
      M = world.components.Mass
    const p = () => [M.mass[a] * V.x[a] + M.mass[b] * V.x[b], M.mass[a] * V.y[a] + M.mass[b] * V.y[b]]
    const ke = () =>
      0.5 * M.mass[a] * (V.x[a] ** 2 + V.y[a] ** 2) + 0.5 * M.mass[b] * (V.x[b] ** 2 + V.y[b] ** 2)
    const [px0, py0] = p()
    const k0 = ke()
    stepN(world, 120)
    const [px1, py1] = p()
    // they did collide: b's x velocity changed sign
    expect(V.x[b]).toBeGreaterThan(0)
    const pmag = Math.hypot(px0, py0)
    expect(Math.hypot(px1 - px0, py1 - py0) / pmag).toBeLessThan(1e-12)
    expect(Math.abs(ke() - k0) / k0).toBeLessThan(1e-9)
    // frictionless: spins stay zero
    expect(Math.abs(world.components.AngularVelocity.value[a])).toBeLessThan(1e-12)
  })

  for (const e of [0.5, 0.8]) {
    it(`ball dropped from 5 m rebounds to e²·h within 5% (e = ${e})`, () => {
      const world = rigidWorld({ restitutionThreshold: 0.5, enableSleep: false })
      spawnBox(world, { x: 0, y: 1, width: 20, height: 2, type: 'static', restitution: 0 })
      const r = 0.25
      const ball = spawnCircle(world, { x: 0, y: -5 - r, radius: r, restitution: e, friction: 0 })
      const P = world.components.Position,
        V = world.components.Velocity
      let bounced = false
      let apex = Infinity
      for (let i = 0; i < 240; i++) {
        stepN(world, 1)
        if (V.y[ball] < 0) bounced = true
        if (bounced) apex = Math.min(apex, P.y[ball])
        if (bounced && V.y[ball] > 0) break // past the first apex
      }
      const height = -(apex + r)
      expect(bounced).toBe(true)
      expect(Math.abs(height - e * e * 5) / (e * e * 5)).toBeLessThan(0.05)
    })
  }

  it('sticky bodies weld on first touch, move together, and conserve momentum', () => {
    const world = rigidWorld({ gravity: ZERO_G, enableSleep: false })
    const a = spawnCircle(world, { x: -1, y: 0, radius: 0.2, mass: 1, vx: 4, sticky: true, friction: 0 })
    const b = spawnBox(world, { x: 1, y: 0, width: 0.5, height: 0.5, mass: 3, friction: 0 })
    stepN(world, 180)
    const V = world.components.Velocity,
      P = world.components.Position
    expect(world.q.joints.dense.length).toBe(1)
    expect(Math.abs(V.x[a] - V.x[b])).toBeLessThan(1e-6)
    expect(Math.abs(1 * V.x[a] + 3 * V.x[b] - 4)).toBeLessThan(1e-9)
    const gap = P.x[b] - P.x[a]
    stepN(world, 120)
    expect(Math.abs(P.x[b] - P.x[a] - gap)).toBeLessThan(1e-4) // still together
  })
})
