/**
 * Body control: what a game does to a body between steps (or from an Input / Forces system):
 * set its velocity, teleport it, wake it or put it to sleep, change its type, lock its rotation,
 * drive a kinematic body to a pose, push it at a point. World-first free functions; every input
 * is validated (function, field and value in the message) before anything is written.
 *
 * Each call that moves a body wakes it (through the pipeline's wake hooks: the sleep system
 * wakes its whole island), so a sleeping body never ignores what a game asked of it.
 */
import { addComponent, commitRemovals, hasComponent, removeComponent } from 'bitecs'
import { SHAPE_CIRCLE, SHAPE_POLYGON } from '../components/shape.js'
import { capsuleAABB, circleAABB, polygonAABB } from './collide/aabb.js'
import { finite, liveBody, wakeBody } from './body.js'
import { applied, coord, speed, speedAfter } from './validate.js'
import { wakeTouching } from './wake.js'
import { syncBodyParts } from './compound-mass.js'
import { centreAt, originOf } from './frame.js'
import { polygonArea, polygonInertia } from './math/polygon.js'
import { defer, isLocked } from './structure.js'
import { resetSolverBody } from './world.js'

/** @typedef {import('./world.js').PhysicsWorld} PhysicsWorld */

/** @param {PhysicsWorld} world @param {number} e */
function typeOf(world, e) {
  const c = world.components
  return hasComponent(world, e, c.Dynamic)
    ? 'dynamic'
    : hasComponent(world, e, c.Kinematic)
      ? 'kinematic'
      : 'static'
}

/**
 * A body that may be given a velocity: dynamic or kinematic.
 * @param {PhysicsWorld} world @param {string} where @param {unknown} e
 */
function movable(world, where, e) {
  const id = liveBody(world, where, e)
  if (typeOf(world, id) === 'static')
    throw new Error(
      `${where}: e ${id} is a static body, which cannot move; make it kinematic or dynamic first (setBodyType)`,
    )
  return id
}

/**
 * Set a body's linear velocity (m/s) and wake it. Dynamic or kinematic bodies only.
 * @param {PhysicsWorld} world @param {number} e id or handle @param {number} vx @param {number} vy
 */
export function setVelocity(world, e, vx, vy) {
  const where = 'setVelocity'
  const id = movable(world, where, e)
  speed(where, 'vx', vx)
  speed(where, 'vy', vy)
  wakeBody(world, id)
  world.components.Velocity.x[id] = vx
  world.components.Velocity.y[id] = vy
}

/**
 * Set a body's angular velocity (rad/s, clockwise on screen) and wake it. A body with fixed
 * rotation keeps spinning at this rate: nothing can change it (its inverse inertia is 0). The
 * body turns about its centre of mass (Velocity is the centre's), as in Box2D, Rapier and
 * planck.js; to turn a kinematic compound about its origin (a flipper about its pivot), drive it
 * with moveKinematic.
 * @param {PhysicsWorld} world @param {number} e @param {number} omega
 */
export function setAngularVelocity(world, e, omega) {
  const where = 'setAngularVelocity'
  const id = movable(world, where, e)
  speed(where, 'omega', omega)
  wakeBody(world, id)
  world.components.AngularVelocity.value[id] = omega
}

/**
 * Move a body to a pose at once (any type): the pose of its origin (the x, y it was spawned at,
 * bodyPose; for a body with its own shape, its centre), turned by `angle` about the origin, so
 * its centre of mass lands at (x, y) + R(angle)·centerOfMass. PrevPosition / PrevAngle are set too, so rendering
 * does not interpolate across the jump; the body's broad-phase box is recomputed; the
 * warm-start impulses of its contacts are dropped (they belonged to the old place, and the next
 * detection finds its new contacts); the body and everything it touched wake (a pile resting on
 * a moved static body falls). Velocity is kept: call setVelocity to change it.
 * @param {PhysicsWorld} world @param {number} e
 * @param {{ x?: number, y?: number, angle?: number }} pose m, m, rad; omitted ones are kept
 */
export function teleport(world, e, pose) {
  const where = 'teleport'
  const id = liveBody(world, where, e)
  if (pose === null || typeof pose !== 'object')
    throw new Error(`${where}: pose must be an object { x?, y?, angle? }, got ${String(pose)}`)
  for (const k of Object.keys(pose)) {
    if (k !== 'x' && k !== 'y' && k !== 'angle')
      throw new Error(`${where}: pose: unknown key '${k}'; a pose has x, y, angle`)
  }
  const c = world.components
  const o = originOf(c, id, { x: 0, y: 0 })
  const x = coord(where, 'x', pose.x ?? o.x)
  const y = coord(where, 'y', pose.y ?? o.y)
  const angle = finite(where, 'angle', pose.angle ?? c.Angle.value[id])
  const at = centreAt(c, id, x, y, angle, o)
  c.Position.x[id] = c.PrevPosition.x[id] = at.x
  c.Position.y[id] = c.PrevPosition.y[id] = at.y
  c.Angle.value[id] = c.PrevAngle.value[id] = angle
  resetSolverBody(world, id)
  const C = world.contacts
  for (let i = 0; i < C.count; i++) {
    if (C.bodyA[i] !== id && C.bodyB[i] !== id) continue
    for (let j = 0; j < 2; j++) {
      C.normalImpulse[2 * i + j] = 0
      C.tangentImpulse[2 * i + j] = 0
    }
  }
  updateBox(world, id)
  world.queryVersion++
  wakeTouching(world, id) // what it touched, and what it overlaps at its new place (src/wake.js)
}

/**
 * Recompute body e's broad-phase box (and cached rotation) at its current pose, as detection
 * would (tight box grown by half the speculative distance; no motion sweep: it has not moved).
 * @param {PhysicsWorld} world @param {number} e
 */
function updateBox(world, e) {
  const bp = world.broadphase
  const c = world.components
  if (bp && hasComponent(world, e, c.Compound)) {
    // a compound's boxes are its parts' (src/compound.js): place the parts, then box each
    syncBodyParts(world, e)
    for (let p = c.Compound.first[e]; p !== 0; p = c.Shape.next[p]) updateBox(world, p)
    return
  }
  if (!bp || !hasComponent(world, e, c.Shape)) return
  const t = c.Shape.type[e]
  const x = c.Position.x[e],
    y = c.Position.y[e]
  const cs = Math.cos(c.Angle.value[e]),
    sn = Math.sin(c.Angle.value[e])
  const o = 4 * e
  if (t === SHAPE_CIRCLE) circleAABB(x, y, c.Circle.radius[e], bp.aabb, o)
  else {
    bp.cos[e] = cs
    bp.sin[e] = sn
    if (t === SHAPE_POLYGON)
      polygonAABB(x, y, cs, sn, world.shapes.verts, c.Polygon.start[e], c.Polygon.count[e], bp.aabb, o)
    else {
      const K = c.Capsule
      capsuleAABB(x, y, cs, sn, K.p1x[e], K.p1y[e], K.p2x[e], K.p2y[e], K.radius[e], bp.aabb, o)
    }
  }
  const g = 0.5 * world.settings.speculativeDistance
  bp.aabb[o] -= g
  bp.aabb[o + 1] -= g
  bp.aabb[o + 2] += g
  bp.aabb[o + 3] += g
  bp.ext[e] = 0
}

/**
 * Wake a body (and, with the sleep system, its whole island), restarting its sleep timer.
 * @param {PhysicsWorld} world @param {number} e
 */
export function wake(world, e) {
  wakeBody(world, liveBody(world, 'wake', e))
}

/**
 * Put a dynamic body to sleep now, with its whole island (the awake bodies it touches or is
 * jointed to, transitively): velocities are zeroed and the island sleeps as if it had been still
 * for sleepTime. It wakes as any sleeping island does (a touch by a moving body, a force, …).
 * Needs the sleep system (updateSleep) and settings.enableSleep; a KeepAwake body in the island
 * is an error.
 * @param {PhysicsWorld} world @param {number} e
 */
export function putToSleep(world, e) {
  const where = 'putToSleep'
  const id = liveBody(world, where, e)
  if (typeOf(world, id) !== 'dynamic')
    throw new Error(`${where}: e ${id} is a ${typeOf(world, id)} body; only dynamic bodies sleep`)
  const hooks = world.pipeline ? world.pipeline.hooks.sleep : []
  if (hooks.length === 0)
    throw new Error(
      `${where}: the world has no sleep system; add updateSleep (bitphys/systems) to the scene's systems`,
    )
  if (!world.settings.enableSleep)
    throw new Error(`${where}: settings.enableSleep is false, so nothing may sleep (got e ${id})`)
  for (let i = 0; i < hooks.length; i++) hooks[i](world, id)
}

/**
 * Keep a dynamic body (and so its island) from falling asleep, or allow it again.
 * @param {PhysicsWorld} world @param {number} e @param {boolean} on
 */
export function keepAwake(world, e, on) {
  const where = 'keepAwake'
  const id = liveBody(world, where, e)
  if (typeof on !== 'boolean') throw new Error(`${where}: on must be true or false, got ${String(on)}`)
  const tag = world.components.KeepAwake
  if (on) {
    wakeBody(world, id)
    addComponent(world, id, tag)
  } else if (hasComponent(world, id, tag)) removeComponent(world, id, tag)
}

/**
 * Mass properties of body e's shape at its Material.density (the spawn formulas, src/body.js):
 * area (m²) and second moment of area about the centre (m⁴).
 * @param {PhysicsWorld} world @param {number} e
 * @returns {{ area: number, J: number }}
 */
function shapeMass(world, e) {
  const c = world.components
  const t = c.Shape.type[e]
  if (t === SHAPE_CIRCLE) {
    const r = c.Circle.radius[e]
    const area = Math.PI * r * r
    return { area, J: 0.5 * area * r * r }
  }
  if (t === SHAPE_POLYGON) {
    const start = c.Polygon.start[e],
      n = c.Polygon.count[e]
    const pts = Array.from(world.shapes.verts.subarray(2 * start, 2 * (start + n)))
    return { area: polygonArea(pts), J: polygonInertia(pts) }
  }
  // capsule: box 2r × len plus two half discs (as spawnCapsule)
  const K = c.Capsule
  const r = K.radius[e]
  const len = Math.hypot(K.p2x[e] - K.p1x[e], K.p2y[e] - K.p1y[e])
  const rr = r * r
  const circleArea = Math.PI * rr
  const boxArea = 2 * r * len
  const lc = (4 * r) / (3 * Math.PI)
  const hl = 0.5 * len
  return {
    area: circleArea + boxArea,
    J: circleArea * (0.5 * rr + hl * hl + 2 * hl * lc) + (boxArea * (4 * rr + len * len)) / 12,
  }
}

/**
 * Change a body's type at run time. To 'dynamic': mass and inertia from its shape and
 * Material.density (1 kg/m² if it had none, as at spawn), inertia infinite if it has fixed
 * rotation. To 'static': velocity zeroed. To 'kinematic': velocity kept, infinite mass. The body
 * and everything it touches wake (a pile resting on a platform turned dynamic falls with it).
 * @param {PhysicsWorld} world @param {number} e @param {'dynamic' | 'static' | 'kinematic'} type
 */
export function setBodyType(world, e, type) {
  const where = 'setBodyType'
  const id = liveBody(world, where, e)
  if (type !== 'dynamic' && type !== 'static' && type !== 'kinematic')
    throw new Error(`${where}: type must be 'dynamic', 'static' or 'kinematic', got '${String(type)}'`)
  const c = world.components
  const compound = hasComponent(world, id, c.Compound)
  if (!compound && !hasComponent(world, id, c.Shape))
    throw new Error(
      `${where}: e ${id} has no collision shape (a particle or pendulum bob); its type is fixed`,
    )
  let mass = 0,
    inertia = 0,
    density = c.Material.density[id]
  if (type === 'dynamic' && compound) {
    // the parts' densities about the body's centre of mass (parallel-axis theorem,
    // docs/physics.md "Compound bodies"); parts all of density 0 count at 1 kg/m², as at spawn
    let any = false
    for (let p = c.Compound.first[id]; p !== 0; p = c.Shape.next[p]) any ||= c.Material.density[p] > 0
    for (let p = c.Compound.first[id]; p !== 0; p = c.Shape.next[p]) {
      const { area, J } = shapeMass(world, p)
      const rho = any ? c.Material.density[p] : 1
      const ox = c.Shape.offsetX[p],
        oy = c.Shape.offsetY[p]
      mass += rho * area
      inertia += rho * (J + area * (ox * ox + oy * oy))
    }
    if (!(mass > 0))
      throw new Error(`${where}: e ${id}: its parts have no area (segments); a dynamic body needs mass > 0`)
  } else if (type === 'dynamic') {
    const { area, J } = shapeMass(world, id)
    if (!(area > 0))
      throw new Error(`${where}: e ${id} has no area (a segment); a dynamic body needs radius > 0`)
    if (!(density > 0)) density = 1
    mass = density * area
    inertia = density * J
  }
  if (isLocked(world)) {
    // inside a step the type queries are being iterated: applied when it ends (src/structure.js)
    const gen = world.generation[id]
    defer(world, () => {
      if (world.generation[id] === gen) setBodyType(world, id, type)
    })
    return
  }
  // wake first, while the sleep system still sees the old type (it wakes the island)
  wakeBody(world, id)
  wakeTouching(world, id)
  for (const tag of [c.Dynamic, c.Static, c.Kinematic, c.Sleeping]) {
    if (hasComponent(world, id, tag)) removeComponent(world, id, tag)
  }
  addComponent(world, id, type === 'dynamic' ? c.Dynamic : type === 'static' ? c.Static : c.Kinematic)
  commitRemovals(world)
  // the broad phase keeps static bodies apart from the moving ones: a type change rebuilds it
  if (world.broadphase) world.broadphase.dirty = true
  const M = c.Mass
  M.mass[id] = mass
  M.invMass[id] = mass > 0 ? 1 / mass : 0
  M.inertia[id] = inertia
  M.invInertia[id] = inertia > 0 && !hasComponent(world, id, c.FixedRotation) ? 1 / inertia : 0
  if (!compound) c.Material.density[id] = type === 'dynamic' ? density : c.Material.density[id]
  if (type === 'static') {
    c.Velocity.x[id] = c.Velocity.y[id] = c.AngularVelocity.value[id] = 0
    // at rest where it is: the step no longer renews a static body's previous pose (loop.js)
    c.PrevPosition.x[id] = c.Position.x[id]
    c.PrevPosition.y[id] = c.Position.y[id]
    c.PrevAngle.value[id] = c.Angle.value[id]
  }
  resetSolverBody(world, id)
  // what it overlaps as its new type (src/wake.js); restarts its sleep timer if dynamic now
  wakeTouching(world, id)
}

/**
 * Lock (or unlock) a body's rotation: infinite rotational inertia, so contacts, joints and
 * torques no longer turn it; its angular velocity is zeroed when locking. Unlocking restores the
 * inertia of its shape.
 * @param {PhysicsWorld} world @param {number} e @param {boolean} fixed
 */
export function setFixedRotation(world, e, fixed) {
  const where = 'setFixedRotation'
  const id = liveBody(world, where, e)
  if (typeof fixed !== 'boolean')
    throw new Error(`${where}: fixed must be true or false, got ${String(fixed)}`)
  const c = world.components
  wakeBody(world, id)
  if (fixed) {
    addComponent(world, id, c.FixedRotation)
    c.Mass.invInertia[id] = 0
    c.AngularVelocity.value[id] = 0
  } else {
    if (hasComponent(world, id, c.FixedRotation)) removeComponent(world, id, c.FixedRotation)
    const I = c.Mass.inertia[id]
    c.Mass.invInertia[id] = typeOf(world, id) === 'dynamic' && I > 0 ? 1 / I : 0
  }
}

/**
 * Drive a kinematic body to the pose (x, y, angle) of its origin (bodyPose) at the end of the
 * next step: its centre of mass is sent to where that pose puts it, (x, y) + R(angle)·centerOfMass,
 * with velocity (target centre − centre) / dt and ω = (angle − θ) / dt (the position integrator
 * moves a kinematic body by v·dt per step, split over the substeps), so the bodies it pushes see
 * a real velocity (friction carries a crate on a moving platform). A flipper spawned at its pivot
 * turns about the pivot: moveKinematic(world, flipper, pivotX, pivotY, angle) each step (the
 * velocities are the chord of the arc its centre takes, so the pivot is where it was after every
 * step). Call it every step to follow a path; the velocity stays until changed.
 * @param {PhysicsWorld} world @param {number} e @param {number} x @param {number} y
 * @param {number} [angle] rad (default: keep the current angle)
 */
export function moveKinematic(world, e, x, y, angle) {
  const where = 'moveKinematic'
  const id = liveBody(world, where, e)
  if (typeOf(world, id) !== 'kinematic')
    throw new Error(`${where}: e ${id} is a ${typeOf(world, id)} body; moveKinematic drives kinematic bodies`)
  coord(where, 'x', x)
  coord(where, 'y', y)
  const c = world.components
  const a = angle === undefined ? c.Angle.value[id] : finite(where, 'angle', angle)
  const dt = world.settings.dt
  const at = centreAt(c, id, x, y, a, { x: 0, y: 0 })
  speedAfter(where, 'x', (at.x - c.Position.x[id]) / dt)
  speedAfter(where, 'y', (at.y - c.Position.y[id]) / dt)
  speedAfter(where, 'angle', (a - c.Angle.value[id]) / dt)
  c.Velocity.x[id] = (at.x - c.Position.x[id]) / dt
  c.Velocity.y[id] = (at.y - c.Position.y[id]) / dt
  c.AngularVelocity.value[id] = (a - c.Angle.value[id]) / dt
}

/**
 * Accumulate a force (N) at a world point (m) for the next step: also the torque (p − x) × F.
 * @param {PhysicsWorld} world @param {number} e
 * @param {number} fx @param {number} fy @param {number} px @param {number} py
 */
export function applyForceAtPoint(world, e, fx, fy, px, py) {
  const where = 'applyForceAtPoint'
  const id = liveBody(world, where, e)
  applied(where, 'fx', fx)
  applied(where, 'fy', fy)
  coord(where, 'px', px)
  coord(where, 'py', py)
  const c = world.components
  c.Force.x[id] += fx
  c.Force.y[id] += fy
  c.Force.torque[id] += (px - c.Position.x[id]) * fy - (py - c.Position.y[id]) * fx
  world.forcesDirty = true
  wakeBody(world, id)
}

/**
 * Apply an impulse (N·s) at a world point (m) now: Δv = J/m, Δω = (p − x) × J / I.
 * @param {PhysicsWorld} world @param {number} e
 * @param {number} jx @param {number} jy @param {number} px @param {number} py
 */
export function applyImpulseAtPoint(world, e, jx, jy, px, py) {
  const where = 'applyImpulseAtPoint'
  const id = liveBody(world, where, e)
  finite(where, 'jx', jx)
  finite(where, 'jy', jy)
  coord(where, 'px', px)
  coord(where, 'py', py)
  const c = world.components
  const r = (px - c.Position.x[id]) * jy - (py - c.Position.y[id]) * jx
  speedAfter(where, 'jx', c.Velocity.x[id] + jx * c.Mass.invMass[id])
  speedAfter(where, 'jy', c.Velocity.y[id] + jy * c.Mass.invMass[id])
  speedAfter(where, 'the impulse', c.AngularVelocity.value[id] + r * c.Mass.invInertia[id])
  wakeBody(world, id)
  c.Velocity.x[id] += jx * c.Mass.invMass[id]
  c.Velocity.y[id] += jy * c.Mass.invMass[id]
  c.AngularVelocity.value[id] += r * c.Mass.invInertia[id]
}

/**
 * Accumulate a torque (N·m, clockwise on screen) for the next step.
 * @param {PhysicsWorld} world @param {number} e @param {number} torque
 */
export function applyTorque(world, e, torque) {
  const where = 'applyTorque'
  const id = liveBody(world, where, e)
  applied(where, 'torque', torque)
  world.components.Force.torque[id] += torque
  world.forcesDirty = true
  wakeBody(world, id)
}

/**
 * Apply an angular impulse (N·m·s) now: Δω = L / I.
 * @param {PhysicsWorld} world @param {number} e @param {number} impulse
 */
export function applyAngularImpulse(world, e, impulse) {
  const where = 'applyAngularImpulse'
  const id = liveBody(world, where, e)
  finite(where, 'impulse', impulse)
  speedAfter(
    where,
    'impulse',
    world.components.AngularVelocity.value[id] + impulse * world.components.Mass.invInertia[id],
  )
  wakeBody(world, id)
  world.components.AngularVelocity.value[id] += impulse * world.components.Mass.invInertia[id]
}
