import { describe, expect, it } from 'vitest'
import { collideCapsuleCircle, collideCapsulePolygon, collideCapsules } from '../src/collide/capsules.js'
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
} from '../src/collide/manifold.js'
import { collidePolygonCircle } from '../src/collide/polygon-circle.js'
import { makeBox, polygonNormals } from '../src/math/polygon.js'

/**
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
    expect(ax + out[o + P_AAX]).toBeCloseTo(bx + out[o + P_ABX], 12)
    expect(ay + out[o + P_AAY]).toBeCloseTo(by + out[o + P_ABY], 12)
    list.push({ x: ax + out[o + P_AAX], y: ay + out[o + P_AAY], sep: out[o + P_SEP], id: out[o + P_ID] })
  }
  return list.sort((p, q) => p.x - q.x || p.y - q.y)
}

const out = createManifold()
const box = makeBox(0.5, 0.5)
const big = makeBox(5, 0.5)
const verts = new Float64Array([...box, ...big])
const norms = new Float64Array([...polygonNormals(box), ...polygonNormals(big)])
const BOX = 0
const BIG = 4

describe('collideCapsuleCircle', () => {
  // capsule core (−1, 0)–(1, 0), radius 0.25, body at the origin
  /** @type {(ax: number, ay: number, angle: number, bx: number, by: number, rb: number, margin: number) => number} */
  const hit = (ax, ay, angle, bx, by, rb, margin) =>
    collideCapsuleCircle(ax, ay, Math.cos(angle), Math.sin(angle), -1, 0, 1, 0, 0.25, bx, by, rb, margin, out)

  it('side region: closest point on the core interior', () => {
    expect(hit(0, 0, 0, 0.5, 1, 0.5, 0.2)).toBe(0) // gap 0.25
    expect(hit(0, 0, 0, 0.5, 1, 0.5, 0.3)).toBe(1)
    expect(out[M_NX]).toBeCloseTo(0, 14)
    expect(out[M_NY]).toBeCloseTo(1, 14)
    const [p] = points(out, 0, 0, 0.5, 1)
    expect(p.sep).toBeCloseTo(0.25, 14)
    // surfaces (0.5, 0.25) and (0.5, 0.5): midpoint y = 0.375
    expect(p.x).toBeCloseTo(0.5, 14)
    expect(p.y).toBeCloseTo(0.375, 14)
    expect(p.id).toBe(0)
  })

  it('end region (wall cap): normal from the endpoint', () => {
    // endpoint (1, 0); centre (1.6, 0.8) is 1 away along (0.6, 0.8)
    // gap 1 − 0.25 − 0.5 = 0.25
    expect(hit(0, 0, 0, 1.6, 0.8, 0.5, 0.2)).toBe(0)
    expect(hit(0, 0, 0, 1.6, 0.8, 0.5, 0.3)).toBe(1)
    expect(out[M_NX]).toBeCloseTo(0.6, 14)
    expect(out[M_NY]).toBeCloseTo(0.8, 14)
    const [p] = points(out, 0, 0, 1.6, 0.8)
    expect(p.sep).toBeCloseTo(0.25, 14)
    // surfaces (1.15, 0.2) and (1.3, 0.4): midpoint (1.225, 0.3)
    expect(p.x).toBeCloseTo(1.225, 14)
    expect(p.y).toBeCloseTo(0.3, 14)
  })

  it('overlapping the cap', () => {
    expect(hit(0, 0, 0, 1.6, 0.8, 0.9, 0)).toBe(1)
    const [p] = points(out, 0, 0, 1.6, 0.8)
    expect(p.sep).toBeCloseTo(1 - 0.25 - 0.9, 14)
    // surfaces (1.15, 0.2) and (1.6 − 0.54, 0.8 − 0.72) = (1.06, 0.08): midpoint (1.105, 0.14)
    expect(p.x).toBeCloseTo(1.105, 14)
    expect(p.y).toBeCloseTo(0.14, 14)
  })

  it('centre on the core: the segment normal (e.y, −e.x)/|e| = (0, −1), finite', () => {
    expect(hit(0, 0, 0, 0.2, 0, 0.5, 0)).toBe(1)
    expect(out[M_NX]).toBeCloseTo(0, 14)
    expect(out[M_NY]).toBeCloseTo(-1, 14)
    expect(out[3 + P_SEP]).toBeCloseTo(-0.75, 14)
  })

  it('rotated capsule body (90°): the core becomes vertical', () => {
    // body at (2, 3) rotated π/2: local (1, 0) → world (2, 4)
    expect(hit(2, 3, Math.PI / 2, 2, 5, 0.5, 0.3)).toBe(1)
    expect(out[M_NX]).toBeCloseTo(0, 12)
    expect(out[M_NY]).toBeCloseTo(1, 12)
    expect(out[3 + P_SEP]).toBeCloseTo(0.25, 12)
  })

  it('radius 0 (plain segment) and swapped meaning: separation = distance − rb', () => {
    const n = collideCapsuleCircle(0, 0, 1, 0, -1, 0, 1, 0, 0, 0, -0.4, 0.5, 0, out)
    expect(n).toBe(1)
    expect(out[M_NY]).toBeCloseTo(-1, 14)
    expect(out[3 + P_SEP]).toBeCloseTo(-0.1, 14)
  })
})

describe('collideCapsulePolygon', () => {
  /**
   * @param {number} ax
   * @param {number} ay
   * @param {number} angle
   * @param {number} p1x
   * @param {number} p1y
   * @param {number} p2x
   * @param {number} p2y
   * @param {number} ra
   * @param {number} bx
   * @param {number} by
   * @param {number} bAngle
   * @param {number} offB
   * @param {number} margin
   */
  const cap = (ax, ay, angle, p1x, p1y, p2x, p2y, ra, bx, by, bAngle, offB, margin) =>
    collideCapsulePolygon(
      ax,
      ay,
      Math.cos(angle),
      Math.sin(angle),
      p1x,
      p1y,
      p2x,
      p2y,
      ra,
      bx,
      by,
      Math.cos(bAngle),
      Math.sin(bAngle),
      offB,
      4,
      verts,
      norms,
      margin,
      out,
    )

  it('box resting on a segment floor: 2 points, depth 0.01, normal from floor to box (up)', () => {
    // floor y = 0 from x = −5 to 5; box bottom at y = 0.01
    expect(cap(0, 0, 0, -5, 0, 5, 0, 0, 0.2, -0.49, 0, BOX, 0)).toBe(2)
    expect(out[M_NX]).toBeCloseTo(0, 14)
    expect(out[M_NY]).toBeCloseTo(-1, 14)
    const pts = points(out, 0, 0, 0.2, -0.49)
    expect(pts[0].x).toBeCloseTo(-0.3, 14)
    expect(pts[1].x).toBeCloseTo(0.7, 14)
    for (const p of pts) {
      expect(p.sep).toBeCloseTo(-0.01, 14)
      expect(p.y).toBeCloseTo(0.005, 14)
    }
  })

  it('box resting on a rounded wall (radius 0.1): midpoints between the rounded surface and the box', () => {
    // wall surface y = −0.1, box bottom y = −0.09
    expect(cap(0, 0, 0, -5, 0, 5, 0, 0.1, 0, -0.59, 0, BOX, 0)).toBe(2)
    for (const p of points(out, 0, 0, 0, -0.59)) {
      expect(p.sep).toBeCloseTo(-0.01, 14)
      expect(p.y).toBeCloseTo(-0.095, 14)
    }
  })

  it('ids are stable while the box slides along the wall; the speculative gap is reported', () => {
    cap(0, 0, 0, -5, 0, 5, 0, 0.1, 0, -0.59, 0, BOX, 0.02)
    const ids = points(out, 0, 0, 0, -0.59).map((p) => p.id)
    for (const dx of [-0.3, -0.01, 0.02, 0.4]) {
      expect(cap(0, 0, 0, -5, 0, 5, 0, 0.1, dx, -0.61, 0.0001, BOX, 0.02)).toBe(2)
      const pts = points(out, 0, 0, dx, -0.61)
      expect(pts.map((p) => p.id)).toEqual(ids)
      // gap 0.01, changed by at most 0.5·sin θ + 0.5·(1 − cos θ) ≈ 5e-5 by the tilt θ = 1e-4
      for (const p of pts)
        expect(Math.abs(p.sep - 0.01)).toBeLessThan(0.5 * Math.sin(1e-4) + 0.5 * (1 - Math.cos(1e-4)) + 1e-12)
    }
  })

  it('capsule lying on a big box: 2 points at the capsule ends, depth 0.01, normal A → B (down)', () => {
    // capsule (−1, 0)–(1, 0) r 0.25 → bottom y = 0.25; box top y = 0.24
    expect(cap(0, 0, 0, -1, 0, 1, 0, 0.25, 0, 0.74, 0, BIG, 0)).toBe(2)
    expect(out[M_NY]).toBeCloseTo(1, 14)
    const pts = points(out, 0, 0, 0, 0.74)
    expect(pts[0].x).toBeCloseTo(-1, 14)
    expect(pts[1].x).toBeCloseTo(1, 14)
    for (const p of pts) {
      expect(p.sep).toBeCloseTo(-0.01, 14)
      expect(p.y).toBeCloseTo(0.245, 14)
    }
  })

  it('rotated scene (capsule body rotated 90°, vertical wall) gives the rotated answer', () => {
    // capsule body rotated π/2: its local x axis points down the screen; wall along x = 0.
    // Box left face at x = −0.01 (overlapping the wall by 0.01): normal from wall to box (+x)?
    // Box centre at x = 0.49: left face x = −0.01 → penetration 0.01, normal (1, 0).
    expect(cap(0, 0, Math.PI / 2, -5, 0, 5, 0, 0, 0.49, 1, 0, BOX, 0)).toBe(2)
    expect(out[M_NX]).toBeCloseTo(1, 12)
    expect(out[M_NY]).toBeCloseTo(0, 12)
    const pts = points(out, 0, 0, 0.49, 1)
    expect(pts[0].y).toBeCloseTo(0.5, 12)
    expect(pts[1].y).toBeCloseTo(1.5, 12)
    for (const p of pts) expect(p.sep).toBeCloseTo(-0.01, 12)
  })

  it('capsule end against a box corner (apart): one vertex–vertex point at the true distance', () => {
    // end (1, 0), r 0.1; box corner (1.3, 0.4) (box centre (1.8, 0.9)): distance 0.5 → gap 0.4
    expect(cap(0, 0, 0, -1, 0, 1, 0, 0.1, 1.8, 0.9, 0, BOX, 0.35)).toBe(0)
    expect(cap(0, 0, 0, -1, 0, 1, 0, 0.1, 1.8, 0.9, 0, BOX, 0.5)).toBe(1)
    expect(out[M_NX]).toBeCloseTo(0.6, 12)
    expect(out[M_NY]).toBeCloseTo(0.8, 12)
    const [p] = points(out, 0, 0, 1.8, 0.9)
    expect(p.sep).toBeCloseTo(0.4, 12)
    // surfaces (1.06, 0.08) and (1.3, 0.4): midpoint (1.18, 0.24)
    expect(p.x).toBeCloseTo(1.18, 12)
    expect(p.y).toBeCloseTo(0.24, 12)
    // capsule vertex 1 (p2) against box vertex 0 (top-left corner)
    expect(p.id).toBe((1 << 8) | 0)
  })

  it('point-like capsule (p1 = p2) is a circle: matches collidePolygonCircle with the roles swapped', () => {
    expect(cap(0.3, 0.2, 0.4, 0.1, 0.1, 0.1, 0.1, 0.3, 0.5, 1, 0.7, BOX, 0.1)).toBe(1)
    const mine = Array.from(out.slice(0, 9))
    const cx = 0.3 + Math.cos(0.4) * 0.1 - Math.sin(0.4) * 0.1
    const cy = 0.2 + Math.sin(0.4) * 0.1 + Math.cos(0.4) * 0.1
    expect(
      collidePolygonCircle(0.5, 1, Math.cos(0.7), Math.sin(0.7), verts, norms, BOX, 4, cx, cy, 0.3, 0.1, out),
    ).toBe(1)
    expect(mine[M_NX]).toBeCloseTo(-out[M_NX], 14)
    expect(mine[M_NY]).toBeCloseTo(-out[M_NY], 14)
    expect(mine[3 + P_SEP]).toBeCloseTo(out[3 + P_SEP], 14)
    // same world point: capsule body + anchorA (mine) = polygon + anchorA (theirs)
    expect(0.3 + mine[3 + P_AAX]).toBeCloseTo(0.5 + out[3 + P_AAX], 14)
    expect(1 + mine[3 + P_ABY]).toBeCloseTo(1 + out[3 + P_AAY], 14)
  })

  it('separated beyond the margin: nothing', () => {
    expect(cap(0, 0, 0, -1, 0, 1, 0, 0.1, 0, 3, 0, BOX, 0.5)).toBe(0)
    expect(out[M_COUNT]).toBe(0)
  })
})

describe('collideCapsules', () => {
  // capsule as [x, y, angle, p1x, p1y, p2x, p2y, r]
  /**
   * @param {number[]} a
   * @param {number[]} b
   * @param {number} margin
   */
  const caps = (a, b, margin) =>
    collideCapsules(
      a[0],
      a[1],
      Math.cos(a[2]),
      Math.sin(a[2]),
      a[3],
      a[4],
      a[5],
      a[6],
      a[7],
      b[0],
      b[1],
      Math.cos(b[2]),
      Math.sin(b[2]),
      b[3],
      b[4],
      b[5],
      b[6],
      b[7],
      margin,
      out,
    )
  const A = [0, 0, 0, -1, 0, 1, 0, 0.2]

  it('parallel and overlapping side by side: 2 points clipped to the shared extent', () => {
    const B = [0, 0.39, 0, -0.5, 0, 1.5, 0, 0.2]
    expect(caps(A, B, 0)).toBe(2)
    expect(out[M_NX]).toBeCloseTo(0, 14)
    expect(out[M_NY]).toBeCloseTo(1, 14)
    const pts = points(out, 0, 0, 0, 0.39)
    expect(pts[0].x).toBeCloseTo(-0.5, 14)
    expect(pts[1].x).toBeCloseTo(1, 14)
    for (const p of pts) {
      expect(p.sep).toBeCloseTo(-0.01, 14)
      expect(p.y).toBeCloseTo(0.195, 14) // between A's surface 0.2 and B's 0.19
    }
    // B's p1 end (unclipped, vertex 0) on A's core; A's end vertex 1 clips B's core
    expect(pts.map((p) => p.id)).toEqual([(ID_EDGE << 8) | 0, (1 << 8) | ID_EDGE])
  })

  it('swapped order: flipped normal, same depths and points', () => {
    const B = [0, 0.39, 0, -0.5, 0, 1.5, 0, 0.2]
    caps(A, B, 0)
    const before = points(out, 0, 0, 0, 0.39)
    expect(caps(B, A, 0)).toBe(2)
    expect(out[M_NY]).toBeCloseTo(-1, 14)
    const after = points(out, 0, 0.39, 0, 0)
    for (let i = 0; i < 2; i++) {
      expect(after[i].x).toBeCloseTo(before[i].x, 14)
      expect(after[i].y).toBeCloseTo(before[i].y, 14)
      expect(after[i].sep).toBeCloseTo(before[i].sep, 14)
      // ids name (A's feature, B's feature): swapping the shapes swaps the halves
      expect(after[i].id).toBe(((before[i].id & 0xff) << 8) | (before[i].id >> 8))
    }
  })

  it('end to end on one line: single point, normal along the axis', () => {
    const B = [2.25, 0, 0, -0.75, 0, 0.75, 0, 0.2] // B's core from 1.5 to 3
    expect(caps(A, B, 0.05)).toBe(0) // gap 0.5 − 0.4 = 0.1
    expect(caps(A, B, 0.2)).toBe(1)
    expect(out[M_NX]).toBeCloseTo(1, 14)
    expect(out[M_NY]).toBeCloseTo(0, 14)
    const [p] = points(out, 0, 0, 2.25, 0)
    expect(p.sep).toBeCloseTo(0.1, 14)
    expect(p.x).toBeCloseTo(1.25, 14)
    expect(p.id).toBe((1 << 8) | 0)
  })

  it('T configuration: B upright, its lower end touching the middle of A', () => {
    // B rotated 90°: local (−0.5, 0)…(0.5, 0) → world x = 0.3, y from 0.35 − 0.5 to 0.35 + 0.5
    const B = [0.3, -0.35 - 0.5, Math.PI / 2, -0.5, 0, 0.5, 0, 0.2]
    // B's lower end at y = −0.35: distance 0.35 from A's core, radii 0.4 → depth 0.05
    expect(caps(A, B, 0)).toBe(1)
    expect(out[M_NX]).toBeCloseTo(0, 12)
    expect(out[M_NY]).toBeCloseTo(-1, 12)
    const [p] = points(out, 0, 0, 0.3, -0.85)
    expect(p.sep).toBeCloseTo(-0.05, 12)
    expect(p.x).toBeCloseTo(0.3, 12)
    expect(p.y).toBeCloseTo(-(0.2 + 0.15) / 2, 12) // between −0.2 (A) and −0.15 (B)
  })

  it('crossing cores (deep): finite, penetrating, unit normal', () => {
    const B = [0.2, 0.1, Math.PI / 2, -1, 0, 1, 0, 0.2]
    expect(caps(A, B, 0)).toBeGreaterThan(0)
    for (let i = 0; i < 15; i++) expect(Number.isFinite(out[i])).toBe(true)
    expect(Math.hypot(out[M_NX], out[M_NY])).toBeCloseTo(1, 14)
    expect(out[3 + P_SEP]).toBeLessThan(-0.39)
  })

  it('segments (radius 0) at an angle, apart: closest points', () => {
    const S = [0, 0, 0, -1, 0, 1, 0, 0]
    // B from (0, 0.5) to (1, 1.5): its p1 end is closest, directly above A's core point (0, 0)
    const B = [0, 0.5, 0, 0, 0, 1, 1, 0]
    expect(caps(S, B, 1)).toBe(1)
    expect(out[3 + P_SEP]).toBeCloseTo(0.5, 14)
    expect(out[M_NX]).toBeCloseTo(0, 14)
    expect(out[M_NY]).toBeCloseTo(1, 14)
  })
})
