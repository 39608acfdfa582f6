/**
 * Body frames (docs/architecture.md, "Body frames"): a body's origin, its pose as the user gave
 * it, and its centre of mass, a local offset from the origin (components/body.js LocalCenter).
 *
 * The solver keeps Position at the centre of mass, so the origin is derived here:
 *   origin = Position − R(θ)·LocalCenter,   centre = origin + R(θ)·LocalCenter.
 * Points fixed to a body (joint anchors, the pointer's grip, rope ends, compound parts) are
 * stored in its frame from the origin; `worldPoint` and `localPoint` convert, and are the one
 * place that arithmetic lives. A body whose LocalCenter is zero (every body with its own shape)
 * takes the branch that returns Position unchanged, so its origin is its centre to the bit.
 */
import { finite, liveBody } from './body.js'

/** @typedef {import('./world.js').PhysicsWorld} PhysicsWorld */
/** @typedef {PhysicsWorld['components']} Components */

/**
 * @template T @param {string} where @param {T | undefined} out @param {T} fresh
 * @returns {T}
 */
function outObject(where, out, fresh) {
  if (out === undefined) return fresh
  if (out === null || typeof out !== 'object')
    throw new Error(`${where}: out must be an object to fill, got ${String(out)}`)
  return out
}

/**
 * World point of the body-frame point (lx, ly) measured from body e's origin (no checks: for the
 * engine's own callers). Body 0, the world, maps a point to itself.
 * @param {Components} c @param {number} e @param {number} lx @param {number} ly
 * @param {{ x: number, y: number }} out
 */
export function frameToWorld(c, e, lx, ly, out) {
  if (e === 0) {
    out.x = lx
    out.y = ly
    return out
  }
  const a = c.Angle.value[e]
  const cs = Math.cos(a),
    sn = Math.sin(a)
  // the arm from the centre of mass, l − LocalCenter, turned into the world
  const rx = lx - c.LocalCenter.x[e],
    ry = ly - c.LocalCenter.y[e]
  // summed left to right, as the joint code always has (a body without offset: the same bits)
  out.x = c.Position.x[e] + cs * rx - sn * ry
  out.y = c.Position.y[e] + sn * rx + cs * ry
  return out
}

/**
 * Body-frame point from body e's origin of the world point (x, y) (no checks); for the world
 * (0) the point itself.
 * @param {Components} c @param {number} e @param {number} x @param {number} y
 * @param {{ x: number, y: number }} out
 */
export function worldToFrame(c, e, x, y, out) {
  if (e === 0) {
    out.x = x
    out.y = y
    return out
  }
  const a = c.Angle.value[e]
  const cs = Math.cos(a),
    sn = Math.sin(a)
  const dx = x - c.Position.x[e],
    dy = y - c.Position.y[e]
  // R⁻¹·(p − centre) is the point from the centre; from the origin add LocalCenter
  const lx = c.LocalCenter.x[e],
    ly = c.LocalCenter.y[e]
  const ux = cs * dx + sn * dy,
    uy = -sn * dx + cs * dy
  out.x = lx === 0 && ly === 0 ? ux : ux + lx
  out.y = lx === 0 && ly === 0 ? uy : uy + ly
  return out
}

/**
 * Body e's origin in the world (no checks): Position − R(θ)·LocalCenter, or Position itself when
 * the centre is the origin.
 * @param {Components} c @param {number} e @param {{ x: number, y: number }} out
 */
export function originOf(c, e, out) {
  const lx = c.LocalCenter.x[e],
    ly = c.LocalCenter.y[e]
  if (lx === 0 && ly === 0) {
    out.x = c.Position.x[e]
    out.y = c.Position.y[e]
    return out
  }
  const a = c.Angle.value[e]
  const cs = Math.cos(a),
    sn = Math.sin(a)
  out.x = c.Position.x[e] - (cs * lx - sn * ly)
  out.y = c.Position.y[e] - (sn * lx + cs * ly)
  return out
}

/**
 * Where body e's centre of mass is when its origin is at (x, y) turned by `angle` (no checks):
 * (x, y) + R(angle)·LocalCenter, or (x, y) itself when the centre is the origin.
 * @param {Components} c @param {number} e @param {number} x @param {number} y @param {number} angle
 * @param {{ x: number, y: number }} out
 */
export function centreAt(c, e, x, y, angle, out) {
  const lx = c.LocalCenter.x[e],
    ly = c.LocalCenter.y[e]
  if (lx === 0 && ly === 0) {
    out.x = x
    out.y = y
    return out
  }
  const cs = Math.cos(angle),
    sn = Math.sin(angle)
  out.x = x + (cs * lx - sn * ly)
  out.y = y + (sn * lx + cs * ly)
  return out
}

/**
 * Body e's pose as the user placed it: its origin (the x, y given to spawnCompound,
 * spawnConcave, teleport or moveKinematic) and its angle. For a body with its own shape the
 * origin is its centre of mass (Position). The pose of the last completed step; the render
 * interpolates between steps.
 * @param {PhysicsWorld} world @param {number} e id or handle of a body
 * @param {{ x: number, y: number, angle: number }} [out] object to fill and return
 * @returns {{ x: number, y: number, angle: number }}
 */
export function bodyPose(world, e, out) {
  const where = 'bodyPose'
  const id = liveBody(world, where, e)
  const r = outObject(where, out, { x: 0, y: 0, angle: 0 })
  originOf(world.components, id, r)
  r.angle = world.components.Angle.value[id]
  return r
}

/**
 * Body e's centre of mass in its own frame, from its origin (m): (0, 0) for a body with its own
 * shape, the parts' mass centre for a compound (recomputed by addShape and removeShape). Box2D's
 * b2Body_GetLocalCenterOfMass.
 * @param {PhysicsWorld} world @param {number} e id or handle of a body
 * @param {{ x: number, y: number }} [out] object to fill and return
 * @returns {{ x: number, y: number }}
 */
export function centerOfMass(world, e, out) {
  const where = 'centerOfMass'
  const id = liveBody(world, where, e)
  const r = outObject(where, out, { x: 0, y: 0 })
  r.x = world.components.LocalCenter.x[id]
  r.y = world.components.LocalCenter.y[id]
  return r
}

/**
 * Body e's centre of mass in the world (m): the point the solver moves (Position).
 * @param {PhysicsWorld} world @param {number} e id or handle of a body
 * @param {{ x: number, y: number }} [out] object to fill and return
 * @returns {{ x: number, y: number }}
 */
export function worldCenterOfMass(world, e, out) {
  const where = 'worldCenterOfMass'
  const id = liveBody(world, where, e)
  const r = outObject(where, out, { x: 0, y: 0 })
  r.x = world.components.Position.x[id]
  r.y = world.components.Position.y[id]
  return r
}

/**
 * The world point of a point fixed to body e, given in the body's frame from its origin (as a
 * part's x, y and joint anchors are). Box2D's b2Body_GetWorldPoint.
 * @param {PhysicsWorld} world @param {number} e id or handle of a body
 * @param {number} lx m @param {number} ly m
 * @param {{ x: number, y: number }} [out] object to fill and return
 * @returns {{ x: number, y: number }}
 */
export function worldPoint(world, e, lx, ly, out) {
  const where = 'worldPoint'
  const id = liveBody(world, where, e)
  finite(where, 'lx', lx)
  finite(where, 'ly', ly)
  return frameToWorld(world.components, id, lx, ly, outObject(where, out, { x: 0, y: 0 }))
}

/**
 * The point of body e's frame (from its origin) that lies at the world point (x, y) now.
 * Box2D's b2Body_GetLocalPoint.
 * @param {PhysicsWorld} world @param {number} e id or handle of a body
 * @param {number} x m @param {number} y m
 * @param {{ x: number, y: number }} [out] object to fill and return
 * @returns {{ x: number, y: number }}
 */
export function localPoint(world, e, x, y, out) {
  const where = 'localPoint'
  const id = liveBody(world, where, e)
  finite(where, 'x', x)
  finite(where, 'y', y)
  return worldToFrame(world.components, id, x, y, outObject(where, out, { x: 0, y: 0 }))
}
