/**
 * The snapshot's codec: how state becomes plain JSON and is read back, checked. src/snapshot.js
 * uses it for the world's own state, and every system, module or scene that keeps state uses it
 * in its `state: { save, load }` declaration (src/pipeline.js SystemState), so no part of the
 * engine needs to know another's layout.
 *
 * - Typed arrays are packed as base64 of their bytes (pack / unpackInto), so every bit survives
 *   JSON (−0, NaN payloads, subnormals; a JSON number would lose −0).
 * - Objects are read through known names only (record): '__proto__' or 'constructor' keys are
 *   never honoured, and an unknown key is an error naming it.
 * - Plain data (numbers, strings, booleans, null, arrays, plain objects, typed arrays, Map, Set)
 *   round-trips through encodeValue / decodeValue bit for bit; resourceState(name) is a ready
 *   save/load pair for a world.resources entry made of plain data (a scene's level state).
 * Every reader throws an Error that names the field (`restore: systems.updateSleep.first ...`).
 */

import { callerName, quoted } from './validate.js'

/** @typedef {import('./world.js').PhysicsWorld} PhysicsWorld */
/** @typedef {{ type: string, length: number, data: string }} PackedArray */

/**
 * What a state's load(world, data, ctx) gets besides its data: the entity range of the snapshot
 * and a checker for ids that must name live entities.
 * @typedef {object} RestoreContext
 * @property {string} where        the field being read ('restore: systems.updateSleep'), for errors
 * @property {number} maxId        largest entity id in the snapshot
 * @property {number} n            maxId + 1: how many per-entity slots the arrays hold
 * @property {(where: string, v: unknown, zeroOk?: boolean) => number} liveId  v as an id alive in
 *   the snapshot (0 allowed when zeroOk), else throws naming `where`
 */

/**
 * What a state's save(world, ctx) gets: the entity range being saved (per-entity arrays are
 * saved over ids 0..n-1 only).
 * @typedef {object} SaveContext
 * @property {number} maxId  largest entity id the world has used
 * @property {number} n      maxId + 1
 */

/** Largest count (list entries, array elements) a snapshot may declare. */
export const MAX_COUNT = 1 << 24

export const TYPED = /** @type {const} */ ({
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

/** @typedef {ArrayBufferView & ArrayLike<number>} AnyTyped */

/**
 * The first n elements of a typed array, as JSON.
 * @param {AnyTyped} arr @param {number} n elements to keep
 * @returns {PackedArray}
 */
export function pack(arr, n) {
  const per = /** @type {any} */ (arr).BYTES_PER_ELEMENT
  const bytes = new Uint8Array(arr.buffer, arr.byteOffset, n * per)
  return { type: arr.constructor.name, length: n, data: toBase64(bytes) }
}

/**
 * Decode a packed array into `into` (its type must match), n elements, checked.
 * @param {string} where @param {unknown} p @param {AnyTyped} into @param {number} n
 */
export function unpackInto(where, p, into, n) {
  const o = record(where, p, ['type', 'length', 'data'])
  if (o.type !== into.constructor.name)
    throw new Error(`${where}: type must be ${into.constructor.name}, got ${String(o.type)}`)
  if (o.length !== n) throw new Error(`${where}: length must be ${n}, got ${String(o.length)}`)
  if (n > into.length) throw new Error(`${where}: length ${n} exceeds the store's ${into.length}`)
  const per = /** @type {any} */ (into).BYTES_PER_ELEMENT
  const bytes = fromBase64(where, /** @type {string} */ (o.data), n * per)
  const Ctor = /** @type {any} */ (TYPED)[/** @type {string} */ (o.type)]
  const dst = /** @type {any} */ (into)
  dst.set(new Ctor(bytes.buffer, 0, n))
}

/**
 * A packed array of any length up to `max`, decoded into a new array of the given type.
 * @template {keyof typeof TYPED} T
 * @param {string} where @param {unknown} p @param {T} type @param {number} max
 * @returns {InstanceType<(typeof TYPED)[T]>}
 */
export function unpackNew(where, p, type, max) {
  const o = record(where, p, ['type', 'length', 'data'])
  const n = int(`${where}.length`, o.length, 0, max)
  const out = /** @type {any} */ (new TYPED[type](n))
  unpackInto(where, o, out, n)
  return out
}

/**
 * A plain object with exactly (a subset of) the known keys; read only through them.
 * @param {string} where @param {unknown} v @param {readonly string[]} keys
 * @returns {Record<string, unknown>}
 */
export function record(where, v, keys) {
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

/**
 * record() that also requires every key.
 * @param {string} where @param {unknown} v @param {readonly string[]} keys
 * @returns {Record<string, unknown>}
 */
export function fullRecord(where, v, keys) {
  const o = record(where, v, keys)
  for (const k of keys) if (!Object.hasOwn(o, k)) throw new Error(`${where}.${k} is missing`)
  return o
}

/** @param {string} where @param {unknown} v @param {number} lo @param {number} hi @returns {number} */
export function int(where, v, lo, hi) {
  if (typeof v !== 'number' || !Number.isInteger(v) || v < lo || v > hi)
    throw new Error(`${where} must be an integer in ${lo}..${hi}, got ${String(v)}`)
  return v
}

/** @param {string} where @param {unknown} v @param {number} max @returns {unknown[]} */
export function list(where, v, max) {
  if (!Array.isArray(v)) throw new Error(`${where} must be an array, got ${String(v)}`)
  if (v.length > max) throw new Error(`${where}: at most ${max} entries, got ${v.length}`)
  return v
}

/** @param {string} where @param {unknown} v @returns {number} */
export function num(where, v) {
  if (typeof v !== 'number' || !Number.isFinite(v))
    throw new Error(`${where} must be a finite number, got ${String(v)}`)
  return v
}

/** @param {string} where @param {unknown} v @returns {boolean} */
export function bool(where, v) {
  if (typeof v !== 'boolean') throw new Error(`${where} must be true or false, got ${String(v)}`)
  return v
}

/** @param {string} where @param {unknown} v @returns {string} */
export function str(where, v) {
  if (typeof v !== 'string') throw new Error(`${where} must be a string, got ${String(v)}`)
  return v
}

/** Deepest nesting encodeValue follows (a cycle is an error, not a hang). */
const MAX_DEPTH = 64

/**
 * Plain data as JSON that decodeValue turns back into the same value, bit for bit: numbers JSON
 * cannot write (−0, NaN, ±Infinity) are tagged, typed arrays packed, Map and Set listed.
 * Anything else (a function, a class instance, a cycle) is an error naming its path: such a
 * value is not game state a snapshot can hold (rebuild it in the system's setup instead).
 * @param {string} where @param {unknown} v @param {number} [depth]
 * @returns {unknown}
 */
export function encodeValue(where, v, depth = 0) {
  if (depth === 0) callerName('encodeValue', where)
  if (depth > MAX_DEPTH) throw new Error(`${where}: nested more than ${MAX_DEPTH} deep (a cycle?)`)
  if (v === null || typeof v === 'string' || typeof v === 'boolean') return v
  if (v === undefined) return { $: 'undefined' }
  if (typeof v === 'number')
    return Number.isFinite(v) && !Object.is(v, -0) ? v : { $: 'number', v: String(v === 0 ? '-0' : v) }
  if (typeof v !== 'object') throw new Error(`${where}: a ${typeof v} cannot be saved`)
  if (Array.isArray(v)) return v.map((x, i) => encodeValue(`${where}[${i}]`, x, depth + 1))
  if (ArrayBuffer.isView(v) && Object.hasOwn(TYPED, v.constructor.name)) {
    const t = /** @type {AnyTyped} */ (v)
    return { $: 'typed', v: pack(t, t.length) }
  }
  if (v instanceof Map)
    return {
      $: 'map',
      v: [...v].map(([k, x], i) => [
        encodeValue(`${where}<key ${i}>`, k, depth + 1),
        encodeValue(`${where}.get(${String(k)})`, x, depth + 1),
      ]),
    }
  if (v instanceof Set)
    return { $: 'set', v: [...v].map((x, i) => encodeValue(`${where}<item ${i}>`, x, depth + 1)) }
  const proto = Object.getPrototypeOf(v)
  if (proto !== Object.prototype && proto !== null)
    throw new Error(
      `${where}: a ${proto?.constructor?.name ?? 'class'} instance cannot be saved (plain data only)`,
    )
  /** @type {Record<string, unknown>} */
  const out = {}
  for (const [k, x] of Object.entries(v)) out[k] = encodeValue(`${where}.${k}`, x, depth + 1)
  return { $: 'object', v: out }
}

const FORBIDDEN_KEYS = ['__proto__', 'constructor', 'prototype']

/**
 * The value encodeValue wrote, checked (a tampered tag or key is an error naming the path).
 * @param {string} where @param {unknown} v @param {number} [depth]
 * @returns {unknown}
 */
export function decodeValue(where, v, depth = 0) {
  if (depth === 0) callerName('decodeValue', where)
  if (depth > MAX_DEPTH) throw new Error(`${where}: nested more than ${MAX_DEPTH} deep`)
  if (v === null || typeof v === 'string' || typeof v === 'boolean') return v
  if (typeof v === 'number') return num(where, v)
  if (Array.isArray(v))
    return list(where, v, MAX_COUNT).map((x, i) => decodeValue(`${where}[${i}]`, x, depth + 1))
  const o = record(where, v, ['$', 'v'])
  switch (o.$) {
    case 'undefined':
      return undefined
    case 'number': {
      const s = o.v
      if (s !== '-0' && s !== 'NaN' && s !== 'Infinity' && s !== '-Infinity')
        throw new Error(`${where}: a tagged number must be -0, NaN, Infinity or -Infinity, got ${String(s)}`)
      return s === '-0' ? -0 : Number(s)
    }
    case 'typed': {
      const p = record(`${where}.v`, o.v, ['type', 'length', 'data'])
      const type = str(`${where}.v.type`, p.type)
      if (!Object.hasOwn(TYPED, type))
        throw new Error(`${where}.v.type must be a typed array name, got ${type}`)
      return unpackNew(`${where}.v`, p, /** @type {keyof typeof TYPED} */ (type), MAX_COUNT)
    }
    case 'map':
      return new Map(
        list(`${where}.v`, o.v, MAX_COUNT).map((e, i) => {
          const kv = list(`${where}.v[${i}]`, e, 2)
          if (kv.length !== 2) throw new Error(`${where}.v[${i}] must be [key, value]`)
          return [
            decodeValue(`${where}.v[${i}][0]`, kv[0], depth + 1),
            decodeValue(`${where}.v[${i}][1]`, kv[1], depth + 1),
          ]
        }),
      )
    case 'set':
      return new Set(
        list(`${where}.v`, o.v, MAX_COUNT).map((x, i) => decodeValue(`${where}.v[${i}]`, x, depth + 1)),
      )
    case 'object': {
      const src = o.v
      if (src === null || typeof src !== 'object' || Array.isArray(src))
        throw new Error(`${where}.v must be an object, got ${String(src)}`)
      /** @type {Record<string, unknown>} */
      const out = {}
      for (const k of Object.keys(src)) {
        if (FORBIDDEN_KEYS.includes(k)) throw new Error(`${where}: key '${k}' is not allowed`)
        out[k] = decodeValue(`${where}.${k}`, /** @type {any} */ (src)[k], depth + 1)
      }
      return out
    }
    default:
      throw new Error(
        `${where}.$ must be one of undefined, number, typed, map, set, object, got ${String(o.$)}`,
      )
  }
}

/**
 * A state declaration (src/pipeline.js SystemState) for world.resources entries made of plain
 * data (encodeValue): a scene's level state, a game's score. Saved and put back whole; the ids
 * it holds are the scene's own business (restore checks only that they decode).
 * @param {...string} names the world.resources keys the system owns
 * @returns {import('./pipeline.js').SystemState}
 */
export function resourceState(...names) {
  if (
    names.length === 0 ||
    !names.every((k) => typeof k === 'string' && k !== '' && !FORBIDDEN_KEYS.includes(k))
  )
    throw new Error(`resourceState: names must be world.resources keys, got ${quoted(names)}`)
  return Object.freeze({
    /** @param {PhysicsWorld} world */
    save(world) {
      const R = /** @type {Record<string, unknown>} */ (world.resources)
      /** @type {Record<string, unknown>} */
      const out = {}
      for (const k of names) out[k] = encodeValue(`resources.${k}`, R[k])
      return out
    },
    /** @param {PhysicsWorld} world @param {unknown} data @param {RestoreContext} ctx */
    load(world, data, ctx) {
      const o = fullRecord(ctx.where, data, names)
      const R = /** @type {Record<string, unknown>} */ (world.resources)
      for (const k of names) R[k] = decodeValue(`${ctx.where}.${k}`, o[k])
    },
  })
}
