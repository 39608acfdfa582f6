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
 *
 * Snapshots: the Renderable arrays are components (saved with every component); the string
 * tables they index are this module's state (appearanceState), saved and put back with them.
 */
import { hasComponent } from 'bitecs'
import { entityId } from './body.js'
import { fullRecord, list, str } from './snapshot-codec.js'
import { quoted } from './validate.js'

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
      `${where}: url must be a path under public/ ('sprites/coin.png') or null, got ${quoted(url)}`,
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
      `${where}: text must be a string of at most 200 characters or null, got ${quoted(text)?.slice(0, 40)}`,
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

const SPRITE_URL = /^[\w./-]+$/

/**
 * The appearance's state for snapshots (src/snapshot.js): the interned sprite URLs and label
 * texts that Renderable.sprite / .label index; null before any was set.
 * @type {import('./pipeline.js').SystemState}
 */
export const appearanceState = Object.freeze({
  /** @param {PhysicsWorld} world */
  save(world) {
    const A = world.resources.appearance
    return A === undefined ? null : { sprites: [...A.sprites], labels: [...A.labels] }
  },
  /** @param {PhysicsWorld} world @param {unknown} data @param {import('./snapshot-codec.js').RestoreContext} ctx */
  load(world, data, ctx) {
    const where = ctx.where
    /** @type {AppearanceTable} */
    const A = { sprites: [], labels: [], spriteIndex: new Map(), labelIndex: new Map() }
    if (data !== null) {
      const o = fullRecord(where, data, ['sprites', 'labels'])
      for (const [k, v] of list(`${where}.sprites`, o.sprites, 1 << 16).entries()) {
        const url = str(`${where}.sprites[${k}]`, v)
        if (!SPRITE_URL.test(url) || url.startsWith('/') || url.includes('..') || A.spriteIndex.has(url))
          throw new Error(`${where}.sprites[${k}] must be a new path under public/, got ${quoted(url)}`)
        intern(A, 'sprites', 'spriteIndex', url)
      }
      for (const [k, v] of list(`${where}.labels`, o.labels, 1 << 16).entries()) {
        const text = str(`${where}.labels[${k}]`, v)
        if (text === '' || text.length > 200 || A.labelIndex.has(text))
          throw new Error(
            `${where}.labels[${k}] must be a new text of 1..200 characters, got ${quoted(text).slice(0, 40)}`,
          )
        intern(A, 'labels', 'labelIndex', text)
      }
    }
    // the components came first: every index they hold must name an entry
    const R = world.components.Renderable
    for (let e = 0; e < ctx.n; e++) {
      if (R.sprite[e] > A.sprites.length)
        throw new Error(
          `${where}: components.Renderable.sprite of entity ${e} is ${R.sprite[e]}, but ${A.sprites.length} sprites are saved`,
        )
      if (R.label[e] > A.labels.length)
        throw new Error(
          `${where}: components.Renderable.label of entity ${e} is ${R.label[e]}, but ${A.labels.length} labels are saved`,
        )
    }
    if (data === null) world.resources.appearance = undefined
    else world.resources.appearance = A
  },
})
