/**
 * How a body looks, for games: a sprite (an image under public/, drawn instead of the shape and
 * scaled to the shape's box), a text label, and a tint. Headless code: these only write the
 * Renderable component (components/render.js) and intern the strings in
 * world.resources.appearance; the render system (src/render/render-bodies.js) draws them.
 *
 * Assets: a scene lists its images in defineScene({ assets }) and the gallery loads them through
 * PixiJS's Assets loader before the scene's first frame (src/render/assets.js loadSceneAssets).
 * setSprite refuses a URL that the world's scene does not list (it would not be loaded); an image
 * that fails to load is drawn as the body's shape instead, and the render system warns once,
 * naming the URL (world.warnings): a visible fallback, never a blank body.
 */
import { hasComponent } from 'bitecs'
import { entityId } from './body.js'

/** @typedef {import('./world.js').PhysicsWorld} PhysicsWorld */

/**
 * @typedef {object} AppearanceTable
 * @property {string[]} sprites  interned sprite URLs (Renderable.sprite = index + 1)
 * @property {string[]} labels   interned label texts (Renderable.label = index + 1)
 * @property {Map<string, number>} spriteIndex
 * @property {Map<string, number>} labelIndex
 */

/**
 * The world's string tables (created on first use).
 * @param {PhysicsWorld} world
 * @returns {AppearanceTable}
 */
export function appearanceOf(world) {
  let A = world.resources.appearance
  if (A === undefined) {
    A = { sprites: [], labels: [], spriteIndex: new Map(), labelIndex: new Map() }
    world.resources.appearance = A
  }
  return A
}

/**
 * Draw body e as an image (a path under public/, e.g. 'sprites/coin.png') scaled to its shape's
 * box (a circle's diameter, a polygon's or capsule's bounding box in the body frame); null goes
 * back to the coloured shape. The world's scene must list the image in its assets.
 * @param {PhysicsWorld} world @param {number} e @param {string | null} url
 */
export function setSprite(world, e, url) {
  const where = 'setSprite'
  const id = renderable(where, world, e)
  if (url === null) {
    world.components.Renderable.sprite[id] = 0
    return
  }
  if (typeof url !== 'string' || !/^[\w./-]+$/.test(url) || url.startsWith('/') || url.includes('..'))
    throw new Error(
      `${where}: url must be a path under public/ ('sprites/coin.png') or null, got ${JSON.stringify(url)}`,
    )
  const assets = world.scene?.assets
  if (world.scene && !assets?.includes(url))
    throw new Error(
      `${where}: url '${url}' is not in scene '${world.scene.id}' assets (${(assets ?? []).join(', ') || 'none'}); list it in defineScene({ assets }) so it is loaded before the first frame`,
    )
  world.components.Renderable.sprite[id] = intern(appearanceOf(world), 'sprites', 'spriteIndex', url)
}

/**
 * Write a text at body e (centred on it, upright); null or '' removes it.
 * @param {PhysicsWorld} world @param {number} e @param {string | null} text
 */
export function setLabel(world, e, text) {
  const where = 'setLabel'
  const id = renderable(where, world, e)
  if (text === null || text === '') {
    world.components.Renderable.label[id] = 0
    return
  }
  if (typeof text !== 'string' || text.length > 200)
    throw new Error(
      `${where}: text must be a string of at most 200 characters or null, got ${JSON.stringify(text)?.slice(0, 40)}`,
    )
  world.components.Renderable.label[id] = intern(appearanceOf(world), 'labels', 'labelIndex', text)
}

/**
 * Multiply body e's sprite or shape by a colour (0xffffff: none).
 * @param {PhysicsWorld} world @param {number} e @param {number} color 0xRRGGBB
 */
export function setTint(world, e, color) {
  const where = 'setTint'
  const id = renderable(where, world, e)
  if (!Number.isInteger(color) || color < 0 || color > 0xffffff)
    throw new Error(`${where}: color must be 0xRRGGBB, got ${String(color)}`)
  world.components.Renderable.tint[id] = color
}

/**
 * @param {AppearanceTable} A @param {'sprites' | 'labels'} list @param {'spriteIndex' | 'labelIndex'} index
 * @param {string} s
 * @returns {number} index + 1
 */
function intern(A, list, index, s) {
  let k = A[index].get(s)
  if (k === undefined) {
    k = A[list].length
    A[list].push(s)
    A[index].set(s, k)
  }
  return k + 1
}

/**
 * @param {string} where @param {PhysicsWorld} world @param {number} e
 * @returns {number}
 */
function renderable(where, world, e) {
  if (!world || typeof world !== 'object' || !(/** @type {any} */ (world).components))
    throw new Error(`${where}: world must be a world made by createPhysicsWorld, got ${String(world)}`)
  const id = entityId(world, where, 'e', e, 'body')
  if (!hasComponent(world, id, world.components.Renderable))
    throw new Error(`${where}: e must be a drawn entity (a body or spring), got ${String(e)}`)
  return id
}
