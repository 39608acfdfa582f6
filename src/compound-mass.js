/**
 * A compound body's mass properties and its parts' places (src/compound.js builds and edits the
 * compounds; this is the arithmetic both share): each part's area and second moment, the
 * combined mass, centre and inertia (parallel-axis theorem, docs/physics.md "Compound bodies"),
 * the centre written back as LocalCenter with every part's offset from it (a part's placement
 * from the origin is what stays), and the parts' world poses and velocities (syncParts, before
 * detection and queries read them through the same arrays as single-shape bodies; syncMovedParts
 * at the end of every step, so a part's pose is its body's after step()).
 */
import { hasComponent } from 'bitecs'
import { SHAPE_CIRCLE, SHAPE_POLYGON } from '../components/shape.js'
import { MAX_INERTIA, MAX_MASS } from './body.js'
import { centreAt, originOf } from './frame.js'
import { polygonArea, polygonInertia } from './math/polygon.js'
import { resetSolverBody } from './world.js'

/** @typedef {import('./world.js').PhysicsWorld} PhysicsWorld */
/** @typedef {import('./compound.js').ResolvedPart} ResolvedPart */

/**
 * Area (m²) and second moment of area about its own centre (m⁴) of part p, from its stored
 * geometry (the spawn formulas).
 * @param {PhysicsWorld} world @param {number} p
 */
function partArea(world, p) {
  const c = world.components
  const t = c.Shape.type[p]
  if (t === SHAPE_CIRCLE) {
    const r = c.Circle.radius[p]
    const A = Math.PI * r * r
    return { A, J: 0.5 * A * r * r }
  }
  if (t === SHAPE_POLYGON) {
    const start = c.Polygon.start[p]
    const pts = Array.from(world.shapes.verts.subarray(2 * start, 2 * (start + c.Polygon.count[p])))
    return { A: polygonArea(pts), J: polygonInertia(pts) }
  }
  const K = c.Capsule
  const r = K.radius[p]
  const len = Math.hypot(K.p2x[p] - K.p1x[p], K.p2y[p] - K.p1y[p])
  const rr = r * r
  const circleArea = Math.PI * rr
  const boxArea = 2 * r * len
  const lc = (4 * r) / (3 * Math.PI)
  const hl = 0.5 * len
  return {
    A: circleArea + boxArea,
    J: circleArea * (0.5 * rr + hl * hl + 2 * hl * lc) + (boxArea * (4 * rr + len * len)) / 12,
  }
}

/**
 * Mass properties of compound e over `parts` (ids; an extra resolved part may join at (ex, ey)
 * from the origin): the centre of mass (cx, cy) from the body's origin (body frame; without mass
 * the area centroid, without area where it was) and mass and inertia about it (docs/physics.md,
 * "Compound bodies"). Pure: the world is not changed.
 * @param {PhysicsWorld} world @param {number} e @param {number[]} parts @param {ResolvedPart | null} extra
 * @param {number} ex @param {number} ey
 */
export function massOver(world, e, parts, extra, ex, ey) {
  const c = world.components
  /** @type {{ A: number, J: number, rho: number, ox: number, oy: number }[]} */
  const list = parts.map((p) => ({
    ...partArea(world, p),
    rho: c.Material.density[p],
    ox: c.Shape.localX[p],
    oy: c.Shape.localY[p],
  }))
  if (extra) list.push({ A: extra.area, J: extra.J, rho: extra.density, ox: ex, oy: ey })
  let m = 0,
    mx = 0,
    my = 0,
    A = 0,
    ax = 0,
    ay = 0
  for (const q of list) {
    m += q.rho * q.A
    mx += q.rho * q.A * q.ox
    my += q.rho * q.A * q.oy
    A += q.A
    ax += q.A * q.ox
    ay += q.A * q.oy
  }
  const cx = m > 0 ? mx / m : A > 0 ? ax / A : c.LocalCenter.x[e]
  const cy = m > 0 ? my / m : A > 0 ? ay / A : c.LocalCenter.y[e]
  let I = 0
  for (const q of list) {
    const rx = q.ox - cx,
      ry = q.oy - cy
    I += q.rho * (q.J + q.A * (rx * rx + ry * ry))
  }
  return { m, I, A, cx, cy }
}

/**
 * Put compound e's centre of mass at (cx, cy) from its origin (body frame) and give it mass m and
 * inertia I. The origin stays where it is: Position becomes origin + R·c (PrevPosition moves as
 * much, so the render does not slide), the parts' offsets are rewritten from their placements
 * (placeParts), and the new centre takes the velocity its material point had, v + ω × Δ (Δ the
 * centre's move in the world; momentum is kept). Joint anchors, the pointer's grip and rope ends
 * are stored from the origin, so none of them moves.
 * @param {PhysicsWorld} world @param {number} e @param {{ m: number, I: number, A: number, cx: number, cy: number }} mp
 */
export function applyMass(world, e, mp) {
  const c = world.components
  const o = originOf(c, e, { x: 0, y: 0 })
  c.LocalCenter.x[e] = mp.cx
  c.LocalCenter.y[e] = mp.cy
  const at = centreAt(c, e, o.x, o.y, c.Angle.value[e], { x: 0, y: 0 })
  const wx = at.x - c.Position.x[e],
    wy = at.y - c.Position.y[e]
  c.Position.x[e] = at.x
  c.Position.y[e] = at.y
  c.PrevPosition.x[e] += wx
  c.PrevPosition.y[e] += wy
  const w = c.AngularVelocity.value[e]
  c.Velocity.x[e] -= w * wy
  c.Velocity.y[e] += w * wx
  placeParts(world, e)
  if (hasComponent(world, e, c.Dynamic)) {
    const M = c.Mass
    M.mass[e] = mp.m
    M.invMass[e] = 1 / mp.m
    M.inertia[e] = mp.I
    M.invInertia[e] = mp.I > 0 && !hasComponent(world, e, c.FixedRotation) ? 1 / mp.I : 0
  }
  c.Material.density[e] = mp.A > 0 ? mp.m / mp.A : 0
  c.Compound.boundRadius[e] = reachOf(world, e)
  resetSolverBody(world, e)
  world.queryVersion++
  syncBodyParts(world, e)
}

/**
 * Rewrite each part's offset from compound e's centre of mass from its placement from the origin:
 * offset = local − LocalCenter, in the body frame. The one writer of Shape.offsetX/Y after spawn,
 * called whenever the centre moves.
 * @param {PhysicsWorld} world @param {number} e
 */
function placeParts(world, e) {
  const c = world.components
  const S = c.Shape
  const lx = c.LocalCenter.x[e],
    ly = c.LocalCenter.y[e]
  for (let p = c.Compound.first[e]; p !== 0; p = S.next[p]) {
    S.offsetX[p] = S.localX[p] - lx
    S.offsetY[p] = S.localY[p] - ly
  }
}

/**
 * @param {PhysicsWorld} world @param {string} where @param {number} e
 * @param {{ m: number, I: number }} mp
 */
export function checkMass(world, where, e, mp) {
  if (!hasComponent(world, e, world.components.Dynamic)) return
  if (!(mp.m > 0))
    throw new Error(
      `${where}: body ${e} would have mass ${mp.m} kg (its parts have density 0 or no area); a dynamic body needs mass > 0`,
    )
  if (!Number.isFinite(mp.m) || mp.m > MAX_MASS)
    throw new Error(`${where}: mass must be at most ${MAX_MASS} kg, got ${mp.m}`)
  if (!Number.isFinite(mp.I) || mp.I > MAX_INERTIA)
    throw new Error(`${where}: rotational inertia must be at most ${MAX_INERTIA} kg·m², got ${mp.I}`)
}

/**
 * Write every part's world pose and the velocity of its centre into its slots of Position,
 * Angle, Velocity and AngularVelocity, from its body: x_p = x_b + R(θ)·offset, θ_p = θ_b,
 * v_p = v_b + ω × r (r = R(θ)·offset), ω_p = ω_b. Detection calls it before the broad phase,
 * queries before building their tree, the render before drawing; a world without compounds
 * pays one empty loop. A part's velocity is the rigid velocity of its centre, so the kernels'
 * anchors (from the part's centre) and part velocities give the same relative velocities as the
 * body's (v_b + ω × (offset + anchor)).
 * @param {PhysicsWorld} world
 */
export function syncParts(world) {
  const parts = world.q.parts.dense
  if (parts.length === 0) return
  const c = world.components
  const px = c.Position.x,
    py = c.Position.y,
    ang = c.Angle.value
  const vx = c.Velocity.x,
    vy = c.Velocity.y,
    w = c.AngularVelocity.value
  const owner = c.Shape.body,
    ox = c.Shape.offsetX,
    oy = c.Shape.offsetY
  for (let i = 0; i < parts.length; i++) {
    const p = parts[i]
    const b = owner[p]
    const a = ang[b]
    const cs = Math.cos(a),
      sn = Math.sin(a)
    const rx = cs * ox[p] - sn * oy[p],
      ry = sn * ox[p] + cs * oy[p]
    px[p] = px[b] + rx
    py[p] = py[b] + ry
    ang[p] = a
    const wb = w[b]
    vx[p] = vx[b] - wb * ry
    vy[p] = vy[b] + wb * rx
    w[p] = wb
  }
}

/**
 * syncParts for the parts of one compound body e (after a spawn, a teleport, a change of parts,
 * a step that moved it, falling asleep).
 * @param {PhysicsWorld} world @param {number} e
 */
export function syncBodyParts(world, e) {
  const c = world.components
  const px = c.Position.x,
    py = c.Position.y,
    ang = c.Angle.value
  const vx = c.Velocity.x,
    vy = c.Velocity.y,
    w = c.AngularVelocity.value
  const next = c.Shape.next,
    ox = c.Shape.offsetX,
    oy = c.Shape.offsetY
  const a = ang[e]
  const cs = Math.cos(a),
    sn = Math.sin(a)
  for (let p = c.Compound.first[e]; p !== 0; p = next[p]) {
    // the same arithmetic as syncParts, so both write the same bits
    const rx = cs * ox[p] - sn * oy[p],
      ry = sn * ox[p] + cs * oy[p]
    px[p] = px[e] + rx
    py[p] = py[e] + ry
    ang[p] = a
    vx[p] = vx[e] - w[e] * ry
    vy[p] = vy[e] + w[e] * rx
    w[p] = w[e]
  }
}

/**
 * At the end of every step (src/loop.js): the parts of every compound body the step may have
 * moved (awake dynamic and kinematic ones) are put where their body is now, so that a game
 * reading a part's Position or Angle after step() (to draw it, to aim from it) gets the body's
 * pose ∘ the part's offset, not the pose detection saw at the start of the step. Static and
 * sleeping compounds did not move (one that fell asleep this step was synced by the sleep system
 * as it did). Costs one membership test per compound and one rotation per moving compound;
 * detection and queries still sync every part themselves (a system or the game may have written
 * a body's Position or Velocity since), so the physics reads exactly the bits it read before.
 * @param {PhysicsWorld} world
 */
export function syncMovedParts(world) {
  const compounds = world.q.compounds.dense
  if (compounds.length === 0) return
  const awake = world.q.awake,
    kinematic = world.q.kinematic
  for (let i = 0; i < compounds.length; i++) {
    const e = compounds[i]
    if (awake.has(e) || kinematic.has(e)) syncBodyParts(world, e)
  }
}

/**
 * Farthest outline point of compound e from its centre of mass, m.
 * @param {PhysicsWorld} world @param {number} e
 */
export function reachOf(world, e) {
  const S = world.components.Shape
  let reach = 0
  for (let p = world.components.Compound.first[e]; p !== 0; p = S.next[p])
    reach = Math.max(reach, Math.hypot(S.offsetX[p], S.offsetY[p]) + S.boundRadius[p])
  return reach
}
