/**
 * Named material presets: surface friction, restitution, bulk density and restitution threshold,
 * for spawn's `material` option (`spawnBox(world, { material: 'bouncyGround', … })`). Any
 * option given beside `material` wins over the preset's value, and a preset can be spread
 * (`{ ...MATERIALS.wood, x, y }`) or passed as an object of the same fields.
 *
 * Densities are areal (kg/m², 2D: a body is a slab of unit thickness, so these are the bulk
 * densities in t/m³); frictions and restitutions are typical textbook values for the surface
 * against itself (the contact mixes two bodies' values: friction √(μa·μb), restitution max,
 * threshold min; src/settings.js). The two ground types of the game seed: `normalGround` (grippy,
 * dead) and `bouncyGround`, whose restitution threshold 0 makes even a slow ball bounce (with the
 * world's default threshold, 1 m/s, a ball dropped from 5 cm would just stop).
 */

/**
 * @typedef {object} Material
 * @property {number} friction              Coulomb μ ≥ 0
 * @property {number} restitution           e in 0..1
 * @property {number} density               kg/m²
 * @property {number} [restitutionThreshold] m/s: approach speeds below it do not bounce (default: the world's)
 */

/** @type {Readonly<Record<string, Readonly<Material>>>} */
export const MATERIALS = Object.freeze({
  normalGround: Object.freeze({ friction: 0.8, restitution: 0, density: 2 }),
  bouncyGround: Object.freeze({ friction: 0.6, restitution: 0.85, density: 1.2, restitutionThreshold: 0 }),
  bouncy: Object.freeze({ friction: 0.6, restitution: 0.9, density: 1.1, restitutionThreshold: 0 }),
  rubber: Object.freeze({ friction: 1, restitution: 0.75, density: 1.1 }),
  ice: Object.freeze({ friction: 0.03, restitution: 0.05, density: 0.92 }),
  wood: Object.freeze({ friction: 0.5, restitution: 0.25, density: 0.7 }),
  metal: Object.freeze({ friction: 0.4, restitution: 0.15, density: 7.8 }),
  stone: Object.freeze({ friction: 0.7, restitution: 0.1, density: 2.5 }),
})

const FIELDS = ['friction', 'restitution', 'density', 'restitutionThreshold']

/**
 * The preset named `m`, or an object of material fields (validated by the spawn functions with
 * the other options); undefined: no material.
 * @param {string} where @param {unknown} m
 * @returns {Partial<Material>}
 */
export function resolveMaterial(where, m) {
  if (m === undefined) return {}
  if (typeof m === 'string') {
    if (!Object.hasOwn(MATERIALS, m))
      throw new Error(`${where}: material: unknown '${m}'; presets are ${Object.keys(MATERIALS).join(', ')}`)
    return MATERIALS[m]
  }
  if (m === null || typeof m !== 'object')
    throw new Error(
      `${where}: material must be a preset name or an object of ${FIELDS.join(', ')}, got ${String(m)}`,
    )
  for (const k of Object.keys(m)) {
    if (!FIELDS.includes(k))
      throw new Error(`${where}: material: unknown field '${k}'; materials have ${FIELDS.join(', ')}`)
  }
  return /** @type {Partial<Material>} */ (m)
}
