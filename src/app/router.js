/**
 * Hash routes of the gallery: `#/<scene-id>`. Pure, so it is unit-tested headless.
 */

/**
 * Scene id named by a location hash, or null when the hash names none ('' or '#' or '#/').
 * @param {string} hash location.hash, e.g. '#/pendulum'
 * @returns {string | null}
 */
export function sceneIdFromHash(hash) {
  const id = decodeURIComponent(hash.replace(/^#\/?/, '').split(/[?/]/)[0] ?? '')
  return id === '' ? null : id
}

/**
 * The hash for a scene.
 * @param {string} id
 * @returns {string}
 */
export function hashForScene(id) {
  return `#/${encodeURIComponent(id)}`
}

/**
 * Which scene to open: the one the hash names when it exists, else the first (the default
 * route). `unknown` is the id the hash asked for when it does not exist (for a notice).
 * @param {string} hash
 * @param {readonly string[]} ids registry ids, in gallery order
 * @returns {{ id: string, unknown: string | null }}
 */
export function resolveRoute(hash, ids) {
  if (ids.length === 0) throw new Error('resolveRoute: the scene registry is empty')
  const want = sceneIdFromHash(hash)
  if (want !== null && ids.includes(want)) return { id: want, unknown: null }
  return { id: ids[0], unknown: want }
}
