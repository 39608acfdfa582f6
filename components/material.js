/**
 * Surface and bulk material of a body.
 *
 * | field       | unit    | meaning                                                   | written by | read by |
 * |-------------|---------|-----------------------------------------------------------|------------|---------|
 * | restitution | 1       | coefficient of restitution e in [0, 1] (1 = elastic)      | spawn      | contact solver (mixing: max, configurable) |
 * | friction    | 1       | Coulomb friction coefficient μ ≥ 0                        | spawn      | contact solver (mixing: sqrt(μa·μb)) |
 * | density     | kg/m²   | areal density (2D); mass = density × area                 | spawn      | spawn (mass properties) |
 */

/** @param {number} capacity */
export function createMaterialComponents(capacity) {
  return {
    Material: {
      restitution: new Float64Array(capacity),
      friction: new Float64Array(capacity),
      density: new Float64Array(capacity),
    },
  }
}
