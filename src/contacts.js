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
 * preSolve hook (src/pipeline.js Hooks).
 */
import { hasComponent } from 'bitecs'
import { entityId } from './body.js'

/** @typedef {import('./world.js').PhysicsWorld} PhysicsWorld */

/**
 * One event as seen from body e.
 * @typedef {object} ContactOf
 * @property {number} other    the other body (for sensor events: the other party, sensor or not)
 * @property {number} nx       unit contact normal pointing from e towards `other`
 * @property {number} ny       (0, 0 for end and sensor events: no manifold)
 * @property {number} speed    approach speed at the start of the step, m/s (begin only, else 0)
 * @property {number} impulse  whole normal impulse of the impact, N·s, restitution included (begin only)
 * @property {number} manifold index into world.contacts (begin), −1 otherwise
 */

const KINDS = ['begin', 'end', 'sensorBegin', 'sensorEnd']

/**
 * The last step's `kind` events that involve body e, as { other, nx, ny, speed, impulse,
 * manifold } seen from e. Read after step() returns.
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
  const C = world.contacts
  let n = 0
  for (let k = 0; k < list.count; k++) {
    const a = list.a[k],
      b = list.b[k]
    if (a !== id && b !== id) continue
    let r = res[n]
    if (r === undefined || r === null || typeof r !== 'object')
      r = res[n] = { other: 0, nx: 0, ny: 0, speed: 0, impulse: 0, manifold: -1 }
    const sign = a === id ? 1 : -1
    const m = list.manifold[k]
    r.other = a === id ? b : a
    r.manifold = m
    r.nx = m >= 0 ? sign * C.normalX[m] + 0 : 0
    r.ny = m >= 0 ? sign * C.normalY[m] + 0 : 0
    r.speed = list.speed[k]
    r.impulse = list.impulse[k]
    n++
  }
  res.length = n
  return res
}
