/**
 * The broad phase's snapshot state (src/pipeline.js SystemState of systems/detect-contacts.js):
 * what it keeps from step to step and a restored world must have to continue bit for bit: the
 * sweep order and axis, the boxes and cached rotations that sleeping bodies keep, the persistent
 * pair list (its order decides the manifolds' order), the collision groups that list was built
 * with, and the sensor overlaps. Everything else in world.broadphase is per-step scratch.
 */
import { int, list, pack, record, unpackInto, MAX_COUNT, bool } from '../snapshot-codec.js'

/** @typedef {import('../world.js').PhysicsWorld} PhysicsWorld */

const KEYS = /** @type {const} */ ([
  'order',
  'count',
  'axis',
  'dirty',
  'aabb',
  'fat',
  'allCount',
  'all',
  'cos',
  'sin',
  'ext',
  'groupSeen',
  'sensorTouching',
  'sensorPairs',
  'contactSerial',
])

/**
 * @param {PhysicsWorld} world @param {import('../snapshot-codec.js').SaveContext} ctx
 */
function save(world, { n }) {
  const bp = /** @type {import('./broadphase.js').BroadPhase} */ (world.broadphase)
  return {
    // a dirty order (the collider set changed since the last sort) is rebuilt from scratch by the
    // next step: it may name removed ids, so it is not kept
    order: pack(bp.order, bp.dirty ? 0 : bp.count),
    count: bp.dirty ? 0 : bp.count,
    axis: bp.axis,
    dirty: bp.dirty,
    aabb: pack(bp.aabb, 4 * n),
    fat: pack(bp.fat, 4 * n),
    // the persistent pair list: kept unless the next step rebuilds it anyway
    allCount: bp.dirty ? -1 : bp.allCount,
    all: pack(bp.all, bp.dirty || bp.allCount < 0 ? 0 : 2 * bp.allCount),
    cos: pack(bp.cos, n),
    sin: pack(bp.sin, n),
    ext: pack(bp.ext, n),
    groupSeen: pack(bp.groupSeen, n),
    sensorTouching: [...bp.sensors.touching],
    sensorPairs: [...bp.sensors.pairs].map(([k, [s, o]]) => [k, s, o]),
    contactSerial: bp.contactSerial[0],
  }
}

/**
 * @param {PhysicsWorld} world @param {unknown} data
 * @param {import('../snapshot-codec.js').RestoreContext} ctx
 */
function load(world, data, { where, n, maxId, liveId }) {
  const bp = /** @type {import('./broadphase.js').BroadPhase} */ (world.broadphase)
  const cap = world.settings.capacity
  const b = record(where, data, KEYS)
  for (const k of KEYS)
    if (k !== 'groupSeen' && !Object.hasOwn(b, k)) throw new Error(`${where}.${k} is missing`)
  bp.count = int(`${where}.count`, b.count, 0, maxId)
  unpackInto(`${where}.order`, b.order, bp.order, bp.count)
  for (let i = 0; i < bp.count; i++) liveId(`${where}.order[${i}]`, bp.order[i])
  bp.axis = int(`${where}.axis`, b.axis, 0, 1)
  bp.dirty = bool(`${where}.dirty`, b.dirty)
  unpackInto(`${where}.aabb`, b.aabb, bp.aabb, 4 * n)
  unpackInto(`${where}.fat`, b.fat, bp.fat, 4 * n)
  bp.allCount = int(`${where}.allCount`, b.allCount, -1, maxId * maxId)
  if (bp.allCount > 0) {
    if (bp.all.length < 2 * bp.allCount) bp.all = new Int32Array(2 * bp.allCount)
    unpackInto(`${where}.all`, b.all, bp.all, 2 * bp.allCount)
    for (let i = 0; i < 2 * bp.allCount; i++) liveId(`${where}.all[${i}]`, bp.all[i])
  }
  bp.contactSerial[0] = int(`${where}.contactSerial`, b.contactSerial, 0, Number.MAX_SAFE_INTEGER)
  unpackInto(`${where}.cos`, b.cos, bp.cos, n)
  unpackInto(`${where}.sin`, b.sin, bp.sin, n)
  unpackInto(`${where}.ext`, b.ext, bp.ext, n)
  // without groupSeen, the groups the components hold are the ones the list was built with
  if (b.groupSeen !== undefined) unpackInto(`${where}.groupSeen`, b.groupSeen, bp.groupSeen, n)
  else bp.groupSeen.set(world.components.CollisionFilter.group.subarray(0, n))
  const st = list(`${where}.sensorTouching`, b.sensorTouching, MAX_COUNT)
  for (let i = 0; i < st.length; i++) {
    const pair = list(`${where}.sensorTouching[${i}]`, st[i], 2)
    bp.sensors.touching.set(
      int(`${where}.sensorTouching[${i}][0]`, pair[0], 0, cap * cap - 1),
      int(`${where}.sensorTouching[${i}][1]`, pair[1], -1, Number.MAX_SAFE_INTEGER),
    )
  }
  const sp = list(`${where}.sensorPairs`, b.sensorPairs, MAX_COUNT)
  for (let i = 0; i < sp.length; i++) {
    const t = list(`${where}.sensorPairs[${i}]`, sp[i], 3)
    bp.sensors.pairs.set(int(`${where}.sensorPairs[${i}][0]`, t[0], 0, cap * cap - 1), [
      liveId(`${where}.sensorPairs[${i}][1]`, t[1]),
      liveId(`${where}.sensorPairs[${i}][2]`, t[2]),
    ])
  }
}

/** @type {import('../pipeline.js').SystemState} */
export const broadPhaseState = Object.freeze({ save, load })
