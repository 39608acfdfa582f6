/**
 * A live world as a scene document (src/document.js): what the editor opens when it edits a scene
 * that is already running, or a bundled scene that is a pure layout (issue 31).
 *
 * documentFromWorld reads the component stores and writes, per body, the spawn options that
 * rebuild it as it is now, and per joint the options that rebuild it with its current anchors,
 * axis, reference angle, limits, motor, spring and break limits. Where the spawn arithmetic can
 * be retraced the rebuilt value is the world's to the bit (a circle's or box's pose and size, a
 * capsule's pose and endpoints, a single-shape body's velocities, every material, filter and
 * render value, every joint option). Where the spawn function derives a stored value from the
 * options (a polygon's centred vertices recentred again, a compound's origin from its centre of
 * mass, a capsule's length from its endpoints) the rebuilt value is within a few ulps.
 *
 * Mass: a dynamic body's density is written when density × area gives its mass to the bit, its
 * mass otherwise (density = mass / area, as a body spawned with `mass`); the choice is checked
 * by spawning the body into a scratch world (checkMass). A compound's parts keep their densities.
 */
import { getAllEntities, hasComponent } from 'bitecs'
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
import { SHAPE_CAPSULE, SHAPE_CHAIN_SEGMENT, SHAPE_CIRCLE, SHAPE_POLYGON } from '../components/shape.js'
import { spawnBox, spawnCapsule, spawnCircle, spawnPolygon } from './body.js'
import { pairKey } from './collision/contact-store.js'
import { DOCUMENT_FORMAT, DOCUMENT_VERSION, validateDocument } from './document.js'
import { originOf } from './frame.js'
import { DEFAULT_SETTINGS, resolveSettings } from './settings.js'
import { checkWorld } from './validate.js'
import { createPhysicsWorld } from './world.js'

/** @typedef {import('./world.js').PhysicsWorld} PhysicsWorld */
/** @typedef {import('./document.js').SceneDocument} SceneDocument */
/** @typedef {import('./document.js').DocumentBody} DocumentBody */
/** @typedef {import('./document.js').DocumentJoint} DocumentJoint */
/** @typedef {{ entity: number, reason: string }} SkippedEntity */

const KIND = /** @type {Record<number, DocumentJoint['kind']>} */ ({
  [JOINT_DISTANCE]: 'distance',
  [JOINT_ROPE]: 'rope',
  [JOINT_REVOLUTE]: 'revolute',
  [JOINT_WELD]: 'weld',
  [JOINT_PRISMATIC]: 'prismatic',
  [JOINT_WHEEL]: 'wheel',
  [JOINT_MOTOR]: 'motor',
})

/**
 * The world as it is now as a scene document: `doc` (valid: checkDocument passes) builds, with
 * buildDocument into a fresh world, its bodies with their shapes, poses, velocities, types, mass,
 * materials, filters, render options, labels, sprites, tints, fixed rotation and keep-awake, its
 * joints of every kind with their current options, and the world settings that differ from the
 * defaults (gravity as it is now). Ids are `body1`, `body2`, … and `joint1`, … in entity order
 * (the world keeps no names). A concave body (spawnConcave) is written as the compound of its
 * convex parts; a chain as its points.
 *
 * A document has no run-time state, so what the step accumulates is not kept: sleeping bodies
 * are captured awake, contacts and the joints' accumulated impulses start cold, forces not yet
 * applied are dropped. What a document cannot express is listed in `skipped` (never dropped
 * silently): particles, pendulum bodies (spawnPendulum), springs (spawnSpring), pointer joints,
 * joints to a skipped body and any other entity; and, for what is captured without it, a
 * character's controller (spawnCharacter: its body is captured) and a spawnRope rope's
 * bookkeeping (its links and joints are captured as plain ones; the rope key, which limits a pin's
 * push on a fixed body and makes a cut remove the tethers spanning it, is not). The scene's
 * systems, hooks and resources are its code, not its data: they are not captured. `entities`
 * maps each document body and joint id to the world's entity it was read from (what the editor
 * selected in the running world is the same item in the document).
 * @param {PhysicsWorld} world
 * @returns {{ doc: SceneDocument, skipped: SkippedEntity[], entities: Map<string, number> }}
 */
export function documentFromWorld(world) {
  const where = 'documentFromWorld'
  checkWorld(where, world)
  const c = world.components
  /** @type {SkippedEntity[]} */
  const skipped = []
  /** @type {Map<number, string>} */
  const ids = new Map()
  /** @type {DocumentBody[]} */
  const bodies = []
  /** the entity of each of bodies */
  /** @type {number[]} */
  const from = []
  /** @type {number[]} */
  const joints = []
  const all = Array.from(getAllEntities(world)).sort((x, y) => x - y)
  for (const e of all) {
    if (hasComponent(world, e, c.Body)) {
      const why = unexpressible(world, e)
      if (why !== null) {
        skipped.push({ entity: e, reason: why })
        continue
      }
      const id = `body${bodies.length + 1}`
      ids.set(e, id)
      bodies.push(captureBody(world, e, id))
      from.push(e)
      if (hasComponent(world, e, c.Character))
        skipped.push({
          entity: e,
          reason: 'character controller (spawnCharacter): its body is captured, the controller is not',
        })
    } else if (hasComponent(world, e, c.Part)) {
      // captured with its body
    } else if (hasComponent(world, e, c.Joint)) joints.push(e)
    else if (hasComponent(world, e, c.Spring))
      skipped.push({ entity: e, reason: 'spring (spawnSpring): a document has no force springs' })
    else skipped.push({ entity: e, reason: 'not a body, shape or joint' })
  }
  /** @type {DocumentJoint[]} */
  const docJoints = []
  /** @type {Map<string, number>} */
  const entities = new Map(bodies.map((b, i) => [b.id, from[i]]))
  for (const e of joints) {
    const j = captureJoint(world, e, ids, `joint${docJoints.length + 1}`)
    if (typeof j === 'string') skipped.push({ entity: e, reason: j })
    else {
      docJoints.push(j)
      entities.set(j.id, e)
      if (c.Joint.rope[e] !== 0)
        skipped.push({
          entity: e,
          reason: `rope bookkeeping (spawnRope): captured as the plain ${j.kind} joint ${j.id}; its rope key (a pin's push limit on a fixed body, a cut that removes the tethers spanning it) is not kept`,
        })
    }
  }
  checkMass(world, bodies, from)
  const doc = validateDocument({
    format: DOCUMENT_FORMAT,
    version: DOCUMENT_VERSION,
    settings: captureSettings(world),
    bodies,
    joints: docJoints,
    properties: {},
  })
  return { doc, skipped, entities }
}

/**
 * Why body e cannot be a document body, or null.
 * @param {PhysicsWorld} world @param {number} e
 * @returns {string | null}
 */
function unexpressible(world, e) {
  const c = world.components
  if (hasComponent(world, e, c.Pendulum))
    return 'pendulum bob (spawnPendulum): its motion is the pendulum system’s, not a body’s'
  if (!hasComponent(world, e, c.Shape) && !hasComponent(world, e, c.Compound))
    return 'particle (spawnParticle): a body without a shape'
  return null
}

/**
 * The settings that differ from the defaults (those lengthUnit scales compared with its scaled
 * defaults), gravity as it is now.
 * @param {PhysicsWorld} world
 * @returns {Record<string, unknown>}
 */
function captureSettings(world) {
  const s = /** @type {Record<string, unknown>} */ (/** @type {unknown} */ (world.settings))
  /** @type {Record<string, unknown>} */
  const out = {}
  if (world.settings.lengthUnit !== 1) out.lengthUnit = world.settings.lengthUnit
  const base = /** @type {Record<string, unknown>} */ (
    /** @type {unknown} */ (resolveSettings(/** @type {any} */ (out)))
  )
  for (const k of Object.keys(DEFAULT_SETTINGS)) {
    if (k === 'gravity' || k === 'lengthUnit') continue
    if (!Object.is(s[k], base[k])) out[k] = s[k]
  }
  const g = world.gravity
  if (g.x !== DEFAULT_SETTINGS.gravity.x || g.y !== DEFAULT_SETTINGS.gravity.y)
    out.gravity = { x: g.x, y: g.y }
  return out
}

/**
 * @param {PhysicsWorld} world @param {number} e @param {string} id
 * @returns {DocumentBody}
 */
function captureBody(world, e, id) {
  const c = world.components
  const type = hasComponent(world, e, c.Dynamic)
    ? 'dynamic'
    : hasComponent(world, e, c.Static)
      ? 'static'
      : 'kinematic'
  const compound = hasComponent(world, e, c.Compound)
  /** @type {Record<string, unknown>} */
  const o = {}
  const chain = compound && c.Shape.type[c.Compound.first[e]] === SHAPE_CHAIN_SEGMENT
  let shape = ''
  if (chain) shape = captureChain(world, e, o)
  else if (compound) shape = captureCompound(world, e, o)
  else shape = captureShape(world, e, o)
  // the pose: a single shape's is its centre of mass (Position); a compound's and a chain's its origin
  const p = compound ? originOf(c, e, { x: 0, y: 0 }) : { x: c.Position.x[e], y: c.Position.y[e] }
  const angle = c.Angle.value[e]
  /** @type {Record<string, unknown>} */
  const pose = { x: p.x, y: p.y }
  if (angle !== 0) pose.angle = angle
  if (!chain && type !== 'dynamic') pose.type = type
  if (type !== 'static') velocities(world, e, compound, pose)
  if (!chain) {
    if (c.Drag.linear[e] !== 0) pose.linearDrag = c.Drag.linear[e]
    if (c.Drag.angular[e] !== 0) pose.angularDrag = c.Drag.angular[e]
    if (c.GravityScale.value[e] !== 1) pose.gravityScale = c.GravityScale.value[e]
    if (hasComponent(world, e, c.Bullet)) pose.bullet = true
    if (hasComponent(world, e, c.Sticky)) pose.sticky = true
    if (!compound && hasComponent(world, e, c.Sensor)) pose.sensor = true
  }
  /** @type {Record<string, unknown>} */
  const body = { id, shape, ...pose, ...o }
  surface(world, e, body)
  filter(world, e, body)
  render(world, e, type, body)
  appearance(world, e, body)
  if (!chain && hasComponent(world, e, c.FixedRotation)) body.fixedRotation = true
  if (!chain && hasComponent(world, e, c.KeepAwake)) body.keepAwake = true
  return /** @type {DocumentBody} */ (body)
}

/**
 * vx, vy (a compound's: its origin's, as spawnCompound takes them: v_origin = v_centre − ω × R·c)
 * and omega.
 * @param {PhysicsWorld} world @param {number} e @param {boolean} compound @param {Record<string, unknown>} out
 */
function velocities(world, e, compound, out) {
  const c = world.components
  const w = c.AngularVelocity.value[e]
  let vx = c.Velocity.x[e],
    vy = c.Velocity.y[e]
  const lx = c.LocalCenter.x[e],
    ly = c.LocalCenter.y[e]
  if (compound && w !== 0 && (lx !== 0 || ly !== 0)) {
    const a = c.Angle.value[e]
    const cs = Math.cos(a),
      sn = Math.sin(a)
    vx += w * (sn * lx + cs * ly)
    vy -= w * (cs * lx - sn * ly)
  }
  if (vx !== 0) out.vx = vx
  if (vy !== 0) out.vy = vy
  if (w !== 0) out.omega = w
}

/**
 * A single-shape body's shape options (circle, box, polygon, capsule) and its density; returns
 * the document shape.
 * @param {PhysicsWorld} world @param {number} e @param {Record<string, unknown>} o
 * @returns {string}
 */
function captureShape(world, e, o) {
  const c = world.components
  const t = c.Shape.type[e]
  const density = c.Material.density[e]
  if (density !== 0) o.density = density
  if (t === SHAPE_CIRCLE) {
    o.radius = c.Circle.radius[e]
    return 'circle'
  }
  if (t === SHAPE_CAPSULE) {
    // the local endpoints, p2 = −p1: their midpoint is 0 exactly, so the body sits at (x, y)
    // and keeps p1 to the bit (spawnCapsule)
    o.x1 = c.Capsule.p1x[e]
    o.y1 = c.Capsule.p1y[e]
    o.x2 = c.Capsule.p2x[e]
    o.y2 = c.Capsule.p2y[e]
    if (c.Capsule.radius[e] !== 0) o.radius = c.Capsule.radius[e]
    return 'capsule'
  }
  if (t !== SHAPE_POLYGON) throw new Error(`documentFromWorld: internal: body ${e} has shape type ${t}`)
  const v = polygonOf(world, e)
  const box = boxOf(v)
  if (box !== null) {
    o.width = box[0]
    o.height = box[1]
    return 'box'
  }
  o.vertices = v
  return 'polygon'
}

/**
 * Shape e's polygon vertices (about its centre, in its body's frame), flat.
 * @param {PhysicsWorld} world @param {number} e
 * @returns {number[]}
 */
function polygonOf(world, e) {
  const start = world.components.Polygon.start[e],
    n = world.components.Polygon.count[e]
  return Array.from(world.shapes.verts.subarray(2 * start, 2 * (start + n)))
}

/**
 * [width, height] when v is the box makeBox builds (src/math/polygon.js), else null: then
 * spawnBox with them writes v again to the bit (width / 2 is the half-width exactly).
 * @param {number[]} v
 * @returns {[number, number] | null}
 */
function boxOf(v) {
  if (v.length !== 8) return null
  const hw = v[2],
    hh = v[5]
  const want = [-hw, -hh, hw, -hh, hw, hh, -hw, hh]
  if (!(hw > 0 && hh > 0)) return null
  for (let i = 0; i < 8; i++) if (!Object.is(v[i], want[i])) return null
  return [2 * hw, 2 * hh]
}

/**
 * A compound body's parts as spawnCompound's `shapes`: each placed at its centre from the
 * origin (Shape.localX/Y), with its own density, surface, filter and colour where they differ
 * from the body's (the defaults spawnCompound gives a part).
 * @param {PhysicsWorld} world @param {number} e @param {Record<string, unknown>} o
 * @returns {string}
 */
function captureCompound(world, e, o) {
  const c = world.components
  /** @type {Record<string, unknown>[]} */
  const shapes = []
  let weightless = true
  for (let s = c.Compound.first[e]; s !== 0; s = c.Shape.next[s]) weightless &&= !(c.Material.density[s] > 0)
  for (let s = c.Compound.first[e]; s !== 0; s = c.Shape.next[s]) {
    /** @type {Record<string, unknown>} */
    const p = {}
    const t = c.Shape.type[s]
    const x = c.Shape.localX[s],
      y = c.Shape.localY[s]
    if (t === SHAPE_CIRCLE) Object.assign(p, { type: 'circle', x, y, radius: c.Circle.radius[s] })
    else if (t === SHAPE_POLYGON) {
      const v = polygonOf(world, s)
      const box = boxOf(v)
      if (box !== null) Object.assign(p, { type: 'box', x, y, width: box[0], height: box[1] })
      else Object.assign(p, { type: 'polygon', x, y, vertices: v })
    } else if (t === SHAPE_CAPSULE) {
      const K = c.Capsule
      Object.assign(p, { type: 'capsule', x, y, x1: K.p1x[s], y1: K.p1y[s], x2: K.p2x[s], y2: K.p2y[s] })
      if (K.radius[s] !== 0) p.radius = K.radius[s]
    } else throw new Error(`documentFromWorld: internal: part ${s} of body ${e} has shape type ${t}`)
    // a compound made dynamic (setBodyType) whose parts all weigh nothing counts them at 1 kg/m²
    p.density = weightless && hasComponent(world, e, c.Dynamic) ? 1 : c.Material.density[s]
    const M = c.Material
    if (M.friction[s] !== M.friction[e]) p.friction = M.friction[s]
    if (M.restitution[s] !== M.restitution[e]) p.restitution = M.restitution[s]
    if (M.restitutionThreshold[s] !== M.restitutionThreshold[e])
      p.restitutionThreshold = M.restitutionThreshold[s]
    if (M.tangentSpeed[s] !== M.tangentSpeed[e]) p.tangentSpeed = M.tangentSpeed[s]
    if (hasComponent(world, s, c.Sensor)) p.sensor = true
    const F = c.CollisionFilter
    if (F.layer[s] !== F.layer[e]) p.layer = F.layer[s]
    if (F.mask[s] !== F.mask[e]) p.mask = F.mask[s]
    if (F.group[s] !== F.group[e]) p.group = F.group[s]
    if (c.Renderable.color[s] !== c.Renderable.color[e]) p.color = c.Renderable.color[s]
    shapes.push(p)
  }
  o.shapes = shapes
  return 'compound'
}

/**
 * A chain's points (body frame, from its origin) and loop flag. Each segment's start is its
 * centre (Shape.localX/Y) plus its p1; a loop's first segment's ghost before it is the last
 * segment's start (an open chain's is turned 90° into the solid side: src/chain.js).
 * @param {PhysicsWorld} world @param {number} e @param {Record<string, unknown>} o
 * @returns {string}
 */
function captureChain(world, e, o) {
  const c = world.components
  const K = c.Capsule,
    S = c.Shape
  /** @type {{ x: number, y: number }[]} */
  const points = []
  let last = 0
  for (let s = c.Compound.first[e]; s !== 0; s = S.next[s]) {
    points.push({ x: S.localX[s] + K.p1x[s], y: S.localY[s] + K.p1y[s] })
    last = s
  }
  const first = c.Compound.first[e]
  const end = { x: S.localX[last] + K.p2x[last], y: S.localY[last] + K.p2y[last] }
  const start = points[0]
  const back = points[points.length - 1]
  // the first segment's ghost before it, from its frame back to the body's
  const g1x = S.localX[first] + c.ChainSegment.g1x[first],
    g1y = S.localY[first] + c.ChainSegment.g1y[first]
  const tol = 1e-9 * (1 + Math.abs(start.x) + Math.abs(start.y))
  const loop =
    points.length >= 3 &&
    Math.abs(end.x - start.x) <= tol &&
    Math.abs(end.y - start.y) <= tol &&
    Math.abs(g1x - back.x) <= tol &&
    Math.abs(g1y - back.y) <= tol
  if (!loop) points.push(end)
  o.points = points
  if (loop) o.loop = true
  return 'chain'
}

/**
 * friction, restitution, restitutionThreshold, tangentSpeed where they differ from the spawn
 * defaults (0.6, 0, the world's, 0).
 * @param {PhysicsWorld} world @param {number} e @param {Record<string, unknown>} out
 */
function surface(world, e, out) {
  const M = world.components.Material
  if (M.friction[e] !== 0.6) out.friction = M.friction[e]
  if (M.restitution[e] !== 0) out.restitution = M.restitution[e]
  if (M.restitutionThreshold[e] !== world.settings.restitutionThreshold)
    out.restitutionThreshold = M.restitutionThreshold[e]
  if (M.tangentSpeed[e] !== 0 && out.shape !== 'chain') out.tangentSpeed = M.tangentSpeed[e]
}

/** @param {PhysicsWorld} world @param {number} e @param {Record<string, unknown>} out */
function filter(world, e, out) {
  const F = world.components.CollisionFilter
  if (F.layer[e] !== 1) out.layer = F.layer[e]
  if (F.mask[e] !== 0xffffffff) out.mask = F.mask[e]
  if (F.group[e] !== 0) out.group = F.group[e]
}

/**
 * @param {PhysicsWorld} world @param {number} e @param {string} type
 * @param {Record<string, unknown>} out
 */
function render(world, e, type, out) {
  const R = world.components.Renderable
  // a chain is static, whatever its type option would say
  const fallback = type === 'dynamic' && out.shape !== 'chain' ? 0x4fc3f7 : 0x8a8f98
  if (R.color[e] !== fallback) out.color = R.color[e]
  if (R.layer[e] !== 0) out.renderLayer = R.layer[e]
  if (R.alpha[e] !== 1) out.alpha = R.alpha[e]
  if (R.visible[e] === 0) out.visible = false
}

/** label, sprite and tint (src/appearance.js) @param {PhysicsWorld} world @param {number} e @param {Record<string, unknown>} out */
function appearance(world, e, out) {
  const R = world.components.Renderable
  const A = /** @type {import('./appearance.js').AppearanceTable | undefined} */ (world.resources.appearance)
  if (R.label[e] !== 0 && A) out.label = A.labels[R.label[e] - 1]
  if (R.sprite[e] !== 0 && A) out.sprite = A.sprites[R.sprite[e] - 1]
  if (R.tint[e] !== 0xffffff) out.tint = R.tint[e]
}

/**
 * Joint e as a document joint, or the reason it cannot be one.
 * @param {PhysicsWorld} world @param {number} e @param {Map<number, string>} ids @param {string} id
 * @returns {DocumentJoint | string}
 */
function captureJoint(world, e, ids, id) {
  const c = world.components
  const J = c.Joint
  const t = J.type[e]
  if (t === JOINT_POINTER) return 'pointer joint (spawnPointerJoint, the drag): input, not part of a level'
  const kind = KIND[t]
  if (kind === undefined) return `joint of unknown type ${t}`
  const a = J.a[e],
    b = J.b[e]
  for (const body of [a, b])
    if (body !== 0 && !ids.has(body)) return `${kind} joint to body ${body}, which is skipped`
  /** @type {Record<string, unknown>} */
  const o = { id, kind, a: a === 0 ? null : ids.get(a), b: b === 0 ? null : ids.get(b) }
  const la = { x: J.localAx[e], y: J.localAy[e] },
    lb = { x: J.localBx[e], y: J.localBy[e] }
  if (t === JOINT_MOTOR) {
    o.linearOffset = la
    o.angularOffset = J.referenceAngle[e]
    o.maxForce = J.maxForce[e]
    o.maxTorque = J.maxMotorTorque[e]
    o.correctionFactor = J.correctionFactor[e]
  } else {
    o.localAnchorA = la
    o.localAnchorB = lb
  }
  if (t === JOINT_DISTANCE || t === JOINT_ROPE) o.length = J.length[e]
  if (t === JOINT_DISTANCE) {
    o.hertz = J.hertz[e]
    o.dampingRatio = J.dampingRatio[e]
  }
  if (t === JOINT_REVOLUTE || t === JOINT_WELD || t === JOINT_PRISMATIC || t === JOINT_WHEEL)
    o.referenceAngle = J.referenceAngle[e]
  if (t === JOINT_REVOLUTE) {
    const bits = J.revolute[e]
    Object.assign(o, {
      enableMotor: (bits & REVOLUTE_MOTOR) !== 0,
      motorSpeed: J.motorSpeed[e],
      maxMotorTorque: J.maxMotorTorque[e],
      enableLimit: (bits & REVOLUTE_LIMIT) !== 0,
      lowerAngle: J.lowerAngle[e],
      upperAngle: J.upperAngle[e],
      enableSpring: (bits & REVOLUTE_SPRING) !== 0,
      hertz: J.springHertz[e],
      dampingRatio: J.springDampingRatio[e],
    })
  }
  if (t === JOINT_PRISMATIC || t === JOINT_WHEEL) {
    const bits = J.slider[e]
    o.localAxisA = { x: J.axisX[e], y: J.axisY[e] }
    Object.assign(o, {
      enableMotor: (bits & SLIDER_MOTOR) !== 0,
      motorSpeed: J.motorSpeed[e],
      [t === JOINT_WHEEL ? 'maxMotorTorque' : 'maxMotorForce']:
        t === JOINT_WHEEL ? J.maxMotorTorque[e] : J.maxMotorForce[e],
      enableLimit: (bits & SLIDER_LIMIT) !== 0,
      lowerTranslation: J.lowerTranslation[e],
      upperTranslation: J.upperTranslation[e],
      enableSpring: (bits & SLIDER_SPRING) !== 0,
      hertz: J.springHertz[e],
      dampingRatio: J.springDampingRatio[e],
    })
  }
  if (a !== 0 && b !== 0) {
    // the pair's no-collide mark is the world's (one per pair, whichever joint made it)
    o.collideConnected = !world.noCollide.has(pairKey(a, b, world.settings.capacity))
  }
  if (J.breakForce[e] !== BREAK_NEVER) o.breakForce = J.breakForce[e]
  if (J.breakTorque[e] !== BREAK_NEVER) o.breakTorque = J.breakTorque[e]
  return /** @type {DocumentJoint} */ (o)
}

/** a document body's own fields, not spawn options (src/document.js BODY_META) */
const META = ['id', 'shape', 'name', 'label', 'sprite', 'tint', 'fixedRotation', 'keepAwake', 'properties']

/** spawn function of a single-shape document body */
const SINGLE = /** @type {Record<string, (w: PhysicsWorld, o: any) => number>} */ ({
  circle: spawnCircle,
  box: spawnBox,
  capsule: spawnCapsule,
  polygon: spawnPolygon,
})

/**
 * For each dynamic single-shape body: spawned with its density into a scratch world, does it
 * weigh what the world's body weighs, to the bit? If not, give it its mass instead (the density
 * then is mass / area, as for the world's body if it was spawned with a mass), and keep
 * whichever of the two gives both the mass and the inertia, or the mass at least.
 * @param {PhysicsWorld} world @param {DocumentBody[]} bodies @param {number[]} from their entities
 */
function checkMass(world, bodies, from) {
  const c = world.components
  /** @type {PhysicsWorld | null} */
  let scratch = null
  bodies.forEach((b, i) => {
    const spawn = SINGLE[b.shape]
    if (spawn === undefined || (b.type ?? 'dynamic') !== 'dynamic') return
    const e = from[i]
    scratch ??= createPhysicsWorld({ ...world.settings, capacity: 2 * bodies.length + 64 })
    const S = scratch.components.Mass
    /** @type {Record<string, unknown>} */
    const opts = {}
    for (const [k, v] of Object.entries(b)) if (!META.includes(k)) opts[k] = v
    const s = spawn(scratch, opts)
    if (S.mass[s] === c.Mass.mass[e] && S.inertia[s] === c.Mass.inertia[e]) return
    const { density: _d, ...withMass } = opts
    const m = spawn(scratch, { ...withMass, mass: c.Mass.mass[e] })
    const better = S.inertia[m] === c.Mass.inertia[e] || S.mass[s] !== c.Mass.mass[e]
    if (better) {
      /** @type {DocumentBody} */
      const swapped = { ...b, mass: c.Mass.mass[e] }
      delete swapped.density
      bodies[i] = swapped
    }
  })
}
