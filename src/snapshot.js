/**
 * Snapshots: the whole state of a world as a plain, JSON-serialisable object, and a world
 * rebuilt from one that continues bit for bit as the original would have.
 *
 * What a snapshot holds (format 'bitphys-snapshot', version 3):
 * - the resolved settings, the clock (time, stepCount) and the world's flags;
 * - the entity index (bitECS's dense list, alive count and largest id), which fixes the order in
 *   which removed ids are recycled, and the id generations (handles stay valid across a restore);
 * - for every component, which entities have it, and every typed array over the used id range;
 * - the order of every live query (the systems walk them in that order; the contact solver is
 *   Gauss–Seidel, so order is arithmetic);
 * - the polygon vertex pool with its free lists, the solver's per-body accumulators, no-collide
 *   pairs, the contact store (manifolds, warm-start impulses, load-aware hertz, touching state),
 *   the last step's events and the pending removal events;
 * - the bundled systems' state: broad phase (sweep order, axis, boxes and cached rotations,
 *   which sleeping bodies keep), sensor overlaps, sleep islands and timers, the pointer drag;
 * - world.input.
 * The world keeps no PRNG (scenes own theirs), and world.resources of other systems (scene
 * state, the particle and pendulum integrators) are not captured: a scene that needs them saves
 * them itself. Typed arrays are stored as base64 of their bytes, so every bit survives JSON
 * (−0, subnormals; JSON numbers would lose −0).
 *
 * restore() trusts nothing: format and version, every key (objects are read through known
 * names only, so '__proto__' or 'constructor' keys are never honoured), types, array lengths
 * against the capacity, counts in range, and ids that must name live entities are checked, and
 * a bad snapshot throws an Error naming the field before any world is built.
 */
import { $internal, addComponent, commitRemovals } from 'bitecs'
import { createContactStore, MANIFOLD_FIELDS, POINT_FIELDS } from './collision/contact-store.js'
import { attachPipeline } from './pipeline.js'
import { resolveSettings } from './settings.js'
import { createPhysicsWorld } from './world.js'

export const SNAPSHOT_FORMAT = 'bitphys-snapshot'
// 2: compound parts and shapes in manifolds and events, the persistent broad-phase pairs, input taps
export const SNAPSHOT_VERSION = 3
/** Largest manifold / event / free-list count a snapshot may declare. */
const MAX_COUNT = 1 << 24

/** @typedef {import('./world.js').PhysicsWorld} PhysicsWorld */
/** @typedef {{ type: string, length: number, data: string }} PackedArray */

const TYPED = /** @type {const} */ ({
  Float64Array,
  Float32Array,
  Int32Array,
  Uint32Array,
  Int16Array,
  Uint16Array,
  Uint8Array,
  Int8Array,
})

const B64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/'
/** @param {Uint8Array} u @returns {string} */
function toBase64(u) {
  let out = ''
  let i = 0
  for (; i + 2 < u.length; i += 3) {
    const n = (u[i] << 16) | (u[i + 1] << 8) | u[i + 2]
    out += B64[n >> 18] + B64[(n >> 12) & 63] + B64[(n >> 6) & 63] + B64[n & 63]
  }
  const rest = u.length - i
  if (rest === 1) {
    const n = u[i] << 16
    out += `${B64[n >> 18]}${B64[(n >> 12) & 63]}==`
  } else if (rest === 2) {
    const n = (u[i] << 16) | (u[i + 1] << 8)
    out += `${B64[n >> 18]}${B64[(n >> 12) & 63]}${B64[(n >> 6) & 63]}=`
  }
  return out
}

/** @param {string} where @param {string} s @param {number} bytes expected length @returns {Uint8Array} */
function fromBase64(where, s, bytes) {
  if (typeof s !== 'string' || s.length !== 4 * Math.ceil(bytes / 3))
    throw new Error(`${where}: data must be base64 of ${bytes} bytes`)
  const out = new Uint8Array(bytes)
  let o = 0
  for (let i = 0; i < s.length; i += 4) {
    let n = 0
    for (let j = 0; j < 4; j++) {
      const ch = s[i + j]
      const v = ch === '=' ? 0 : B64.indexOf(ch)
      if (v < 0 || (ch === '=' && i + 4 < s.length)) throw new Error(`${where}: data is not base64`)
      n = (n << 6) | v
    }
    if (o < bytes) out[o++] = (n >> 16) & 255
    if (o < bytes) out[o++] = (n >> 8) & 255
    if (o < bytes) out[o++] = n & 255
  }
  return out
}

/**
 * @param {ArrayBufferView & ArrayLike<number>} arr @param {number} n elements to keep
 * @returns {PackedArray}
 */
function pack(arr, n) {
  const bytes = new Uint8Array(arr.buffer, arr.byteOffset, n * /** @type {any} */ (arr).BYTES_PER_ELEMENT)
  return { type: arr.constructor.name, length: n, data: toBase64(bytes) }
}

/**
 * Decode a packed array into `into` (its type must match), n elements, checked.
 * @param {string} where @param {unknown} p @param {ArrayBufferView & ArrayLike<number>} into @param {number} n
 */
function unpackInto(where, p, into, n) {
  const o = record(where, p, ['type', 'length', 'data'])
  if (o.type !== into.constructor.name)
    throw new Error(`${where}: type must be ${into.constructor.name}, got ${String(o.type)}`)
  if (o.length !== n) throw new Error(`${where}: length must be ${n}, got ${String(o.length)}`)
  if (n > into.length) throw new Error(`${where}: length ${n} exceeds the store's ${into.length}`)
  const per = /** @type {any} */ (into).BYTES_PER_ELEMENT
  const bytes = fromBase64(where, /** @type {string} */ (o.data), n * per)
  const Ctor = /** @type {any} */ (TYPED)[/** @type {string} */ (o.type)]
  const typed = new Ctor(bytes.buffer, 0, n)
  const dst = /** @type {any} */ (into)
  dst.set(typed)
}

/**
 * A plain object with exactly (a subset of) the known keys; read only through them.
 * @param {string} where @param {unknown} v @param {readonly string[]} keys
 * @returns {Record<string, unknown>}
 */
function record(where, v, keys) {
  if (v === null || typeof v !== 'object' || Array.isArray(v))
    throw new Error(`${where} must be an object, got ${String(v)}`)
  for (const k of Object.keys(v)) {
    if (!keys.includes(k)) throw new Error(`${where}: unknown key '${k}'`)
  }
  /** @type {Record<string, unknown>} */
  const out = {}
  for (const k of keys) if (Object.hasOwn(v, k)) out[k] = /** @type {any} */ (v)[k]
  return out
}

/** @param {string} where @param {unknown} v @param {number} lo @param {number} hi @returns {number} */
function int(where, v, lo, hi) {
  if (typeof v !== 'number' || !Number.isInteger(v) || v < lo || v > hi)
    throw new Error(`${where} must be an integer in ${lo}..${hi}, got ${String(v)}`)
  return v
}

/** @param {string} where @param {unknown} v @param {number} max @returns {unknown[]} */
function list(where, v, max) {
  if (!Array.isArray(v)) throw new Error(`${where} must be an array, got ${String(v)}`)
  if (v.length > max) throw new Error(`${where}: at most ${max} entries, got ${v.length}`)
  return v
}

/** @param {string} where @param {unknown} v @returns {number} */
function num(where, v) {
  if (typeof v !== 'number' || !Number.isFinite(v))
    throw new Error(`${where} must be a finite number, got ${String(v)}`)
  return v
}

/** @param {string} where @param {unknown} v @returns {boolean} */
function bool(where, v) {
  if (typeof v !== 'boolean') throw new Error(`${where} must be true or false, got ${String(v)}`)
  return v
}

const QUERY_NAMES = /** @type {const} */ ([
  'bodies',
  'dynamic',
  'awake',
  'kinematic',
  'colliders',
  'pendulums',
  'springs',
  'joints',
  'sensors',
  'sticky',
  'bullets',
  'sleeping',
  'parts',
  'compounds',
])

/**
 * @param {import('./collision/events.js').Events} ev
 */
function packEvents(ev) {
  /** @type {Record<string, unknown>} */
  const out = {}
  for (const kind of /** @type {const} */ (['begin', 'end', 'sensorBegin', 'sensorEnd'])) {
    const l = ev[kind]
    out[kind] = {
      count: l.count,
      a: pack(l.a, l.count),
      b: pack(l.b, l.count),
      manifold: pack(l.manifold, l.count),
      nx: pack(l.nx, l.count),
      ny: pack(l.ny, l.count),
      impulse: pack(l.impulse, l.count),
      speed: pack(l.speed, l.count),
      shapeA: pack(l.shapeA, l.count),
      shapeB: pack(l.shapeB, l.count),
    }
  }
  return out
}

/**
 * @param {string} where @param {unknown} v @param {import('./collision/events.js').Events} ev
 */
function unpackEvents(where, v, ev) {
  const o = record(where, v, ['begin', 'end', 'sensorBegin', 'sensorEnd'])
  for (const kind of /** @type {const} */ (['begin', 'end', 'sensorBegin', 'sensorEnd'])) {
    const w = `${where}.${kind}`
    const l = record(w, o[kind], [
      'count',
      'a',
      'b',
      'manifold',
      'nx',
      'ny',
      'impulse',
      'speed',
      'shapeA',
      'shapeB',
    ])
    const n = int(`${w}.count`, l.count, 0, MAX_COUNT)
    let size = ev[kind].a.length
    while (size < n) size *= 2
    const fresh = {
      count: n,
      a: new Int32Array(size),
      b: new Int32Array(size),
      manifold: new Int32Array(size),
      nx: new Float64Array(size),
      ny: new Float64Array(size),
      impulse: new Float64Array(size),
      speed: new Float64Array(size),
      shapeA: new Int32Array(size),
      shapeB: new Int32Array(size),
    }
    for (const f of /** @type {const} */ ([
      'a',
      'b',
      'manifold',
      'nx',
      'ny',
      'impulse',
      'speed',
      'shapeA',
      'shapeB',
    ]))
      unpackInto(`${w}.${f}`, l[f], fresh[f], n)
    ev[kind] = fresh
  }
}

/**
 * The state of `world` as a plain JSON-serialisable object (see the module comment).
 * Take it between steps.
 * @param {PhysicsWorld} world
 * @returns {Record<string, unknown>}
 */
export function snapshot(world) {
  commitRemovals(world)
  const idx = /** @type {any} */ (world)[$internal].entityIndex
  const maxId = idx.maxId
  const n = maxId + 1
  const alive = idx.dense.slice(0, idx.aliveCount)
  /** @type {Record<string, unknown>} */
  const components = {}
  const ctx = /** @type {any} */ (world)[$internal]
  for (const [name, comp] of Object.entries(world.components)) {
    const members = []
    const data = ctx.componentMap.get(comp)
    if (data) {
      for (const e of alive) if ((ctx.entityMasks[data.generationId][e] & data.bitflag) !== 0) members.push(e)
    }
    /** @type {Record<string, PackedArray>} */
    const fields = {}
    for (const [f, arr] of Object.entries(comp)) fields[f] = pack(/** @type {any} */ (arr), n)
    components[name] = { members, fields }
  }
  /** @type {Record<string, number[]>} */
  const queries = {}
  for (const q of QUERY_NAMES) queries[q] = [...world.q[q].dense]
  const C = world.contacts
  /** @type {Record<string, PackedArray>} */
  const mf = {}
  for (const f of MANIFOLD_FIELDS) mf[f] = pack(C[f], C.count)
  /** @type {Record<string, PackedArray>} */
  const pf = {}
  for (const f of POINT_FIELDS) pf[f] = pack(C[f], 2 * C.count)
  const sb = world.solverBodies
  const pool = world.shapes
  const bp = world.broadphase
  const R = world.resources.sleep
  const D = world.resources.drag
  return {
    format: SNAPSHOT_FORMAT,
    version: SNAPSHOT_VERSION,
    settings: { ...world.settings, gravity: { x: world.gravity.x, y: world.gravity.y } },
    clock: { time: world.time, stepCount: world.stepCount },
    flags: { failed: world.failed, forcesDirty: world.forcesDirty },
    entities: { maxId, aliveCount: idx.aliveCount, dense: [...idx.dense] },
    generation: pack(world.generation, n),
    components,
    queries,
    shapes: {
      used: pool.used,
      verts: pack(pool.verts, 2 * pool.used),
      norms: pack(pool.norms, 2 * pool.used),
      free: Array.from(pool.free, (l) => (l ? [...l] : [])), // holes → [] (JSON would write null)
    },
    solverBodies: { dpx: pack(sb.dpx, n), dpy: pack(sb.dpy, n), dqc: pack(sb.dqc, n), dqs: pack(sb.dqs, n) },
    noCollide: [...world.noCollide],
    contacts: {
      capacity: C.capacity,
      count: C.count,
      awakeCount: C.awakeCount,
      prevCapacity: world.contactsPrev.capacity,
      manifolds: mf,
      points: pf,
    },
    events: packEvents(world.events),
    pendingEvents: packEvents(world.pendingEvents),
    broadphase: bp
      ? {
          // a dirty order (the collider set changed since the last sort) is rebuilt from scratch
          // by the next step: it may name removed ids, so it is not kept
          order: pack(bp.order, bp.dirty ? 0 : bp.count),
          count: bp.dirty ? 0 : bp.count,
          axis: bp.axis,
          dirty: bp.dirty,
          aabb: pack(bp.aabb, 4 * n),
          fat: pack(bp.fat, 4 * n),
          // the persistent pair list (its order decides the manifolds' order): kept unless the
          // next step rebuilds it anyway
          allCount: bp.dirty ? -1 : bp.allCount,
          all: pack(bp.all, bp.dirty || bp.allCount < 0 ? 0 : 2 * bp.allCount),
          cos: pack(bp.cos, n),
          sin: pack(bp.sin, n),
          ext: pack(bp.ext, n),
          // the collision groups the kept list was built with (a group written since rebuilds it)
          groupSeen: pack(bp.groupSeen, n),
          sensorTouching: [...bp.sensors.touching],
          sensorPairs: [...bp.sensors.pairs].map(([k, [s, o]]) => [k, s, o]),
        }
      : null,
    sleep: R
      ? {
          sleepTime: pack(R.sleepTime, n),
          first: pack(R.first, n),
          next: pack(R.next, n),
          root: pack(R.root, n),
        }
      : null,
    drag: D ? { joint: D.joint, body: D.body } : null,
    input: {
      pointerX: world.input.pointerX,
      pointerY: world.input.pointerY,
      pointerPx: world.input.pointerPx,
      pointerPy: world.input.pointerPy,
      pointerDown: world.input.pointerDown,
      dragTarget: world.input.dragTarget,
      keys: [...world.input.keys],
      taps: [...world.input.taps],
    },
  }
}

const TOP_KEYS = [
  'format',
  'version',
  'settings',
  'clock',
  'flags',
  'entities',
  'generation',
  'components',
  'queries',
  'shapes',
  'solverBodies',
  'noCollide',
  'contacts',
  'events',
  'pendingEvents',
  'broadphase',
  'sleep',
  'drag',
  'input',
]

/**
 * Build a world from a snapshot, with the given systems (the same list the original world ran:
 * their setup runs, then their saved state is put back). The new world continues bit for bit as
 * the snapshotted one would have. Throws, naming the field, on a malformed or tampered snapshot.
 * To reset a level in place of the running one: snapshot once after building it and restore
 * that snapshot whenever the level restarts.
 * @param {unknown} snap
 * @param {{ systems: readonly import('./pipeline.js').System[] }} options
 * @returns {PhysicsWorld}
 */
export function restore(snap, options) {
  const W = 'restore'
  const o = record(`${W}: snapshot`, snap, TOP_KEYS)
  if (o.format !== SNAPSHOT_FORMAT)
    throw new Error(`${W}: format must be '${SNAPSHOT_FORMAT}', got ${String(o.format)}`)
  if (o.version !== SNAPSHOT_VERSION)
    throw new Error(
      `${W}: version must be ${SNAPSHOT_VERSION}, got ${String(o.version)}` +
        (o.version === 1
          ? ' (a snapshot from bitphys before compound bodies: take it again with this version)'
          : o.version === 2
            ? ' (a snapshot from bitphys before manifold reuse kept kernel output in the contacts: take it again with this version)'
            : ''),
    )
  for (const k of TOP_KEYS)
    if (!Object.hasOwn(o, k)) throw new Error(`${W}: snapshot is missing '${k}' (truncated?)`)
  const opt = record(`${W}: options`, options, ['systems'])
  if (!Array.isArray(opt.systems))
    throw new Error(`${W}: options.systems must be the array of systems the world ran`)
  const settings = resolveSettings(/** @type {any} */ (o.settings), W)
  const cap = settings.capacity
  const clock = record(`${W}: clock`, o.clock, ['time', 'stepCount'])
  const flags = record(`${W}: flags`, o.flags, ['failed', 'forcesDirty'])
  const ent = record(`${W}: entities`, o.entities, ['maxId', 'aliveCount', 'dense'])
  const maxId = int(`${W}: entities.maxId`, ent.maxId, 0, cap - 1)
  const dense = list(`${W}: entities.dense`, ent.dense, maxId)
  if (dense.length !== maxId)
    throw new Error(`${W}: entities.dense must list ${maxId} ids, got ${dense.length}`)
  const aliveCount = int(`${W}: entities.aliveCount`, ent.aliveCount, 0, maxId)
  const seen = new Uint8Array(maxId + 1)
  for (let i = 0; i < dense.length; i++) {
    const e = int(`${W}: entities.dense[${i}]`, dense[i], 1, maxId)
    if (seen[e]) throw new Error(`${W}: entities.dense lists id ${e} twice`)
    seen[e] = 1
  }
  const isAliveId = new Uint8Array(maxId + 1)
  for (let i = 0; i < aliveCount; i++) isAliveId[/** @type {number} */ (dense[i])] = 1
  /** @param {string} where @param {unknown} v @param {boolean} [zeroOk] */
  const liveId = (where, v, zeroOk = false) => {
    const e = int(where, v, zeroOk ? 0 : 1, maxId)
    if (e !== 0 && !isAliveId[e]) throw new Error(`${where}: entity ${e} is not alive in the snapshot`)
    return e
  }
  const n = maxId + 1

  const world = createPhysicsWorld(settings)
  const ctx = /** @type {any} */ (world)[$internal]
  const idx = ctx.entityIndex
  idx.dense = dense.slice()
  idx.sparse = []
  for (let i = 0; i < dense.length; i++) idx.sparse[/** @type {number} */ (dense[i])] = i
  idx.aliveCount = aliveCount
  idx.maxId = maxId
  for (let i = 0; i < aliveCount; i++) ctx.entityComponents.set(dense[i], new Set())

  const comps = record(`${W}: components`, o.components, Object.keys(world.components))
  for (const [name, comp] of Object.entries(world.components)) {
    const where = `${W}: components.${name}`
    if (!Object.hasOwn(comps, name)) throw new Error(`${where} is missing`)
    const cr = record(where, comps[name], ['members', 'fields'])
    const members = list(`${where}.members`, cr.members, maxId)
    for (let i = 0; i < members.length; i++)
      addComponent(world, liveId(`${where}.members[${i}]`, members[i]), comp)
    const fr = record(`${where}.fields`, cr.fields, Object.keys(comp))
    for (const [f, arr] of Object.entries(comp)) {
      if (!Object.hasOwn(fr, f)) throw new Error(`${where}.fields.${f} is missing`)
      unpackInto(`${where}.fields.${f}`, fr[f], /** @type {any} */ (arr), n)
    }
  }
  commitRemovals(world) // tags added after Dynamic (Sleeping) leave the Not(...) queries now
  const qr = record(`${W}: queries`, o.queries, QUERY_NAMES)
  for (const q of QUERY_NAMES) {
    const where = `${W}: queries.${q}`
    const ids = list(where, qr[q], maxId)
    const query = /** @type {any} */ (world.q[q])
    if (ids.length !== query.dense.length)
      throw new Error(`${where}: ${ids.length} ids, but ${query.dense.length} entities match it`)
    for (let i = 0; i < ids.length; i++) {
      const e = liveId(`${where}[${i}]`, ids[i])
      if (!query.has(e)) throw new Error(`${where}[${i}]: entity ${e} does not match the query`)
    }
    query.dense.length = 0
    for (let i = 0; i < ids.length; i++) {
      query.dense.push(ids[i])
      query.sparse[/** @type {number} */ (ids[i])] = i
    }
  }
  unpackInto(`${W}: generation`, o.generation, world.generation, n)

  const sh = record(`${W}: shapes`, o.shapes, ['used', 'verts', 'norms', 'free'])
  const used = int(`${W}: shapes.used`, sh.used, 0, 255 * cap)
  let size = world.shapes.verts.length
  while (size < 2 * used) size *= 2
  world.shapes.used = used
  world.shapes.verts = new Float64Array(size)
  world.shapes.norms = new Float64Array(size)
  unpackInto(`${W}: shapes.verts`, sh.verts, world.shapes.verts, 2 * used)
  unpackInto(`${W}: shapes.norms`, sh.norms, world.shapes.norms, 2 * used)
  const free = list(`${W}: shapes.free`, sh.free, 256)
  world.shapes.free = free.map((l, k) =>
    list(`${W}: shapes.free[${k}]`, l, MAX_COUNT).map((s, i) =>
      int(`${W}: shapes.free[${k}][${i}]`, s, 0, Math.max(0, used - k)),
    ),
  )
  const P = world.components.Polygon
  for (const e of world.q.colliders.dense) {
    if (P.count[e] > 0 && P.start[e] + P.count[e] > used)
      throw new Error(
        `${W}: components.Polygon of entity ${e} points past the vertex pool (${used} vertices)`,
      )
  }
  // shapes name their bodies, compounds list their parts (src/compound.js): a tampered link would
  // send detection or removal to another entity
  const Sh = world.components.Shape,
    Cp = world.components.Compound
  for (const e of world.q.colliders.dense) {
    const part = world.q.parts.has(e)
    const b = Sh.body[e]
    if (part ? !world.q.compounds.has(b) : b !== e)
      throw new Error(
        `${W}: components.Shape.body of entity ${e} must be ${part ? 'a live compound body' : `${e} (its own shape)`}, got ${b}`,
      )
  }
  for (const b of world.q.compounds.dense) {
    let n = 0
    for (let p = Cp.first[b]; p !== 0; p = Sh.next[p]) {
      if (!world.q.parts.has(p) || Sh.body[p] !== b || ++n > Cp.count[b])
        throw new Error(`${W}: components.Compound of body ${b}: its part list is broken at entity ${p}`)
    }
    if (n !== Cp.count[b] || n === 0)
      throw new Error(
        `${W}: components.Compound.count of body ${b} is ${Cp.count[b]}, but it lists ${n} parts`,
      )
  }
  const J = world.components.Joint
  for (const j of world.q.joints.dense) {
    liveId(`${W}: components.Joint.a of joint ${j}`, J.a[j], true)
    liveId(`${W}: components.Joint.b of joint ${j}`, J.b[j], true)
  }
  const Sp = world.components.Spring
  for (const s of world.q.springs.dense) {
    liveId(`${W}: components.Spring.a of spring ${s}`, Sp.a[s])
    liveId(`${W}: components.Spring.b of spring ${s}`, Sp.b[s])
  }

  const sbr = record(`${W}: solverBodies`, o.solverBodies, ['dpx', 'dpy', 'dqc', 'dqs'])
  for (const f of /** @type {const} */ (['dpx', 'dpy', 'dqc', 'dqs']))
    unpackInto(`${W}: solverBodies.${f}`, sbr[f], world.solverBodies[f], n)
  const nc = list(`${W}: noCollide`, o.noCollide, MAX_COUNT)
  for (let i = 0; i < nc.length; i++)
    world.noCollide.add(int(`${W}: noCollide[${i}]`, nc[i], 0, cap * cap - 1))

  const cr = record(`${W}: contacts`, o.contacts, [
    'capacity',
    'count',
    'awakeCount',
    'prevCapacity',
    'manifolds',
    'points',
  ])
  const ccap = int(`${W}: contacts.capacity`, cr.capacity, 1, MAX_COUNT)
  const count = int(`${W}: contacts.count`, cr.count, 0, ccap)
  const C = createContactStore(ccap)
  C.count = count
  C.awakeCount = int(`${W}: contacts.awakeCount`, cr.awakeCount, 0, count)
  const mr = record(`${W}: contacts.manifolds`, cr.manifolds, MANIFOLD_FIELDS)
  for (const f of MANIFOLD_FIELDS) {
    // a snapshot from before reuseStamp: 0 marks its kept outputs as restored (contact-store.js)
    if (f === 'reuseStamp' && mr[f] === undefined) continue
    unpackInto(`${W}: contacts.manifolds.${f}`, mr[f], C[f], count)
  }
  const pr = record(`${W}: contacts.points`, cr.points, POINT_FIELDS)
  for (const f of POINT_FIELDS) unpackInto(`${W}: contacts.points.${f}`, pr[f], C[f], 2 * count)
  for (let i = 0; i < count; i++) {
    liveId(`${W}: contacts.manifolds.bodyA[${i}]`, C.bodyA[i])
    liveId(`${W}: contacts.manifolds.bodyB[${i}]`, C.bodyB[i])
    if (C.pointCount[i] < 1 || C.pointCount[i] > 2)
      throw new Error(`${W}: contacts.manifolds.pointCount[${i}] must be 1 or 2`)
  }
  world.contacts = C
  world.contactsPrev = createContactStore(int(`${W}: contacts.prevCapacity`, cr.prevCapacity, 1, MAX_COUNT))
  unpackEvents(`${W}: events`, o.events, world.events)
  unpackEvents(`${W}: pendingEvents`, o.pendingEvents, world.pendingEvents)

  world.time = num(`${W}: clock.time`, clock.time)
  world.stepCount = int(`${W}: clock.stepCount`, clock.stepCount, 0, Number.MAX_SAFE_INTEGER)
  world.failed = bool(`${W}: flags.failed`, flags.failed)
  world.forcesDirty = bool(`${W}: flags.forcesDirty`, flags.forcesDirty)
  const inp = record(`${W}: input`, o.input, [
    'pointerX',
    'pointerY',
    'pointerPx',
    'pointerPy',
    'pointerDown',
    'dragTarget',
    'keys',
    'taps',
  ])
  world.input.pointerX = num(`${W}: input.pointerX`, inp.pointerX)
  world.input.pointerY = num(`${W}: input.pointerY`, inp.pointerY)
  world.input.pointerPx = num(`${W}: input.pointerPx`, inp.pointerPx)
  world.input.pointerPy = num(`${W}: input.pointerPy`, inp.pointerPy)
  world.input.pointerDown = bool(`${W}: input.pointerDown`, inp.pointerDown)
  world.input.dragTarget = liveId(`${W}: input.dragTarget`, inp.dragTarget, true)
  for (const k of list(`${W}: input.keys`, inp.keys, 1024)) {
    if (typeof k !== 'string') throw new Error(`${W}: input.keys must be strings`)
    world.input.keys.add(k)
  }
  // taps came with the input module; older snapshots have none
  for (const k of inp.taps === undefined ? [] : list(`${W}: input.taps`, inp.taps, 1024)) {
    if (typeof k !== 'string') throw new Error(`${W}: input.taps must be strings`)
    world.input.taps.add(k)
  }

  // the systems: their setup, then their saved state
  attachPipeline(world, /** @type {any} */ (opt.systems))
  const bp = world.broadphase
  if (o.broadphase !== null) {
    const where = `${W}: broadphase`
    if (!bp)
      throw new Error(
        `${where}: the snapshot has broad-phase state but no listed system keeps one (detectContacts)`,
      )
    const b = record(where, o.broadphase, [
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
    ])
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
    unpackInto(`${where}.cos`, b.cos, bp.cos, n)
    unpackInto(`${where}.sin`, b.sin, bp.sin, n)
    unpackInto(`${where}.ext`, b.ext, bp.ext, n)
    // a snapshot from before groupSeen: the groups it holds are the ones its list was built with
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
  const R = world.resources.sleep
  if (o.sleep !== null) {
    const where = `${W}: sleep`
    if (!R)
      throw new Error(`${where}: the snapshot has sleep state but no listed system keeps one (updateSleep)`)
    const s = record(where, o.sleep, ['sleepTime', 'first', 'next', 'root'])
    unpackInto(`${where}.sleepTime`, s.sleepTime, R.sleepTime, n)
    for (const f of /** @type {const} */ (['first', 'next', 'root'])) {
      unpackInto(`${where}.${f}`, s[f], R[f], n)
      for (let e = 0; e < n; e++)
        if (R[f][e] < 0 || R[f][e] > maxId) throw new Error(`${where}.${f}[${e}] is not an id`)
    }
  }
  const D = world.resources.drag
  if (o.drag !== null) {
    const where = `${W}: drag`
    if (!D)
      throw new Error(`${where}: the snapshot has drag state but no listed system keeps one (dragPointer)`)
    const d = record(where, o.drag, ['joint', 'body'])
    D.joint = liveId(`${where}.joint`, d.joint, true)
    D.body = liveId(`${where}.body`, d.body, true)
  }
  return world
}
