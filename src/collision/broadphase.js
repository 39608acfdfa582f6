/**
 * The broad phase's state and policy (docs/architecture.md, "The step"): each collider's motion
 * class and swept box, and the candidate pair list kept from step to step: refitted fat boxes,
 * the list re-filtered, repaired or swept again, or binned on a grid when a sweep would visit too
 * many candidates (src/collision/broadphase-sap.js, broadphase-grid.js hold the sweeps' kernels).
 * systems/detect-contacts.js runs it, then the narrow phase (src/collision/manifolds.js).
 */
import { observe, onAdd, onRemove } from 'bitecs'
import { SHAPE_CIRCLE, SHAPE_POLYGON } from '../../components/shape.js'
import { syncParts } from '../compound-mass.js'
import { createGridScratch, gridPairs } from './broadphase-grid.js'
import {
  filterPairs,
  sortByMin,
  sweepAllPairs,
  sweepVisits,
  toSweepOrder,
  updatePairs,
} from './broadphase-sap.js'
import { createSensorState } from './events.js'
import { createPairTable, resetPairTable } from './pair-table.js'
import { capsuleAABB, circleAABB, polygonAABB } from '../collide/aabb.js'
import { createManifold, createPairBlock } from '../collide/manifold.js'

/**
 * Broad-phase state, per world (world.broadphase).
 * @typedef {object} BroadPhase
 * @property {Float64Array} aabb   swept, fattened box of body e at 4·e: minX, minY, maxX, maxY (m)
 * @property {Float64Array} cos    cos of the body's angle (non-circles; sleeping bodies keep theirs)
 * @property {Float64Array} sin
 * @property {Float64Array} ext    motion this step, m: (|v| + |ω|·boundRadius)·dt
 * @property {Uint8Array} cls      motion class: 0 static, 1 kinematic, 2 awake dynamic, 3 sleeping
 * @property {Uint8Array} flags    1 sensor, 2 sticky, 4 bullet (from the tags, refreshed every step)
 * @property {Int32Array} order    sort-and-sweep order of the colliders
 * @property {Float64Array} fat    fat box of collider e at 4·e: encloses its swept box, refitted
 *   (grown by a margin) only when the swept box leaves it; the sweep runs on these
 * @property {number} refits       fat boxes refitted this step (0: last step's pair list holds)
 * @property {Uint8Array} moved    1 for a collider refitted this step (listed in movedList[0, refits))
 * @property {Int32Array} movedList
 * @property {Int32Array} pos      scratch: index of each collider in `order`
 * @property {Int32Array} statics  scratch: the static colliders
 * @property {Float64Array} sweepBoxes  scratch: the fat boxes in sweep order (sweepAllPairs)
 * @property {Int32Array} sweepStarts  scratch: per sweep place, where its pairs begin (toSweepOrder)
 * @property {Int32Array} allTmp   scratch: a grid-built pair list in sweep places (toSweepOrder)
 * @property {Int32Array} all      every fat-overlapping pair of the last sweep (a, b), any class
 * @property {number} allCount     pairs in `all`; −1 before the first sweep
 * @property {Int32Array} allMemo  per pair of `all`, two ints: the index of its manifold in the
 *   store the narrow phase last wrote (−1: none) and the step it was collided at (−1: not yet).
 *   Last step's manifold of a pair is then found without a key lookup, and a pair collided last
 *   step without a manifold is known to have none (a settled pile's fat boxes overlap many
 *   pairs that never touch: each cost a hash probe, and the first one a fill of the key table)
 * @property {import('./pair-table.js').PairTable} dropped  scratch: the keys of the
 *   pairs a repair dropped (updatePairs), to give the ones it adds back their memos
 * @property {Int32Array} droppedMemo  scratch: those pairs' memos, two ints each
 * @property {Int32Array} groupSeen  each collider's CollisionFilter.group when the pair list was
 *   last checked against it (a change rebuilds the list, which leaves out shared negative groups)
 * @property {import('./contact-store.js').ContactStore | null} memoStore  the store
 *   the narrow phase last wrote, and its count then (memoCount): a "none" memo holds only for it
 * @property {number} memoCount
 * @property {number} count        colliders in `order`
 * @property {number} axis         sweep axis: 0 = x, 1 = y
 * @property {boolean} dirty       the collider set changed: re-sort from scratch
 * @property {Int32Array} pairs    candidate pairs (a, b) of this step
 * @property {Int32Array} pairSlot each candidate pair's index in `all` (sort and sweep), −1 (grid)
 * @property {number} pairCount
 * @property {Int32Array} carry    scratch: last step's manifolds kept for bodies that sleep this step
 * @property {Float64Array} contactSerial [0]: the last contact id given (ContactStore.cid)
 * @property {number} woke         sleeping bodies woken by this step's narrow phase
 * @property {number} sleepingAtStart how many bodies slept when the narrow phase began (a wake
 *                                 from a preSolve hook shows as fewer at its end)
 * @property {number} reused       manifolds rebuilt from kept kernel output this step (manifold reuse)
 * @property {Float64Array} reusePose  scratch: cos, sin of A and B, B's pose in A's frame (x, y, cos,
 *   sin) and the margin of the pair being collided (passed in an array: doubles passed as
 *   arguments to a function V8 does not inline are boxed)
 * @property {boolean} sweepAll    every pair's margin covers both bodies' whole motion (an
 *   'exactImpacts' system is listed); otherwise a dynamic pair's is capped at half the smaller body
 * @property {number} wallSweep    with sweepAll: the motion a struck body may reach this step (twice
 *   the fastest speed × dt), the margin of its pairs with static and kinematic bodies, m
 * @property {ReturnType<typeof createGridScratch> | null} grid  grid scratch (broadphase 'grid')
 * @property {Float64Array} manifold  kernel output scratch
 * @property {Float64Array} probe  kernel output scratch of the speculative contacts' sweep
 *   (src/collision/speculative.js), which keeps the pair's own output in `manifold`
 * @property {boolean} swept  the last manifold that sweep kept was found where its shapes meet
 *   within the step, not at the start pose (so it is not kept for manifold reuse)
 * @property {import('./pair-table.js').PairTable} table  last step's pair key → manifold
 * @property {boolean} tableFilled  `table` holds this step's previous store (filled on first need)
 * @property {import('./events.js').SensorState} sensors
 * @property {import('./narrowphase.js').NarrowContext} narrow  what the kernels read
 * @property {(() => void)[]} unobserve
 */

/** Motion classes (BroadPhase.cls). */
export const STATIC = 0,
  KINEMATIC = 1,
  AWAKE = 2,
  SLEEPING = 3
/** BroadPhase.flags bits. */
export const F_SENSOR = 1,
  F_STICKY = 2,
  F_BULLET = 4

/**
 * A world's broad-phase state (world.broadphase): boxes, the kept pair list and its memos, the
 * motion classes, the scratch the narrow phase reads, and observers that mark the list dirty when
 * a shape is added or removed (undone by the system's teardown through `unobserve`).
 * @param {import('../world.js').PhysicsWorld} world
 * @returns {BroadPhase}
 */
export function createBroadPhase(world) {
  const n = world.settings.capacity
  const c = world.components
  /** @type {BroadPhase} */
  const bp = {
    aabb: new Float64Array(4 * n),
    fat: new Float64Array(4 * n),
    refits: 1,
    moved: new Uint8Array(n),
    movedList: new Int32Array(n),
    pos: new Int32Array(n),
    statics: new Int32Array(n),
    sweepBoxes: new Float64Array(4 * n),
    sweepStarts: new Int32Array(n + 1),
    allTmp: new Int32Array(0),
    all: new Int32Array(8192),
    allCount: -1,
    allMemo: new Int32Array(8192).fill(-1),
    dropped: createPairTable(1024),
    groupSeen: new Int32Array(n),
    droppedMemo: new Int32Array(8192),
    memoStore: null,
    memoCount: -1,
    cos: new Float64Array(n).fill(1),
    sin: new Float64Array(n),
    ext: new Float64Array(n),
    cls: new Uint8Array(n),
    flags: new Uint8Array(n),
    order: new Int32Array(n),
    count: 0,
    axis: 0,
    dirty: true,
    pairs: new Int32Array(8192),
    pairSlot: new Int32Array(4096),
    pairCount: 0,
    carry: new Int32Array(256),
    contactSerial: new Float64Array(1),
    woke: 0,
    sleepingAtStart: 0,
    reused: 0,
    reusePose: new Float64Array(9),
    // an exact impact resolver in the pipeline takes every pair that may meet this step as a
    // candidate (its times of impact are exact, so a wide margin makes no ghost contacts)
    sweepAll: world.pipeline?.systems.some((s) => s.provides.includes('exactImpacts')) ?? false,
    wallSweep: 0,
    grid: null,
    manifold: createManifold(),
    probe: createManifold(),
    swept: false,
    table: createPairTable(1024),
    tableFilled: false,
    sensors: createSensorState(),
    narrow: {
      px: c.Position.x,
      py: c.Position.y,
      cos: new Float64Array(0),
      sin: new Float64Array(0),
      radius: c.Circle.radius,
      pstart: c.Polygon.start,
      pcount: c.Polygon.count,
      k1x: c.Capsule.p1x,
      k1y: c.Capsule.p1y,
      k2x: c.Capsule.p2x,
      k2y: c.Capsule.p2y,
      krad: c.Capsule.radius,
      g1x: c.ChainSegment.g1x,
      g1y: c.ChainSegment.g1y,
      g2x: c.ChainSegment.g2x,
      g2y: c.ChainSegment.g2y,
      verts: world.shapes.verts,
      norms: world.shapes.norms,
      block: createPairBlock(),
    },
    unobserve: [],
  }
  // V8 takes a field written only once for a constant and compiles code that relies on it; a
  // later replacement (a pair list or key table grown, the grid's scratch made) throws that code
  // away. The narrow phase was then often never compiled again: rain 1000 replaced its key table
  // at step 72 and a pair list at step 86, and from then on every step ran the narrow phase from
  // the interpreter into its loop's on-stack code, allocating 0.8 KB a step (docs/architecture.md,
  // "Hot loops"). So each field that may be replaced is written a second time here, before any
  // code is compiled.
  bp.allTmp = bp.allTmp.slice()
  bp.all = bp.all.slice()
  bp.allMemo = bp.allMemo.slice()
  bp.pairs = bp.pairs.slice()
  bp.pairSlot = bp.pairSlot.slice()
  bp.carry = bp.carry.slice()
  bp.table = createPairTable(1024)
  bp.dropped = createPairTable(1024)
  bp.droppedMemo = bp.droppedMemo.slice()
  bp.grid = createGridScratch(0)
  bp.grid = null
  const { verts, norms } = bp.narrow
  bp.narrow.verts = new Float64Array(0)
  bp.narrow.norms = new Float64Array(0)
  bp.narrow.verts = verts
  bp.narrow.norms = norms
  bp.narrow.cos = bp.cos
  bp.narrow.sin = bp.sin
  const markDirty = () => {
    bp.dirty = true
  }
  bp.unobserve.push(observe(world, onAdd(c.Shape), markDirty))
  bp.unobserve.push(observe(world, onRemove(c.Shape), markDirty))
  return bp
}

/**
 * 1. Motion class and flags from the tag queries (no per-body component lookups). Classes and
 * flags are per collider (shape); a compound's parts take their body's class and its sticky and
 * bullet flags, and carry their own sensor flag (components/shape.js).
 * @param {import('../world.js').PhysicsWorld} world @param {BroadPhase} bp
 */
export function classifyBodies(world, bp) {
  const { cls, flags } = bp
  const colliders = world.q.colliders.dense
  for (let i = 0; i < colliders.length; i++) {
    cls[colliders[i]] = STATIC
    flags[colliders[i]] = 0
  }
  const compounds = world.q.compounds.dense
  for (let i = 0; i < compounds.length; i++) {
    cls[compounds[i]] = STATIC
    flags[compounds[i]] = 0
  }
  markAll(cls, world.q.dynamic.dense, SLEEPING)
  markAll(cls, world.q.awake.dense, AWAKE)
  markMoving(cls, world.q.kinematic.dense, world.components)
  orAll(flags, world.q.sensors.dense, F_SENSOR)
  orAll(flags, world.q.sticky.dense, F_STICKY)
  orAll(flags, world.q.bullets.dense, F_BULLET)
  const parts = world.q.parts.dense
  const owner = world.components.Shape.body
  for (let i = 0; i < parts.length; i++) {
    const p = parts[i]
    const b = owner[p]
    cls[p] = cls[b]
    flags[p] |= flags[b] & (F_STICKY | F_BULLET)
  }
}

/**
 * 2. Transforms and swept AABBs. A sleeping body has not moved since it fell asleep: its
 * transform and box still hold.
 * @param {import('../world.js').PhysicsWorld} world @param {BroadPhase} bp @param {number} dt
 */
export function updateBoxes(world, bp, dt) {
  syncParts(world) // parts' poses and velocities from their bodies (src/compound-mass.js)
  const c = world.components
  const S = world.settings
  const px = c.Position.x,
    py = c.Position.y,
    ang = c.Angle.value
  const vx = c.Velocity.x,
    vy = c.Velocity.y,
    w = c.AngularVelocity.value
  const type = c.Shape.type,
    bound = c.Shape.boundRadius
  const rad = c.Circle.radius,
    pstart = c.Polygon.start,
    pcount = c.Polygon.count
  const k1x = c.Capsule.p1x,
    k1y = c.Capsule.p1y,
    k2x = c.Capsule.p2x,
    k2y = c.Capsule.p2y,
    krad = c.Capsule.radius
  const verts = world.shapes.verts
  const group = c.CollisionFilter.group
  const { aabb, fat, cos, sin, ext, cls, groupSeen } = bp
  const fatMargin = 0.1 * S.lengthUnit
  let refits = 0
  const colliders = world.q.colliders.dense
  const continuous = S.enableContinuous
  const halfSpec = 0.5 * S.speculativeDistance
  // With exact impacts a body struck within the step can leave faster than it came: an elastic
  // blow gives it at most twice the striker's speed (a light ball hit by a heavy one), so against
  // static and kinematic bodies every awake body is swept by twice the fastest speed in the
  // world, and the wall a struck body then reaches is still a candidate (a missed pair of two
  // moving bodies only overlaps, which the resolver undoes; a missed wall would let it through).
  let sweepAllMotion = 0
  if (bp.sweepAll && continuous) {
    const awake = world.q.awake.dense
    let v2 = 0
    for (let i = 0; i < awake.length; i++) {
      const e = awake[i]
      const s2 = vx[e] * vx[e] + vy[e] * vy[e]
      if (s2 > v2) v2 = s2
    }
    sweepAllMotion = 2 * Math.sqrt(v2) * dt
  }
  bp.wallSweep = sweepAllMotion
  for (let i = 0; i < colliders.length; i++) {
    const e = colliders[i]
    // the pair list leaves out the pairs of a shared negative group (rebuildPairs): a group
    // written since the list was built (the component array is the game's to write) builds it again
    if (group[e] !== groupSeen[e]) {
      groupSeen[e] = group[e]
      bp.dirty = true
    }
    const k = cls[e]
    if (k === SLEEPING) {
      ext[e] = 0 // at rest: it does not move this step (unless woken, and then from rest)
      continue
    }
    const t = type[e]
    // a disc needs no rotation for its box or its contacts: skip the trigonometry
    let cs = 1
    let sn = 0
    if (t !== SHAPE_CIRCLE) {
      cs = Math.cos(ang[e])
      sn = Math.sin(ang[e])
      cos[e] = cs
      sin[e] = sn
    }
    const x = px[e],
      y = py[e]
    let m = 0
    if (continuous && (k === KINEMATIC || k === AWAKE))
      m = (Math.sqrt(vx[e] * vx[e] + vy[e] * vy[e]) + Math.abs(w[e]) * bound[e]) * dt
    ext[e] = m
    const o = 4 * e
    if (t === SHAPE_CIRCLE) circleAABB(x, y, rad[e], aabb, o)
    else if (t === SHAPE_POLYGON) polygonAABB(x, y, cs, sn, verts, pstart[e], pcount[e], aabb, o)
    else capsuleAABB(x, y, cs, sn, k1x[e], k1y[e], k2x[e], k2y[e], krad[e], aabb, o)
    // sweep the box along the motion (conservatively: by the full motion in every direction)
    const g = halfSpec + (m > sweepAllMotion || k === STATIC ? m : sweepAllMotion)
    const x0 = (aabb[o] -= g),
      y0 = (aabb[o + 1] -= g),
      x1 = (aabb[o + 2] += g),
      y1 = (aabb[o + 3] += g)
    // the fat box holds while it encloses the swept box; else refit it with a margin of a tenth
    // of the length unit (Box2D's 10 cm), at most half the body's size
    if (x0 < fat[o] || y0 < fat[o + 1] || x1 > fat[o + 2] || y1 > fat[o + 3]) {
      const mg = k === STATIC ? 0 : fatMargin < 0.5 * bound[e] ? fatMargin : 0.5 * bound[e]
      fat[o] = x0 - mg
      fat[o + 1] = y0 - mg
      fat[o + 2] = x1 + mg
      fat[o + 3] = y1 + mg
      bp.moved[e] = 1
      bp.movedList[refits++] = e
    }
  }
  bp.refits = refits
}

/**
 * 3. Broad phase: candidate pairs into bp.pairs (grown when full).
 * @param {import('../world.js').PhysicsWorld} world @param {BroadPhase} bp
 * @returns {number} pair count
 */
export function findPairs(world, bp) {
  const colliders = world.q.colliders.dense
  const { aabb, cls } = bp
  let np
  if (world.settings.broadphase === 'grid') {
    const cell = gridCell(world, bp.aabb)
    const grid = (bp.grid ??= createGridScratch(world.settings.capacity))
    const group = world.components.CollisionFilter.group
    np = gridPairs(colliders, aabb, cls, cell, grid, bp.pairs, false, group)
    while (np < 0) {
      bp.pairs = new Int32Array(bp.pairs.length * 2)
      np = gridPairs(colliders, aabb, cls, cell, grid, bp.pairs, false, group)
    }
    // the grid keeps no pair list: no memos
    if (bp.pairSlot.length < np) bp.pairSlot = new Int32Array(bp.pairs.length >> 1)
    bp.pairSlot.fill(-1, 0, np)
    return np
  }
  chooseSweepAxis(bp, colliders)
  const axis = bp.axis
  fitMemo(bp) // the pair list may have been replaced by a larger one (a restored snapshot's)
  const fat = bp.fat
  if (bp.dirty || bp.count !== colliders.length) resortColliders(bp, colliders, axis)
  if (bp.allCount < 0 || bp.refits > 0) {
    // insertion sort from last step's order: nearly sorted, so close to linear
    sortByMin(bp.order, bp.count, fat, axis)
    let na = -1
    if (bp.allCount >= 0 && 8 * bp.refits < bp.count) na = repairPairs(bp, axis, world)
    if (na < 0) {
      // many moved (or the first sweep): build the list again
      na = rebuildPairs(world, bp, axis)
      // a new list: no pair has a memo yet
      fitMemo(bp)
      bp.allMemo.fill(-1, 0, 2 * na)
    }
    bp.allCount = na
  }
  for (let i = 0; i < bp.refits; i++) bp.moved[bp.movedList[i]] = 0
  // no fat box moved: the pair set is last step's; only the motion classes are new
  if (bp.pairSlot.length < bp.pairs.length >> 1) bp.pairSlot = new Int32Array(bp.pairs.length >> 1)
  const S = world.settings
  np = filterPairs(bp.all, bp.allCount, cls, aabb, S, bp.allMemo, world.stepCount, bp.pairs, bp.pairSlot)
  while (np < 0) {
    bp.pairs = new Int32Array(bp.pairs.length * 2)
    bp.pairSlot = new Int32Array(bp.pairs.length >> 1)
    np = filterPairs(bp.all, bp.allCount, cls, aabb, S, bp.allMemo, world.stepCount, bp.pairs, bp.pairSlot)
  }
  return np
}

/** Colliders from which a full rebuild may use the grid, and the mean sweep visits above which it
 * does. Measured on the joint grid (10,000 bodies, 3.8 pairs a body): the grid and the reordering
 * cost about 325 ns a body, a sweep visit about 3.8 ns, so the grid pays from about 85 visits a
 * body (the joint grid: 130); at 32, settled rain 4000 swept along x (about 50 visits) took the
 * grid and its late steps got slower. */
const GRID_MIN_COLLIDERS = 1024,
  GRID_VISITS = 96

/**
 * Every fat-overlapping pair, from scratch, into bp.all (grown when full): by the sweep, or, when
 * the sweep would visit more than GRID_VISITS candidates a collider (a square net, a wide pile
 * swept along its height), on a uniform grid of the fat boxes. Both give the same set of pairs;
 * the order differs (sweep order or cell order), and the choice depends only on the boxes and
 * the sweep order, so a restored world chooses alike.
 * @param {import('../world.js').PhysicsWorld} world @param {BroadPhase} bp @param {number} axis
 * @returns {number}
 */
function rebuildPairs(world, bp, axis) {
  const n = bp.count
  const fat = bp.fat
  // shapes that share a negative group never collide: their pairs are left out of the list (a
  // net or a ragdoll whose parts share one would carry every pair of neighbours; updateBoxes
  // rebuilds the list when a group changes)
  const group = world.components.CollisionFilter.group
  if (n >= GRID_MIN_COLLIDERS && sweepVisits(bp.order, n, fat, axis, 64) > GRID_VISITS) {
    const colliders = world.q.colliders.dense
    const cell = gridCell(world, fat)
    const grid = (bp.grid ??= createGridScratch(world.settings.capacity))
    let na = gridPairs(colliders, fat, bp.cls, cell, grid, bp.all, true, group)
    while (na < 0) {
      bp.all = new Int32Array(bp.all.length * 2)
      na = gridPairs(colliders, fat, bp.cls, cell, grid, bp.all, true, group)
    }
    const { order, pos } = bp
    for (let i = 0; i < n; i++) pos[order[i]] = i
    if (bp.allTmp.length < 2 * na) bp.allTmp = new Int32Array(bp.all.length)
    toSweepOrder(bp.all, na, order, pos, n, bp.sweepStarts, bp.allTmp)
    return na
  }
  let na = sweepAllPairs(bp.order, n, fat, bp.all, axis, bp.sweepBoxes, group)
  while (na < 0) {
    bp.all = new Int32Array(bp.all.length * 2)
    na = sweepAllPairs(bp.order, n, fat, bp.all, axis, bp.sweepBoxes, group)
  }
  return na
}

/**
 * The sweep order from scratch (the collider set changed): by the fat boxes' minimum along the
 * axis, ties by id. On its own, as its comparator closes over the boxes and the axis: in
 * findPairs that closure's variables would be allocated on every call, taken or not.
 * @param {BroadPhase} bp @param {readonly number[]} colliders @param {number} axis
 */
function resortColliders(bp, colliders, axis) {
  const fat = bp.fat
  const ids = Int32Array.from(colliders).sort((p, q) => fat[4 * p + axis] - fat[4 * q + axis] || p - q)
  bp.order.set(ids)
  bp.count = ids.length
  bp.dirty = false
  bp.allCount = -1
}

/**
 * Grow the pair memo (BroadPhase.allMemo) to the pair list's length; new entries hold no memo.
 * @param {BroadPhase} bp
 */
function fitMemo(bp) {
  if (bp.allMemo.length < bp.all.length) bp.allMemo = new Int32Array(bp.all.length).fill(-1)
}

/**
 * The pair list after a few refits (fewer than 1 in 8 colliders): see updatePairs. Returns −1
 * when the list would overflow (the caller then sweeps from scratch into a grown list).
 * @param {BroadPhase} bp @param {number} axis @param {import('../world.js').PhysicsWorld} world
 * @returns {number}
 */
function repairPairs(bp, axis, world) {
  const { order, pos, fat, cls, statics } = bp
  // room for every pair's key and memo, should every pair be dropped
  bp.dropped = resetPairTable(bp.dropped, bp.allCount)
  if (bp.droppedMemo.length < 2 * bp.allCount) bp.droppedMemo = new Int32Array(bp.allMemo.length)
  const n = bp.count
  let ns = 0,
    reach = 0
  for (let i = 0; i < n; i++) {
    const e = order[i]
    pos[e] = i
    if (cls[e] === STATIC) statics[ns++] = e
    else {
      const ext = fat[4 * e + 2 + axis] - fat[4 * e + axis]
      if (ext > reach) reach = ext
    }
  }
  const na = updatePairs(
    bp.all,
    bp.allCount,
    order,
    pos,
    n,
    fat,
    bp.moved,
    bp.movedList,
    bp.refits,
    cls,
    statics,
    ns,
    reach,
    axis,
    bp.allMemo,
    bp.dropped,
    bp.droppedMemo,
    world.settings.capacity,
    world.stepCount,
    world.components.CollisionFilter.group,
  )
  if (na < 0) bp.all = new Int32Array(bp.all.length * 2)
  return na
}

/**
 * Grid cell size: the setting, or twice the mean box (in `aabb`) of the dynamic bodies.
 * @param {import('../world.js').PhysicsWorld} world @param {Float64Array} aabb
 */
function gridCell(world, aabb) {
  const cell = world.settings.gridCellSize
  if (cell > 0) return cell
  const dyn = world.q.dynamic.dense
  let sum = 0
  for (let i = 0; i < dyn.length; i++) {
    const o = 4 * dyn[i]
    sum += Math.max(aabb[o + 2] - aabb[o], aabb[o + 3] - aabb[o + 1])
  }
  return dyn.length ? (2 * sum) / dyn.length : 1
}

/**
 * Sweep along the axis the boxes spread over most; switch only when the other axis spreads
 * 1.5× more, so the order stays coherent from step to step.
 * @param {BroadPhase} bp @param {readonly number[]} colliders
 */
function chooseSweepAxis(bp, colliders) {
  const aabb = bp.aabb
  let sx = 0,
    sy = 0,
    sxx = 0,
    syy = 0
  for (let i = 0; i < colliders.length; i++) {
    const o = 4 * colliders[i]
    const cx = aabb[o] + aabb[o + 2],
      cy = aabb[o + 1] + aabb[o + 3]
    sx += cx
    sy += cy
    sxx += cx * cx
    syy += cy * cy
  }
  const nc = colliders.length || 1
  const mx = sx / nc,
    my = sy / nc
  const varX = sxx / nc - mx * mx,
    varY = syy / nc - my * my
  const other = 1 - bp.axis
  if ((other === 1 ? varY : varX) > 1.5 * (other === 1 ? varX : varY)) {
    bp.axis = other
    bp.dirty = true
  }
}

/** @param {Uint8Array} arr @param {ArrayLike<number>} ids @param {number} v */
function markAll(arr, ids, v) {
  for (let i = 0; i < ids.length; i++) arr[ids[i]] = v
}

/**
 * Kinematic bodies that move this step are KINEMATIC; one standing still (zero velocity and spin)
 * is, for detection, a static body: its pairs with sleeping bodies are not tested and their
 * manifolds are kept with the sleeping ones (carrySleepingContacts). A crate resting on a lift
 * that stands still then sleeps once and stays asleep; tested as a kinematic pair it was woken
 * by its own resting overlap every time it fell asleep (19 times in 10 s). When the lift moves
 * again it is KINEMATIC, the pair is tested, and the crate wakes before the lift reaches it.
 * @param {Uint8Array} cls @param {ArrayLike<number>} ids
 * @param {import('../world.js').PhysicsWorld['components']} c
 */
function markMoving(cls, ids, c) {
  const vx = c.Velocity.x,
    vy = c.Velocity.y,
    w = c.AngularVelocity.value
  for (let i = 0; i < ids.length; i++) {
    const e = ids[i]
    cls[e] = vx[e] !== 0 || vy[e] !== 0 || w[e] !== 0 ? KINEMATIC : STATIC
  }
}

/** @param {Uint8Array} arr @param {ArrayLike<number>} ids @param {number} bit */
function orAll(arr, ids, bit) {
  for (let i = 0; i < ids.length; i++) arr[ids[i]] |= bit
}
