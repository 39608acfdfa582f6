import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import {
  pointInCapsule,
  pointInCircle,
  pointInPolygon,
  raycastAABB,
  raycastCapsule,
  raycastCircle,
  raycastPolygon,
} from '../src/collide/raycast.js'
import { makeBox, makeRegularPolygon, polygonNormals } from '../src/math/polygon.js'

/** A polygon in pool form. @param {number[]} local */
function pool(local) {
  return {
    verts: Float64Array.from(local),
    norms: Float64Array.from(polygonNormals(local)),
    count: local.length / 2,
  }
}

const out = new Float64Array(3)
const S2 = Math.SQRT2

describe('raycastCircle', () => {
  it('hits the near side, with the outward normal', () => {
    // unit disc at the origin, ray from x = −3 along +x over 6 m: surface at x = −1, t = 2/6
    expect(raycastCircle(-3, 0, 6, 0, 1, 0, 0, 1, out)).toBe(true)
    expect(out[0]).toBeCloseTo(1 / 3, 14)
    expect([out[1], out[2]]).toEqual([-1, 0])
  })
  it('a tangent ray touches at the pole', () => {
    // the line y = 1 touches the unit disc at (0, 1): t = 3/6
    expect(raycastCircle(-3, 1, 6, 0, 1, 0, 0, 1, out)).toBe(true)
    expect(out[0]).toBeCloseTo(0.5, 12)
    expect(out[2]).toBeCloseTo(1, 12)
  })
  it('misses: beside, pointing away, too short, starting inside', () => {
    expect(raycastCircle(-3, 1.5, 6, 0, 1, 0, 0, 1, out)).toBe(false)
    expect(raycastCircle(-3, 0, -6, 0, 1, 0, 0, 1, out)).toBe(false)
    expect(raycastCircle(-3, 0, 1, 0, 1, 0, 0, 1, out)).toBe(false) // reaches x = −2 only
    expect(raycastCircle(-3, 0, 6, 0, 0.3, 0, 0, 1, out)).toBe(false) // maxFraction: x = −1.2
    expect(raycastCircle(0.2, 0, 6, 0, 1, 0, 0, 1, out)).toBe(false)
  })
})

describe('raycastPolygon', () => {
  const box = pool(makeBox(1, 1))
  it('hits a face of an axis-aligned box', () => {
    expect(raycastPolygon(-3, 0.5, 6, 0, 1, 0, 0, 1, 0, box.verts, box.norms, 0, 4, out)).toBe(true)
    expect(out[0]).toBeCloseTo(1 / 3, 14)
    expect([out[1], out[2]]).toEqual([-1, 0])
    // from below (+y), moving up
    expect(raycastPolygon(0.3, 5, 0, -10, 1, 0, 0, 1, 0, box.verts, box.norms, 0, 4, out)).toBe(true)
    expect(out[0]).toBeCloseTo(0.4, 14)
    expect([out[1], out[2]]).toEqual([0, 1])
  })
  it('hits a box turned 45°, on the face whose plane it crosses last', () => {
    // faces are x ± y = ±√2; along y = 0.1 from the left the ray enters through −x + y = √2
    // at x = 0.1 − √2, with normal (−1, 1)/√2
    const c = Math.cos(Math.PI / 4),
      s = Math.sin(Math.PI / 4)
    expect(raycastPolygon(-3, 0.1, 6, 0, 1, 0, 0, c, s, box.verts, box.norms, 0, 4, out)).toBe(true)
    expect(out[0]).toBeCloseTo((3 + 0.1 - S2) / 6, 12)
    expect(out[1]).toBeCloseTo(-1 / S2, 12)
    expect(out[2]).toBeCloseTo(1 / S2, 12)
  })
  it('works away from the origin', () => {
    expect(raycastPolygon(100, 50.5, 6, 0, 1, 104, 50, 1, 0, box.verts, box.norms, 0, 4, out)).toBe(true)
    expect(out[0]).toBeCloseTo(0.5, 12)
  })
  it('misses: parallel outside, pointing away, too short, starting inside', () => {
    const v = box.verts,
      n = box.norms
    expect(raycastPolygon(-3, 2, 6, 0, 1, 0, 0, 1, 0, v, n, 0, 4, out)).toBe(false)
    expect(raycastPolygon(-3, 0, -6, 0, 1, 0, 0, 1, 0, v, n, 0, 4, out)).toBe(false)
    expect(raycastPolygon(-3, 0, 6, 0, 0.3, 0, 0, 1, 0, v, n, 0, 4, out)).toBe(false)
    expect(raycastPolygon(0, 0, 6, 0, 1, 0, 0, 1, 0, v, n, 0, 4, out)).toBe(false)
  })
})

describe('raycastCapsule', () => {
  // core from (−1, 0) to (1, 0), radius 0.5
  it('hits a side face', () => {
    expect(raycastCapsule(0, -3, 0, 6, 1, 0, 0, 1, 0, -1, 0, 1, 0, 0.5, out)).toBe(true)
    expect(out[0]).toBeCloseTo(2.5 / 6, 14)
    expect(out[1]).toBeCloseTo(0, 14)
    expect(out[2]).toBeCloseTo(-1, 14)
  })
  it('hits an end cap, on its axis and off it', () => {
    expect(raycastCapsule(-3, 0, 6, 0, 1, 0, 0, 1, 0, -1, 0, 1, 0, 0.5, out)).toBe(true)
    expect(out[0]).toBeCloseTo(1.5 / 6, 14)
    expect(out[1]).toBeCloseTo(-1, 14)
    // at y = 0.4 the cap disc (centre (−1, 0)) is met at x = −1 − √(0.25 − 0.16) = −1.3
    expect(raycastCapsule(-3, 0.4, 6, 0, 1, 0, 0, 1, 0, -1, 0, 1, 0, 0.5, out)).toBe(true)
    expect(out[0]).toBeCloseTo(1.7 / 6, 12)
    expect(out[1]).toBeCloseTo(-0.6, 12)
    expect(out[2]).toBeCloseTo(0.8, 12)
  })
  it('turned and moved: the core becomes the vertical segment x = 2, y in 2..4', () => {
    const c = Math.cos(Math.PI / 2),
      s = Math.sin(Math.PI / 2)
    expect(raycastCapsule(-1, 3, 6, 0, 1, 2, 3, c, s, -1, 0, 1, 0, 0.5, out)).toBe(true)
    expect(out[0]).toBeCloseTo(2.5 / 6, 12)
    expect(out[1]).toBeCloseTo(-1, 12)
  })
  it('a radius-0 segment is hit from either side, never along itself', () => {
    expect(raycastCapsule(0, -1, 0, 2, 1, 0, 0, 1, 0, -1, 0, 1, 0, 0, out)).toBe(true)
    expect(out[0]).toBeCloseTo(0.5, 14)
    expect(out[2]).toBeCloseTo(-1, 14)
    expect(raycastCapsule(0.5, 1, 0, -2, 1, 0, 0, 1, 0, -1, 0, 1, 0, 0, out)).toBe(true)
    expect(out[2]).toBeCloseTo(1, 14)
    expect(raycastCapsule(-3, 0, 6, 0, 1, 0, 0, 1, 0, -1, 0, 1, 0, 0, out)).toBe(false)
    expect(raycastCapsule(2, -1, 0, 2, 1, 0, 0, 1, 0, -1, 0, 1, 0, 0, out)).toBe(false) // beyond its end
  })
  it('misses: starting inside, beside, too short', () => {
    expect(raycastCapsule(0.9, 0.2, 6, 0, 1, 0, 0, 1, 0, -1, 0, 1, 0, 0.5, out)).toBe(false)
    expect(raycastCapsule(-3, 0.6, 6, 0, 1, 0, 0, 1, 0, -1, 0, 1, 0, 0.5, out)).toBe(false)
    expect(raycastCapsule(-3, 0, 6, 0, 0.2, 0, 0, 1, 0, -1, 0, 1, 0, 0.5, out)).toBe(false)
  })
})

describe('point tests and the box slab test', () => {
  it('point in circle, polygon, capsule (boundary included; segments contain nothing)', () => {
    expect(pointInCircle(0.6, 0.8, 0, 0, 1)).toBe(true)
    expect(pointInCircle(0.61, 0.8, 0, 0, 1)).toBe(false)
    const box = pool(makeBox(1, 0.5))
    expect(pointInPolygon(0.9, 0.4, 0, 0, 1, 0, box.verts, box.norms, 0, 4)).toBe(true)
    expect(pointInPolygon(0.9, 0.6, 0, 0, 1, 0, box.verts, box.norms, 0, 4)).toBe(false)
    // turned 90°: now 1 m tall, 2 m... i.e. half extents 0.5 along x and 1 along y
    expect(pointInPolygon(0.4, 0.9, 0, 0, 0, 1, box.verts, box.norms, 0, 4)).toBe(true)
    expect(pointInPolygon(0.9, 0.4, 0, 0, 0, 1, box.verts, box.norms, 0, 4)).toBe(false)
    expect(pointInCapsule(1.3, 0.3, 0, 0, 1, 0, -1, 0, 1, 0, 0.5)).toBe(true) // 0.42 m from (1, 0)
    expect(pointInCapsule(1.4, 0.4, 0, 0, 1, 0, -1, 0, 1, 0, 0.5)).toBe(false) // 0.566 m
    expect(pointInCapsule(0, 0, 0, 0, 1, 0, -1, 0, 1, 0, 0)).toBe(false)
  })
  it('raycastAABB: entry fraction, 0 from inside, −1 on a miss', () => {
    expect(raycastAABB(-1, 0.5, 3, 0, 1, 0, 0, 1, 1)).toBeCloseTo(1 / 3, 14)
    expect(raycastAABB(0.5, 0.5, 3, 0, 1, 0, 0, 1, 1)).toBe(0)
    expect(raycastAABB(-1, 1.5, 3, 0, 1, 0, 0, 1, 1)).toBe(-1)
    expect(raycastAABB(-1, 0.5, 0.5, 0, 1, 0, 0, 1, 1)).toBe(-1)
    expect(raycastAABB(0.5, -1, 0, 3, 1, 0, 0, 1, 1)).toBeCloseTo(1 / 3, 14)
  })
})

/**
 * Random shapes and rays: a reported hit lies on the shape's surface and no point of the ray
 * before it is inside; a miss from outside means no sampled point of the ray is inside.
 */
describe('ray kernels agree with the point tests (property)', () => {
  const N = 400 // samples along the ray
  /**
   * @param {number} ox @param {number} oy @param {number} dx @param {number} dy
   * @param {boolean} hit @param {number} t
   * @param {(x: number, y: number) => boolean} inside @param {(x: number, y: number) => number} surf
   */
  const check = (ox, oy, dx, dy, hit, t, inside, surf) => {
    if (inside(ox, oy)) return expect(hit).toBe(false)
    if (hit) {
      expect(Math.abs(surf(ox + t * dx, oy + t * dy))).toBeLessThan(1e-9)
      for (let i = 0; i < N; i++) {
        const u = (t * i) / N
        expect(inside(ox + u * dx, oy + u * dy) && surf(ox + u * dx, oy + u * dy) < -1e-9).toBe(false)
      }
    } else {
      for (let i = 0; i <= N; i++) {
        const u = i / N
        expect(surf(ox + u * dx, oy + u * dy) < -1e-9).toBe(false)
      }
    }
  }
  const coord = fc.double({ min: -4, max: 4, noNaN: true })
  it('circles, polygons and capsules', () => {
    fc.assert(
      fc.property(
        coord,
        coord,
        coord,
        coord,
        fc.double({ min: 0.2, max: 2, noNaN: true }),
        fc.integer({ min: 0, max: 2 }),
        fc.double({ min: -3, max: 3, noNaN: true }),
        (ox, oy, dx, dy, r, kind, angle) => {
          fc.pre(Math.hypot(dx, dy) > 1e-3)
          const c = Math.cos(angle),
            s = Math.sin(angle)
          if (kind === 0) {
            const hit = raycastCircle(ox, oy, dx, dy, 1, 0.3, -0.2, r, out)
            check(
              ox,
              oy,
              dx,
              dy,
              hit,
              out[0],
              (x, y) => pointInCircle(x, y, 0.3, -0.2, r),
              (x, y) => Math.hypot(x - 0.3, y + 0.2) - r,
            )
          } else if (kind === 1) {
            const p = pool(makeRegularPolygon(5, r))
            const hit = raycastPolygon(ox, oy, dx, dy, 1, 0.3, -0.2, c, s, p.verts, p.norms, 0, 5, out)
            // signed distance-like: the largest plane distance (exact on faces, ≤ 0 inside)
            const surf = (/** @type {number} */ x, /** @type {number} */ y) => {
              const lx = c * (x - 0.3) + s * (y + 0.2),
                ly = -s * (x - 0.3) + c * (y + 0.2)
              let m = -Infinity
              for (let i = 0; i < 5; i++)
                m = Math.max(
                  m,
                  p.norms[2 * i] * (lx - p.verts[2 * i]) + p.norms[2 * i + 1] * (ly - p.verts[2 * i + 1]),
                )
              return m
            }
            check(ox, oy, dx, dy, hit, out[0], (x, y) => surf(x, y) <= 0, surf)
          } else {
            const hit = raycastCapsule(ox, oy, dx, dy, 1, 0.3, -0.2, c, s, -0.7, 0, 0.7, 0, r, out)
            const surf = (/** @type {number} */ x, /** @type {number} */ y) => {
              const lx = c * (x - 0.3) + s * (y + 0.2),
                ly = -s * (x - 0.3) + c * (y + 0.2)
              const u = Math.max(-0.7, Math.min(0.7, lx))
              return Math.hypot(lx - u, ly) - r
            }
            check(ox, oy, dx, dy, hit, out[0], (x, y) => surf(x, y) <= 0, surf)
          }
        },
      ),
      { seed: 12, numRuns: 600 },
    )
  })
})
