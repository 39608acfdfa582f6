/**
 * Explosions: a radial impulse on the dynamic shapes near a point, as Box2D v3's world explosion
 * gives it (docs/physics.md, "Explosions"). Each shape in range gets an impulse proportional to
 * how wide it looks from the centre (its extent across the line to the centre), so a long plank
 * side-on takes more than the same plank end-on, scaled down over the falloff band, along the
 * line from the centre to the shape's closest point and applied there (so a shape off its body's
 * centre of mass spins).
 */
import { SHAPE_CIRCLE, SHAPE_POLYGON } from '../components/shape.js'
import { wakeBody } from './body.js'
import { queryAABB } from './query.js'
import { isLocked } from './structure.js'
import {
  MAX_APPLIED,
  MAX_LENGTH,
  checkOptions,
  checkWorld,
  coord,
  nonNegative,
  num,
  show,
  speedAfter,
} from './validate.js'

/** @typedef {import('./world.js').PhysicsWorld} PhysicsWorld */

/**
 * @typedef {object} ExplosionOptions
 * @property {number} x centre, m
 * @property {number} y
 * @property {number} radius m ≥ 0: shapes within it get the full impulse
 * @property {number} [falloff] m ≥ 0: beyond the radius the impulse falls linearly to 0 over this
 *   distance (default 0: nothing beyond the radius)
 * @property {number} impulsePerLength N·s/m: impulse per metre of the shape's width seen from the
 *   centre (negative: an implosion, the shapes are pulled in)
 * @property {number} [mask] layer bits of the shapes it reaches (default every bit; as for the
 *   queries, a shape whose own mask is 0, one that collides with nothing, is not reached either)
 */

const KEYS = ['x', 'y', 'radius', 'falloff', 'impulsePerLength', 'mask']

/** the closest point's distance to the centre below which the direction is taken as +x, m */
const TINY = 1e-12

/**
 * Apply an explosion's impulse now to every dynamic shape (not sensors) whose distance d from
 * (x, y) is at most radius + falloff and whose layer meets `mask`; each body it reaches wakes.
 * Per shape: p is its point closest to the centre c (its centre when c is inside it, d = 0),
 * u = (p − c)/|p − c| (+x when p = c), L its width across u (its extent along u⊥: 2r for a disc,
 * |(p₂ − p₁)·u⊥| + 2r for a capsule, max − min of the vertices·u⊥ for a polygon), s = 1 for
 * d ≤ radius and (radius + falloff − d)/falloff beyond; the impulse J = impulsePerLength·L·s·u is
 * applied at p: Δv = J/m, Δω = ((p − x_cm) × J)/I. A compound gets one impulse per part in range.
 * Not during a step's locked part (a hook or a Detect, Substep or PostSolve system).
 * @param {PhysicsWorld} world @param {ExplosionOptions} o
 * @returns {number} the number of bodies it reached
 */
export function explode(world, o) {
  const where = 'explode'
  checkWorld(where, world)
  if (o === null || typeof o !== 'object' || Array.isArray(o))
    throw new Error(
      `${where}: options must be an object { x, y, radius, falloff, impulsePerLength, mask }, got ${show(o)}`,
    )
  checkOptions(where, o, KEYS)
  const cx = coord(where, 'x', o.x)
  const cy = coord(where, 'y', o.y)
  const radius = nonNegative(where, 'radius', o.radius, MAX_LENGTH)
  const falloff = nonNegative(where, 'falloff', o.falloff ?? 0, MAX_LENGTH)
  const ipl = num(where, 'impulsePerLength', o.impulsePerLength, -MAX_APPLIED, MAX_APPLIED)
  const mask = o.mask ?? 0xffffffff
  if (typeof mask !== 'number' || !Number.isInteger(mask) || mask < 0 || mask > 0xffffffff)
    throw new Error(`${where}: mask must be a 32-bit unsigned integer, got ${show(mask)}`)
  if (isLocked(world))
    throw new Error(
      `${where}: called while the world is locked (a step between detection and the sleep update: a hook or a Detect, Substep or PostSolve system); explode between steps or from an Input, Forces or Events system`,
    )
  const reach = radius + falloff
  // the shapes whose boxes meet the reach's box, sorted by id (parts' poses brought up to date)
  const shapes = queryAABB(world, cx - reach, cy - reach, cx + reach, cy + reach, { mask, shapes: true })
  const c = world.components
  const owner = c.Shape.body
  const hit = new Float64Array(HIT_SLOTS)
  // every shape's impulse first, the velocities it gives checked, then applied: a refused call
  // changes nothing
  /** @type {Map<number, number[]>} body → [vx, vy, ω] after the explosion */
  const after = new Map()
  for (const s of shapes) {
    const b = owner[s]
    if (!world.q.dynamic.has(b)) continue
    closestPoint(world, s, cx, cy, hit)
    const d = hit[H_DIST]
    if (d > reach) continue
    let ux = hit[H_PX] - cx,
      uy = hit[H_PY] - cy
    const len = Math.sqrt(ux * ux + uy * uy)
    if (len > TINY) {
      ux /= len
      uy /= len
    } else {
      ux = 1
      uy = 0
    }
    const width = widthAcross(world, s, -uy, ux)
    const scale = d > radius && falloff > 0 ? Math.min(1, Math.max(0, (reach - d) / falloff)) : 1
    const mag = ipl * width * scale
    const jx = mag * ux,
      jy = mag * uy
    const rx = hit[H_PX] - c.Position.x[b],
      ry = hit[H_PY] - c.Position.y[b]
    const im = c.Mass.invMass[b],
      ii = c.Mass.invInertia[b]
    let v = after.get(b)
    if (v === undefined) {
      v = [c.Velocity.x[b], c.Velocity.y[b], c.AngularVelocity.value[b]]
      after.set(b, v)
    }
    v[0] += im * jx
    v[1] += im * jy
    v[2] += ii * (rx * jy - ry * jx)
    speedAfter(where, 'impulsePerLength', v[0])
    speedAfter(where, 'impulsePerLength', v[1])
    speedAfter(where, 'impulsePerLength', v[2])
  }
  for (const [b, v] of after) {
    wakeBody(world, b)
    c.Velocity.x[b] = v[0]
    c.Velocity.y[b] = v[1]
    c.AngularVelocity.value[b] = v[2]
  }
  return after.size
}

const H_PX = 0,
  H_PY = 1,
  H_DIST = 2,
  HIT_SLOTS = 3

/**
 * Shape s's point closest to (cx, cy) and its distance (0 and the shape's centre when the point
 * is inside the shape), into out[H_PX, H_PY, H_DIST]; the shape's pose is its Position / Angle
 * slot (a part's is written by syncParts, which the query ran).
 * @param {PhysicsWorld} world @param {number} s @param {number} cx @param {number} cy
 * @param {Float64Array} out
 */
function closestPoint(world, s, cx, cy, out) {
  const c = world.components
  const x = c.Position.x[s],
    y = c.Position.y[s]
  const t = c.Shape.type[s]
  if (t === SHAPE_CIRCLE) {
    const r = c.Circle.radius[s]
    const dx = cx - x,
      dy = cy - y
    const dist = Math.sqrt(dx * dx + dy * dy)
    inside(out, x, y, dist - r, dx, dy, dist, r)
    return
  }
  const cs = Math.cos(c.Angle.value[s]),
    sn = Math.sin(c.Angle.value[s])
  // the centre in the shape's frame
  const lx = cs * (cx - x) + sn * (cy - y),
    ly = cs * (cy - y) - sn * (cx - x)
  let qx = 0,
    qy = 0,
    gap = 0
  if (t === SHAPE_POLYGON) {
    const verts = world.shapes.verts
    const off = c.Polygon.start[s],
      count = c.Polygon.count[s]
    let best = Infinity,
      area = 0,
      crossMin = Infinity,
      crossMax = -Infinity
    for (let k = 0; k < count; k++) {
      const i = 2 * (off + k),
        j = 2 * (off + ((k + 1) % count))
      const ax = verts[i],
        ay = verts[i + 1],
        ex = verts[j] - ax,
        ey = verts[j + 1] - ay
      area += ax * verts[j + 1] - ay * verts[j]
      const cr = ex * (ly - ay) - ey * (lx - ax)
      if (cr < crossMin) crossMin = cr
      if (cr > crossMax) crossMax = cr
      const ee = ex * ex + ey * ey
      let f = ee > 0 ? ((lx - ax) * ex + (ly - ay) * ey) / ee : 0
      f = f < 0 ? 0 : f > 1 ? 1 : f
      const px = ax + f * ex,
        py = ay + f * ey
      const dd = (lx - px) * (lx - px) + (ly - py) * (ly - py)
      if (dd < best) {
        best = dd
        qx = px
        qy = py
      }
    }
    // inside a convex polygon: on the inner side of every edge (the side of the winding)
    const within = area > 0 ? crossMin >= 0 : crossMax <= 0
    if (within) {
      out[H_PX] = x
      out[H_PY] = y
      out[H_DIST] = 0
      return
    }
    gap = Math.sqrt(best)
  } else {
    const K = c.Capsule
    const ax = K.p1x[s],
      ay = K.p1y[s],
      ex = K.p2x[s] - ax,
      ey = K.p2y[s] - ay
    const ee = ex * ex + ey * ey
    let f = ee > 0 ? ((lx - ax) * ex + (ly - ay) * ey) / ee : 0
    f = f < 0 ? 0 : f > 1 ? 1 : f
    const sx = ax + f * ex,
      sy = ay + f * ey
    const dx = lx - sx,
      dy = ly - sy
    const dist = Math.sqrt(dx * dx + dy * dy)
    const r = K.radius[s]
    if (!(dist > r)) {
      out[H_PX] = x
      out[H_PY] = y
      out[H_DIST] = 0
      return
    }
    qx = sx + (r * dx) / dist
    qy = sy + (r * dy) / dist
    gap = dist - r
  }
  out[H_PX] = x + cs * qx - sn * qy
  out[H_PY] = y + sn * qx + cs * qy
  out[H_DIST] = gap
}

/**
 * A disc's closest point: on its outline towards the centre, or its own centre when the
 * explosion's centre is inside it.
 * @param {Float64Array} out @param {number} x @param {number} y the disc's centre
 * @param {number} gap @param {number} dx @param {number} dy centre − disc @param {number} dist |d|
 * @param {number} r
 */
function inside(out, x, y, gap, dx, dy, dist, r) {
  if (!(gap > 0)) {
    out[H_PX] = x
    out[H_PY] = y
    out[H_DIST] = 0
    return
  }
  out[H_PX] = x + (r * dx) / dist
  out[H_PY] = y + (r * dy) / dist
  out[H_DIST] = gap
}

/**
 * Shape s's extent along the world direction (lx, ly) (a unit vector): how wide it looks from a
 * point on the line perpendicular to it.
 * @param {PhysicsWorld} world @param {number} s @param {number} lx @param {number} ly
 */
function widthAcross(world, s, lx, ly) {
  const c = world.components
  const t = c.Shape.type[s]
  if (t === SHAPE_CIRCLE) return 2 * c.Circle.radius[s]
  const cs = Math.cos(c.Angle.value[s]),
    sn = Math.sin(c.Angle.value[s])
  // the direction in the shape's frame
  const ux = cs * lx + sn * ly,
    uy = cs * ly - sn * lx
  if (t === SHAPE_POLYGON) {
    const verts = world.shapes.verts
    const off = c.Polygon.start[s],
      count = c.Polygon.count[s]
    let lo = Infinity,
      hi = -Infinity
    for (let k = 0; k < count; k++) {
      const i = 2 * (off + k)
      const v = verts[i] * ux + verts[i + 1] * uy
      if (v < lo) lo = v
      if (v > hi) hi = v
    }
    return hi - lo
  }
  const K = c.Capsule
  return Math.abs((K.p2x[s] - K.p1x[s]) * ux + (K.p2y[s] - K.p1y[s]) * uy) + 2 * K.radius[s]
}
