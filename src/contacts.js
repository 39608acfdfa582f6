/**
 * Contact hooks for games: one body's view of the last step's events. world.events holds every
 * pair in the manifold's order (a, b with the normal from a to b, the order detection picks by
 * shape type), so a game that asks "what did my ball hit?" would otherwise test both orders and
 * flip the normal itself; contactsOf does that, deterministically (events in the order the step
 * raised them).
 *
 * Game data and tags (score values, "breakable", "coin") are the game's own bitECS components:
 * `const Breakable = { hp: new Float32Array(world.settings.capacity) }`, `addComponent(world, e,
 * Breakable)`, `hasComponent(world, other, Breakable)` on an event's `other` (README, "Build your
 * own game").
 *
 * To disable contacts before the solver sees them (one-way platforms), a system declares a
 * preSolve hook (src/pipeline.js Hooks); inside it, setContactFriction, setContactRestitution and
 * setContactTangentSpeed change the contact for that step (a conveyor belt, an icy patch).
 */
import { hasComponent } from 'bitecs'
import { entityId } from './body.js'
import {
  EDIT_ACTIVE,
  EDIT_FRICTION,
  EDIT_FRICTION_VALUE,
  EDIT_MASK,
  EDIT_RESTITUTION,
  EDIT_RESTITUTION_VALUE,
  EDIT_TANGENT_SPEED,
  EDIT_TANGENT_SPEED_VALUE,
} from './collision/contact-edit.js'
import { MAX_SPEED, checkWorld, nonNegative, num } from './validate.js'

/** @typedef {import('./world.js').PhysicsWorld} PhysicsWorld */

/**
 * One event as seen from body e.
 * @typedef {object} ContactOf
 * @property {number} other    the other body (for sensor events: the other party, sensor or not)
 * @property {number} nx       unit contact normal pointing from e towards `other`
 * @property {number} ny       (0, 0 for end and sensor events: no manifold)
 * @property {number} speed    approach speed at the start of the step, m/s (begin only, else 0)
 * @property {number} impulse  whole normal impulse of the impact, N·s, restitution included (begin only)
 * @property {number} contact  the contact's id: the same in its begin and its end event, never
 *   reused in a world (0 for sensor events)
 * @property {number} manifold index into world.contacts (begin), −1 otherwise (and once a removal dropped the manifold)
 * @property {number} shape    e's shape in the event (a compound's part; e itself for a body with its own shape)
 * @property {number} otherShape the other body's shape
 */

const KINDS = ['begin', 'end', 'sensorBegin', 'sensorEnd']

/**
 * The last step's `kind` events that involve body e, as { other, nx, ny, speed, impulse,
 * manifold, shape, otherShape } seen from e. Read after step() returns. A compound body gets one
 * record per part pair (two of its parts landing on the ground: two begins, each with its shape).
 * @param {PhysicsWorld} world
 * @param {number} e id or handle
 * @param {'begin' | 'end' | 'sensorBegin' | 'sensorEnd'} kind
 * @param {ContactOf[]} [out] array to fill (its objects are reused; its length is set)
 * @returns {ContactOf[]}
 */
export function contactsOf(world, e, kind, out) {
  const where = 'contactsOf'
  if (!world || typeof world !== 'object' || !(/** @type {any} */ (world).events))
    throw new Error(`${where}: world must be a world made by createPhysicsWorld, got ${String(world)}`)
  // a removed body's end events name its old id: accept any positive id, live or not, for 'end'
  let id
  if (
    (kind === 'end' || kind === 'sensorEnd') &&
    Number.isSafeInteger(e) &&
    e > 0 &&
    e < world.settings.capacity
  )
    id = e
  else {
    id = entityId(world, where, 'e', e, 'body')
    if (!hasComponent(world, id, world.components.Body))
      throw new Error(`${where}: e must be the entity id of a live body, got ${String(e)} (not a body)`)
  }
  if (!KINDS.includes(kind))
    throw new Error(`${where}: kind must be one of ${KINDS.join(', ')}, got '${String(kind)}'`)
  if (out !== undefined && !Array.isArray(out))
    throw new Error(`${where}: out must be an array to fill, got ${String(out)}`)
  const res = out ?? []
  const list = world.events[kind]
  let n = 0
  for (let k = 0; k < list.count; k++) {
    const a = list.a[k],
      b = list.b[k]
    if (a !== id && b !== id) continue
    let r = res[n]
    if (r === undefined || r === null || typeof r !== 'object')
      r = res[n] = {
        other: 0,
        nx: 0,
        ny: 0,
        speed: 0,
        impulse: 0,
        contact: 0,
        manifold: -1,
        shape: 0,
        otherShape: 0,
      }
    const sign = a === id ? 1 : -1
    const m = list.manifold[k]
    r.other = a === id ? b : a
    r.shape = a === id ? list.shapeA[k] : list.shapeB[k]
    r.otherShape = a === id ? list.shapeB[k] : list.shapeA[k]
    r.manifold = m
    r.contact = list.contact[k]
    // the event's own copy of the normal (begin; 0 for the others): valid for the whole step,
    // whatever a consumer removes in between
    r.nx = sign * list.nx[k] + 0
    r.ny = sign * list.ny[k] + 0
    r.speed = list.speed[k]
    r.impulse = list.impulse[k]
    n++
  }
  res.length = n
  return res
}

/**
 * @typedef {object} Ground
 * @property {number} ground  the body e stands on
 * @property {number} nx      the ground's surface normal there, unit, pointing from the ground to e
 * @property {number} ny
 * @property {number} slope   angle between that normal and "up" (against gravity), rad
 * @property {number} vx      the ground's velocity at the contact point, m/s (ride moving platforms with it)
 * @property {number} vy
 */

/**
 * What body e stands on: among the bodies it touches (this step's touching contacts, sleeping
 * ones included), the one whose surface normal is closest to "up" (against gravity; −y when there
 * is none), if that normal is within `maxSlope` of up (default 50°, rad). Ties go to the lower id.
 * Returns null when e stands on nothing (in the air, or only against walls and steep slopes).
 * The ground's velocity is taken at the contact point (v + ω × r), so a character on a turning
 * or moving platform can be carried with it.
 * @param {PhysicsWorld} world
 * @param {number} e id or handle
 * @param {{ maxSlope?: number }} [opts]
 * @param {Ground} [out] object to fill and return
 * @returns {Ground | null}
 */
export function groundOf(world, e, opts, out) {
  const where = 'groundOf'
  if (!world || typeof world !== 'object' || !(/** @type {any} */ (world).contacts))
    throw new Error(`${where}: world must be a world made by createPhysicsWorld, got ${String(world)}`)
  const id = entityId(world, where, 'e', e, 'body')
  if (!hasComponent(world, id, world.components.Body))
    throw new Error(`${where}: e must be the entity id of a live body, got ${String(e)} (not a body)`)
  if (opts !== undefined && (opts === null || typeof opts !== 'object'))
    throw new Error(`${where}: options must be an object, got ${String(opts)}`)
  for (const k of Object.keys(opts ?? {})) {
    if (k !== 'maxSlope') throw new Error(`${where}: unknown option '${k}'; valid options are maxSlope`)
  }
  const maxSlope = opts?.maxSlope ?? (50 * Math.PI) / 180
  if (typeof maxSlope !== 'number' || !(maxSlope >= 0 && maxSlope <= Math.PI))
    throw new Error(`${where}: maxSlope must be an angle in 0..π rad, got ${String(maxSlope)}`)
  if (out !== undefined && (out === null || typeof out !== 'object'))
    throw new Error(`${where}: out must be an object to fill, got ${String(out)}`)
  return findGround(world, id, maxSlope, out)
}

/**
 * groundOf without the checks, for systems that call it per body per step with validated
 * arguments (systems/control-characters.js): no allocation when `out` is given.
 * @param {PhysicsWorld} world @param {number} id a live body id @param {number} maxSlope rad
 * @param {Ground} [out]
 * @returns {Ground | null}
 */
export function findGround(world, id, maxSlope, out) {
  const g = world.gravity
  const gl = Math.hypot(g.x, g.y)
  const ux = gl > 0 ? -g.x / gl : 0,
    uy = gl > 0 ? -g.y / gl : -1
  const minCos = Math.cos(maxSlope)
  const C = world.contacts
  let best = -1,
    bestCos = -2,
    bestOther = 0
  for (let i = 0; i < C.count; i++) {
    if (!C.touching[i]) continue
    const a = C.bodyA[i],
      b = C.bodyB[i]
    if (a !== id && b !== id) continue
    // the manifold normal points from A to B; the ground's normal points from the ground to e
    const cs = (b === id ? 1 : -1) * (C.normalX[i] * ux + C.normalY[i] * uy)
    const other = a === id ? b : a
    if (cs < minCos - 1e-12) continue
    if (cs > bestCos || (cs === bestCos && other < bestOther)) {
      best = i
      bestCos = cs
      bestOther = other
    }
  }
  if (best < 0) return null
  const i = best
  const ground = C.bodyA[i] === id ? C.bodyB[i] : C.bodyA[i]
  const s = C.bodyB[i] === id ? 1 : -1
  const nx = s * C.normalX[i] + 0,
    ny = s * C.normalY[i] + 0
  // contact point (the first point's anchor on the ground) and the ground's velocity there
  const c = world.components
  const groundIsA = C.bodyA[i] === ground
  const rx = groundIsA ? C.anchorAx[2 * i] : C.anchorBx[2 * i]
  const ry = groundIsA ? C.anchorAy[2 * i] : C.anchorBy[2 * i]
  const w = c.AngularVelocity.value[ground]
  const r = out ?? { ground: 0, nx: 0, ny: 0, slope: 0, vx: 0, vy: 0 }
  r.ground = ground
  r.nx = nx
  r.ny = ny
  r.slope = Math.acos(Math.min(1, Math.max(-1, bestCos)))
  r.vx = c.Velocity.x[ground] - w * ry
  r.vy = c.Velocity.y[ground] + w * rx
  return r
}

// ---------------------------------------------------------------- contact modification

/**
 * The world's contact edit while a preSolve hook runs, else null (then `refuse` says why). Small,
 * as the setters are, so that V8 inlines them into a game's hook: a hook it does not inline gets
 * its double arguments boxed, 16 B each for every contact.
 * @param {unknown} world
 * @returns {Float64Array | null}
 */
function openEdit(world) {
  const edit =
    world !== null && typeof world === 'object' ? /** @type {any} */ (world).contactEdit : undefined
  return edit instanceof Float64Array && edit[EDIT_ACTIVE] === 1 ? edit : null
}

/**
 * Throw the error a setter's bad call deserves: not a world, not inside a preSolve hook, or the
 * value `v` of `key` outside `lo`..`hi`.
 * @param {string} where @param {unknown} world @param {string} key @param {unknown} v
 * @param {number} lo @param {number} hi
 * @returns {never}
 */
function refuse(where, world, key, v, lo, hi) {
  checkWorld(where, world)
  if (openEdit(world) === null)
    throw new Error(
      `${where}: may be called only inside a preSolve hook, for the contact the hook is asked about (src/pipeline.js Hooks); to change a body's own friction or surface speed for good, spawn it with friction / tangentSpeed`,
    )
  if (hi === Number.POSITIVE_INFINITY) nonNegative(where, key, v)
  else num(where, key, v, lo, hi)
  throw new Error(`${where}: ${key} must be in ${lo}..${hi}, got ${String(v)}`)
}

/**
 * Inside a preSolve hook: this contact's friction coefficient μ ≥ 0 for this step, instead of
 * the mixed value of its two materials (src/settings.js frictionMixing). It holds for this step
 * only: the next step starts again from the materials, so a hook that stops calling it gets the
 * mixed value back (docs/physics.md, "Contact modification").
 * @param {PhysicsWorld} world @param {number} friction
 */
export function setContactFriction(world, friction) {
  const edit = openEdit(world)
  // checked in place and written as given (a double returned by a validator V8 does not inline
  // is boxed: 16 B for every contact a hook changes)
  if (
    edit === null ||
    !(typeof friction === 'number' && friction >= 0 && friction < Number.POSITIVE_INFINITY)
  )
    refuse('setContactFriction', world, 'friction', friction, 0, Number.POSITIVE_INFINITY)
  edit[EDIT_FRICTION_VALUE] = friction
  edit[EDIT_MASK] = edit[EDIT_MASK] | EDIT_FRICTION
}

/**
 * Inside a preSolve hook: this contact's coefficient of restitution e in 0..1 for this step,
 * instead of the mixed value of its two materials (the restitution threshold still applies).
 * @param {PhysicsWorld} world @param {number} restitution
 */
export function setContactRestitution(world, restitution) {
  const edit = openEdit(world)
  if (edit === null || !(typeof restitution === 'number' && restitution >= 0 && restitution <= 1))
    refuse('setContactRestitution', world, 'restitution', restitution, 0, 1)
  edit[EDIT_RESTITUTION_VALUE] = restitution
  edit[EDIT_MASK] = edit[EDIT_MASK] | EDIT_RESTITUTION
}

/**
 * Inside a preSolve hook: this contact's tangent speed for this step (m/s), instead of the sum of
 * its two shapes' `tangentSpeed`. With the hook's normal n = (nx, ny) from body a to body b and
 * the tangent t = (n_y, −n_x), friction drives the sliding velocity of a's surface relative to
 * b's toward it: (v_a − v_b)·t → tangentSpeed at each point (within the friction bound μ·λ).
 * Swapping a and b turns both n and the relative velocity, so the value means the same for
 * either order, and it is the sum a shape's own tangentSpeed gives (a surface running clockwise
 * on screen round its shape): a box lying on a belt at 2 is carried to +x at 2 m/s.
 * @param {PhysicsWorld} world @param {number} tangentSpeed
 */
export function setContactTangentSpeed(world, tangentSpeed) {
  const edit = openEdit(world)
  if (
    edit === null ||
    !(typeof tangentSpeed === 'number' && tangentSpeed >= -MAX_SPEED && tangentSpeed <= MAX_SPEED)
  )
    refuse('setContactTangentSpeed', world, 'tangentSpeed', tangentSpeed, -MAX_SPEED, MAX_SPEED)
  edit[EDIT_TANGENT_SPEED_VALUE] = tangentSpeed
  edit[EDIT_MASK] = edit[EDIT_MASK] | EDIT_TANGENT_SPEED
}
