/**
 * Compound bodies: one rigid body, several shapes (docs/architecture.md, "Bodies and shapes").
 *
 * The body entity carries the motion (Position = the combined centre of mass, Angle, Velocity,
 * Mass, …), its origin (the x, y it was spawned at; the centre of mass sits at LocalCenter from
 * it, components/body.js and src/frame.js) and the Compound component; each part is an entity of
 * its own (Part, Shape and one of Circle / Polygon / Capsule, Material, CollisionFilter, Sensor)
 * whose geometry is stored about the part's own centre, placed at Shape.localX/Y from the body's
 * origin in the body frame. A part's angle given at spawn is baked into its geometry (polygon
 * vertices and capsule endpoints are turned once), so a part turns with its body and detection
 * needs one rotation per body, not per part.
 *
 * A change of parts (addShape, removeShape) moves the centre of mass, never the origin: the
 * parts' placements from the origin stay, and their offsets from the centre (Shape.offsetX/Y,
 * what syncParts and the kernels read) are rewritten from them, offset = local − LocalCenter
 * (placeParts), so no rounding accumulates over many changes. Joint anchors are stored from the
 * origin too (src/joints.js), so nothing attached to the body moves either.
 *
 * Mass properties (docs/physics.md, "Compound bodies"): m = Σ ρᵢAᵢ, centre c = Σ mᵢcᵢ / m,
 * I = Σ (ρᵢJᵢ + mᵢ|cᵢ − c|²) (parallel-axis theorem; Jᵢ is part i's second moment of area
 * about its own centroid cᵢ).
 */
import { $internal, addComponent, commitRemovals, hasComponent, removeEntity } from 'bitecs'
import { SHAPE_CAPSULE, SHAPE_CIRCLE, SHAPE_POLYGON } from '../components/shape.js'
import {
  addPolygonToPool,
  BODY_KEYS,
  entityId,
  finite,
  MAX_INERTIA,
  MAX_MASS,
  newEntity,
  nonNegative,
  positive,
  resolveBody,
  wakeBody,
  writeBody,
} from './body.js'
import { applyMass, checkMass, massOver, reachOf, syncBodyParts } from './compound-mass.js'
import { removeManifoldsOfShape } from './collision/contact-store.js'
import { dropSensorPairsOfShape, pushEvent, remapBeginManifolds } from './collision/events.js'
import { MATERIALS, resolveMaterial } from './materials.js'
import { decomposePolygon } from './math/decompose.js'
import { makeBox, polygonArea, polygonInertia, recenterPolygon, validatePolygon } from './math/polygon.js'
import { defer, isLocked } from './structure.js'
import {
  MAX_COORD,
  MAX_LENGTH,
  bool,
  checkOptions,
  checkWorld,
  color as checkColor,
  coord,
  integer,
  num,
  show,
  size,
  speed,
  vertexList,
} from './validate.js'
import { wakeTouching } from './wake.js'

/** @typedef {import('./world.js').PhysicsWorld} PhysicsWorld */

/**
 * One part of a compound body, in the body's frame as the caller places it (x, y from the body
 * origin, the x, y given to spawnCompound; the body's Position becomes the combined centre of
 * mass, at LocalCenter from the origin).
 * @typedef {object} PartOptions
 * @property {'circle' | 'box' | 'polygon' | 'capsule'} type
 * @property {number} [x] - m, part centre (circle centre, box centre, origin of the polygon's or capsule's coordinates)
 * @property {number} [y] - m
 * @property {number} [angle] - rad, turns the part about (x, y) (baked into its geometry)
 * @property {number} [radius] - m (circle; capsule, default 0 = a segment, static bodies only)
 * @property {number} [width] - m (box)
 * @property {number} [height] - m (box)
 * @property {ArrayLike<number>} [vertices] - convex, flat [x0, y0, …], either winding (polygon)
 * @property {number} [x1] - m, capsule endpoints in the part frame
 * @property {number} [y1]
 * @property {number} [x2]
 * @property {number} [y2]
 * @property {number} [density] - kg/m². Default in spawnCompound: the body's `density` option,
 *   else the material's (the part's, else the body's), else 1. Default in addShape: the density
 *   the body's parts share (sensor parts aside), else the body's mean density (its mass over its
 *   parts' area), unless the part's own `material` gives one. Sensor parts: 0.
 * @property {number} [friction] - default: the body's (spawnCompound: its `friction` option, else
 *   the material's, else 0.6; addShape: the body's friction, unless the part's own `material`
 *   gives one)
 * @property {number} [restitution] - 0..1, default as friction (0 where spawnCompound has none)
 * @property {number} [restitutionThreshold] - m/s, default as friction (the world's setting where
 *   neither the body nor the material gives one)
 * @property {string | Partial<import('./materials.js').Material>} [material] - default: the body's (spawnCompound)
 * @property {boolean} [sensor] - report overlaps, no contact response (and no mass unless a
 *   density is given); default: the body's `sensor` option (spawnCompound), else false
 * @property {number} [layer] - collision layer bits (default: the body's, else 1)
 * @property {number} [mask] - collides with these layer bits (default: the body's, else all)
 * @property {number} [group] - collision group of this part (the rule of BodyOptions.group, per
 *   part pair; default: the body's)
 * @property {number} [tangentSpeed] - m/s, surface speed along the part, clockwise on screen
 *   (BodyOptions.tangentSpeed; default: the body's, else 0)
 * @property {number} [color] - 0xRRGGBB (default: the body's)
 */

/**
 * @typedef {Omit<import('./body.js').BodyOptions, 'sensor'> & { sensor?: boolean, shapes: PartOptions[] }} CompoundOptions
 *   body options (x, y, angle: the origin the parts are placed from; type, velocities, drag,
 *   bullet, sticky, group, colour…) plus the parts; density, friction, restitution, material,
 *   restitutionThreshold, layer, mask and sensor given on the body are the parts' defaults; mass
 *   scales every part's density so the parts weigh that much together
 */

const PART_KEYS = [
  'type',
  'x',
  'y',
  'angle',
  'radius',
  'width',
  'height',
  'vertices',
  'x1',
  'y1',
  'x2',
  'y2',
  'density',
  'friction',
  'restitution',
  'restitutionThreshold',
  'material',
  'sensor',
  'layer',
  'mask',
  'group',
  'tangentSpeed',
  'color',
]
/** keys each part type takes besides the common ones */
const TYPE_KEYS = /** @type {Record<string, string[]>} */ ({
  circle: ['radius'],
  box: ['width', 'height'],
  polygon: ['vertices'],
  capsule: ['x1', 'y1', 'x2', 'y2', 'radius'],
})
const GEOMETRY_KEYS = ['radius', 'width', 'height', 'vertices', 'x1', 'y1', 'x2', 'y2']

/** Most parts one compound may have (Compound.count is a Uint16Array). */
const MAX_PARTS = 4096

/**
 * A validated part: geometry in the body frame (from the caller's origin), its centroid, area,
 * second moment about the centroid and material.
 * @typedef {object} ResolvedPart
 * @property {number} type SHAPE_*
 * @property {number} cx centroid in the caller's body frame, m
 * @property {number} cy
 * @property {number} area m²
 * @property {number} J m⁴, about (cx, cy)
 * @property {number} radius circle / capsule radius
 * @property {number[]} local polygon vertices about the centroid (body orientation); capsule endpoints [p1x, p1y, p2x, p2y]
 * @property {number} bound m, farthest outline point from the centroid
 * @property {number} density
 * @property {number} friction
 * @property {number} restitution
 * @property {number | undefined} restitutionThreshold
 * @property {number} layer
 * @property {number} mask
 * @property {number | undefined} group undefined: the body's
 * @property {number} tangentSpeed
 * @property {boolean} sensor
 * @property {number | undefined} color 0xRRGGBB, undefined: the body's
 */

/**
 * @param {string} where @param {string} f field name for messages @param {Record<string, any>} p
 * @param {Record<string, any>} body the body's options (part defaults)
 * @returns {ResolvedPart}
 */
function resolvePart(where, f, p, body) {
  if (p === null || typeof p !== 'object' || Array.isArray(p))
    throw new Error(`${where}: ${f} must be an object { type, … }, got ${show(p)}`)
  const type = p.type
  if (typeof type !== 'string' || !Object.hasOwn(TYPE_KEYS, type))
    throw new Error(`${where}: ${f}.type must be 'circle', 'box', 'polygon' or 'capsule', got ${show(type)}`)
  for (const k of Object.keys(p)) {
    if (!PART_KEYS.includes(k))
      throw new Error(`${where}: ${f}: unknown option '${k}'; valid options are ${PART_KEYS.join(', ')}`)
    if (GEOMETRY_KEYS.includes(k) && !TYPE_KEYS[type].includes(k))
      throw new Error(`${where}: ${f}: a ${type} part takes ${TYPE_KEYS[type].join(', ')}, not '${k}'`)
  }
  const x = num(where, `${f}.x`, p.x ?? 0, -MAX_LENGTH, MAX_LENGTH)
  const y = num(where, `${f}.y`, p.y ?? 0, -MAX_LENGTH, MAX_LENGTH)
  const angle = finite(where, `${f}.angle`, p.angle ?? 0)
  const ca = Math.cos(angle),
    sa = Math.sin(angle)
  /** part frame → body frame (turn by the part's angle about its origin, then place it) */
  const toBody = (/** @type {number} */ u, /** @type {number} */ v) => [
    x + ca * u - sa * v,
    y + sa * u + ca * v,
  ]
  let shape = 0,
    cx = x,
    cy = y,
    area = 0,
    J = 0,
    radius = 0,
    bound = 0
  /** @type {number[]} */
  let local = []
  if (type === 'circle') {
    shape = SHAPE_CIRCLE
    radius = size(where, `${f}.radius`, p.radius)
    area = Math.PI * radius * radius
    J = 0.5 * area * radius * radius
    bound = radius
  } else if (type === 'box' || type === 'polygon') {
    shape = SHAPE_POLYGON
    if (type === 'box') {
      const hw = 0.5 * size(where, `${f}.width`, p.width)
      const hh = 0.5 * size(where, `${f}.height`, p.height)
      const b = makeBox(hw, hh)
      // the box's centre is (x, y) exactly; turned, its vertices turn about it
      local = angle === 0 ? b : []
      if (angle !== 0)
        for (let i = 0; i < b.length; i += 2) local.push(ca * b[i] - sa * b[i + 1], sa * b[i] + ca * b[i + 1])
    } else {
      const v = p.vertices
      vertexList(where, `${f}.vertices`, v, "the part's origin")
      const pts = validatePolygon(v, `${where}: ${f}.vertices`)
      const world = []
      for (let i = 0; i < pts.length; i += 2) world.push(...toBody(pts[i], pts[i + 1]))
      const r = recenterPolygon(world)
      local = r.points
      cx = r.centroid.x
      cy = r.centroid.y
    }
    area = polygonArea(local)
    J = polygonInertia(local)
    for (let i = 0; i < local.length; i += 2) bound = Math.max(bound, Math.hypot(local[i], local[i + 1]))
  } else {
    shape = SHAPE_CAPSULE
    const end = (/** @type {string} */ k, /** @type {unknown} */ v) =>
      num(where, `${f}.${k}`, v, -MAX_LENGTH, MAX_LENGTH)
    const [x1, y1] = toBody(end('x1', p.x1), end('y1', p.y1))
    const [x2, y2] = toBody(end('x2', p.x2), end('y2', p.y2))
    radius = nonNegative(where, `${f}.radius`, p.radius ?? 0, MAX_LENGTH)
    const len = Math.hypot(x2 - x1, y2 - y1)
    if (!(len > 1e-9))
      throw new Error(
        `${where}: ${f}: capsule endpoints must differ, got (${p.x1}, ${p.y1}) and (${p.x2}, ${p.y2})`,
      )
    cx = 0.5 * (x1 + x2)
    cy = 0.5 * (y1 + y2)
    local = [x1 - cx, y1 - cy, x2 - cx, y2 - cy]
    // as spawnCapsule (src/body.js): a box 2r × len plus two half discs, parallel-axis shifted
    const rr = radius * radius
    const circleArea = Math.PI * rr
    const boxArea = 2 * radius * len
    const lc = (4 * radius) / (3 * Math.PI)
    const hl = 0.5 * len
    area = circleArea + boxArea
    J = circleArea * (0.5 * rr + hl * hl + 2 * hl * lc) + (boxArea * (4 * rr + len * len)) / 12
    bound = hl + radius
  }
  const mat = resolveMaterial(`${where}: ${f}`, p.material ?? body.material)
  if (p.sensor !== undefined) bool(where, `${f}.sensor`, p.sensor)
  const sensor = p.sensor ?? body.sensor ?? false
  // a sensor part (a foot probe, a trigger zone) weighs nothing unless it is given a density
  const density = nonNegative(
    where,
    `${f}.density`,
    p.density ?? (sensor ? 0 : (body.density ?? mat.density ?? 1)),
  )
  const restitution = nonNegative(
    where,
    `${f}.restitution`,
    p.restitution ?? body.restitution ?? mat.restitution ?? 0,
  )
  if (restitution > 1) throw new Error(`${where}: ${f}.restitution must be in 0..1, got ${restitution}`)
  const friction = nonNegative(where, `${f}.friction`, p.friction ?? body.friction ?? mat.friction ?? 0.6)
  const thr = p.restitutionThreshold ?? body.restitutionThreshold ?? mat.restitutionThreshold
  const layer = p.layer ?? body.layer ?? 1
  const mask = p.mask ?? body.mask ?? 0xffffffff
  for (const [k, v] of /** @type {const} */ ([
    ['layer', layer],
    ['mask', mask],
  ])) {
    if (typeof v !== 'number' || !Number.isInteger(v) || v < 0 || v > 0xffffffff)
      throw new Error(`${where}: ${f}.${k} must be a 32-bit unsigned integer, got ${show(v)}`)
  }
  const group =
    p.group === undefined ? undefined : integer(where, `${f}.group`, p.group, -0x80000000, 0x7fffffff)
  const tangentSpeed = speed(where, `${f}.tangentSpeed`, p.tangentSpeed ?? body.tangentSpeed ?? 0)
  const color = p.color === undefined ? undefined : checkColor(where, `${f}.color`, p.color)
  return {
    color,
    type: shape,
    cx,
    cy,
    area,
    J,
    radius,
    local,
    bound,
    density,
    friction,
    restitution,
    restitutionThreshold:
      thr === undefined ? undefined : nonNegative(where, `${f}.restitutionThreshold`, thr),
    layer,
    mask,
    group,
    tangentSpeed,
    sensor,
  }
}

/**
 * Ids free for spawning (recycled ones plus never used ones below capacity).
 * @param {PhysicsWorld} world
 */
function freeIds(world) {
  const idx = /** @type {any} */ (world)[$internal].entityIndex
  return idx.dense.length - idx.aliveCount + (world.settings.capacity - 1 - idx.maxId)
}

/**
 * A rigid body made of several shapes (circles, boxes, convex polygons, capsules) at local
 * offsets and angles, with combined mass, centre of mass and inertia from the parts (see the
 * module comment). Returns the body's id; its parts are shapesOf(world, body). (x, y, angle) is
 * the body's origin, kept as given (bodyPose, src/frame.js); the centre of mass sits at
 * centerOfMass(world, e) from it, and Position, the point the solver moves, is (x, y) + that
 * centre turned by `angle`. vx, vy are the velocity of the origin (the centre moves at
 * v + ω × R·c, as Box2D's body definition). Everything is validated before the world is touched.
 * @param {PhysicsWorld} world
 * @param {CompoundOptions} o
 * @returns {number} the body's entity id
 */
export function spawnCompound(world, o) {
  return compoundBody(world, 'spawnCompound', o)
}

/**
 * @param {PhysicsWorld} world @param {string} where @param {CompoundOptions} o
 * @returns {number}
 */
export function compoundBody(world, where, o) {
  checkWorld(where, world)
  checkOptions(where, o, ['shapes', ...BODY_KEYS])
  const list = o.shapes
  if (!Array.isArray(list) || list.length === 0)
    throw new Error(`${where}: shapes must be a non-empty array of parts { type, … }, got ${show(list)}`)
  if (list.length > MAX_PARTS)
    throw new Error(`${where}: shapes may hold at most ${MAX_PARTS} parts, got ${list.length}`)
  if (o.sensor !== undefined) bool(where, 'sensor', o.sensor)
  const parts = list.map((p, i) => resolvePart(where, `shapes[${i}]`, p, o))
  const type = o.type ?? 'dynamic'
  // combined mass and centre; without mass (a static compound of densities 0) the area centroid
  let m = 0,
    mx = 0,
    my = 0,
    A = 0,
    ax = 0,
    ay = 0
  for (const p of parts) {
    const mi = p.density * p.area
    m += mi
    mx += mi * p.cx
    my += mi * p.cy
    A += p.area
    ax += p.area * p.cx
    ay += p.area * p.cy
  }
  if (type === 'dynamic' && !(m > 0))
    throw new Error(
      `${where}: a dynamic compound needs mass > 0, got ${m} kg (every part has density 0 or no area)`,
    )
  const cx = m > 0 ? mx / m : A > 0 ? ax / A : parts[0].cx
  const cy = m > 0 ? my / m : A > 0 ? ay / A : parts[0].cy
  let I = 0
  for (const p of parts) {
    const dx = p.cx - cx,
      dy = p.cy - cy
    I += p.density * (p.J + p.area * (dx * dx + dy * dy))
  }
  // a given mass scales every density (the shape of the mass distribution is kept)
  let scale = 1
  if (o.mass !== undefined) {
    const want = positive(where, 'mass', o.mass)
    if (m > 0) scale = want / m
  }
  m *= scale
  I *= scale
  if (type === 'dynamic') {
    if (!Number.isFinite(m) || m > MAX_MASS)
      throw new Error(`${where}: mass must be at most ${MAX_MASS} kg, got ${m}`)
    if (!Number.isFinite(I) || I > MAX_INERTIA)
      throw new Error(`${where}: rotational inertia must be at most ${MAX_INERTIA} kg·m², got ${I}`)
  }
  const angle = finite(where, 'angle', o.angle ?? 0)
  const ox = coord(where, 'x', o.x ?? 0),
    oy = coord(where, 'y', o.y ?? 0)
  const cs = Math.cos(angle),
    sn = Math.sin(angle)
  const bx = ox + cs * cx - sn * cy
  const by = oy + sn * cx + cs * cy
  // resolveBody's mass from "area" m at density 1 is m, its inertia I
  const { shapes: _s, density: _d, mass: _m, sensor: _sensor, ...rest } = o
  const b = resolveBody(where, { ...rest, x: bx, y: by, angle, density: 1 }, type === 'dynamic' ? m : 0, I)
  if (type !== 'dynamic') b.density = 0
  if (freeIds(world) < 1 + parts.length)
    throw new Error(
      `${where}: capacity exceeded: ${1 + parts.length} entity ids needed (a body and its ${parts.length} parts), ` +
        `${freeIds(world)} free below ${world.settings.capacity}; create the world with a larger capacity (createPhysicsWorld({ capacity }))`,
    )
  const e = writeBody(world, where, b, { bullet: o.bullet, sticky: o.sticky })
  const c = world.components
  addComponent(world, e, c.Compound)
  c.Material.density[e] = A > 0 ? m / A : 0
  c.LocalCenter.x[e] = cx
  c.LocalCenter.y[e] = cy
  // vx, vy were the origin's: the centre, at R·c from it, moves at v + ω × R·c
  const w = c.AngularVelocity.value[e]
  if (w !== 0) {
    c.Velocity.x[e] -= w * (sn * cx + cs * cy)
    c.Velocity.y[e] += w * (cs * cx - sn * cy)
  }
  let prev = 0
  for (const p of parts) {
    const s = writePart(world, where, e, p, p.cx, p.cy, scale, b.group)
    if (prev === 0) c.Compound.first[e] = s
    else c.Shape.next[prev] = s
    prev = s
  }
  c.Compound.count[e] = parts.length
  c.Compound.boundRadius[e] = reachOf(world, e)
  syncBodyParts(world, e)
  if (type !== 'dynamic') wakeTouching(world, e) // sleeping bodies it was spawned into (src/wake.js)
  return e
}

/**
 * Create part entity for resolved part p of body e at (lx, ly) from its origin (body frame); its
 * offset from the centre of mass is lx, ly − LocalCenter (the body's LocalCenter must be set).
 * @param {PhysicsWorld} world @param {string} where @param {number} e @param {ResolvedPart} p
 * @param {number} lx @param {number} ly @param {number} scale density factor @param {number} group
 * @returns {number} the part's entity id
 */
function writePart(world, where, e, p, lx, ly, scale, group) {
  const c = world.components
  const s = newEntity(world, where)
  addComponent(world, s, c.Part)
  addComponent(world, s, c.Shape)
  addComponent(world, s, c.Material)
  addComponent(world, s, c.CollisionFilter)
  const S = c.Shape
  S.type[s] = p.type
  S.boundRadius[s] = p.bound
  S.body[s] = e
  S.localX[s] = lx
  S.localY[s] = ly
  S.offsetX[s] = lx - c.LocalCenter.x[e]
  S.offsetY[s] = ly - c.LocalCenter.y[e]
  S.next[s] = 0
  c.LocalCenter.x[s] = c.LocalCenter.y[s] = 0
  if (p.type === SHAPE_CIRCLE) {
    addComponent(world, s, c.Circle)
    c.Circle.radius[s] = p.radius
  } else if (p.type === SHAPE_POLYGON) {
    addComponent(world, s, c.Polygon)
    c.Polygon.start[s] = addPolygonToPool(world, p.local)
    c.Polygon.count[s] = p.local.length / 2
  } else {
    addComponent(world, s, c.Capsule)
    const K = c.Capsule
    K.p1x[s] = p.local[0]
    K.p1y[s] = p.local[1]
    K.p2x[s] = p.local[2]
    K.p2y[s] = p.local[3]
    K.radius[s] = p.radius
  }
  c.Material.density[s] = p.density * scale
  c.Material.friction[s] = p.friction
  c.Material.restitution[s] = p.restitution
  c.Material.restitutionThreshold[s] = p.restitutionThreshold ?? world.settings.restitutionThreshold
  c.Material.tangentSpeed[s] = p.tangentSpeed
  c.CollisionFilter.layer[s] = p.layer
  c.CollisionFilter.mask[s] = p.mask
  c.CollisionFilter.group[s] = p.group ?? group
  if (p.sensor) addComponent(world, s, c.Sensor)
  // the part's colour, drawn inside its body's display object (a part has no Renderable of its own)
  c.Renderable.color[s] = p.color ?? c.Renderable.color[e]
  return s
}

/**
 * Attach a new part to compound body e (a body made by spawnCompound or spawnConcave). The part
 * is given as spawnCompound's parts are, with x, y (and angle) in the body frame from the body's
 * origin; what it leaves out it takes from the body: the density its parts share, its friction,
 * restitution and restitution threshold (unless the part has a material of its own), its layer,
 * mask and colour (PartOptions). Mass, centre of mass and inertia are recomputed from the parts: the centre moves, the
 * origin, the other parts and everything attached to the body (joint anchors, the pointer's grip)
 * stay where they are in the world; the body wakes. Returns the part's entity id.
 * @param {PhysicsWorld} world @param {number} e id or handle of a compound body
 * @param {PartOptions} part
 * @returns {number}
 */
export function addShape(world, e, part) {
  const where = 'addShape'
  const id = compoundOf(world, where, e)
  // it returns the new part's id, so it cannot wait for the step's defined point; and a centre
  // of mass moved under the solver's arms would misplace this step's contacts (src/structure.js)
  if (isLocked(world))
    throw new Error(
      `${where}: body ${id}: called while the world is locked (a step between detection and the sleep update: a hook or a Detect, Substep or PostSolve system; or a bodyRemoved hook); add shapes between steps or from an Input, Forces or Events system`,
    )
  const c = world.components
  const given = /** @type {Record<string, any>} */ (part)
  // the body's values are the part's defaults, as spawnCompound's body options are its parts'
  // (PartOptions): its collision filter, and its surface and the density its parts share
  // (partsDensity) for each field the part's own material, if it has one, does not give
  const m = given !== null && typeof given === 'object' ? given.material : undefined
  /** @type {Record<string, unknown> | undefined} */
  const own =
    typeof m === 'string' ? (Object.hasOwn(MATERIALS, m) ? MATERIALS[m] : undefined) : (m ?? undefined)
  /** @type {Record<string, any>} */
  const defaults = {
    layer: c.CollisionFilter.layer[id],
    mask: c.CollisionFilter.mask[id],
    tangentSpeed: c.Material.tangentSpeed[id],
  }
  if (own?.friction === undefined) defaults.friction = c.Material.friction[id]
  if (own?.restitution === undefined) defaults.restitution = c.Material.restitution[id]
  if (own?.restitutionThreshold === undefined)
    defaults.restitutionThreshold = c.Material.restitutionThreshold[id]
  if (own?.density === undefined) defaults.density = partsDensity(world, id)
  const p = resolvePart(where, 'part', given, defaults)
  const parts = shapesOf(world, id)
  if (parts.length >= MAX_PARTS)
    throw new Error(`${where}: body ${id} has ${parts.length} parts, the most a compound may have`)
  const mp = massOver(world, id, parts, p, p.cx, p.cy)
  checkMass(world, where, id, mp)
  const s = writePart(world, where, id, p, p.cx, p.cy, 1, c.CollisionFilter.group[id])
  c.Shape.next[parts[parts.length - 1]] = s
  c.Compound.count[id] = parts.length + 1
  c.Compound.version[id]++
  applyMass(world, id, mp)
  wakeTouching(world, id, s) // and what the new part overlaps (src/wake.js)
  return s
}

/**
 * The density a part added to compound e takes when it gives none (addShape): the density of
 * e's parts when they all share one (sensor parts aside: they weigh nothing by default), else
 * e's mean density, its mass over its parts' area (Material.density of the body).
 * @param {PhysicsWorld} world @param {number} e
 */
function partsDensity(world, e) {
  const c = world.components
  let rho = -1
  for (let p = c.Compound.first[e]; p !== 0; p = c.Shape.next[p]) {
    if (hasComponent(world, p, c.Sensor)) continue
    const d = c.Material.density[p]
    if (rho < 0) rho = d
    else if (d !== rho) return c.Material.density[e]
  }
  return rho < 0 ? c.Material.density[e] : rho
}

/**
 * Detach part `shape` from its compound body and remove it: its contacts and sensor overlaps end
 * (raised with the next step's events, as for removeBody), its vertex slots are freed, and the
 * body's mass properties are recomputed from the remaining parts (the body wakes; its origin, its
 * other parts and what is attached to it stay where they are). A body's last part cannot be
 * removed (remove the body).
 * @param {PhysicsWorld} world @param {number} shape id or handle of a part
 */
export function removeShape(world, shape) {
  const where = 'removeShape'
  const s = entityId(world, where, 'shape', shape, 'shape')
  const c = world.components
  if (!hasComponent(world, s, c.Part))
    throw new Error(
      `${where}: shape must be a part of a compound body (shapesOf), got ${s}${hasComponent(world, s, c.Body) ? ' (a body: use removeBody)' : ''}`,
    )
  const b = c.Shape.body[s]
  const rest = shapesOf(world, b).filter((p) => p !== s)
  if (rest.length === 0)
    throw new Error(`${where}: shape ${s} is the last part of body ${b}; remove the body (removeBody)`)
  // the new centre is the remaining parts' mass centre (their placements from the origin)
  const mp = massOver(world, b, rest, null, 0, 0)
  checkMass(world, where, b, mp)
  if (isLocked(world)) {
    // inside a step: applied when it ends (src/structure.js), if the part is still there then
    const gen = world.generation[s]
    defer(world, () => {
      if (world.generation[s] === gen && shapesOf(world, b).length > 1) removeShape(world, s)
    })
    return
  }
  wakeTouching(world, b, s) // while its manifolds still name what rests on the part (src/wake.js)
  const pending = world.pendingEvents
  remapBeginManifolds(world.events, world.contacts, s, true)
  removeManifoldsOfShape(world.contacts, s, (a, bb, sa, sb, cid) => {
    pushEvent(pending, 'end', a, bb, -1, sa, sb, cid)
  })
  removeManifoldsOfShape(world.contactsPrev, s, null)
  if (world.broadphase) dropSensorPairsOfShape(world.broadphase.sensors, pending, s, c.Shape.body)
  if (hasComponent(world, s, c.Polygon)) {
    const n = c.Polygon.count[s]
    ;(world.shapes.free[n] ??= []).push(c.Polygon.start[s])
  }
  // unlink
  if (c.Compound.first[b] === s) c.Compound.first[b] = c.Shape.next[s]
  else {
    let p = c.Compound.first[b]
    while (c.Shape.next[p] !== s) p = c.Shape.next[p]
    c.Shape.next[p] = c.Shape.next[s]
  }
  c.Compound.count[b] = rest.length
  c.Compound.version[b]++
  world.generation[s]++
  removeEntity(world, s)
  commitRemovals(world)
  applyMass(world, b, mp)
  wakeBody(world, b)
}

/**
 * @param {PhysicsWorld} world @param {string} where @param {unknown} e
 * @returns {number}
 */
function compoundOf(world, where, e) {
  const id = entityId(world, where, 'e', e, 'body')
  if (!hasComponent(world, id, world.components.Compound))
    throw new Error(
      `${where}: e must be a compound body (spawnCompound, spawnConcave), got ${id}${hasComponent(world, id, world.components.Body) ? ' (a body with its own single shape)' : ''}`,
    )
  return id
}

/**
 * The shapes of body e, in the order they were given: its parts for a compound body, [e] for a
 * body with its own shape, [] for a body without one (a particle).
 * @param {PhysicsWorld} world @param {number} e id or handle
 * @param {number[]} [out] array to fill
 * @returns {number[]}
 */
export function shapesOf(world, e, out) {
  const where = 'shapesOf'
  const id = entityId(world, where, 'e', e, 'body')
  const c = world.components
  if (!hasComponent(world, id, c.Body))
    throw new Error(
      `${where}: e must be the entity id of a live body, got ${show(e)} (${hasComponent(world, id, c.Part) ? `a shape of body ${c.Shape.body[id]}` : 'not a body'})`,
    )
  if (out !== undefined && !Array.isArray(out))
    throw new Error(`${where}: out must be an array to fill, got ${show(out)}`)
  const res = out ?? []
  res.length = 0
  if (hasComponent(world, id, c.Compound)) {
    for (let p = c.Compound.first[id]; p !== 0; p = c.Shape.next[p]) res.push(p)
  } else if (hasComponent(world, id, c.Shape)) res.push(id)
  return res
}

/**
 * A concave (or convex) simple polygon as one rigid body: `vertices` (flat [x0, y0, …], either
 * winding, no self-intersection) is split into convex parts (decomposePolygon,
 * src/math/decompose.js) that become the parts of a compound body. Takes the body options of
 * spawnCompound (x, y place the outline's origin), with the part options (density, friction, …)
 * on the body.
 * @param {PhysicsWorld} world
 * @param {Omit<CompoundOptions, 'shapes'> & { vertices: ArrayLike<number> }} o
 * @returns {number} the body's entity id
 */
export function spawnConcave(world, o) {
  const where = 'spawnConcave'
  checkWorld(where, world)
  checkOptions(where, o, ['vertices', ...BODY_KEYS])
  const { vertices, ...rest } = o
  if (vertices != null && typeof vertices === 'object' && typeof vertices.length === 'number')
    for (let i = 0; i < vertices.length; i++)
      if (typeof vertices[i] === 'number' && Math.abs(vertices[i]) > MAX_COORD)
        throw new Error(`${where}: vertices[${i}] must be within ${MAX_COORD} m, got ${vertices[i]}`)
  const pieces = decomposePolygon(vertices, where)
  return compoundBody(
    world,
    where,
    /** @type {CompoundOptions} */ ({
      ...rest,
      shapes: pieces.map((v) => ({ type: /** @type {const} */ ('polygon'), vertices: v })),
    }),
  )
}
