import { describe, expect, it } from 'vitest'
import {
  createManifold,
  M_COUNT,
  M_NX,
  M_NY,
  P_AAX,
  P_AAY,
  P_ABX,
  P_ABY,
  P_SEP,
} from '../src/collide/manifold.js'
import { collidePolygonCircle } from '../src/collide/polygon-circle.js'
import { makeBox, makeRegularPolygon, polygonNormals } from '../src/math/polygon.js'

const P0 = 3
// box 2 × 1 (half 1 × 0.5) at pool offset 2 (a dummy triangle first, to exercise `off`)
const tri = makeRegularPolygon(3, 1)
const box = makeBox(1, 0.5)
const verts = new Float64Array([...tri, ...box])
const norms = new Float64Array([...polygonNormals(tri), ...polygonNormals(box)])
const OFF = 3
const out = createManifold()

/**
 * @param {number} ax
 * @param {number} ay
 * @param {number} angle
 * @param {number} bx
 * @param {number} by
 * @param {number} r
 * @param {number} margin
 */
function hit(ax, ay, angle, bx, by, r, margin) {
  return collidePolygonCircle(
    ax,
    ay,
    Math.cos(angle),
    Math.sin(angle),
    verts,
    norms,
    OFF,
    4,
    bx,
    by,
    r,
    margin,
    out,
  )
}

describe('collidePolygonCircle', () => {
  it('face region, apart: nothing beyond the margin, a speculative point within it', () => {
    // circle below the bottom face (y = 0.5): centre distance 1, radius 0.5, gap 0.5
    expect(hit(0, 0, 0, 0, 1.5, 0.5, 0.4)).toBe(0)
    expect(hit(0, 0, 0, 0, 1.5, 0.5, 0.6)).toBe(1)
    expect(out[M_NX]).toBeCloseTo(0, 14)
    expect(out[M_NY]).toBeCloseTo(1, 14)
    expect(out[P0 + P_SEP]).toBeCloseTo(0.5, 14)
    // surfaces (0, 0.5) and (0, 1.0): midpoint (0, 0.75)
    expect(out[P0 + P_AAX]).toBeCloseTo(0, 14)
    expect(out[P0 + P_AAY]).toBeCloseTo(0.75, 14)
    expect(out[P0 + P_ABY]).toBeCloseTo(0.75 - 1.5, 14)
  })

  it('touching the face: separation 0, excluded at margin 0', () => {
    expect(hit(0, 0, 0, 0.2, -1, 0.5, 0)).toBe(0)
    expect(hit(0, 0, 0, 0.2, -1, 0.5, 0.01)).toBe(1)
    expect(out[M_NY]).toBeCloseTo(-1, 14) // top face, pointing up on screen
    expect(out[P0 + P_SEP]).toBeCloseTo(0, 14)
  })

  it('overlapping a face', () => {
    expect(hit(0, 0, 0, 0.3, 0.8, 0.5, 0)).toBe(1)
    expect(out[P0 + P_SEP]).toBeCloseTo(-0.2, 14)
    // surface (0.3, 0.5), circle's deepest point (0.3, 0.3): midpoint (0.3, 0.4)
    expect(out[P0 + P_AAX]).toBeCloseTo(0.3, 14)
    expect(out[P0 + P_AAY]).toBeCloseTo(0.4, 14)
  })

  it('vertex region: normal from the corner to the centre', () => {
    // corner (1, 0.5); centre (1.3, 0.9) is 0.5 away along (0.6, 0.8)
    expect(hit(0, 0, 0, 1.3, 0.9, 0.25, 0.3)).toBe(1)
    expect(out[M_NX]).toBeCloseTo(0.6, 14)
    expect(out[M_NY]).toBeCloseTo(0.8, 14)
    expect(out[P0 + P_SEP]).toBeCloseTo(0.25, 14)
    // surfaces (1, 0.5) and (1.15, 0.7): midpoint (1.075, 0.6)
    expect(out[P0 + P_AAX]).toBeCloseTo(1.075, 14)
    expect(out[P0 + P_AAY]).toBeCloseTo(0.6, 14)
    // the face test alone would say 0.4 − 0.25 = 0.15 < 0.2: the vertex distance must win
    expect(hit(0, 0, 0, 1.3, 0.9, 0.25, 0.2)).toBe(0)
  })

  it('centre inside (deep): the nearest face, depth = distance to it + radius', () => {
    // nearest face is x = 1 (0.2 away; the bottom face is 0.4 away)
    expect(hit(0, 0, 0, 0.8, 0.1, 0.1, 0)).toBe(1)
    expect(out[M_NX]).toBeCloseTo(1, 14)
    expect(out[M_NY]).toBeCloseTo(0, 14)
    expect(out[P0 + P_SEP]).toBeCloseTo(-0.3, 14)
    // surface (1, 0.1), circle's deepest point (0.7, 0.1): midpoint (0.85, 0.1)
    expect(out[P0 + P_AAX]).toBeCloseTo(0.85, 14)
  })

  it('centre at the polygon centre: deterministic face (the first of the tied top/bottom faces), finite', () => {
    expect(hit(0, 0, 0, 0, 0, 0.2, 0)).toBe(1)
    expect(out[M_NX]).toBeCloseTo(0, 14)
    expect(out[M_NY]).toBeCloseTo(-1, 14)
    expect(out[P0 + P_SEP]).toBeCloseTo(-0.7, 14)
  })

  it('rotated and translated polygon: the local answer rotated into the world', () => {
    const angle = Math.PI / 6
    const c = Math.cos(angle)
    const s = Math.sin(angle)
    const ax = 3
    const ay = -2
    // local circle centre (0, 1.5) → world a + R·(0, 1.5)
    const bx = ax - s * 1.5
    const by = ay + c * 1.5
    expect(hit(ax, ay, angle, bx, by, 0.5, 0.6)).toBe(1)
    expect(out[M_NX]).toBeCloseTo(-s, 14)
    expect(out[M_NY]).toBeCloseTo(c, 14)
    expect(out[P0 + P_SEP]).toBeCloseTo(0.5, 14)
    // local midpoint (0, 0.75) rotated
    expect(out[P0 + P_AAX]).toBeCloseTo(-s * 0.75, 14)
    expect(out[P0 + P_AAY]).toBeCloseTo(c * 0.75, 14)
    expect(out[P0 + P_ABX]).toBeCloseTo(ax - s * 0.75 - bx, 14)
  })

  it('writes pointCount 0 into out when apart', () => {
    out[M_COUNT] = 7
    hit(0, 0, 0, 10, 10, 0.5, 0.1)
    expect(out[M_COUNT]).toBe(0)
  })
})
