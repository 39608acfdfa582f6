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
 *
 * Pair block: the kernels' inputs and scratch, a Float64Array(PAIR_BLOCK_SIZE) owned by the caller
 * (one per world's narrow phase, one per query cache; createPairBlock). The *Block kernels read
 * both poses, the margin and the shapes' doubles from it and pass doubles between their helpers
 * through it, so no double crosses a call boundary: V8 passes arguments and return values of a
 * function it does not inline as tagged values, and a double that is not a small integer is
 * boxed into a fresh 16-byte heap number on every such call. With scalar argument lists that was
 * ~40 boxes (~650 B) per polygon pair per step (issue 14; bench/split.js --alloc). Integers
 * (vertex offsets, counts, feature indices, slot numbers) stay arguments: V8 passes them unboxed.
 *   K_AX, K_AY, K_AC, K_AS   A's centre of mass (world) and cos, sin of its angle
 *   K_BX, K_BY, K_BC, K_BS   the same for B (A's four slots and B's are each x, y, cos, sin in
 *                            that order: the helpers take a frame as the index of its first slot)
 *   K_MARGIN                 speculative distance, m
 *   K_RA, K_A1X … K_A2Y      A's radius (circle, capsule) and capsule core endpoints (local)
 *   K_RB, K_B1X … K_B2Y      the same for B
 *   K_NX … K_PSEP            scratch of the kernels' helpers (reference normal and edges, radii,
 *                            a returned separation, a transform, a point to write), overwritten
 *                            by every call
 *   K_G1X … K_G2Y            a chain segment's ghost vertices (A's frame); K_E1X … K_CN, K_SKIP the
 *                            chain kernels' scratch, K_FAR their far gap (src/collide/chain.js)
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

export const K_AX = 0
export const K_AY = 1
export const K_AC = 2
export const K_AS = 3
export const K_BX = 4
export const K_BY = 5
export const K_BC = 6
export const K_BS = 7
export const K_MARGIN = 8
export const K_RA = 9
export const K_A1X = 10
export const K_A1Y = 11
export const K_A2X = 12
export const K_A2Y = 13
export const K_RB = 14
export const K_B1X = 15
export const K_B1Y = 16
export const K_B2X = 17
export const K_B2Y = 18
/** reference normal (frame F) for clipEdges */
export const K_NX = 19
export const K_NY = 20
/** reference edge v11 → v12 and incident edge v21 → v22 (frame F); segmentClosest's two segments */
export const K_V11X = 21
export const K_V11Y = 22
export const K_V12X = 23
export const K_V12Y = 24
export const K_V21X = 25
export const K_V21Y = 26
export const K_V22X = 27
export const K_V22Y = 28
/** reference and incident radius for clipEdges and vertexContact */
export const K_R1 = 29
export const K_R2 = 30
/** a helper's returned double (maxSeparation's separation, segmentClosest's squared distance) */
export const K_OUT = 31
/** a rotation (cos, sin) and translation handed to a helper */
export const K_C = 32
export const K_S = 33
export const K_TX = 34
export const K_TY = 35
/** a contact point (world) and its separation for writePoint */
export const K_PX = 36
export const K_PY = 37
export const K_PSEP = 38
/** a chain segment's ghost vertices (A's frame, local like K_A1X … K_A2Y: src/collide/chain.js) */
export const K_G1X = 39
export const K_G1Y = 40
export const K_G2X = 41
export const K_G2Y = 42
/** the chain kernels' scratch: the segment's unit edge and its neighbours' normals, a normal to
 * classify, then shape B's vertices and normals in A's frame (16 of each at most) */
export const K_E1X = 43
export const K_E1Y = 44
export const K_N0X = 45
export const K_N0Y = 46
export const K_N2X = 47
export const K_N2Y = 48
export const K_UX = 49
export const K_UY = 50
export const K_CV = 51
export const K_CN = 83
/** beyond this gap a chain segment collides as a plain one-sided segment (the world's
 * speculative distance, written by the narrow phase and the queries; default 4 linear slops) */
export const K_FAR = 115
/** a chain kernel's best separation when its neighbour's rules left the pair to the neighbour */
export const K_SKIP = 116
export const PAIR_BLOCK_SIZE = 117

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
 * @returns {Float64Array} pair block of PAIR_BLOCK_SIZE slots, zeroed but for K_FAR (layout in the module comment)
 */
export function createPairBlock() {
  const b = new Float64Array(PAIR_BLOCK_SIZE)
  b[K_FAR] = 4 * LINEAR_SLOP
  return b
}

/**
 * Write contact point `i` from its world position and separation, read from the pair block
 * (K_PX, K_PY, K_PSEP), with anchors relative to the block's centres of A (K_AX, K_AY) and B
 * (K_BX, K_BY). Every double comes through the block, so the call boxes nothing whether or not
 * V8 inlines it (in a large kernel its inlining budget can run out first).
 * @param {Float64Array} out manifold
 * @param {number} i point index 0 or 1
 * @param {Float64Array} kb pair block
 * @param {number} id feature key
 * @returns {void}
 */
export function writePoint(out, i, kb, id) {
  const px = kb[K_PX],
    py = kb[K_PY]
  const o = M_POINTS + M_POINT_STRIDE * i
  out[o + P_AAX] = px - kb[K_AX]
  out[o + P_AAY] = py - kb[K_AY]
  out[o + P_ABX] = px - kb[K_BX]
  out[o + P_ABY] = py - kb[K_BY]
  out[o + P_SEP] = kb[K_PSEP]
  out[o + P_ID] = id
}

/**
 * Swap the roles of A and B in a finished manifold: negate the normal and re-base the anchors.
 * Used when a kernel for (B, A) computes a (A, B) query.
 * @param {Float64Array} out manifold computed with A = old, B = new A
 * @param {Float64Array} kb pair block holding, from slot o: old A's centre (becomes B) x, y, then
 *   new A's centre (was B) x, y
 * @param {number} o first of the four slots
 * @returns {number} pointCount
 */
export function flipManifold(out, kb, o) {
  const oldAx = kb[o],
    oldAy = kb[o + 1],
    newAx = kb[o + 2],
    newAy = kb[o + 3]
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
 * with its degenerate-segment branches), read from the pair block's edge slots: p1 = K_V11,
 * q1 = K_V12, p2 = K_V21, q2 = K_V22. Writes the fractions f1 (along segment 1) and f2 into
 * out[o], out[o + 1] (both exactly 0 or 1 when an endpoint is closest, which callers test) and
 * the squared distance between the closest points into kb[K_OUT].
 * @param {Float64Array} kb pair block
 * @param {Float64Array} out scratch destination
 * @param {number} o offset of the two fractions
 * @returns {void}
 */
export function segmentClosest(kb, out, o) {
  const p1x = kb[K_V11X],
    p1y = kb[K_V11Y],
    q1x = kb[K_V12X],
    q1y = kb[K_V12Y]
  const p2x = kb[K_V21X],
    p2y = kb[K_V21Y],
    q2x = kb[K_V22X],
    q2y = kb[K_V22Y]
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
  // the clamps to [0, 1] are written out: a helper returning a double would box it if not inlined
  if (a <= eps) {
    if (e > eps) {
      const u = f / e
      t = u < 0 ? 0 : Math.min(u, 1)
    }
  } else {
    const c = d1x * rx + d1y * ry
    if (e <= eps) {
      const u = -c / a
      s = u < 0 ? 0 : Math.min(u, 1)
    } else {
      const b = d1x * d2x + d1y * d2y
      const denom = a * e - b * b
      // parallel segments (denom 0): any s works, take s = 0 and let the clamp on t fix it up
      if (denom > 0) {
        const u = (b * f - c * e) / denom
        s = u < 0 ? 0 : Math.min(u, 1)
      }
      t = (b * s + f) / e
      if (t < 0) {
        t = 0
        const u = -c / a
        s = u < 0 ? 0 : Math.min(u, 1)
      } else if (t > 1) {
        t = 1
        const u = (b - c) / a
        s = u < 0 ? 0 : Math.min(u, 1)
      }
    }
  }
  out[o] = s
  out[o + 1] = t
  const dx = p2x + t * d2x - (p1x + s * d1x)
  const dy = p2y + t * d2y - (p1y + s * d1y)
  kb[K_OUT] = dx * dx + dy * dy
}

/**
 * Single contact between a reference vertex p (rounded by r1 = kb[K_R1]) and an incident vertex q
 * (rounded by r2 = kb[K_R2]), both in a frame F whose world transform (x, y, cos, sin) is the
 * four block slots from fBase (K_AX: A's pose, K_BX: B's). The normal is (q − p)/|q − p| from
 * reference to incident, negated in the output when `flip` (reference = shape B). The margin
 * and the centres of A and B are the block's K_MARGIN, K_AX, K_AY, K_BX, K_BY.
 * @param {Float64Array} out manifold
 * @param {Float64Array} kb pair block
 * @param {boolean} flip reference shape is B
 * @param {number} fBase first slot of frame F's pose in kb
 * @param {number} pSlot slot of the reference vertex's x (y follows), frame F
 * @param {number} qSlot slot of the incident vertex's x (y follows), frame F
 * @param {number} id feature key
 * @returns {number} pointCount
 */
export function vertexContact(out, kb, flip, fBase, pSlot, qSlot, id) {
  const px = kb[pSlot],
    py = kb[pSlot + 1],
    qx = kb[qSlot],
    qy = kb[qSlot + 1]
  const r1 = kb[K_R1],
    r2 = kb[K_R2]
  const dx = qx - px
  const dy = qy - py
  const dist = Math.sqrt(dx * dx + dy * dy)
  const separation = dist - r1 - r2
  if (!(separation < kb[K_MARGIN]) || !(dist > 0)) {
    out[M_COUNT] = 0
    return 0
  }
  const fx = kb[fBase],
    fy = kb[fBase + 1],
    fc = kb[fBase + 2],
    fs = kb[fBase + 3]
  const nx = dx / dist
  const ny = dy / dist
  // midpoint of the surface points p + r1·n and q − r2·n
  const mx = 0.5 * (px + r1 * nx + qx - r2 * nx)
  const my = 0.5 * (py + r1 * ny + qy - r2 * ny)
  const sign = flip ? -1 : 1
  out[M_COUNT] = 1
  out[M_NX] = sign * (fc * nx - fs * ny)
  out[M_NY] = sign * (fs * nx + fc * ny)
  kb[K_PX] = fx + fc * mx - fs * my
  kb[K_PY] = fy + fs * mx + fc * my
  kb[K_PSEP] = separation
  writePoint(out, 0, kb, id)
  return 1
}

/**
 * Clip an incident edge v21→v22 against the side planes of a reference edge v11→v12 with outward
 * normal n (Sutherland–Hodgman on a segment, as in Box2D's b2ClipPolygons), all in a frame F whose
 * world transform is the four block slots from fBase (see vertexContact). The reference edge runs
 * along the tangent t = (−n.y, n.x); the incident edge, being the most anti-parallel one, runs
 * against it, so v21 is its "upper" end. Each kept point's separation is measured along n from the
 * reference face; the point written is the midpoint between the (radius-offset) surfaces. Points
 * with separation ≥ margin are dropped.
 *
 * Inputs in the pair block: n = K_NX, K_NY; the edges K_V11X … K_V22Y; reference radius K_R1
 * (capsule) or 0 and incident radius K_R2; the margin K_MARGIN; A's and B's centres.
 *
 * Deviation from b2ClipPolygons: if the incident edge lies wholly outside the reference edge's
 * side planes (possible only in degenerate near-miss configurations), Box2D extrapolates the
 * lerp; here the nearest incident vertex alone is kept, so no point ever lies off the incident edge.
 * @param {Float64Array} out manifold
 * @param {Float64Array} kb pair block
 * @param {boolean} flip reference shape is B (output normal = −n, id halves swapped)
 * @param {number} fBase first slot of frame F's pose in kb
 * @param {number} i11 reference vertex indices (for ids); i11 is also the reference edge index
 * @param {number} i12
 * @param {number} i21 incident vertex indices; i21 is also the incident edge index
 * @param {number} i22
 * @returns {number} pointCount
 */
export function clipEdges(out, kb, flip, fBase, i11, i12, i21, i22) {
  const nx = kb[K_NX],
    ny = kb[K_NY]
  const v11x = kb[K_V11X],
    v11y = kb[K_V11Y],
    v12x = kb[K_V12X],
    v12y = kb[K_V12Y]
  const v21x = kb[K_V21X],
    v21y = kb[K_V21Y],
    v22x = kb[K_V22X],
    v22y = kb[K_V22Y]
  const r1 = kb[K_R1],
    r2 = kb[K_R2]
  const margin = kb[K_MARGIN]
  const fx = kb[fBase],
    fy = kb[fBase + 1],
    fc = kb[fBase + 2],
    fs = kb[fBase + 3]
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
    kb[K_PX] = fx + fc * mx - fs * my
    kb[K_PY] = fy + fs * mx + fc * my
    kb[K_PSEP] = sepL - radius
    writePoint(out, count, kb, lowerId)
    count++
  }
  if (!single && sepU - radius < margin) {
    const k = 0.5 * (r1 - r2 - sepU)
    const mx = ux + k * nx
    const my = uy + k * ny
    kb[K_PX] = fx + fc * mx - fs * my
    kb[K_PY] = fy + fs * mx + fc * my
    kb[K_PSEP] = sepU - radius
    writePoint(out, count, kb, upperId)
    count++
  }
  out[M_COUNT] = count
  out[M_NX] = sign * (fc * nx - fs * ny)
  out[M_NY] = sign * (fs * nx + fc * ny)
  return count
}
