/**
 * Ray casts against single shapes and point-in-shape tests: pure kernels (numbers in, numbers
 * out, no ECS), used by the world queries in src/query.js.
 *
 * A ray is p(t) = (ox, oy) + t·(dx, dy) for t in [0, maxFraction]; (dx, dy) is the whole
 * translation, not a unit vector, so t is the fraction of it (Box2D's convention). A hit
 * writes into out[0..3]: the fraction t, then the unit surface normal (nx, ny) pointing out of
 * the shape towards the ray's origin side; the hit point is p(t). Each kernel returns true on a
 * hit. A ray that starts inside a solid shape (or on its surface, moving inwards) does not hit
 * it, as in Box2D: a character standing in a sensor, or a probe started inside a wall, must not
 * report a zero-distance hit on that shape. A radius-0 capsule (a segment) has no inside: it is
 * hit from either side.
 *
 * Every kernel takes the shape's world pose as centre (x, y) and the cos/sin of its angle, and
 * the local geometry as the shape components store it (relative to the centre of mass).
 */

/** out[] slots of a ray hit. */
export const RAY_FRACTION = 0
export const RAY_NX = 1
export const RAY_NY = 2

/**
 * Ray against a disc of radius r at (cx, cy): the smaller root of |o + t·d − c|² = r².
 * @param {number} ox @param {number} oy @param {number} dx @param {number} dy
 * @param {number} maxFraction
 * @param {number} cx @param {number} cy @param {number} r
 * @param {Float64Array | number[]} out
 * @returns {boolean}
 */
export function raycastCircle(ox, oy, dx, dy, maxFraction, cx, cy, r, out) {
  const sx = ox - cx,
    sy = oy - cy
  const c = sx * sx + sy * sy - r * r
  if (c <= 0) return false // starts inside (or on the surface): no hit, see the header
  const a = dx * dx + dy * dy
  if (!(a > 0)) return false
  const b = sx * dx + sy * dy // half the linear coefficient
  if (b >= 0) return false // moving away from the centre, and outside
  const disc = b * b - a * c
  if (disc < 0) return false
  // t = (−b − √disc)/a, written as c/(−b + √disc) to avoid cancellation for grazing rays
  const t = c / (-b + Math.sqrt(disc))
  if (t > maxFraction) return false
  const hx = sx + t * dx,
    hy = sy + t * dy
  const len = Math.sqrt(hx * hx + hy * hy)
  out[RAY_FRACTION] = t
  out[RAY_NX] = hx / len
  out[RAY_NY] = hy / len
  return true
}

/**
 * Ray against a convex polygon (Cyrus–Beck clipping: the ray is clipped by every edge's
 * half-plane; it enters where the last entering plane is crossed). Vertices and outward normals
 * are local (relative to the centre, in the body frame) at verts/norms[2·off …].
 * @param {number} ox @param {number} oy @param {number} dx @param {number} dy
 * @param {number} maxFraction
 * @param {number} x @param {number} y @param {number} c @param {number} s  pose: centre, cos, sin
 * @param {Float64Array} verts @param {Float64Array} norms @param {number} off @param {number} count
 * @param {Float64Array | number[]} out
 * @returns {boolean}
 */
export function raycastPolygon(ox, oy, dx, dy, maxFraction, x, y, c, s, verts, norms, off, count, out) {
  // the ray in the body frame: rotate by −angle
  const rx = ox - x,
    ry = oy - y
  const lox = c * rx + s * ry,
    loy = -s * rx + c * ry
  const ldx = c * dx + s * dy,
    ldy = -s * dx + c * dy
  let lower = 0
  let upper = maxFraction
  let index = -1
  for (let i = 0; i < count; i++) {
    const k = 2 * (off + i)
    const nx = norms[k],
      ny = norms[k + 1]
    // plane n·(p − v) = 0; inside where n·(p − v) < 0
    const numerator = nx * (verts[k] - lox) + ny * (verts[k + 1] - loy)
    const denominator = nx * ldx + ny * ldy
    if (denominator === 0) {
      if (numerator < 0) return false // parallel to this edge and outside it
    } else if (denominator < 0 && numerator < lower * denominator) {
      // entering this half-plane later than any before
      lower = numerator / denominator
      index = i
    } else if (denominator > 0 && numerator < upper * denominator) {
      upper = numerator / denominator
    }
    if (upper < lower) return false
  }
  if (index < 0) return false // the origin is inside every half-plane: starts inside
  const k = 2 * (off + index)
  const nx = norms[k],
    ny = norms[k + 1]
  out[RAY_FRACTION] = lower
  out[RAY_NX] = c * nx - s * ny
  out[RAY_NY] = s * nx + c * ny
  return true
}

/**
 * Ray against a capsule (the segment p1–p2, local, swept by a disc of radius r): the nearest of
 * the two side faces (lines offset by ±r along the segment's normal, limited to the segment's
 * extent) and the two end discs. Radius 0: the segment itself, from either side.
 * @param {number} ox @param {number} oy @param {number} dx @param {number} dy
 * @param {number} maxFraction
 * @param {number} x @param {number} y @param {number} c @param {number} s  pose
 * @param {number} p1x @param {number} p1y @param {number} p2x @param {number} p2y @param {number} r
 * @param {Float64Array | number[]} out
 * @returns {boolean}
 */
export function raycastCapsule(ox, oy, dx, dy, maxFraction, x, y, c, s, p1x, p1y, p2x, p2y, r, out) {
  // world endpoints
  const ax = x + c * p1x - s * p1y,
    ay = y + s * p1x + c * p1y
  const bx = x + c * p2x - s * p2y,
    by = y + s * p2x + c * p2y
  const ex = bx - ax,
    ey = by - ay
  const len = Math.sqrt(ex * ex + ey * ey)
  const ux = ex / len,
    uy = ey / len
  // the origin in the segment's frame: u along the axis from a, v across it
  const qx = ox - ax,
    qy = oy - ay
  const qu = qx * ux + qy * uy,
    qv = -qx * uy + qy * ux
  const du = dx * ux + dy * uy,
    dv = -dx * uy + dy * ux
  if (r > 0) {
    // inside: closer to the core segment than r
    const cu = qu < 0 ? 0 : qu > len ? len : qu
    const wu = qu - cu
    if (wu * wu + qv * qv <= r * r) return false
  }
  let best = Infinity
  let bnx = 0,
    bny = 0
  // side faces v = +r (approached from v > r) and v = −r (from v < −r); for r = 0 the segment line
  if (dv !== 0) {
    const side = r > 0 ? (qv > 0 ? 1 : -1) : qv > 0 ? 1 : qv < 0 ? -1 : 0
    if (side !== 0 && side * dv < 0) {
      const t = (side * r - qv) / dv
      const hu = qu + t * du
      if (t >= 0 && t <= maxFraction && hu >= 0 && hu <= len) {
        best = t
        // normal +v or −v in world: v axis is (−uy, ux)
        bnx = -side * uy
        bny = side * ux
      }
    }
  }
  if (r > 0 && best === Infinity) {
    // the end caps: only when no side face was hit first (a side hit is always nearer, since
    // the discs lie inside the side slab only beyond the ends)
    const tmp = out
    if (raycastCircle(ox, oy, dx, dy, maxFraction, ax, ay, r, tmp) && tmp[RAY_FRACTION] < best) {
      best = tmp[RAY_FRACTION]
      bnx = tmp[RAY_NX]
      bny = tmp[RAY_NY]
    }
    if (raycastCircle(ox, oy, dx, dy, maxFraction, bx, by, r, tmp) && tmp[RAY_FRACTION] < best) {
      best = tmp[RAY_FRACTION]
      bnx = tmp[RAY_NX]
      bny = tmp[RAY_NY]
    }
  }
  if (best === Infinity) return false
  out[RAY_FRACTION] = best
  out[RAY_NX] = bnx
  out[RAY_NY] = bny
  return true
}

/**
 * Is (px, py) inside the disc (boundary included)?
 * @param {number} px @param {number} py @param {number} cx @param {number} cy @param {number} r
 */
export function pointInCircle(px, py, cx, cy, r) {
  const dx = px - cx,
    dy = py - cy
  return dx * dx + dy * dy <= r * r
}

/**
 * Is (px, py) inside the convex polygon (behind every edge's plane, boundary included)?
 * @param {number} px @param {number} py
 * @param {number} x @param {number} y @param {number} c @param {number} s
 * @param {Float64Array} verts @param {Float64Array} norms @param {number} off @param {number} count
 */
export function pointInPolygon(px, py, x, y, c, s, verts, norms, off, count) {
  const rx = px - x,
    ry = py - y
  const lx = c * rx + s * ry,
    ly = -s * rx + c * ry
  for (let i = 0; i < count; i++) {
    const k = 2 * (off + i)
    if (norms[k] * (lx - verts[k]) + norms[k + 1] * (ly - verts[k + 1]) > 0) return false
  }
  return true
}

/**
 * Is (px, py) within r of the capsule's core segment? A radius-0 segment contains no point.
 * @param {number} px @param {number} py
 * @param {number} x @param {number} y @param {number} c @param {number} s
 * @param {number} p1x @param {number} p1y @param {number} p2x @param {number} p2y @param {number} r
 */
export function pointInCapsule(px, py, x, y, c, s, p1x, p1y, p2x, p2y, r) {
  if (!(r > 0)) return false
  const ax = x + c * p1x - s * p1y,
    ay = y + s * p1x + c * p1y
  const ex = c * (p2x - p1x) - s * (p2y - p1y),
    ey = s * (p2x - p1x) + c * (p2y - p1y)
  const qx = px - ax,
    qy = py - ay
  const ee = ex * ex + ey * ey
  let t = (qx * ex + qy * ey) / ee
  t = t < 0 ? 0 : t > 1 ? 1 : t
  const wx = qx - t * ex,
    wy = qy - t * ey
  return wx * wx + wy * wy <= r * r
}

/**
 * Slab test: does the ray segment t in [0, maxFraction] meet the box? Returns the entry
 * fraction (0 when the origin is inside), or −1 when it misses. Used to cull with the boxes.
 * @param {number} ox @param {number} oy @param {number} dx @param {number} dy @param {number} maxFraction
 * @param {number} minX @param {number} minY @param {number} maxX @param {number} maxY
 */
export function raycastAABB(ox, oy, dx, dy, maxFraction, minX, minY, maxX, maxY) {
  let lo = 0
  let hi = maxFraction
  if (dx === 0) {
    if (ox < minX || ox > maxX) return -1
  } else {
    const inv = 1 / dx
    let t1 = (minX - ox) * inv,
      t2 = (maxX - ox) * inv
    if (t1 > t2) {
      const t = t1
      t1 = t2
      t2 = t
    }
    if (t1 > lo) lo = t1
    if (t2 < hi) hi = t2
    if (lo > hi) return -1
  }
  if (dy === 0) {
    if (oy < minY || oy > maxY) return -1
  } else {
    const inv = 1 / dy
    let t1 = (minY - oy) * inv,
      t2 = (maxY - oy) * inv
    if (t1 > t2) {
      const t = t1
      t1 = t2
      t2 = t
    }
    if (t1 > lo) lo = t1
    if (t2 < hi) hi = t2
    if (lo > hi) return -1
  }
  return lo
}
