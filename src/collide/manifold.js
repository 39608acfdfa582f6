/**
 * Contact manifold layout shared by every narrow-phase kernel, plus the low-level builders the
 * kernels share (writing a point, clipping an incident edge against a reference edge, closest
 * points of two segments).
 *
 * A manifold is a Float64Array(MANIFOLD_SIZE) owned by the caller and overwritten by each call:
 *   out[M_COUNT]           pointCount: 0, 1 or 2
 *   out[M_NX], out[M_NY]   unit normal, world frame, pointing from shape A to shape B
 *   point i at base M_POINTS + M_POINT_STRIDE·i (i = 0, 1):
 *     P_AAX, P_AAY  anchorA = contact point − A's centre of mass (world-frame offset, not rotated)
 *     P_ABX, P_ABY  anchorB = contact point − B's centre of mass
 *     P_SEP         signed distance between the surfaces along the normal (< 0 = penetration)
 *     P_ID          feature key in [0, 65535], stable while the same features touch
 * The contact point is the midpoint between the two surface points, so A and B see the same
 * point and the position error is split evenly.
 *
 * Slots of points beyond pointCount hold garbage: kernels use them as scratch space (there is
 * no module-level scratch, see docs/architecture.md).
 */

import { LINEAR_SLOP } from '../math/tolerances.js'

export const MANIFOLD_SIZE = 15
export const M_COUNT = 0
export const M_NX = 1
export const M_NY = 2
export const M_POINTS = 3
export const M_POINT_STRIDE = 6
export const P_AAX = 0
export const P_AAY = 1
export const P_ABX = 2
export const P_ABY = 3
export const P_SEP = 4
export const P_ID = 5

/**
 * Box2D's linear slop (5 mm, src/math/tolerances.js): the penetration the solver tolerates at
 * rest. The kernels use it only as a yardstick for "nearly as good" decisions (reference-face
 * hysteresis, accepting a clipped capsule pair), never to change reported distances.
 */
export { LINEAR_SLOP }

/**
 * Hysteresis for the reference face: B's face is used only if it beats A's separation by more
 * than this (Box2D: 0.1 × linearSlop). Without it two nearly equal axes swap from frame to frame
 * under round-off and the contact ids (and warm starting) flip-flop. The cost is that the
 * reported separation may be up to this much deeper than the true minimum translation distance
 * in those near-tie cases.
 */
export const REFERENCE_FACE_TOLERANCE = 0.1 * LINEAR_SLOP

/**
 * When the SAT separation exceeds this, the closest features may be two vertices and the kernels
 * measure the true vertex–vertex distance instead of the face-projected one. Box2D uses
 * 0.1 × linearSlop because float32 cannot normalise a shorter vector reliably; with float64
 * coordinates (round-off ~1e-14 m at 100 m) 1 nm still gives a normal good to ~1e-5 rad, and a
 * smaller threshold means a smaller error in the clipped fallback (bounded by this value).
 */
export const VERTEX_CONTACT_MIN_SEPARATION = 1e-9

/**
 * Feature ids name the pair of features that produced a point, as (A's feature) << 8 | (B's
 * feature), where a feature is a vertex index k (0..15) or an edge index k | ID_EDGE (edge k runs
 * from vertex k to k + 1). A clipped point is "vertex of one shape against edge of the other";
 * a vertex–vertex contact has two vertex features. Because the key is written from A's and B's
 * point of view, not the reference/incident roles, it stays the same when the reference face
 * switches between A and B (which REFERENCE_FACE_TOLERANCE makes rare but cannot rule out), so
 * warm starting survives that switch. Always < 0x2000, so inside [0, 65535].
 */
export const ID_EDGE = 0x10

/**
 * @returns {Float64Array} zeroed manifold of MANIFOLD_SIZE slots
 */
export function createManifold() {
  return new Float64Array(MANIFOLD_SIZE)
}

/**
 * Write contact point `i` from its world position.
 * @param {Float64Array} out manifold
 * @param {number} i point index 0 or 1
 * @param {number} px contact point (world)
 * @param {number} py
 * @param {number} ax A's centre of mass (world)
 * @param {number} ay
 * @param {number} bx B's centre of mass (world)
 * @param {number} by
 * @param {number} separation metres
 * @param {number} id feature key
 * @returns {void}
 */
export function writePoint(out, i, px, py, ax, ay, bx, by, separation, id) {
  const o = M_POINTS + M_POINT_STRIDE * i
  out[o + P_AAX] = px - ax
  out[o + P_AAY] = py - ay
  out[o + P_ABX] = px - bx
  out[o + P_ABY] = py - by
  out[o + P_SEP] = separation
  out[o + P_ID] = id
}

/**
 * Swap the roles of A and B in a finished manifold: negate the normal and re-base the anchors.
 * Used when a kernel for (B, A) computes a (A, B) query.
 * @param {Float64Array} out manifold computed with A = old, B = new A
 * @param {number} oldAx old A's centre (becomes B)
 * @param {number} oldAy
 * @param {number} newAx new A's centre (was B)
 * @param {number} newAy
 * @returns {number} pointCount
 */
export function flipManifold(out, oldAx, oldAy, newAx, newAy) {
  const count = out[M_COUNT]
  out[M_NX] = -out[M_NX]
  out[M_NY] = -out[M_NY]
  for (let i = 0; i < count; i++) {
    const o = M_POINTS + M_POINT_STRIDE * i
    // point = oldA + anchorOld  ⇒  anchor to new A = anchorOld + (oldA − newA); anchor to new B
    // (= old A) is anchorOld itself.
    const aax = out[o + P_AAX]
    const aay = out[o + P_AAY]
    out[o + P_ABX] = aax
    out[o + P_ABY] = aay
    out[o + P_AAX] = aax + (oldAx - newAx)
    out[o + P_AAY] = aay + (oldAy - newAy)
  }
  return count
}

/**
 * Closest points of segments p1→q1 and p2→q2 (Ericson, Real-Time Collision Detection §5.1.9,
 * with its degenerate-segment branches). Writes the fractions f1 (along segment 1) and f2 into
 * out[o], out[o + 1]; both are exactly 0 or 1 when an endpoint is closest, which callers test.
 * @param {number} p1x
 * @param {number} p1y
 * @param {number} q1x
 * @param {number} q1y
 * @param {number} p2x
 * @param {number} p2y
 * @param {number} q2x
 * @param {number} q2y
 * @param {Float64Array} out scratch destination
 * @param {number} o offset of the two fractions
 * @returns {number} squared distance between the closest points
 */
export function segmentClosest(p1x, p1y, q1x, q1y, p2x, p2y, q2x, q2y, out, o) {
  const d1x = q1x - p1x
  const d1y = q1y - p1y
  const d2x = q2x - p2x
  const d2y = q2y - p2y
  const rx = p1x - p2x
  const ry = p1y - p2y
  const a = d1x * d1x + d1y * d1y
  const e = d2x * d2x + d2y * d2y
  const f = d2x * rx + d2y * ry
  let s = 0
  let t = 0
  // Squared lengths below this are points: (1e-12 m)² is far below any shape the engine keeps.
  const eps = 1e-24
  if (a <= eps) {
    if (e > eps) t = clamp01(f / e)
  } else {
    const c = d1x * rx + d1y * ry
    if (e <= eps) {
      s = clamp01(-c / a)
    } else {
      const b = d1x * d2x + d1y * d2y
      const denom = a * e - b * b
      // parallel segments (denom 0): any s works, take s = 0 and let the clamp on t fix it up
      s = denom > 0 ? clamp01((b * f - c * e) / denom) : 0
      t = (b * s + f) / e
      if (t < 0) {
        t = 0
        s = clamp01(-c / a)
      } else if (t > 1) {
        t = 1
        s = clamp01((b - c) / a)
      }
    }
  }
  out[o] = s
  out[o + 1] = t
  const dx = p2x + t * d2x - (p1x + s * d1x)
  const dy = p2y + t * d2y - (p1y + s * d1y)
  return dx * dx + dy * dy
}

/**
 * @param {number} x
 * @returns {number} x clamped to [0, 1]
 */
function clamp01(x) {
  return x < 0 ? 0 : Math.min(x, 1)
}

/**
 * Single contact between a reference vertex p (rounded by r1) and an incident vertex q (rounded
 * by r2), both in a frame F whose world transform is (fx, fy, fc, fs). The normal is (q − p)/|q − p|
 * from reference to incident, negated in the output when `flip` (reference = shape B).
 * @param {Float64Array} out manifold
 * @param {number} margin speculative distance
 * @param {boolean} flip reference shape is B
 * @param {number} fx frame origin (world)
 * @param {number} fy
 * @param {number} fc frame rotation cos
 * @param {number} fs frame rotation sin
 * @param {number} ax A's centre (world)
 * @param {number} ay
 * @param {number} bx B's centre (world)
 * @param {number} by
 * @param {number} px reference vertex (frame F)
 * @param {number} py
 * @param {number} qx incident vertex (frame F)
 * @param {number} qy
 * @param {number} r1 reference radius
 * @param {number} r2 incident radius
 * @param {number} id feature key
 * @returns {number} pointCount
 */
export function vertexContact(out, margin, flip, fx, fy, fc, fs, ax, ay, bx, by, px, py, qx, qy, r1, r2, id) {
  const dx = qx - px
  const dy = qy - py
  const dist = Math.sqrt(dx * dx + dy * dy)
  const separation = dist - r1 - r2
  if (!(separation < margin) || !(dist > 0)) {
    out[M_COUNT] = 0
    return 0
  }
  const nx = dx / dist
  const ny = dy / dist
  // midpoint of the surface points p + r1·n and q − r2·n
  const mx = 0.5 * (px + r1 * nx + qx - r2 * nx)
  const my = 0.5 * (py + r1 * ny + qy - r2 * ny)
  const sign = flip ? -1 : 1
  out[M_COUNT] = 1
  out[M_NX] = sign * (fc * nx - fs * ny)
  out[M_NY] = sign * (fs * nx + fc * ny)
  writePoint(out, 0, fx + fc * mx - fs * my, fy + fs * mx + fc * my, ax, ay, bx, by, separation, id)
  return 1
}

/**
 * Clip an incident edge v21→v22 against the side planes of a reference edge v11→v12 with outward
 * normal n (Sutherland–Hodgman on a segment, as in Box2D's b2ClipPolygons), all in a frame F with
 * world transform (fx, fy, fc, fs). The reference edge runs along the tangent t = (−n.y, n.x);
 * the incident edge, being the most anti-parallel one, runs against it, so v21 is its "upper" end.
 * Each kept point's separation is measured along n from the reference face; the point written is
 * the midpoint between the (radius-offset) surfaces. Points with separation ≥ margin are dropped.
 *
 * Deviation from b2ClipPolygons: if the incident edge lies wholly outside the reference edge's
 * side planes (possible only in degenerate near-miss configurations), Box2D extrapolates the
 * lerp; here the nearest incident vertex alone is kept, so no point ever lies off the incident edge.
 * @param {Float64Array} out manifold
 * @param {number} margin speculative distance
 * @param {boolean} flip reference shape is B (output normal = −n, id halves swapped)
 * @param {number} fx frame origin (world)
 * @param {number} fy
 * @param {number} fc frame rotation cos
 * @param {number} fs frame rotation sin
 * @param {number} ax A's centre (world)
 * @param {number} ay
 * @param {number} bx B's centre (world)
 * @param {number} by
 * @param {number} nx reference normal (frame F)
 * @param {number} ny
 * @param {number} v11x reference edge start (frame F)
 * @param {number} v11y
 * @param {number} v12x reference edge end
 * @param {number} v12y
 * @param {number} v21x incident edge start
 * @param {number} v21y
 * @param {number} v22x incident edge end
 * @param {number} v22y
 * @param {number} r1 reference radius (capsule) or 0
 * @param {number} r2 incident radius or 0
 * @param {number} i11 reference vertex indices (for ids); i11 is also the reference edge index
 * @param {number} i12
 * @param {number} i21 incident vertex indices; i21 is also the incident edge index
 * @param {number} i22
 * @returns {number} pointCount
 */
export function clipEdges(
  out,
  margin,
  flip,
  fx,
  fy,
  fc,
  fs,
  ax,
  ay,
  bx,
  by,
  nx,
  ny,
  v11x,
  v11y,
  v12x,
  v12y,
  v21x,
  v21y,
  v22x,
  v22y,
  r1,
  r2,
  i11,
  i12,
  i21,
  i22,
) {
  const tx = -ny
  const ty = nx
  const upper1 = (v12x - v11x) * tx + (v12y - v11y) * ty
  const upper2 = (v21x - v11x) * tx + (v21y - v11y) * ty
  const lower2 = (v22x - v11x) * tx + (v22y - v11y) * ty
  const sign = flip ? -1 : 1
  const refEdge = i11 | ID_EDGE
  const incEdge = i21 | ID_EDGE

  let lx = v22x
  let ly = v22y
  let ux = v21x
  let uy = v21y
  // features (reference, incident) of each point; unclipped = incident vertex on the reference face
  let lowerRef = refEdge
  let lowerInc = i22
  let upperRef = refEdge
  const upperInc = i21
  let single = false
  if (upper2 < 0) {
    // incident edge entirely before the reference edge's start plane: keep its upper end
    single = true
    lx = v21x
    ly = v21y
    lowerInc = i21
  } else if (lower2 > upper1) {
    // entirely beyond the end plane: keep its lower end
    single = true
  } else {
    // upper2 ≥ 0 > lower2 here (or the mirror case), so the span is > 0 and the fractions lie in [0, 1]
    if (lower2 < 0) {
      const f = -lower2 / (upper2 - lower2)
      lx = v22x + f * (v21x - v22x)
      ly = v22y + f * (v21y - v22y)
      // clipped by the side plane through reference vertex i11
      lowerRef = i11
      lowerInc = incEdge
    }
    if (upper2 > upper1) {
      const f = (upper1 - lower2) / (upper2 - lower2)
      ux = v22x + f * (v21x - v22x)
      uy = v22y + f * (v21y - v22y)
      upperRef = i12
    }
  }
  const lowerId = flip ? (lowerInc << 8) | lowerRef : (lowerRef << 8) | lowerInc
  const upperIncFeature = upperRef === refEdge ? upperInc : incEdge
  const upperId = flip ? (upperIncFeature << 8) | upperRef : (upperRef << 8) | upperIncFeature

  const radius = r1 + r2
  const sepL = (lx - v11x) * nx + (ly - v11y) * ny
  const sepU = (ux - v11x) * nx + (uy - v11y) * ny
  let count = 0
  if (sepL - radius < margin) {
    // move the core point to the midpoint of the two surfaces
    const k = 0.5 * (r1 - r2 - sepL)
    const mx = lx + k * nx
    const my = ly + k * ny
    writePoint(
      out,
      count,
      fx + fc * mx - fs * my,
      fy + fs * mx + fc * my,
      ax,
      ay,
      bx,
      by,
      sepL - radius,
      lowerId,
    )
    count++
  }
  if (!single && sepU - radius < margin) {
    const k = 0.5 * (r1 - r2 - sepU)
    const mx = ux + k * nx
    const my = uy + k * ny
    writePoint(
      out,
      count,
      fx + fc * mx - fs * my,
      fy + fs * mx + fc * my,
      ax,
      ay,
      bx,
      by,
      sepU - radius,
      upperId,
    )
    count++
  }
  out[M_COUNT] = count
  out[M_NX] = sign * (fc * nx - fs * ny)
  out[M_NY] = sign * (fs * nx + fc * ny)
  return count
}
