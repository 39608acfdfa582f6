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
 */

export const SHAPE_CIRCLE = 1
export const SHAPE_POLYGON = 2
export const SHAPE_CAPSULE = 3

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
  }
}
