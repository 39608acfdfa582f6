/**
 * Scene documents: a level as data (the scene editor's model, issue 31), headless and pure.
 *
 * A document is plain JSON: `{ format: 'bitphys-scene', version: 1, settings, bodies, joints,
 * properties }`. Each body is one spawn call's options plus what the editor keeps about it:
 * `{ id, shape, ...options, name?, label?, sprite?, tint?, fixedRotation?, keepAwake?, properties? }`
 * (fixedRotation and keepAwake: setFixedRotation and keepAwake after the spawn), `shape` naming the
 * spawn function (circle → spawnCircle, box → spawnBox, capsule → spawnCapsule, polygon →
 * spawnPolygon with flat `vertices`, chain → spawnChain, compound → spawnCompound with its `shapes`
 * list of parts, concave → spawnConcave with a simple outline in flat `vertices`, split into
 * convex parts); each joint is `{ id, kind, a, b,
 * ...options }` with `a` and `b` body ids (null: the world) and `kind` naming spawn<Kind>Joint.
 * Ids are strings unique in the document. The option values are the library's: buildDocument
 * hands them to the spawn functions unchanged, so the library's own validation judges them and
 * a document built twice gives the same world to the bit.
 *
 * Edits are values too (applyEdit): each returns the new document and its inverse, so a history
 * of edits undoes and redoes exactly (createHistory). Documents are never changed in place.
 */
import { spawnBox, spawnCapsule, spawnCircle, spawnPolygon } from './body.js'
import { spawnChain } from './chain.js'
import { spawnCompound, spawnConcave } from './compound.js'
import {
  spawnDistanceJoint,
  spawnMotorJoint,
  spawnPrismaticJoint,
  spawnRevoluteJoint,
  spawnRopeJoint,
  spawnWeldJoint,
  spawnWheelJoint,
} from './joints.js'
import { setLabel, setSprite, setTint } from './appearance.js'
import { keepAwake, setFixedRotation } from './control.js'
import { createPhysicsWorld } from './world.js'
import { resolveSettings } from './settings.js'
import { defineScene } from './scene.js'
import { resourceState } from './snapshot-codec.js'
import { checkWorld, show } from './validate.js'

export const DOCUMENT_FORMAT = 'bitphys-scene'
export const DOCUMENT_VERSION = 1

/** @typedef {import('./world.js').PhysicsWorld} PhysicsWorld */
/**
 * @typedef {{ id: string, shape: 'circle' | 'box' | 'capsule' | 'polygon' | 'chain' | 'compound' | 'concave',
 *   name?: string, label?: string, sprite?: string, tint?: number, fixedRotation?: boolean,
 *   keepAwake?: boolean, properties?: Record<string, unknown>,
 *   [option: string]: unknown }} DocumentBody
 * @typedef {{ id: string, kind: 'distance' | 'rope' | 'revolute' | 'weld' | 'prismatic' | 'wheel' | 'motor',
 *   a: string | null, b: string | null, name?: string, properties?: Record<string, unknown>,
 *   [option: string]: unknown }} DocumentJoint
 * @typedef {{ format: 'bitphys-scene', version: 1, settings: Record<string, unknown>,
 *   bodies: DocumentBody[], joints: DocumentJoint[], properties: Record<string, unknown> }} SceneDocument
 * @typedef {{ op: 'addBody', body: DocumentBody, index?: number }
 *   | { op: 'removeBody', id: string }
 *   | { op: 'setBody', id: string, changes: Record<string, unknown> }
 *   | { op: 'addJoint', joint: DocumentJoint, index?: number }
 *   | { op: 'removeJoint', id: string }
 *   | { op: 'setJoint', id: string, changes: Record<string, unknown> }
 *   | { op: 'setSettings', changes: Record<string, unknown> }
 *   | { op: 'setProperties', changes: Record<string, unknown> }
 *   | { op: 'batch', edits: DocumentEdit[] }} DocumentEdit
 */

/** spawn function by body shape */
const SPAWN = Object.freeze({
  circle: spawnCircle,
  box: spawnBox,
  capsule: spawnCapsule,
  polygon: spawnPolygon,
  chain: spawnChain,
  compound: spawnCompound,
  concave: spawnConcave,
})
/** spawn function by joint kind */
const JOINT_SPAWN = Object.freeze({
  distance: spawnDistanceJoint,
  rope: spawnRopeJoint,
  revolute: spawnRevoluteJoint,
  weld: spawnWeldJoint,
  prismatic: spawnPrismaticJoint,
  wheel: spawnWheelJoint,
  motor: spawnMotorJoint,
})
/** body fields the document keeps for the editor, not passed to the spawn function */
const BODY_META = Object.freeze([
  'id',
  'shape',
  'name',
  'label',
  'sprite',
  'tint',
  'fixedRotation',
  'keepAwake',
  'properties',
])
const JOINT_META = Object.freeze(['id', 'kind', 'a', 'b', 'name', 'properties'])
/** the most bodies or joints a document may hold (a world's ids are bounded by its capacity) */
export const MAX_DOCUMENT_ITEMS = 100000

/**
 * An empty document, with world settings (any of src/settings.js's; validated when built).
 * @param {{ settings?: Record<string, unknown>, properties?: Record<string, unknown> }} [o]
 * @returns {SceneDocument}
 */
export function createDocument(o = {}) {
  const where = 'createDocument'
  if (!isRecord(o)) throw new Error(`${where}: options must be an object, got ${show(o)}`)
  for (const k of Object.keys(o))
    if (k !== 'settings' && k !== 'properties') throw new Error(`${where}: unknown key '${k}'`)
  for (const k of /** @type {const} */ (['settings', 'properties']))
    if (o[k] !== undefined) {
      if (!isRecord(o[k])) throw new Error(`${where}: ${k} must be an object, got ${show(o[k])}`)
      checkJson(where, k, o[k])
    }
  return validateAs(where, {
    format: DOCUMENT_FORMAT,
    version: DOCUMENT_VERSION,
    settings: clone(o.settings ?? {}),
    bodies: [],
    joints: [],
    properties: clone(o.properties ?? {}),
  })
}

/** @param {unknown} v @returns {v is Record<string, unknown>} */
function isRecord(v) {
  return typeof v === 'object' && v !== null && !Array.isArray(v)
}

/**
 * A deep copy of plain JSON data; anything else (a function, a cycle, NaN, Infinity, undefined
 * inside an array) is refused by the caller's checks first.
 * @template T @param {T} v @returns {T}
 */
function clone(v) {
  return JSON.parse(JSON.stringify(v))
}

/**
 * Checks that v is plain JSON data (null, booleans, finite numbers, strings, arrays, records),
 * naming the first bad path.
 * @param {string} where @param {string} path @param {unknown} v @param {number} depth
 */
function checkJson(where, path, v, depth = 0) {
  if (depth > 32) throw new Error(`${where}: ${path} nests deeper than 32 levels`)
  if (v === null || typeof v === 'boolean' || typeof v === 'string') return
  if (typeof v === 'number') {
    if (!Number.isFinite(v)) throw new Error(`${where}: ${path} must be a finite number, got ${show(v)}`)
    return
  }
  if (Array.isArray(v)) {
    for (let i = 0; i < v.length; i++) checkJson(where, `${path}[${i}]`, v[i], depth + 1)
    return
  }
  if (isRecord(v) && Object.getPrototypeOf(v) === Object.prototype) {
    for (const [k, x] of Object.entries(v)) {
      if (x === undefined) throw new Error(`${where}: ${path}.${k} is undefined (leave the key out)`)
      checkJson(where, `${path}.${k}`, x, depth + 1)
    }
    return
  }
  throw new Error(`${where}: ${path} must be plain JSON data, got ${show(v)}`)
}

/**
 * The document's structure: format and version, ids unique and well-formed, shapes and joint
 * kinds known, joints naming bodies of the document, every value plain JSON. Returns doc; throws
 * naming the first bad field. The option values themselves are the library's to judge
 * (checkDocument builds the document to do that).
 * @param {unknown} doc
 * @returns {SceneDocument}
 */
export function validateDocument(doc) {
  return validateAs('validateDocument', doc)
}

/**
 * validateDocument with errors prefixed by `where`.
 * @param {string} where @param {unknown} doc
 * @returns {SceneDocument}
 */
function validateAs(where, doc) {
  if (!isRecord(doc)) throw new Error(`${where}: a document must be an object, got ${show(doc)}`)
  for (const k of Object.keys(doc))
    if (!['format', 'version', 'settings', 'bodies', 'joints', 'properties'].includes(k))
      throw new Error(`${where}: unknown key '${k}'`)
  if (doc.format !== DOCUMENT_FORMAT)
    throw new Error(`${where}: format must be '${DOCUMENT_FORMAT}', got ${show(doc.format)}`)
  if (doc.version !== DOCUMENT_VERSION)
    throw new Error(`${where}: version must be ${DOCUMENT_VERSION}, got ${show(doc.version)}`)
  for (const k of ['settings', 'properties'])
    if (!isRecord(doc[k])) throw new Error(`${where}: ${k} must be an object, got ${show(doc[k])}`)
  for (const k of ['bodies', 'joints']) {
    const list = doc[k]
    if (!Array.isArray(list)) throw new Error(`${where}: ${k} must be an array, got ${show(list)}`)
    if (list.length > MAX_DOCUMENT_ITEMS)
      throw new Error(`${where}: ${k} may hold at most ${MAX_DOCUMENT_ITEMS} items, got ${list.length}`)
  }
  checkJson(where, 'settings', doc.settings)
  checkJson(where, 'properties', doc.properties)
  const ids = new Set()
  /** @param {string} path @param {unknown} id */
  const checkId = (path, id) => {
    if (typeof id !== 'string' || !/^[\w.-]{1,64}$/.test(id))
      throw new Error(
        `${where}: ${path}.id must be a string of 1..64 letters, digits, _ . -, got ${show(id)}`,
      )
    if (ids.has(id)) throw new Error(`${where}: ${path}.id '${id}' is used twice`)
    ids.add(id)
  }
  const bodies = /** @type {unknown[]} */ (doc.bodies)
  const bodyIds = new Set()
  bodies.forEach((b, i) => {
    const path = `bodies[${i}]`
    if (!isRecord(b)) throw new Error(`${where}: ${path} must be an object, got ${show(b)}`)
    checkId(path, b.id)
    bodyIds.add(b.id)
    if (typeof b.shape !== 'string' || !Object.hasOwn(SPAWN, b.shape))
      throw new Error(
        `${where}: ${path}.shape must be one of ${Object.keys(SPAWN).join(', ')}, got ${show(b.shape)}`,
      )
    checkMeta(where, path, b)
    checkJson(where, path, b)
  })
  const joints = /** @type {unknown[]} */ (doc.joints)
  joints.forEach((j, i) => {
    const path = `joints[${i}]`
    if (!isRecord(j)) throw new Error(`${where}: ${path} must be an object, got ${show(j)}`)
    checkId(path, j.id)
    if (typeof j.kind !== 'string' || !Object.hasOwn(JOINT_SPAWN, j.kind))
      throw new Error(
        `${where}: ${path}.kind must be one of ${Object.keys(JOINT_SPAWN).join(', ')}, got ${show(j.kind)}`,
      )
    for (const side of ['a', 'b']) {
      const ref = j[side]
      if (ref !== null && !bodyIds.has(ref))
        throw new Error(
          `${where}: ${path}.${side} must be a body id of the document or null (the world), got ${show(ref)}`,
        )
    }
    if (j.a === j.b) throw new Error(`${where}: ${path}: a and b must differ, got ${show(j.a)} twice`)
    checkMeta(where, path, j)
    checkJson(where, path, j)
  })
  return /** @type {SceneDocument} */ (doc)
}

/**
 * The editor's own fields of a body or joint.
 * @param {string} where @param {string} path @param {Record<string, unknown>} item
 */
function checkMeta(where, path, item) {
  for (const k of ['name', 'label', 'sprite'])
    if (item[k] !== undefined && typeof item[k] !== 'string')
      throw new Error(`${where}: ${path}.${k} must be a string, got ${show(item[k])}`)
  if (
    item.tint !== undefined &&
    !(Number.isInteger(item.tint) && Number(item.tint) >= 0 && Number(item.tint) <= 0xffffff)
  )
    throw new Error(`${where}: ${path}.tint must be a colour 0x000000..0xffffff, got ${show(item.tint)}`)
  for (const k of ['fixedRotation', 'keepAwake'])
    if (item[k] !== undefined && typeof item[k] !== 'boolean')
      throw new Error(`${where}: ${path}.${k} must be true or false, got ${show(item[k])}`)
  if (item.properties !== undefined && !isRecord(item.properties))
    throw new Error(`${where}: ${path}.properties must be an object, got ${show(item.properties)}`)
}

/**
 * Spawns the document's bodies and joints into world, in document order (bodies first), and
 * returns the entity of each id. The options go to the spawn functions as they are: a value the
 * library refuses throws its own message, prefixed with the item's path
 * (`bodies[2] (ramp): spawnBox: width must be > 0, got -1`).
 * @param {PhysicsWorld} world @param {SceneDocument} doc
 * @returns {Map<string, number>}
 */
export function buildDocument(world, doc) {
  const where = 'buildDocument'
  checkWorld(where, world)
  // judged whole in a scratch world first: a refused value leaves the world as it was
  checkAs(where, doc)
  return buildInto(world, /** @type {SceneDocument} */ (doc), where)
}

/**
 * buildDocument's spawning, errors prefixed with where and the item's path.
 * @param {PhysicsWorld} world @param {SceneDocument} doc @param {string} where
 * @returns {Map<string, number>}
 */
function buildInto(world, doc, where) {
  /** @type {Map<string, number>} */
  const ids = new Map()
  doc.bodies.forEach((b, i) => {
    const path = `${where}: bodies[${i}] (${b.id})`
    const opts = options(b, BODY_META)
    const spawn = /** @type {(w: PhysicsWorld, o: any) => number} */ (SPAWN[b.shape])
    const e = blame(path, () => spawn(world, opts))
    if (b.label !== undefined)
      blame(`${path}.label`, () => setLabel(world, e, /** @type {string} */ (b.label)))
    if (b.sprite !== undefined)
      blame(`${path}.sprite`, () => setSprite(world, e, /** @type {string} */ (b.sprite)))
    if (b.tint !== undefined) blame(`${path}.tint`, () => setTint(world, e, /** @type {number} */ (b.tint)))
    if (b.fixedRotation) blame(`${path}.fixedRotation`, () => setFixedRotation(world, e, true))
    if (b.keepAwake) blame(`${path}.keepAwake`, () => keepAwake(world, e, true))
    ids.set(b.id, e)
  })
  doc.joints.forEach((j, i) => {
    const opts = options(j, JOINT_META)
    opts.a = j.a === null ? 0 : ids.get(j.a)
    opts.b = j.b === null ? 0 : ids.get(j.b)
    const spawn = /** @type {(w: PhysicsWorld, o: any) => number} */ (JOINT_SPAWN[j.kind])
    ids.set(
      j.id,
      blame(`${where}: joints[${i}] (${j.id})`, () => spawn(world, opts)),
    )
  })
  return ids
}

/**
 * An item's spawn options: a copy without the document's own fields.
 * @param {Record<string, unknown>} item @param {readonly string[]} meta
 * @returns {Record<string, unknown>}
 */
function options(item, meta) {
  /** @type {Record<string, unknown>} */
  const o = {}
  for (const [k, v] of Object.entries(item)) if (!meta.includes(k)) o[k] = clone(v)
  return o
}

/**
 * @template T @param {string} path @param {() => T} fn @returns {T}
 */
function blame(path, fn) {
  try {
    return fn()
  } catch (err) {
    throw new Error(`${path}: ${err instanceof Error ? err.message : String(err)}`)
  }
}

/**
 * Checks a document the way building it would: its structure, its settings (resolveSettings) and
 * every option (built into a scratch world with the library's own validation). Returns doc;
 * throws the first error, naming the item.
 * @param {unknown} doc
 * @returns {SceneDocument}
 */
export function checkDocument(doc) {
  return checkAs('checkDocument', doc)
}

/**
 * checkDocument with errors prefixed by `where` (the public function that called it).
 * @param {string} where @param {unknown} doc
 * @returns {SceneDocument}
 */
function checkAs(where, doc) {
  const d = validateAs(where, doc)
  const settings = blame(`${where}: settings`, () => resolveSettings(/** @type {any} */ (d.settings)))
  const world = createPhysicsWorld({
    ...settings,
    capacity: Math.max(settings.capacity, 2 * (d.bodies.length + d.joints.length) + 64),
  })
  buildInto(world, d, where)
  return d
}

/**
 * The document as JSON text, keys in a fixed order (format, version, settings, bodies, joints,
 * properties), two-space indented: the file the editor saves.
 * @param {SceneDocument} doc
 * @returns {string}
 */
export function serializeDocument(doc) {
  const d = validateAs('serializeDocument', doc)
  return `${JSON.stringify(
    {
      format: d.format,
      version: d.version,
      settings: d.settings,
      bodies: d.bodies,
      joints: d.joints,
      properties: d.properties,
    },
    null,
    2,
  )}\n`
}

/**
 * A document from JSON text (a saved file), checked like checkDocument: the first bad field is
 * named and nothing is returned.
 * @param {string} text
 * @returns {SceneDocument}
 */
export function parseDocument(text) {
  if (typeof text !== 'string') throw new Error(`parseDocument: text must be a string, got ${show(text)}`)
  /** @type {unknown} */
  let data
  try {
    data = JSON.parse(text)
  } catch (err) {
    throw new Error(`parseDocument: not JSON (${err instanceof Error ? err.message : String(err)})`)
  }
  return checkAs('parseDocument', data)
}

/**
 * Apply one edit; returns the new document and the edit that undoes it. The edit is refused (it
 * throws, naming the field, and nothing changes: documents are never changed in place) when the
 * result is not a valid document. Removing a body removes the joints that name it too (its
 * inverse puts them back where they were).
 * @param {SceneDocument} doc @param {DocumentEdit} edit
 * @returns {{ doc: SceneDocument, inverse: DocumentEdit }}
 */
export function applyEdit(doc, edit) {
  const where = 'applyEdit'
  if (!isRecord(edit) || typeof edit.op !== 'string')
    throw new Error(`${where}: an edit must be { op, … }, got ${show(edit)}`)
  const d = clone(validateAs(where, doc))
  /** @type {DocumentEdit} */
  let inverse
  switch (edit.op) {
    case 'addBody':
    case 'addJoint': {
      const list = edit.op === 'addBody' ? d.bodies : d.joints
      const item = edit.op === 'addBody' ? edit.body : edit.joint
      if (!isRecord(item)) throw new Error(`${where}: ${edit.op} needs an object, got ${show(item)}`)
      checkJson(where, edit.op === 'addBody' ? 'body' : 'joint', item)
      const at = edit.index ?? list.length
      if (!(Number.isInteger(at) && at >= 0 && at <= list.length))
        throw new Error(
          `${where}: ${edit.op}.index must be an integer 0..${list.length}, got ${show(edit.index)}`,
        )
      list.splice(at, 0, /** @type {any} */ (clone(item)))
      inverse = edit.op === 'addBody' ? { op: 'removeBody', id: item.id } : { op: 'removeJoint', id: item.id }
      break
    }
    case 'removeBody': {
      const i = indexOf(d.bodies, edit.id, where, 'body')
      const body = d.bodies[i]
      /** @type {DocumentEdit[]} */
      const back = [{ op: 'addBody', body, index: i }]
      // the joints that name it go with it, and come back at their places
      for (let k = 0; k < d.joints.length; k++) {
        const j = d.joints[k]
        if (j.a === edit.id || j.b === edit.id) back.push({ op: 'addJoint', joint: j, index: k })
      }
      d.joints = d.joints.filter((j) => j.a !== edit.id && j.b !== edit.id)
      d.bodies.splice(i, 1)
      inverse = back.length === 1 ? back[0] : { op: 'batch', edits: back }
      break
    }
    case 'removeJoint': {
      const i = indexOf(d.joints, edit.id, where, 'joint')
      inverse = { op: 'addJoint', joint: d.joints[i], index: i }
      d.joints.splice(i, 1)
      break
    }
    case 'setBody':
    case 'setJoint': {
      const list = edit.op === 'setBody' ? d.bodies : d.joints
      const item = /** @type {Record<string, unknown>} */ (
        list[indexOf(list, edit.id, where, edit.op === 'setBody' ? 'body' : 'joint')]
      )
      if (!isRecord(edit.changes))
        throw new Error(`${where}: ${edit.op}.changes must be an object, got ${show(edit.changes)}`)
      checkJson(where, 'changes', edit.changes)
      if ('id' in edit.changes)
        throw new Error(`${where}: ${edit.op} cannot change an id (remove and add instead)`)
      inverse = { op: edit.op, id: edit.id, changes: swap(item, edit.changes) }
      break
    }
    case 'setSettings':
    case 'setProperties': {
      const target = edit.op === 'setSettings' ? d.settings : d.properties
      if (!isRecord(edit.changes))
        throw new Error(`${where}: ${edit.op}.changes must be an object, got ${show(edit.changes)}`)
      checkJson(where, 'changes', edit.changes)
      inverse = { op: edit.op, changes: swap(target, edit.changes) }
      break
    }
    case 'batch': {
      if (!Array.isArray(edit.edits))
        throw new Error(`${where}: batch.edits must be an array, got ${show(edit.edits)}`)
      let cur = d
      /** @type {DocumentEdit[]} */
      const back = []
      for (const e of edit.edits) {
        const r = applyEdit(cur, e)
        cur = r.doc
        back.unshift(r.inverse)
      }
      return { doc: cur, inverse: { op: 'batch', edits: back } }
    }
    default:
      throw new Error(`${where}: unknown op ${show(/** @type {any} */ (edit).op)}`)
  }
  return { doc: validateAs(where, d), inverse }
}

/**
 * Writes changes into target (a value of null or undefined removes the key) and returns the
 * changes that put the old values back.
 * @param {Record<string, unknown>} target @param {Record<string, unknown>} changes
 * @returns {Record<string, unknown>}
 */
function swap(target, changes) {
  /** @type {Record<string, unknown>} */
  const old = {}
  for (const [k, v] of Object.entries(changes)) {
    old[k] = Object.hasOwn(target, k) ? target[k] : null
    if (v === null || v === undefined) delete target[k]
    else target[k] = clone(v)
  }
  return old
}

/**
 * @param {{ id: string }[]} list @param {unknown} id @param {string} where @param {string} what
 * @returns {number}
 */
function indexOf(list, id, where, what) {
  const i = list.findIndex((x) => x.id === id)
  if (i < 0) throw new Error(`${where}: no ${what} with id ${show(id)}`)
  return i
}

/**
 * An undo history over a document: apply(edit) makes the edit (a refused one changes nothing and
 * throws), undo() and redo() step back and forth, unlimited; a new edit after an undo drops the
 * redo branch. With `check` (the default) an edit is also judged by the library's own validation
 * (checkDocument: a value a spawn function refuses is refused here with its message), as the
 * editor's inspector needs; without it only the structure is checked.
 * @param {SceneDocument} doc @param {{ check?: boolean }} [o]
 */
export function createHistory(doc, o = {}) {
  const check = o.check ?? true
  let current = clone(validateAs('createHistory', doc))
  /** @type {{ edit: DocumentEdit, inverse: DocumentEdit }[]} */
  const done = []
  /** @type {{ edit: DocumentEdit, inverse: DocumentEdit }[]} */
  const undone = []
  return {
    /** the document now */
    get doc() {
      return current
    },
    get canUndo() {
      return done.length > 0
    },
    get canRedo() {
      return undone.length > 0
    },
    /** @param {DocumentEdit} edit */
    apply(edit) {
      const r = applyEdit(current, edit)
      if (check) checkAs('createHistory', r.doc)
      current = r.doc
      done.push({ edit: clone(edit), inverse: r.inverse })
      undone.length = 0
      return current
    },
    undo() {
      const last = done.pop()
      if (!last) return current
      current = applyEdit(current, last.inverse).doc
      undone.push(last)
      return current
    },
    redo() {
      const next = undone.pop()
      if (!next) return current
      const r = applyEdit(current, next.edit)
      current = r.doc
      done.push({ edit: next.edit, inverse: r.inverse })
      return current
    },
  }
}

/**
 * A scene (defineScene) that builds the document: its settings are the document's, its setup
 * buildDocument, so the gallery, runScene, the `sim` CLI and snapshots take a document like any
 * scene; its assets are the sprites its bodies show. systems: what the scene runs (usually
 * rigidBodySystems from 'bitphys/systems'). Its metrics: the number of bodies, their kinetic energy (J), and the position (m) of every body
 * the document names (`<name>.x`, `<name>.y`).
 * @param {SceneDocument} doc
 * @param {{ systems: readonly import('./pipeline.js').System[], id?: string, title?: string }} o
 */
export function sceneFromDocument(doc, o) {
  const where = 'sceneFromDocument'
  if (!isRecord(o)) throw new Error(`${where}: options must be an object, got ${show(o)}`)
  for (const k of Object.keys(o))
    if (!['systems', 'id', 'title'].includes(k)) throw new Error(`${where}: unknown key '${k}'`)
  if (!Array.isArray(o.systems) || o.systems.length === 0)
    throw new Error(`${where}: systems must be a non-empty array of systems, got ${show(o.systems)}`)
  for (const k of /** @type {const} */ (['id', 'title']))
    if (o[k] !== undefined && typeof o[k] !== 'string')
      throw new Error(`${where}: ${k} must be a string, got ${show(o[k])}`)
  const d = clone(checkAs(where, doc))
  const settings = resolveSettings(/** @type {any} */ (d.settings))
  const n = d.bodies.length + d.joints.length
  return blame(where, () =>
    defineScene({
      id: o.id ?? 'document',
      title: o.title ?? (typeof d.properties.title === 'string' ? d.properties.title : 'Scene document'),
      systems: o.systems,
      settings: { ...d.settings, capacity: Math.max(settings.capacity, 2 * n + 64) },
      // the sprites its bodies show are the scene's images (setSprite takes only those)
      ...spriteAssets(d),
      // the document's ids → entities, kept by snapshots
      state: resourceState('document'),
      setup(world) {
        world.resources.document = { ids: Object.fromEntries(buildInto(world, d, 'sceneFromDocument')) }
      },
      metrics(world) {
        const ids = /** @type {{ ids: Record<string, number> }} */ (world.resources.document).ids
        const c = world.components
        let kinetic = 0
        for (const e of world.q.dynamic.dense) {
          const v2 = c.Velocity.x[e] ** 2 + c.Velocity.y[e] ** 2
          const w = c.AngularVelocity.value[e]
          const I = c.Mass.invInertia[e] > 0 ? 1 / c.Mass.invInertia[e] : 0
          kinetic += 0.5 * c.Mass.mass[e] * v2 + 0.5 * I * w * w
        }
        /** @type {Record<string, number>} */
        const m = { bodies: d.bodies.length, kinetic }
        for (const b of d.bodies)
          if (b.name !== undefined) {
            m[`${b.name}.x`] = c.Position.x[ids[b.id]]
            m[`${b.name}.y`] = c.Position.y[ids[b.id]]
          }
        return m
      },
    }),
  )
}

/**
 * `{ assets }`: the sprites the document's bodies show, each once, in document order ({} if none).
 * @param {SceneDocument} d
 * @returns {{ assets?: string[] }}
 */
function spriteAssets(d) {
  const assets = [...new Set(d.bodies.flatMap((b) => (typeof b.sprite === 'string' ? [b.sprite] : [])))]
  return assets.length > 0 ? { assets } : {}
}

/** spawn function names, for exported modules */
const SPAWN_NAME = Object.freeze({
  circle: 'spawnCircle',
  box: 'spawnBox',
  capsule: 'spawnCapsule',
  polygon: 'spawnPolygon',
  chain: 'spawnChain',
  compound: 'spawnCompound',
  concave: 'spawnConcave',
})
const JOINT_SPAWN_NAME = Object.freeze({
  distance: 'spawnDistanceJoint',
  rope: 'spawnRopeJoint',
  revolute: 'spawnRevoluteJoint',
  weld: 'spawnWeldJoint',
  prismatic: 'spawnPrismaticJoint',
  wheel: 'spawnWheelJoint',
  motor: 'spawnMotorJoint',
})

/** names an exported module may not give a variable */
const RESERVED = new Set(
  'world break case catch class const continue debugger default delete do else export extends false finally for function if import in instanceof new null return super switch this throw true try typeof var void while with yield let static await enum implements interface package private protected public arguments eval rigidBodySystems defineScene setLabel setSprite setTint setFixedRotation keepAwake'.split(
    ' ',
  ),
)

/**
 * The document as the source of a scene module (`defineScene`) to drop into `scenes/`: one spawn
 * call per body and joint, in document order, with the document's options written out, so the
 * scene builds the same world as buildDocument to the bit and reads as code a game can grow
 * from. It imports from 'bitphys' and runs rigidBodySystems.
 * @param {SceneDocument} doc @param {{ id: string, title?: string }} o
 * @returns {string}
 */
export function exportSceneModule(doc, o) {
  const where = 'exportSceneModule'
  const d = checkAs(where, doc)
  if (!isRecord(o) || typeof o.id !== 'string' || !/^[a-z0-9-]+$/.test(o.id))
    throw new Error(`${where}: id must match [a-z0-9-]+, got ${show(isRecord(o) ? o.id : o)}`)
  if (o.title !== undefined && typeof o.title !== 'string')
    throw new Error(`${where}: title must be a string, got ${show(o.title)}`)
  const title = o.title ?? (typeof d.properties.title === 'string' ? d.properties.title : o.id)
  /** @type {Set<string>} */
  const used = new Set()
  /** @type {Map<string, string>} */
  const names = new Map()
  for (const b of d.bodies) {
    let base = b.id.replace(/[^\w]/g, '_')
    if (!/^[A-Za-z_]/.test(base)) base = `_${base}`
    let v = base
    for (let k = 2; used.has(v) || RESERVED.has(v) || v.startsWith('spawn'); k++) v = `${base}${k}`
    used.add(v)
    names.set(b.id, v)
  }
  const lines = []
  /** @type {Set<string>} */
  const calls = new Set()
  for (const b of d.bodies) {
    const fn = SPAWN_NAME[b.shape]
    const v = names.get(b.id)
    calls.add(fn)
    lines.push(`    const ${v} = ${fn}(world, ${JSON.stringify(options(b, BODY_META))})`)
    for (const [k, setter] of /** @type {const} */ ([
      ['label', 'setLabel'],
      ['sprite', 'setSprite'],
      ['tint', 'setTint'],
      ['fixedRotation', 'setFixedRotation'],
      ['keepAwake', 'keepAwake'],
    ]))
      if (b[k] !== undefined && b[k] !== false) {
        calls.add(setter)
        lines.push(`    ${setter}(world, ${v}, ${JSON.stringify(b[k])})`)
      }
  }
  for (const j of d.joints) {
    const fn = JOINT_SPAWN_NAME[j.kind]
    calls.add(fn)
    const opts = JSON.stringify(options(j, JOINT_META)).slice(1, -1)
    const a = j.a === null ? '0' : names.get(j.a),
      b = j.b === null ? '0' : names.get(j.b)
    lines.push(`    ${fn}(world, { a: ${a}, b: ${b}${opts ? `, ${opts}` : ''} })`)
  }
  const settings = JSON.stringify({
    ...d.settings,
    capacity: Math.max(
      resolveSettings(/** @type {any} */ (d.settings)).capacity,
      2 * (d.bodies.length + d.joints.length) + 64,
    ),
  })
  const sprites = spriteAssets(d).assets
  const assets = sprites ? `\n  assets: ${JSON.stringify(sprites)},` : ''
  return `// Exported from a scene document (bitphys-scene version ${d.version}); edit freely.
import { ${['defineScene', ...[...calls].sort()].join(', ')} } from 'bitphys'
import { rigidBodySystems } from 'bitphys/systems'

export default defineScene({
  id: ${JSON.stringify(o.id)},
  title: ${JSON.stringify(title)},
  systems: rigidBodySystems,
  settings: ${settings},${assets}
  setup(world) {
${lines.join('\n')}
  },
})
`
}
