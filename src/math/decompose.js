/**
 * Convex decomposition of a simple polygon (spawn time only: it allocates).
 *
 * 1. Ear clipping (Meisters' two-ears theorem: every simple polygon with more than three
 *    vertices has two non-overlapping ears, so clipping one ear at a time always finishes): a
 *    vertex is an ear when it is convex and no other vertex lies in the triangle it makes with
 *    its neighbours. n − 2 triangles.
 * 2. Hertel–Mehlhorn: remove a diagonal between two pieces whenever the merged piece stays
 *    strictly convex (and within MAX_POLYGON_VERTICES). The result has at most four times the
 *    minimum number of convex pieces (Hertel and Mehlhorn 1983), and in practice the obvious
 *    split (a five-pointed star: the pentagon core and its five tips, or fewer).
 * Winding as src/math/polygon.js: positive shoelace area.
 */
import { MAX_POLYGON_VERTICES, polygonArea } from './polygon.js'
import { callerName } from '../validate.js'

/**
 * @param {number[]} p flat points @param {number} i @param {number} j @param {number} k vertex indices
 * @returns {number} cross((p_j − p_i), (p_k − p_j)): > 0 a convex turn in our winding
 */
function turn(p, i, j, k) {
  const ax = p[2 * j] - p[2 * i],
    ay = p[2 * j + 1] - p[2 * i + 1]
  const bx = p[2 * k] - p[2 * j],
    by = p[2 * k + 1] - p[2 * j + 1]
  return ax * by - ay * bx
}

/**
 * Do segments (a, b) and (c, d) cross or touch?
 * @param {number[]} p @param {number} a @param {number} b @param {number} c @param {number} d
 */
function segmentsMeet(p, a, b, c, d) {
  const d1 = turn(p, a, b, c),
    d2 = turn(p, a, b, d),
    d3 = turn(p, c, d, a),
    d4 = turn(p, c, d, b)
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true
  /** is point q on segment (s, t), given it is collinear */
  const on = (/** @type {number} */ s, /** @type {number} */ t, /** @type {number} */ q) =>
    Math.min(p[2 * s], p[2 * t]) <= p[2 * q] &&
    p[2 * q] <= Math.max(p[2 * s], p[2 * t]) &&
    Math.min(p[2 * s + 1], p[2 * t + 1]) <= p[2 * q + 1] &&
    p[2 * q + 1] <= Math.max(p[2 * s + 1], p[2 * t + 1])
  return (
    (d1 === 0 && on(a, b, c)) ||
    (d2 === 0 && on(a, b, d)) ||
    (d3 === 0 && on(c, d, a)) ||
    (d4 === 0 && on(c, d, b))
  )
}

/**
 * Split a simple polygon into convex pieces.
 * @param {ArrayLike<number>} vertices flat [x0, y0, x1, y1, …], either winding, no self-intersection
 * @param {string} [where] caller name for error messages
 * @returns {number[][]} convex pieces, flat points in the engine's winding, each 3..MAX_POLYGON_VERTICES vertices
 */
export function decomposePolygon(vertices, where = 'decomposePolygon') {
  where = callerName('decomposePolygon', where)
  if (vertices === null || typeof vertices !== 'object' || typeof vertices.length !== 'number')
    throw new Error(`${where}: vertices must be a flat array [x0, y0, x1, y1, …], got ${String(vertices)}`)
  if (vertices.length % 2 !== 0 || vertices.length < 6)
    throw new Error(
      `${where}: vertices must hold at least 3 points as x, y pairs, got ${vertices.length} numbers`,
    )
  for (let i = 0; i < vertices.length; i++) {
    const v = vertices[i]
    if (typeof v !== 'number' || !Number.isFinite(v))
      throw new Error(`${where}: vertices[${i}] must be a finite number, got ${String(v)}`)
  }
  let pts = Array.from(vertices)
  // Length scale of the outline: half its bounding box, so the tolerances below are relative to
  // the outline's size and not to where it lies (an outline at x = 1e4 keeps a 0.1 m notch).
  let minX = Infinity,
    minY = Infinity,
    maxX = -Infinity,
    maxY = -Infinity
  for (let i = 0; i < pts.length; i += 2) {
    minX = Math.min(minX, pts[i])
    maxX = Math.max(maxX, pts[i])
    minY = Math.min(minY, pts[i + 1])
    maxY = Math.max(maxY, pts[i + 1])
  }
  const scale = 0.5 * Math.max(maxX - minX, maxY - minY)
  const area = polygonArea(pts)
  if (!(Math.abs(area) > 1e-12 * scale * scale))
    throw new Error(`${where}: vertices have no area (degenerate outline), got area ${area}`)
  if (area < 0) {
    const r = []
    for (let i = pts.length / 2 - 1; i >= 0; i--) r.push(pts[2 * i], pts[2 * i + 1])
    pts = r
  }
  // drop repeated and collinear points (they would make zero-area ears)
  const eps = 1e-10 * scale * scale
  for (let changed = true; changed && pts.length >= 6; ) {
    changed = false
    const n = pts.length / 2
    for (let i = 0; i < n; i++) {
      const t = turn(pts, (i + n - 1) % n, i, (i + 1) % n)
      const dx = pts[2 * i] - pts[2 * ((i + 1) % n)],
        dy = pts[2 * i + 1] - pts[2 * ((i + 1) % n) + 1]
      if (Math.abs(t) <= eps || dx * dx + dy * dy <= eps) {
        pts.splice(2 * i, 2)
        changed = true
        break
      }
    }
  }
  const n = pts.length / 2
  if (n < 3) throw new Error(`${where}: vertices have fewer than 3 distinct, non-collinear points`)
  for (let i = 0; i < n; i++) {
    for (let j = i + 1; j < n; j++) {
      if (j === i + 1 || (i === 0 && j === n - 1)) continue
      if (segmentsMeet(pts, i, (i + 1) % n, j, (j + 1) % n))
        throw new Error(
          `${where}: vertices must outline a simple polygon; edge ${i}→${(i + 1) % n} meets edge ${j}→${(j + 1) % n}`,
        )
    }
  }
  // 1. ear clipping
  /** @type {number[][]} */
  const pieces = []
  const ring = []
  for (let i = 0; i < n; i++) ring.push(i)
  while (ring.length > 3) {
    const m = ring.length
    let clipped = false
    for (let k = 0; k < m; k++) {
      const i = ring[(k + m - 1) % m],
        j = ring[k],
        l = ring[(k + 1) % m]
      if (!(turn(pts, i, j, l) > eps)) continue
      let empty = true
      for (const q of ring) {
        if (q === i || q === j || q === l) continue
        // inside or on the triangle (i, j, l): an ear must hold no other vertex
        if (turn(pts, i, j, q) >= 0 && turn(pts, j, l, q) >= 0 && turn(pts, l, i, q) >= 0) {
          empty = false
          break
        }
      }
      if (!empty) continue
      pieces.push([i, j, l])
      ring.splice(k, 1)
      clipped = true
      break
    }
    if (!clipped) throw new Error(`${where}: vertices could not be triangulated (is the outline simple?)`)
  }
  pieces.push(ring.slice())
  // 2. Hertel–Mehlhorn: merge pieces across shared edges while the merge stays strictly convex
  for (let merged = true; merged; ) {
    merged = false
    search: for (let a = 0; a < pieces.length; a++) {
      const P = pieces[a]
      for (let e = 0; e < P.length; e++) {
        const u = P[e],
          v = P[(e + 1) % P.length]
        for (let b = a + 1; b < pieces.length; b++) {
          const Q = pieces[b]
          const f = Q.indexOf(v)
          if (f < 0 || Q[(f + 1) % Q.length] !== u) continue
          // P from v round to u, then Q from u round to v, without repeating u and v
          const out = []
          for (let t = 0; t < P.length; t++) out.push(P[(e + 1 + t) % P.length])
          for (let t = 1; t < Q.length - 1; t++) out.push(Q[(f + 1 + t) % Q.length])
          if (out.length > MAX_POLYGON_VERTICES) continue
          let convex = true
          for (let t = 0; t < out.length && convex; t++)
            convex =
              turn(pts, out[(t + out.length - 1) % out.length], out[t], out[(t + 1) % out.length]) > eps
          if (!convex) continue
          pieces[a] = out
          pieces.splice(b, 1)
          merged = true
          break search
        }
      }
    }
  }
  return pieces.map((ids) => ids.flatMap((i) => [pts[2 * i], pts[2 * i + 1]]))
}
