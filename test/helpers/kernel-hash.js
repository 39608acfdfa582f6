// Bit-identity probe for the narrow-phase kernels (issue 14): steps several scenes that exercise
// every shape pair (boxes, regular polygons, circles, capsules, segments, compounds, sensors;
// sleep on and off) and prints an FNV-1a hash of every typed-array component store and of the
// contact store after the run. A change to the kernels' calling convention that keeps their
// arithmetic must leave every hash unchanged. Run: node test/helpers/kernel-hash.js
import { SCENES } from '../../scenes/index.js'
import {
  loadScene,
  spawnBox,
  spawnCapsule,
  spawnCircle,
  spawnCompound,
  spawnPolygon,
  spawnSegment,
  stepN,
} from '../../src/index.js'
import { makeRegularPolygon } from '../../src/math/polygon.js'
import { createRng } from '../../src/math/random.js'
import { rigidWorld } from './rigid.js'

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

/** A mixed pile: every kernel pair, compounds, a sensor, static segments and a capsule ramp. */
function mixedPile(/** @type {boolean} */ sleep) {
  const world = rigidWorld({ enableSleep: sleep })
  const rng = createRng(7)
  spawnBox(world, { x: 0, y: 1, width: 40, height: 2, type: 'static' })
  spawnSegment(world, { x1: -20, y1: 0, x2: -20, y2: -30, type: 'static' })
  spawnSegment(world, { x1: 20, y1: 0, x2: 20, y2: -30, type: 'static' })
  spawnCapsule(world, { x1: -12, y1: -6, x2: -4, y2: -3, radius: 0.3, type: 'static' })
  spawnBox(world, { x: 8, y: -4, width: 3, height: 3, type: 'static', sensor: true })
  for (let i = 0; i < 160; i++) {
    const x = -15 + (i % 16) * 2 + rng.range(-0.2, 0.2)
    const y = -4 - Math.floor(i / 16) * 2
    const angle = rng.range(0, 3)
    const k = i % 6
    if (k === 0) spawnBox(world, { x, y, angle, width: rng.range(0.4, 1.2), height: rng.range(0.4, 1.2) })
    else if (k === 1) spawnCircle(world, { x, y, radius: rng.range(0.2, 0.6) })
    else if (k === 2)
      spawnCapsule(world, { x1: x - 0.5, y1: y, x2: x + 0.5, y2: y + 0.2, radius: rng.range(0.15, 0.4) })
    else if (k === 3)
      spawnPolygon(world, { x, y, angle, vertices: makeRegularPolygon(3 + (i % 5), rng.range(0.3, 0.7)) })
    else if (k === 4)
      spawnCompound(world, {
        x,
        y,
        angle,
        shapes: [
          { type: 'box', x: 0, y: 0, width: 1, height: 0.3 },
          { type: 'circle', x: 0.6, y: 0, radius: 0.25 },
          { type: 'capsule', x1: -0.2, y1: 0.3, x2: -0.2, y2: 0.8, radius: 0.15 },
        ],
      })
    else spawnCircle(world, { x, y, radius: 0.2, bullet: true, vx: rng.range(-10, 10), vy: 20 })
  }
  return world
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
