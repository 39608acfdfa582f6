/**
 * Capsule (segment core p1→p2 swept by a radius; radius 0 = plain segment) against circle,
 * convex polygon and capsule. Pure kernels, no allocation.
 *
 * A capsule's endpoints are local to its body's centre of mass and rotate with it, like polygon
 * vertices. Feature ids follow ./manifold.js: (A's feature) << 8 | (B's feature), with a capsule's
 * endpoints as vertices 0 (p1) and 1 (p2) and its core as edge 0 (p1→p2) or 1 (p2→p1) | ID_EDGE.
 * Capsule–circle contacts are single smooth points with id 0.
 *
 * Each kernel proper is a *Block function reading poses, shapes and margin from a pair block
 * (./manifold.js) so that no double is boxed on its calls; the scalar forms write the block.
 */
import {
  clipEdges,
  createPairBlock,
  flipManifold,
  ID_EDGE,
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
  K_C,
  K_MARGIN,
  K_NX,
  K_NY,
  K_OUT,
  K_PSEP,
  K_PX,
  K_PY,
  K_R1,
  K_R2,
  K_RA,
  K_RB,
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
  LINEAR_SLOP,
  M_COUNT,
  M_NX,
  M_NY,
  M_POINTS,
  REFERENCE_FACE_TOLERANCE,
  segmentClosest,
  VERTEX_CONTACT_MIN_SEPARATION,
  vertexContact,
  writePoint,
} from './manifold.js'
import { collidePolygonCircleBlock } from './polygon-circle.js'

/**
 * Segments shorter than this are treated as a point (the capsule is a circle): the direction
 * p2 − p1 would be round-off. Same scale as the concentric threshold in ./circles.js.
 */
const DEGENERATE_LENGTH = 1e-12

/**
 * Capsule A against circle B: closest point on A's core segment to B's centre, then the
 * circle–circle construction with radii ra and rb. If B's centre lies on the core, the normal
 * is the segment's own normal (e.y, −e.x)/|e| (world frame), or (0, 1) for a point-like capsule.
 * @param {number} ax capsule body's centre of mass (world)
 * @param {number} ay
 * @param {number} ac cos of the capsule body's angle
 * @param {number} as sin of the capsule body's angle
 * @param {number} p1x core endpoint 1 (local)
 * @param {number} p1y
 * @param {number} p2x core endpoint 2 (local)
 * @param {number} p2y
 * @param {number} ra capsule radius, ≥ 0
 * @param {number} bx circle centre (world)
 * @param {number} by
 * @param {number} rb circle radius, ≥ 0
 * @param {number} margin speculative distance
 * @param {Float64Array} out manifold, overwritten; normal points capsule → circle
 * @param {Float64Array} [kb] pair block to work in (createPairBlock); a new one per call if omitted
 * @returns {number} pointCount (0 or 1)
 */
export function collideCapsuleCircle(
  ax,
  ay,
  ac,
  as,
  p1x,
  p1y,
  p2x,
  p2y,
  ra,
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
  kb[K_A1X] = p1x
  kb[K_A1Y] = p1y
  kb[K_A2X] = p2x
  kb[K_A2Y] = p2y
  kb[K_RA] = ra
  kb[K_BX] = bx
  kb[K_BY] = by
  kb[K_RB] = rb
  kb[K_MARGIN] = margin
  return collideCapsuleCircleBlock(kb, out)
}

/**
 * collideCapsuleCircle from a pair block: capsule A's pose K_AX … K_AS, core K_A1X … K_A2Y and
 * radius K_RA; circle B's centre K_BX, K_BY and radius K_RB; K_MARGIN.
 * @param {Float64Array} kb pair block
 * @param {Float64Array} out manifold, overwritten; normal points capsule → circle
 * @returns {number} pointCount (0 or 1)
 */
export function collideCapsuleCircleBlock(kb, out) {
  const ax = kb[K_AX],
    ay = kb[K_AY],
    ac = kb[K_AC],
    as = kb[K_AS]
  const p1x = kb[K_A1X],
    p1y = kb[K_A1Y],
    p2x = kb[K_A2X],
    p2y = kb[K_A2Y],
    ra = kb[K_RA]
  const bx = kb[K_BX],
    by = kb[K_BY],
    rb = kb[K_RB]
  const margin = kb[K_MARGIN]
  // endpoints in world frame
  const w1x = ax + ac * p1x - as * p1y
  const w1y = ay + as * p1x + ac * p1y
  const ex = ac * (p2x - p1x) - as * (p2y - p1y)
  const ey = as * (p2x - p1x) + ac * (p2y - p1y)
  const ee = ex * ex + ey * ey
  // closest point w1 + t·e on the core, t clamped to [0, 1]
  let t = ee > 0 ? ((bx - w1x) * ex + (by - w1y) * ey) / ee : 0
  t = t < 0 ? 0 : Math.min(t, 1)
  const qx = w1x + t * ex
  const qy = w1y + t * ey
  const dx = bx - qx
  const dy = by - qy
  const dist = Math.sqrt(dx * dx + dy * dy)
  let nx = 0
  let ny = 1
  if (dist > DEGENERATE_LENGTH) {
    nx = dx / dist
    ny = dy / dist
  } else if (ee > DEGENERATE_LENGTH * DEGENERATE_LENGTH) {
    const len = Math.sqrt(ee)
    nx = ey / len
    ny = -ex / len
  }
  const separation = dx * nx + dy * ny - ra - rb
  if (!(separation < margin)) {
    out[M_COUNT] = 0
    return 0
  }
  out[M_COUNT] = 1
  out[M_NX] = nx
  out[M_NY] = ny
  kb[K_PX] = 0.5 * (qx + ra * nx + bx - rb * nx)
  kb[K_PY] = 0.5 * (qy + ra * ny + by - rb * ny)
  kb[K_PSEP] = separation
  writePoint(out, 0, kb, 0)
  return 1
}

/**
 * Capsule A against convex polygon B. The capsule is treated as a 2-vertex polygon with radius
 * (Box2D's b2MakeCapsule: edge 0 = p1→p2 with normal n, edge 1 = p2→p1 with normal −n) and run
 * through the same SAT, reference-face choice, vertex–vertex check and clipping as
 * collidePolygons, with the radius subtracted from every separation. The Minkowski difference of
 * a segment and a convex polygon has exactly these face normals, so the SAT depth is exact when
 * the cores overlap. Clipping gives 2 points when a box lies flat on the capsule (or vice versa),
 * so boxes rest on capsule walls without rocking. Everything is computed in B's local frame.
 * @param {number} ax capsule body's centre of mass (world)
 * @param {number} ay
 * @param {number} ac
 * @param {number} as
 * @param {number} p1x core endpoint 1 (local)
 * @param {number} p1y
 * @param {number} p2x core endpoint 2 (local)
 * @param {number} p2y
 * @param {number} ra capsule radius, ≥ 0
 * @param {number} bx polygon's centre of mass (world)
 * @param {number} by
 * @param {number} bc
 * @param {number} bs
 * @param {number} offB polygon's first vertex index in the pools
 * @param {number} countB polygon's vertex count
 * @param {Float64Array} verts vertex pool
 * @param {Float64Array} norms normal pool
 * @param {number} margin speculative distance
 * @param {Float64Array} out manifold, overwritten; normal points capsule → polygon
 * @param {Float64Array} [kb] pair block to work in (createPairBlock); a new one per call if omitted
 * @returns {number} pointCount (0, 1 or 2)
 */
export function collideCapsulePolygon(
  ax,
  ay,
  ac,
  as,
  p1x,
  p1y,
  p2x,
  p2y,
  ra,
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
  kb[K_A1X] = p1x
  kb[K_A1Y] = p1y
  kb[K_A2X] = p2x
  kb[K_A2Y] = p2y
  kb[K_RA] = ra
  kb[K_BX] = bx
  kb[K_BY] = by
  kb[K_BC] = bc
  kb[K_BS] = bs
  kb[K_MARGIN] = margin
  return collideCapsulePolygonBlock(kb, verts, norms, offB, countB, out)
}

/**
 * collideCapsulePolygon from a pair block: capsule A's pose K_AX … K_AS, core K_A1X … K_A2Y and
 * radius K_RA; polygon B's pose K_BX … K_BS; K_MARGIN. The block's other slots are overwritten.
 * @param {Float64Array} kb pair block
 * @param {Float64Array} verts vertex pool
 * @param {Float64Array} norms normal pool
 * @param {number} offB polygon's first vertex index in the pools
 * @param {number} countB polygon's vertex count
 * @param {Float64Array} out manifold, overwritten; normal points capsule → polygon
 * @returns {number} pointCount (0, 1 or 2)
 */
export function collideCapsulePolygonBlock(kb, verts, norms, offB, countB, out) {
  const ax = kb[K_AX],
    ay = kb[K_AY],
    ac = kb[K_AC],
    as = kb[K_AS]
  const p1x = kb[K_A1X],
    p1y = kb[K_A1Y],
    p2x = kb[K_A2X],
    p2y = kb[K_A2Y],
    ra = kb[K_RA]
  const bx = kb[K_BX],
    by = kb[K_BY],
    bc = kb[K_BC],
    bs = kb[K_BS]
  const margin = kb[K_MARGIN]
  // capsule frame → B frame: rotation R_Bᵀ·R_A, translation R_Bᵀ·(a − b)
  const c = bc * ac + bs * as
  const s = bc * as - bs * ac
  const dx = ax - bx
  const dy = ay - by
  const tx = bc * dx + bs * dy
  const ty = -bs * dx + bc * dy
  const q1x = c * p1x - s * p1y + tx
  const q1y = s * p1x + c * p1y + ty
  const q2x = c * p2x - s * p2y + tx
  const q2y = s * p2x + c * p2y + ty
  const ex = q2x - q1x
  const ey = q2y - q1y
  const len = Math.sqrt(ex * ex + ey * ey)
  if (!(len > DEGENERATE_LENGTH)) {
    // point-like core: a circle of radius ra at p1, solved as polygon–circle with roles swapped
    const wx = ax + ac * p1x - as * p1y
    const wy = ay + as * p1x + ac * p1y
    // the block becomes the swapped pair: A = the polygon, B = the circle (margin kept)
    kb[K_C] = bx
    kb[K_S] = by
    kb[K_TX] = ax
    kb[K_TY] = ay
    kb[K_AX] = bx
    kb[K_AY] = by
    kb[K_AC] = bc
    kb[K_AS] = bs
    kb[K_BX] = wx
    kb[K_BY] = wy
    kb[K_RB] = ra
    collidePolygonCircleBlock(kb, verts, norms, offB, countB, out)
    return flipManifold(out, kb, K_C)
  }
  // capsule edge 0 normal (edge 1 has the opposite one)
  const cnx = ey / len
  const cny = -ex / len

  // SAT on the capsule's two normals: one pass gives min and max of B's projections
  let lo = Infinity
  let hi = -Infinity
  const b0 = 2 * offB
  const end = b0 + 2 * countB
  for (let j = b0; j < end; j += 2) {
    const d = cnx * (verts[j] - q1x) + cny * (verts[j + 1] - q1y)
    if (d < lo) lo = d
    if (d > hi) hi = d
  }
  // edge 0 (normal n, through q1): lo; edge 1 (normal −n, through q2 which is on the same line): −hi
  const edgeA = -hi > lo ? 1 : 0
  const sepA = (edgeA === 0 ? lo : -hi) - ra
  if (!(sepA < margin)) {
    out[M_COUNT] = 0
    return 0
  }

  // SAT on B's normals: the capsule's support along −n_i is one of its two core endpoints
  let edgeB = 0
  let sepB = -Infinity
  for (let i = 0; i < countB; i++) {
    const k = b0 + 2 * i
    const nx = norms[k]
    const ny = norms[k + 1]
    const d1 = nx * (q1x - verts[k]) + ny * (q1y - verts[k + 1])
    const d2 = nx * (q2x - verts[k]) + ny * (q2y - verts[k + 1])
    const si = Math.min(d1, d2)
    if (si > sepB) {
      sepB = si
      edgeB = i
    }
  }
  sepB -= ra
  if (!(sepB < margin)) {
    out[M_COUNT] = 0
    return 0
  }
  const flip = sepB > sepA + REFERENCE_FACE_TOLERANCE

  // Reference edge (v11 → v12, normal n) and incident edge (v21 → v22), all in B's frame.
  let nx = 0
  let ny = 0
  let v11x = 0
  let v11y = 0
  let v12x = 0
  let v12y = 0
  let v21x = 0
  let v21y = 0
  let v22x = 0
  let v22y = 0
  let i11 = 0
  let i12 = 0
  let i21 = 0
  let i22 = 0
  let r1 = 0
  let r2 = 0
  if (!flip) {
    // reference = capsule edge edgeA; incident = B's edge most anti-parallel to it
    nx = edgeA === 0 ? cnx : -cnx
    ny = edgeA === 0 ? cny : -cny
    v11x = edgeA === 0 ? q1x : q2x
    v11y = edgeA === 0 ? q1y : q2y
    v12x = edgeA === 0 ? q2x : q1x
    v12y = edgeA === 0 ? q2y : q1y
    i11 = edgeA
    i12 = 1 - edgeA
    let minDot = Infinity
    for (let i = 0; i < countB; i++) {
      const k = b0 + 2 * i
      const d = nx * norms[k] + ny * norms[k + 1]
      if (d < minDot) {
        minDot = d
        i21 = i
      }
    }
    i22 = i21 + 1 < countB ? i21 + 1 : 0
    v21x = verts[b0 + 2 * i21]
    v21y = verts[b0 + 2 * i21 + 1]
    v22x = verts[b0 + 2 * i22]
    v22y = verts[b0 + 2 * i22 + 1]
    r1 = ra
  } else {
    // reference = B's edge edgeB; incident = the capsule edge facing it (edge 0 if n·n_B < 0)
    i11 = edgeB
    i12 = edgeB + 1 < countB ? edgeB + 1 : 0
    nx = norms[b0 + 2 * i11]
    ny = norms[b0 + 2 * i11 + 1]
    v11x = verts[b0 + 2 * i11]
    v11y = verts[b0 + 2 * i11 + 1]
    v12x = verts[b0 + 2 * i12]
    v12y = verts[b0 + 2 * i12 + 1]
    const inc = cnx * nx + cny * ny <= -(cnx * nx + cny * ny) ? 0 : 1
    i21 = inc
    i22 = 1 - inc
    v21x = inc === 0 ? q1x : q2x
    v21y = inc === 0 ? q1y : q2y
    v22x = inc === 0 ? q2x : q1x
    v22y = inc === 0 ? q2y : q1y
    r2 = ra
  }

  kb[K_NX] = nx
  kb[K_NY] = ny
  kb[K_V11X] = v11x
  kb[K_V11Y] = v11y
  kb[K_V12X] = v12x
  kb[K_V12Y] = v12y
  kb[K_V21X] = v21x
  kb[K_V21Y] = v21y
  kb[K_V22X] = v22x
  kb[K_V22Y] = v22y
  kb[K_R1] = r1
  kb[K_R2] = r2
  if (sepA + ra > VERTEX_CONTACT_MIN_SEPARATION || sepB + ra > VERTEX_CONTACT_MIN_SEPARATION) {
    // cores apart: check for a vertex–vertex (capsule end against polygon corner) closest pair
    segmentClosest(kb, out, M_POINTS)
    const f1 = out[M_POINTS]
    const f2 = out[M_POINTS + 1]
    if ((f1 === 0 || f1 === 1) && (f2 === 0 || f2 === 1)) {
      const refV = f1 === 0 ? i11 : i12
      const incV = f2 === 0 ? i21 : i22
      const id = flip ? (incV << 8) | refV : (refV << 8) | incV
      // everything is in B's frame
      return vertexContact(out, kb, flip, K_BX, f1 === 0 ? K_V11X : K_V12X, f2 === 0 ? K_V21X : K_V22X, id)
    }
  }
  // normal n points reference → incident; the capsule is A, so flip ⇔ reference is the polygon
  return clipEdges(out, kb, flip, K_BX, i11, i12, i21, i22)
}

/**
 * Capsule A against capsule B (either may be a plain segment), after Box2D v3's b2CollideCapsules:
 * closest points of the two cores (Ericson §5.1.9). When each core projects onto the other
 * (roughly parallel, overlapping side by side) try two points: the core with the larger
 * separation along its own normal is the reference (A unless B wins by REFERENCE_FACE_TOLERANCE),
 * the other core is clipped to its extent, and the pair is accepted if one clipped point is
 * within LINEAR_SLOP of the true closest distance (otherwise the reference normal is a poor
 * approximation, e.g. crossed cores far from parallel). Else a single point on the closest pair.
 * Computed in world frame (only four endpoints to transform).
 * @param {number} ax capsule A's body centre (world)
 * @param {number} ay
 * @param {number} ac
 * @param {number} as
 * @param {number} a1x A's core endpoint 1 (local)
 * @param {number} a1y
 * @param {number} a2x A's core endpoint 2 (local)
 * @param {number} a2y
 * @param {number} ra A's radius, ≥ 0
 * @param {number} bx capsule B's body centre (world)
 * @param {number} by
 * @param {number} bc
 * @param {number} bs
 * @param {number} b1x B's core endpoint 1 (local)
 * @param {number} b1y
 * @param {number} b2x B's core endpoint 2 (local)
 * @param {number} b2y
 * @param {number} rb B's radius, ≥ 0
 * @param {number} margin speculative distance
 * @param {Float64Array} out manifold, overwritten; normal points A → B
 * @param {Float64Array} [kb] pair block to work in (createPairBlock); a new one per call if omitted
 * @returns {number} pointCount (0, 1 or 2)
 */
export function collideCapsules(
  ax,
  ay,
  ac,
  as,
  a1x,
  a1y,
  a2x,
  a2y,
  ra,
  bx,
  by,
  bc,
  bs,
  b1x,
  b1y,
  b2x,
  b2y,
  rb,
  margin,
  out,
  kb = createPairBlock(),
) {
  kb[K_AX] = ax
  kb[K_AY] = ay
  kb[K_AC] = ac
  kb[K_AS] = as
  kb[K_A1X] = a1x
  kb[K_A1Y] = a1y
  kb[K_A2X] = a2x
  kb[K_A2Y] = a2y
  kb[K_RA] = ra
  kb[K_BX] = bx
  kb[K_BY] = by
  kb[K_BC] = bc
  kb[K_BS] = bs
  kb[K_B1X] = b1x
  kb[K_B1Y] = b1y
  kb[K_B2X] = b2x
  kb[K_B2Y] = b2y
  kb[K_RB] = rb
  kb[K_MARGIN] = margin
  return collideCapsulesBlock(kb, out)
}

/**
 * collideCapsules from a pair block: A's pose K_AX … K_AS, core K_A1X … K_A2Y, radius K_RA;
 * B's K_BX … K_BS, K_B1X … K_B2Y, K_RB; K_MARGIN. The block's other slots are overwritten.
 * @param {Float64Array} kb pair block
 * @param {Float64Array} out manifold, overwritten; normal points A → B
 * @returns {number} pointCount (0, 1 or 2)
 */
export function collideCapsulesBlock(kb, out) {
  const ax = kb[K_AX],
    ay = kb[K_AY],
    ac = kb[K_AC],
    as = kb[K_AS]
  const a1x = kb[K_A1X],
    a1y = kb[K_A1Y],
    a2x = kb[K_A2X],
    a2y = kb[K_A2Y],
    ra = kb[K_RA]
  const bx = kb[K_BX],
    by = kb[K_BY],
    bc = kb[K_BC],
    bs = kb[K_BS]
  const b1x = kb[K_B1X],
    b1y = kb[K_B1Y],
    b2x = kb[K_B2X],
    b2y = kb[K_B2Y],
    rb = kb[K_RB]
  const margin = kb[K_MARGIN]
  const p1x = ax + ac * a1x - as * a1y
  const p1y = ay + as * a1x + ac * a1y
  const q1x = ax + ac * a2x - as * a2y
  const q1y = ay + as * a2x + ac * a2y
  const p2x = bx + bc * b1x - bs * b1y
  const p2y = by + bs * b1x + bc * b1y
  const q2x = bx + bc * b2x - bs * b2y
  const q2y = by + bs * b2x + bc * b2y
  const radius = ra + rb

  kb[K_V11X] = p1x
  kb[K_V11Y] = p1y
  kb[K_V12X] = q1x
  kb[K_V12Y] = q1y
  kb[K_V21X] = p2x
  kb[K_V21Y] = p2y
  kb[K_V22X] = q2x
  kb[K_V22Y] = q2y
  segmentClosest(kb, out, M_POINTS)
  const dist2 = kb[K_OUT]
  const f1 = out[M_POINTS]
  const f2 = out[M_POINTS + 1]
  const dist = Math.sqrt(dist2)
  if (!(dist - radius < margin)) {
    out[M_COUNT] = 0
    return 0
  }

  const d1x = q1x - p1x
  const d1y = q1y - p1y
  const d2x = q2x - p2x
  const d2y = q2y - p2y
  const len1 = Math.sqrt(d1x * d1x + d1y * d1y)
  const len2 = Math.sqrt(d2x * d2x + d2y * d2y)

  if (len1 > DEGENERATE_LENGTH && len2 > DEGENERATE_LENGTH) {
    const u1x = d1x / len1
    const u1y = d1y / len1
    const u2x = d2x / len2
    const u2y = d2y / len2
    // B's endpoints along A's axis, A's endpoints along B's axis
    const fp2 = (p2x - p1x) * u1x + (p2y - p1y) * u1y
    const fq2 = (q2x - p1x) * u1x + (q2y - p1y) * u1y
    const outsideA = (fp2 <= 0 && fq2 <= 0) || (fp2 >= len1 && fq2 >= len1)
    const fp1 = (p1x - p2x) * u2x + (p1y - p2y) * u2y
    const fq1 = (q1x - p2x) * u2x + (q1y - p2y) * u2y
    const outsideB = (fp1 <= 0 && fq1 <= 0) || (fp1 >= len2 && fq1 >= len2)
    if (!outsideA && !outsideB) {
      // SAT on each core's normal, choosing the side of the core the other lies on
      let nAx = u1y
      let nAy = -u1x
      let sA = 0
      {
        const s1 = (p2x - p1x) * nAx + (p2y - p1y) * nAy
        const s2 = (q2x - p1x) * nAx + (q2y - p1y) * nAy
        const pos = Math.min(s1, s2)
        const neg = Math.min(-s1, -s2)
        sA = Math.max(pos, neg)
        if (pos < neg) {
          nAx = -nAx
          nAy = -nAy
        }
      }
      let nBx = u2y
      let nBy = -u2x
      let sB = 0
      {
        const s1 = (p1x - p2x) * nBx + (p1y - p2y) * nBy
        const s2 = (q1x - p2x) * nBx + (q1y - p2y) * nBy
        const pos = Math.min(s1, s2)
        const neg = Math.min(-s1, -s2)
        sB = Math.max(pos, neg)
        if (pos < neg) {
          nBx = -nBx
          nBy = -nBy
        }
      }
      const flip = sB > sA + REFERENCE_FACE_TOLERANCE
      // reference core (origin o, axis u, length L, normal n, radius rr); incident core c→d
      const ox = flip ? p2x : p1x
      const oy = flip ? p2y : p1y
      const L = flip ? len2 : len1
      const nx = flip ? nBx : nAx
      const ny = flip ? nBy : nAy
      const rr = flip ? rb : ra
      const ri = flip ? ra : rb
      const cx0 = flip ? p1x : p2x
      const cy0 = flip ? p1y : p2y
      const dx0 = flip ? q1x : q2x
      const dy0 = flip ? q1y : q2y
      const fc = flip ? fp1 : fp2
      const fd = flip ? fq1 : fq2
      // clip the incident core c→d to the reference extent [0, L] along u
      let cx = cx0
      let cy = cy0
      let dx = dx0
      let dy = dy0
      if (fc < 0 && fd > 0) {
        const f = -fc / (fd - fc)
        cx = cx0 + f * (dx0 - cx0)
        cy = cy0 + f * (dy0 - cy0)
      } else if (fd < 0 && fc > 0) {
        const f = -fd / (fc - fd)
        dx = dx0 + f * (cx0 - dx0)
        dy = dy0 + f * (cy0 - dy0)
      }
      if (fc > L && fd < L) {
        const f = (fc - L) / (fc - fd)
        cx = cx0 + f * (dx0 - cx0)
        cy = cy0 + f * (dy0 - cy0)
      } else if (fd > L && fc < L) {
        const f = (fd - L) / (fd - fc)
        dx = dx0 + f * (cx0 - dx0)
        dy = dy0 + f * (cy0 - dy0)
      }
      const sc = (cx - ox) * nx + (cy - oy) * ny
      const sd = (dx - ox) * nx + (dy - oy) * ny
      if (sc <= dist + LINEAR_SLOP || sd <= dist + LINEAR_SLOP) {
        const sign = flip ? -1 : 1
        // features: an unclipped end is the incident vertex (0 = p, 1 = q end) on the reference
        // core (edge 0); a clipped one is the reference core's end vertex against the incident core
        const clipC = cx !== cx0 || cy !== cy0
        const clipD = dx !== dx0 || dy !== dy0
        const refC = clipC ? (fc < 0 ? 0 : 1) : ID_EDGE
        const incC = clipC ? ID_EDGE : 0
        const refD = clipD ? (fd < 0 ? 0 : 1) : ID_EDGE
        const incD = clipD ? ID_EDGE : 1
        let count = 0
        if (sc - radius < margin) {
          const k = 0.5 * (rr - ri - sc)
          const id = flip ? (incC << 8) | refC : (refC << 8) | incC
          kb[K_PX] = cx + k * nx
          kb[K_PY] = cy + k * ny
          kb[K_PSEP] = sc - radius
          writePoint(out, count, kb, id)
          count++
        }
        if (sd - radius < margin) {
          const k = 0.5 * (rr - ri - sd)
          const id = flip ? (incD << 8) | refD : (refD << 8) | incD
          kb[K_PX] = dx + k * nx
          kb[K_PY] = dy + k * ny
          kb[K_PSEP] = sd - radius
          writePoint(out, count, kb, id)
          count++
        }
        if (count > 0) {
          out[M_COUNT] = count
          out[M_NX] = sign * nx
          out[M_NY] = sign * ny
          return count
        }
      }
    }
  }

  // single point on the closest pair
  const c1x = p1x + f1 * d1x
  const c1y = p1y + f1 * d1y
  const c2x = p2x + f2 * d2x
  const c2y = p2y + f2 * d2y
  let nx = 0
  let ny = 1
  if (dist > DEGENERATE_LENGTH) {
    nx = (c2x - c1x) / dist
    ny = (c2y - c1y) / dist
  } else if (len1 > DEGENERATE_LENGTH) {
    // cores cross: A's normal, on the side of B's midpoint
    nx = d1y / len1
    ny = -d1x / len1
    if (nx * (0.5 * (p2x + q2x) - c1x) + ny * (0.5 * (p2y + q2y) - c1y) < 0) {
      nx = -nx
      ny = -ny
    }
  } else if (len2 > DEGENERATE_LENGTH) {
    nx = -d2y / len2
    ny = d2x / len2
    if (nx * (c2x - 0.5 * (p1x + q1x)) + ny * (c2y - 0.5 * (p1y + q1y)) < 0) {
      nx = -nx
      ny = -ny
    }
  }
  const separation = (c2x - c1x) * nx + (c2y - c1y) * ny - radius
  if (!(separation < margin)) {
    out[M_COUNT] = 0
    return 0
  }
  // features: endpoint vertex 0 / 1, or the core (edge 0) when the closest point is interior
  const featA = f1 === 0 ? 0 : f1 === 1 ? 1 : ID_EDGE
  const featB = f2 === 0 ? 0 : f2 === 1 ? 1 : ID_EDGE
  const id = (featA << 8) | featB
  out[M_COUNT] = 1
  out[M_NX] = nx
  out[M_NY] = ny
  kb[K_PX] = 0.5 * (c1x + ra * nx + c2x - rb * nx)
  kb[K_PY] = 0.5 * (c1y + ra * ny + c2y - rb * ny)
  kb[K_PSEP] = separation
  writePoint(out, 0, kb, id)
  return 1
}
