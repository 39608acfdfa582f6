/**
 * What the render system needs to draw an entity. The Pixi display objects themselves live in a
 * world resource owned by the render system, never in components. Strings (sprite URLs, label
 * texts) are interned in world.resources.appearance (src/appearance.js); the component holds
 * their index + 1 (0: none).
 *
 * | field   | meaning                                            | written by | read by |
 * |---------|----------------------------------------------------|------------|---------|
 * | color   | 0xRRGGBB fill colour                               | spawn      | render |
 * | layer   | draw order (higher on top)                         | spawn      | render |
 * | alpha   | opacity 0..1                                       | spawn      | render |
 * | visible | 1 drawn, 0 hidden                                  | spawn, scenes | render |
 * | sprite  | image drawn instead of the shape, scaled to its box | spawn (0), setSprite | render |
 * | label   | text drawn at the body, not turning with it       | spawn (0), setLabel | render |
 * | tint    | 0xRRGGBB multiplied onto the sprite or shape       | spawn (0xffffff), setTint | render |
 */

/** @param {number} capacity */
export function createRenderComponents(capacity) {
  return {
    Renderable: {
      color: new Uint32Array(capacity),
      layer: new Int16Array(capacity),
      alpha: new Float32Array(capacity),
      visible: new Uint8Array(capacity),
      sprite: new Uint32Array(capacity),
      label: new Uint32Array(capacity),
      tint: new Uint32Array(capacity),
    },
  }
}
