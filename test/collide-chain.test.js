import { describe, expect, it } from 'vitest'
import * as chain from '../src/collide/chain.js'
import * as M from '../src/collide/manifold.js'
import { makeBox, polygonNormals } from '../src/math/polygon.js'

// The chain-segment kernels case by case (src/collide/chain.js): a segment p1 → p2 on y = 0 from
// x = 0 to 1 (normal (0, −1): up on screen), its ghosts given per case; shape B above or below.

const K = /** @type {Record<string, any>} */ (M)
const kernels = /** @type {Record<string, any>} */ (chain)

/**
 * A pair block with the segment (A at the origin, angle 0) and its ghosts.
 * @param {number[]} g ghost vertices [g1x, g1y, g2x, g2y]
 * @param {number} [margin]
 */
function segment(g, margin = 0.02) {
  const kb = M.createPairBlock()
  kb[K.K_AC] = 1
  kb[K.K_BC] = 1
  kb[K.K_MARGIN] = margin
  kb[K.K_A1X] = 0
  kb[K.K_A2X] = 1
  for (let i = 0; i < 4; i++) kb[K.K_G1X + i] = g[i]
  return kb
}
const FLAT = [-1, 0, 2, 0] // collinear neighbours
const OPEN = [0, 1, 1, 1] // both ends open: ghosts 90° into the solid side (+y)
const HILL_TOP = [-1, 0, 2, 0.5] // vertex 2 convex: the next segment goes down to the right

/** @param {Float64Array} out @param {number} i */
const sep = (out, i) => out[M.M_POINTS + M.M_POINT_STRIDE * i + M.P_SEP]

/** A 0.5 m box at (x, y), angle a, against the segment; returns the manifold. */
function box(/** @type {Float64Array} */ kb, /** @type {number} */ x, /** @type {number} */ y, a = 0) {
  const v = Float64Array.from(makeBox(0.25, 0.25))
  const n = Float64Array.from(polygonNormals(Array.from(v)))
  kb[K.K_BX] = x
  kb[K.K_BY] = y
  kb[K.K_BC] = Math.cos(a)
  kb[K.K_BS] = Math.sin(a)
  const out = M.createManifold()
  const pc = kernels.collideChainPolygonBlock(kb, v, n, 0, 4, out)
  return { out, pc }
}

/** A disc of radius r at (x, y). */
function disc(/** @type {Float64Array} */ kb, /** @type {number} */ x, /** @type {number} */ y, r = 0.25) {
  kb[K.K_BX] = x
  kb[K.K_BY] = y
  kb[K.K_RB] = r
  const out = M.createManifold()
  return { out, pc: kernels.collideChainCircleBlock(kb, out) }
}

describe('chain segment against a circle', () => {
  it('above the middle: one point, the segment normal, the gap', () => {
    const { out, pc } = disc(segment(FLAT), 0.5, -0.26)
    expect(pc).toBe(1)
    expect([out[M.M_NX], out[M.M_NY]]).toEqual([0, -1])
    expect(sep(out, 0)).toBeCloseTo(0.01, 12)
  })
  it('behind (below the line): nothing, even overlapping', () => {
    expect(disc(segment(FLAT), 0.5, 0.1).pc).toBe(0)
  })
  it("beyond p2 with a collinear neighbour: the neighbour's; with an open end: the rounded end", () => {
    expect(disc(segment(FLAT), 1.1, -0.2).pc).toBe(0)
    const { out, pc } = disc(segment(OPEN), 1.1, -0.2)
    expect(pc).toBe(1)
    const d = Math.hypot(0.1, 0.2)
    expect(out[M.M_NX]).toBeCloseTo(0.1 / d, 12)
    expect(out[M.M_NY]).toBeCloseTo(-0.2 / d, 12)
    expect(sep(out, 0)).toBeCloseTo(d - 0.25, 12)
  })
  it("beyond K_FAR the neighbours' rules do not apply: the plain segment's end", () => {
    const kb = segment(FLAT, 2)
    expect(disc(kb, 1.5, -1).pc).toBe(1)
    expect(disc(kb, 1.5, 1).pc).toBe(0) // still one-sided
  })
})

describe('chain segment against a polygon', () => {
  it('a box resting across a flat inner vertex: the face normal, never a sideways one', () => {
    // the box spans x 0.75 … 1.25, 1 mm into the chain: this segment clips it to x ≤ 1
    const { out, pc } = box(segment(FLAT), 1, -0.249)
    expect(pc).toBe(2)
    expect(out[M.M_NX]).toBeCloseTo(0, 12)
    expect(out[M.M_NY]).toBeCloseTo(-1, 12)
    expect(sep(out, 0)).toBeCloseTo(-0.001, 12)
    expect(sep(out, 1)).toBeCloseTo(-0.001, 12)
    // its corner just past p2 (the next segment's): no catching edge, nothing from this one
    expect(box(segment(FLAT), 1.26, -0.249).pc).toBe(0)
  })
  it('a box tilted over a convex vertex (a hill top): its face is admitted', () => {
    const a = 0.2
    const { out, pc } = box(segment(HILL_TOP), 1 + 0.01, -0.25 / Math.cos(a) + 0.05, a)
    expect(pc).toBeGreaterThan(0)
    // the normal lies between the segment's (0, −1) and the next segment's
    expect(out[M.M_NX]).toBeGreaterThan(0)
    expect(out[M.M_NY]).toBeLessThan(0)
  })
  it('behind the segment and its neighbours: nothing; beyond the margin: nothing', () => {
    expect(box(segment(FLAT), 0.5, 0.2).pc).toBe(0)
    expect(box(segment(FLAT), 0.5, -0.3).pc).toBe(0)
  })
})

describe('chain segment against a capsule', () => {
  it("a capsule's cap over an open end meets the rounded end (vertex to vertex)", () => {
    const kb = segment(OPEN, 0.5)
    kb[K.K_FAR] = 1 // near: the neighbours' rules apply
    kb[K.K_BX] = 1.4
    kb[K.K_BY] = -0.1
    kb[K.K_RB] = 0.1
    kb[K.K_B1X] = -0.2
    kb[K.K_B2X] = 0.2
    const out = M.createManifold()
    const pc = kernels.collideChainCapsuleBlock(kb, out)
    expect(pc).toBe(1)
    // from p2 = (1, 0) to the core's end (1.2, −0.1)
    const d = Math.hypot(0.2, 0.1)
    expect(out[M.M_NX]).toBeCloseTo(0.2 / d, 9)
    expect(out[M.M_NY]).toBeCloseTo(-0.1 / d, 9)
    expect(sep(out, 0)).toBeCloseTo(d - 0.1, 9)
  })
  it('lying on the segment: two points along the face normal', () => {
    const kb = segment(FLAT)
    kb[K.K_BX] = 0.5
    kb[K.K_BY] = -0.1
    kb[K.K_RB] = 0.1
    kb[K.K_B1X] = -0.2
    kb[K.K_B2X] = 0.2
    const out = M.createManifold()
    expect(kernels.collideChainCapsuleBlock(kb, out)).toBe(2)
    expect(out[M.M_NY]).toBeCloseTo(-1, 12)
    expect(sep(out, 0)).toBeCloseTo(0, 12)
  })
})
