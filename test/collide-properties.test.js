/**
 * Property tests: the narrow-phase kernels against independent brute-force geometry on random
 * convex shapes (fast-check, fixed seeds). The references work on world-space vertices only:
 * segment intersection and point-in-polygon for "do they overlap", point–segment distances for
 * "how far apart", and interval projections on every candidate axis for "how deep".
 *
 * Depth reference: for convex shapes the minimum translation distance is
 *   min over the edge normals n of both shapes of min(maxA·n − minB·n, maxB·n − minA·n),
 * i.e. the shorter push along ±n that separates the projections (the face normals of the
 * Minkowski difference are among these axes, and any other axis only gives a longer push).
 */
import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import { collideCapsulePolygon } from '../src/collide/capsules.js'
import {
  createManifold,
  M_COUNT,
  M_NX,
  M_NY,
  P_AAX,
  P_AAY,
  P_SEP,
  REFERENCE_FACE_TOLERANCE,
} from '../src/collide/manifold.js'
import { collidePolygonCircle } from '../src/collide/polygon-circle.js'
import { collidePolygons } from '../src/collide/polygons.js'
import { convexHull, polygonNormals, recenterPolygon, validatePolygon } from '../src/math/polygon.js'

const KNIFE_EDGE = 1e-9
const TOL = 1e-9

// ---------- brute-force geometry on world-space point lists [[x, y], ...] ----------

/** @typedef {number[]} Point  [x, y] */

/**
 * @param {ArrayLike<number>} local flat [x0, y0, ...]
 * @param {number} x
 * @param {number} y
 * @param {number} angle
 * @returns {Point[]}
 */
function toWorld(local, x, y, angle) {
  const c = Math.cos(angle)
  const s = Math.sin(angle)
  const pts = []
  for (let i = 0; i < local.length; i += 2)
    pts.push([x + c * local[i] - s * local[i + 1], y + s * local[i] + c * local[i + 1]])
  return pts
}

/** @type {(o: Point, a: Point, b: Point) => number} */
const cross = (o, a, b) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

/**
 * @param {Point} p
 * @param {Point} q
 * @param {Point} r
 * @param {Point} s
 */
function segmentsIntersect(p, q, r, s) {
  const d1 = cross(r, s, p)
  const d2 = cross(r, s, q)
  const d3 = cross(p, q, r)
  const d4 = cross(p, q, s)
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true
  /** @type {(a: Point, b: Point, c: Point) => boolean} */
  const on = (a, b, c) =>
    Math.min(a[0], b[0]) <= c[0] &&
    c[0] <= Math.max(a[0], b[0]) &&
    Math.min(a[1], b[1]) <= c[1] &&
    c[1] <= Math.max(a[1], b[1])
  return (
    (d1 === 0 && on(r, s, p)) ||
    (d2 === 0 && on(r, s, q)) ||
    (d3 === 0 && on(p, q, r)) ||
    (d4 === 0 && on(p, q, s))
  )
}

/**
 * Strictly inside a convex polygon of positive winding (counter-clockwise in maths axes).
 * @param {Point} pt
 * @param {Point[]} poly
 */
function inside(pt, poly) {
  for (let i = 0; i < poly.length; i++) if (cross(poly[i], poly[(i + 1) % poly.length], pt) <= 0) return false
  return true
}

/**
 * @param {Point} p
 * @param {Point} a
 * @param {Point} b
 */
function pointSegmentDistance(p, a, b) {
  const ex = b[0] - a[0]
  const ey = b[1] - a[1]
  const t = Math.max(0, Math.min(1, ((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / (ex * ex + ey * ey)))
  return Math.hypot(p[0] - a[0] - t * ex, p[1] - a[1] - t * ey)
}

/** @type {(poly: Point[]) => Point[][]} */
const edges = (poly) => poly.map((p, i) => [p, poly[(i + 1) % poly.length]])

/**
 * @param {Point[]} P
 * @param {Point[]} Q
 */
function overlapBrute(P, Q) {
  for (const [a, b] of edges(P)) for (const [c, d] of edges(Q)) if (segmentsIntersect(a, b, c, d)) return true
  return P.some((p) => inside(p, Q)) || Q.some((q) => inside(q, P))
}

/**
 * Outward normals from world vertices (positive winding).
 * @type {(poly: Point[]) => Point[]}
 */
const normalsOf = (poly) =>
  edges(poly).map(([a, b]) => {
    const len = Math.hypot(b[0] - a[0], b[1] - a[1])
    return [(b[1] - a[1]) / len, -(b[0] - a[0]) / len]
  })

/**
 * min over the axes of the shorter separating push (negative = gap along that axis).
 * @param {Point[]} P
 * @param {Point[]} Q
 * @param {Point[]} axes
 */
function pushDepth(P, Q, axes) {
  let best = Infinity
  for (const n of axes) {
    const pa = P.map((p) => p[0] * n[0] + p[1] * n[1])
    const qa = Q.map((p) => p[0] * n[0] + p[1] * n[1])
    const push = Math.min(Math.max(...pa) - Math.min(...qa), Math.max(...qa) - Math.min(...pa))
    best = Math.min(best, push)
  }
  return best
}

// ---------- shape generators ----------

/**
 * Uniform coordinate in [lo, hi] on a 1e-6 grid. (fc.double samples bit patterns, so most of its
 * values would be sub-micrometre; physics shapes live at the metre scale.)
 * @type {(lo: number, hi: number) => import('fast-check').Arbitrary<number>}
 */
const coord = (lo, hi) => fc.integer({ min: 0, max: 1_000_000 }).map((k) => lo + ((hi - lo) * k) / 1_000_000)

/** Convex polygon local to its centroid: hull of 3..9 random points, kept only if it validates. */
const polygonArb = fc
  .array(fc.tuple(coord(-1.5, 1.5), coord(-1.5, 1.5)), { minLength: 3, maxLength: 9 })
  .map((pts) => {
    const hull = convexHull(pts.flat())
    try {
      const valid = recenterPolygon(validatePolygon(hull)).points
      // Keep game-sized shapes: edges ≥ 2 cm and area ≥ 0.02 m². Microscopic or needle-thin
      // hulls (which validatePolygon accepts, its tolerances being relative) only test round-off.
      const n = valid.length / 2
      let area = 0
      for (let i = 0; i < n; i++) {
        const j = (i + 1) % n
        if (Math.hypot(valid[2 * j] - valid[2 * i], valid[2 * j + 1] - valid[2 * i + 1]) < 0.02) return null
        area += (valid[2 * i] * valid[2 * j + 1] - valid[2 * j] * valid[2 * i + 1]) / 2
      }
      return area >= 0.02 ? valid : null
    } catch {
      return null
    }
  })
  .filter(/** @type {(p: number[] | null) => p is number[]} */ ((p) => p !== null && p.length >= 6))

const pose = fc.record({ x: coord(-2, 2), y: coord(-2, 2), angle: coord(-Math.PI, Math.PI) })

/** @param {...number[]} polys */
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

/** @param {Float64Array} out */
function minSeparation(out) {
  let m = Infinity
  for (let i = 0; i < out[M_COUNT]; i++) m = Math.min(m, out[3 + 6 * i + P_SEP])
  return m
}

describe('collidePolygons vs brute force', () => {
  it('reports overlap iff the polygons overlap, with the minimum translation distance as depth', () => {
    const out = createManifold()
    let overlapping = 0
    let apart = 0
    fc.assert(
      fc.property(polygonArb, polygonArb, pose, pose, (pa, pb, A, B) => {
        const { verts, norms, offs } = pool(pa, pb)
        const PA = toWorld(pa, A.x, A.y, A.angle)
        const PB = toWorld(pb, B.x, B.y, B.angle)
        const depthA = pushDepth(PA, PB, normalsOf(PA))
        const depthB = pushDepth(PA, PB, normalsOf(PB))
        const mtd = Math.min(depthA, depthB)
        if (Math.abs(mtd) < KNIFE_EDGE) return // knife edge: touching within round-off
        const brute = overlapBrute(PA, PB)
        expect(brute).toBe(mtd > 0) // the two references agree with each other
        const n = collidePolygons(
          A.x,
          A.y,
          Math.cos(A.angle),
          Math.sin(A.angle),
          offs[0],
          pa.length / 2,
          B.x,
          B.y,
          Math.cos(B.angle),
          Math.sin(B.angle),
          offs[1],
          pb.length / 2,
          verts,
          norms,
          0,
          out,
        )
        const depth = -minSeparation(out)
        expect(n > 0 && depth > 0).toBe(brute)
        if (!brute) {
          apart++
          return
        }
        overlapping++
        expect(Math.hypot(out[M_NX], out[M_NY])).toBeCloseTo(1, 12)
        // B's axis is used only when better than A's by the hysteresis tolerance, so near ties
        // may report A's (deeper) axis; otherwise the depth is the exact MTD
        const slack = Math.abs(depthA - depthB) <= REFERENCE_FACE_TOLERANCE ? REFERENCE_FACE_TOLERANCE : 0
        expect(depth).toBeGreaterThanOrEqual(mtd - TOL)
        expect(depth).toBeLessThanOrEqual(mtd + slack + TOL)
        // the normal points A → B: pushing B along it by the depth separates the pair
        const moved = PB.map((p) => [p[0] + out[M_NX] * (depth + 1e-7), p[1] + out[M_NY] * (depth + 1e-7)])
        const after = Math.min(pushDepth(PA, moved, normalsOf(PA)), pushDepth(PA, moved, normalsOf(moved)))
        expect(after).toBeLessThan(1e-9)
      }),
      { seed: 20240611, numRuns: 2000 },
    )
    // both outcomes were exercised in earnest
    expect(overlapping).toBeGreaterThan(400)
    expect(apart).toBeGreaterThan(400)
  })
})

describe('collidePolygonCircle vs brute force', () => {
  it('separation equals the signed distance minus the radius, for any margin', () => {
    const out = createManifold()
    let hits = 0
    fc.assert(
      fc.property(
        polygonArb,
        pose,
        coord(-2, 2),
        coord(-2, 2),
        coord(0.01, 1),
        coord(0, 0.5),
        (pa, A, cx, cy, r, margin) => {
          const { verts, norms, offs } = pool(pa)
          const P = toWorld(pa, A.x + 0, A.y, A.angle)
          const c = [A.x + cx, A.y + cy]
          const dist = Math.min(...edges(P).map(([a, b]) => pointSegmentDistance(c, a, b)))
          const signed = inside(c, P) ? -dist : dist
          const sep = signed - r
          if (Math.abs(sep - margin) < KNIFE_EDGE || Math.abs(dist) < KNIFE_EDGE) return
          const n = collidePolygonCircle(
            A.x,
            A.y,
            Math.cos(A.angle),
            Math.sin(A.angle),
            verts,
            norms,
            offs[0],
            pa.length / 2,
            c[0],
            c[1],
            r,
            margin,
            out,
          )
          expect(n).toBe(sep < margin ? 1 : 0)
          if (n === 0) return
          hits++
          expect(out[3 + P_SEP]).toBeCloseTo(sep, 9)
          expect(Math.hypot(out[M_NX], out[M_NY])).toBeCloseTo(1, 12)
          // midpoint convention: the point sits half the separation beyond the circle's surface,
          // i.e. at c − n·(r + sep/2)
          const px = A.x + out[3 + P_AAX]
          const py = A.y + out[3 + P_AAY]
          expect(px).toBeCloseTo(c[0] - out[M_NX] * (r + sep / 2), 9)
          expect(py).toBeCloseTo(c[1] - out[M_NY] * (r + sep / 2), 9)
        },
      ),
      { seed: 777, numRuns: 1000 },
    )
    expect(hits).toBeGreaterThan(200)
  })
})

describe('collideCapsulePolygon vs brute force', () => {
  it('reports overlap iff the capsule and polygon overlap, with the exact depth', () => {
    const out = createManifold()
    let overlapping = 0
    const capsule = fc.record({
      p1x: coord(-1, 1),
      p1y: coord(-1, 1),
      p2x: coord(-1, 1),
      p2y: coord(-1, 1),
      r: coord(0, 0.5),
    })
    fc.assert(
      fc.property(capsule, pose, polygonArb, pose, (cap, A, pb, B) => {
        if (Math.hypot(cap.p2x - cap.p1x, cap.p2y - cap.p1y) < 0.01) return
        const { verts, norms, offs } = pool(pb)
        const [P, Q] = toWorld([cap.p1x, cap.p1y, cap.p2x, cap.p2y], A.x, A.y, A.angle)
        const PB = toWorld(pb, B.x, B.y, B.angle)
        const coresMeet =
          inside(P, PB) || inside(Q, PB) || edges(PB).some(([a, b]) => segmentsIntersect(P, Q, a, b))
        let signed = 0
        let slack = 0
        if (coresMeet) {
          const len = Math.hypot(Q[0] - P[0], Q[1] - P[1])
          const segAxis = [[(Q[1] - P[1]) / len, -(Q[0] - P[0]) / len]]
          const depthCap = pushDepth([P, Q], PB, segAxis)
          const depthPoly = pushDepth([P, Q], PB, normalsOf(PB))
          signed = -Math.min(depthCap, depthPoly)
          if (Math.abs(depthCap - depthPoly) <= REFERENCE_FACE_TOLERANCE) slack = REFERENCE_FACE_TOLERANCE
        } else {
          const d = edges(PB).map(([a, b]) =>
            Math.min(
              pointSegmentDistance(P, a, b),
              pointSegmentDistance(Q, a, b),
              pointSegmentDistance(a, P, Q),
              pointSegmentDistance(b, P, Q),
            ),
          )
          signed = Math.min(...d)
        }
        const sep = signed - cap.r
        if (Math.abs(sep) < KNIFE_EDGE || Math.abs(signed) < KNIFE_EDGE) return
        const n = collideCapsulePolygon(
          A.x,
          A.y,
          Math.cos(A.angle),
          Math.sin(A.angle),
          cap.p1x,
          cap.p1y,
          cap.p2x,
          cap.p2y,
          cap.r,
          B.x,
          B.y,
          Math.cos(B.angle),
          Math.sin(B.angle),
          offs[0],
          pb.length / 2,
          verts,
          norms,
          0,
          out,
        )
        const got = minSeparation(out)
        expect(n > 0 && got < 0).toBe(sep < 0)
        if (sep >= 0) return
        overlapping++
        expect(got).toBeLessThanOrEqual(sep + TOL)
        expect(got).toBeGreaterThanOrEqual(sep - slack - TOL)
      }),
      { seed: 4242, numRuns: 1000 },
    )
    expect(overlapping).toBeGreaterThan(200)
  })
})
