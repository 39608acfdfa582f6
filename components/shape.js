/**
 * Collision shapes. A shape is an entity with Shape and one of Circle / Polygon / Capsule;
 * Shape.type says which, so the narrow phase dispatches without testing components. Two kinds
 * (docs/architecture.md, "Bodies and shapes"):
 * - a body with its own shape (spawnCircle, spawnBox, …): the body entity is also its one shape
 *   (Shape.body[e] = e), its geometry relative to its centre of mass (Position), rotated by Angle;
 * - a compound body (spawnCompound, src/compound.js): the body entity carries Compound and no
 *   shape; each part is an entity of its own with Part, Shape, its geometry relative to the part's
 *   centre, placed at Shape.localX/Y from the body's origin in the body frame (kept: a change of
 *   mass does not move it) and so at Shape.offsetX/Y = localX/Y − LocalCenter from the body's
 *   centre of mass (derived, what the kernels and queries read; rewritten by src/compound.js
 *   whenever the centre moves), its own Material,
 *   CollisionFilter and Sensor tag. A part has no Position / Velocity components, but its slots
 *   of those arrays hold the part's world pose and the velocity of its centre (written by
 *   syncParts, src/compound.js, before detection and queries), so the kernels read parts and
 *   single-shape bodies alike.
 *
 * | component | fields                                  | unit | written by | read by |
 * |-----------|-----------------------------------------|------|------------|---------|
 * | Shape     | type (SHAPE_*), boundRadius (m, max distance from the shape's centre to its outline), body (the body it belongs to), localX, localY (m, part centre from the body's origin, body frame; 0 for a body's own shape), offsetX, offsetY (m, the same from the body's centre of mass: localX/Y − LocalCenter), next (the body's next part, 0 = last) | | spawn, addShape, removeShape | detect, CCD, queries, render |
 * | Compound  | first (first part), count (parts), boundRadius (m, farthest outline point from the centre of mass), version (counts changes of parts: addShape, removeShape) | | spawnCompound, addShape, removeShape | removeBody, shapesOf, render (rebuilds on a new version), drag |
 * | Circle    | radius                                  | m    | spawn      | detect, render |
 * | Polygon   | start, count: vertices in world.shapes.verts / norms (local, CCW-in-shoelace sense, see src/math/polygon.js) | | spawn | detect, render |
 * | Capsule   | p1x, p1y, p2x, p2y (local endpoints), radius (0 = segment) | m | spawn | detect, render |
 * | ChainSegment | g1x, g1y (the vertex before p1), g2x, g2y (the vertex after p2): the neighbours' far ends, local like p1, p2 (ghost vertices) | m | spawnChain (src/chain.js) | detect, queries |
 *
 * A chain segment (SHAPE_CHAIN_SEGMENT, a part of a static chain body: src/chain.js) has Capsule
 * (its endpoints p1 → p2, radius 0) and ChainSegment. It is one-sided: it collides only on the
 * side its normal n = (d.y, −d.x)/|d| points to, d = p2 − p1 (with +y down, to the left of the
 * direction of travel as seen on screen: a chain drawn left to right is solid below, free above).
 * The ghost vertices tell its kernels (src/collide/chain.js) where its neighbours go, so a body
 * sliding across an inner vertex meets one smooth surface; an open chain's end segment has a
 * ghost that turns 90° into the solid side (g2 = p2 − |d|·n), so its end is rounded over the
 * free side's quarter, as a lone one-sided segment's.
 */

export const SHAPE_CIRCLE = 1
export const SHAPE_POLYGON = 2
export const SHAPE_CAPSULE = 3
export const SHAPE_CHAIN_SEGMENT = 4

/** @param {number} capacity */
export function createShapeComponents(capacity) {
  return {
    Shape: {
      type: new Uint8Array(capacity),
      boundRadius: new Float64Array(capacity),
      body: new Int32Array(capacity),
      localX: new Float64Array(capacity),
      localY: new Float64Array(capacity),
      offsetX: new Float64Array(capacity),
      offsetY: new Float64Array(capacity),
      next: new Int32Array(capacity),
    },
    /** tag: a shape entity of a compound body */
    Part: {},
    Compound: {
      first: new Int32Array(capacity),
      count: new Uint16Array(capacity),
      boundRadius: new Float64Array(capacity),
      version: new Uint32Array(capacity),
    },
    Circle: { radius: new Float64Array(capacity) },
    Polygon: { start: new Uint32Array(capacity), count: new Uint8Array(capacity) },
    Capsule: {
      p1x: new Float64Array(capacity),
      p1y: new Float64Array(capacity),
      p2x: new Float64Array(capacity),
      p2y: new Float64Array(capacity),
      radius: new Float64Array(capacity),
    },
    ChainSegment: {
      g1x: new Float64Array(capacity),
      g1y: new Float64Array(capacity),
      g2x: new Float64Array(capacity),
      g2y: new Float64Array(capacity),
    },
  }
}
