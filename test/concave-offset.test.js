import { describe, expect, it } from 'vitest'
import { createPhysicsWorld, decomposePolygon, shapesOf, spawnConcave } from '../src/index.js'

/**
 * Issue 29 item 6: the tolerances of the convex decomposition are relative to the outline's size,
 * not to its distance from the origin. A unit square with a 0.1 m × 0.1 m notch cut into its top
 * edge, given at offsets from 0 to 1e6 m, weighs, turns and splits the same everywhere.
 */

/** The notched square with its lower-left corner at (ox, oy). @param {number} ox @param {number} oy */
function notched(ox, oy) {
  const v = [0, 0, 1, 0, 1, 1, 0.55, 1, 0.55, 0.9, 0.45, 0.9, 0.45, 1, 0, 1]
  return v.map((c, i) => c + (i % 2 === 0 ? ox : oy))
}

// closed form: the unit square less the notch (0.1 × 0.1 centred on (0.5, 0.95)), density 1
const AREA = 1 - 0.01
const CY = (1 * 0.5 - 0.01 * 0.95) / AREA
const INERTIA = 1 / 6 + (0.5 - CY) ** 2 - (0.01 * (0.01 + 0.01)) / 12 - 0.01 * (0.95 - CY) ** 2

const OFFSETS = [
  [0, 0],
  [1e2, 0],
  [1e4, 0],
  [0, -1e4],
  [1e6, 0],
  [-1e6, 1e6],
]

describe('concave outlines far from the origin', () => {
  for (const [ox, oy] of OFFSETS) {
    it(`the notched square at (${ox}, ${oy}) has the area, centre, inertia and parts of the one at the origin`, () => {
      const world = createPhysicsWorld({ capacity: 64 })
      const e = spawnConcave(world, { vertices: notched(ox, oy) })
      const { Mass, Position } = world.components
      // the input's own rounding at 1e6 (an ulp of 1.2e-10 m) bounds what can be matched
      expect(Math.abs(Mass.mass[e] - AREA)).toBeLessThan(1e-8)
      expect(Math.abs(Mass.inertia[e] - INERTIA)).toBeLessThan(1e-8)
      expect(Math.abs(Position.x[e] - ox - 0.5)).toBeLessThan(1e-8)
      expect(Math.abs(Position.y[e] - oy - CY)).toBeLessThan(1e-8)
      // the notch makes the outline concave: it cannot be one convex part
      expect(shapesOf(world, e).length).toBe(decomposePolygon(notched(0, 0)).length)
      expect(shapesOf(world, e).length).toBeGreaterThan(1)
    })
  }

  it('a point that really lies on an edge is still dropped far from the origin, and the pieces cover the outline', () => {
    for (const [ox, oy] of OFFSETS) {
      // a 2 m × 1 m rectangle with a midpoint on its bottom edge: one convex part
      const v = [0, 0, 1, 0, 2, 0, 2, 1, 0, 1].map((c, i) => c + (i % 2 === 0 ? ox : oy))
      const pieces = decomposePolygon(v)
      expect(pieces.length).toBe(1)
      expect(pieces[0].length).toBe(8)
      // the notched outline's pieces add up to its area
      let sum = 0
      for (const p of decomposePolygon(notched(ox, oy))) {
        let twice = 0
        for (let i = 0; i < p.length; i += 2) {
          const j = (i + 2) % p.length
          twice += (p[i] - ox) * (p[j + 1] - oy) - (p[j] - ox) * (p[i + 1] - oy)
        }
        sum += twice / 2
      }
      expect(Math.abs(sum - AREA)).toBeLessThan(1e-8)
    }
  })
})
