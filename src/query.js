/**
 * World queries: ray casts, point, box and shape overlap queries, and shape casts. Pure
 * world-first functions; no system runs them and they never change the simulation.
 *
 * They cull with a bounding-volume tree over the colliders' exact (tight) boxes, built lazily by
 * the first query after the world changed and kept in world.queryCache: a query made after a
 * step, a spawn, a removal or a body-control call (teleport, setBodyType, …: they bump
 * world.queryVersion) sees the bodies where they are now. The tree is rebuilt at most once per
 * step and only when something queries (O(n log n), n colliders). Two cases see the tree of an
 * earlier query, and need `refreshQueries(world)` first: positions or shapes written directly
 * into the component arrays between steps, and a query made by a system late in a step (after
 * integratePositions) when one earlier in the same step built the tree (a system's queries are
 * best made in the Input or Forces phase, where the whole step sees one state anyway).
 * Candidates are then tested exactly with the kernels of src/collide/ against the current
 * Position and Angle. The broad phase's boxes (world.broadphase.aabb) are not used: they are
 * computed before the step's motion, so after a hard impact a body can lie outside its box.
 *
 * Filters, as for contacts (components/collision.js): a shape is reported when
 * (shape.layer & query.mask) !== 0 and (query.layer & shape.mask) !== 0; the query's layer
 * defaults to every bit (only the mask filters) and its mask to every bit. Sensors are skipped
 * unless includeSensors is true. `filter(entity) → boolean` is called last, for what passes the
 * layers (return false to skip a body, e.g. the player's own). Results are deterministic: lists
 * come sorted by entity id (ray hits by fraction, ties by id).
 *
 * Compound bodies (src/compound.js): the tree holds shapes, and filters (layer, mask, sensor)
 * apply per shape; `entity` is always the body and `filter` is asked about the body. Ray and
 * shape-cast hits also say which `shape` was hit (the body id itself for a body with its own
 * shape). queryPoint, queryAABB and overlapShape list each body once; with `shapes: true` they
 * list the shapes instead (sorted by id).
 *
 * Frames (src/frame.js): results hold world points, normals, fractions and ids, never a body's
 * pose; a hit body's origin is bodyPose(world, entity) and its centre of mass Position. A query
 * shape's pose places the origin of its own frame (its vertices and endpoints are used as given,
 * not recentred on their centroid), as a compound's x, y place its origin.
 */
import { SHAPE_CAPSULE, SHAPE_CHAIN_SEGMENT, SHAPE_CIRCLE, SHAPE_POLYGON } from '../components/shape.js'
import { capsuleAABB, circleAABB, polygonAABB } from './collide/aabb.js'
import {
  collideCapsuleCircleBlock,
  collideCapsulePolygonBlock,
  collideCapsulesBlock,
} from './collide/capsules.js'
import {
  collideChainCapsuleBlock,
  collideChainCircleBlock,
  collideChainPolygonBlock,
} from './collide/chain.js'
import { collideCircles } from './collide/circles.js'
import {
  createManifold,
  createPairBlock,
  K_AC,
  K_AX,
  K_AY,
  K_BC,
  K_BX,
  K_BY,
  K_FAR,
  K_G1X,
  K_MARGIN,
  K_RA,
  K_RB,
  M_NX,
  M_NY,
  M_POINT_STRIDE,
  M_POINTS,
  P_AAX,
  P_AAY,
  P_SEP,
} from './collide/manifold.js'
import { collidePolygonCircleBlock } from './collide/polygon-circle.js'
import { collidePolygonsBlock } from './collide/polygons.js'
import {
  pointInCapsule,
  pointInCircle,
  pointInPolygon,
  RAY_FRACTION,
  RAY_NX,
  RAY_NY,
  raycastAABB,
  raycastCapsule,
  raycastCircle,
  raycastPolygon,
} from './collide/raycast.js'
import { syncParts } from './compound-mass.js'
import { MAX_POLYGON_VERTICES, makeBox, polygonNormals, validatePolygon } from './math/polygon.js'
import { checkWorld as isWorld } from './validate.js'

/** @typedef {import('./world.js').PhysicsWorld} PhysicsWorld */

/**
 * @typedef {object} QueryOptions
 * @property {number} [mask]   layer bits to report (default every bit)
 * @property {number} [layer]  the query's own layer bits, tested against each shape's mask (default every bit)
 * @property {boolean} [includeSensors] report sensors too (default false)
 * @property {(entity: number) => boolean} [filter] last say on each candidate (asked about the body)
 * @property {boolean} [shapes] list shapes (a compound's parts) instead of bodies: queryPoint, queryAABB, overlapShape
 */

/**
 * @typedef {QueryOptions & { x: number, y: number, dx: number, dy: number, maxFraction?: number }} Ray
 *   from (x, y) along the translation (dx, dy) (m); hits at fractions t in [0, maxFraction] (default 1)
 */

/**
 * @typedef {object} RayHit
 * @property {number} entity  the body hit
 * @property {number} shape   the shape hit (a compound's part; the body itself for a body with its own shape)
 * @property {number} x       hit point (m)
 * @property {number} y
 * @property {number} nx      unit surface normal there, out of the body hit
 * @property {number} ny
 * @property {number} fraction of the translation (distance = fraction · |(dx, dy)|)
 */

/**
 * A query shape, in its own frame (the pose places and turns it):
 * { type: 'circle', radius }, { type: 'box', width, height }, { type: 'polygon', vertices }
 * (convex, flat [x0, y0, …], either winding), { type: 'capsule', x1, y1, x2, y2, radius }.
 * @typedef {{ type: 'circle', radius: number }
 *   | { type: 'box', width: number, height: number }
 *   | { type: 'polygon', vertices: ArrayLike<number> }
 *   | { type: 'capsule', x1: number, y1: number, x2: number, y2: number, radius: number }} QueryShape
 * @typedef {{ x: number, y: number, angle?: number }} Pose
 */

/**
 * @typedef {RayHit} ShapeCastHit  first contact of a swept shape: the point and the normal (out
 *   of the body hit) where it touches, at `fraction` of the translation
 */

/** Bodies per tree leaf. */
const LEAF_SIZE = 4
/** Proxy slots (a shape and its pose as numbers, the kernels' inputs). */
const X = 0,
  Y = 1,
  C = 2,
  S = 3,
  R = 4,
  OFF = 5,
  CNT = 6,
  P1X = 7,
  P1Y = 8,
  P2X = 9,
  P2Y = 10,
  TYPE = 11,
  G1X = 12 // a chain segment's ghost vertices, G1X … G1X + 3
/** Root-finding iterations per shape-cast candidate: advancement steps, then bisection steps. */
const CAST_ITERATIONS = 64

/**
 * The query cache of a world: created on first use.
 * @param {number} n the world's capacity (entity ids)
 */
function createQueryCache(n) {
  return {
    step: -1,
    version: -1,
    count: 0,
    /** collider ids in tree order (leaves hold runs of it) */
    perm: new Int32Array(0),
    /** tight box per collider slot (4 per slot, same order as perm) */
    box: new Float64Array(0),
    /** centroid of each slot's box along x and y (tree build) */
    mid: new Float64Array(0),
    /** nodes: box (4), then first slot and slot count (count 0: inner node, right child at first) */
    nodeBox: new Float64Array(0),
    nodeFirst: new Int32Array(0),
    nodeCount: new Int32Array(0),
    nodes: 0,
    stack: new Int32Array(64),
    /** ray walk state (nextOnRay): stack depth, and the leaf slots still to visit */
    sp: 0,
    leafAt: 0,
    leafEnd: 0,
    /** candidates of a box walk (boxCandidates), sized with the tree */
    cand: new Int32Array(0),
    /** cos, sin of each collider's angle at the build (entity-indexed) */
    cos: new Float64Array(n),
    sin: new Float64Array(n),
    /** copy of the vertex pool with room for one query polygon at its end */
    verts: new Float64Array(0),
    norms: new Float64Array(0),
    qoff: 0,
    pe: new Float64Array(16),
    pq: new Float64Array(16),
    manifold: createManifold(),
    /** the kernels' pair block (src/collide/manifold.js) */
    block: createPairBlock(),
    ray: new Float64Array(3),
    qbox: new Float64Array(4),
    /** 1 when the last collideProxies call put the query shape as the kernel's A */
    flipped: 0,
  }
}

/** @typedef {ReturnType<typeof createQueryCache>} QueryCache */

/**
 * Make the next query rebuild its tree: call after writing Position, Angle or a shape's fields
 * directly (the API's own calls do this themselves).
 * @param {PhysicsWorld} world
 */
export function refreshQueries(world) {
  checkWorld('refreshQueries', world)
  world.queryVersion++
}

/**
 * The world's query cache, rebuilt if the world changed since it was built.
 * @param {PhysicsWorld} world
 * @returns {QueryCache}
 */
function cacheOf(world) {
  const q = scratchOf(world)
  if (q.step !== world.stepCount || q.version !== world.queryVersion) build(world, q)
  return q
}

/** The world's query cache, as it is (not rebuilt). @param {PhysicsWorld} world @returns {QueryCache} */
function scratchOf(world) {
  return (world.queryCache ??= createQueryCache(world.settings.capacity))
}

/**
 * Rebuild the tree: exact boxes, then a top-down median split along the longer axis of the
 * centroids' spread (a balanced tree, depth log2(n / LEAF_SIZE)).
 * @param {PhysicsWorld} world @param {QueryCache} q
 */
function build(world, q) {
  syncParts(world) // parts where their bodies are now (src/compound-mass.js)
  q.step = world.stepCount
  q.version = world.queryVersion
  const c = world.components
  const colliders = world.q.colliders.dense
  const n = colliders.length
  if (q.perm.length < n) {
    const size = Math.max(n, 2 * q.perm.length, 16)
    q.perm = new Int32Array(size)
    q.box = new Float64Array(4 * size)
    q.mid = new Float64Array(2 * size)
    const nodes = 2 * Math.ceil(size / LEAF_SIZE) + 2 * size
    q.nodeBox = new Float64Array(4 * nodes)
    q.nodeFirst = new Int32Array(nodes)
    q.nodeCount = new Int32Array(nodes)
    q.cand = new Int32Array(size)
  }
  const pool = world.shapes
  const need = 2 * (pool.used + MAX_POLYGON_VERTICES)
  if (q.verts.length < need) {
    q.verts = new Float64Array(need)
    q.norms = new Float64Array(need)
  }
  q.verts.set(pool.verts.subarray(0, 2 * pool.used))
  q.norms.set(pool.norms.subarray(0, 2 * pool.used))
  q.qoff = pool.used
  const ang = c.Angle.value,
    type = c.Shape.type
  // sorted ids: the tree, and so the order candidates are met in, depends only on the state
  for (let i = 0; i < n; i++) q.perm[i] = colliders[i]
  q.perm.subarray(0, n).sort()
  for (let i = 0; i < n; i++) {
    const e = q.perm[i]
    const cs = type[e] === SHAPE_CIRCLE ? 1 : Math.cos(ang[e])
    const sn = type[e] === SHAPE_CIRCLE ? 0 : Math.sin(ang[e])
    q.cos[e] = cs
    q.sin[e] = sn
    entityAABB(world, e, cs, sn, q.box, 4 * i)
    q.mid[2 * i] = 0.5 * (q.box[4 * i] + q.box[4 * i + 2])
    q.mid[2 * i + 1] = 0.5 * (q.box[4 * i + 1] + q.box[4 * i + 3])
  }
  q.count = n
  q.nodes = 0
  if (n > 0) buildNode(q, 0, n)
}

/**
 * @param {PhysicsWorld} world @param {number} e @param {number} cs @param {number} sn
 * @param {Float64Array} out @param {number} o
 */
function entityAABB(world, e, cs, sn, out, o) {
  const c = world.components
  const x = c.Position.x[e],
    y = c.Position.y[e]
  const t = c.Shape.type[e]
  if (t === SHAPE_CIRCLE) circleAABB(x, y, c.Circle.radius[e], out, o)
  else if (t === SHAPE_POLYGON)
    polygonAABB(x, y, cs, sn, world.shapes.verts, c.Polygon.start[e], c.Polygon.count[e], out, o)
  else {
    const K = c.Capsule
    capsuleAABB(x, y, cs, sn, K.p1x[e], K.p1y[e], K.p2x[e], K.p2y[e], K.radius[e], out, o)
  }
}

/**
 * Build the subtree over slots [lo, hi), depth first (the left child follows its parent).
 * @param {QueryCache} q @param {number} lo @param {number} hi @returns {number} node index
 */
function buildNode(q, lo, hi) {
  const node = q.nodes++
  const box = q.box,
    nb = q.nodeBox
  let minX = Infinity,
    minY = Infinity,
    maxX = -Infinity,
    maxY = -Infinity
  let cminX = Infinity,
    cminY = Infinity,
    cmaxX = -Infinity,
    cmaxY = -Infinity
  for (let i = lo; i < hi; i++) {
    const o = 4 * i
    if (box[o] < minX) minX = box[o]
    if (box[o + 1] < minY) minY = box[o + 1]
    if (box[o + 2] > maxX) maxX = box[o + 2]
    if (box[o + 3] > maxY) maxY = box[o + 3]
    const mx = q.mid[2 * i],
      my = q.mid[2 * i + 1]
    if (mx < cminX) cminX = mx
    if (mx > cmaxX) cmaxX = mx
    if (my < cminY) cminY = my
    if (my > cmaxY) cmaxY = my
  }
  nb[4 * node] = minX
  nb[4 * node + 1] = minY
  nb[4 * node + 2] = maxX
  nb[4 * node + 3] = maxY
  if (hi - lo <= LEAF_SIZE) {
    q.nodeFirst[node] = lo
    q.nodeCount[node] = hi - lo
    return node
  }
  const axis = cmaxX - cminX >= cmaxY - cminY ? 0 : 1
  const m = (lo + hi) >> 1
  select(q, lo, hi, m, axis)
  q.nodeCount[node] = 0
  buildNode(q, lo, m)
  q.nodeFirst[node] = buildNode(q, m, hi)
  return node
}

/**
 * Quickselect: reorder slots [lo, hi) so that slot k holds the k-th smallest centroid along
 * `axis`, smaller ones before it and larger after (ties broken by entity id, so the result is a
 * function of the state alone). Moves perm, box and mid together.
 * @param {QueryCache} q @param {number} lo @param {number} hi @param {number} k @param {number} axis
 */
function select(q, lo, hi, k, axis) {
  const mid = q.mid,
    perm = q.perm
  let l = lo,
    r = hi - 1
  while (r > l) {
    // median of three as the pivot
    const a = l,
      b = (l + r) >> 1,
      c = r
    const pa = key(q, a, axis),
      pb = key(q, b, axis),
      pc = key(q, c, axis)
    const p = pa < pb ? (pb < pc ? b : pa < pc ? c : a) : pa < pc ? a : pb < pc ? c : b
    const pv = mid[2 * p + axis],
      pid = perm[p]
    let i = l,
      j = r
    while (i <= j) {
      while (less(mid[2 * i + axis], perm[i], pv, pid)) i++
      while (less(pv, pid, mid[2 * j + axis], perm[j])) j--
      if (i <= j) {
        swap(q, i, j)
        i++
        j--
      }
    }
    if (k <= j) r = j
    else if (k >= i) l = i
    else return
  }
}

/** @param {QueryCache} q @param {number} i @param {number} axis */
function key(q, i, axis) {
  return q.mid[2 * i + axis]
}

/** @param {number} v1 @param {number} id1 @param {number} v2 @param {number} id2 */
function less(v1, id1, v2, id2) {
  return v1 < v2 || (v1 === v2 && id1 < id2)
}

/** @param {QueryCache} q @param {number} i @param {number} j */
function swap(q, i, j) {
  const p = q.perm,
    b = q.box,
    m = q.mid
  let t = p[i]
  p[i] = p[j]
  p[j] = t
  for (let k = 0; k < 4; k++) {
    t = b[4 * i + k]
    b[4 * i + k] = b[4 * j + k]
    b[4 * j + k] = t
  }
  for (let k = 0; k < 2; k++) {
    t = m[2 * i + k]
    m[2 * i + k] = m[2 * j + k]
    m[2 * j + k] = t
  }
}

/**
 * Make room for two more entries on the walk stack.
 * @param {QueryCache} q @param {number} depth @returns {Int32Array} the (possibly new) stack
 */
function growStack(q, depth) {
  if (depth + 2 >= q.stack.length) {
    const s = new Int32Array(2 * q.stack.length)
    s.set(q.stack)
    q.stack = s
  }
  return q.stack
}

// ---------------------------------------------------------------- options and validation

const RAY_KEYS = ['x', 'y', 'dx', 'dy', 'maxFraction', 'mask', 'layer', 'includeSensors', 'filter']
const OPT_KEYS = ['mask', 'layer', 'includeSensors', 'filter']
const LIST_KEYS = ['mask', 'layer', 'includeSensors', 'filter', 'shapes']

/**
 * @param {string} where @param {string} key @param {unknown} v
 * @returns {number}
 */
function finite(where, key, v) {
  if (typeof v !== 'number' || !Number.isFinite(v))
    throw new Error(`${where}: ${key} must be a finite number, got ${String(v)}`)
  return v
}

/** @param {string} where @param {unknown} world */
function checkWorld(where, world) {
  isWorld(where, world) // the shared check (src/validate.js)
}

/**
 * Validate the filter options; returns them resolved.
 * @param {string} where @param {Record<string, any> | undefined} o @param {readonly string[]} keys
 */
function filterOptions(where, o, keys) {
  if (o === undefined) o = {}
  if (o === null || typeof o !== 'object')
    throw new Error(`${where}: options must be an object, got ${String(o)}`)
  for (const k of Object.keys(o)) {
    if (!keys.includes(k))
      throw new Error(`${where}: unknown option '${k}'; valid options are ${keys.join(', ')}`)
  }
  for (const k of ['mask', 'layer']) {
    const v = o[k]
    if (v !== undefined && (!Number.isInteger(v) || v < 0 || v > 0xffffffff))
      throw new Error(`${where}: ${k} must be a 32-bit unsigned integer, got ${String(v)}`)
  }
  if (o.includeSensors !== undefined && typeof o.includeSensors !== 'boolean')
    throw new Error(`${where}: includeSensors must be true or false, got ${String(o.includeSensors)}`)
  if (o.shapes !== undefined && typeof o.shapes !== 'boolean')
    throw new Error(`${where}: shapes must be true or false, got ${String(o.shapes)}`)
  if (o.filter !== undefined && typeof o.filter !== 'function')
    throw new Error(`${where}: filter must be a function (entity) => boolean, got ${String(o.filter)}`)
  return {
    mask: /** @type {number} */ (o.mask ?? 0xffffffff),
    layer: /** @type {number} */ (o.layer ?? 0xffffffff),
    sensors: o.includeSensors === true,
    shapes: o.shapes === true,
    filter: /** @type {((e: number) => boolean) | null} */ (o.filter ?? null),
  }
}

/** @typedef {ReturnType<typeof filterOptions>} Filter */

/**
 * Does shape e pass the filter? (layers and sensor per shape, the predicate on its body)
 * @param {PhysicsWorld} world @param {Filter} f @param {number} e
 */
function passes(world, f, e) {
  const CF = world.components.CollisionFilter
  if ((CF.layer[e] & f.mask) === 0 || (f.layer & CF.mask[e]) === 0) return false
  if (!f.sensors && world.q.sensors.has(e)) return false
  return f.filter === null || f.filter(world.components.Shape.body[e]) === true
}

/**
 * A list query's result: the shapes found (res), sorted by id; as bodies (each once, sorted)
 * unless the query asked for shapes.
 * @param {PhysicsWorld} world @param {Filter} f @param {number[]} res
 * @returns {number[]}
 */
function finishList(world, f, res) {
  if (!f.shapes && world.q.parts.dense.length > 0) {
    const owner = world.components.Shape.body
    for (let i = 0; i < res.length; i++) res[i] = owner[res[i]]
  }
  res.sort((a, b) => a - b)
  if (f.shapes) return res
  let n = 0
  for (let i = 0; i < res.length; i++) if (i === 0 || res[i] !== res[n - 1]) res[n++] = res[i]
  res.length = n
  return res
}

/** @param {string} where @param {unknown} out */
function checkOut(where, out) {
  if (out !== undefined && !Array.isArray(out))
    throw new Error(`${where}: out must be an array to fill, got ${String(out)}`)
}

// ---------------------------------------------------------------- ray casts

/**
 * @param {string} where @param {Ray} ray
 */
function resolveRay(where, ray) {
  if (ray === null || typeof ray !== 'object')
    throw new Error(`${where}: ray must be an object { x, y, dx, dy, … }, got ${String(ray)}`)
  const f = filterOptions(where, ray, RAY_KEYS)
  const x = finite(where, 'x', ray.x),
    y = finite(where, 'y', ray.y)
  const dx = finite(where, 'dx', ray.dx),
    dy = finite(where, 'dy', ray.dy)
  if (dx === 0 && dy === 0) throw new Error(`${where}: the translation (dx, dy) must not be zero, got (0, 0)`)
  const maxFraction = finite(where, 'maxFraction', ray.maxFraction ?? 1)
  if (maxFraction < 0) throw new Error(`${where}: maxFraction must be >= 0, got ${maxFraction}`)
  return { f, x, y, dx, dy, maxFraction }
}

/**
 * Ray against one collider; on a hit, the fraction and normal are in q.ray.
 * @param {PhysicsWorld} world @param {QueryCache} q @param {number} e
 * @param {number} ox @param {number} oy @param {number} dx @param {number} dy @param {number} maxF
 */
function rayEntity(world, q, e, ox, oy, dx, dy, maxF) {
  const c = world.components
  const t = c.Shape.type[e]
  const x = c.Position.x[e],
    y = c.Position.y[e]
  if (t === SHAPE_CIRCLE) return raycastCircle(ox, oy, dx, dy, maxF, x, y, c.Circle.radius[e], q.ray)
  if (t === SHAPE_POLYGON)
    return raycastPolygon(
      ox,
      oy,
      dx,
      dy,
      maxF,
      x,
      y,
      q.cos[e],
      q.sin[e],
      q.verts,
      q.norms,
      c.Polygon.start[e],
      c.Polygon.count[e],
      q.ray,
    )
  const K = c.Capsule
  if (t === SHAPE_CHAIN_SEGMENT) {
    // one-sided: a ray travelling along the segment's normal n = (d.y, −d.x) (d = p2 − p1, turned
    // with the body) comes from the back side and passes
    const ddx = K.p2x[e] - K.p1x[e],
      ddy = K.p2y[e] - K.p1y[e]
    const cs = q.cos[e],
      sn = q.sin[e]
    const wx = cs * ddx - sn * ddy,
      wy = sn * ddx + cs * ddy
    if (dx * wy - dy * wx >= 0) return false
  }
  return raycastCapsule(
    ox,
    oy,
    dx,
    dy,
    maxF,
    x,
    y,
    q.cos[e],
    q.sin[e],
    K.p1x[e],
    K.p1y[e],
    K.p2x[e],
    K.p2y[e],
    K.radius[e],
    q.ray,
  )
}

/**
 * Walk the tree along a ray, from node stack state in q: returns the next collider whose box the
 * ray meets before fraction `maxF`, or 0 when the walk is over. The caller may lower maxF between
 * calls (a closest-hit search narrows as it goes). Start a walk with startRay.
 * @param {QueryCache} q @param {number} ox @param {number} oy @param {number} dx @param {number} dy
 * @param {number} maxF
 * @returns {number}
 */
function nextOnRay(q, ox, oy, dx, dy, maxF) {
  const nb = q.nodeBox,
    b = q.box
  for (;;) {
    // the rest of the current leaf first
    while (q.leafAt < q.leafEnd) {
      const i = q.leafAt++
      const k = 4 * i
      if (raycastAABB(ox, oy, dx, dy, maxF, b[k], b[k + 1], b[k + 2], b[k + 3]) >= 0) return q.perm[i]
    }
    if (q.sp === 0) return 0
    const node = q.stack[--q.sp]
    const o = 4 * node
    if (raycastAABB(ox, oy, dx, dy, maxF, nb[o], nb[o + 1], nb[o + 2], nb[o + 3]) < 0) continue
    const count = q.nodeCount[node]
    if (count > 0) {
      q.leafAt = q.nodeFirst[node]
      q.leafEnd = q.leafAt + count
    } else {
      const stack = growStack(q, q.sp)
      stack[q.sp++] = q.nodeFirst[node]
      stack[q.sp++] = node + 1
    }
  }
}

/** @param {QueryCache} q */
function startRay(q) {
  q.sp = 0
  q.leafAt = q.leafEnd = 0
  if (q.count > 0) q.stack[q.sp++] = 0
}

/**
 * The closest body a ray hits, or null. A ray starting inside a shape does not hit that shape
 * (src/collide/raycast.js).
 * @param {PhysicsWorld} world
 * @param {Ray} ray
 * @param {RayHit} [out] object to fill and return instead of a new one
 * @returns {RayHit | null}
 */
export function raycast(world, ray, out) {
  const where = 'raycast'
  checkWorld(where, world)
  const { f, x, y, dx, dy, maxFraction } = resolveRay(where, ray)
  if (out !== undefined && (out === null || typeof out !== 'object'))
    throw new Error(`${where}: out must be an object to fill, got ${String(out)}`)
  const q = cacheOf(world)
  let best = 0,
    bnx = 0,
    bny = 0,
    maxF = maxFraction
  let found = false
  startRay(q)
  for (let e = nextOnRay(q, x, y, dx, dy, maxF); e !== 0; e = nextOnRay(q, x, y, dx, dy, maxF)) {
    if (!rayEntity(world, q, e, x, y, dx, dy, maxF)) continue
    const t = q.ray[RAY_FRACTION]
    // equal fractions: the lower id wins, whatever order the tree met them in
    if (found && (t > maxF || (t === maxF && e > best))) continue
    if (!passes(world, f, e)) continue
    found = true
    best = e
    maxF = t
    bnx = q.ray[RAY_NX]
    bny = q.ray[RAY_NY]
  }
  if (!found) return null
  const hit = out ?? { entity: 0, shape: 0, x: 0, y: 0, nx: 0, ny: 0, fraction: 0 }
  hit.entity = world.components.Shape.body[best]
  hit.shape = best
  hit.fraction = maxF
  hit.x = x + maxF * dx
  hit.y = y + maxF * dy
  hit.nx = bnx
  hit.ny = bny
  return hit
}

/**
 * Every shape a ray hits (its entry point on each: a compound hit through two parts is listed
 * twice, with each `shape`), sorted by fraction, ties by entity id then shape id.
 * @param {PhysicsWorld} world
 * @param {Ray} ray
 * @param {RayHit[]} [out] array to fill (its hit objects are reused; its length is set)
 * @returns {RayHit[]}
 */
export function raycastAll(world, ray, out) {
  const where = 'raycastAll'
  checkWorld(where, world)
  const { f, x, y, dx, dy, maxFraction } = resolveRay(where, ray)
  checkOut(where, out)
  const res = out ?? []
  const q = cacheOf(world)
  let n = 0
  startRay(q)
  for (
    let e = nextOnRay(q, x, y, dx, dy, maxFraction);
    e !== 0;
    e = nextOnRay(q, x, y, dx, dy, maxFraction)
  ) {
    if (!rayEntity(world, q, e, x, y, dx, dy, maxFraction)) continue
    if (!passes(world, f, e)) continue
    const t = q.ray[RAY_FRACTION]
    let h = res[n]
    if (h === undefined || h === null || typeof h !== 'object')
      h = res[n] = { entity: 0, shape: 0, x: 0, y: 0, nx: 0, ny: 0, fraction: 0 }
    h.entity = world.components.Shape.body[e]
    h.shape = e
    h.fraction = t
    h.x = x + t * dx
    h.y = y + t * dy
    h.nx = q.ray[RAY_NX]
    h.ny = q.ray[RAY_NY]
    n++
  }
  res.length = n
  res.sort((a, b) => a.fraction - b.fraction || a.entity - b.entity || a.shape - b.shape)
  return res
}

// ---------------------------------------------------------------- box walks

/**
 * The colliders whose box overlaps [minX, maxX] × [minY, maxY], into q.cand (no callback, no
 * allocation: the scratch is sized with the tree).
 * @param {QueryCache} q @param {number} minX @param {number} minY @param {number} maxX @param {number} maxY
 * @returns {number} how many
 */
function boxCandidates(q, minX, minY, maxX, maxY) {
  if (q.count === 0) return 0
  const nb = q.nodeBox
  const cand = q.cand
  let stack = /** @type {Int32Array} */ (q.stack)
  let sp = 0
  let n = 0
  stack[sp++] = 0
  while (sp > 0) {
    const node = stack[--sp]
    const o = 4 * node
    if (nb[o] > maxX || nb[o + 2] < minX || nb[o + 1] > maxY || nb[o + 3] < minY) continue
    const count = q.nodeCount[node]
    if (count > 0) {
      const first = q.nodeFirst[node]
      const b = q.box
      for (let i = first; i < first + count; i++) {
        const k = 4 * i
        if (b[k] > maxX || b[k + 2] < minX || b[k + 1] > maxY || b[k + 3] < minY) continue
        cand[n++] = q.perm[i]
      }
    } else {
      stack = growStack(q, sp)
      stack[sp++] = q.nodeFirst[node]
      stack[sp++] = node + 1
    }
  }
  return n
}

/**
 * The bodies whose shape contains the point (boundary included; a radius-0 segment contains
 * none), sorted by id.
 * @param {PhysicsWorld} world
 * @param {number} x m
 * @param {number} y m
 * @param {QueryOptions} [opts]
 * @param {number[]} [out] array to fill
 * @returns {number[]}
 */
export function queryPoint(world, x, y, opts, out) {
  const where = 'queryPoint'
  checkWorld(where, world)
  finite(where, 'x', x)
  finite(where, 'y', y)
  const f = filterOptions(where, opts, LIST_KEYS)
  checkOut(where, out)
  const res = out ?? []
  res.length = 0
  const q = cacheOf(world)
  const c = world.components
  const nc = boxCandidates(q, x, y, x, y)
  for (let ci = 0; ci < nc; ci++) {
    const e = q.cand[ci]
    const t = c.Shape.type[e]
    const ex = c.Position.x[e],
      ey = c.Position.y[e]
    let inside
    if (t === SHAPE_CIRCLE) inside = pointInCircle(x, y, ex, ey, c.Circle.radius[e])
    else if (t === SHAPE_POLYGON)
      inside = pointInPolygon(
        x,
        y,
        ex,
        ey,
        q.cos[e],
        q.sin[e],
        q.verts,
        q.norms,
        c.Polygon.start[e],
        c.Polygon.count[e],
      )
    else {
      const K = c.Capsule
      inside = pointInCapsule(
        x,
        y,
        ex,
        ey,
        q.cos[e],
        q.sin[e],
        K.p1x[e],
        K.p1y[e],
        K.p2x[e],
        K.p2y[e],
        K.radius[e],
      )
    }
    if (inside && passes(world, f, e)) res.push(e)
  }
  return finishList(world, f, res)
}

/**
 * The bodies whose exact bounding box (the tight box of the shape at its current pose) overlaps
 * the box [minX, maxX] × [minY, maxY] (touching counts), sorted by id. For the bodies whose
 * shape itself overlaps a box, use overlapShape with { type: 'box' }.
 * @param {PhysicsWorld} world
 * @param {number} minX @param {number} minY @param {number} maxX @param {number} maxY  m
 * @param {QueryOptions} [opts]
 * @param {number[]} [out] array to fill
 * @returns {number[]}
 */
export function queryAABB(world, minX, minY, maxX, maxY, opts, out) {
  const where = 'queryAABB'
  checkWorld(where, world)
  finite(where, 'minX', minX)
  finite(where, 'minY', minY)
  finite(where, 'maxX', maxX)
  finite(where, 'maxY', maxY)
  if (minX > maxX) throw new Error(`${where}: minX must be <= maxX, got ${minX} > ${maxX}`)
  if (minY > maxY) throw new Error(`${where}: minY must be <= maxY, got ${minY} > ${maxY}`)
  const f = filterOptions(where, opts, LIST_KEYS)
  checkOut(where, out)
  const res = out ?? []
  res.length = 0
  const q = cacheOf(world)
  const nc = boxCandidates(q, minX, minY, maxX, maxY)
  for (let ci = 0; ci < nc; ci++) {
    const e = q.cand[ci]
    if (passes(world, f, e)) res.push(e)
  }
  return finishList(world, f, res)
}

// ---------------------------------------------------------------- shape queries

/**
 * The cache, up to date, with the query shape set. The shape is checked before the cache is
 * brought up to date (a rebuild syncs compound parts' poses into the world), so a bad call
 * changes nothing; a rebuild overwrites the vertices after the pool, so the shape is set again.
 * @param {string} where @param {PhysicsWorld} world @param {QueryShape} shape @param {Pose} pose
 * @returns {QueryCache}
 */
function shapeQuery(where, world, shape, pose) {
  const q = scratchOf(world)
  const stale = q.step !== world.stepCount || q.version !== world.queryVersion
  setQueryShape(where, q, shape, pose)
  if (stale) setQueryShape(where, cacheOf(world), shape, pose)
  // a chain segment's far gap, as in the narrow phase (src/collide/chain.js)
  q.block[K_FAR] = world.settings.speculativeDistance
  return q
}

/**
 * Validate a query shape and pose and write them into the cache's query proxy (q.pq) and box
 * (q.qbox); a polygon's vertices go after the copied vertex pool.
 * @param {string} where @param {QueryCache} q @param {QueryShape} shape @param {Pose} pose
 */
function setQueryShape(where, q, shape, pose) {
  if (shape === null || typeof shape !== 'object')
    throw new Error(`${where}: shape must be an object { type, … }, got ${String(shape)}`)
  if (pose === null || typeof pose !== 'object')
    throw new Error(`${where}: pose must be an object { x, y, angle? }, got ${String(pose)}`)
  for (const k of Object.keys(pose)) {
    if (k !== 'x' && k !== 'y' && k !== 'angle')
      throw new Error(`${where}: pose: unknown key '${k}'; a pose has x, y, angle`)
  }
  const x = finite(where, 'pose.x', pose.x)
  const y = finite(where, 'pose.y', pose.y)
  const angle = finite(where, 'pose.angle', pose.angle ?? 0)
  const p = q.pq
  const s = /** @type {Record<string, any>} */ (shape)
  /** @param {string[]} keys */
  const only = (keys) => {
    for (const k of Object.keys(s)) {
      if (k !== 'type' && !keys.includes(k))
        throw new Error(
          `${where}: shape: unknown key '${k}' for type '${s.type}'; it takes ${keys.join(', ')}`,
        )
    }
  }
  /** @param {string} k */
  const pos = (k) => {
    const v = finite(where, `shape.${k}`, s[k])
    if (!(v > 0)) throw new Error(`${where}: shape.${k} must be > 0, got ${v}`)
    return v
  }
  p[X] = x
  p[Y] = y
  p[C] = Math.cos(angle)
  p[S] = Math.sin(angle)
  let local
  if (s.type === 'circle') {
    only(['radius'])
    p[TYPE] = SHAPE_CIRCLE
    p[R] = pos('radius')
    p[C] = 1
    p[S] = 0
    circleAABB(x, y, p[R], q.qbox, 0)
    return
  } else if (s.type === 'box') {
    only(['width', 'height'])
    local = makeBox(0.5 * pos('width'), 0.5 * pos('height'))
  } else if (s.type === 'polygon') {
    only(['vertices'])
    local = validatePolygon(s.vertices, `${where}: shape.vertices`)
  } else if (s.type === 'capsule') {
    only(['x1', 'y1', 'x2', 'y2', 'radius'])
    p[TYPE] = SHAPE_CAPSULE
    p[P1X] = finite(where, 'shape.x1', s.x1)
    p[P1Y] = finite(where, 'shape.y1', s.y1)
    p[P2X] = finite(where, 'shape.x2', s.x2)
    p[P2Y] = finite(where, 'shape.y2', s.y2)
    p[R] = pos('radius')
    if (p[P1X] === p[P2X] && p[P1Y] === p[P2Y])
      throw new Error(`${where}: shape: capsule endpoints must differ, got (${p[P1X]}, ${p[P1Y]}) twice`)
    capsuleAABB(x, y, p[C], p[S], p[P1X], p[P1Y], p[P2X], p[P2Y], p[R], q.qbox, 0)
    return
  } else {
    throw new Error(
      `${where}: shape.type must be 'circle', 'box', 'polygon' or 'capsule', got '${String(s.type)}'`,
    )
  }
  const normals = polygonNormals(local)
  const off = q.qoff
  for (let i = 0; i < local.length; i++) {
    q.verts[2 * off + i] = local[i]
    q.norms[2 * off + i] = normals[i]
  }
  p[TYPE] = SHAPE_POLYGON
  p[R] = 0
  p[OFF] = off
  p[CNT] = local.length >> 1
  polygonAABB(x, y, p[C], p[S], q.verts, off, p[CNT], q.qbox, 0)
}

/**
 * Write entity e's proxy into q.pe.
 * @param {PhysicsWorld} world @param {QueryCache} q @param {number} e
 */
function setEntityProxy(world, q, e) {
  const c = world.components
  const p = q.pe
  const t = c.Shape.type[e]
  p[TYPE] = t
  p[X] = c.Position.x[e]
  p[Y] = c.Position.y[e]
  p[C] = q.cos[e]
  p[S] = q.sin[e]
  if (t === SHAPE_CIRCLE) p[R] = c.Circle.radius[e]
  else if (t === SHAPE_POLYGON) {
    p[R] = 0
    p[OFF] = c.Polygon.start[e]
    p[CNT] = c.Polygon.count[e]
  } else {
    const K = c.Capsule
    p[R] = K.radius[e]
    p[P1X] = K.p1x[e]
    p[P1Y] = K.p1y[e]
    p[P2X] = K.p2x[e]
    p[P2Y] = K.p2y[e]
    if (t === SHAPE_CHAIN_SEGMENT) {
      const G = c.ChainSegment
      p[G1X] = G.g1x[e]
      p[G1X + 1] = G.g1y[e]
      p[G1X + 2] = G.g2x[e]
      p[G1X + 3] = G.g2y[e]
    }
  }
}

/**
 * One side of a proxy pair into the pair block: its rotation (cos, sin) from slot `rot` and its
 * radius and capsule core from slot `shape` (the block's A and B sides have the same layout:
 * src/collide/manifold.js). Positions are written by the caller (only references and integers
 * cross this call: a double argument would be boxed).
 * @param {Float64Array} k @param {number} rot @param {number} shape @param {Float64Array} P proxy
 */
function writeProxySide(k, rot, shape, P) {
  k[rot] = P[C]
  k[rot + 1] = P[S]
  k[shape] = P[R]
  k[shape + 1] = P[P1X]
  k[shape + 2] = P[P1Y]
  k[shape + 3] = P[P2X]
  k[shape + 4] = P[P2Y]
}

/**
 * Collide the two proxies with the contact kernels (the one of higher shape type as A, the
 * narrow phase's canonical order), the query proxy shifted by (sx, sy).
 * @param {QueryCache} q @param {number} sx @param {number} sy @param {number} margin
 * @returns {number} point count; q.manifold's normal points from the body to the query shape
 */
function collideProxies(q, sx, sy, margin) {
  const e = q.pe,
    s = q.pq
  const out = q.manifold
  const queryIsA = s[TYPE] > e[TYPE]
  const A = queryIsA ? s : e,
    B = queryIsA ? e : s
  const ax = A[X] + (queryIsA ? sx : 0),
    ay = A[Y] + (queryIsA ? sy : 0)
  const bx = B[X] + (queryIsA ? 0 : sx),
    by = B[Y] + (queryIsA ? 0 : sy)
  const ta = A[TYPE],
    tb = B[TYPE]
  let pc
  if (ta === SHAPE_CIRCLE) pc = collideCircles(ax, ay, A[R], bx, by, B[R], margin, out)
  else {
    // every other pair through the pair block: poses, shapes' doubles and margin (src/collide/manifold.js)
    const k = q.block
    k[K_AX] = ax
    k[K_AY] = ay
    writeProxySide(k, K_AC, K_RA, A)
    k[K_BX] = bx
    k[K_BY] = by
    writeProxySide(k, K_BC, K_RB, B)
    k[K_MARGIN] = margin
    if (ta === SHAPE_CHAIN_SEGMENT) {
      // a chain segment is always the body (query shapes are circles, polygons and capsules)
      for (let g = 0; g < 4; g++) k[K_G1X + g] = A[G1X + g]
      if (tb === SHAPE_CIRCLE) pc = collideChainCircleBlock(k, out)
      else if (tb === SHAPE_POLYGON) pc = collideChainPolygonBlock(k, q.verts, q.norms, B[OFF], B[CNT], out)
      else pc = collideChainCapsuleBlock(k, out)
    } else if (ta === SHAPE_POLYGON && tb === SHAPE_CIRCLE)
      pc = collidePolygonCircleBlock(k, q.verts, q.norms, A[OFF], A[CNT], out)
    else if (ta === SHAPE_POLYGON)
      pc = collidePolygonsBlock(k, q.verts, q.norms, A[OFF], A[CNT], B[OFF], B[CNT], out)
    else if (tb === SHAPE_CIRCLE) pc = collideCapsuleCircleBlock(k, out)
    else if (tb === SHAPE_POLYGON) pc = collideCapsulePolygonBlock(k, q.verts, q.norms, B[OFF], B[CNT], out)
    else pc = collideCapsulesBlock(k, out)
  }
  if (queryIsA && pc > 0) {
    // normal body → query shape; anchors are kept relative to A's centre (the point is rebuilt
    // from them by the caller, see contactPoint)
    out[M_NX] = -out[M_NX]
    out[M_NY] = -out[M_NY]
  }
  q.flipped = queryIsA ? 1 : 0
  return pc
}

/** @param {Float64Array} out @param {number} pc */
function minSeparation(out, pc) {
  const s0 = out[M_POINTS + P_SEP]
  return pc === 2 ? Math.min(s0, out[M_POINTS + M_POINT_STRIDE + P_SEP]) : s0
}

/**
 * The bodies whose shape overlaps the query shape at `pose` (strictly: surfaces that only
 * touch do not count), sorted by id.
 * @param {PhysicsWorld} world
 * @param {QueryShape} shape
 * @param {Pose} pose
 * @param {QueryOptions} [opts]
 * @param {number[]} [out] array to fill
 * @returns {number[]}
 */
export function overlapShape(world, shape, pose, opts, out) {
  const where = 'overlapShape'
  checkWorld(where, world)
  const f = filterOptions(where, opts, LIST_KEYS)
  checkOut(where, out)
  const q = shapeQuery(where, world, shape, pose)
  const res = out ?? []
  res.length = 0
  const b = q.qbox
  const nc = boxCandidates(q, b[0], b[1], b[2], b[3])
  for (let ci = 0; ci < nc; ci++) {
    const e = q.cand[ci]
    setEntityProxy(world, q, e)
    const pc = collideProxies(q, 0, 0, 0)
    if (pc > 0 && minSeparation(q.manifold, pc) < 0 && passes(world, f, e)) res.push(e)
  }
  return finishList(world, f, res)
}

/**
 * Bisection for shapeCast between a fraction `lo` where the shapes are clear and `over` where
 * they overlap (an advancement step that landed past the surface: the kernels' gap was not
 * exactly convex there): a fraction where the gap is in [0, tol), its manifold left in q.manifold,
 * or −1 if none was found (the candidate is then dropped, as a miss).
 * @param {QueryCache} q @param {number} tx @param {number} ty @param {number} margin
 * @param {number} tol @param {number} lo @param {number} over
 * @returns {number}
 */
function castBisect(q, tx, ty, margin, tol, lo, over) {
  let a = lo,
    b = over
  for (let it = 0; it < CAST_ITERATIONS; it++) {
    const t = 0.5 * (a + b)
    const pc = collideProxies(q, t * tx, t * ty, margin)
    const s = pc === 0 ? Infinity : minSeparation(q.manifold, pc)
    if (s < 0) b = t
    else if (s >= tol) a = t
    else return t
  }
  // the band is narrower than round-off here: the last clear fraction, with its manifold
  const pc = collideProxies(q, a * tx, a * ty, margin)
  return pc > 0 ? a : -1
}

/**
 * Sweep the query shape from `pose` along `translation` (no rotation) and return the first body
 * it touches, with the fraction of the translation at which it does, the contact point and the
 * normal (out of the body hit), or null. A body already overlapping the shape at the start is
 * hit at fraction 0. Time of impact by advancement along the closest features' normal n: the gap
 * s(t) to each candidate, from the contact kernels, is the distance of two convex shapes, a
 * convex function of the fraction t under a translation d, so its tangent s + t·(n·d) lies below
 * it and the tangent's root never steps over a touch (Newton's method from the clear side; a
 * gap that stops closing, n·d ≥ 0, never closes). A grazing sweep, where the gap closes at
 * |d|·sin θ, then takes a step or two, not |d| / s of them (conservative advancement by
 * s / |d|, the bound of the gap's rate, stalled there: a 100 m sweep at 0.9° found no hit). A
 * step that lands past the surface (a kernel's gap not quite convex) is taken back by bisection.
 * It advances to a gap of an eighth of the linear slop and stops below a quarter (the swept
 * sensors' tolerance, src/collision/manifolds.js sweptOverlap; Box2D's time of impact likewise aims at a
 * target separation), so the shape ends clear of the surface but within 1.25 mm of it: a near
 * miss closer than that counts as a hit.
 * @param {PhysicsWorld} world
 * @param {QueryShape} shape
 * @param {Pose} pose
 * @param {{ x: number, y: number }} translation m
 * @param {QueryOptions} [opts]
 * @param {ShapeCastHit} [out] object to fill and return
 * @returns {ShapeCastHit | null}
 */
export function shapeCast(world, shape, pose, translation, opts, out) {
  const where = 'shapeCast'
  checkWorld(where, world)
  const f = filterOptions(where, opts, OPT_KEYS)
  if (translation === null || typeof translation !== 'object')
    throw new Error(`${where}: translation must be an object { x, y }, got ${String(translation)}`)
  const tx = finite(where, 'translation.x', translation.x)
  const ty = finite(where, 'translation.y', translation.y)
  const len = Math.sqrt(tx * tx + ty * ty)
  if (!(len > 0)) throw new Error(`${where}: translation must not be zero, got (${tx}, ${ty})`)
  if (out !== undefined && (out === null || typeof out !== 'object'))
    throw new Error(`${where}: out must be an object to fill, got ${String(out)}`)
  const q = shapeQuery(where, world, shape, pose)
  const tol = 0.25 * world.settings.linearSlop
  const b = q.qbox
  let best = -1,
    bestT = Infinity,
    bnx = 0,
    bny = 0,
    bpx = 0,
    bpy = 0
  const m = q.manifold
  const nc = boxCandidates(
    q,
    Math.min(b[0], b[0] + tx),
    Math.min(b[1], b[1] + ty),
    Math.max(b[2], b[2] + tx),
    Math.max(b[3], b[3] + ty),
  )
  candidates: for (let ci = 0; ci < nc; ci++) {
    const e = q.cand[ci]
    if (!passes(world, f, e)) continue
    setEntityProxy(world, q, e)
    // margin: the whole motion, so a candidate the shape can reach always reports a gap
    const margin = len + tol
    let t = 0
    let pc = collideProxies(q, 0, 0, margin)
    if (pc === 0) continue
    let s = minSeparation(m, pc)
    let hit = s < tol
    // clear at `lo`; overlapping at `over` once a step lands past the surface (then bisection)
    let lo = 0,
      over = -1
    for (let it = 0; !hit && it < CAST_ITERATIONS; it++) {
      // the gap closes at the rate −n·d along the normal of the closest features; it is convex in
      // t, so this tangent's root never passes the touch, and moving apart it never closes
      const rate = -(m[M_NX] * tx + m[M_NY] * ty)
      if (!(rate > 0)) continue candidates
      lo = t
      // aim at half the stopping gap: landing exactly on the surface would leave the shape
      // touching, or overlapping by round-off, where it stops
      t += (s - 0.5 * tol) / rate
      if (t > 1 || t > bestT) continue candidates
      pc = collideProxies(q, t * tx, t * ty, margin)
      if (pc === 0) continue candidates
      s = minSeparation(m, pc)
      if (s < 0) {
        over = t
        break
      }
      hit = s < tol
    }
    if (over >= 0) {
      const cut = castBisect(q, tx, ty, margin, tol, lo, over)
      if (cut < 0) continue
      t = cut
      hit = true
    }
    if (!hit || t > bestT || (t === bestT && e > best)) continue
    best = e
    bestT = t
    bnx = m[M_NX]
    bny = m[M_NY]
    // the point: anchors are relative to kernel A's centre (the query shape, moved, or the body)
    const ax = q.flipped ? q.pq[X] + t * tx : q.pe[X]
    const ay = q.flipped ? q.pq[Y] + t * ty : q.pe[Y]
    let k = M_POINTS
    if (pc === 2 && m[M_POINTS + M_POINT_STRIDE + P_SEP] < m[M_POINTS + P_SEP]) k += M_POINT_STRIDE
    bpx = ax + m[k + P_AAX]
    bpy = ay + m[k + P_AAY]
  }
  if (best < 0) return null
  const hit = out ?? { entity: 0, shape: 0, x: 0, y: 0, nx: 0, ny: 0, fraction: 0 }
  hit.entity = world.components.Shape.body[best]
  hit.shape = best
  hit.fraction = bestT
  hit.x = bpx
  hit.y = bpy
  hit.nx = bnx
  hit.ny = bny
  return hit
}
