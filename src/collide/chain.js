/**
 * Chain segments against circles, polygons and capsules: one-sided segments that know their
 * neighbours (components/shape.js, "ChainSegment"), so that a body sliding across an inner vertex
 * of a chain meets one smooth surface instead of the corner every separate segment has there.
 *
 * The segment A runs p1 → p2 with unit edge e and normal n1 = (e.y, −e.x) (the free side; with
 * +y down, to the left of the direction of travel on screen). Its neighbours are known by their
 * far ends, the ghost vertices g1 (before p1) and g2 (after p2); the neighbours' normals n0 and n2
 * follow. A vertex is convex when the chain turns away from the free side there
 * (e0 × e1 ≥ 0.01, as Box2D's tolerance), concave or flat otherwise.
 *
 * What the segment admits (Box2D's "Gauss map" rule, https://box2d.org/posts/2020/06/ghost-collisions/):
 * a contact normal u leaning towards p1 (u·e ≤ 0) is this segment's if vertex 1 is convex and u
 * lies between n0 and n1 (admitted; beyond n0 it is the neighbour's: skipped); at a concave or
 * flat vertex only n1 itself is (u is snapped to n1: the neighbour's face has the rest). Likewise
 * at p2 with n2. So across a flat inner vertex both segments report their face normal n1 and
 * nothing else: a box's corner at the join sees no edge to catch on.
 *
 * Polygons and capsules (a capsule is its core, two vertices, rounded by its radius) go through
 * one separating-axis test over the axes the segment may own: its normal n1; the convex
 * neighbours' normals (if one of them separates most, the neighbour owns the contact and this
 * segment reports none); B's face normals that the segment admits; and the axes from each
 * segment end to each vertex of B (exact when the closest features are two vertices, as where a
 * capsule's cap meets a convex vertex; a skipped one that separates most is the neighbour's).
 * The manifold is then the reference face's (the segment's or B's) clipped against the incident
 * edge, or one vertex contact; a clipped pair whose edges do not overlap along the reference face
 * reports nothing (its neighbour's face holds the body). This is our own separating-axis form of
 * what b2CollideChainSegmentAndPolygon does with a distance query and the same classification.
 * Circles: the segment's closest point, with the neighbours' Voronoi regions left to them
 * (b2CollideChainSegmentAndCircle's rule).
 *
 * Far from the segment (a gap beyond K_FAR, the speculative distance) the neighbours' rules are
 * not applied: there the segment reports the contact a plain one-sided segment would (B's centre
 * in front). A fast body is then swept against every segment along its path, not only against
 * the one its start lies over (src/collision/speculative.js probes the pair along the path, and
 * near the meeting the neighbours' rules decide again): with the rules applied at every gap, a
 * disc at 125 m/s slanting down onto a chain met no segment whose region it started in and went
 * through. A far contact off the smooth surface cannot act as a ghost: the sweep keeps a
 * speculative contact beyond the speculative distance only where the shapes meet.
 *
 * One-sided: a body whose centre is behind the segment and behind each convex neighbour's line
 * (for a circle: behind the segment's line) is not collided at all; from the back a chain lets
 * everything through.
 *
 * All in A's frame (the segment's part frame), inputs and scratch in the pair block
 * (src/collide/manifold.js): A's pose K_AX … K_AS, its endpoints K_A1X … K_A2Y and ghosts
 * K_G1X … K_G2Y, B's pose K_BX … K_BS and radius K_RB (and capsule core K_B1X … K_B2Y), the
 * margin K_MARGIN. The normal written points from A (the chain) to B.
 */
import { collideCapsulePolygonBlock, collideCapsulesBlock } from './capsules.js'
import {
  clipEdges,
  K_A1X,
  K_A1Y,
  K_A2X,
  K_A2Y,
  K_AC,
  K_AS,
  K_AX,
  K_AY,
  K_B1X,
  K_B1Y,
  K_B2X,
  K_B2Y,
  K_BC,
  K_BS,
  K_BX,
  K_BY,
  K_CN,
  K_CV,
  K_E1X,
  K_E1Y,
  K_FAR,
  K_G1X,
  K_G1Y,
  K_G2X,
  K_G2Y,
  K_MARGIN,
  K_N0X,
  K_N0Y,
  K_N2X,
  K_N2Y,
  K_NX,
  K_NY,
  K_OUT,
  K_PSEP,
  K_PX,
  K_PY,
  K_R1,
  K_R2,
  K_RB,
  K_SKIP,
  K_UX,
  K_UY,
  K_V11X,
  K_V11Y,
  K_V12X,
  K_V12Y,
  K_V21X,
  K_V21Y,
  K_V22X,
  K_V22Y,
  M_COUNT,
  M_NX,
  M_NY,
  REFERENCE_FACE_TOLERANCE,
  vertexContact,
  writePoint,
} from './manifold.js'

/** e0 × e1 at or above this makes a vertex convex (Box2D's tolerance: about 0.6°) */
export const CHAIN_CONVEX_TOLERANCE = 0.01

/** sin of the angle by which a normal may lean past a convex neighbour's and still be admitted (Box2D's) */
const SIN_TOLERANCE = 0.01

const ADMIT = 0,
  SKIP = 1,
  SNAP = 2

/**
 * Classify the normal u = kb[K_UX], kb[K_UY] (A's frame) against the segment's neighbours (the
 * unit edge and neighbours' normals in the block, K_E1X … K_N2Y).
 * @param {Float64Array} kb @param {boolean} convex1 @param {boolean} convex2
 * @returns {number} ADMIT, SKIP or SNAP
 */
function classify(kb, convex1, convex2) {
  const ux = kb[K_UX],
    uy = kb[K_UY]
  if (ux * kb[K_E1X] + uy * kb[K_E1Y] <= 0) {
    // leaning towards p1
    if (!convex1) return SNAP
    return ux * kb[K_N0Y] - uy * kb[K_N0X] > SIN_TOLERANCE ? SKIP : ADMIT
  }
  if (!convex2) return SNAP
  return kb[K_N2X] * uy - kb[K_N2Y] * ux > SIN_TOLERANCE ? SKIP : ADMIT
}

/**
 * Chain segment A against circle B (centre K_BX, K_BY, radius K_RB).
 * @param {Float64Array} kb pair block
 * @param {Float64Array} out manifold
 * @returns {number} point count (0 or 1)
 */
export function collideChainCircleBlock(kb, out) {
  const ax = kb[K_AX],
    ay = kb[K_AY],
    c = kb[K_AC],
    s = kb[K_AS]
  // the circle's centre in A's frame
  const wx = kb[K_BX] - ax,
    wy = kb[K_BY] - ay
  const bx = c * wx + s * wy,
    by = -s * wx + c * wy
  const p1x = kb[K_A1X],
    p1y = kb[K_A1Y],
    p2x = kb[K_A2X],
    p2y = kb[K_A2Y]
  const ex = p2x - p1x,
    ey = p2y - p1y
  out[M_COUNT] = 0
  // one-sided: behind the segment's line, nothing
  if (ey * (bx - p1x) - ex * (by - p1y) < 0) return 0
  const u = ex * (p2x - bx) + ey * (p2y - by)
  const v = ex * (bx - p1x) + ey * (by - p1y)
  const ee = ex * ex + ey * ey
  // the closest point of the plain segment, and whether the gap to it is beyond K_FAR
  const f = v <= 0 ? 0 : u <= 0 ? 1 : v / ee
  const fx = bx - p1x - f * ex,
    fy = by - p1y - f * ey
  const r = kb[K_RB]
  const far = fx * fx + fy * fy > (r + kb[K_FAR]) * (r + kb[K_FAR])
  let qx = 0,
    qy = 0
  if (far) {
    qx = p1x + f * ex
    qy = p1y + f * ey
  } else if (v <= 0) {
    // before p1: the previous segment's, unless the centre is outside its span too
    if ((p1x - kb[K_G1X]) * (bx - p1x) + (p1y - kb[K_G1Y]) * (by - p1y) <= 0) return 0
    qx = p1x
    qy = p1y
  } else if (u <= 0) {
    if ((kb[K_G2X] - p2x) * (bx - p2x) + (kb[K_G2Y] - p2y) * (by - p2y) > 0) return 0
    qx = p2x
    qy = p2y
  } else {
    qx = (u * p1x + v * p2x) / ee
    qy = (u * p1y + v * p2y) / ee
  }
  const dx = bx - qx,
    dy = by - qy
  const d = Math.sqrt(dx * dx + dy * dy)
  const sep = d - r
  if (!(sep < kb[K_MARGIN])) return 0
  // the normal (A's frame): towards the centre, or the segment's own at a centre on the segment
  let nx = 0,
    ny = 0
  if (d > 1e-12) {
    nx = dx / d
    ny = dy / d
  } else {
    const L = Math.sqrt(ee)
    nx = ey / L
    ny = -ex / L
  }
  // midpoint of the segment's point and the circle's surface point
  const mx = qx + 0.5 * (d - r) * nx,
    my = qy + 0.5 * (d - r) * ny
  kb[K_PX] = ax + c * mx - s * my
  kb[K_PY] = ay + s * mx + c * my
  kb[K_PSEP] = sep
  writePoint(out, 0, kb, 0)
  out[M_COUNT] = 1
  out[M_NX] = c * nx - s * ny
  out[M_NY] = s * nx + c * ny
  return 1
}

/**
 * Chain segment A against convex polygon B (radius 0), its local vertices and outward normals in
 * the pools from index `start`.
 * @param {Float64Array} kb pair block
 * @param {Float64Array} verts @param {Float64Array} norms vertex and normal pools
 * @param {number} start @param {number} count
 * @param {Float64Array} out manifold
 * @returns {number} point count
 */
export function collideChainPolygonBlock(kb, verts, norms, start, count, out) {
  // B → A: rotation by (B's angle − A's angle), translation R_Aᵀ(x_B − x_A)
  const ac = kb[K_AC],
    as = kb[K_AS],
    bc = kb[K_BC],
    bs = kb[K_BS]
  const rc = ac * bc + as * bs,
    rs = ac * bs - as * bc
  const wx = kb[K_BX] - kb[K_AX],
    wy = kb[K_BY] - kb[K_AY]
  const tx = ac * wx + as * wy,
    ty = -as * wx + ac * wy
  for (let i = 0; i < count; i++) {
    const k = 2 * (start + i)
    const vx = verts[k],
      vy = verts[k + 1]
    kb[K_CV + 2 * i] = tx + rc * vx - rs * vy
    kb[K_CV + 2 * i + 1] = ty + rs * vx + rc * vy
    const nx = norms[k],
      ny = norms[k + 1]
    kb[K_CN + 2 * i] = rc * nx - rs * ny
    kb[K_CN + 2 * i + 1] = rs * nx + rc * ny
  }
  kb[K_RB] = 0
  const pc = chainHull(kb, count, out)
  // far, and left to a neighbour by its rules: the plain one-sided segment's contact
  if (pc > 0 || !(kb[K_SKIP] > kb[K_FAR])) return pc
  return collideCapsulePolygonBlock(kb, verts, norms, start, count, out)
}

/**
 * Chain segment A against capsule B (core K_B1X … K_B2Y in B's frame, radius K_RB): its core as a
 * two-vertex hull rounded by the radius.
 * @param {Float64Array} kb pair block
 * @param {Float64Array} out manifold
 * @returns {number} point count
 */
export function collideChainCapsuleBlock(kb, out) {
  const ac = kb[K_AC],
    as = kb[K_AS],
    bc = kb[K_BC],
    bs = kb[K_BS]
  const rc = ac * bc + as * bs,
    rs = ac * bs - as * bc
  const wx = kb[K_BX] - kb[K_AX],
    wy = kb[K_BY] - kb[K_AY]
  const tx = ac * wx + as * wy,
    ty = -as * wx + ac * wy
  const x1 = tx + rc * kb[K_B1X] - rs * kb[K_B1Y],
    y1 = ty + rs * kb[K_B1X] + rc * kb[K_B1Y]
  const x2 = tx + rc * kb[K_B2X] - rs * kb[K_B2Y],
    y2 = ty + rs * kb[K_B2X] + rc * kb[K_B2Y]
  kb[K_CV] = x1
  kb[K_CV + 1] = y1
  kb[K_CV + 2] = x2
  kb[K_CV + 3] = y2
  // the core's two sides: edge 0 runs 1 → 2 with normal (d.y, −d.x), edge 1 back with the opposite
  const dx = x2 - x1,
    dy = y2 - y1
  const L = Math.sqrt(dx * dx + dy * dy)
  kb[K_CN] = dy / L
  kb[K_CN + 1] = -dx / L
  kb[K_CN + 2] = -dy / L
  kb[K_CN + 3] = dx / L
  const pc = chainHull(kb, 2, out)
  if (pc > 0 || !(kb[K_SKIP] > kb[K_FAR])) return pc
  return collideCapsulesBlock(kb, out)
}

/**
 * The segment against B's hull of n vertices (K_CV, normals K_CN, A's frame) rounded by K_RB.
 * @param {Float64Array} kb @param {number} n @param {Float64Array} out
 * @returns {number} point count
 */
function chainHull(kb, n, out) {
  out[M_COUNT] = 0
  kb[K_SKIP] = -Infinity
  const p1x = kb[K_A1X],
    p1y = kb[K_A1Y],
    p2x = kb[K_A2X],
    p2y = kb[K_A2Y]
  const rB = kb[K_RB]
  const margin = kb[K_MARGIN]
  let ex = p2x - p1x,
    ey = p2y - p1y
  const L = Math.sqrt(ex * ex + ey * ey)
  ex /= L
  ey /= L
  const n1x = ey,
    n1y = -ex
  let e0x = p1x - kb[K_G1X],
    e0y = p1y - kb[K_G1Y]
  const l0 = Math.sqrt(e0x * e0x + e0y * e0y)
  e0x /= l0
  e0y /= l0
  let e2x = kb[K_G2X] - p2x,
    e2y = kb[K_G2Y] - p2y
  const l2 = Math.sqrt(e2x * e2x + e2y * e2y)
  e2x /= l2
  e2y /= l2
  const n0x = e0y,
    n0y = -e0x,
    n2x = e2y,
    n2y = -e2x
  const convex1 = e0x * ey - e0y * ex >= CHAIN_CONVEX_TOLERANCE
  const convex2 = ex * e2y - ey * e2x >= CHAIN_CONVEX_TOLERANCE
  kb[K_E1X] = ex
  kb[K_E1Y] = ey
  kb[K_N0X] = n0x
  kb[K_N0Y] = n0y
  kb[K_N2X] = n2x
  kb[K_N2Y] = n2y
  // one-sided: B's centre behind the segment and behind each convex neighbour's line
  const ac = kb[K_AC],
    as = kb[K_AS]
  const wx = kb[K_BX] - kb[K_AX],
    wy = kb[K_BY] - kb[K_AY]
  const cx = ac * wx + as * wy,
    cy = -as * wx + ac * wy
  if (
    n1x * (cx - p1x) + n1y * (cy - p1y) < 0 &&
    (!convex1 || n0x * (cx - p1x) + n0y * (cy - p1y) < 0) &&
    (!convex2 || n2x * (cx - p2x) + n2y * (cy - p2y) < 0)
  )
    return 0
  // the segment's normal: B's deepest vertex
  let s1 = Infinity,
    deep = 0
  for (let i = 0; i < n; i++) {
    const d = n1x * (kb[K_CV + 2 * i] - p1x) + n1y * (kb[K_CV + 2 * i + 1] - p1y)
    if (d < s1) {
      s1 = d
      deep = i
    }
  }
  s1 -= rB
  // a convex neighbour's normal that separates more than the segment's: the neighbour's contact
  let sn = -Infinity
  if (convex1 || convex2) {
    let s0 = Infinity,
      s2 = Infinity
    for (let i = 0; i < n; i++) {
      const vx = kb[K_CV + 2 * i],
        vy = kb[K_CV + 2 * i + 1]
      const d0 = n0x * (vx - p1x) + n0y * (vy - p1y)
      const d2 = n2x * (vx - p2x) + n2y * (vy - p2y)
      if (d0 < s0) s0 = d0
      if (d2 < s2) s2 = d2
    }
    if (convex1) sn = s0 - rB
    if (convex2 && s2 - rB > sn) sn = s2 - rB
  }
  // B's faces the segment admits (normal from A to B: −m)
  let sf = -Infinity,
    face = -1
  for (let j = 0; j < n; j++) {
    const mx = kb[K_CN + 2 * j],
      my = kb[K_CN + 2 * j + 1]
    kb[K_UX] = -mx
    kb[K_UY] = -my
    if (classify(kb, convex1, convex2) !== ADMIT) continue
    const vx = kb[K_CV + 2 * j],
      vy = kb[K_CV + 2 * j + 1]
    const d1 = mx * (p1x - vx) + my * (p1y - vy)
    const d2 = mx * (p2x - vx) + my * (p2y - vy)
    const d = (d1 < d2 ? d1 : d2) - rB
    if (d > sf) {
      sf = d
      face = j
    }
  }
  // vertex to vertex: each segment end to each vertex of B (its separation in K_OUT)
  const va = vertexAxes(kb, n, convex1, convex2)
  const sv = kb[K_OUT],
    vIdx = va < 0 ? -1 : (va >> 1) & 31,
    vEnd = va >> 6,
    vSkip = (va & 1) === 1
  // the axis that separates most: the segment's, unless another beats it (B's face and the
  // vertex axes by the reference-face tolerance, so near ties keep the same features)
  let best = s1,
    kind = 0 // 0 segment, 1 neighbour, 2 B's face, 3 vertex
  if (sn > best) {
    best = sn
    kind = 1
  }
  if (face >= 0 && sf > best + REFERENCE_FACE_TOLERANCE) {
    best = sf
    kind = 2
  }
  if (vIdx >= 0 && sv > best + REFERENCE_FACE_TOLERANCE) {
    best = sv
    kind = vSkip ? 1 : 3
  }
  if (!(best < margin)) return 0
  // from here a pair that reports nothing was left to a neighbour (by one of its rules below)
  kb[K_SKIP] = best
  if (kind === 1) return 0
  if (kind === 3) {
    kb[K_R1] = 0
    kb[K_R2] = rB
    return vertexContact(
      out,
      kb,
      false,
      K_AX,
      vEnd === 0 ? K_A1X : K_A2X,
      K_CV + 2 * vIdx,
      (vEnd << 8) | vIdx,
    )
  }
  if (kind === 2) return clipFace(kb, n, face, convex1, convex2, out)
  // the segment's face against B's incident edge: of the two at the deepest vertex, the one whose
  // normal is most anti-parallel to n1
  const prev = deep > 0 ? deep - 1 : n - 1
  const dPrev = n1x * kb[K_CN + 2 * prev] + n1y * kb[K_CN + 2 * prev + 1]
  const dDeep = n1x * kb[K_CN + 2 * deep] + n1y * kb[K_CN + 2 * deep + 1]
  const i21 = dPrev < dDeep ? prev : deep
  const i22 = i21 < n - 1 ? i21 + 1 : 0
  const v21x = kb[K_CV + 2 * i21],
    v21y = kb[K_CV + 2 * i21 + 1],
    v22x = kb[K_CV + 2 * i22],
    v22y = kb[K_CV + 2 * i22 + 1]
  // no overlap along the segment: the neighbour's face holds B
  const t1 = ex * (v21x - p1x) + ey * (v21y - p1y),
    t2 = ex * (v22x - p1x) + ey * (v22y - p1y)
  if ((t1 > t2 ? t1 : t2) < 0 || (t1 < t2 ? t1 : t2) > L) return 0
  kb[K_NX] = n1x
  kb[K_NY] = n1y
  kb[K_V11X] = p1x
  kb[K_V11Y] = p1y
  kb[K_V12X] = p2x
  kb[K_V12Y] = p2y
  kb[K_V21X] = v21x
  kb[K_V21Y] = v21y
  kb[K_V22X] = v22x
  kb[K_V22Y] = v22y
  kb[K_R1] = 0
  kb[K_R2] = rB
  return clipEdges(out, kb, false, K_AX, 0, 1, i21, i22)
}

/**
 * The axes from each segment end to each vertex of B's hull that the segment does not snap to its
 * own normal (chainHull's vertex-to-vertex candidates): the one that separates most, encoded as
 * (end << 6) | (vertex << 1) | skipped (its normal is a neighbour's), or −1 when there is none;
 * its separation in kb[K_OUT].
 * @param {Float64Array} kb @param {number} n @param {boolean} convex1 @param {boolean} convex2
 * @returns {number}
 */
function vertexAxes(kb, n, convex1, convex2) {
  const p1x = kb[K_A1X],
    p1y = kb[K_A1Y],
    p2x = kb[K_A2X],
    p2y = kb[K_A2Y]
  const rB = kb[K_RB]
  let sv = -Infinity,
    code = -1
  for (let k = 0; k < 2; k++) {
    const px = k === 0 ? p1x : p2x,
      py = k === 0 ? p1y : p2y
    for (let i = 0; i < n; i++) {
      let ux = kb[K_CV + 2 * i] - px,
        uy = kb[K_CV + 2 * i + 1] - py
      const d = Math.sqrt(ux * ux + uy * uy)
      if (!(d > 1e-9)) continue
      ux /= d
      uy /= d
      kb[K_UX] = ux
      kb[K_UY] = uy
      const cls = classify(kb, convex1, convex2)
      if (cls === SNAP) continue
      let lo = Infinity
      for (let q = 0; q < n; q++) {
        const t = ux * kb[K_CV + 2 * q] + uy * kb[K_CV + 2 * q + 1]
        if (t < lo) lo = t
      }
      const a1 = ux * p1x + uy * p1y,
        a2 = ux * p2x + uy * p2y
      const sep = lo - (a1 > a2 ? a1 : a2) - rB
      if (sep > sv) {
        sv = sep
        code = (k << 6) | (i << 1) | (cls === SKIP ? 1 : 0)
      }
    }
  }
  kb[K_OUT] = sv
  return code
}

/**
 * B's face `face` as the reference, the segment as the incident edge (chainHull's kind 2; the
 * segment, its unit edge and its neighbours' normals are read from the block).
 * @param {Float64Array} kb @param {number} n @param {number} face
 * @param {boolean} convex1 @param {boolean} convex2
 * @param {Float64Array} out
 * @returns {number} point count
 */
function clipFace(kb, n, face, convex1, convex2, out) {
  const p1x = kb[K_A1X],
    p1y = kb[K_A1Y],
    p2x = kb[K_A2X],
    p2y = kb[K_A2Y]
  const mx = kb[K_CN + 2 * face],
    my = kb[K_CN + 2 * face + 1]
  const f2 = face < n - 1 ? face + 1 : 0
  const v11x = kb[K_CV + 2 * face],
    v11y = kb[K_CV + 2 * face + 1],
    v12x = kb[K_CV + 2 * f2],
    v12y = kb[K_CV + 2 * f2 + 1]
  // the incident edge of the chain at the deeper end may be a convex neighbour's (more
  // anti-parallel to B's face than this segment): then the neighbour's contact
  const dn1 = mx * kb[K_E1Y] - my * kb[K_E1X]
  if (mx * (p1x - v11x) + my * (p1y - v11y) < mx * (p2x - v11x) + my * (p2y - v11y)) {
    if (convex1 && mx * kb[K_N0X] + my * kb[K_N0Y] < dn1) return 0
  } else if (convex2 && mx * kb[K_N2X] + my * kb[K_N2Y] < dn1) return 0
  const tx = -my,
    ty = mx
  const upper = tx * (v12x - v11x) + ty * (v12y - v11y)
  const a = tx * (p1x - v11x) + ty * (p1y - v11y),
    b = tx * (p2x - v11x) + ty * (p2y - v11y)
  if ((a > b ? a : b) < 0 || (a < b ? a : b) > upper) return 0
  kb[K_NX] = mx
  kb[K_NY] = my
  kb[K_V11X] = v11x
  kb[K_V11Y] = v11y
  kb[K_V12X] = v12x
  kb[K_V12Y] = v12y
  kb[K_V21X] = p1x
  kb[K_V21Y] = p1y
  kb[K_V22X] = p2x
  kb[K_V22Y] = p2y
  kb[K_R1] = kb[K_RB]
  kb[K_R2] = 0
  return clipEdges(out, kb, true, K_AX, face, f2, 0, 1)
}
