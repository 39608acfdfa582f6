import { describe, expect, it } from 'vitest'
import {
  createManifold,
  ID_EDGE,
  M_COUNT,
  M_NX,
  M_NY,
  P_AAX,
  P_AAY,
  P_ABX,
  P_ABY,
  P_ID,
  P_SEP,
  REFERENCE_FACE_TOLERANCE,
} from '../src/collide/manifold.js'
import { collidePolygons } from '../src/collide/polygons.js'
import { makeBox, makeRegularPolygon, polygonNormals } from '../src/math/polygon.js'
import { createRng } from '../src/math/random.js'

/**
 * Shared pool of several polygons, as the engine stores them.
 * @param {...number[]} polys
 */
function pool(...polys) {
  const n = polys.reduce((sum, p) => sum + p.length / 2, 0)
  const verts = new Float64Array(2 * n)
  const norms = new Float64Array(2 * n)
  const offs = []
  let off = 0
  for (const p of polys) {
    verts.set(p, 2 * off)
    norms.set(polygonNormals(p), 2 * off)
    offs.push(off)
    off += p.length / 2
  }
  return { verts, norms, offs }
}

/**
 * Contact points of a manifold as world positions plus separation and id.
 * @param {Float64Array} out
 * @param {number} ax
 * @param {number} ay
 * @param {number} bx
 * @param {number} by
 */
function points(out, ax, ay, bx, by) {
  const list = []
  for (let i = 0; i < out[M_COUNT]; i++) {
    const o = 3 + 6 * i
    // both anchors must describe the same world point
    expect(ax + out[o + P_AAX]).toBeCloseTo(bx + out[o + P_ABX], 12)
    expect(ay + out[o + P_AAY]).toBeCloseTo(by + out[o + P_ABY], 12)
    list.push({ x: ax + out[o + P_AAX], y: ay + out[o + P_AAY], sep: out[o + P_SEP], id: out[o + P_ID] })
  }
  return list.sort((p, q) => p.x - q.x || p.y - q.y)
}

const small = makeBox(0.5, 0.5) // 1 × 1
const ground = makeBox(5, 0.5) // 10 × 1
const hexagon = makeRegularPolygon(6, 1) // flat top edge at y = −√3/2
const P = pool(small, ground, hexagon)
const [SMALL, GROUND, HEX] = P.offs
const out = createManifold()

/**
 * A at (ax, ay, angle a), B at (bx, by, angle b).
 * @param {number} offA
 * @param {number} countA
 * @param {number} ax
 * @param {number} ay
 * @param {number} a
 * @param {number} offB
 * @param {number} countB
 * @param {number} bx
 * @param {number} by
 * @param {number} b
 * @param {number} margin
 */
function collide(offA, countA, ax, ay, a, offB, countB, bx, by, b, margin) {
  return collidePolygons(
    ax,
    ay,
    Math.cos(a),
    Math.sin(a),
    offA,
    countA,
    bx,
    by,
    Math.cos(b),
    Math.sin(b),
    offB,
    countB,
    P.verts,
    P.norms,
    margin,
    out,
  )
}

describe('collidePolygons: box resting on a box', () => {
  // ground centre at y = 0.99, so its top face is y = 0.49; the small box's bottom is y = 0.5
  it('gives 2 points with depth 0.01, normal A → B, midpoints between the faces', () => {
    expect(collide(SMALL, 4, 0, 0, 0, GROUND, 4, 0, 0.99, 0, 0)).toBe(2)
    expect(out[M_NX]).toBeCloseTo(0, 14)
    expect(out[M_NY]).toBeCloseTo(1, 14)
    const pts = points(out, 0, 0, 0, 0.99)
    expect(pts[0].x).toBeCloseTo(-0.5, 14)
    expect(pts[1].x).toBeCloseTo(0.5, 14)
    for (const p of pts) {
      expect(p.sep).toBeCloseTo(-0.01, 14)
      expect(p.y).toBeCloseTo(0.495, 14)
    }
    expect(pts[0].id).not.toBe(pts[1].id)
  })

  it('swapped order: flipped normal, same depth, same world points', () => {
    collide(SMALL, 4, 0, 0, 0, GROUND, 4, 0, 0.99, 0, 0)
    const before = points(out, 0, 0, 0, 0.99)
    expect(collide(GROUND, 4, 0, 0.99, 0, SMALL, 4, 0, 0, 0, 0)).toBe(2)
    expect(out[M_NX]).toBeCloseTo(0, 14)
    expect(out[M_NY]).toBeCloseTo(-1, 14)
    const after = points(out, 0, 0.99, 0, 0)
    for (let i = 0; i < 2; i++) {
      expect(after[i].x).toBeCloseTo(before[i].x, 14)
      expect(after[i].y).toBeCloseTo(before[i].y, 14)
      expect(after[i].sep).toBeCloseTo(before[i].sep, 14)
    }
  })

  it('apart by 0.1: nothing at margin 0.05, 2 speculative points at margin 0.2', () => {
    expect(collide(SMALL, 4, 0, 0, 0, GROUND, 4, 0, 1.1, 0, 0.05)).toBe(0)
    expect(collide(SMALL, 4, 0, 0, 0, GROUND, 4, 0, 1.1, 0, 0.2)).toBe(2)
    for (const p of points(out, 0, 0, 0, 1.1)) expect(p.sep).toBeCloseTo(0.1, 14)
  })

  it('touching: nothing at margin 0, separation 0 within a margin', () => {
    expect(collide(SMALL, 4, 0, 0, 0, GROUND, 4, 0, 1, 0, 0)).toBe(0)
    expect(collide(SMALL, 4, 0, 0, 0, GROUND, 4, 0, 1, 0, 0.01)).toBe(2)
    for (const p of points(out, 0, 0, 0, 1)) expect(p.sep).toBeCloseTo(0, 14)
  })

  it('feature ids are stable when the box slides and sinks slightly', () => {
    collide(SMALL, 4, 0, 0, 0, GROUND, 4, 0, 0.99, 0, 0.01)
    const ids = points(out, 0, 0, 0, 0.99).map((p) => p.id)
    const rng = createRng(7)
    for (let k = 0; k < 20; k++) {
      const dx = rng.range(-0.05, 0.05)
      const dy = rng.range(-0.004, 0.004)
      const da = rng.range(-0.002, 0.002)
      expect(collide(SMALL, 4, dx, dy, da, GROUND, 4, 0, 0.99, 0, 0.01)).toBe(2)
      expect(points(out, dx, dy, 0, 0.99).map((p) => p.id)).toEqual(ids)
    }
  })

  it('box hanging over the ground edge: clipped at the ground corner', () => {
    // small box centred on the ground's right end x = 5: contact spans x ∈ [4.5, 5]
    expect(collide(SMALL, 4, 5, 0, 0, GROUND, 4, 0, 0.99, 0, 0)).toBe(2)
    const pts = points(out, 5, 0, 0, 0.99)
    expect(pts[0].x).toBeCloseTo(4.5, 14)
    expect(pts[1].x).toBeCloseTo(5, 14)
    for (const p of pts) expect(p.sep).toBeCloseTo(-0.01, 14)
  })

  it('the whole scene rotated by 30° about an arbitrary point: rotated normal and points, same depths', () => {
    const q = Math.PI / 6
    const c = Math.cos(q)
    const s = Math.sin(q)
    const ox = 2
    const oy = -1
    /** @type {(x: number, y: number) => number[]} */
    const rot = (x, y) => [ox + c * (x - ox) - s * (y - oy), oy + s * (x - ox) + c * (y - oy)]
    const [ax, ay] = rot(0, 0)
    const [bx, by] = rot(0, 0.99)
    expect(collide(SMALL, 4, ax, ay, q, GROUND, 4, bx, by, q, 0)).toBe(2)
    expect(out[M_NX]).toBeCloseTo(-s, 14)
    expect(out[M_NY]).toBeCloseTo(c, 14)
    const got = points(out, ax, ay, bx, by)
    const want = [rot(-0.5, 0.495), rot(0.5, 0.495)].sort((p, r) => p[0] - r[0])
    for (let i = 0; i < 2; i++) {
      expect(got[i].x).toBeCloseTo(want[i][0], 12)
      expect(got[i].y).toBeCloseTo(want[i][1], 12)
      expect(got[i].sep).toBeCloseTo(-0.01, 12)
    }
  })
})

describe('collidePolygons: other configurations', () => {
  it('box corner (rotated 45°) into a face: B owns the reference face, one point, normal still A → B', () => {
    // diamond: lowest corner at y = 0.5·√2 below its centre; ground top at y = 0.49
    const ay = 0.49 - Math.SQRT1_2 + 0.02
    expect(collide(SMALL, 4, 0.3, ay, Math.PI / 4, GROUND, 4, 0, 0.99, 0, 0.01)).toBe(1)
    expect(out[M_NX]).toBeCloseTo(0, 14)
    expect(out[M_NY]).toBeCloseTo(1, 14)
    const [p] = points(out, 0.3, ay, 0, 0.99)
    expect(p.sep).toBeCloseTo(-0.02, 12)
    expect(p.x).toBeCloseTo(0.3, 12)
    expect(p.y).toBeCloseTo(0.49 + 0.01, 12) // halfway between the corner (0.51) and the face (0.49)
    // features: the diamond's lowest vertex (A, vertex) against the ground's top edge (B, edge 0)
    expect(p.id & ID_EDGE).toBe(ID_EDGE)
    expect((p.id >> 8) & ID_EDGE).toBe(0)
    // the other order finds the same contact with A's face as reference; the id halves swap
    expect(collide(GROUND, 4, 0, 0.99, 0, SMALL, 4, 0.3, ay, Math.PI / 4, 0.01)).toBe(1)
    expect(out[M_NY]).toBeCloseTo(-1, 14)
    expect(out[3 + P_SEP]).toBeCloseTo(-0.02, 12)
    expect(out[3 + P_ID]).toBe(((p.id & 0xff) << 8) | (p.id >> 8))
  })

  it('box resting on a hexagon’s flat top: 2 points (general, non-box SAT path)', () => {
    const top = -Math.sqrt(3) / 2
    const ay = top - 0.5 + 0.02
    expect(collide(SMALL, 4, 0, ay, 0, HEX, 6, 0, 0, 0, 0)).toBe(2)
    expect(out[M_NX]).toBeCloseTo(0, 14)
    expect(out[M_NY]).toBeCloseTo(1, 14)
    const pts = points(out, 0, ay, 0, 0)
    expect(pts[0].x).toBeCloseTo(-0.5, 12)
    expect(pts[1].x).toBeCloseTo(0.5, 12)
    for (const p of pts) {
      expect(p.sep).toBeCloseTo(-0.02, 12)
      expect(p.y).toBeCloseTo(top + 0.01, 12) // halfway between the hexagon top and the box bottom
    }
  })

  it('corner to corner, apart: a single vertex–vertex point with the true (diagonal) distance', () => {
    // corners (0.5, 0.5) and (0.6, 0.6): distance 0.1·√2 ≈ 0.1414, face projection says only 0.1
    expect(collide(SMALL, 4, 0, 0, 0, SMALL, 4, 1.1, 1.1, 0, 0.12)).toBe(0)
    expect(collide(SMALL, 4, 0, 0, 0, SMALL, 4, 1.1, 1.1, 0, 0.2)).toBe(1)
    expect(out[M_NX]).toBeCloseTo(Math.SQRT1_2, 12)
    expect(out[M_NY]).toBeCloseTo(Math.SQRT1_2, 12)
    const [p] = points(out, 0, 0, 1.1, 1.1)
    expect(p.sep).toBeCloseTo(0.1 * Math.SQRT2, 12)
    expect(p.x).toBeCloseTo(0.55, 12)
    expect(p.y).toBeCloseTo(0.55, 12)
    // two vertex features: A's bottom-right corner (vertex 2) and B's top-left (vertex 0)
    expect(p.id).toBe((2 << 8) | 0)
  })

  it('identical boxes at the same place (deep): finite, 2 points, depth = full overlap 1', () => {
    expect(collide(SMALL, 4, 1, 1, 0, SMALL, 4, 1, 1, 0, 0)).toBe(2)
    for (let i = 0; i < 15; i++) expect(Number.isFinite(out[i])).toBe(true)
    expect(Math.hypot(out[M_NX], out[M_NY])).toBeCloseTo(1, 14)
    for (const p of points(out, 1, 1, 1, 1)) expect(p.sep).toBeCloseTo(-1, 14)
  })

  it('reference-face hysteresis: B’s face is used only when better by more than REFERENCE_FACE_TOLERANCE', () => {
    // Box A (1 × 1) tilted by θ above an equal box B whose top is y = 0.49. By hand:
    // B's top face: sepB = 0.49 − (max y of A) = 0.49 − 0.5·sin θ − 0.5·cos θ;
    // A's bottom face (normal (−sin θ, cos θ)): sepA = −0.5·sin θ + 0.49·cos θ − 0.5,
    // so sepB − sepA = (1 − cos θ)·(0.49 + 0.5).
    /** @param {number} t */
    const gain = (t) => (1 - Math.cos(t)) * 0.99
    const small = 0.02
    const large = 0.04
    expect(gain(small)).toBeLessThan(REFERENCE_FACE_TOLERANCE)
    expect(gain(large)).toBeGreaterThan(REFERENCE_FACE_TOLERANCE)
    // small tilt: A keeps the reference face, so the normal is A's tilted bottom normal
    expect(collide(SMALL, 4, 0, 0, small, SMALL, 4, 0, 0.99, 0, 0)).toBeGreaterThan(0)
    expect(out[M_NX]).toBeCloseTo(-Math.sin(small), 14)
    expect(out[M_NY]).toBeCloseTo(Math.cos(small), 14)
    // The depth is measured on A's axis, so it lies between A's SAT value and the true minimum
    // translation distance (B's axis), which differ by gain(θ) < tolerance. (Here B's deepest
    // corner is beyond A's face and is clipped, so the reported point is not A's SAT vertex.)
    const sepA = -0.5 * Math.sin(small) + 0.49 * Math.cos(small) - 0.5
    const sepB = 0.49 - 0.5 * Math.sin(small) - 0.5 * Math.cos(small)
    const deepest = Math.min(out[3 + P_SEP], out[3 + 6 + P_SEP])
    expect(deepest).toBeGreaterThanOrEqual(sepA - 1e-12)
    expect(deepest).toBeLessThanOrEqual(sepB + 1e-12)
    // larger tilt: B's top face wins, normal (0, 1), depth = sepB
    expect(collide(SMALL, 4, 0, 0, large, SMALL, 4, 0, 0.99, 0, 0)).toBeGreaterThan(0)
    expect(out[M_NX]).toBeCloseTo(0, 14)
    expect(out[M_NY]).toBeCloseTo(1, 14)
    expect(out[3 + P_SEP]).toBeCloseTo(0.49 - 0.5 * Math.sin(large) - 0.5 * Math.cos(large), 12)
  })

  it('feature ids survive a reference-face switch between A and B', () => {
    // the two tilts above put the reference face on A, then on B; same corner touches, same ids
    collide(SMALL, 4, 0, 0, 0.02, SMALL, 4, 0, 0.99, 0, 0.05)
    const normalA = out[M_NX]
    const idsA = points(out, 0, 0, 0, 0.99).map((p) => p.id)
    collide(SMALL, 4, 0, 0, 0.04, SMALL, 4, 0, 0.99, 0, 0.05)
    const idsB = points(out, 0, 0, 0, 0.99).map((p) => p.id)
    expect(normalA).not.toBe(out[M_NX]) // the reference face did switch
    expect(idsA.length).toBe(2)
    expect(idsB).toEqual(idsA)
    // right point: A's vertex 2 against B's top edge 0; left point: A's bottom edge 2 against B's vertex 0
    expect(idsA).toEqual([(ID_EDGE | 2) << 8, (2 << 8) | ID_EDGE])
  })
})

describe('collidePolygons: box fast path', () => {
  it('gives the same manifold as the general SAT loop', () => {
    // Same box twice; in the second copy normal 2's x is the smallest denormal instead of 0, so
    // the "opposite normals" test fails and the general loop runs on practically identical geometry.
    const Q = pool(small, small, makeRegularPolygon(5, 0.7, 0.2))
    Q.norms[2 * (Q.offs[1] + 2)] = Number.MIN_VALUE
    const rng = createRng(99)
    const fast = createManifold()
    const slow = createManifold()
    let compared = 0
    for (let k = 0; k < 500; k++) {
      const a = rng.range(-Math.PI, Math.PI)
      const b = rng.range(-Math.PI, Math.PI)
      const bx = rng.range(-1.2, 1.2)
      const by = rng.range(-1.2, 1.2)
      const [ac, as, bc, bs] = [Math.cos(a), Math.sin(a), Math.cos(b), Math.sin(b)]
      const n1 = collidePolygons(
        0,
        0,
        ac,
        as,
        Q.offs[0],
        4,
        bx,
        by,
        bc,
        bs,
        Q.offs[2],
        5,
        Q.verts,
        Q.norms,
        0.1,
        fast,
      )
      const n2 = collidePolygons(
        0,
        0,
        ac,
        as,
        Q.offs[1],
        4,
        bx,
        by,
        bc,
        bs,
        Q.offs[2],
        5,
        Q.verts,
        Q.norms,
        0.1,
        slow,
      )
      expect(n1).toBe(n2)
      if (n1 === 0) continue
      for (let i = 1; i < 3 + 6 * n1; i++) expect(fast[i]).toBeCloseTo(slow[i], 12)
      // the polygon as A too (its normals against the box's vertices)
      const m1 = collidePolygons(
        bx,
        by,
        bc,
        bs,
        Q.offs[2],
        5,
        0,
        0,
        ac,
        as,
        Q.offs[0],
        4,
        Q.verts,
        Q.norms,
        0.1,
        fast,
      )
      const m2 = collidePolygons(
        bx,
        by,
        bc,
        bs,
        Q.offs[2],
        5,
        0,
        0,
        ac,
        as,
        Q.offs[1],
        4,
        Q.verts,
        Q.norms,
        0.1,
        slow,
      )
      expect(m1).toBe(m2)
      for (let i = 1; i < 3 + 6 * m1; i++) expect(fast[i]).toBeCloseTo(slow[i], 12)
      compared++
    }
    expect(compared).toBeGreaterThan(100)
  })
})
