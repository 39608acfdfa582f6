/**
 * Circle–circle narrow phase. Pure kernel: numbers in, manifold out (layout in ./manifold.js).
 */
import { M_COUNT, M_NX, M_NY, M_POINTS, P_AAX, P_AAY, P_ABX, P_ABY, P_ID, P_SEP } from './manifold.js'

/**
 * Centre distances at or below this are treated as concentric: the direction B − A is then
 * dominated by round-off, so a fixed normal (0, 1) is used instead (deterministic, never NaN).
 * 1e-12 m is far below any body size the engine supports.
 */
const CONCENTRIC_DISTANCE = 1e-12

/**
 * Contact between circle A (centre ax, ay, radius ra) and circle B.
 * The normal is (B − A)/|B − A|; the surface points are A + ra·n and B − rb·n and the contact
 * point is their midpoint; separation = |B − A| − ra − rb.
 * @param {number} ax A's centre (world)
 * @param {number} ay
 * @param {number} ra A's radius, ≥ 0
 * @param {number} bx B's centre (world)
 * @param {number} by
 * @param {number} rb B's radius, ≥ 0
 * @param {number} margin speculative distance: report the point while separation < margin
 * @param {Float64Array} out manifold, overwritten
 * @returns {number} pointCount (0 or 1)
 */
export function collideCircles(ax, ay, ra, bx, by, rb, margin, out) {
  const dx = bx - ax
  const dy = by - ay
  const dist = Math.sqrt(dx * dx + dy * dy)
  let nx = 0
  let ny = 1
  if (dist > CONCENTRIC_DISTANCE) {
    nx = dx / dist
    ny = dy / dist
  }
  // projecting on n (rather than using dist) keeps the concentric case consistent with its normal
  const separation = dx * nx + dy * ny - ra - rb
  if (!(separation < margin)) {
    out[M_COUNT] = 0
    return 0
  }
  const px = 0.5 * (ax + ra * nx + bx - rb * nx)
  const py = 0.5 * (ay + ra * ny + by - rb * ny)
  out[M_COUNT] = 1
  out[M_NX] = nx
  out[M_NY] = ny
  // point 0 written here rather than by writePoint: detection calls this kernel directly and V8
  // inlines it there, but in a large caller its inlining budget may run out before the nested
  // writePoint, whose call would then box eight doubles per circle pair (issue 14)
  out[M_POINTS + P_AAX] = px - ax
  out[M_POINTS + P_AAY] = py - ay
  out[M_POINTS + P_ABX] = px - bx
  out[M_POINTS + P_ABY] = py - by
  out[M_POINTS + P_SEP] = separation
  out[M_POINTS + P_ID] = 0
  return 1
}
