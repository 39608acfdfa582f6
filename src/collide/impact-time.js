/**
 * Time of first contact under constant velocity, for the time-ordered impact resolver
 * (systems/resolve-impacts.js): a disc against a disc, and a disc against a convex polygon or a
 * capsule that moves without turning (a wall, a kinematic platform). Pure kernels: numbers in,
 * numbers out, no ECS.
 *
 * Each returns the time t in [0, tMax] at which the surfaces first touch while approaching and
 * writes the unit contact normal at that time into out[TOI_NX], out[TOI_NY]; or returns −1 when
 * they do not touch in the window. The wall kernels also write the separation of the closest
 * features now (negative: overlap) and their normal into out[TOI_SEP], out[TOI_SNX], out[TOI_SNY]. Shapes already touching (or overlapping) and approaching
 * along the normal of their closest features touch at t = 0; touching but separating (or
 * sliding) is no impact. The first contact of a disc of radius r with a convex shape is where
 * its centre enters the shape grown by r (the Minkowski sum: the faces pushed out by r, joined
 * by discs of radius r at the corners), so the time is the smallest over the pushed-out faces
 * (where the centre lands within the face's extent) and the corner discs: every other way into
 * the grown shape passes through one of those first (docs/physics.md, "Exact impacts").
 *
 * The wall kernels proper, impactTimeDiscPolygonBlock and impactTimeDiscCapsuleBlock, read their
 * doubles from an impact block (createImpactBlock) and write the time to out[TOI_T]: V8 boxes
 * every double passed to or returned from a function it does not inline, and the resolver's
 * calls with a dozen scalars each allocated 4 KB a step on the circles scene. The scalar forms
 * fill a block and call them.
 */

/** out[] slots: the normal at the time of impact; and (wall kernels) the separation and normal now */
export const TOI_NX = 0
export const TOI_NY = 1
export const TOI_SEP = 2
export const TOI_SNX = 3
export const TOI_SNY = 4
/** out[] slot of the block kernels' result: the time of impact, or −1 */
export const TOI_T = 5
/** the length an out array needs */
export const TOI_SIZE = 6

/** Impact block slots: the disc (centre, velocity relative to the wall, radius), the window, the wall's pose, and a capsule's segment and radius. */
export const I_OX = 0,
  I_OY = 1,
  I_VX = 2,
  I_VY = 3,
  I_R = 4,
  I_TMAX = 5,
  I_X = 6,
  I_Y = 7,
  I_C = 8,
  I_S = 9,
  I_P1X = 10,
  I_P1Y = 11,
  I_P2X = 12,
  I_P2Y = 13,
  I_RC = 14

/** An impact block: the wall kernels' inputs (I_* slots). */
export function createImpactBlock() {
  return new Float64Array(15)
}

/**
 * The inputs both wall kernels share into an impact block (the scalar forms' part; the resolver
 * writes them in its own loop, where a call with these doubles would box them).
 * @param {Float64Array} ib @param {number} ox @param {number} oy @param {number} vx @param {number} vy
 * @param {number} r @param {number} tMax @param {number} x @param {number} y @param {number} c @param {number} s
 */
function writeDiscAndWall(ib, ox, oy, vx, vy, r, tMax, x, y, c, s) {
  ib[I_OX] = ox
  ib[I_OY] = oy
  ib[I_VX] = vx
  ib[I_VY] = vy
  ib[I_R] = r
  ib[I_TMAX] = tMax
  ib[I_X] = x
  ib[I_Y] = y
  ib[I_C] = c
  ib[I_S] = s
}

/**
 * Two discs: relative position d = c_B − c_A, relative velocity v = v_B − v_A, radius sum R.
 * |d + v·t| = R is (v·v)t² + 2(d·v)t + (d·d − R²) = 0; the first contact is the smaller root.
 * The normal points from A to B.
 * @param {number} dx @param {number} dy @param {number} vx @param {number} vy
 * @param {number} R radius sum, m
 * @param {number} tMax s
 * @param {Float64Array} out
 * @returns {number}
 */
export function impactTimeDiscs(dx, dy, vx, vy, R, tMax, out) {
  const dv = dx * vx + dy * vy
  if (dv >= 0) return -1 // not approaching (the distance does not shrink)
  const dd = dx * dx + dy * dy
  const c = dd - R * R
  let t = 0
  if (c > 0) {
    const vv = vx * vx + vy * vy
    const disc = dv * dv - vv * c
    if (disc < 0) return -1 // the paths pass wide of each other
    // smaller root, written to avoid cancellation: t = c / (−dv + √disc)
    t = c / (-dv + Math.sqrt(disc))
    if (t > tMax) return -1
  }
  const nx = dx + vx * t,
    ny = dy + vy * t
  const len = Math.sqrt(nx * nx + ny * ny)
  if (len === 0) {
    // coincident centres: any direction is as good; take the approach direction
    const vl = Math.sqrt(vx * vx + vy * vy)
    out[TOI_NX] = -vx / vl
    out[TOI_NY] = -vy / vl
  } else {
    out[TOI_NX] = nx / len
    out[TOI_NY] = ny / len
  }
  return t
}

/**
 * Ray of the disc centre against a corner disc: the first t ≥ 0 with |o + v·t − q| = r, or −1.
 * @param {number} ox @param {number} oy @param {number} vx @param {number} vy
 * @param {number} qx @param {number} qy @param {number} r @param {number} tMax
 */
function cornerTime(ox, oy, vx, vy, qx, qy, r, tMax) {
  const dx = ox - qx,
    dy = oy - qy
  const dv = dx * vx + dy * vy
  if (dv >= 0) return -1
  const c = dx * dx + dy * dy - r * r
  if (c <= 0) return -1 // inside the corner disc already: the closest-feature test decides
  const vv = vx * vx + vy * vy
  const disc = dv * dv - vv * c
  if (disc < 0) return -1
  const t = c / (-dv + Math.sqrt(disc))
  return t <= tMax ? t : -1
}

/**
 * A disc (centre o, radius r, velocity v relative to the polygon) against a convex polygon
 * (pose x, y, cos c, sin s; local vertices and outward normals at verts/norms[2·off …], count
 * of them; `skin` its own rounding radius, 0 for a sharp polygon). The normal points from the
 * polygon to the disc.
 * @param {number} ox @param {number} oy @param {number} vx @param {number} vy @param {number} r
 * @param {number} tMax
 * @param {number} x @param {number} y @param {number} c @param {number} s
 * @param {Float64Array} verts @param {Float64Array} norms @param {number} off @param {number} count
 * @param {Float64Array} out length ≥ TOI_SIZE
 * @param {Float64Array} [ib] impact block to work in (createImpactBlock); a new one per call if omitted
 * @returns {number}
 */
export function impactTimeDiscPolygon(
  ox,
  oy,
  vx,
  vy,
  r,
  tMax,
  x,
  y,
  c,
  s,
  verts,
  norms,
  off,
  count,
  out,
  ib = createImpactBlock(),
) {
  writeDiscAndWall(ib, ox, oy, vx, vy, r, tMax, x, y, c, s)
  impactTimeDiscPolygonBlock(ib, verts, norms, off, count, out)
  return out[TOI_T]
}

/**
 * impactTimeDiscPolygon on an impact block (I_OX … I_S): the time goes to out[TOI_T].
 * @param {Float64Array} ib @param {Float64Array} verts @param {Float64Array} norms
 * @param {number} off @param {number} count @param {Float64Array} out length ≥ TOI_SIZE
 */
export function impactTimeDiscPolygonBlock(ib, verts, norms, off, count, out) {
  const ox = ib[I_OX],
    oy = ib[I_OY],
    vx = ib[I_VX],
    vy = ib[I_VY],
    r = ib[I_R],
    tMax = ib[I_TMAX],
    x = ib[I_X],
    y = ib[I_Y],
    c = ib[I_C],
    s = ib[I_S]
  // to the polygon's frame
  const rx = ox - x,
    ry = oy - y
  const lox = c * rx + s * ry,
    loy = -s * rx + c * ry
  const lvx = c * vx + s * vy,
    lvy = -s * vx + c * vy
  // closest feature now: the face of largest separation, or, outside it, the nearest point of
  // that face's segment or its neighbours' (convex: the nearest point lies on a face whose
  // plane separates)
  let best = -Infinity,
    bi = 0
  for (let i = 0; i < count; i++) {
    const k = 2 * (off + i)
    const sep = norms[k] * (lox - verts[k]) + norms[k + 1] * (loy - verts[k + 1])
    if (sep > best) {
      best = sep
      bi = i
    }
  }
  let nx = 0,
    ny = 0,
    dist = 0
  if (best <= 0) {
    // centre inside the polygon: the face of least penetration
    const k = 2 * (off + bi)
    nx = norms[k]
    ny = norms[k + 1]
    dist = best
  } else {
    dist = Infinity
    for (let i = 0; i < count; i++) {
      const k = 2 * (off + i),
        k2 = 2 * (off + (i + 1 === count ? 0 : i + 1))
      const ax = verts[k],
        ay = verts[k + 1]
      const ex = verts[k2] - ax,
        ey = verts[k2 + 1] - ay
      const ee = ex * ex + ey * ey
      let u = ee > 0 ? ((lox - ax) * ex + (loy - ay) * ey) / ee : 0
      u = u < 0 ? 0 : u > 1 ? 1 : u
      const px = lox - ax - u * ex,
        py = loy - ay - u * ey
      const d = Math.sqrt(px * px + py * py)
      if (d < dist) {
        dist = d
        if (d > 0) {
          nx = px / d
          ny = py / d
        } else {
          nx = norms[k]
          ny = norms[k + 1]
        }
      }
    }
  }
  out[TOI_SEP] = dist - r
  out[TOI_SNX] = c * nx - s * ny
  out[TOI_SNY] = s * nx + c * ny
  if (dist <= r) {
    // touching or overlapping now: an impact only if the disc moves into the polygon
    if (nx * lvx + ny * lvy >= 0) {
      out[TOI_T] = -1
      return
    }
    out[TOI_NX] = out[TOI_SNX]
    out[TOI_NY] = out[TOI_SNY]
    out[TOI_T] = 0
    return
  }
  let tBest = -1
  for (let i = 0; i < count; i++) {
    const k = 2 * (off + i),
      k2 = 2 * (off + (i + 1 === count ? 0 : i + 1))
    const fnx = norms[k],
      fny = norms[k + 1]
    const dn = fnx * lvx + fny * lvy
    if (dn < 0) {
      // the face pushed out by r: n·(o + v·t − a) = r
      const d0 = fnx * (lox - verts[k]) + fny * (loy - verts[k + 1]) - r
      if (d0 >= 0) {
        const t = -d0 / dn
        if (t <= tMax && (tBest < 0 || t < tBest)) {
          const ax = verts[k],
            ay = verts[k + 1]
          const ex = verts[k2] - ax,
            ey = verts[k2 + 1] - ay
          const u = (lox + lvx * t - ax) * ex + (loy + lvy * t - ay) * ey
          if (u >= 0 && u <= ex * ex + ey * ey) {
            tBest = t
            nx = fnx
            ny = fny
          }
        }
      }
    }
    const tc = cornerTime(lox, loy, lvx, lvy, verts[k], verts[k + 1], r, tMax)
    if (tc >= 0 && (tBest < 0 || tc < tBest)) {
      tBest = tc
      const px = lox + lvx * tc - verts[k],
        py = loy + lvy * tc - verts[k + 1]
      const d = Math.sqrt(px * px + py * py)
      nx = px / d
      ny = py / d
    }
  }
  if (tBest < 0) {
    out[TOI_T] = -1
    return
  }
  out[TOI_NX] = c * nx - s * ny
  out[TOI_NY] = s * nx + c * ny
  out[TOI_T] = tBest
}

/**
 * A disc (centre o, radius r, velocity v relative to the capsule) against a capsule that does
 * not turn (pose x, y, c, s; local segment p1–p2, radius rc). The grown shape is the segment
 * grown by r + rc: two faces and two corner discs. The normal points from the capsule to the disc.
 * @param {number} ox @param {number} oy @param {number} vx @param {number} vy @param {number} r
 * @param {number} tMax
 * @param {number} x @param {number} y @param {number} c @param {number} s
 * @param {number} p1x @param {number} p1y @param {number} p2x @param {number} p2y @param {number} rc
 * @param {Float64Array} out length ≥ TOI_SIZE
 * @param {Float64Array} [ib] impact block to work in (createImpactBlock); a new one per call if omitted
 * @returns {number}
 */
export function impactTimeDiscCapsule(
  ox,
  oy,
  vx,
  vy,
  r,
  tMax,
  x,
  y,
  c,
  s,
  p1x,
  p1y,
  p2x,
  p2y,
  rc,
  out,
  ib = createImpactBlock(),
) {
  writeDiscAndWall(ib, ox, oy, vx, vy, r, tMax, x, y, c, s)
  ib[I_P1X] = p1x
  ib[I_P1Y] = p1y
  ib[I_P2X] = p2x
  ib[I_P2Y] = p2y
  ib[I_RC] = rc
  impactTimeDiscCapsuleBlock(ib, out)
  return out[TOI_T]
}

/**
 * impactTimeDiscCapsule on an impact block (I_OX … I_RC): the time goes to out[TOI_T].
 * @param {Float64Array} ib @param {Float64Array} out length ≥ TOI_SIZE
 */
export function impactTimeDiscCapsuleBlock(ib, out) {
  const ox = ib[I_OX],
    oy = ib[I_OY],
    vx = ib[I_VX],
    vy = ib[I_VY],
    r = ib[I_R],
    tMax = ib[I_TMAX],
    x = ib[I_X],
    y = ib[I_Y],
    c = ib[I_C],
    s = ib[I_S],
    p1x = ib[I_P1X],
    p1y = ib[I_P1Y],
    p2x = ib[I_P2X],
    p2y = ib[I_P2Y],
    rc = ib[I_RC]
  const R = r + rc
  const rx = ox - x,
    ry = oy - y
  const lox = c * rx + s * ry,
    loy = -s * rx + c * ry
  const lvx = c * vx + s * vy,
    lvy = -s * vx + c * vy
  const ex = p2x - p1x,
    ey = p2y - p1y
  const ee = ex * ex + ey * ey
  // closest point of the segment now
  let u = ee > 0 ? ((lox - p1x) * ex + (loy - p1y) * ey) / ee : 0
  u = u < 0 ? 0 : u > 1 ? 1 : u
  let nx = lox - p1x - u * ex,
    ny = loy - p1y - u * ey
  const d = Math.sqrt(nx * nx + ny * ny)
  if (d > 0) {
    nx /= d
    ny /= d
  } else if (ee > 0) {
    // centre on the segment: push along the segment's normal
    const len = Math.sqrt(ee)
    nx = ey / len
    ny = -ex / len
  } else {
    nx = 0
    ny = -1
  }
  out[TOI_SEP] = d - R
  out[TOI_SNX] = c * nx - s * ny
  out[TOI_SNY] = s * nx + c * ny
  if (d <= R) {
    if (nx * lvx + ny * lvy >= 0) {
      out[TOI_T] = -1
      return
    }
    out[TOI_NX] = out[TOI_SNX]
    out[TOI_NY] = out[TOI_SNY]
    out[TOI_T] = 0
    return
  }
  let tBest = -1
  if (ee > 0) {
    const len = Math.sqrt(ee)
    // the two faces: normals ±(e_y, −e_x)/|e|
    for (let side = -1; side <= 1; side += 2) {
      const fnx = (side * ey) / len,
        fny = (-side * ex) / len
      const dn = fnx * lvx + fny * lvy
      if (dn >= 0) continue
      const d0 = fnx * (lox - p1x) + fny * (loy - p1y) - R
      if (d0 < 0) continue
      const t = -d0 / dn
      if (t > tMax || (tBest >= 0 && t >= tBest)) continue
      const w = (lox + lvx * t - p1x) * ex + (loy + lvy * t - p1y) * ey
      if (w < 0 || w > ee) continue
      tBest = t
      nx = fnx
      ny = fny
    }
  }
  for (let end = 0; end < 2; end++) {
    const qx = end === 0 ? p1x : p2x,
      qy = end === 0 ? p1y : p2y
    const tc = cornerTime(lox, loy, lvx, lvy, qx, qy, R, tMax)
    if (tc >= 0 && (tBest < 0 || tc < tBest)) {
      tBest = tc
      const px = lox + lvx * tc - qx,
        py = loy + lvy * tc - qy
      const dl = Math.sqrt(px * px + py * py)
      nx = px / dl
      ny = py / dl
    }
  }
  if (tBest < 0) {
    out[TOI_T] = -1
    return
  }
  out[TOI_NX] = c * nx - s * ny
  out[TOI_NY] = s * nx + c * ny
  out[TOI_T] = tBest
}
