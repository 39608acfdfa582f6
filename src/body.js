/**
 * The one place that creates bodies. bitECS recycles entity ids, so every spawn function writes
 * every field it owns; nothing is left over from a removed entity.
 *
 * Every option is validated before the world is touched: a bad value throws an Error naming
 * the function, the field and the value, and the world is unchanged.
 */
import { $internal, addComponent, addEntity, entityExists, hasComponent, removeComponent } from 'bitecs'
import { SHAPE_CAPSULE, SHAPE_CIRCLE, SHAPE_POLYGON } from '../components/shape.js'
import { resolveMaterial } from './materials.js'
import { wakeTouching } from './wake.js'
import { resetSolverBody } from './world.js'
import {
  makeBox,
  polygonArea,
  polygonInertia,
  polygonNormals,
  recenterPolygon,
  validatePolygon,
} from './math/polygon.js'
import {
  MAX_COORD,
  MAX_LENGTH,
  MAX_STIFFNESS,
  applied,
  bool,
  checkOptions,
  checkWorld,
  color,
  coord,
  finite,
  integer,
  nonNegative,
  positive,
  show,
  size,
  speed,
  speedAfter,
  vertexList,
} from './validate.js'

/** @typedef {import('./world.js').PhysicsWorld} PhysicsWorld */

/**
 * Options every body accepts.
 * @typedef {object} BodyOptions
 * @property {number} [x] - m, the body's origin (default 0): a circle's or box's centre, the
 *   origin of a polygon's vertices (its centre of mass is placed at (x, y) + their centroid, turned
 *   by `angle`), the origin a compound's parts are placed from (bodyPose)
 * @property {number} [y] - m (default 0)
 * @property {number} [angle] - rad, clockwise on screen (default 0)
 * @property {number} [vx] - m/s (default 0)
 * @property {number} [vy] - m/s (default 0)
 * @property {number} [omega] - rad/s (default 0)
 * @property {'dynamic' | 'static' | 'kinematic'} [type] - default 'dynamic'
 * @property {number} [density] - kg/m² (default: the material's, else 1); ignored when mass is given
 * @property {number} [mass] - kg, overrides density (a static or kinematic body has no mass)
 * @property {number} [restitution] - 0..1 (default: the material's, else 0)
 * @property {number} [friction] - ≥ 0 (default: the material's, else 0.6)
 * @property {string | Partial<import('./materials.js').Material>} [material] - a preset name of
 *   MATERIALS (src/materials.js) or its fields; the options given beside it win
 * @property {number} [restitutionThreshold] - m/s, approach speed below which this body does not
 *   bounce (default: the world's setting; a contact uses the smaller of its two bodies')
 * @property {number} [tangentSpeed] - m/s, the speed of the shape's surface along itself, clockwise
 *   on screen (a conveyor belt: a static box with tangentSpeed 2 carries what lies on its top to
 *   +x at 2 m/s; friction drives the sliding toward it; default 0; docs/physics.md, "Contact
 *   modification")
 * @property {number} [linearDrag] - N·s/m, air friction force −c·v (default 0)
 * @property {number} [angularDrag] - N·m·s (default 0)
 * @property {number} [gravityScale] - default 1
 * @property {boolean} [bullet] - continuous collision against dynamic bodies too (default false)
 * @property {boolean} [sensor] - report overlaps, no contact response (default false)
 * @property {boolean} [sticky] - weld to whatever it first touches (perfectly inelastic; default false)
 * @property {number} [layer] - collision layer bits (default 1)
 * @property {number} [mask] - collides with these layer bits (default all)
 * @property {number} [group] - same positive group always collides, same negative never (default 0: no group)
 * @property {number} [color] - 0xRRGGBB (default 0x4fc3f7 for a dynamic body, 0x8a8f98 for a static or kinematic one)
 * @property {number} [renderLayer] - draw order, an integer in -32768..32767 (default 0)
 * @property {number} [alpha] - 0..1 (default 1)
 * @property {boolean} [visible] - default true
 */

/** Largest mass (kg) and rotational inertia (kg·m²) a dynamic body may have. */
export const MAX_MASS = 1e15
export const MAX_INERTIA = 1e24

export const BODY_KEYS = [
  'x',
  'y',
  'angle',
  'vx',
  'vy',
  'omega',
  'type',
  'density',
  'mass',
  'restitution',
  'friction',
  'material',
  'restitutionThreshold',
  'tangentSpeed',
  'linearDrag',
  'angularDrag',
  'gravityScale',
  'bullet',
  'sensor',
  'sticky',
  'layer',
  'mask',
  'group',
  'color',
  'renderLayer',
  'alpha',
  'visible',
]

export { finite, positive, nonNegative } from './validate.js'

/**
 * The options object of a body spawn: an object with only BODY_KEYS and the shape's own keys.
 * @param {string} where
 * @param {unknown} o
 * @param {readonly string[]} extra keys specific to the shape
 */
function checkKeys(where, o, extra) {
  checkOptions(where, /** @type {object} */ (o), [...extra, ...BODY_KEYS])
}

/**
 * Validate the common options and compute mass properties from the shape's area and its
 * second moment of area about the centroid (inertia = density × J).
 * @param {string} where
 * @param {BodyOptions} o
 * @param {number} area m²
 * @param {number} J second moment of area about the centre, m⁴
 */
export function resolveBody(where, o, area, J) {
  const type = o.type ?? 'dynamic'
  if (type !== 'dynamic' && type !== 'static' && type !== 'kinematic') {
    throw new Error(
      `${where}: type must be 'dynamic', 'static' or 'kinematic', got ${typeof type === 'string' ? `'${type}'` : show(type)}`,
    )
  }
  const mat = resolveMaterial(where, o.material)
  const thr = o.restitutionThreshold ?? mat.restitutionThreshold
  const b = {
    type,
    x: coord(where, 'x', o.x ?? 0),
    y: coord(where, 'y', o.y ?? 0),
    angle: finite(where, 'angle', o.angle ?? 0),
    vx: speed(where, 'vx', o.vx ?? 0),
    vy: speed(where, 'vy', o.vy ?? 0),
    omega: speed(where, 'omega', o.omega ?? 0),
    restitution: nonNegative(where, 'restitution', o.restitution ?? mat.restitution ?? 0),
    friction: nonNegative(where, 'friction', o.friction ?? mat.friction ?? 0.6),
    /** undefined: the world's setting (writeBody) */
    restitutionThreshold: thr === undefined ? undefined : nonNegative(where, 'restitutionThreshold', thr),
    tangentSpeed: speed(where, 'tangentSpeed', o.tangentSpeed ?? 0),
    linearDrag: nonNegative(where, 'linearDrag', o.linearDrag ?? 0),
    angularDrag: nonNegative(where, 'angularDrag', o.angularDrag ?? 0),
    gravityScale: finite(where, 'gravityScale', o.gravityScale ?? 1),
    density: 0,
    mass: 0,
    inertia: 0,
    layer: o.layer ?? 1,
    mask: o.mask ?? 0xffffffff,
    group: o.group ?? 0,
    color: o.color ?? (type === 'dynamic' ? 0x4fc3f7 : 0x8a8f98),
    renderLayer: o.renderLayer ?? 0,
    alpha: o.alpha ?? 1,
    visible: o.visible ?? true,
  }
  if (b.restitution > 1) throw new Error(`${where}: restitution must be in 0..1, got ${b.restitution}`)
  for (const k of /** @type {const} */ (['bullet', 'sensor', 'sticky', 'visible']))
    if (o[k] !== undefined) bool(where, k, o[k])
  if (type !== 'dynamic' && o.mass !== undefined) positive(where, 'mass', o.mass)
  if (type === 'dynamic') {
    if (o.mass !== undefined) {
      b.mass = positive(where, 'mass', o.mass)
      b.density = area > 0 ? b.mass / area : 0
    } else {
      b.density = positive(where, 'density', o.density ?? mat.density ?? 1)
      b.mass = b.density * area
      if (!(b.mass > 0))
        throw new Error(`${where}: mass must be > 0 for a dynamic body, got ${b.mass} (area ${area})`)
    }
    b.inertia = area > 0 ? b.density * J : 0
    // a huge size or density gives an infinite (or absurd) mass and 1/m = 0: the body would act
    // as static while integrated as dynamic, or turn the solver's sums into NaN
    if (!Number.isFinite(b.mass) || b.mass > MAX_MASS)
      throw new Error(
        `${where}: mass must be at most ${MAX_MASS} kg, got ${b.mass} (density ${b.density}, area ${area} m²)`,
      )
    if (!Number.isFinite(b.inertia) || b.inertia > MAX_INERTIA)
      throw new Error(`${where}: rotational inertia must be at most ${MAX_INERTIA} kg·m², got ${b.inertia}`)
  } else if ((o.density ?? mat.density) !== undefined) {
    b.density = nonNegative(where, 'density', o.density ?? mat.density)
  }
  for (const k of /** @type {const} */ (['layer', 'mask'])) {
    const v = b[k]
    if (typeof v !== 'number' || !Number.isInteger(v) || v < 0 || v > 0xffffffff)
      throw new Error(`${where}: ${k} must be a 32-bit unsigned integer, got ${show(v)}`)
  }
  // CollisionFilter.group is an Int32Array: a larger value would wrap silently into another group
  integer(where, 'group', b.group, -0x80000000, 0x7fffffff)
  // Renderable.layer is an Int16Array
  integer(where, 'renderLayer', b.renderLayer, -32768, 32767)
  color(where, 'color', b.color)
  if (typeof b.alpha !== 'number' || !(b.alpha >= 0 && b.alpha <= 1))
    throw new Error(`${where}: alpha must be in 0..1, got ${show(b.alpha)}`)
  return b
}

/**
 * Reserve an entity id, or throw when the component stores are full (they never grow: see
 * src/world.js).
 * @param {PhysicsWorld} world
 * @param {string} where
 */
export function newEntity(world, where) {
  const idx = /** @type {any} */ (world)[$internal].entityIndex
  const next = idx.aliveCount < idx.dense.length ? idx.dense[idx.aliveCount] : idx.maxId + 1
  if (next >= world.settings.capacity) {
    throw new Error(
      `${where}: capacity exceeded: the world holds entity ids below ${world.settings.capacity}; ` +
        'create the world with a larger capacity (createPhysicsWorld({ capacity }))',
    )
  }
  world.queryVersion++ // world queries rebuild their tree (src/query.js)
  return addEntity(world)
}

/**
 * Create the entity and write every body field.
 * @param {PhysicsWorld} world
 * @param {string} where
 * @param {ReturnType<typeof resolveBody>} b
 * @param {BodyOptions} o
 */
export function writeBody(world, where, b, o) {
  const c = world.components
  const e = newEntity(world, where)
  addComponent(world, e, c.Body)
  addComponent(world, e, b.type === 'dynamic' ? c.Dynamic : b.type === 'static' ? c.Static : c.Kinematic)
  for (const C of [
    c.Position,
    c.PrevPosition,
    c.Angle,
    c.PrevAngle,
    c.Velocity,
    c.AngularVelocity,
    c.Mass,
    c.Force,
  ]) {
    addComponent(world, e, C)
  }
  for (const C of [c.Drag, c.GravityScale, c.Material, c.CollisionFilter, c.Renderable])
    addComponent(world, e, C)
  c.Position.x[e] = c.PrevPosition.x[e] = b.x
  c.Position.y[e] = c.PrevPosition.y[e] = b.y
  c.Angle.value[e] = c.PrevAngle.value[e] = b.angle
  const moving = b.type !== 'static'
  c.Velocity.x[e] = moving ? b.vx : 0
  c.Velocity.y[e] = moving ? b.vy : 0
  c.AngularVelocity.value[e] = moving ? b.omega : 0
  const dyn = b.type === 'dynamic'
  c.Mass.mass[e] = dyn ? b.mass : 0
  c.Mass.invMass[e] = dyn ? 1 / b.mass : 0
  c.Mass.inertia[e] = dyn ? b.inertia : 0
  // A body whose shape has no rotational inertia (a point particle) does not rotate.
  c.Mass.invInertia[e] = dyn && b.inertia > 0 ? 1 / b.inertia : 0
  c.Force.x[e] = c.Force.y[e] = c.Force.torque[e] = 0
  c.Drag.linear[e] = b.linearDrag
  c.Drag.angular[e] = b.angularDrag
  c.GravityScale.value[e] = b.gravityScale
  c.Material.restitution[e] = b.restitution
  c.Material.friction[e] = b.friction
  c.Material.density[e] = b.density
  c.Material.restitutionThreshold[e] = b.restitutionThreshold ?? world.settings.restitutionThreshold
  c.Material.tangentSpeed[e] = b.tangentSpeed
  c.CollisionFilter.layer[e] = b.layer
  c.CollisionFilter.mask[e] = b.mask
  c.CollisionFilter.group[e] = b.group
  c.Renderable.color[e] = b.color
  c.Renderable.layer[e] = b.renderLayer
  c.Renderable.alpha[e] = b.alpha
  c.Renderable.visible[e] = b.visible ? 1 : 0
  // a body is its own shape until spawnCompound says otherwise (components/shape.js)
  c.Shape.body[e] = e
  c.Shape.offsetX[e] = c.Shape.offsetY[e] = 0
  c.Shape.localX[e] = c.Shape.localY[e] = 0
  c.Shape.next[e] = 0
  // its origin is its centre of mass until spawnCompound places the centre (components/body.js)
  c.LocalCenter.x[e] = c.LocalCenter.y[e] = 0
  c.Compound.version[e] = 0
  c.Renderable.sprite[e] = c.Renderable.label[e] = 0
  c.Renderable.tint[e] = 0xffffff
  resetSolverBody(world, e)
  if (o.bullet) addComponent(world, e, c.Bullet)
  if (o.sensor) addComponent(world, e, c.Sensor)
  if (o.sticky) addComponent(world, e, c.Sticky)
  return e
}

/**
 * A solid disc.
 * @param {PhysicsWorld} world
 * @param {BodyOptions & { radius: number }} o
 * @returns {number} entity id
 */
export function spawnCircle(world, o) {
  const where = 'spawnCircle'
  checkWorld(where, world)
  checkKeys(where, o, ['radius'])
  const r = positive(where, 'radius', o.radius)
  const area = Math.PI * r * r
  const b = resolveBody(where, o, area, 0.5 * area * r * r) // disc: I = ½·m·r²
  size(where, 'radius', r) // after the mass check, which names the mass a huge dynamic disc has
  const e = writeBody(world, where, b, o)
  const c = world.components
  addComponent(world, e, c.Circle)
  addComponent(world, e, c.Shape)
  c.Circle.radius[e] = r
  c.Shape.type[e] = SHAPE_CIRCLE
  c.Shape.boundRadius[e] = r
  if (b.type !== 'dynamic') wakeTouching(world, e) // sleeping bodies it was spawned into (src/wake.js)
  return e
}

/**
 * A point mass (no collision shape, no rotation); `radius` (default 0.05 m) only sets how big it
 * is drawn. A dynamic particle weighs `mass` (default 1 kg; it has no area, so `density` does not
 * give it one). Used by particle systems.
 * @param {PhysicsWorld} world
 * @param {BodyOptions & { radius?: number }} o
 * @returns {number}
 */
export function spawnParticle(world, o) {
  const where = 'spawnParticle'
  checkWorld(where, world)
  checkKeys(where, o, ['radius'])
  const r = size(where, 'radius', o.radius ?? 0.05)
  const b = resolveBody(
    where,
    { ...o, mass: o.mass ?? (o.type && o.type !== 'dynamic' ? undefined : 1) },
    0,
    0,
  )
  const e = writeBody(world, where, b, o)
  addComponent(world, e, world.components.Circle)
  world.components.Circle.radius[e] = r
  return e
}

/**
 * Append a validated convex polygon to the world's vertex pool.
 * @param {PhysicsWorld} world
 * @param {ArrayLike<number>} local vertices relative to the centre of mass, our winding
 * @returns {number} start index (in vertices)
 */
export function addPolygonToPool(world, local) {
  const pool = world.shapes
  const count = local.length / 2
  const reuse = pool.free[count]
  if (reuse !== undefined && reuse.length > 0) {
    const start = /** @type {number} */ (reuse.pop())
    writePolygon(pool, start, local)
    return start
  }
  if ((pool.used + count) * 2 > pool.verts.length) {
    const size = Math.max(pool.verts.length * 2, (pool.used + count) * 2)
    const v = new Float64Array(size)
    const nn = new Float64Array(size)
    v.set(pool.verts)
    nn.set(pool.norms)
    pool.verts = v
    pool.norms = nn
  }
  const start = pool.used
  writePolygon(pool, start, local)
  pool.used += count
  return start
}

/**
 * @param {PhysicsWorld['shapes']} pool @param {number} start @param {ArrayLike<number>} local
 */
function writePolygon(pool, start, local) {
  const normals = polygonNormals(local)
  for (let i = 0; i < local.length; i++) {
    pool.verts[start * 2 + i] = local[i]
    pool.norms[start * 2 + i] = normals[i]
  }
}

/**
 * A convex polygon. `vertices` is a flat [x0, y0, x1, y1, ...] array in body coordinates
 * (either winding); the body's position is placed at (x, y) + the polygon's centroid, so a
 * polygon given around (0, 0) ends up centred on (x, y) as drawn.
 * @param {PhysicsWorld} world
 * @param {BodyOptions & { vertices: ArrayLike<number> }} o
 * @returns {number}
 */
export function spawnPolygon(world, o) {
  const where = 'spawnPolygon'
  checkWorld(where, world)
  checkKeys(where, o, ['vertices'])
  return polygonBody(world, where, o, o.vertices)
}

/**
 * A box of the given size, centred on (x, y).
 * @param {PhysicsWorld} world
 * @param {BodyOptions & { width: number, height: number }} o
 * @returns {number}
 */
export function spawnBox(world, o) {
  return boxBody(world, 'spawnBox', o)
}

/**
 * spawnBox for a public function `where` (spawnBox, spawnCharacter: errors name the caller).
 * @param {PhysicsWorld} world @param {string} where
 * @param {BodyOptions & { width: number, height: number }} o
 * @returns {number}
 */
export function boxBody(world, where, o) {
  checkWorld(where, world)
  checkKeys(where, o, ['width', 'height'])
  const w = size(where, 'width', o.width)
  const h = size(where, 'height', o.height)
  const { width: _w, height: _h, ...rest } = o
  return polygonBody(world, where, rest, makeBox(w / 2, h / 2))
}

/**
 * @param {PhysicsWorld} world @param {string} where @param {BodyOptions} o @param {ArrayLike<number>} vertices
 */
function polygonBody(world, where, o, vertices) {
  // the pose first: the centroid is added to it (a string x would concatenate, "1" + 0 = "10")
  const ox = coord(where, 'x', o.x ?? 0),
    oy = coord(where, 'y', o.y ?? 0)
  const angle = finite(where, 'angle', o.angle ?? 0)
  vertexList(where, 'vertices', vertices, "the body's origin")
  const pts = validatePolygon(vertices, where)
  const { points, centroid } = recenterPolygon(pts)
  const area = polygonArea(points)
  const J = polygonInertia(points)
  // The centroid was given in body coordinates: rotate it into the world with the body.
  const ca = Math.cos(angle),
    sa = Math.sin(angle)
  const x = ox + ca * centroid.x - sa * centroid.y
  const y = oy + sa * centroid.x + ca * centroid.y
  const b = resolveBody(where, { ...o, x, y }, area, J)
  let bound = 0
  for (let i = 0; i < points.length; i += 2) bound = Math.max(bound, Math.hypot(points[i], points[i + 1]))
  // the entity first: a spawn that fails (capacity) must not take vertex slots
  const e = writeBody(world, where, b, o)
  const start = addPolygonToPool(world, points)
  const c = world.components
  addComponent(world, e, c.Polygon)
  addComponent(world, e, c.Shape)
  c.Polygon.start[e] = start
  c.Polygon.count[e] = points.length / 2
  c.Shape.type[e] = SHAPE_POLYGON
  c.Shape.boundRadius[e] = bound
  if (b.type !== 'dynamic') wakeTouching(world, e) // sleeping bodies it was spawned into (src/wake.js)
  return e
}

/**
 * A capsule: the segment (x1, y1)–(x2, y2) swept by a disc of `radius` (radius 0: a thin
 * segment). Walls with rounded ends (the walls and wall caps) are static capsules.
 * The endpoints are in body coordinates, as spawnPolygon's vertices: the body is placed at
 * (x, y) (default 0, 0) turned by `angle`, so endpoints given with neither are world points,
 * and the body sits at the segment's midpoint.
 * @param {PhysicsWorld} world
 * @param {BodyOptions & { x1: number, y1: number, x2: number, y2: number, radius?: number }} o
 * @returns {number}
 */
export function spawnCapsule(world, o) {
  return capsuleBody(world, 'spawnCapsule', o)
}

/**
 * @param {PhysicsWorld} world @param {string} where
 * @param {BodyOptions & { x1: number, y1: number, x2: number, y2: number, radius?: number }} o
 * @returns {number}
 */
function capsuleBody(world, where, o) {
  checkWorld(where, world)
  checkKeys(where, o, ['x1', 'y1', 'x2', 'y2', 'radius'])
  const ox = coord(where, 'x', o.x ?? 0),
    oy = coord(where, 'y', o.y ?? 0)
  const angle = finite(where, 'angle', o.angle ?? 0)
  const x1 = coord(where, 'x1', o.x1),
    y1 = coord(where, 'y1', o.y1)
  const x2 = coord(where, 'x2', o.x2),
    y2 = coord(where, 'y2', o.y2)
  const r = nonNegative(where, 'radius', o.radius ?? 0, MAX_LENGTH)
  const len = Math.hypot(x2 - x1, y2 - y1)
  if (!(len > 1e-9)) throw new Error(`${where}: endpoints must differ, got (${x1}, ${y1}) and (${x2}, ${y2})`)
  if (len > 2 * MAX_LENGTH)
    throw new Error(`${where}: the endpoints must be at most ${2 * MAX_LENGTH} m apart, got ${len}`)
  if ((o.type ?? 'dynamic') === 'dynamic' && r === 0) {
    throw new Error(`${where}: a dynamic segment needs radius > 0 (it has no area), got radius 0`)
  }
  // Capsule mass properties (Box2D's b2ComputeCapsuleMass): a box 2r × len plus two half discs;
  // each half disc's centroid is 4r/(3π) from the cap centre, shifted by the parallel-axis theorem.
  const rr = r * r
  const circleArea = Math.PI * rr
  const boxArea = 2 * r * len
  const lc = (4 * r) / (3 * Math.PI)
  const hl = 0.5 * len
  const J = circleArea * (0.5 * rr + hl * hl + 2 * hl * lc) + (boxArea * (4 * rr + len * len)) / 12
  // the midpoint in body coordinates, then in the world (turned by the body's angle)
  const mx = 0.5 * (x1 + x2),
    my = 0.5 * (y1 + y2)
  const ca = Math.cos(angle),
    sa = Math.sin(angle)
  // (untouched without a pose: the midpoint exactly as given, −0 included)
  const posed = ox !== 0 || oy !== 0 || angle !== 0
  const cx = posed ? ox + ca * mx - sa * my : mx,
    cy = posed ? oy + sa * mx + ca * my : my
  const b = resolveBody(where, { ...o, x: cx, y: cy, angle }, circleArea + boxArea, J)
  const e = writeBody(world, where, b, o)
  const c = world.components
  addComponent(world, e, c.Capsule)
  addComponent(world, e, c.Shape)
  // Endpoints relative to the centre, in the body frame.
  c.Capsule.p1x[e] = x1 - mx
  c.Capsule.p1y[e] = y1 - my
  c.Capsule.p2x[e] = -c.Capsule.p1x[e]
  c.Capsule.p2y[e] = -c.Capsule.p1y[e]
  c.Capsule.radius[e] = r
  c.Shape.type[e] = SHAPE_CAPSULE
  c.Shape.boundRadius[e] = hl + r
  if (b.type !== 'dynamic') wakeTouching(world, e) // sleeping bodies it was spawned into (src/wake.js)
  return e
}

/**
 * A segment wall: a static capsule of radius 0 unless given (type and radius may be given, as
 * for spawnCapsule).
 * @param {PhysicsWorld} world
 * @param {BodyOptions & { x1: number, y1: number, x2: number, y2: number, radius?: number }} o
 * @returns {number}
 */
export function spawnSegment(world, o) {
  const where = 'spawnSegment'
  checkWorld(where, world)
  checkKeys(where, o, ['x1', 'y1', 'x2', 'y2', 'radius'])
  return capsuleBody(world, where, { type: 'static', ...o })
}

/**
 * The angle-space pendulum: a bob of `radius` at the end of a massless rod of `length`
 * hinged at (pivotX, pivotY), released at angle `theta` (rad, from the downward vertical,
 * positive towards +x) with angular velocity `omega`. The bob is a kinematic body: its motion
 * is prescribed by pendulumMotion, and contacts see it as infinitely heavy. Defaults: pivot
 * (0, 0), omega 0, radius 0.1 m, mass 1 kg (kept for the energy metrics), color 0xffb74d.
 * @param {PhysicsWorld} world
 * @param {{ pivotX?: number, pivotY?: number, length: number, theta: number, omega?: number, radius?: number, mass?: number, color?: number }} o
 * @returns {number}
 */
export function spawnPendulum(world, o) {
  const where = 'spawnPendulum'
  checkWorld(where, world)
  checkOptions(where, o, ['pivotX', 'pivotY', 'length', 'theta', 'omega', 'radius', 'mass', 'color'])
  const px = coord(where, 'pivotX', o.pivotX ?? 0)
  const py = coord(where, 'pivotY', o.pivotY ?? 0)
  const L = size(where, 'length', o.length)
  const th = finite(where, 'theta', o.theta)
  const om = finite(where, 'omega', o.omega ?? 0)
  const r = size(where, 'radius', o.radius ?? 0.1)
  const m = positive(where, 'mass', o.mass ?? 1, MAX_MASS)
  const b = resolveBody(
    where,
    { type: 'kinematic', x: px + L * Math.sin(th), y: py + L * Math.cos(th), color: o.color ?? 0xffb74d },
    0,
    0,
  )
  b.vx = L * Math.cos(th) * om
  b.vy = -L * Math.sin(th) * om
  const e = writeBody(world, where, b, {})
  const c = world.components
  c.Mass.mass[e] = m // kept for energy metrics; invMass stays 0 (kinematic)
  addComponent(world, e, c.Pendulum)
  addComponent(world, e, c.Circle)
  c.Circle.radius[e] = r
  c.Pendulum.pivotX[e] = px
  c.Pendulum.pivotY[e] = py
  c.Pendulum.length[e] = L
  c.Pendulum.theta[e] = th
  c.Pendulum.omega[e] = om
  return e
}

/**
 * Entity ids and handles. Ids are the typed-array indices of the component stores and are
 * recycled: after removeBody(5) the next spawn may be 5 again. A handle names one life of an id:
 * handle = (generation + 1)·capacity + id, where world.generation[id] is bumped when the id is
 * removed, so a handle is always ≥ capacity (it never reads as a plain id) and a handle kept past
 * its body's removal is an error wherever the API takes an id (removeBody, applyForce,
 * applyImpulse, joints, springs) instead of naming the body that recycled the id. Plain ids are
 * checked too (an id that is not alive is an error) but cannot tell a recycled id from the old
 * one: hold a handle (bodyHandle) to keep a reference across removals.
 */

/**
 * The handle of live entity e (a body, joint or spring).
 * @param {PhysicsWorld} world @param {number} e id or handle
 * @returns {number}
 */
export function bodyHandle(world, e) {
  const id = entityId(world, 'bodyHandle', 'e', e)
  return (world.generation[id] + 1) * world.settings.capacity + id
}

/**
 * True when v is a live id or a handle of a still-live entity (throws only for a world that
 * createPhysicsWorld did not make).
 * @param {PhysicsWorld} world @param {unknown} v
 */
export function isAlive(world, v) {
  checkWorld('isAlive', world)
  if (typeof v !== 'number' || !Number.isSafeInteger(v) || v <= 0) return false
  const cap = world.settings.capacity
  if (v < cap) return entityExists(world, v)
  const e = v % cap
  return Math.floor(v / cap) - 1 === world.generation[e] && entityExists(world, e)
}

/**
 * Resolve an id or a handle to the live entity id, or throw naming the function, the field and
 * the value (stale handles say so).
 * @param {PhysicsWorld} world @param {string} where @param {string} key @param {unknown} v
 * @param {string} [what] what the id must name, for the message
 * @returns {number}
 */
export function entityId(world, where, key, v, what = 'entity') {
  checkWorld(where, world)
  if (typeof v !== 'number' || !Number.isSafeInteger(v) || v <= 0)
    throw new Error(
      `${where}: ${key} must be the id or handle of a live ${what} (a positive integer), got ${show(v)}`,
    )
  const cap = world.settings.capacity
  if (v < cap) {
    if (!entityExists(world, v))
      throw new Error(
        `${where}: ${key} must be the entity id of a live ${what}, got ${v} (removed, or never spawned)`,
      )
    return v
  }
  const e = v % cap
  if (Math.floor(v / cap) - 1 !== world.generation[e] || !entityExists(world, e))
    throw new Error(`${where}: ${key}: stale handle ${v}: entity ${e} was removed after the handle was made`)
  return e
}

/**
 * The live body behind an id or handle, for a public function `where` taking it as `e`: the world
 * must be one createPhysicsWorld made, and e a live body (not a joint, a part or a dead id).
 * @param {PhysicsWorld} world @param {string} where @param {unknown} e
 * @returns {number}
 */
export function liveBody(world, where, e) {
  checkWorld(where, world)
  return aliveBody(world, where, 'e', /** @type {number} */ (e))
}

/**
 * @param {PhysicsWorld} world @param {string} where @param {string} key @param {unknown} e
 * @returns {number}
 */
function aliveBody(world, where, key, e) {
  const id = entityId(world, where, key, e, 'body')
  if (!hasComponent(world, id, world.components.Body))
    throw new Error(`${where}: ${key} must be the entity id of a live body, got ${show(e)} (not a body)`)
  return id
}

/**
 * A Hooke spring between bodies a and b: stiffness k (N/m), rest length (m, default: the
 * current distance between their centres of mass), damping along the spring on the relative
 * velocity (N·s/m, default 0), color 0xRRGGBB (default 0xcfd8dc).
 * @param {PhysicsWorld} world
 * @param {{ a: number, b: number, k: number, restLength?: number, damping?: number, color?: number }} o
 * @returns {number}
 */
export function spawnSpring(world, o) {
  const where = 'spawnSpring'
  checkWorld(where, world)
  checkOptions(where, o, ['a', 'b', 'k', 'restLength', 'damping', 'color'])
  const c = world.components
  const a = aliveBody(world, where, 'a', o.a)
  const b = aliveBody(world, where, 'b', o.b)
  if (a === b) throw new Error(`${where}: a and b must be different bodies, got ${a} twice`)
  const k = positive(where, 'k', o.k, MAX_STIFFNESS)
  const d0 = Math.hypot(c.Position.x[a] - c.Position.x[b], c.Position.y[a] - c.Position.y[b])
  const rest = nonNegative(where, 'restLength', o.restLength ?? d0, 3 * MAX_COORD)
  const damping = nonNegative(where, 'damping', o.damping ?? 0, MAX_STIFFNESS)
  const tint = color(where, 'color', o.color ?? 0xcfd8dc)
  const e = newEntity(world, where)
  addComponent(world, e, c.Spring)
  addComponent(world, e, c.Renderable)
  c.Spring.a[e] = a
  c.Spring.b[e] = b
  c.Spring.k[e] = k
  c.Spring.restLength[e] = rest
  c.Spring.damping[e] = damping
  c.Renderable.color[e] = tint
  c.Renderable.layer[e] = -1
  c.Renderable.alpha[e] = 1
  c.Renderable.visible[e] = 1
  c.Renderable.sprite[e] = c.Renderable.label[e] = 0
  c.Renderable.tint[e] = 0xffffff
  return e
}

/**
 * Accumulate a force (N) on a body for the next step, optionally at a world point (m), which
 * adds the torque (p − x) × F. Wakes the body.
 * @param {PhysicsWorld} world
 * @param {number} e
 * @param {number} fx
 * @param {number} fy
 * @param {number} [px]
 * @param {number} [py]
 */
export function applyForce(world, e, fx, fy, px, py) {
  const where = 'applyForce'
  checkWorld(where, world)
  e = aliveBody(world, where, 'entity', e)
  applied(where, 'fx', fx)
  applied(where, 'fy', fy)
  const atPoint = px !== undefined || py !== undefined
  if (atPoint) {
    // a point needs both coordinates: px alone used to be ignored silently (no torque)
    coord(where, 'px', px)
    coord(where, 'py', py)
  }
  const c = world.components
  c.Force.x[e] += fx
  c.Force.y[e] += fy
  if (atPoint) {
    const ax = /** @type {number} */ (px) - c.Position.x[e]
    const ay = /** @type {number} */ (py) - c.Position.y[e]
    c.Force.torque[e] += ax * fy - ay * fx
  }
  world.forcesDirty = true
  wakeBody(world, e)
}

/**
 * Add a velocity change from an impulse (N·s) at the centre of mass. Wakes the body.
 * @param {PhysicsWorld} world
 * @param {number} e
 * @param {number} jx
 * @param {number} jy
 */
export function applyImpulse(world, e, jx, jy) {
  checkWorld('applyImpulse', world)
  e = aliveBody(world, 'applyImpulse', 'entity', e)
  finite('applyImpulse', 'jx', jx)
  finite('applyImpulse', 'jy', jy)
  const c = world.components
  speedAfter('applyImpulse', 'jx', c.Velocity.x[e] + jx * c.Mass.invMass[e])
  speedAfter('applyImpulse', 'jy', c.Velocity.y[e] + jy * c.Mass.invMass[e])
  c.Velocity.x[e] += jx * c.Mass.invMass[e]
  c.Velocity.y[e] += jy * c.Mass.invMass[e]
  wakeBody(world, e)
}

/**
 * Wake a body: the pipeline's wake hooks (the sleep system wakes the body's whole island and
 * restarts its sleep timer), or without any, clear its Sleeping tag and reset its step
 * accumulators so it joins the step where it is.
 * @param {PhysicsWorld} world
 * @param {number} e
 */
export function wakeBody(world, e) {
  const hooks = world.pipeline ? world.pipeline.hooks.wake : []
  if (hooks.length > 0) {
    for (let i = 0; i < hooks.length; i++) hooks[i](world, e)
    return
  }
  if (!hasComponent(world, e, world.components.Sleeping)) return
  removeComponent(world, e, world.components.Sleeping)
  resetSolverBody(world, e)
}
