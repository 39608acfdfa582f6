/**
 * Convex polygon against convex polygon: separating-axis test, reference/incident face selection
 * and incident-edge clipping, after Box2D v3's b2CollidePolygons. Pure kernel, no allocation.
 *
 * Outline:
 * 1. SAT on A's edge normals and on B's (for convex polygons the minimum translation distance
 *    is attained on one of these axes, so the largest separation found is exact when the
 *    polygons overlap, and a lower bound on the distance when they do not).
 * 2. Reference face = the best axis of A, unless B's is better by REFERENCE_FACE_TOLERANCE.
 *    Incident edge = the edge of the other polygon most anti-parallel to the reference normal.
 * 3. If the polygons are apart and the closest features of the two edges are two vertices, a
 *    single vertex–vertex contact with the true distance; otherwise clip the incident edge
 *    against the reference face's side planes and keep up to 2 points with separation < margin.
 *
 * Feature ids: (A's feature) << 8 | (B's feature), vertex k or edge k | ID_EDGE (see ./manifold.js).
 *
 * The kernel proper is collidePolygonsBlock, which reads the poses and margin from a pair block
 * (./manifold.js) so that no double is boxed on its calls; collidePolygons is the scalar form.
 */
import {
  clipEdges,
  createPairBlock,
  K_AC,
  K_AS,
  K_AX,
  K_AY,
  K_BC,
  K_BS,
  K_BX,
  K_BY,
  K_C,
  K_MARGIN,
  K_NX,
  K_NY,
  K_OUT,
  K_R1,
  K_R2,
  K_S,
  K_TX,
  K_TY,
  K_V11X,
  K_V11Y,
  K_V12X,
  K_V12Y,
  K_V21X,
  K_V21Y,
  K_V22X,
  K_V22Y,
  M_COUNT,
  M_POINTS,
  REFERENCE_FACE_TOLERANCE,
  segmentClosest,
  VERTEX_CONTACT_MIN_SEPARATION,
  vertexContact,
} from './manifold.js'

/**
 * Largest separation of polygon 2 from polygon 1 over polygon 1's edge normals
 * (Box2D's b2FindMaxSeparation). Polygon 1's normals and vertices are mapped into polygon 2's
 * local frame by rotation (c, s) and translation (tx, ty); polygon 2's vertices are used as stored,
 * so the cost is count1 transforms + count1·count2 dot products.
 *
 * Box path: a 4-gon whose normals 2, 3 are exactly the negatives of normals 0, 1 (every box made
 * by makeBox, and any parallelogram) has only 2 distinct axes, and one pass over polygon 2 per
 * axis yields both the min (for normal i) and the max (for normal i + 2) projection. Negation is
 * exact in IEEE arithmetic, so this returns bit-for-bit what the general loop would.
 *
 * Ties go to the lowest edge index (strict >), which keeps the choice deterministic.
 * @param {Float64Array} verts
 * @param {Float64Array} norms
 * @param {number} off1
 * @param {number} count1
 * @param {number} off2
 * @param {number} count2
 * @param {Float64Array} kb pair block: kb[K_C], kb[K_S] the rotation polygon-1 frame → polygon-2
 *   frame, kb[K_TX], kb[K_TY] the translation; receives the maximum separation at kb[K_OUT]
 * @param {Float64Array} out receives the best edge index at out[slot]
 * @param {number} slot scratch slot
 * @returns {void}
 */
function maxSeparation(verts, norms, off1, count1, off2, count2, kb, out, slot) {
  const c = kb[K_C],
    s = kb[K_S],
    tx = kb[K_TX],
    ty = kb[K_TY]
  const b1 = 2 * off1
  const b2 = 2 * off2
  const end2 = b2 + 2 * count2
  if (
    count1 === 4 &&
    norms[b1 + 4] === -norms[b1] &&
    norms[b1 + 5] === -norms[b1 + 1] &&
    norms[b1 + 6] === -norms[b1 + 2] &&
    norms[b1 + 7] === -norms[b1 + 3]
  ) {
    let s0 = 0
    let s1 = 0
    let s2 = 0
    let s3 = 0
    for (let i = 0; i < 2; i++) {
      const k = b1 + 2 * i
      const nx = c * norms[k] - s * norms[k + 1]
      const ny = s * norms[k] + c * norms[k + 1]
      let lo = Infinity
      let hi = -Infinity
      for (let j = b2; j < end2; j += 2) {
        const d = nx * verts[j] + ny * verts[j + 1]
        if (d < lo) lo = d
        if (d > hi) hi = d
      }
      // vertex i starts edge i, vertex i + 2 starts the opposite edge
      const px = c * verts[k] - s * verts[k + 1] + tx
      const py = s * verts[k] + c * verts[k + 1] + ty
      const qx = c * verts[k + 4] - s * verts[k + 5] + tx
      const qy = s * verts[k + 4] + c * verts[k + 5] + ty
      const near = lo - (nx * px + ny * py)
      const far = nx * qx + ny * qy - hi
      if (i === 0) {
        s0 = near
        s2 = far
      } else {
        s1 = near
        s3 = far
      }
    }
    let best = 0
    let sep = s0
    if (s1 > sep) {
      sep = s1
      best = 1
    }
    if (s2 > sep) {
      sep = s2
      best = 2
    }
    if (s3 > sep) {
      sep = s3
      best = 3
    }
    out[slot] = best
    kb[K_OUT] = sep
    return
  }

  let best = 0
  let sep = -Infinity
  for (let i = 0; i < count1; i++) {
    const k = b1 + 2 * i
    const nx = c * norms[k] - s * norms[k + 1]
    const ny = s * norms[k] + c * norms[k + 1]
    let lo = Infinity
    for (let j = b2; j < end2; j += 2) {
      const d = nx * verts[j] + ny * verts[j + 1]
      if (d < lo) lo = d
    }
    const px = c * verts[k] - s * verts[k + 1] + tx
    const py = s * verts[k] + c * verts[k + 1] + ty
    const si = lo - (nx * px + ny * py)
    if (si > sep) {
      sep = si
      best = i
    }
  }
  out[slot] = best
  kb[K_OUT] = sep
}

/**
 * Contact manifold between convex polygons A and B (vertex/normal pools shared): the scalar form
 * of collidePolygonsBlock, which it calls with the arguments written into a pair block.
 * @param {number} ax A's centre of mass (world)
 * @param {number} ay
 * @param {number} ac cos of A's angle
 * @param {number} as sin of A's angle
 * @param {number} offA A's first vertex index in the pools
 * @param {number} countA A's vertex count (3..16)
 * @param {number} bx B's centre of mass (world)
 * @param {number} by
 * @param {number} bc cos of B's angle
 * @param {number} bs sin of B's angle
 * @param {number} offB
 * @param {number} countB
 * @param {Float64Array} verts vertex pool (local, positive winding)
 * @param {Float64Array} norms outward unit normal pool
 * @param {number} margin speculative distance: points with separation < margin are reported
 * @param {Float64Array} out manifold, overwritten; normal points A → B
 * @param {Float64Array} [kb] pair block to work in (createPairBlock); a new one per call if omitted,
 *   so a caller in a loop passes its own
 * @returns {number} pointCount (0, 1 or 2)
 */
export function collidePolygons(
  ax,
  ay,
  ac,
  as,
  offA,
  countA,
  bx,
  by,
  bc,
  bs,
  offB,
  countB,
  verts,
  norms,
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
  kb[K_BC] = bc
  kb[K_BS] = bs
  kb[K_MARGIN] = margin
  return collidePolygonsBlock(kb, verts, norms, offA, countA, offB, countB, out)
}

/**
 * Contact manifold between convex polygons A and B, poses and margin read from the pair block
 * (K_AX … K_AS: A's centre of mass (world) and cos, sin of its angle; K_BX … K_BS: B's;
 * K_MARGIN: points with separation < margin are reported). The block's scratch slots are
 * overwritten.
 * @param {Float64Array} kb pair block
 * @param {Float64Array} verts vertex pool (local, positive winding)
 * @param {Float64Array} norms outward unit normal pool
 * @param {number} offA A's first vertex index in the pools
 * @param {number} countA A's vertex count (3..16)
 * @param {number} offB
 * @param {number} countB
 * @param {Float64Array} out manifold, overwritten; normal points A → B
 * @returns {number} pointCount (0, 1 or 2)
 */
export function collidePolygonsBlock(kb, verts, norms, offA, countA, offB, countB, out) {
  const ax = kb[K_AX],
    ay = kb[K_AY],
    ac = kb[K_AC],
    as = kb[K_AS]
  const bx = kb[K_BX],
    by = kb[K_BY],
    bc = kb[K_BC],
    bs = kb[K_BS]
  const margin = kb[K_MARGIN]
  // relative rotation B-frame → A-frame: R_Aᵀ·R_B; its inverse (c, −s) maps A-frame → B-frame
  const c = ac * bc + as * bs
  const s = ac * bs - as * bc
  const dx = bx - ax
  const dy = by - ay
  // B's origin in A's frame, and A's origin in B's frame
  const tBx = ac * dx + as * dy
  const tBy = -as * dx + ac * dy
  const tAx = -(bc * dx + bs * dy)
  const tAy = bs * dx - bc * dy

  const slotA = M_POINTS
  const slotB = M_POINTS + 1
  kb[K_C] = c
  kb[K_S] = -s
  kb[K_TX] = tAx
  kb[K_TY] = tAy
  maxSeparation(verts, norms, offA, countA, offB, countB, kb, out, slotA)
  const sepA = kb[K_OUT]
  if (!(sepA < margin)) {
    out[M_COUNT] = 0
    return 0
  }
  kb[K_S] = s
  kb[K_TX] = tBx
  kb[K_TY] = tBy
  maxSeparation(verts, norms, offB, countB, offA, countA, kb, out, slotB)
  const sepB = kb[K_OUT]
  if (!(sepB < margin)) {
    out[M_COUNT] = 0
    return 0
  }
  const flip = sepB > sepA + REFERENCE_FACE_TOLERANCE

  // Reference polygon R (edge e1), incident polygon I; (rc, rs, rtx, rty) maps I's frame into R's.
  const offR = flip ? offB : offA
  const countR = flip ? countB : countA
  const offI = flip ? offA : offB
  const countI = flip ? countA : countB
  const e1 = flip ? out[slotB] : out[slotA]
  const rc = c
  const rs = flip ? -s : s
  const rtx = flip ? tAx : tBx
  const rty = flip ? tAy : tBy

  const k11 = 2 * (offR + e1)
  const i12 = e1 + 1 < countR ? e1 + 1 : 0
  const k12 = 2 * (offR + i12)
  const nx = norms[k11]
  const ny = norms[k11 + 1]

  // incident edge: min dot of the reference normal (in I's frame: rotate by the inverse) with I's normals
  const inx = rc * nx + rs * ny
  const iny = -rs * nx + rc * ny
  let e2 = 0
  let minDot = Infinity
  for (let i = 0; i < countI; i++) {
    const k = 2 * (offI + i)
    const d = inx * norms[k] + iny * norms[k + 1]
    if (d < minDot) {
      minDot = d
      e2 = i
    }
  }
  const i22 = e2 + 1 < countI ? e2 + 1 : 0
  const k21 = 2 * (offI + e2)
  const k22 = 2 * (offI + i22)
  // reference edge (R's frame) and incident edge mapped into it, for the helpers
  kb[K_NX] = nx
  kb[K_NY] = ny
  kb[K_V11X] = verts[k11]
  kb[K_V11Y] = verts[k11 + 1]
  kb[K_V12X] = verts[k12]
  kb[K_V12Y] = verts[k12 + 1]
  kb[K_V21X] = rc * verts[k21] - rs * verts[k21 + 1] + rtx
  kb[K_V21Y] = rs * verts[k21] + rc * verts[k21 + 1] + rty
  kb[K_V22X] = rc * verts[k22] - rs * verts[k22 + 1] + rtx
  kb[K_V22Y] = rs * verts[k22] + rc * verts[k22 + 1] + rty
  kb[K_R1] = 0
  kb[K_R2] = 0
  // frame F of the reference polygon: its pose's first slot
  const fBase = flip ? K_BX : K_AX

  if (sepA > VERTEX_CONTACT_MIN_SEPARATION || sepB > VERTEX_CONTACT_MIN_SEPARATION) {
    // Apart: the face-projected separation underestimates the distance when two vertices are
    // closest (corner approaching corner); measure that case exactly.
    segmentClosest(kb, out, M_POINTS)
    const f1 = out[M_POINTS]
    const f2 = out[M_POINTS + 1]
    if ((f1 === 0 || f1 === 1) && (f2 === 0 || f2 === 1)) {
      const refIndex = f1 === 0 ? e1 : i12
      const incIndex = f2 === 0 ? e2 : i22
      const id = flip ? (incIndex << 8) | refIndex : (refIndex << 8) | incIndex
      return vertexContact(out, kb, flip, fBase, f1 === 0 ? K_V11X : K_V12X, f2 === 0 ? K_V21X : K_V22X, id)
    }
  }
  return clipEdges(out, kb, flip, fBase, e1, i12, e2, i22)
}
