/**
 * Collision shapes, all expressed relative to the body's centre of mass (Position) in the
 * body's local frame (rotated by Angle). Exactly one shape component per collidable body;
 * Shape.type says which, so the narrow phase dispatches without testing components.
 *
 * | component | fields                                  | unit | written by | read by |
 * |-----------|-----------------------------------------|------|------------|---------|
 * | Shape     | type (SHAPE_*), boundRadius (m, max distance from the centre to the shape) | | spawn | detect, CCD, render |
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
    Shape: { type: new Uint8Array(capacity), boundRadius: new Float64Array(capacity) },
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
