/**
 * What the render system needs to draw an entity. The Pixi display objects themselves live in a
 * world resource owned by the render system, never in components.
 *
 * | field   | meaning                          | written by | read by |
 * |---------|----------------------------------|------------|---------|
 * | color   | 0xRRGGBB fill colour             | spawn      | render |
 * | layer   | draw order (higher on top)       | spawn      | render |
 * | alpha   | opacity 0..1                     | spawn      | render |
 * | visible | 1 drawn, 0 hidden                | spawn, scenes | render |
 */

/** @param {number} capacity */
export function createRenderComponents(capacity) {
  return {
    Renderable: {
      color: new Uint32Array(capacity),
      layer: new Int16Array(capacity),
      alpha: new Float32Array(capacity),
      visible: new Uint8Array(capacity),
    },
  }
}
