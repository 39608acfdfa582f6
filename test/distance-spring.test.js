// The distance joint's spring against its closed forms: a mass m hung on a spring of frequency f
// (k = m·(2πf)², the joint's effective mass being m for a body on a joint to the world) sags
// m·g/k = g/(2πf)²; at ζ = 0 it rings with period 1/f. Applied in both solver passes the spring
// sagged short by 1.8 % at 1 Hz, 5.2 % at 3 Hz and 12.6 % at 8 Hz (docs/physics.md, "Soft
// constraints"), and kept 44 % of its amplitude over five periods at 1 Hz.
import { describe, expect, it } from 'vitest'
import { attachPipeline, createPhysicsWorld, spawnCircle, spawnDistanceJoint, step } from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'

/** @param {number} g */
function world(g) {
  const w = createPhysicsWorld({ gravity: { x: 0, y: g }, enableSleep: false })
  attachPipeline(w, rigidBodySystems)
  return w
}

describe('distance joint spring', () => {
  for (const f of [1, 3, 8])
    it(`a hung 2 kg ball sags m·g/k within 0.5 % at ${f} Hz`, () => {
      const w = world(9.81)
      const ball = spawnCircle(w, { x: 0, y: 1, radius: 0.1, mass: 2 })
      spawnDistanceJoint(w, {
        a: 0,
        b: ball,
        anchorA: { x: 0, y: 0 },
        length: 1,
        hertz: f,
        dampingRatio: 0.7,
      })
      for (let i = 0; i < 1200; i++) step(w)
      const sag = w.components.Position.y[ball] - 1
      const want = 9.81 / (2 * Math.PI * f) ** 2
      expect(Math.abs(sag / want - 1)).toBeLessThan(0.005)
    })

  it('at ζ = 0 it rings at 1/f (within 1 %) and keeps more than half its amplitude over five periods at 1 Hz', () => {
    const w = world(0)
    const ball = spawnCircle(w, { x: 1.5, y: 0, radius: 0.1, mass: 1 })
    spawnDistanceJoint(w, { a: 0, b: ball, anchorA: { x: 0, y: 0 }, length: 1, hertz: 1, dampingRatio: 0 })
    const P = w.components.Position
    /** @type {number[]} */
    const crossings = []
    let px = P.x[ball],
      late = 0
    for (let i = 0; i < 360; i++) {
      step(w)
      const x = P.x[ball]
      // the rest length crossed: when, interpolated within the step
      if ((px - 1) * (x - 1) < 0) crossings.push(w.time - (x - 1) / ((x - px) * 60))
      if (i >= 300) late = Math.max(late, Math.abs(x - 1))
      px = x
    }
    const period = (2 * (crossings[crossings.length - 1] - crossings[0])) / (crossings.length - 1)
    expect(Math.abs(period - 1)).toBeLessThan(0.01)
    expect(late / 0.5).toBeGreaterThan(0.5)
    expect(late / 0.5).toBeLessThanOrEqual(1) // and never more: no energy gain
  })
})
