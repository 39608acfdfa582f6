// Bit-identity probe for the narrow-phase kernels (issue 14): steps several scenes that exercise
// every shape pair (boxes, regular polygons, circles, capsules, segments, compounds, sensors;
// sleep on and off) and prints an FNV-1a hash of every typed-array component store and of the
// contact store after the run. A change to the kernels' calling convention that keeps their
// arithmetic must leave every hash unchanged. Run: node test/helpers/kernel-hash.js
import { SCENES } from '../../scenes/index.js'
import { loadScene, stepN } from '../../src/index.js'
import { mixedPile } from './mixed-pile.js'

/** FNV-1a over the bytes of every typed array reachable one level below `root`'s members. */
function hashStores(/** @type {Record<string, any>} */ root, h = 0x811c9dc5) {
  for (const name of Object.keys(root).sort()) {
    const comp = root[name]
    if (!comp || typeof comp !== 'object') continue
    const arrays = ArrayBuffer.isView(comp)
      ? [comp]
      : Object.keys(comp)
          .sort()
          .map((k) => comp[k])
    for (const a of arrays) {
      if (!ArrayBuffer.isView(a)) continue
      const bytes = new Uint8Array(a.buffer, a.byteOffset, a.byteLength)
      for (let i = 0; i < bytes.length; i++) h = Math.imul(h ^ bytes[i], 0x01000193) >>> 0
    }
  }
  return h
}

/** @param {import('../../src/world.js').PhysicsWorld} world */
function hashWorld(world) {
  const hc = hashStores(/** @type {any} */ (world.components))
  const cs = /** @type {any} */ (world.contacts)
  const count = cs.count
  /** @type {Record<string, any>} */
  const used = {}
  for (const k of Object.keys(cs)) {
    const v = cs[k]
    if (ArrayBuffer.isView(v)) {
      const per =
        k.startsWith('anchor') ||
        k === 'separation' ||
        k === 'id' ||
        k.startsWith('normalImpulse') ||
        k.startsWith('tangentImpulse')
          ? 2
          : 1
      used[k] = /** @type {any} */ (v).subarray(0, per * count)
    }
  }
  return `${hc.toString(16).padStart(8, '0')}/${hashStores({ c: used }).toString(16).padStart(8, '0')}/${count}`
}

const results = /** @type {Record<string, string>} */ ({})
for (const sleep of [false, true]) {
  const w = mixedPile(sleep)
  stepN(w, 900)
  results[`mixed sleep ${sleep ? 'on' : 'off'} 900`] = hashWorld(w)
}
for (const id of [
  'pyramid',
  'rain',
  'collisions',
  'sat',
  'maze',
  'rope-crate',
  'circles',
  'platformer',
  'slingshot',
  'newtons-cradle',
]) {
  const entry = SCENES.find((s) => s.id === id)
  if (!entry) throw new Error(`kernel-hash: no scene ${id}`)
  const scene = (await entry.load()).default
  const world = loadScene(scene, {})
  stepN(world, 600)
  results[`${id} 600`] = hashWorld(world)
}
console.log(JSON.stringify(results, null, 1))
