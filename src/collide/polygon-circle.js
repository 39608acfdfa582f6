/**
 * Convex polygon (A) against circle (B). Pure kernel, after Box2D's b2CollidePolygonAndCircle:
 * work in the polygon's local frame, find the face of maximum separation, then decide between
 * that face and its two end vertices by the circle centre's position along the face.
 * The kernel proper, collidePolygonCircleBlock, reads its doubles from a pair block (./manifold.js).
 */
import {
  createPairBlock,
  K_AC,
  K_AS,
  K_AX,
  K_AY,
  K_BX,
  K_BY,
  K_MARGIN,
  K_PSEP,
  K_PX,
  K_PY,
  K_RB,
  M_COUNT,
  M_NX,
  M_NY,
  writePoint,
} from './manifold.js'

/**
 * @param {number} ax polygon's centre of mass (world)
 * @param {number} ay
 * @param {number} ac cos of the polygon's angle
 * @param {number} as sin of the polygon's angle
 * @param {Float64Array} verts vertex pool, local to the centre of mass, positive winding
 * @param {Float64Array} norms outward unit normal pool, parallel to verts
 * @param {number} off first vertex index of the polygon in the pools
 * @param {number} count vertex count (3..16)
 * @param {number} bx circle centre (world)
 * @param {number} by
 * @param {number} rb circle radius, ≥ 0
 * @param {number} margin speculative distance: report the point while separation < margin
 * @param {Float64Array} out manifold, overwritten; normal points polygon → circle
 * @param {Float64Array} [kb] pair block to work in (createPairBlock); a new one per call if omitted
 * @returns {number} pointCount (0 or 1)
 */
export function collidePolygonCircle(
  ax,
  ay,
  ac,
  as,
  verts,
  norms,
  off,
  count,
  bx,
  by,
  rb,
  margin,
  out,
  kb = createPairBlock(),
) {
  kb[K_AX] = ax
  kb[K_AY] = ay
  kb[K_AC] = ac
  kb[K_AS] = as
  kb[K_BX] = bx
  kb[K_BY] = by
  kb[K_RB] = rb
  kb[K_MARGIN] = margin
  return collidePolygonCircleBlock(kb, verts, norms, off, count, out)
}

/**
 * collidePolygonCircle from a pair block: polygon A's pose K_AX … K_AS, circle B's centre
 * K_BX, K_BY and radius K_RB, K_MARGIN.
 * @param {Float64Array} kb pair block
 * @param {Float64Array} verts vertex pool, local to the centre of mass, positive winding
 * @param {Float64Array} norms outward unit normal pool, parallel to verts
 * @param {number} off first vertex index of the polygon in the pools
 * @param {number} count vertex count (3..16)
 * @param {Float64Array} out manifold, overwritten; normal points polygon → circle
 * @returns {number} pointCount (0 or 1)
 */
export function collidePolygonCircleBlock(kb, verts, norms, off, count, out) {
  const ax = kb[K_AX],
    ay = kb[K_AY],
    ac = kb[K_AC],
    as = kb[K_AS]
  const bx = kb[K_BX],
    by = kb[K_BY],
    rb = kb[K_RB]
  const margin = kb[K_MARGIN]
  // circle centre in the polygon's frame: R(angle)ᵀ·(b − a)
  const dx = bx - ax
  const dy = by - ay
  const cx = ac * dx + as * dy
  const cy = -as * dx + ac * dy

  // Face of maximum separation. For a centre outside the polygon this is the face adjacent to
  // the closest feature (the polygon lies inside every face's half-plane, so no face can report
  // more than the true distance, and the closest face/vertex's own face reports exactly it).
  let best = 0
  let separation = -Infinity
  for (let i = 0; i < count; i++) {
    const k = 2 * (off + i)
    const s = norms[k] * (cx - verts[k]) + norms[k + 1] * (cy - verts[k + 1])
    if (s > separation) {
      separation = s
      best = i
    }
  }
  if (!(separation - rb < margin)) {
    out[M_COUNT] = 0
    return 0
  }

  const k1 = 2 * (off + best)
  const k2 = 2 * (off + (best + 1 < count ? best + 1 : 0))
  const v1x = verts[k1]
  const v1y = verts[k1 + 1]
  const v2x = verts[k2]
  const v2y = verts[k2 + 1]
  // position of the centre along the face, measured from each end (barycentric, unnormalised)
  const u1 = (cx - v1x) * (v2x - v1x) + (cy - v1y) * (v2y - v1y)
  const u2 = (cx - v2x) * (v1x - v2x) + (cy - v2y) * (v1y - v2y)

  let nx = norms[k1]
  let ny = norms[k1 + 1]
  // surface point on A (local) and the separation
  let sx = 0
  let sy = 0
  // separation > 0 ⇔ the centre is outside the polygon; only then can a vertex be closest
  if (separation > 0 && (u1 < 0 || u2 < 0)) {
    const vx = u1 < 0 ? v1x : v2x
    const vy = u1 < 0 ? v1y : v2y
    const ex = cx - vx
    const ey = cy - vy
    const dist = Math.sqrt(ex * ex + ey * ey)
    // dist ≥ separation > 0, so the division is safe
    nx = ex / dist
    ny = ey / dist
    separation = dist - rb
    if (!(separation < margin)) {
      out[M_COUNT] = 0
      return 0
    }
    sx = vx
    sy = vy
  } else {
    // face region (the centre may be inside): project the centre onto the face line
    sx = cx - separation * nx
    sy = cy - separation * ny
    separation -= rb
  }
  // midpoint of A's surface point and the circle's deepest point c − rb·n
  const mx = 0.5 * (sx + cx - rb * nx)
  const my = 0.5 * (sy + cy - rb * ny)
  out[M_COUNT] = 1
  out[M_NX] = ac * nx - as * ny
  out[M_NY] = as * nx + ac * ny
  kb[K_PX] = ax + ac * mx - as * my
  kb[K_PY] = ay + as * mx + ac * my
  kb[K_PSEP] = separation
  writePoint(out, 0, kb, 0)
  return 1
}
