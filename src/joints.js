/**
 * Creating joints. Every function validates first and writes every Joint field, so recycled
 * entity ids carry nothing over. Anchors are given as world points and stored in each body's
 * frame from its origin (src/frame.js), as Box2D stores them: a change of the body's mass
 * (addShape, removeShape) moves its centre of mass but not its anchors. An anchor left out is
 * the body's origin (its centre of mass for a body with its own shape). Body id 0 is the world
 * (a fixed anchor).
 */
import { addComponent, commitRemovals, hasComponent, removeComponent } from 'bitecs'
import {
  BREAK_NEVER,
  JOINT_DISTANCE,
  JOINT_MOTOR,
  JOINT_POINTER,
  JOINT_PRISMATIC,
  JOINT_REVOLUTE,
  JOINT_ROPE,
  JOINT_WELD,
  JOINT_WHEEL,
  REVOLUTE_LIMIT,
  REVOLUTE_MOTOR,
  REVOLUTE_SPRING,
  SLIDER_LIMIT,
  SLIDER_MOTOR,
  SLIDER_SPRING,
} from '../components/joint.js'
import { pairKey } from './collision/contact-store.js'
import { entityId, newEntity, wakeBody } from './body.js'
import {
  MAX_ANGLE,
  MAX_APPLIED,
  MAX_COORD,
  MAX_FORCE,
  MAX_HERTZ,
  bool,
  checkOptions,
  checkOut,
  checkWorld,
  coord,
  nonNegative,
  num,
  point,
  show,
  speed,
} from './validate.js'
import { removeJointEntity } from './remove.js'
import { frameToWorld, originOf, worldToFrame } from './frame.js'
import { defer, isLocked } from './structure.js'

/** @typedef {import('./world.js').PhysicsWorld} PhysicsWorld */

/**
 * @param {PhysicsWorld} world @param {string} where @param {string} key @param {unknown} e
 * @returns {number}
 */
function bodyOrWorld(world, where, key, e) {
  if (e === 0) return 0
  const id = entityId(world, where, key, e)
  if (!hasComponent(world, id, world.components.Body))
    throw new Error(`${where}: ${key} must be a live body id or 0 (the world), got ${show(e)} (not a body)`)
  return id
}

/**
 * The joint entity e for a set…Joint function: the world and e checked, and for a type other
 * than 0 that e is a joint of that type ('a revolute joint entity'); returns its id.
 * @param {PhysicsWorld} world @param {string} where @param {unknown} e
 * @param {number} [type] a JOINT_* kind, 0: any joint @param {string} [what] its name in errors
 * @returns {number}
 */
function jointEntity(world, where, e, type = 0, what = '') {
  checkWorld(where, world)
  const id = entityId(world, where, 'e', e, 'joint')
  const J = world.components.Joint
  if (!hasComponent(world, id, J) || (type !== 0 && J.type[id] !== type)) {
    const kind = type === 0 ? '' : `${what} `
    throw new Error(`${where}: e must be a ${kind}joint entity, got ${show(e)} (not a ${kind}joint)`)
  }
  return id
}

/** Wakes joint id's bodies (a changed option takes effect on them). @param {PhysicsWorld} world @param {number} id */
function wakeJoint(world, id) {
  const J = world.components.Joint
  if (J.a[id] !== 0) wakeBody(world, J.a[id])
  if (J.b[id] !== 0) wakeBody(world, J.b[id])
}

// the shared checks (src/validate.js); checkOptions stays exported here for its callers
export { checkOptions }

/**
 * World point → body frame of e, from its origin; for the world (0) the point itself.
 * @param {PhysicsWorld} world @param {number} e @param {number} x @param {number} y
 * @returns {[number, number]}
 */
function toLocal(world, e, x, y) {
  const p = worldToFrame(world.components, e, x, y, { x: 0, y: 0 })
  return [p.x, p.y]
}

/**
 * The anchor on body e for side 'A' or 'B' of a two-anchor joint: `anchor<side>` (a world point),
 * `localAnchor<side>` (a point of e's frame from its origin, Box2D's local anchors; for the world,
 * 0, a world point) or neither (e's origin). Returns the world point and, for a local anchor, the
 * local point to store as given.
 * @param {PhysicsWorld} world @param {string} where @param {Record<string, unknown>} o
 * @param {'A' | 'B'} side @param {number} e
 * @returns {{ w: [number, number], l: [number, number] | null }}
 */
function anchorOption(world, where, o, side, e) {
  const wk = `anchor${side}`,
    lk = `localAnchor${side}`
  if (o[wk] !== undefined && o[lk] !== undefined)
    throw new Error(`${where}: give ${wk} (a world point) or ${lk} (in the body's frame), not both`)
  if (o[lk] !== undefined) {
    const l = point(where, lk, o[lk])
    const p = frameToWorld(world.components, e, l[0], l[1], { x: 0, y: 0 })
    return { w: [p.x, p.y], l }
  }
  return { w: o[wk] !== undefined ? point(where, wk, o[wk]) : origin(world, e), l: null }
}

/**
 * The two anchors of a one-point joint (revolute, weld, prismatic, wheel): each side's
 * `localAnchor<side>` (a point of its body's frame from its origin, kept exactly as given: Box2D's
 * joint definitions, what documentFromWorld writes back) or else the world point p. Returns the
 * world points and the local points to keep.
 * @param {PhysicsWorld} world @param {string} where @param {Record<string, unknown>} o
 * @param {number} a @param {number} b @param {() => [number, number]} p the world point (read only when needed)
 */
function pinAnchors(world, where, o, a, b, p) {
  const la = o.localAnchorA === undefined ? null : point(where, 'localAnchorA', o.localAnchorA)
  const lb = o.localAnchorB === undefined ? null : point(where, 'localAnchorB', o.localAnchorB)
  if (la !== null && lb !== null && (o.x !== undefined || o.y !== undefined))
    throw new Error(`${where}: give x, y (a world point) or localAnchorA and localAnchorB, not both`)
  const w = la !== null && lb !== null ? null : p()
  /** @param {number} e @param {[number, number] | null} l @returns {[number, number]} */
  const at = (e, l) => {
    if (l === null) return /** @type {[number, number]} */ (w)
    const q = frameToWorld(world.components, e, l[0], l[1], { x: 0, y: 0 })
    return [q.x, q.y]
  }
  return { pa: at(a, la), pb: at(b, lb), la, lb }
}

/**
 * A joint's `referenceAngle` option (rad, θ_b − θ_a at which its angle is 0), written over the
 * one writeJoint took from the bodies' current angles; left out, that one stays.
 * @param {PhysicsWorld} world @param {string} where @param {number} e @param {unknown} v
 */
function writeReferenceAngle(world, where, e, v) {
  if (v !== undefined)
    world.components.Joint.referenceAngle[e] = num(where, 'referenceAngle', v, -MAX_ANGLE, MAX_ANGLE)
}

/**
 * A joint held at one point (revolute, weld, prismatic, wheel): written with length 0 (both
 * anchors at the same world point) and its `referenceAngle` option, validated first.
 * @param {PhysicsWorld} world @param {string} where @param {number} type JOINT_*
 * @param {number} a @param {number} b @param {ReturnType<typeof pinAnchors>} P
 * @param {Record<string, any>} o the spawn options (collideConnected, breakForce, breakTorque, referenceAngle)
 * @returns {number}
 */
function writePinJoint(world, where, type, a, b, P, o) {
  if (o.referenceAngle !== undefined) num(where, 'referenceAngle', o.referenceAngle, -MAX_ANGLE, MAX_ANGLE)
  const e = writeJoint(
    world,
    where,
    type,
    a,
    b,
    P.pa,
    P.pb,
    { length: 0, collideConnected: o.collideConnected, breakForce: o.breakForce, breakTorque: o.breakTorque },
    P.la,
    P.lb,
  )
  writeReferenceAngle(world, where, e, o.referenceAngle)
  return e
}

/**
 * Body e's origin in the world (the default anchor); (0, 0) for the world.
 * @param {PhysicsWorld} world @param {number} e
 * @returns {[number, number]}
 */
function origin(world, e) {
  if (e === 0) return [0, 0]
  const p = originOf(world.components, e, { x: 0, y: 0 })
  return [p.x, p.y]
}

/**
 * @param {PhysicsWorld} world
 * @param {string} where
 * @param {number} type
 * @param {number} a
 * @param {number} b
 * @param {[number, number]} pa world anchor on a
 * @param {[number, number]} pb world anchor on b
 * @param {{ length?: number, hertz?: number, dampingRatio?: number, maxForce?: number, collideConnected?: boolean } & BreakOptions} o
 *   breakForce and breakTorque are read here for every joint type (BREAK_OPTIONS)
 * @param {[number, number] | null} [la] the anchor on a in a's frame, when it was given so (kept exactly)
 * @param {[number, number] | null} [lb] the same on b
 */
function writeJoint(world, where, type, a, b, pa, pb, o, la = null, lb = null) {
  if (a === b) throw new Error(`${where}: a and b must be different bodies, got ${a} twice`)
  if (o.collideConnected !== undefined) bool(where, 'collideConnected', o.collideConnected)
  const brk = breakLimits(where, o, BREAK_NEVER, BREAK_NEVER)
  const hertz = nonNegative(where, 'hertz', o.hertz ?? 0, MAX_HERTZ)
  const zeta = nonNegative(where, 'dampingRatio', o.dampingRatio ?? 0.7, 1e6)
  const length =
    o.length === undefined
      ? Math.hypot(pb[0] - pa[0], pb[1] - pa[1])
      : nonNegative(where, 'length', o.length, 3 * MAX_COORD)
  if ((type === JOINT_DISTANCE || type === JOINT_ROPE) && !(length > 0))
    throw new Error(`${where}: length must be > 0, got ${length}`)
  const maxForce = o.maxForce === undefined ? 0 : nonNegative(where, 'maxForce', o.maxForce)
  const c = world.components
  const e = newEntity(world, where)
  addComponent(world, e, c.Joint)
  const J = c.Joint
  const [lax, lay] = la ?? toLocal(world, a, pa[0], pa[1])
  const [lbx, lby] = lb ?? toLocal(world, b, pb[0], pb[1])
  J.type[e] = type
  J.a[e] = a
  J.b[e] = b
  J.localAx[e] = lax
  J.localAy[e] = lay
  J.localBx[e] = lbx
  J.localBy[e] = lby
  J.length[e] = length
  J.hertz[e] = hertz
  J.dampingRatio[e] = zeta
  J.referenceAngle[e] = (b === 0 ? 0 : c.Angle.value[b]) - (a === 0 ? 0 : c.Angle.value[a])
  J.targetX[e] = type === JOINT_POINTER ? pa[0] : pb[0]
  J.targetY[e] = type === JOINT_POINTER ? pa[1] : pb[1]
  J.maxForce[e] = maxForce
  J.rope[e] = 0 // spawnRope marks its pins and tethers
  J.ropeLo[e] = J.ropeHi[e] = 0
  J.revolute[e] = 0 // spawnRevoluteJoint writes its options after
  J.motorSpeed[e] = J.maxMotorTorque[e] = J.lowerAngle[e] = J.upperAngle[e] = 0
  J.springHertz[e] = J.springDampingRatio[e] = 0
  J.motorImpulse[e] = J.springImpulse[e] = J.lowerImpulse[e] = J.upperImpulse[e] = 0
  J.slider[e] = 0 // spawnPrismaticJoint and spawnWheelJoint write theirs after
  J.axisX[e] = J.axisY[e] = J.maxMotorForce[e] = J.lowerTranslation[e] = J.upperTranslation[e] = 0
  J.perpImpulse[e] = 0
  J.correctionFactor[e] = 0 // spawnMotorJoint writes its options after
  writeBreak(world, e, brk)
  J.rAx[e] = J.rAy[e] = J.rBx[e] = J.rBy[e] = J.dcx[e] = J.dcy[e] = 0
  J.impulseX[e] = J.impulseY[e] = J.impulseAxial[e] = J.impulseAngular[e] = 0
  if (!o.collideConnected && a !== 0 && b !== 0) {
    const cap = world.settings.capacity
    world.noCollide.add(pairKey(a, b, cap))
    world.noCollide.add(pairKey(b, a, cap))
  }
  if (a !== 0) wakeBody(world, a)
  if (b !== 0) wakeBody(world, b)
  return e
}

/**
 * The options every spawn function takes (its checkOptions list spreads them) and writeJoint
 * reads from its options object: a joint breaks (src/solver/joint-break.js) when its reaction
 * passes breakForce (N, |jointForce|) or breakTorque (N·m, |jointForce.torque|). A new joint type
 * takes them with `...BREAK_OPTIONS` in its checkOptions list and `breakForce: o.breakForce,
 * breakTorque: o.breakTorque` in the options it hands writeJoint (or o itself).
 */
export const BREAK_OPTIONS = /** @type {const} */ (['breakForce', 'breakTorque'])

/** @typedef {{ breakForce?: number, breakTorque?: number }} BreakOptions */

/**
 * breakForce and breakTorque of o, validated (>= 0; Infinity: never, stored as BREAK_NEVER), over
 * the given current values.
 * @param {string} where @param {BreakOptions} o @param {number} force @param {number} torque
 * @returns {[number, number]}
 */
function breakLimits(where, o, force, torque) {
  /** @param {'breakForce' | 'breakTorque'} k @param {number} was */
  const one = (k, was) => {
    const v = o[k]
    if (v === undefined) return was
    if (v === Number.POSITIVE_INFINITY) return BREAK_NEVER
    if (typeof v !== 'number' || Number.isNaN(v))
      throw new Error(`${where}: ${k} must be a number >= 0 or Infinity (never breaks), got ${show(v)}`)
    return nonNegative(where, k, v)
  }
  return [one('breakForce', force), one('breakTorque', torque)]
}

/**
 * Joint e's break limits, and its JointBreakable tag (the joints the break check walks) when
 * either is finite.
 * @param {PhysicsWorld} world @param {number} e @param {[number, number]} v
 */
function writeBreak(world, e, v) {
  const c = world.components
  c.Joint.breakForce[e] = v[0]
  c.Joint.breakTorque[e] = v[1]
  const breakable = v[0] < BREAK_NEVER || v[1] < BREAK_NEVER
  if (breakable && !hasComponent(world, e, c.JointBreakable)) addComponent(world, e, c.JointBreakable)
  else if (!breakable && hasComponent(world, e, c.JointBreakable)) {
    removeComponent(world, e, c.JointBreakable)
    // the breakable query drops it now between steps; inside one at the next step's start (a
    // joint left in it meanwhile has infinite limits and does not break)
    if (!isLocked(world)) commitRemovals(world)
  }
}

/**
 * Change when joint e (any type) breaks: `breakForce` (N) and `breakTorque` (N·m), those left
 * out keeping their values, Infinity for never. Between steps or from a hook inside one (the
 * step's break check then uses the new limits if it has not run yet).
 * @param {PhysicsWorld} world @param {number} e joint entity @param {BreakOptions} o
 */
export function setJointBreak(world, e, o) {
  const where = 'setJointBreak'
  const id = jointEntity(world, where, e)
  const J = world.components.Joint
  checkOptions(where, o, BREAK_OPTIONS)
  writeBreak(world, id, breakLimits(where, o, J.breakForce[id], J.breakTorque[id]))
}

/**
 * Distance joint: keeps the anchors `length` apart (default: their current distance). hertz 0
 * (the default) makes it rigid (a rod); hertz > 0 makes it a damped spring solved implicitly on
 * the solver (stable at any stiffness, unlike a force spring), with dampingRatio ζ (default 0.7).
 * Each anchor is a world point (anchorA, anchorB), a point of its body's frame from the body's
 * origin (localAnchorA, localAnchorB), or left out (the body's origin). a or b may be 0, the
 * world. The two bodies do not collide unless `collideConnected` is true (default false).
 * @param {PhysicsWorld} world
 * @param {{ a: number, b: number, anchorA?: {x: number, y: number}, anchorB?: {x: number, y: number}, localAnchorA?: {x: number, y: number}, localAnchorB?: {x: number, y: number}, length?: number, hertz?: number, dampingRatio?: number, collideConnected?: boolean } & BreakOptions} o
 * @returns {number} joint entity
 */
export function spawnDistanceJoint(world, o) {
  const where = 'spawnDistanceJoint'
  checkWorld(where, world)
  checkOptions(where, o, [
    'a',
    'b',
    'anchorA',
    'anchorB',
    'localAnchorA',
    'localAnchorB',
    'length',
    'hertz',
    'dampingRatio',
    'collideConnected',
    ...BREAK_OPTIONS,
  ])
  const a = bodyOrWorld(world, where, 'a', o.a)
  const b = bodyOrWorld(world, where, 'b', o.b)
  const A = anchorOption(world, where, o, 'A', a)
  const B = anchorOption(world, where, o, 'B', b)
  return writeJoint(world, where, JOINT_DISTANCE, a, b, A.w, B.w, o, A.l, B.l)
}

/**
 * Rope joint: keeps the anchors at most `length` apart (default: their current distance) and
 * lets them come closer freely, like a taut string; it only ever pulls (Box2D v2's b2RopeJoint).
 * spawnRope (src/rope.js) tethers every link to the rope's anchor with one, so that a heavy load
 * does not stretch the chain of light links. Bodies it joins still collide unless
 * `collideConnected` is false (default true: a string does not keep things apart). Anchors as for
 * spawnDistanceJoint (world, local from the body's origin, or the origin).
 * @param {PhysicsWorld} world
 * @param {{ a: number, b: number, anchorA?: {x: number, y: number}, anchorB?: {x: number, y: number}, localAnchorA?: {x: number, y: number}, localAnchorB?: {x: number, y: number}, length?: number, collideConnected?: boolean } & BreakOptions} o
 * @returns {number} joint entity
 */
export function spawnRopeJoint(world, o) {
  const where = 'spawnRopeJoint'
  checkWorld(where, world)
  checkOptions(where, o, [
    'a',
    'b',
    'anchorA',
    'anchorB',
    'localAnchorA',
    'localAnchorB',
    'length',
    'collideConnected',
    ...BREAK_OPTIONS,
  ])
  const a = bodyOrWorld(world, where, 'a', o.a)
  const b = bodyOrWorld(world, where, 'b', o.b)
  const A = anchorOption(world, where, o, 'A', a)
  const B = anchorOption(world, where, o, 'B', b)
  return writeJoint(
    world,
    where,
    JOINT_ROPE,
    a,
    b,
    A.w,
    B.w,
    {
      length: o.length,
      collideConnected: o.collideConnected ?? true,
      breakForce: o.breakForce,
      breakTorque: o.breakTorque,
    },
    A.l,
    B.l,
  )
}

/** A revolute joint's motor, limit and spring options (spawnRevoluteJoint, setRevoluteJoint). */
const REVOLUTE_OPTIONS = /** @type {const} */ ([
  'enableMotor',
  'motorSpeed',
  'maxMotorTorque',
  'enableLimit',
  'lowerAngle',
  'upperAngle',
  'enableSpring',
  'hertz',
  'dampingRatio',
])

/**
 * @typedef {{ enableMotor?: boolean, motorSpeed?: number, maxMotorTorque?: number,
 *   enableLimit?: boolean, lowerAngle?: number, upperAngle?: number,
 *   enableSpring?: boolean, hertz?: number, dampingRatio?: number }} RevoluteOptions
 */

/**
 * The revolute options o over joint e's current ones, validated, nothing written yet (e = 0: the
 * defaults). Returns the fields to write.
 * @param {PhysicsWorld} world @param {string} where @param {RevoluteOptions} o @param {number} e
 */
function revoluteOptions(world, where, o, e) {
  const J = world.components.Joint
  const was = e === 0 ? 0 : J.revolute[e]
  /** @param {'enableMotor' | 'enableLimit' | 'enableSpring'} k @param {number} bit */
  const flag = (k, bit) => (o[k] === undefined ? (was & bit) !== 0 : bool(where, k, o[k]))
  const motor = flag('enableMotor', REVOLUTE_MOTOR)
  const limit = flag('enableLimit', REVOLUTE_LIMIT)
  const spring = flag('enableSpring', REVOLUTE_SPRING)
  const motorSpeed = o.motorSpeed === undefined ? J.motorSpeed[e] : speed(where, 'motorSpeed', o.motorSpeed)
  const maxMotorTorque =
    o.maxMotorTorque === undefined
      ? J.maxMotorTorque[e]
      : nonNegative(where, 'maxMotorTorque', o.maxMotorTorque, MAX_APPLIED)
  const lowerAngle =
    o.lowerAngle === undefined
      ? J.lowerAngle[e]
      : num(where, 'lowerAngle', o.lowerAngle, -MAX_ANGLE, MAX_ANGLE)
  const upperAngle =
    o.upperAngle === undefined
      ? J.upperAngle[e]
      : num(where, 'upperAngle', o.upperAngle, -MAX_ANGLE, MAX_ANGLE)
  if (lowerAngle > upperAngle)
    throw new Error(`${where}: lowerAngle must be <= upperAngle, got ${lowerAngle} and ${upperAngle}`)
  const hertz = o.hertz === undefined ? J.springHertz[e] : nonNegative(where, 'hertz', o.hertz, MAX_HERTZ)
  const dampingRatio =
    o.dampingRatio === undefined
      ? e === 0
        ? 0.7
        : J.springDampingRatio[e]
      : nonNegative(where, 'dampingRatio', o.dampingRatio, 1e6)
  const bits = (motor ? REVOLUTE_MOTOR : 0) | (limit ? REVOLUTE_LIMIT : 0) | (spring ? REVOLUTE_SPRING : 0)
  return { bits, motorSpeed, maxMotorTorque, lowerAngle, upperAngle, hertz, dampingRatio }
}

/**
 * Writes revoluteOptions' result to joint e. An option turned off drops its accumulated impulse,
 * changed limits drop theirs (Box2D does the same), and impulseAngular stays their sum.
 * @param {PhysicsWorld} world @param {number} e @param {ReturnType<typeof revoluteOptions>} v
 */
function writeRevolute(world, e, v) {
  const J = world.components.Joint
  if (!(v.bits & REVOLUTE_MOTOR)) J.motorImpulse[e] = 0
  if (!(v.bits & REVOLUTE_SPRING)) J.springImpulse[e] = 0
  if (!(v.bits & REVOLUTE_LIMIT) || v.lowerAngle !== J.lowerAngle[e] || v.upperAngle !== J.upperAngle[e])
    J.lowerImpulse[e] = J.upperImpulse[e] = 0
  J.revolute[e] = v.bits
  J.motorSpeed[e] = v.motorSpeed
  J.maxMotorTorque[e] = v.maxMotorTorque
  J.lowerAngle[e] = v.lowerAngle
  J.upperAngle[e] = v.upperAngle
  J.springHertz[e] = v.hertz
  J.springDampingRatio[e] = v.dampingRatio
  J.impulseAngular[e] = J.motorImpulse[e] + J.springImpulse[e] + J.lowerImpulse[e] - J.upperImpulse[e]
}

/**
 * Revolute (pin) joint: bodies a and b share the world point (x, y) and rotate freely about it
 * (a or b may be 0, the world). They do not collide unless `collideConnected` is true (default
 * false). Its joint angle is θ_b − θ_a minus the angle it had when made (radians, not wrapped:
 * a wheel that turned twice is at 4π), and it may have, as in Box2D v3 and planck.js:
 * - a motor (`enableMotor`): drives ω_b − ω_a to `motorSpeed` (rad/s) with at most
 *   `maxMotorTorque` (N·m, default 0); a motor at speed 0 is a friction brake;
 * - limits (`enableLimit`): keeps the joint angle in [`lowerAngle`, `upperAngle`] (rad, default
 *   0 and 0), as rigid as the pin and speculative (it stops a fast swing at the limit, not past it);
 * - a spring (`enableSpring`): pulls the joint angle towards 0 at `hertz` (Hz, default 0: none)
 *   with `dampingRatio` (default 0.7), the distance joint's soft spring.
 * setRevoluteJoint changes them while it runs; jointMotorTorque reads the motor's torque.
 * @param {PhysicsWorld} world
 * The pin may be given as two local anchors instead (`localAnchorA`, `localAnchorB`: points of each
 * body's frame from its origin, kept exactly; Box2D's joint definition) and its zero angle as
 * `referenceAngle` (rad, θ_b − θ_a; default the current one), as documentFromWorld captures a
 * joint that has moved.
 * @param {{ a: number, b: number, x?: number, y?: number, localAnchorA?: {x: number, y: number}, localAnchorB?: {x: number, y: number}, referenceAngle?: number, collideConnected?: boolean } & RevoluteOptions & BreakOptions} o
 * @returns {number}
 */
export function spawnRevoluteJoint(world, o) {
  const where = 'spawnRevoluteJoint'
  checkWorld(where, world)
  checkOptions(where, o, [
    'a',
    'b',
    'x',
    'y',
    'localAnchorA',
    'localAnchorB',
    'referenceAngle',
    'collideConnected',
    ...REVOLUTE_OPTIONS,
    ...BREAK_OPTIONS,
  ])
  const a = bodyOrWorld(world, where, 'a', o.a)
  const b = bodyOrWorld(world, where, 'b', o.b)
  const P = pinAnchors(world, where, o, a, b, () => [coord(where, 'x', o.x), coord(where, 'y', o.y)])
  const v = revoluteOptions(world, where, o, 0)
  // the pin itself stays rigid: its hertz and dampingRatio are the spring's (Joint.springHertz)
  const e = writePinJoint(world, where, JOINT_REVOLUTE, a, b, P, o)
  writeRevolute(world, e, v)
  return e
}

/**
 * Change a revolute joint's motor, limits or spring (the options of spawnRevoluteJoint; those
 * left out keep their values), e.g. `setRevoluteJoint(world, hinge, { motorSpeed: -2 })` each
 * step a key is held. Wakes its bodies. Between steps or from a hook inside one; it takes
 * effect from the next step.
 * @param {PhysicsWorld} world @param {number} e revolute joint entity @param {RevoluteOptions} o
 */
export function setRevoluteJoint(world, e, o) {
  const where = 'setRevoluteJoint'
  const id = jointEntity(world, where, e, JOINT_REVOLUTE, 'revolute')
  checkOptions(where, o, REVOLUTE_OPTIONS)
  writeRevolute(world, id, revoluteOptions(world, where, o, id))
  wakeJoint(world, id)
}

/**
 * The torque (N·m) a revolute joint's motor applied to its body b during the last substep of
 * the last step (on a it is the opposite): its accumulated impulse over the substep, as
 * jointForce. 0 for a joint without a motor.
 * @param {PhysicsWorld} world @param {number} e joint entity
 * @returns {number}
 */
export function jointMotorTorque(world, e) {
  const where = 'jointMotorTorque'
  const id = jointId(world, where, e)
  // a prismatic joint's motor pushes (jointMotorForce)
  if (world.components.Joint.type[id] === JOINT_PRISMATIC) return 0
  return (world.components.Joint.motorImpulse[id] * world.settings.substeps) / world.settings.dt
}

/**
 * @param {PhysicsWorld} world @param {string} where @param {unknown} e
 * @returns {number} the live joint's id
 */
function jointId(world, where, e) {
  checkWorld(where, world)
  const id = entityId(world, where, 'e', e, 'joint')
  if (!hasComponent(world, id, world.components.Joint))
    throw new Error(`${where}: e must be a joint entity, got ${show(e)} (not a joint)`)
  return id
}

/** A prismatic joint's motor, limit and spring options (spawnPrismaticJoint, setPrismaticJoint). */
const PRISMATIC_OPTIONS = /** @type {const} */ ([
  'enableMotor',
  'motorSpeed',
  'maxMotorForce',
  'enableLimit',
  'lowerTranslation',
  'upperTranslation',
  'enableSpring',
  'hertz',
  'dampingRatio',
])

/** A wheel joint's options (spawnWheelJoint, setWheelJoint): its motor turns the wheel. */
const WHEEL_OPTIONS = /** @type {const} */ ([
  'enableMotor',
  'motorSpeed',
  'maxMotorTorque',
  'enableLimit',
  'lowerTranslation',
  'upperTranslation',
  'enableSpring',
  'hertz',
  'dampingRatio',
])

/**
 * @typedef {{ enableMotor?: boolean, motorSpeed?: number, maxMotorForce?: number,
 *   enableLimit?: boolean, lowerTranslation?: number, upperTranslation?: number,
 *   enableSpring?: boolean, hertz?: number, dampingRatio?: number }} PrismaticOptions
 */
/**
 * @typedef {{ enableMotor?: boolean, motorSpeed?: number, maxMotorTorque?: number,
 *   enableLimit?: boolean, lowerTranslation?: number, upperTranslation?: number,
 *   enableSpring?: boolean, hertz?: number, dampingRatio?: number }} WheelOptions
 */

/**
 * The prismatic or wheel options o over joint e's current ones, validated, nothing written yet
 * (e = 0: the type's defaults; a wheel's spring is on at 1 Hz by default). Returns the fields to
 * write.
 * @param {PhysicsWorld} world @param {string} where @param {Record<string, unknown>} o
 * @param {number} e @param {boolean} wheel
 */
function sliderOptions(world, where, o, e, wheel) {
  const J = world.components.Joint
  const fresh = e === 0
  const was = fresh ? (wheel ? SLIDER_SPRING : 0) : J.slider[e]
  /** @param {'enableMotor' | 'enableLimit' | 'enableSpring'} k @param {number} bit */
  const flag = (k, bit) => (o[k] === undefined ? (was & bit) !== 0 : bool(where, k, o[k]))
  const motor = flag('enableMotor', SLIDER_MOTOR)
  const limit = flag('enableLimit', SLIDER_LIMIT)
  const spring = flag('enableSpring', SLIDER_SPRING)
  const motorSpeed = o.motorSpeed === undefined ? J.motorSpeed[e] : speed(where, 'motorSpeed', o.motorSpeed)
  const mk = wheel ? 'maxMotorTorque' : 'maxMotorForce'
  const maxMotor =
    o[mk] === undefined
      ? wheel
        ? J.maxMotorTorque[e]
        : J.maxMotorForce[e]
      : nonNegative(where, mk, o[mk], MAX_APPLIED)
  const lower =
    o.lowerTranslation === undefined
      ? J.lowerTranslation[e]
      : num(where, 'lowerTranslation', o.lowerTranslation, -3 * MAX_COORD, 3 * MAX_COORD)
  const upper =
    o.upperTranslation === undefined
      ? J.upperTranslation[e]
      : num(where, 'upperTranslation', o.upperTranslation, -3 * MAX_COORD, 3 * MAX_COORD)
  if (lower > upper)
    throw new Error(`${where}: lowerTranslation must be <= upperTranslation, got ${lower} and ${upper}`)
  const hertz =
    o.hertz === undefined
      ? fresh
        ? wheel
          ? 1
          : 0
        : J.springHertz[e]
      : nonNegative(where, 'hertz', o.hertz, MAX_HERTZ)
  const dampingRatio =
    o.dampingRatio === undefined
      ? fresh
        ? 0.7
        : J.springDampingRatio[e]
      : nonNegative(where, 'dampingRatio', o.dampingRatio, 1e6)
  const bits = (motor ? SLIDER_MOTOR : 0) | (limit ? SLIDER_LIMIT : 0) | (spring ? SLIDER_SPRING : 0)
  return { bits, motorSpeed, maxMotor, lower, upper, hertz, dampingRatio }
}

/**
 * Writes sliderOptions' result to joint e. An option turned off drops its accumulated impulse,
 * changed limits drop theirs (as writeRevolute).
 * @param {PhysicsWorld} world @param {number} e @param {ReturnType<typeof sliderOptions>} v
 * @param {boolean} wheel
 */
function writeSlider(world, e, v, wheel) {
  const J = world.components.Joint
  if (!(v.bits & SLIDER_MOTOR)) J.motorImpulse[e] = 0
  if (!(v.bits & SLIDER_SPRING)) J.springImpulse[e] = 0
  if (!(v.bits & SLIDER_LIMIT) || v.lower !== J.lowerTranslation[e] || v.upper !== J.upperTranslation[e])
    J.lowerImpulse[e] = J.upperImpulse[e] = 0
  J.slider[e] = v.bits
  J.motorSpeed[e] = v.motorSpeed
  if (wheel) J.maxMotorTorque[e] = v.maxMotor
  else J.maxMotorForce[e] = v.maxMotor
  J.lowerTranslation[e] = v.lower
  J.upperTranslation[e] = v.upper
  J.springHertz[e] = v.hertz
  J.springDampingRatio[e] = v.dampingRatio
}

/**
 * The shared part of spawnPrismaticJoint and spawnWheelJoint: anchor (x, y) (default b's
 * origin) on both bodies, the axis (a world direction now, normalised, stored in a's frame).
 * @param {PhysicsWorld} world @param {string} where @param {Record<string, unknown>} o
 * @param {number} type @param {{ x: number, y: number }} axisDefault
 */
function spawnSlider(world, where, o, type, axisDefault) {
  const wheel = type === JOINT_WHEEL
  checkOptions(where, o, [
    'a',
    'b',
    'x',
    'y',
    'axis',
    'localAnchorA',
    'localAnchorB',
    'localAxisA',
    'referenceAngle',
    'collideConnected',
    ...(wheel ? WHEEL_OPTIONS : PRISMATIC_OPTIONS),
    ...BREAK_OPTIONS,
  ])
  const a = bodyOrWorld(world, where, 'a', o.a)
  const b = bodyOrWorld(world, where, 'b', o.b)
  const P = pinAnchors(world, where, o, a, b, () => {
    const [bx, by] = origin(world, b)
    return [coord(where, 'x', o.x ?? bx), coord(where, 'y', o.y ?? by)]
  })
  if (o.axis !== undefined && o.localAxisA !== undefined)
    throw new Error(`${where}: give axis (a world direction) or localAxisA (in a's frame), not both`)
  const local = o.localAxisA !== undefined
  const [ax, ay] = local
    ? point(where, 'localAxisA', o.localAxisA)
    : o.axis === undefined
      ? [axisDefault.x, axisDefault.y]
      : point(where, 'axis', o.axis)
  const len = Math.hypot(ax, ay)
  if (!(len > 1e-9))
    throw new Error(
      `${where}: ${local ? 'localAxisA' : 'axis'} must be a direction (a non-zero vector), got ${show(local ? o.localAxisA : o.axis)}`,
    )
  const v = sliderOptions(world, where, o, 0, wheel)
  // the joint itself is rigid: its hertz and dampingRatio are the spring's (Joint.springHertz)
  const e = writePinJoint(world, where, type, a, b, P, o)
  const c = world.components
  if (local) {
    // a unit axis read back from a joint is kept to the bit (dividing by a hypot of 1 − ulp would not)
    const unit = Math.abs(len - 1) <= 4 * Number.EPSILON
    c.Joint.axisX[e] = unit ? ax : ax / len
    c.Joint.axisY[e] = unit ? ay : ay / len
  } else {
    const th = a === 0 ? 0 : c.Angle.value[a]
    const cs = Math.cos(th),
      sn = Math.sin(th)
    const ux = ax / len,
      uy = ay / len
    c.Joint.axisX[e] = cs * ux + sn * uy
    c.Joint.axisY[e] = -sn * ux + cs * uy
  }
  writeSlider(world, e, v, wheel)
  return e
}

/**
 * Prismatic (slider) joint: body b slides along `axis` (a world direction now, default
 * {x: 1, y: 0}; it is fixed in a and turns with it) through the world point (x, y) (default b's
 * origin), and does not turn relative to a. a or b may be 0, the world. They do not collide
 * unless `collideConnected` is true (default false). Its translation (jointTranslation) is b's
 * anchor's distance along the axis from a's, 0 in the pose it was made in, and it may have, as
 * in Box2D v3 and planck.js:
 * - a motor (`enableMotor`): drives the relative speed along the axis to `motorSpeed` (m/s) with
 *   at most `maxMotorForce` (N, default 0);
 * - limits (`enableLimit`): keeps the translation in [`lowerTranslation`, `upperTranslation`] (m,
 *   default 0 and 0), rigid and speculative like the revolute's;
 * - a spring (`enableSpring`): pulls the translation towards 0 at `hertz` (Hz, default 0: none)
 *   with `dampingRatio` (default 0.7), stiffness k = m_u·(2π·hertz)² on the axis's effective
 *   mass m_u (docs/physics.md, "Prismatic and wheel joints").
 * setPrismaticJoint changes them while it runs; jointMotorForce reads the motor's force.
 * @param {PhysicsWorld} world
 * As Box2D's definition, the anchors may be given as `localAnchorA`, `localAnchorB` (each body's
 * frame, from its origin), the axis as `localAxisA` (a's frame) and the zero pose's angle as
 * `referenceAngle` (θ_b − θ_a), all kept as given (documentFromWorld writes them).
 * @param {{ a: number, b: number, x?: number, y?: number, axis?: {x: number, y: number}, localAnchorA?: {x: number, y: number}, localAnchorB?: {x: number, y: number}, localAxisA?: {x: number, y: number}, referenceAngle?: number, collideConnected?: boolean } & PrismaticOptions & BreakOptions} o
 * @returns {number} joint entity
 */
export function spawnPrismaticJoint(world, o) {
  const where = 'spawnPrismaticJoint'
  checkWorld(where, world)
  return spawnSlider(world, where, /** @type {Record<string, unknown>} */ (o), JOINT_PRISMATIC, {
    x: 1,
    y: 0,
  })
}

/**
 * Wheel joint: a is the chassis, b the wheel. b's anchor (x, y) (default b's origin, the wheel's
 * centre) slides along `axis` (the suspension's direction, a world direction now, default
 * {x: 0, y: 1}; fixed in a) on a spring, and b turns freely. a or b may be 0, the world. It may
 * have, as in Box2D v3 and planck.js:
 * - the suspension spring (`enableSpring`, default true): pulls the translation towards 0 at
 *   `hertz` (Hz, default 1) with `dampingRatio` (default 0.7), on the axis's effective mass;
 * - limits on the suspension travel (`enableLimit`, `lowerTranslation`, `upperTranslation`, m);
 * - a motor (`enableMotor`): drives ω_b − ω_a to `motorSpeed` (rad/s) with at most
 *   `maxMotorTorque` (N·m): it turns the wheel, as a car's engine.
 * The two bodies do not collide unless `collideConnected` is true (default false).
 * setWheelJoint changes them; jointMotorTorque reads the motor's torque.
 * @param {PhysicsWorld} world
 * Local anchors, `localAxisA` and `referenceAngle` as spawnPrismaticJoint.
 * @param {{ a: number, b: number, x?: number, y?: number, axis?: {x: number, y: number}, localAnchorA?: {x: number, y: number}, localAnchorB?: {x: number, y: number}, localAxisA?: {x: number, y: number}, referenceAngle?: number, collideConnected?: boolean } & WheelOptions & BreakOptions} o
 * @returns {number} joint entity
 */
export function spawnWheelJoint(world, o) {
  const where = 'spawnWheelJoint'
  checkWorld(where, world)
  return spawnSlider(world, where, /** @type {Record<string, unknown>} */ (o), JOINT_WHEEL, { x: 0, y: 1 })
}

/**
 * @param {PhysicsWorld} world @param {string} where @param {unknown} e @param {number} type
 * @param {Record<string, unknown>} o @param {readonly string[]} known
 */
function setSlider(world, where, e, type, o, known) {
  const id = jointEntity(world, where, e, type, type === JOINT_WHEEL ? 'wheel' : 'prismatic')
  checkOptions(where, o, known)
  writeSlider(world, id, sliderOptions(world, where, o, id, type === JOINT_WHEEL), type === JOINT_WHEEL)
  wakeJoint(world, id)
}

/**
 * Change a prismatic joint's motor, limits or spring (the options of spawnPrismaticJoint; those
 * left out keep their values). Wakes its bodies; takes effect from the next step.
 * @param {PhysicsWorld} world @param {number} e prismatic joint entity @param {PrismaticOptions} o
 */
export function setPrismaticJoint(world, e, o) {
  setSlider(
    world,
    'setPrismaticJoint',
    e,
    JOINT_PRISMATIC,
    /** @type {Record<string, unknown>} */ (o),
    PRISMATIC_OPTIONS,
  )
}

/**
 * Change a wheel joint's motor, limits or suspension spring (the options of spawnWheelJoint;
 * those left out keep their values), e.g. `setWheelJoint(world, rear, { motorSpeed: -20 })`
 * while a key is held. Wakes its bodies; takes effect from the next step.
 * @param {PhysicsWorld} world @param {number} e wheel joint entity @param {WheelOptions} o
 */
export function setWheelJoint(world, e, o) {
  setSlider(world, 'setWheelJoint', e, JOINT_WHEEL, /** @type {Record<string, unknown>} */ (o), WHEEL_OPTIONS)
}

/**
 * The force (N) a prismatic joint's motor applied to its body b along the axis during the last
 * substep of the last step (on a the opposite), as jointMotorTorque. 0 for any other joint.
 * @param {PhysicsWorld} world @param {number} e joint entity
 * @returns {number}
 */
export function jointMotorForce(world, e) {
  const id = jointId(world, 'jointMotorForce', e)
  const J = world.components.Joint
  if (J.type[id] !== JOINT_PRISMATIC) return 0
  return (J.motorImpulse[id] * world.settings.substeps) / world.settings.dt
}

/**
 * A prismatic or wheel joint's translation (m): b's anchor's distance from a's along the axis
 * (as it is turned by a now), 0 in the pose the joint was made in.
 * @param {PhysicsWorld} world @param {number} e prismatic or wheel joint entity
 * @returns {number}
 */
export function jointTranslation(world, e) {
  const where = 'jointTranslation'
  const id = jointId(world, where, e)
  const J = world.components.Joint
  if (J.type[id] !== JOINT_PRISMATIC && J.type[id] !== JOINT_WHEEL)
    throw new Error(`${where}: e must be a prismatic or wheel joint, got ${show(e)} (type ${J.type[id]})`)
  const a = J.a[id]
  const [ax, ay] = anchorWorld(world, a, J.localAx[id], J.localAy[id])
  const [bx, by] = anchorWorld(world, J.b[id], J.localBx[id], J.localBy[id])
  const th = a === 0 ? 0 : world.components.Angle.value[a]
  const cs = Math.cos(th),
    sn = Math.sin(th)
  const ux = cs * J.axisX[id] - sn * J.axisY[id],
    uy = sn * J.axisX[id] + cs * J.axisY[id]
  return ux * (bx - ax) + uy * (by - ay)
}

/**
 * A revolute, weld, prismatic or wheel joint's angle (rad): θ_b − θ_a minus the angle it was
 * made at, not wrapped (a wheel that turned twice is at 4π).
 * @param {PhysicsWorld} world @param {number} e joint entity
 * @returns {number}
 */
export function jointAngle(world, e) {
  const where = 'jointAngle'
  const id = jointId(world, where, e)
  const J = world.components.Joint
  const t = J.type[id]
  if (t !== JOINT_REVOLUTE && t !== JOINT_WELD && t !== JOINT_PRISMATIC && t !== JOINT_WHEEL)
    throw new Error(
      `${where}: e must be a revolute, weld, prismatic or wheel joint, got ${show(e)} (type ${t})`,
    )
  const ang = world.components.Angle.value
  const a = J.a[id],
    b = J.b[id]
  return (b === 0 ? 0 : ang[b]) - (a === 0 ? 0 : ang[a]) - J.referenceAngle[id]
}

/**
 * Weld joint: a and b keep their relative position and angle (a perfectly inelastic bond), held
 * at the world point (x, y) (default: b's origin, bodyPose; a or b may be 0, the world). They do
 * not collide unless `collideConnected` is true (default false).
 * @param {PhysicsWorld} world
 * Local anchors and `referenceAngle` (the relative angle to keep) as spawnRevoluteJoint.
 * @param {{ a: number, b: number, x?: number, y?: number, localAnchorA?: {x: number, y: number}, localAnchorB?: {x: number, y: number}, referenceAngle?: number, collideConnected?: boolean } & BreakOptions} o
 * @returns {number}
 */
export function spawnWeldJoint(world, o) {
  const where = 'spawnWeldJoint'
  checkWorld(where, world)
  checkOptions(where, o, [
    'a',
    'b',
    'x',
    'y',
    'localAnchorA',
    'localAnchorB',
    'referenceAngle',
    'collideConnected',
    ...BREAK_OPTIONS,
  ])
  const a = bodyOrWorld(world, where, 'a', o.a)
  const b = bodyOrWorld(world, where, 'b', o.b)
  const P = pinAnchors(world, where, o, a, b, () => {
    const [bx, by] = origin(world, b)
    return [coord(where, 'x', o.x ?? bx), coord(where, 'y', o.y ?? by)]
  })
  return writePinJoint(world, where, JOINT_WELD, a, b, P, o)
}

/**
 * Pointer (mouse) joint: pulls the grabbed point of body b (default: the target point, i.e.
 * where the pointer pressed) towards the target (x, y) with a soft spring (default 5 Hz, ζ 0.7)
 * and a force limit (default 1000·m·g, as in Box2D's samples; g is |gravity|, 9.81 m/s² in a
 * world without gravity). It never stops b colliding with anything.
 * @param {PhysicsWorld} world
 * @param {{ b: number, x: number, y: number, anchor?: {x: number, y: number}, hertz?: number, dampingRatio?: number, maxForce?: number } & BreakOptions} o
 * @returns {number}
 */
export function spawnPointerJoint(world, o) {
  const where = 'spawnPointerJoint'
  checkWorld(where, world)
  checkOptions(where, o, ['b', 'x', 'y', 'anchor', 'hertz', 'dampingRatio', 'maxForce', ...BREAK_OPTIONS])
  const b = bodyOrWorld(world, where, 'b', o.b)
  if (b === 0) throw new Error(`${where}: b must be a body, got 0`)
  const p = /** @type {[number, number]} */ ([coord(where, 'x', o.x), coord(where, 'y', o.y)])
  const q = o.anchor !== undefined ? point(where, 'anchor', o.anchor) : p
  const g = Math.hypot(world.gravity.x, world.gravity.y) || 9.81
  const m = world.components.Mass.mass[b]
  // a given limit is bounded; the default (1000 m·g) scales with the body, up to the mass limit
  if (o.maxForce !== undefined) nonNegative(where, 'maxForce', o.maxForce, MAX_FORCE)
  return writeJoint(world, where, JOINT_POINTER, 0, b, p, q, {
    hertz: o.hertz ?? 5,
    dampingRatio: o.dampingRatio ?? 0.7,
    maxForce: o.maxForce ?? 1000 * m * g,
    collideConnected: true,
    breakForce: o.breakForce,
    breakTorque: o.breakTorque,
  })
}

/** A motor joint's options that setMotorJoint changes. */
const MOTOR_OPTIONS = /** @type {const} */ ([
  'linearOffset',
  'angularOffset',
  'maxForce',
  'maxTorque',
  'correctionFactor',
])

/**
 * @typedef {{ linearOffset?: {x: number, y: number}, angularOffset?: number, maxForce?: number,
 *   maxTorque?: number, correctionFactor?: number }} MotorOptions
 */

/**
 * The motor options o over motor joint e's current ones (e = 0: spawning, with the defaults
 * given), validated, nothing written yet.
 * @param {string} where @param {MotorOptions} o @param {{ lx: number, ly: number, angle: number,
 *   maxForce: number, maxTorque: number, correctionFactor: number }} was
 */
function motorOptions(where, o, was) {
  const [lx, ly] =
    o.linearOffset === undefined ? [was.lx, was.ly] : point(where, 'linearOffset', o.linearOffset)
  return {
    lx,
    ly,
    angle:
      o.angularOffset === undefined
        ? was.angle
        : num(where, 'angularOffset', o.angularOffset, -MAX_ANGLE, MAX_ANGLE),
    maxForce:
      o.maxForce === undefined ? was.maxForce : nonNegative(where, 'maxForce', o.maxForce, MAX_APPLIED),
    maxTorque:
      o.maxTorque === undefined ? was.maxTorque : nonNegative(where, 'maxTorque', o.maxTorque, MAX_APPLIED),
    correctionFactor:
      o.correctionFactor === undefined
        ? was.correctionFactor
        : nonNegative(where, 'correctionFactor', o.correctionFactor, 1),
  }
}

/**
 * @param {PhysicsWorld} world @param {number} e @param {ReturnType<typeof motorOptions>} v
 */
function writeMotor(world, e, v) {
  const J = world.components.Joint
  J.localAx[e] = v.lx
  J.localAy[e] = v.ly
  J.referenceAngle[e] = v.angle
  J.maxForce[e] = v.maxForce
  J.maxMotorTorque[e] = v.maxTorque
  J.correctionFactor[e] = v.correctionFactor
}

/**
 * Motor joint (Box2D v3's): drives body b's pose relative to body a (or the world, a = 0)
 * towards `linearOffset` (b's origin in a's frame, from a's origin; default where it is now)
 * and `angularOffset` (θ_b − θ_a, rad, default the current one; the error is taken the short
 * way round, in (−π, π]), with at most `maxForce` (N) and `maxTorque` (N·m), both default 0:
 * give them. Each substep it asks for the relative velocity that closes `correctionFactor`
 * (0..1, default 0.3) of the pose error, and gets it as far as the limits allow
 * (src/solver/motor-joint.js). With correctionFactor 0 it only resists relative motion: to the
 * world, top-down friction (a body sliding at v slows at maxForce/m until it stops, and spins
 * down at maxTorque/I). setMotorJoint moves the target while it runs (a body that follows a
 * point: set linearOffset each step). They do not collide unless `collideConnected` is true.
 * @param {PhysicsWorld} world
 * @param {{ a: number, b: number, collideConnected?: boolean } & MotorOptions & BreakOptions} o
 * @returns {number} joint entity
 */
export function spawnMotorJoint(world, o) {
  const where = 'spawnMotorJoint'
  checkWorld(where, world)
  checkOptions(where, o, ['a', 'b', 'collideConnected', ...MOTOR_OPTIONS, ...BREAK_OPTIONS])
  const a = bodyOrWorld(world, where, 'a', o.a)
  const b = bodyOrWorld(world, where, 'b', o.b)
  if (b === 0) throw new Error(`${where}: b must be a body, got 0`)
  const pb = origin(world, b)
  const [lx, ly] = toLocal(world, a, pb[0], pb[1])
  const ang = world.components.Angle.value
  const v = motorOptions(where, o, {
    lx,
    ly,
    angle: ang[b] - (a === 0 ? 0 : ang[a]),
    maxForce: 0,
    maxTorque: 0,
    correctionFactor: 0.3,
  })
  const pa = frameToWorld(world.components, a, v.lx, v.ly, { x: 0, y: 0 })
  const e = writeJoint(
    world,
    where,
    JOINT_MOTOR,
    a,
    b,
    [pa.x, pa.y],
    pb,
    { collideConnected: o.collideConnected, breakForce: o.breakForce, breakTorque: o.breakTorque },
    [v.lx, v.ly],
    [0, 0],
  )
  writeMotor(world, e, v)
  return e
}

/**
 * Change a motor joint's target or limits (the options of spawnMotorJoint; those left out keep
 * their values), e.g. `setMotorJoint(world, j, { linearOffset: target })` each step to make b
 * follow a moving point. Wakes its bodies; the accumulated impulses stay (warm start). Between
 * steps or from a hook inside one; it takes effect from the next step.
 * @param {PhysicsWorld} world @param {number} e motor joint entity @param {MotorOptions} o
 */
export function setMotorJoint(world, e, o) {
  const where = 'setMotorJoint'
  const id = jointEntity(world, where, e, JOINT_MOTOR, 'motor')
  const J = world.components.Joint
  checkOptions(where, o, MOTOR_OPTIONS)
  const v = motorOptions(where, o, {
    lx: J.localAx[id],
    ly: J.localAy[id],
    angle: J.referenceAngle[id],
    maxForce: J.maxForce[id],
    maxTorque: J.maxMotorTorque[id],
    correctionFactor: J.correctionFactor[id],
  })
  writeMotor(world, id, v)
  wakeJoint(world, id)
}

/**
 * Remove a joint entity and let its bodies collide again.
 * @param {PhysicsWorld} world
 * @param {number} e
 */
export function removeJoint(world, e) {
  const id = entityId(world, 'removeJoint', 'e', e)
  if (!hasComponent(world, id, world.components.Joint))
    throw new Error(`removeJoint: e must be a joint entity, got ${show(e)} (not a joint)`)
  if (isLocked(world)) {
    // inside a step: applied when it ends (src/structure.js), unless its body went first
    const gen = world.generation[id]
    defer(world, () => {
      if (world.generation[id] === gen) removeJointEntity(world, id)
    })
    return
  }
  removeJointEntity(world, id)
}

/**
 * The force (N) joint e applied to its body b during the last substep of the last step (on a it
 * is the opposite): the accumulated impulse of that substep over the substep h = dt / substeps
 * (Box2D v3's joint reaction force). For a distance joint it acts along the axis between its
 * anchors; for a revolute, weld or pointer joint it is the pin force. A weld's torque is
 * `torque`, N·m; a revolute joint's is that of its motor, spring and limits together (the
 * motor's alone: jointMotorTorque). For a prismatic or wheel joint it is the force across and
 * along its axis together (its motor, spring and limits; the motor's alone: jointMotorForce), and
 * its torque the prismatic's angle lock or the wheel's motor. A joint asleep keeps the force it
 * had when it fell asleep.
 * motor's alone: jointMotorTorque); a motor joint's are its linear force (at b's origin) and its
 * torque. A joint asleep keeps the force it had when it fell asleep.
 * @param {PhysicsWorld} world
 * @param {number} e joint entity
 * @param {{ x: number, y: number, torque: number }} [out] object to fill and return
 * @returns {{ x: number, y: number, torque: number }}
 */
export function jointForce(world, e, out) {
  const id = entityId(world, 'jointForce', 'e', e, 'joint')
  const c = world.components
  if (!hasComponent(world, id, c.Joint))
    throw new Error(`jointForce: e must be a joint entity, got ${show(e)} (not a joint)`)
  const J = c.Joint
  const invH = world.settings.substeps / world.settings.dt
  const r = checkOut('jointForce', out) ?? { x: 0, y: 0, torque: 0 }
  if (J.type[id] === JOINT_DISTANCE || J.type[id] === JOINT_ROPE) {
    // current axis between the anchors, from a to b
    const a = J.a[id],
      b = J.b[id]
    const [ax, ay] = anchorWorld(world, a, J.localAx[id], J.localAy[id])
    const [bx, by] = anchorWorld(world, b, J.localBx[id], J.localBy[id])
    const len = Math.hypot(bx - ax, by - ay)
    const ux = len > 1e-12 ? (bx - ax) / len : 1,
      uy = len > 1e-12 ? (by - ay) / len : 0
    r.x = J.impulseAxial[id] * ux * invH
    r.y = J.impulseAxial[id] * uy * invH
  } else {
    r.x = J.impulseX[id] * invH
    r.y = J.impulseY[id] * invH
  }
  r.torque = J.impulseAngular[id] * invH
  return r
}

/**
 * A body-frame anchor (from the origin) in world coordinates (for the world, 0, the anchor is a
 * world point).
 * @param {PhysicsWorld} world @param {number} e @param {number} lx @param {number} ly
 * @returns {[number, number]}
 */
function anchorWorld(world, e, lx, ly) {
  const p = frameToWorld(world.components, e, lx, ly, { x: 0, y: 0 })
  return [p.x, p.y]
}
