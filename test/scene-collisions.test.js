import { describe, expect, it } from 'vitest'
import { runScene } from '../src/headless.js'
import collisions from '../scenes/collisions/index.js'
import { sceneResources } from '../scenes/resources.js'

// Independent references (docs/physics.md "Collisions"): 1D impact with restitution e.
/**
 * @param {number} m1
 * @param {number} v1
 * @param {number} m2
 * @param {number} v2
 * @param {number} e
 */
function after(m1, v1, m2, v2, e) {
  const P = m1 * v1 + m2 * v2
  return [(P + m2 * e * (v2 - v1)) / (m1 + m2), (P + m1 * e * (v1 - v2)) / (m1 + m2)]
}

const CASES = [
  { m1: 1, m2: 3, v1: 3, v2: -0.5, restitution: 0.5 },
  { m1: 2.5, m2: 0.7, v1: 1.2, v2: -4, restitution: 0.3 },
  { m1: 4, m2: 1, v1: 2, v2: 0.5, restitution: 0.8 },
]

describe('collisions scene: the three tracks against the closed forms', () => {
  for (const c of CASES) {
    it(`m1 = ${c.m1}, m2 = ${c.m2}, v1 = ${c.v1}, v2 = ${c.v2}, e = ${c.restitution}`, () => {
      const { world, metrics } = runScene(collisions, { seconds: 4, params: c })
      const log = sceneResources(world).impacts
      const kinds = [
        ['elastic', 1],
        ['inelastic', c.restitution],
        ['sticky', 0],
      ]
      kinds.forEach(([kind, e], t) => {
        expect(log.done[t], `${kind}: the pucks met`).toBe(1)
        const [u1, u2] = after(c.m1, c.v1, c.m2, c.v2, /** @type {number} */ (e))
        expect(Math.abs(log.vax[t] - u1), `${kind} v1'`).toBeLessThan(1e-9)
        expect(Math.abs(log.vbx[t] - u2), `${kind} v2'`).toBeLessThan(1e-9)
        // frictionless, no gravity on the track: nothing leaves the line
        expect(Math.abs(log.vay[t]) + Math.abs(log.vby[t])).toBeLessThan(1e-12)
        // the HUD's before/after figures agree with the same closed forms
        const P = c.m1 * c.v1 + c.m2 * c.v2
        const lost =
          0.5 * ((c.m1 * c.m2) / (c.m1 + c.m2)) * (1 - /** @type {number} */ (e) ** 2) * (c.v1 - c.v2) ** 2
        expect(Math.abs(/** @type {number} */ (metrics[`${kind}MomentumAfter`]) - P)).toBeLessThan(1e-9)
        const keBefore = /** @type {number} */ (metrics[`${kind}KineticBefore`])
        const keAfter = /** @type {number} */ (metrics[`${kind}KineticAfter`])
        expect(Math.abs(keBefore - keAfter - lost)).toBeLessThan(1e-9)
      })
    })
  }

  it('the sticky pair stays together afterwards (welded), with the common velocity', () => {
    const c = CASES[0]
    const { world } = runScene(collisions, { seconds: 1.5, params: c })
    const [a, b] = sceneResources(world).collisions.pairs[2]
    const V = world.components.Velocity
    const common = (c.m1 * c.v1 + c.m2 * c.v2) / (c.m1 + c.m2)
    expect(sceneResources(world).impacts.done[2]).toBe(1)
    expect(Math.abs(V.x[a] - common)).toBeLessThan(1e-6)
    expect(Math.abs(V.x[b] - common)).toBeLessThan(1e-6)
  })
})

describe('ballistic pendulum', () => {
  for (const p of [
    { bulletMass: 0.1, blockMass: 1.9, bulletSpeed: 40 },
    { bulletMass: 0.05, blockMass: 2, bulletSpeed: 70 },
  ]) {
    it(`m = ${p.bulletMass}, M = ${p.blockMass}, v = ${p.bulletSpeed}: swings to h = (m·v/(m+M))²/(2g) within 1%`, () => {
      const { metrics } = runScene(collisions, { seconds: 3, params: p })
      const V = (p.bulletMass * p.bulletSpeed) / (p.bulletMass + p.blockMass)
      const h = (V * V) / (2 * 9.81)
      const rise = /** @type {number} */ (metrics.ballisticRise)
      expect(Math.abs(rise - h) / h).toBeLessThan(0.01)
    })
  }
})
