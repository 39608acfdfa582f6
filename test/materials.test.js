import { describe, expect, it } from 'vitest'
import { MATERIALS, spawnBox, spawnCapsule, spawnCircle, step } from '../src/index.js'
import { rigidWorld } from './helpers/rigid.js'

describe('material presets', () => {
  it('every preset spawns with its fields; options beside it win', () => {
    const world = rigidWorld()
    const M = world.components.Material
    for (const [name, m] of Object.entries(MATERIALS)) {
      const e = spawnBox(world, { x: 0, y: 0, width: 1, height: 1, material: name })
      expect([M.friction[e], M.restitution[e], M.density[e]]).toEqual([m.friction, m.restitution, m.density])
      expect(M.restitutionThreshold[e]).toBe(m.restitutionThreshold ?? world.settings.restitutionThreshold)
      expect(world.components.Mass.mass[e]).toBeCloseTo(m.density, 12) // 1 m²
    }
    const e = spawnCircle(world, { x: 0, y: 0, radius: 1, material: 'wood', friction: 0.1 })
    expect([M.friction[e], M.restitution[e]]).toEqual([0.1, MATERIALS.wood.restitution])
    const f = spawnCircle(world, {
      x: 0,
      y: 0,
      radius: 1,
      material: { restitution: 0.4 },
      ...{ friction: 0.2 },
    })
    expect([M.friction[f], M.restitution[f]]).toEqual([0.2, 0.4])
    const g = spawnCapsule(world, { x1: 0, y1: 0, x2: 1, y2: 0, radius: 0.2, ...MATERIALS.ice })
    expect(M.friction[g]).toBe(MATERIALS.ice.friction)
  })

  it('bad material input names the function, the field and the value', () => {
    const world = rigidWorld()
    expect(() => spawnBox(world, { x: 0, y: 0, width: 1, height: 1, material: 'jelly' })).toThrow(
      "spawnBox: material: unknown 'jelly'; presets are normalGround, bouncyGround",
    )
    expect(() => spawnCircle(world, { radius: 1, material: /** @type {any} */ ({ bounce: 1 }) })).toThrow(
      "spawnCircle: material: unknown field 'bounce'",
    )
    expect(() => spawnCircle(world, { radius: 1, material: /** @type {any} */ (3) })).toThrow(
      'spawnCircle: material must be a preset name or an object',
    )
    expect(() => spawnCircle(world, { radius: 1, restitutionThreshold: -1 })).toThrow(
      'spawnCircle: restitutionThreshold must be >= 0, got -1',
    )
    expect(() => spawnCircle(world, { radius: 1, material: { restitution: 2 } })).toThrow(
      'spawnCircle: restitution must be in 0..1, got 2',
    )
  })
})

/**
 * A ball (restitution 0 unless given; the world's threshold of 1 m/s) dropped from 2.5 cm: it
 * lands below √(2 g h) = 0.70 m/s, below the threshold. Returns its fastest fall and its fastest
 * rise over the second after (a bounce is a rise).
 * @param {string} ground material of the ground
 * @param {Record<string, any>} [ball] ball options
 */
function slowDrop(ground, ball = {}) {
  const world = rigidWorld()
  spawnBox(world, { x: 0, y: 0.5, width: 10, height: 1, type: 'static', material: ground })
  const e = spawnCircle(world, { x: 0, y: -0.2 - 0.025, radius: 0.2, ...ball })
  let down = 0,
    up = 0
  for (let i = 0; i < 60; i++) {
    step(world)
    const vy = world.components.Velocity.y[e] // +y is down
    if (up === 0) down = Math.max(down, vy)
    up = Math.max(up, -vy)
  }
  return { down, up }
}

describe('restitution threshold per material (mixed as min)', () => {
  it('a bouncy ground bounces a slow ball (at most e · v); a normal ground stops it', () => {
    const bouncy = slowDrop('bouncyGround')
    expect(bouncy.down).toBeGreaterThan(0.3)
    expect(bouncy.down).toBeLessThan(1) // below the world's threshold
    // the rebound is e times the approach at the impact step, a little below the fastest fall
    // (the speculative contact slows the ball the step before)
    const e = MATERIALS.bouncyGround.restitution
    expect(bouncy.up).toBeLessThanOrEqual(e * bouncy.down + 1e-9)
    expect(bouncy.up).toBeGreaterThan(0.8 * e * bouncy.down)
    const normal = slowDrop('normalGround')
    expect(normal.up).toBeLessThan(0.01)
  })

  it("the world's threshold still holds between bodies that set none", () => {
    // a bouncy ball's restitution without its threshold: the slow impact does not bounce
    const r = slowDrop('normalGround', { restitution: 0.9 })
    expect(r.up).toBeLessThan(0.01)
    // the same ball with threshold 0 bounces on the normal ground (min of 0 and 1 m/s)
    const s = slowDrop('normalGround', { restitution: 0.9, restitutionThreshold: 0 })
    expect(s.up).toBeGreaterThan(0.8 * 0.9 * s.down)
  })
})
