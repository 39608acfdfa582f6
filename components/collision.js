/**
 * Who collides with whom, and how. Per shape: a body with its own shape, or each part of a
 * compound body (its layer, mask, group and Sensor tag are its own; a part given none takes the
 * body's).
 *
 * | component       | fields | meaning | written by | read by |
 * |-----------------|--------|---------|------------|---------|
 * | CollisionFilter | layer (bits this body is on), mask (bits it collides with), group (int) | a pair collides iff (layerA & maskB) && (layerB & maskA); a shared positive group always collides, a shared negative group never does (Box2D's rule) | spawn | broad phase |
 *
 * Tags: Sensor (overlaps are reported as events, no contact response), Sticky (on first touch
 * the pair is welded by a weld joint: a perfectly inelastic collision that stays together).
 */

/** @param {number} capacity */
export function createCollisionComponents(capacity) {
  return {
    CollisionFilter: {
      layer: new Uint32Array(capacity),
      mask: new Uint32Array(capacity),
      group: new Int32Array(capacity),
    },
    Sensor: {},
    Sticky: {},
  }
}
