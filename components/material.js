/**
 * Surface and bulk material of a shape: a body with its own shape, or a compound's part (each
 * part its own; the compound body's Material holds the defaults and its mean density).
 *
 * | field       | unit    | meaning                                                   | written by | read by |
 * |-------------|---------|-----------------------------------------------------------|------------|---------|
 * | restitution | 1       | coefficient of restitution e in [0, 1] (1 = elastic)      | spawn      | contact solver (mixing: max, configurable) |
 * | friction    | 1       | Coulomb friction coefficient μ ≥ 0                        | spawn      | contact solver (mixing: sqrt(μa·μb)) |
 * | density     | kg/m²   | areal density (2D); mass = density × area                 | spawn      | spawn (mass properties) |
 * | restitutionThreshold | m/s | approach speed below which the body does not bounce (default: the world's setting) | spawn | detect (mixing: min), restitution pass |
 * | tangentSpeed | m/s | surface speed along the shape, clockwise on screen (a conveyor belt; 0 = still) | spawn | detect (a contact's is the sum of its two shapes'), contact solver's friction |
 *
 * Named presets of these fields: MATERIALS in src/materials.js.
 */

/** @param {number} capacity */
export function createMaterialComponents(capacity) {
  return {
    Material: {
      restitution: new Float64Array(capacity),
      friction: new Float64Array(capacity),
      density: new Float64Array(capacity),
      restitutionThreshold: new Float64Array(capacity),
      tangentSpeed: new Float64Array(capacity),
    },
  }
}
