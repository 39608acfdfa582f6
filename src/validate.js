/**
 * The one validation layer of the public API (docs/architecture.md, "House rules"). Every public
 * function checks its arguments here before it touches the world, and a bad one throws an Error
 * naming the function (`where`), the field and the value, so the world is left exactly as it
 * was. Checks run at the API boundary only (spawn, joint, apply*, control and query calls),
 * never per step.
 *
 * Bounds where the physics breaks down, not only where arithmetic overflows:
 * - MAX_LENGTH (1e6 m): sizes (radius, width, height, length, an outline's extent).
 *   Past it a shape's area or inertia overflow the mass limits, and the slop (5 mm) is below
 *   the double precision of its coordinates' sums.
 * - MAX_COORD (1e9 m): positions, anchors and vertices (an outline may be given in level
 *   coordinates, far from its body's origin; decomposition is relative to its size); a body further out has no precision left for
 *   its contacts (an ulp of 1e9 is 1.2e-7 m, and squared distances overflow past 1e154).
 * - MAX_STIFFNESS (1e12 N/m): spring stiffness and damping (N·s/m). An explicit spring is
 *   stable only while k·dt²/m stays below about 4: at the default step that is 1.4e4 N/m per kg,
 *   so 1e12 is already unstable for any body under 7e7 kg; a larger value can only be a mistake
 *   (k = 1e200 makes the force overflow to Infinity).
 * - MAX_SPEED (1e6 m/s, and rad/s for spins): velocities given, and the velocity an impulse
 *   leaves (a body that crosses 1.7e4 m in one step outruns every continuous-collision margin).
 * - MAX_APPLIED (1e24 N, N·m): forces and torques applied (the mass limit, 1e15 kg, at 1e9 m/s²);
 *   1e200 overflows the solver's sums to NaN in one step.
 * - MAX_HERTZ (1e6 Hz) for soft joints, MAX_FORCE (1e15 N) for a pointer joint's given force limit.
 * - MAX_ANGLE (1e6 rad) for joint angles (a revolute joint's limits): its angle is not wrapped,
 *   and an ulp of 1e6 rad is 1.2e-10 rad.
 */

export const MAX_LENGTH = 1e6
export const MAX_COORD = 1e9
export const MAX_STIFFNESS = 1e12
export const MAX_HERTZ = 1e6
export const MAX_SPEED = 1e6
export const MAX_APPLIED = 1e24
export const MAX_FORCE = 1e15
export const MAX_ANGLE = 1e6

/**
 * Worlds made by createPhysicsWorld (or restore): the world argument of every public function
 * must be one of these (a plain object that only looks like one is refused).
 * @type {WeakSet<object>}
 */
export const WORLDS = new WeakSet()

/**
 * A value as an error message shows it: never throws (a Symbol, a BigInt, an object with a
 * throwing toString), short.
 * @param {unknown} v
 * @returns {string}
 */
export function show(v) {
  // a string is marked as one: "got 1" for x: "1" would read as a number
  if (typeof v === 'string') return `${v.length > 40 ? `${v.slice(0, 40)}…` : v} (a string)`
  if (typeof v === 'bigint') return `${v}n`
  if (typeof v === 'symbol') return v.toString()
  if (typeof v === 'function') return 'a function'
  if (Array.isArray(v)) return `an array of length ${v.length}`
  if (v !== null && typeof v === 'object') {
    if (WORLDS.has(v)) return 'a world'
    if (ArrayBuffer.isView(v)) return `a ${v.constructor.name}`
    try {
      const keys = Object.keys(v)
      return keys.length
        ? `an object { ${keys.slice(0, 6).join(', ')}${keys.length > 6 ? ', …' : ''} }`
        : '{}'
    } catch {
      return 'an object'
    }
  }
  return String(v)
}

/**
 * show() with strings quoted (JSON), for messages about names and paths.
 * @param {unknown} v
 * @returns {string}
 */
export function quoted(v) {
  if (typeof v === 'string') return JSON.stringify(v.length > 200 ? `${v.slice(0, 200)}…` : v)
  if (Array.isArray(v) && v.length <= 8 && v.every((x) => typeof x === 'string' || typeof x === 'number'))
    return `[${v.map((x) => quoted(x)).join(',')}]`
  return show(v)
}

/**
 * The world argument of `where`: a world createPhysicsWorld or restore made.
 * @param {string} where @param {unknown} world
 * @returns {import('./world.js').PhysicsWorld}
 */
export function checkWorld(where, world) {
  if (world === null || typeof world !== 'object' || !WORLDS.has(world))
    throw new Error(`${where}: world must be a world made by createPhysicsWorld, got ${show(world)}`)
  return /** @type {import('./world.js').PhysicsWorld} */ (world)
}

/**
 * Options must be a plain object with only the known keys (a typo must not fall back to a
 * default); returns it.
 * @template {object} T
 * @param {string} where @param {T} o @param {readonly string[]} known
 * @param {string} [what] what the object is, for the message (default 'options')
 * @returns {T}
 */
export function checkOptions(where, o, known, what = 'options') {
  callerName('checkOptions', where)
  if (!Array.isArray(known))
    throw new Error(`checkOptions: known must be an array of option names, got ${show(known)}`)
  if (o === null || typeof o !== 'object' || Array.isArray(o) || WORLDS.has(o))
    throw new Error(`${where}: ${what} must be an object, got ${show(o)}`)
  for (const k of Object.keys(o)) {
    if (!known.includes(k))
      throw new Error(
        `${where}: unknown ${what === 'options' ? 'option' : `key of ${what}`} '${k}'; valid ones are ${known.join(', ')}`,
      )
  }
  return o
}

/**
 * A number: type number, finite, and in [min, max] (either bound optional).
 * @param {string} where @param {string} key @param {unknown} v
 * @param {number} [min] inclusive lower bound @param {number} [max] inclusive upper bound
 * @returns {number}
 */
export function num(where, key, v, min, max) {
  if (typeof v !== 'number' || !Number.isFinite(v))
    throw new Error(`${where}: ${key} must be a finite number, got ${show(v)}`)
  if ((min !== undefined && v < min) || (max !== undefined && v > max))
    throw new Error(
      `${where}: ${key} must be ${min === undefined ? `<= ${max}` : max === undefined ? `>= ${min}` : `in ${min}..${max}`}, got ${v}`,
    )
  return v
}

/** @param {string} where @param {string} key @param {unknown} v @returns {number} */
export function finite(where, key, v) {
  return num(where, key, v)
}

/** @param {string} where @param {string} key @param {unknown} v @param {number} [max] @returns {number} */
export function positive(where, key, v, max) {
  const x = num(where, key, v)
  if (!(x > 0)) throw new Error(`${where}: ${key} must be > 0, got ${x}`)
  if (max !== undefined && x > max) throw new Error(`${where}: ${key} must be at most ${max}, got ${x}`)
  return x
}

/** @param {string} where @param {string} key @param {unknown} v @param {number} [max] @returns {number} */
export function nonNegative(where, key, v, max) {
  const x = num(where, key, v)
  if (x < 0) throw new Error(`${where}: ${key} must be >= 0, got ${x}`)
  if (max !== undefined && x > max) throw new Error(`${where}: ${key} must be at most ${max}, got ${x}`)
  return x
}

/** A size (m): > 0 and at most MAX_LENGTH. @param {string} where @param {string} key @param {unknown} v */
export function size(where, key, v) {
  return positive(where, key, v, MAX_LENGTH)
}

/** A coordinate (m): finite, |v| ≤ MAX_COORD. @param {string} where @param {string} key @param {unknown} v */
export function coord(where, key, v) {
  return num(where, key, v, -MAX_COORD, MAX_COORD)
}

/**
 * An integer in lo..hi.
 * @param {string} where @param {string} key @param {unknown} v @param {number} lo @param {number} hi
 * @returns {number}
 */
export function integer(where, key, v, lo, hi) {
  if (typeof v !== 'number' || !Number.isInteger(v) || v < lo || v > hi)
    throw new Error(`${where}: ${key} must be an integer in ${lo}..${hi}, got ${show(v)}`)
  return v
}

/** @param {string} where @param {string} key @param {unknown} v @returns {boolean} */
export function bool(where, key, v) {
  if (typeof v !== 'boolean') throw new Error(`${where}: ${key} must be true or false, got ${show(v)}`)
  return v
}

/** A colour 0xRRGGBB. @param {string} where @param {string} key @param {unknown} v @returns {number} */
export function color(where, key, v) {
  if (typeof v !== 'number' || !Number.isInteger(v) || v < 0 || v > 0xffffff)
    throw new Error(`${where}: ${key} must be 0xRRGGBB, got ${show(v)}`)
  return v
}

/**
 * An {x, y} point of coordinates.
 * @param {string} where @param {string} key @param {unknown} p
 * @returns {[number, number]}
 */
export function point(where, key, p) {
  if (p === null || typeof p !== 'object' || Array.isArray(p))
    throw new Error(`${where}: ${key} must be an {x, y} object, got ${show(p)}`)
  const q = /** @type {{x: unknown, y: unknown}} */ (p)
  return [coord(where, `${key}.x`, q.x), coord(where, `${key}.y`, q.y)]
}

/**
 * A `where` string a caller passes to name itself (resolveSettings, encodeValue, …): a
 * non-empty string, else the function's own name is used in the error.
 * @param {string} self the function's name @param {unknown} where
 * @returns {string}
 */
export function callerName(self, where) {
  if (typeof where !== 'string' || where.length === 0 || where.length > 200)
    throw new Error(`${self}: where must be a non-empty string naming the caller, got ${show(where)}`)
  return where
}

/**
 * An `out` argument (an object the function fills and returns): undefined, or an object (an
 * array when `array`).
 * @template T
 * @param {string} where @param {T} out @param {boolean} [array]
 * @returns {T}
 */
export function checkOut(where, out, array = false) {
  if (out === undefined) return out
  if (array ? !Array.isArray(out) : out === null || typeof out !== 'object' || Object.isFrozen(out))
    throw new Error(
      `${where}: out must be ${array ? 'an array' : 'an object to fill'} (or left out), got ${show(out)}`,
    )
  return out
}

/** A velocity (m/s) or spin (rad/s): finite, |v| ≤ MAX_SPEED. @param {string} where @param {string} key @param {unknown} v */
export function speed(where, key, v) {
  return num(where, key, v, -MAX_SPEED, MAX_SPEED)
}

/** A force (N) or torque (N·m) applied: finite, |v| ≤ MAX_APPLIED. @param {string} where @param {string} key @param {unknown} v */
export function applied(where, key, v) {
  return num(where, key, v, -MAX_APPLIED, MAX_APPLIED)
}

/**
 * The speed an impulse would leave: refused above MAX_SPEED (nothing is written yet).
 * @param {string} where @param {string} key the impulse's field @param {number} after the velocity it would give
 */
export function speedAfter(where, key, after) {
  if (!(Math.abs(after) <= MAX_SPEED))
    throw new Error(
      `${where}: ${key} would give the body a speed of ${after} (m/s or rad/s), above ${MAX_SPEED}`,
    )
}

/**
 * A polygon's or outline's flat vertex list, before validatePolygon: each coordinate within
 * MAX_COORD of the origin it is given in (`from`), and the outline no larger than MAX_LENGTH
 * across (a size, like a box's width). Entries that are not numbers are left to
 * validatePolygon, which names them.
 * @param {string} where @param {string} key @param {unknown} v @param {string} from
 */
export function vertexList(where, key, v, from) {
  if (v == null || typeof v !== 'object' || typeof (/** @type {any} */ (v).length) !== 'number') return
  const a = /** @type {ArrayLike<unknown>} */ (v)
  let x0 = Infinity,
    x1 = -Infinity,
    y0 = Infinity,
    y1 = -Infinity
  for (let i = 0; i < a.length; i++) {
    const c = a[i]
    if (typeof c !== 'number' || !Number.isFinite(c)) continue
    if (Math.abs(c) > MAX_COORD)
      throw new Error(`${where}: ${key}[${i}] must be within ${MAX_COORD} m of ${from}, got ${c}`)
    if (i % 2 === 0) {
      if (c < x0) x0 = c
      if (c > x1) x1 = c
    } else {
      if (c < y0) y0 = c
      if (c > y1) y1 = c
    }
  }
  const span = Math.max(x1 - x0, y1 - y0)
  if (span > MAX_LENGTH) throw new Error(`${where}: ${key} must span at most ${MAX_LENGTH} m, got ${span}`)
}
