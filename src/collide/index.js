/**
 * Narrow-phase collision kernels and manifold layout (named explicitly, docs/architecture.md).
 */
export { circleAABB, polygonAABB, capsuleAABB, aabbOverlap } from './aabb.js'
export { collideCapsuleCircle, collideCapsulePolygon, collideCapsules } from './capsules.js'
export { collideCircles } from './circles.js'
export {
  createManifold,
  ID_EDGE,
  LINEAR_SLOP,
  M_COUNT,
  M_NX,
  M_NY,
  M_POINT_STRIDE,
  M_POINTS,
  MANIFOLD_SIZE,
  P_AAX,
  P_AAY,
  P_ABX,
  P_ABY,
  P_ID,
  P_SEP,
  REFERENCE_FACE_TOLERANCE,
  VERTEX_CONTACT_MIN_SEPARATION,
} from './manifold.js'
export { collidePolygonCircle } from './polygon-circle.js'
export { collidePolygons } from './polygons.js'
