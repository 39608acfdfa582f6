/**
 * Snapshots: the whole state of a world as a plain, JSON-serialisable object, and a world
 * rebuilt from one that continues bit for bit as the original would have.
 *
 * A snapshot (format 'bitphys-snapshot', version 4) is the world's own state plus the sum of its
 * owners' declared states (docs/architecture.md, "State and snapshots"); this module knows no
 * system's layout.
 * - The world's own: the resolved settings, the clock and flags, the warnings already issued; the entity index (bitECS's
 *   dense list, alive count and largest id: it fixes the order removed ids are recycled in) and
 *   the id generations; every component store's typed arrays over the used id range and which
 *   entities have it (generic: a new field needs no change here); the order of every live query
 *   (the contact solver is Gauss–Seidel, so order is arithmetic); the polygon vertex pool, the
 *   solver's per-body accumulators, no-collide pairs, the contact store, this step's and the
 *   pending events; world.input.
 * - systems.<name>: what every listed system with a `state` declaration saves
 *   (src/pipeline.js SystemState).
 * - modules.<name>: the appearance's string tables and the input actions (src/appearance.js,
 *   src/actions.js), whether or not a system is listed.
 * - scene: the scene's id, its resolved params and its own declared state.
 * The world keeps no PRNG (scenes own theirs, in their state). Typed arrays are stored as base64
 * of their bytes (src/snapshot-codec.js), so every bit survives JSON.
 *
 * restore() trusts nothing: format and version, every key (objects are read through known
 * names only, so '__proto__' or 'constructor' keys are never honoured), types, array lengths
 * against the capacity, counts in range, and ids that must name live entities are checked, and
 * a bad snapshot throws an Error naming the field; each owner's load checks its own part.
 */
import { $internal, addComponent, commitRemovals } from 'bitecs'
import { actionsState } from './actions.js'
import { appearanceState } from './appearance.js'
import { createContactStore, MANIFOLD_FIELDS, POINT_FIELDS } from './collision/contact-store.js'
import { EVENT_FIELDS, JOINT_BREAK_FIELDS, eventList, jointBreakList } from './collision/events.js'
import { attachPipelineAs } from './pipeline.js'
import { paramsOf } from './scene.js'
import { resolveSettings } from './settings.js'
import {
  bool,
  decodeValue,
  encodeValue,
  int,
  list,
  MAX_COUNT,
  num,
  pack,
  record,
  str,
  unpackInto,
} from './snapshot-codec.js'
import { createPhysicsWorld } from './world.js'
import { MAX_SPEED, checkWorld } from './validate.js'
import { SHAPE_CAPSULE, SHAPE_CHAIN_SEGMENT, SHAPE_CIRCLE, SHAPE_POLYGON } from '../components/shape.js'
import {
  BREAK_NEVER,
  JOINT_DISTANCE,
  JOINT_MOTOR,
  JOINT_PRISMATIC,
  JOINT_REVOLUTE,
  JOINT_WHEEL,
} from '../components/joint.js'
import { MAX_POLYGON_VERTICES } from './math/polygon.js'

export const SNAPSHOT_FORMAT = 'bitphys-snapshot'
// 2: compound parts and shapes in manifolds and events, the persistent broad-phase pairs, input taps
// 3: kernel output kept in the contacts (manifold reuse)
// 4: systems own their state (under systems.<name>), the appearance and actions modules, the scene
// 5: ropes mark their pins and tethers
// 6: revolute joints' motors, limits and springs (Joint.revolute, motorSpeed, … upperImpulse)
// 7: prismatic and wheel joints (Joint.slider, axisX, axisY, maxMotorForce, lowerTranslation, upperTranslation, perpImpulse),
//    motor joints (Joint.correctionFactor), breakable joints (Joint.breakForce, breakTorque, the
//    JointBreakable tag, the breakable query, events.jointBreak), contact modification
//    (Material.tangentSpeed and the contacts' tangentSpeed, per-part groups), chain segments (Shape.type 4, the ChainSegment
//    component's ghost vertices)
export const SNAPSHOT_VERSION = 7

/** Why each older version is refused (restore's error names it). */
const OLD_VERSIONS = Object.freeze({
  1: 'a snapshot from bitphys before compound bodies',
  2: 'a snapshot from bitphys before manifold reuse kept kernel output in the contacts',
  3: 'a snapshot from bitphys before systems owned their state: it keeps the broad phase, sleep and drag in a layout of its own and has no sprites, labels, actions or scene',
  4: 'a snapshot from bitphys before ropes marked their pins and tethers (Joint.rope, ropeLo, ropeHi: cutting a rope removes the tethers across the cut)',
  5: 'a snapshot from bitphys before revolute joints had motors, limits and springs (Joint.revolute, motorSpeed, maxMotorTorque, lowerAngle, upperAngle, springHertz, springDampingRatio and their impulses)',
  6: 'before issue 30 items 2–7 (prismatic, wheel, motor joints, breakable joints, chains, per-part filters)',
})

/** @typedef {import('./world.js').PhysicsWorld} PhysicsWorld */
/** @typedef {import('./snapshot-codec.js').PackedArray} PackedArray */
/** @typedef {import('./pipeline.js').SystemState} SystemState */

/**
 * Modules with world state of their own (not systems: they are there whether or not a system
 * is listed), saved under modules.<name> by the same save/load shape systems declare.
 * @type {Readonly<Record<string, SystemState>>}
 */
const MODULES = Object.freeze({ appearance: appearanceState, actions: actionsState })

/** @param {PhysicsWorld} world @returns {(keyof PhysicsWorld['q'])[]} the live queries, in registration order */
const queryNames = (world) => /** @type {any} */ (Object.keys(world.q))

/**
 * Elements per entity of a component array: every component store's typed arrays are per
 * entity id, `stride` numbers each (a new field is saved and restored without a change here).
 * @param {string} where @param {ArrayLike<number>} arr @param {number} capacity
 */
function strideOf(where, arr, capacity) {
  const k = arr.length / capacity
  if (!Number.isInteger(k) || k < 1)
    throw new Error(
      `${where}: a component array must hold a whole number of slots per entity id, got ${arr.length} for capacity ${capacity}`,
    )
  return k
}

/**
 * @param {import('./collision/events.js').Events} ev
 */
function packEvents(ev) {
  /** @type {Record<string, unknown>} */
  const out = {}
  for (const kind of EVENT_KINDS) {
    const l = ev[kind]
    /** @type {Record<string, unknown>} */
    const o = { count: l.count }
    for (const f of EVENT_FIELDS) o[f] = pack(l[f], l.count)
    out[kind] = o
  }
  const l = ev.jointBreak
  /** @type {Record<string, unknown>} */
  const jb = { count: l.count }
  for (const f of JOINT_BREAK_FIELDS) jb[f] = pack(l[f], l.count)
  out.jointBreak = jb
  return out
}

/**
 * @param {string} where @param {unknown} v @param {import('./collision/events.js').Events} ev
 */
function unpackEvents(where, v, ev) {
  const o = record(where, v, [...EVENT_KINDS, 'jointBreak'])
  const w = `${where}.jointBreak`
  const l = record(w, o.jointBreak, ['count', ...JOINT_BREAK_FIELDS])
  const n = int(`${w}.count`, l.count, 0, MAX_COUNT)
  let size = ev.jointBreak.joint.length
  while (size < n) size *= 2
  const fresh = jointBreakList(size)
  fresh.count = n
  for (const f of JOINT_BREAK_FIELDS) unpackInto(`${w}.${f}`, l[f], fresh[f], n)
  ev.jointBreak = fresh
  for (const kind of EVENT_KINDS) {
    const w = `${where}.${kind}`
    const l = record(w, o[kind], ['count', ...EVENT_FIELDS])
    const n = int(`${w}.count`, l.count, 0, MAX_COUNT)
    let size = ev[kind].a.length
    while (size < n) size *= 2
    const fresh = eventList(size)
    fresh.count = n
    for (const f of EVENT_FIELDS) unpackInto(`${w}.${f}`, l[f], fresh[f], n)
    ev[kind] = fresh
  }
}

const EVENT_KINDS = /** @type {const} */ (['begin', 'end', 'sensorBegin', 'sensorEnd'])

/**
 * The state of `world` as a plain JSON-serialisable object (see the module comment).
 * Take it between steps.
 * @param {PhysicsWorld} world
 * @returns {Record<string, unknown>}
 */
export function snapshot(world) {
  checkWorld('snapshot', world)
  commitRemovals(world)
  const idx = /** @type {any} */ (world)[$internal].entityIndex
  const maxId = idx.maxId
  const n = maxId + 1
  const cap = world.settings.capacity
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
    for (const [f, arr] of Object.entries(comp)) {
      const a = /** @type {any} */ (arr)
      fields[f] = pack(a, strideOf(`snapshot: components.${name}.${f}`, a, cap) * n)
    }
    components[name] = { members, fields }
  }
  /** @type {Record<string, number[]>} */
  const queries = {}
  for (const q of queryNames(world)) queries[q] = [...world.q[q].dense]
  const C = world.contacts
  /** @type {Record<string, PackedArray>} */
  const mf = {}
  for (const f of MANIFOLD_FIELDS) mf[f] = pack(C[f], C.count)
  /** @type {Record<string, PackedArray>} */
  const pf = {}
  for (const f of POINT_FIELDS) pf[f] = pack(C[f], 2 * C.count)
  const sb = world.solverBodies
  const pool = world.shapes
  const saveCtx = { maxId, n }
  /** @type {Record<string, unknown>} */
  const modules = {}
  for (const [name, m] of Object.entries(MODULES)) modules[name] = m.save(world, saveCtx)
  /** @type {Record<string, unknown>} */
  const systems = {}
  for (const s of world.pipeline?.systems ?? []) if (s.state) systems[s.name] = s.state.save(world, saveCtx)
  return {
    format: SNAPSHOT_FORMAT,
    version: SNAPSHOT_VERSION,
    settings: { ...world.settings, gravity: { x: world.gravity.x, y: world.gravity.y } },
    clock: { time: world.time, stepCount: world.stepCount },
    flags: { failed: world.failed, forcesDirty: world.forcesDirty },
    // warnings already issued (a restored world does not issue them again; the HUD lists them)
    warnings: { issued: [...world.warnings], keys: [...world.warned] },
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
    scene: world.scene
      ? {
          id: world.scene.id,
          params: encodeValue('snapshot: params', world.params),
          state: world.scene.state ? world.scene.state.save(world, saveCtx) : null,
        }
      : null,
    modules,
    systems,
  }
}

const TOP_KEYS = [
  'format',
  'version',
  'settings',
  'clock',
  'flags',
  'warnings',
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
  'input',
  'scene',
  'modules',
  'systems',
]

/**
 * @typedef {object} RestoreOptions
 * @property {readonly import('./pipeline.js').System[]} [systems]  the systems the original world
 *   ran (default: the scene's)
 * @property {import('./scene.js').Scene} [scene]  the scene the snapshot was taken of (required
 *   when it names one): world.scene, its params and hooks (draw, metrics) come back with it
 */

/**
 * Build a world from a snapshot, with the given systems (the same list the original world ran:
 * their setup runs, then each puts its saved state back) and, for a scene's world, the scene. The
 * new world continues bit for bit as the snapshotted one would have: bodies, sprites and labels,
 * actions (held keys stay held), the scene and its params, every listed system's state. Throws,
 * naming the field, on a malformed or tampered snapshot. To reset a level: snapshot once after
 * building it and restore that snapshot whenever the level restarts.
 * @param {unknown} snap
 * @param {RestoreOptions} options
 * @returns {PhysicsWorld}
 */
export function restore(snap, options) {
  const W = 'restore'
  const o = record(`${W}: snapshot`, snap, TOP_KEYS)
  if (o.format !== SNAPSHOT_FORMAT)
    throw new Error(`${W}: format must be '${SNAPSHOT_FORMAT}', got ${String(o.format)}`)
  if (o.version !== SNAPSHOT_VERSION) {
    const why = /** @type {Record<string, string>} */ (OLD_VERSIONS)[String(o.version)]
    throw new Error(
      `${W}: version must be ${SNAPSHOT_VERSION}, got ${String(o.version)}` +
        (why ? ` (${why}: take it again with this version)` : ''),
    )
  }
  for (const k of TOP_KEYS)
    if (!Object.hasOwn(o, k)) throw new Error(`${W}: snapshot is missing '${k}' (truncated?)`)
  const opt = record(`${W}: options`, options, ['systems', 'scene'])
  const scene = /** @type {import('./scene.js').Scene | undefined} */ (opt.scene)
  if (scene !== undefined && (scene === null || typeof scene !== 'object' || typeof scene.id !== 'string'))
    throw new Error(`${W}: options.scene must be a scene made by defineScene, got ${String(scene)}`)
  const systems = opt.systems ?? scene?.systems
  if (!Array.isArray(systems))
    throw new Error(
      `${W}: options.systems must be the array of systems the world ran (or give options.scene)`,
    )
  const settings = resolveSettings(/** @type {any} */ (o.settings), W)
  const ids = readEntities(W, o.entities, settings.capacity)
  const world = createPhysicsWorld(settings)
  restoreEntities(world, ids)
  restoreComponents(W, world, o, ids)
  restoreShapes(W, world, o.shapes, ids)
  checkRunnable(W, world)
  restoreContacts(W, world, o, ids)
  checkContacts(W, world)
  const clock = record(`${W}: clock`, o.clock, ['time', 'stepCount'])
  const flags = record(`${W}: flags`, o.flags, ['failed', 'forcesDirty'])
  world.time = num(`${W}: clock.time`, clock.time)
  world.stepCount = int(`${W}: clock.stepCount`, clock.stepCount, 0, Number.MAX_SAFE_INTEGER)
  world.failed = bool(`${W}: flags.failed`, flags.failed)
  world.forcesDirty = bool(`${W}: flags.forcesDirty`, flags.forcesDirty)
  const wr = record(`${W}: warnings`, o.warnings, ['issued', 'keys'])
  for (const m of list(`${W}: warnings.issued`, wr.issued, 4096))
    world.warnings.push(str(`${W}: warnings.issued[]`, m))
  for (const k of list(`${W}: warnings.keys`, wr.keys, 4096))
    world.warned.add(str(`${W}: warnings.keys[]`, k))
  restoreInput(W, world, o.input, ids)
  restoreScene(W, world, o.scene, scene)
  restoreOwners(W, world, o, systems, ids)
  return world
}

/**
 * @typedef {object} EntityIds  the snapshot's entity index, checked
 * @property {number} maxId
 * @property {number} n            maxId + 1
 * @property {number} aliveCount
 * @property {number[]} dense
 * @property {(where: string, v: unknown, zeroOk?: boolean) => number} liveId
 */

/**
 * @param {string} W @param {unknown} v @param {number} cap
 * @returns {EntityIds}
 */
function readEntities(W, v, cap) {
  const ent = record(`${W}: entities`, v, ['maxId', 'aliveCount', 'dense'])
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
  return { maxId, n: maxId + 1, aliveCount, dense: /** @type {number[]} */ (dense), liveId }
}

/** @param {PhysicsWorld} world @param {EntityIds} ids */
function restoreEntities(world, ids) {
  const ctx = /** @type {any} */ (world)[$internal]
  const idx = ctx.entityIndex
  idx.dense = ids.dense.slice()
  idx.sparse = []
  for (let i = 0; i < ids.dense.length; i++) idx.sparse[ids.dense[i]] = i
  idx.aliveCount = ids.aliveCount
  idx.maxId = ids.maxId
  for (let i = 0; i < ids.aliveCount; i++) ctx.entityComponents.set(ids.dense[i], new Set())
}

/**
 * Components (membership and every typed array), the live queries' order, the generations.
 * @param {string} W @param {PhysicsWorld} world @param {Record<string, unknown>} o @param {EntityIds} ids
 */
function restoreComponents(W, world, o, ids) {
  const { maxId, n, liveId } = ids
  const cap = world.settings.capacity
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
      const a = /** @type {any} */ (arr)
      unpackInto(`${where}.fields.${f}`, fr[f], a, strideOf(`${where}.fields.${f}`, a, cap) * n)
    }
  }
  commitRemovals(world) // tags added after Dynamic (Sleeping) leave the Not(...) queries now
  const names = queryNames(world)
  const qr = record(`${W}: queries`, o.queries, names)
  for (const q of names) {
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
}

/**
 * The polygon vertex pool, and the links between entities the components hold (a tampered
 * link would send detection or removal to another entity).
 * @param {string} W @param {PhysicsWorld} world @param {unknown} v @param {EntityIds} ids
 */
function restoreShapes(W, world, v, { liveId }) {
  const cap = world.settings.capacity
  const sh = record(`${W}: shapes`, v, ['used', 'verts', 'norms', 'free'])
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
  // shapes name their bodies, compounds list their parts (src/compound.js)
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
}

/**
 * What the engine can run (a tampered snapshot must not restore into a world whose next step
 * throws or lets a body fall through the floor): every floating-point field of every component an
 * entity has is finite, as are the polygon pool's vertices and normals; every shape's type is one
 * the narrow phase knows and matches the geometry component it has; sizes and masses are in range; joints are of a known type. Throws naming the field, the entity and the value.
 * @param {string} W @param {PhysicsWorld} world
 */
function checkRunnable(W, world) {
  const ctx = /** @type {any} */ (world)[$internal]
  const cap = world.settings.capacity
  const alive = ctx.entityIndex.dense.slice(0, ctx.entityIndex.aliveCount)
  for (const [name, comp] of Object.entries(world.components)) {
    const data = ctx.componentMap.get(comp)
    if (!data) continue
    const fields = Object.entries(comp).filter(
      ([, a]) => a instanceof Float64Array || a instanceof Float32Array,
    )
    if (fields.length === 0) continue
    for (const e of alive) {
      if ((ctx.entityMasks[data.generationId][e] & data.bitflag) === 0) continue
      for (const [f, arr] of fields) {
        const a = /** @type {Float64Array} */ (arr)
        const k = a.length / cap
        for (let j = 0; j < k; j++) {
          const v = a[e * k + j]
          if (!Number.isFinite(v))
            throw new Error(
              `${W}: components.${name}.fields.${f} of entity ${e} must be a finite number, got ${v}`,
            )
        }
      }
    }
  }
  const pool = world.shapes
  for (let i = 0; i < 2 * pool.used; i++) {
    if (!Number.isFinite(pool.verts[i]) || !Number.isFinite(pool.norms[i]))
      throw new Error(
        `${W}: shapes.${Number.isFinite(pool.verts[i]) ? 'norms' : 'verts'}[${i}] must be a finite number, got ${Number.isFinite(pool.verts[i]) ? pool.norms[i] : pool.verts[i]}`,
      )
  }
  const c = world.components
  const S = c.Shape
  for (const e of world.q.colliders.dense) {
    const t = S.type[e]
    const has =
      t === SHAPE_CIRCLE
        ? hasIn(ctx, c.Circle, e)
        : t === SHAPE_POLYGON
          ? hasIn(ctx, c.Polygon, e)
          : t === SHAPE_CAPSULE
            ? hasIn(ctx, c.Capsule, e)
            : t === SHAPE_CHAIN_SEGMENT
              ? hasIn(ctx, c.Capsule, e) && hasIn(ctx, c.ChainSegment, e)
              : null
    if (has === null)
      throw new Error(
        `${W}: components.Shape.type of entity ${e} must be ${SHAPE_CIRCLE} (circle), ${SHAPE_POLYGON} (polygon), ${SHAPE_CAPSULE} (capsule) or ${SHAPE_CHAIN_SEGMENT} (chain segment), got ${t}`,
      )
    if (!has)
      throw new Error(
        `${W}: components.Shape.type of entity ${e} is ${t}, but the entity lacks that shape's component`,
      )
    if (!(S.boundRadius[e] > 0))
      throw new Error(
        `${W}: components.Shape.boundRadius of entity ${e} must be > 0, got ${S.boundRadius[e]}`,
      )
    if (t === SHAPE_CIRCLE && !(c.Circle.radius[e] > 0))
      throw new Error(`${W}: components.Circle.radius of entity ${e} must be > 0, got ${c.Circle.radius[e]}`)
    if (t === SHAPE_CAPSULE && !(c.Capsule.radius[e] >= 0))
      throw new Error(
        `${W}: components.Capsule.radius of entity ${e} must be >= 0, got ${c.Capsule.radius[e]}`,
      )
    if (t === SHAPE_CHAIN_SEGMENT) checkChainSegment(W, c, e)
    if (t === SHAPE_POLYGON) {
      const n = c.Polygon.count[e]
      if (n < 3 || n > MAX_POLYGON_VERTICES)
        throw new Error(
          `${W}: components.Polygon.count of entity ${e} must be in 3..${MAX_POLYGON_VERTICES} (vertices), got ${n}`,
        )
    }
  }
  const M = c.Mass
  for (const e of world.q.bodies.dense) {
    for (const f of /** @type {const} */ (['mass', 'invMass', 'inertia', 'invInertia']))
      if (!(M[f][e] >= 0))
        throw new Error(`${W}: components.Mass.fields.${f} of body ${e} must be >= 0, got ${M[f][e]}`)
    if (world.q.dynamic.has(e) && !(M.invMass[e] > 0))
      throw new Error(
        `${W}: components.Mass.fields.invMass of dynamic body ${e} must be > 0, got ${M.invMass[e]}`,
      )
    const mat = c.Material
    if (!(mat.friction[e] >= 0) || !(mat.restitution[e] >= 0))
      throw new Error(
        `${W}: components.Material of body ${e}: friction and restitution must be >= 0, got ${mat.friction[e]} and ${mat.restitution[e]}`,
      )
  }
  // a surface speed reaches the solver's friction rows (a NaN would spread to every body it touches)
  for (const list of [world.q.bodies.dense, world.q.parts.dense])
    for (const e of list)
      if (!(Math.abs(c.Material.tangentSpeed[e]) <= MAX_SPEED))
        throw new Error(
          `${W}: components.Material.fields.tangentSpeed of shape ${e} must be a finite speed (|v| <= ${MAX_SPEED} m/s), got ${c.Material.tangentSpeed[e]}`,
        )
  const J = c.Joint
  for (const j of world.q.joints.dense) {
    const t = J.type[j]
    if (t < JOINT_DISTANCE || t > JOINT_MOTOR)
      throw new Error(
        `${W}: components.Joint.type of joint ${j} must be in ${JOINT_DISTANCE}..${JOINT_MOTOR}, got ${t}`,
      )
    if (!(J.hertz[j] >= 0) || !(J.dampingRatio[j] >= 0) || !(J.maxForce[j] >= 0) || !(J.length[j] >= 0))
      throw new Error(
        `${W}: components.Joint of joint ${j}: length, hertz, dampingRatio and maxForce must be >= 0`,
      )
    checkRevolute(W, J, j)
    checkSlider(W, J, j)
    checkBreak(W, world, J, j)
  }
  const Sp = c.Spring
  for (const s of world.q.springs.dense)
    if (!(Sp.k[s] >= 0) || !(Sp.restLength[s] >= 0) || !(Sp.damping[s] >= 0))
      throw new Error(
        `${W}: components.Spring of spring ${s}: k, restLength and damping must be >= 0, got ${Sp.k[s]}, ${Sp.restLength[s]}, ${Sp.damping[s]}`,
      )
}

/**
 * A revolute joint's options as spawnRevoluteJoint takes them; any other joint has none.
 * @param {string} W @param {PhysicsWorld['components']['Joint']} J @param {number} j
 */
function checkRevolute(W, J, j) {
  const bits = J.revolute[j]
  if (bits !== 0 && (J.type[j] !== JOINT_REVOLUTE || bits > 7))
    throw new Error(
      `${W}: components.Joint.revolute of joint ${j} must be 0..7 on a revolute joint and 0 on any other, got ${bits} on type ${J.type[j]}`,
    )
  if (
    !(J.maxMotorTorque[j] >= 0) ||
    !(J.springHertz[j] >= 0) ||
    !(J.springDampingRatio[j] >= 0) ||
    !(J.lowerAngle[j] <= J.upperAngle[j])
  )
    throw new Error(
      `${W}: components.Joint of joint ${j}: maxMotorTorque, springHertz and springDampingRatio must be >= 0 and lowerAngle <= upperAngle, got ${J.maxMotorTorque[j]}, ${J.springHertz[j]}, ${J.springDampingRatio[j]}, ${J.lowerAngle[j]} and ${J.upperAngle[j]}`,
    )
  if (!(J.lowerImpulse[j] >= 0) || !(J.upperImpulse[j] >= 0))
    throw new Error(
      `${W}: components.Joint of joint ${j}: lowerImpulse and upperImpulse must be >= 0, got ${J.lowerImpulse[j]} and ${J.upperImpulse[j]}`,
    )
}

/**
 * A prismatic or wheel joint's options and axis as spawnPrismaticJoint and spawnWheelJoint make
 * them; any other joint has none.
 * @param {string} W @param {PhysicsWorld['components']['Joint']} J @param {number} j
 */
function checkSlider(W, J, j) {
  const t = J.type[j]
  const slider = t === JOINT_PRISMATIC || t === JOINT_WHEEL
  const bits = J.slider[j]
  if (bits !== 0 && (!slider || bits > 7))
    throw new Error(
      `${W}: components.Joint.slider of joint ${j} must be 0..7 on a prismatic or wheel joint and 0 on any other, got ${bits} on type ${t}`,
    )
  if (slider && !(Math.abs(Math.hypot(J.axisX[j], J.axisY[j]) - 1) < 1e-9))
    throw new Error(
      `${W}: components.Joint.axisX, axisY of joint ${j} must be a unit vector, got (${J.axisX[j]}, ${J.axisY[j]})`,
    )
  if (
    !(J.maxMotorForce[j] >= 0) ||
    !(J.lowerTranslation[j] <= J.upperTranslation[j]) ||
    !Number.isFinite(J.perpImpulse[j])
  )
    throw new Error(
      `${W}: components.Joint of joint ${j}: maxMotorForce must be >= 0, lowerTranslation <= upperTranslation and perpImpulse finite, got ${J.maxMotorForce[j]}, ${J.lowerTranslation[j]}, ${J.upperTranslation[j]} and ${J.perpImpulse[j]}`,
    )
}

/**
 * A joint's break limits (>= 0, BREAK_NEVER: never) agree with its JointBreakable tag, and a motor
 * joint's correctionFactor is in 0..1 (0 on any other joint).
 * @param {string} W @param {PhysicsWorld} world @param {PhysicsWorld['components']['Joint']} J @param {number} j
 */
function checkBreak(W, world, J, j) {
  const f = J.breakForce[j],
    t = J.breakTorque[j]
  if (!(f >= 0) || !(t >= 0))
    throw new Error(
      `${W}: components.Joint of joint ${j}: breakForce and breakTorque must be >= 0 (${BREAK_NEVER}: never), got ${f} and ${t}`,
    )
  const finite = f < BREAK_NEVER || t < BREAK_NEVER
  if (finite !== world.q.breakable.has(j))
    throw new Error(
      `${W}: components.JointBreakable must list joint ${j} exactly when its breakForce or breakTorque is finite, got ${f} and ${t} ${finite ? 'without' : 'with'} the tag`,
    )
  const cf = J.correctionFactor[j]
  if (!(cf >= 0 && cf <= 1) || (J.type[j] !== JOINT_MOTOR && cf !== 0))
    throw new Error(
      `${W}: components.Joint.correctionFactor of joint ${j} must be in 0..1 on a motor joint and 0 on any other, got ${cf} on type ${J.type[j]}`,
    )
}

/** @param {any} ctx bitECS's world internals @param {object} comp @param {number} e */
function hasIn(ctx, comp, e) {
  const data = ctx.componentMap.get(comp)
  return data !== undefined && (ctx.entityMasks[data.generationId][e] & data.bitflag) !== 0
}

/**
 * The contact store's numbers and the solver accumulators are finite (a NaN impulse or
 * separation would spread to every body the solver touches).
 * @param {string} W @param {PhysicsWorld} world
 */
function checkContacts(W, world) {
  const C = /** @type {any} */ (world.contacts)
  for (const [group, fields, per] of /** @type {const} */ ([
    ['manifolds', MANIFOLD_FIELDS, 1],
    ['points', POINT_FIELDS, 2],
  ])) {
    for (const f of fields) {
      const a = C[f]
      if (!(a instanceof Float64Array || a instanceof Float32Array)) continue
      for (let i = 0; i < per * C.count; i++)
        if (!Number.isFinite(a[i]))
          throw new Error(`${W}: contacts.${group}.${f}[${i}] must be a finite number, got ${a[i]}`)
    }
  }
  const sb = world.solverBodies
  for (const f of /** @type {const} */ (['dpx', 'dpy', 'dqc', 'dqs']))
    for (const e of world.q.bodies.dense)
      if (!Number.isFinite(sb[f][e]))
        throw new Error(`${W}: solverBodies.${f} of body ${e} must be a finite number, got ${sb[f][e]}`)
}

/**
 * The solver's per-body accumulators, no-collide pairs, the contact store and the events.
 * @param {string} W @param {PhysicsWorld} world @param {Record<string, unknown>} o @param {EntityIds} ids
 */
function restoreContacts(W, world, o, { n, liveId }) {
  const cap = world.settings.capacity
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
    // without reuseStamp, 0 marks the kept outputs as restored (contact-store.js)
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
    if (!(Math.abs(C.tangentSpeed[i]) <= MAX_SPEED))
      throw new Error(
        `${W}: contacts.manifolds.tangentSpeed[${i}] must be a finite speed (|v| <= ${MAX_SPEED} m/s), got ${C.tangentSpeed[i]}`,
      )
  }
  world.contacts = C
  world.contactsPrev = createContactStore(int(`${W}: contacts.prevCapacity`, cr.prevCapacity, 1, MAX_COUNT))
  unpackEvents(`${W}: events`, o.events, world.events)
  unpackEvents(`${W}: pendingEvents`, o.pendingEvents, world.pendingEvents)
}

/** @param {string} W @param {PhysicsWorld} world @param {unknown} v @param {EntityIds} ids */
function restoreInput(W, world, v, { liveId }) {
  const inp = record(`${W}: input`, v, [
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
  for (const k of list(`${W}: input.keys`, inp.keys, 1024)) world.input.keys.add(str(`${W}: input.keys[]`, k))
  for (const k of list(`${W}: input.taps`, inp.taps, 1024)) world.input.taps.add(str(`${W}: input.taps[]`, k))
}

/**
 * world.scene and world.params: the snapshot names the scene by id, the caller gives the scene
 * object (a scene is code: its systems and hooks cannot be saved); the params are checked
 * against the scene's specs.
 * @param {string} W @param {PhysicsWorld} world @param {unknown} v
 * @param {import('./scene.js').Scene | undefined} scene
 */
function restoreScene(W, world, v, scene) {
  if (v === null) {
    if (scene !== undefined)
      throw new Error(
        `${W}: options.scene is '${scene.id}', but the snapshot was taken of a world without a scene`,
      )
    return
  }
  const s = record(`${W}: scene`, v, ['id', 'params', 'state'])
  const id = str(`${W}: scene.id`, s.id)
  if (scene === undefined)
    throw new Error(
      `${W}: the snapshot is of scene '${id}': give options.scene (its scene object) so world.scene, its params and its draw hooks come back`,
    )
  if (scene.id !== id)
    throw new Error(`${W}: options.scene is '${scene.id}', but the snapshot is of scene '${id}'`)
  const params = decodeValue(`${W}: scene.params`, s.params)
  if (params === null || typeof params !== 'object' || Array.isArray(params))
    throw new Error(`${W}: scene.params must be an object, got ${String(params)}`)
  world.scene = scene
  world.params = paramsOf(W, scene, /** @type {Record<string, unknown>} */ (params))
}

/**
 * The modules' state, then the systems: their setup, then each one's saved state (every listed
 * system that declares a state must find its own in the snapshot, and every saved state must
 * belong to a listed system).
 * @param {string} W @param {PhysicsWorld} world @param {Record<string, unknown>} o
 * @param {readonly import('./pipeline.js').System[]} systems @param {EntityIds} ids
 */
function restoreOwners(W, world, o, systems, { maxId, n, liveId }) {
  /** @param {string} where @returns {import('./snapshot-codec.js').RestoreContext} */
  const ctxAt = (where) => ({ where, maxId, n, liveId })
  const mods = record(`${W}: modules`, o.modules, Object.keys(MODULES))
  for (const [name, m] of Object.entries(MODULES)) {
    if (!Object.hasOwn(mods, name)) throw new Error(`${W}: modules.${name} is missing`)
    m.load(world, mods[name], ctxAt(`${W}: modules.${name}`))
  }
  const saved = o.systems
  if (saved === null || typeof saved !== 'object' || Array.isArray(saved))
    throw new Error(`${W}: systems must be an object, got ${String(saved)}`)
  attachPipelineAs(W, world, systems)
  // the scene's own state, where loadScene would run its setup: after the systems' setup
  const sceneState = world.scene?.state
  const sceneData = o.scene === null ? null : /** @type {any} */ (o.scene).state
  if (sceneState) {
    if (sceneData === undefined || sceneData === null)
      throw new Error(`${W}: scene.state is missing: scene '${world.scene?.id}' keeps state`)
    sceneState.load(world, sceneData, ctxAt(`${W}: scene.state`))
  } else if (sceneData !== undefined && sceneData !== null)
    throw new Error(
      `${W}: scene.state: scene '${world.scene?.id}' declares no state, but the snapshot has some`,
    )
  const keeping = (world.pipeline?.systems ?? []).filter((s) => s.state)
  const names = keeping.map((s) => s.name)
  for (const k of Object.keys(saved)) {
    if (!names.includes(k))
      throw new Error(
        `${W}: systems.${k}: the snapshot has state of system '${k}', but no listed system of that name keeps state (list the systems the world ran)`,
      )
  }
  const sr = record(`${W}: systems`, saved, names)
  for (const s of keeping) {
    const where = `${W}: systems.${s.name}`
    if (!Object.hasOwn(sr, s.name))
      throw new Error(`${where} is missing: the snapshot was taken of a world that did not run '${s.name}'`)
    const state = /** @type {SystemState} */ (s.state)
    state.load(world, sr[s.name], ctxAt(where))
  }
}

/**
 * A chain segment's geometry is what its kernels can run (src/collide/chain.js): radius 0, its
 * endpoints apart, and each ghost vertex apart from the endpoint it continues.
 * @param {string} W @param {PhysicsWorld['components']} c @param {number} e
 */
function checkChainSegment(W, c, e) {
  const K = c.Capsule,
    G = c.ChainSegment
  const d = Math.hypot(K.p2x[e] - K.p1x[e], K.p2y[e] - K.p1y[e])
  const d1 = Math.hypot(K.p1x[e] - G.g1x[e], K.p1y[e] - G.g1y[e])
  const d2 = Math.hypot(G.g2x[e] - K.p2x[e], G.g2y[e] - K.p2y[e])
  if (K.radius[e] !== 0 || !(d > 0) || !(d1 > 0) || !(d2 > 0))
    throw new Error(
      `${W}: components.Capsule and ChainSegment of chain segment ${e}: radius must be 0 and its points and ghost vertices apart, got radius ${K.radius[e]}, lengths ${d1}, ${d}, ${d2}`,
    )
}
