import { describe, expect, it } from 'vitest'
import {
  convexHull,
  MAX_POLYGON_VERTICES,
  makeBox,
  makeRegularPolygon,
  polygonArea,
  polygonCentroid,
  polygonInertia,
  polygonNormals,
  recenterPolygon,
  validatePolygon,
} from '../src/math/polygon.js'
import { createRng } from '../src/math/random.js'

/**
 * Independent reference: midpoint-rule integration over a fine grid with a ray-cast inside test.
 * @param {ArrayLike<number>} points flat [x0, y0, ...]
 * @param {number} cells
 */
function gridMoments(points, cells) {
  const n = points.length / 2
  let minX = Infinity
  let minY = Infinity
  let maxX = -Infinity
  let maxY = -Infinity
  for (let i = 0; i < n; i++) {
    minX = Math.min(minX, points[2 * i])
    maxX = Math.max(maxX, points[2 * i])
    minY = Math.min(minY, points[2 * i + 1])
    maxY = Math.max(maxY, points[2 * i + 1])
  }
  const hx = (maxX - minX) / cells
  const hy = (maxY - minY) / cells
  /** @type {(x: number, y: number) => boolean} */
  const inside = (x, y) => {
    let odd = false
    for (let i = 0, j = n - 1; i < n; j = i++) {
      const xi = points[2 * i]
      const yi = points[2 * i + 1]
      const xj = points[2 * j]
      const yj = points[2 * j + 1]
      if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) odd = !odd
    }
    return odd
  }
  let area = 0
  let sx = 0
  let sy = 0
  let sxx = 0
  let syy = 0
  for (let i = 0; i < cells; i++) {
    for (let j = 0; j < cells; j++) {
      const x = minX + (i + 0.5) * hx
      const y = minY + (j + 0.5) * hy
      if (!inside(x, y)) continue
      const dA = hx * hy
      area += dA
      sx += x * dA
      sy += y * dA
      sxx += x * x * dA
      syy += y * y * dA
    }
  }
  const cx = sx / area
  const cy = sy / area
  // parallel-axis shift of the origin moment to the centroid
  return { area, cx, cy, inertia: sxx + syy - area * (cx * cx + cy * cy) }
}

describe('polygon mass properties', () => {
  it('box w×h: area w·h, centroid at the centre, inertia w·h·(w² + h²)/12', () => {
    const w = 2
    const h = 1
    const box = makeBox(w / 2, h / 2)
    expect(polygonArea(box)).toBeCloseTo(w * h, 14)
    const c = polygonCentroid(box)
    expect(c.x).toBeCloseTo(0, 14)
    expect(c.y).toBeCloseTo(0, 14)
    expect(polygonInertia(box)).toBeCloseTo((w * h * (w * w + h * h)) / 12, 14)
  })

  it('inertia is about the centroid: a shifted box has the same inertia', () => {
    const box = makeBox(1.5, 0.25).map((v, i) => v + (i % 2 === 0 ? 7 : -3))
    const c = polygonCentroid(box)
    expect(c.x).toBeCloseTo(7, 12)
    expect(c.y).toBeCloseTo(-3, 12)
    expect(polygonInertia(box)).toBeCloseTo((3 * 0.5 * (9 + 0.25)) / 12, 12)
  })

  it('right triangle with legs a = 3, b = 4: area 6, centroid (1, 4/3), polar moment a·b·(a² + b²)/36', () => {
    const tri = [0, 0, 3, 0, 0, 4]
    expect(polygonArea(tri)).toBeCloseTo(6, 14)
    const c = polygonCentroid(tri)
    expect(c.x).toBeCloseTo(1, 14)
    expect(c.y).toBeCloseTo(4 / 3, 14)
    expect(polygonInertia(tri)).toBeCloseTo((3 * 4 * (9 + 16)) / 36, 12)
  })

  it('regular n-gon: area (n/2)·R²·sin(2π/n), polar moment A·(6R² − a²)/12 with side a = 2R·sin(π/n)', () => {
    for (const n of [3, 5, 6, 8, 16]) {
      const R = 1.7
      const poly = makeRegularPolygon(n, R, 0.3)
      const area = (n / 2) * R * R * Math.sin((2 * Math.PI) / n)
      const side = 2 * R * Math.sin(Math.PI / n)
      expect(polygonArea(poly)).toBeCloseTo(area, 12)
      const c = polygonCentroid(poly)
      expect(Math.hypot(c.x, c.y)).toBeLessThan(1e-12)
      expect(polygonInertia(poly)).toBeCloseTo((area * (6 * R * R - side * side)) / 12, 12)
    }
  })

  it('irregular hull: centroid and inertia agree with grid integration', () => {
    const poly = [0.2, -1, 2, -0.4, 2.5, 1.1, 0.9, 2, -0.8, 0.7]
    const ref = gridMoments(poly, 1200)
    expect(polygonArea(poly)).toBeCloseTo(ref.area, 3)
    const c = polygonCentroid(poly)
    expect(c.x).toBeCloseTo(ref.cx, 3)
    expect(c.y).toBeCloseTo(ref.cy, 3)
    expect(Math.abs(polygonInertia(poly) / ref.inertia - 1)).toBeLessThan(1e-3)
  })

  it('either winding gives the same centroid and inertia, opposite area sign', () => {
    const poly = [0.2, -1, 2, -0.4, 2.5, 1.1, 0.9, 2, -0.8, 0.7]
    const rev = []
    for (let i = poly.length / 2 - 1; i >= 0; i--) rev.push(poly[2 * i], poly[2 * i + 1])
    expect(polygonArea(rev)).toBeCloseTo(-polygonArea(poly), 12)
    expect(polygonCentroid(rev).x).toBeCloseTo(polygonCentroid(poly).x, 12)
    expect(polygonInertia(rev)).toBeCloseTo(polygonInertia(poly), 12)
  })

  it('recenterPolygon moves the centroid to the origin and reports the old one', () => {
    const { points, centroid } = recenterPolygon([10, 10, 13, 10, 10, 14])
    expect(centroid.x).toBeCloseTo(11, 12)
    expect(centroid.y).toBeCloseTo(10 + 4 / 3, 12)
    const c = polygonCentroid(points)
    expect(Math.hypot(c.x, c.y)).toBeLessThan(1e-12)
    expect(points).toHaveLength(6)
  })
})

describe('validatePolygon', () => {
  const square = [0, 0, 1, 0, 1, 1, 0, 1]

  it('accepts a convex polygon and returns the positive winding unchanged', () => {
    expect(validatePolygon(square, 'spawnPolygon')).toEqual(square)
    expect(validatePolygon(new Float64Array(square))).toEqual(square)
  })

  it('reverses a negative-area input, keeping vertex 0 first', () => {
    const cw = [0, 0, 0, 1, 1, 1, 1, 0]
    expect(polygonArea(cw)).toBeLessThan(0)
    const fixed = validatePolygon(cw, 'spawnPolygon')
    expect(fixed).toEqual([0, 0, 1, 0, 1, 1, 0, 1])
    expect(polygonArea(fixed)).toBeGreaterThan(0)
  })

  it.each([
    [[0, 0, 1, 0], 'spawnPolygon: vertices must have 3..16 points, got 2'],
    [Array.from({ length: 34 }, (_, i) => i), 'spawnPolygon: vertices must have 3..16 points, got 17'],
    [
      [0, 0, 1, 0, 1],
      'spawnPolygon: vertices must be a flat [x0, y0, x1, y1, ...] array of even length, got length 5',
    ],
    [[0, 0, 1, 0, 1, 1, Number.NaN, 1], 'spawnPolygon: vertex 3 is NaN (NaN, 1)'],
    [
      [0, 0, 1, Number.POSITIVE_INFINITY, 1, 1],
      'spawnPolygon: vertex 1 is not a finite number (1, Infinity)',
    ],
    [[0, 0, 1, 0, 1, 0, 0, 1], 'spawnPolygon: vertices 1 and 2 are duplicates (1, 0)'],
    [[0, 0, 1, 0, 2, 0], 'spawnPolygon: polygon is degenerate (area 0)'],
    [[0, 0, 1, 0, 2, 0, 2, 2, 0, 2], 'spawnPolygon: vertices 0, 1, 2 are collinear (1, 0)'],
    [[0, 0, 2, 0, 2, 2, 1, 1, 0, 2], 'spawnPolygon: polygon is not convex at vertex 3 (1, 1)'],
  ])('rejects %j', (points, message) => {
    expect(() => validatePolygon(points, 'spawnPolygon')).toThrow(message)
  })

  it('rejects a pentagram (every turn has the same sign but it winds twice)', () => {
    const p = makeRegularPolygon(5, 1)
    /** @type {number[]} */
    const star = []
    for (const k of [0, 2, 4, 1, 3]) star.push(p[2 * k], p[2 * k + 1])
    expect(() => validatePolygon(star, 'spawnPolygon')).toThrow(
      'spawnPolygon: polygon is self-intersecting (winds 2 times)',
    )
  })

  it('uses a default function name when none is given', () => {
    expect(() => validatePolygon([0, 0, 1, 0])).toThrow(/^validatePolygon: /)
  })

  it('judges tolerances relative to the size: a 1 µm triangle is fine', () => {
    expect(() => validatePolygon([0, 0, 1e-6, 0, 0, 1e-6])).not.toThrow()
  })
})

describe('normals, boxes, regular polygons', () => {
  it('box normals are exactly (0,−1), (1,0), (0,1), (−1,0): top, right, bottom, left on a y-down screen', () => {
    const n = polygonNormals(makeBox(2, 1))
    expect(n).toEqual([0, -1, 1, 0, 0, 1, -1, 0])
    expect(polygonArea(makeBox(2, 1))).toBeCloseTo(8, 14)
  })

  it('normals are unit and outward (every vertex lies on the inner side of every edge line)', () => {
    const poly = makeRegularPolygon(7, 2, 0.1)
    const n = polygonNormals(poly)
    for (let k = 0; k < 7; k++) {
      expect(Math.hypot(n[2 * k], n[2 * k + 1])).toBeCloseTo(1, 14)
      // the edge midpoint direction from the centre has the same direction as the normal
      const j = (k + 1) % 7
      const mx = (poly[2 * k] + poly[2 * j]) / 2
      const my = (poly[2 * k + 1] + poly[2 * j + 1]) / 2
      expect((mx * n[2 * k] + my * n[2 * k + 1]) / Math.hypot(mx, my)).toBeCloseTo(1, 12)
    }
  })

  it('makeRegularPolygon puts vertices on the circle with positive winding; rejects bad input', () => {
    const p = makeRegularPolygon(5, 3, Math.PI / 2)
    expect(p[0]).toBeCloseTo(0, 14)
    expect(p[1]).toBeCloseTo(3, 14) // rotation π/2 puts vertex 0 straight down (+y)
    for (let k = 0; k < 5; k++) expect(Math.hypot(p[2 * k], p[2 * k + 1])).toBeCloseTo(3, 14)
    expect(polygonArea(p)).toBeGreaterThan(0)
    expect(() => makeRegularPolygon(2, 1)).toThrow('makeRegularPolygon: n must be an integer 3..16, got 2')
    expect(() => makeRegularPolygon(MAX_POLYGON_VERTICES + 1, 1)).toThrow('got 17')
    expect(() => makeRegularPolygon(4.5, 1)).toThrow('got 4.5')
    expect(() => makeRegularPolygon(4, 0)).toThrow(
      'makeRegularPolygon: radius must be a finite number > 0, got 0',
    )
  })

  it('makeBox rejects non-positive half extents', () => {
    expect(() => makeBox(0, 1)).toThrow('makeBox: halfWidth must be a finite number > 0, got 0')
    expect(() => makeBox(1, -2)).toThrow('makeBox: halfHeight must be a finite number > 0, got -2')
  })
})

describe('convexHull', () => {
  it('drops interior, duplicate and collinear points and returns the positive winding', () => {
    const pts = [1, 1, 0, 0, 0.5, 0.5, 2, 0, 1, 0, 2, 2, 0, 2, 2, 2, 0, 1, 0.3, 1.7]
    const hull = convexHull(pts)
    expect(hull).toHaveLength(8)
    expect(polygonArea(hull)).toBeCloseTo(4, 14)
    const corners = new Set()
    for (let i = 0; i < 4; i++) corners.add(`${hull[2 * i]},${hull[2 * i + 1]}`)
    expect(corners).toEqual(new Set(['0,0', '2,0', '2,2', '0,2']))
  })

  it('random clouds: hull is valid and convex and contains every input point', () => {
    const rng = createRng(1234)
    for (let trial = 0; trial < 200; trial++) {
      const n = 3 + rng.int(30)
      const pts = []
      for (let i = 0; i < n; i++) pts.push(rng.range(-5, 5), rng.range(-5, 5))
      const hull = convexHull(pts)
      const m = hull.length / 2
      if (m < 3) continue
      if (m <= MAX_POLYGON_VERTICES) expect(validatePolygon(hull)).toEqual(hull)
      expect(polygonArea(hull)).toBeGreaterThan(0)
      for (let i = 0; i < n; i++) {
        for (let k = 0; k < m; k++) {
          const j = (k + 1) % m
          const ex = hull[2 * j] - hull[2 * k]
          const ey = hull[2 * j + 1] - hull[2 * k + 1]
          // cross(e, p − v_k) ≥ 0 ⇔ p is on the inner side for the positive winding
          const cross = ex * (pts[2 * i + 1] - hull[2 * k + 1]) - ey * (pts[2 * i] - hull[2 * k])
          expect(cross).toBeGreaterThanOrEqual(-1e-9)
        }
      }
    }
  })
})
