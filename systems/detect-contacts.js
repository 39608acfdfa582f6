import { observe, onAdd, onRemove } from 'bitecs'
import { SHAPE_CIRCLE, SHAPE_POLYGON } from '../components/shape.js'
import { wakeBody } from '../src/body.js'
import { syncParts } from '../src/compound.js'
import { createGridScratch, gridPairs } from '../src/collision/broadphase-grid.js'
import {
  filterPairs,
  sortByMin,
  sweepAllPairs,
  sweepVisits,
  toSweepOrder,
  updatePairs,
} from '../src/collision/broadphase-sap.js'
import {
  copyKept,
  copyManifold,
  createContactStore,
  growContactStore,
  pairKey,
} from '../src/collision/contact-store.js'
import {
  clearEvents,
  createSensorState,
  flushPendingEvents,
  sensorEnds,
  sensorOverlap,
} from '../src/collision/events.js'
import { circleCircle, collidePair, collideShapes } from '../src/collision/narrowphase.js'
import { createPairTable, pairTableGet, pairTableSet, resetPairTable } from '../src/collision/pair-table.js'
import { capsuleAABB, circleAABB, polygonAABB } from '../src/collide/aabb.js'
import {
  createManifold,
  createPairBlock,
  K_MARGIN,
  M_COUNT,
  M_NX,
  M_NY,
  M_POINT_STRIDE,
  M_POINTS,
  P_AAX,
  P_AAY,
  P_ABX,
  P_ABY,
  P_ID,
  P_SEP,
} from '../src/collide/manifold.js'
import { broadPhaseState } from '../src/collision/broadphase-state.js'
import { defineSystem, Phase } from '../src/pipeline.js'

/**
 * Collision detection, once per step (not per substep), in five phases:
 *   1. classifyBodies  motion class (static / kinematic / awake / sleeping) and flags per collider
 *   2. updateBoxes     transforms and swept AABBs
 *   3. findPairs       broad phase: sort-and-sweep along the axis of largest spread, or a grid
 *   4. matchPrevious   swap the contact buffers; index last step's manifolds by pair key
 *   5. narrowPhase     layer / group / joint filters → kernels → manifolds in world.contacts,
 *                      warm-start impulses carried over by pair key + feature id, sensor overlaps,
 *                      sleeping islands woken by touching bodies
 * Contact begin/end events are raised after the solve (src/collision/events.js), sensor events here.
 *
 * Speculative contacts double as continuous collision: each moving body's AABB is swept by its
 * motion over the step, ext = (|v| + |ω|·boundRadius)·dt, and a pair's contact margin is the
 * speculative distance plus that motion. A speculative point (separation s > 0) lets the solver
 * close at most s in the step, so a fast body stops at the surface instead of tunnelling.
 * Against static and kinematic geometry, and for Bullet bodies, the whole motion is covered;
 * between two ordinary dynamic bodies it is capped at half the smaller body's size, which
 * bounds "ghost" contacts between fast neighbours (Box2D's rule: bullets pay for full CCD).
 *
 * Reads Position, Angle, Velocity, AngularVelocity, Shape, Circle, Polygon, Capsule, Material,
 * CollisionFilter, Sensor, Sticky, Sleeping; writes world.contacts, world.events (sensor lists),
 * world.broadphase.
 */
export const detectContacts = defineSystem({
  name: 'detectContacts',
  phase: Phase.Detect,
  provides: ['contacts', 'events'],
  state: broadPhaseState, // what snapshots keep of the broad phase (src/collision/broadphase-state.js)
  setup(world) {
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
      woke: 0,
      reused: 0,
      reusePose: new Float64Array(9),
      // an exact impact resolver in the pipeline takes every pair that may meet this step as a
      // candidate (its times of impact are exact, so a wide margin makes no ghost contacts)
      sweepAll: world.pipeline?.systems.some((s) => s.provides.includes('exactImpacts')) ?? false,
      wallSweep: 0,
      grid: null,
      manifold: createManifold(),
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
    world.broadphase = bp
  },
  teardown(world) {
    if (world.broadphase) for (const u of world.broadphase.unobserve) u()
  },
  run(world, dt) {
    const bp = /** @type {BroadPhase} */ (world.broadphase)
    classifyBodies(world, bp)
    updateBoxes(world, bp, dt)
    bp.pairCount = findPairs(world, bp)
    const cur = matchPrevious(world, bp)
    const filled = narrowPhase(world, bp, cur)
    bp.memoStore = filled
    bp.memoCount = filled.count
    sensorEnds(
      bp.sensors,
      /** @type {import('../src/collision/events.js').Events} */ (world.events),
      world.stepCount,
      bp.cls,
      world.components.Shape.body,
    )
    world.contactsPrev = world.contacts
    world.contacts = filled
  },
})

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
 * @property {import('../src/collision/pair-table.js').PairTable} dropped  scratch: the keys of the
 *   pairs a repair dropped (updatePairs), to give the ones it adds back their memos
 * @property {Int32Array} droppedMemo  scratch: those pairs' memos, two ints each
 * @property {Int32Array} groupSeen  each collider's CollisionFilter.group when the pair list was
 *   last checked against it (a change rebuilds the list, which leaves out shared negative groups)
 * @property {import('../src/collision/contact-store.js').ContactStore | null} memoStore  the store
 *   the narrow phase last wrote, and its count then (memoCount): a "none" memo holds only for it
 * @property {number} memoCount
 * @property {number} count        colliders in `order`
 * @property {number} axis         sweep axis: 0 = x, 1 = y
 * @property {boolean} dirty       the collider set changed: re-sort from scratch
 * @property {Int32Array} pairs    candidate pairs (a, b) of this step
 * @property {Int32Array} pairSlot each candidate pair's index in `all` (sort and sweep), −1 (grid)
 * @property {number} pairCount
 * @property {Int32Array} carry    scratch: last step's manifolds kept for bodies that sleep this step
 * @property {number} woke         sleeping bodies woken by this step's narrow phase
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
 * @property {import('../src/collision/pair-table.js').PairTable} table  last step's pair key → manifold
 * @property {boolean} tableFilled  `table` holds this step's previous store (filled on first need)
 * @property {import('../src/collision/events.js').SensorState} sensors
 * @property {import('../src/collision/narrowphase.js').NarrowContext} narrow  what the kernels read
 * @property {(() => void)[]} unobserve
 */

/** Motion classes (BroadPhase.cls). */
const STATIC = 0,
  KINEMATIC = 1,
  AWAKE = 2,
  SLEEPING = 3
/** BroadPhase.flags bits. */
const F_SENSOR = 1,
  F_STICKY = 2,
  F_BULLET = 4

/**
 * 1. Motion class and flags from the tag queries (no per-body component lookups). Classes and
 * flags are per collider (shape); a compound's parts take their body's class and its sticky and
 * bullet flags, and carry their own sensor flag (components/shape.js).
 * @param {import('../src/world.js').PhysicsWorld} world @param {BroadPhase} bp
 */
function classifyBodies(world, bp) {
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
  markAll(cls, world.q.kinematic.dense, KINEMATIC)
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
 * @param {import('../src/world.js').PhysicsWorld} world @param {BroadPhase} bp @param {number} dt
 */
function updateBoxes(world, bp, dt) {
  syncParts(world) // parts' poses and velocities from their bodies (src/compound.js)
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
 * @param {import('../src/world.js').PhysicsWorld} world @param {BroadPhase} bp
 * @returns {number} pair count
 */
function findPairs(world, bp) {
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
 * @param {import('../src/world.js').PhysicsWorld} world @param {BroadPhase} bp @param {number} axis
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
 * @param {BroadPhase} bp @param {number} axis @param {import('../src/world.js').PhysicsWorld} world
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
 * @param {import('../src/world.js').PhysicsWorld} world @param {Float64Array} aabb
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

/**
 * 4. Take the spare contact buffer for this step; clear the event lists. Last step's manifolds
 * are found by pair key (prevIndex; their `matched` flags are set by the narrow phase).
 * @param {import('../src/world.js').PhysicsWorld} world @param {BroadPhase} bp
 * @returns {import('../src/collision/contact-store.js').ContactStore}
 */
function matchPrevious(world, bp) {
  const prev = /** @type {import('../src/collision/contact-store.js').ContactStore} */ (world.contacts)
  let cur = /** @type {import('../src/collision/contact-store.js').ContactStore} */ (world.contactsPrev)
  if (cur.capacity < prev.capacity) cur = createContactStore(prev.capacity)
  bp.tableFilled = false // filled on the narrow phase's first miss (prevIndex)
  prev.matched.fill(0, 0, prev.count)
  const ev = /** @type {import('../src/collision/events.js').Events} */ (world.events)
  clearEvents(ev)
  flushPendingEvents(ev, world.pendingEvents) // ends of pairs whose body was removed
  return cur
}

/**
 * Index last step's manifolds by pair key (bp.table), on the narrow phase's first miss of a step
 * (a settled scene, whose manifolds come in last step's order, never needs it).
 * @param {BroadPhase} bp
 * @param {import('../src/collision/contact-store.js').ContactStore} prev
 */
function fillPrevTable(bp, prev) {
  const table = (bp.table = resetPairTable(bp.table, prev.count))
  indexKeys(table, prev.key, prev.count)
  bp.tableFilled = true
}

/**
 * fillPrevTable's loop, alone in its function (docs/architecture.md, "Hot loops").
 * @param {import('../src/collision/pair-table.js').PairTable} table @param {Float64Array} keys @param {number} n
 */
function indexKeys(table, keys, n) {
  for (let i = 0; i < n; i++) pairTableSet(table, keys[i], i)
}

/**
 * 5. Narrow phase over the candidate pairs: filters, kernels, manifolds with warm-start
 * impulses, sensor overlaps, waking.
 * @param {import('../src/world.js').PhysicsWorld} world @param {BroadPhase} bp
 * @param {import('../src/collision/contact-store.js').ContactStore} cur
 * @returns {import('../src/collision/contact-store.js').ContactStore} the filled store (a larger one
 *   when this step has more manifolds than the buffer held)
 */
function narrowPhase(world, bp, cur) {
  const c = world.components
  const S = world.settings
  const cap = S.capacity
  const px = c.Position.x,
    py = c.Position.y
  const vx = c.Velocity.x,
    vy = c.Velocity.y,
    w = c.AngularVelocity.value
  const type = c.Shape.type,
    bound = c.Shape.boundRadius
  const owner = c.Shape.body
  const layer = c.CollisionFilter.layer,
    mask = c.CollisionFilter.mask,
    group = c.CollisionFilter.group
  const fr = c.Material.friction,
    rest = c.Material.restitution,
    rthr = c.Material.restitutionThreshold
  const { cls, flags, ext } = bp
  const narrow = bp.narrow
  // the vertex pool may have been replaced by a larger one at spawn time
  narrow.verts = world.shapes.verts
  narrow.norms = world.shapes.norms
  const prev = /** @type {import('../src/collision/contact-store.js').ContactStore} */ (world.contacts)
  const ev = /** @type {import('../src/collision/events.js').Events} */ (world.events)
  const noCollide = world.noCollide
  const hasNoCollide = noCollide.size > 0
  const frMix = S.frictionMixing,
    reMix = S.restitutionMixing
  const out = bp.manifold
  const pairs = bp.pairs
  const np = bp.pairCount
  const stepNo = world.stepCount
  const awake = world.q.awake
  const preSolve = world.pipeline ? world.pipeline.hooks.preSolve : NO_HOOKS
  const cosA = bp.cos,
    sinA = bp.sin
  const T = bp.reusePose
  const slots = bp.pairSlot,
    memo = bp.allMemo
  // a "no manifold" memo from last step holds while the store is the one it was written for
  const memoOk = bp.memoStore === prev && bp.memoCount === prev.count
  bp.woke = 0
  bp.reused = 0
  let count = 0
  let guess = 0
  for (let p = 0; p < np; p++) {
    // settings that are doubles are read in the loop: read before it, in code that runs once a
    // step (and, when no pair is left, never reaches the loop that gets it compiled), the
    // interpreter boxes them (docs/architecture.md, "Hot loops")
    const spec = S.speculativeDistance,
      reuse = S.manifoldReuse
    let a = pairs[2 * p],
      b = pairs[2 * p + 1]
    // this pair's memo (allMemo): read, then restarted for this step (no manifold until one is made)
    const slot = slots[p]
    let memoIndex = -1,
      memoNone = false
    if (slot >= 0) {
      memoIndex = memo[2 * slot]
      memoNone = memoOk && memoIndex < 0 && memo[2 * slot + 1] === stepNo - 1
      memo[2 * slot] = -1
      memo[2 * slot + 1] = stepNo
    }
    // shapes of one body never collide (a compound's parts; a and b are shapes, ba and bb bodies)
    let ba = owner[a],
      bb = owner[b]
    if (ba === bb) continue
    // filters: layers/masks, then groups (shared positive group always collides, negative never)
    const ga = group[a]
    if (ga !== 0 && ga === group[b]) {
      if (ga < 0) continue
    } else if ((layer[a] & mask[b]) === 0 || (layer[b] & mask[a]) === 0) continue
    // canonical order: the kernel's shape A has the higher type (capsule > polygon > circle),
    // ties by id, so a pair keeps its key and its normal direction from step to step
    if (type[a] < type[b] || (type[a] === type[b] && a > b)) {
      const t = a
      a = b
      b = t
      const tb = ba
      ba = bb
      bb = tb
    }
    // manifolds are keyed by shape pair; joints' no-collide pairs name bodies
    const key = pairKey(a, b, cap)
    if (hasNoCollide && noCollide.has(ba === a && bb === b ? key : pairKey(ba, bb, cap))) continue
    const ca = cls[a],
      cb = cls[b]
    const fa = flags[a],
      fb = flags[b]
    // sensors sweep the whole motion too: a sensor pair makes no contact, so it costs no ghosts
    const fullSweep = ca < AWAKE || cb < AWAKE || ((fa | fb) & (F_BULLET | F_SENSOR)) !== 0 || bp.sweepAll
    let motion = ext[a] + ext[b]
    if (!fullSweep) motion = Math.min(motion, 0.5 * Math.min(bound[a], bound[b]))
    else if (bp.wallSweep > 0 && (ca < AWAKE || cb < AWAKE)) motion = Math.max(motion, bp.wallSweep)
    const margin = spec + motion
    narrow.block[K_MARGIN] = margin // the kernels (and sweptOverlap) read it there
    // last step's manifold of this pair: the memo's, if it is this pair's; none if the memo says
    // so; else (the broad phase keeps its list, so the pairs come in last step's order) the one
    // after the last found, and only then the key table
    let pi = memoIndex >= 0 && memoIndex < prev.count ? memoIndex : guess
    if (memoNone) pi = -1
    else if (!(pi < prev.count && prev.shapeA[pi] === a && prev.shapeB[pi] === b)) {
      if (!bp.tableFilled) fillPrevTable(bp, prev)
      pi = pairTableGet(bp.table, key)
    }
    if (pi >= 0) guess = pi + 1
    // Manifold reuse (docs/architecture.md): a pair without a disc keeps its kernel output in
    // the shapes' frames; while B's pose in A's frame stays within `reuse` of the pose the kernel
    // ran at, the manifold is rebuilt from it (the separations corrected for the small motion)
    const cacheable = reuse > 0 && type[b] !== SHAPE_CIRCLE
    let pc = -1
    if (cacheable) {
      const ca_ = cosA[a],
        sa_ = sinA[a],
        cb_ = cosA[b],
        sb_ = sinA[b]
      const dx = px[b] - px[a],
        dy = py[b] - py[a]
      // B's centre in A's frame, and B's rotation relative to A
      const tx = ca_ * dx + sa_ * dy,
        ty = ca_ * dy - sa_ * dx
      const rc = ca_ * cb_ + sa_ * sb_,
        rs = ca_ * sb_ - sa_ * cb_
      T[0] = ca_
      T[1] = sa_
      T[2] = cb_
      T[3] = sb_
      T[4] = tx
      T[5] = ty
      T[6] = rc
      T[7] = rs
      T[8] = margin
      const kept = pi >= 0 ? prev.reuseCount[pi] : 0
      if (kept > 0) {
        // how far B's points moved in A's frame since the kernel ran: translation + rotation ×
        // B's size (the cosine test rejects a half turn, whose sine is small too)
        const c0 = prev.reuseC[pi],
          s0 = prev.reuseS[pi]
        const dtx = tx - prev.reuseTx[pi],
          dty = ty - prev.reuseTy[pi]
        const moved = Math.abs(dtx) + Math.abs(dty) + Math.abs(rs * c0 - rc * s0) * bound[b]
        // a point the kernel left out (beyond its margin) can enter only if the kept manifold has
        // room for it and the margin grew past the kernel's by more than the motion allows
        if (rc * c0 + rs * s0 > 0 && moved <= reuse && (kept === 2 || margin + moved <= prev.reuseMargin[pi]))
          pc = rebuildManifold(prev, pi, kept, T, out)
      }
    }
    const rebuilt = pc >= 0
    if (rebuilt) bp.reused++
    else {
      pc =
        type[a] === SHAPE_CIRCLE
          ? circleCircle(narrow, a, b, out)
          : collideShapes(narrow, a, b, type[a], type[b], out)
    }
    if (((fa | fb) & F_SENSOR) !== 0) {
      if (pc > 0 && sweptOverlap(world, bp, a, b, pc)) {
        const aIsSensor = (fa & F_SENSOR) !== 0
        sensorOverlap(bp.sensors, ev, key, aIsSensor ? a : b, aIsSensor ? b : a, stepNo, owner)
      }
      continue
    }
    if (pc === 0) continue
    // the game's pre-solve filters (one-way platforms): a disabled contact does not exist this step
    if (preSolve.length > 0 && !allowContact(world, preSolve, ba, bb, a, b, out, pc)) continue
    if (count === cur.capacity) cur = growContactStore(cur, 2 * cur.capacity)
    const i = count++
    if (slot >= 0) memo[2 * slot] = i
    const nx = out[M_NX],
      ny = out[M_NY]
    cur.bodyA[i] = ba
    cur.bodyB[i] = bb
    cur.shapeA[i] = a
    cur.shapeB[i] = b
    cur.normalX[i] = nx
    cur.normalY[i] = ny
    cur.pointCount[i] = pc
    if (!cacheable) {
      cur.reuseCount[i] = 0
      cur.reuseStamp[i] = -1 // nothing kept (defensive: no kept output carries a negative stamp)
    } else if (rebuilt) {
      // kept as the kernel gave it, at its pose; a settled pile's slot in this buffer (written two
      // steps ago for the same pair) usually holds that very output already (reuseStamp)
      if (!(cur.reuseStamp[i] === prev.reuseStamp[pi] && cur.key[i] === key)) copyKept(prev, pi, cur, i)
    } else keepKernelOutput(cur, i, pc, T, out, stepNo + 1)
    cur.key[i] = key
    // a disc's surface point does not turn with it only when the disc is centred on its body
    cur.round[i] =
      (type[a] === SHAPE_CIRCLE && ba === a ? 1 : 0) | (type[b] === SHAPE_CIRCLE && bb === b ? 2 : 0)
    // a part's anchors are shifted from its centre to its body's centre of mass (0 for own shapes)
    const sax = ba === a ? 0 : px[a] - px[ba],
      say = ba === a ? 0 : py[a] - py[ba]
    const sbx = bb === b ? 0 : px[b] - px[bb],
      sby = bb === b ? 0 : py[b] - py[bb]
    const shifted = ba !== a || bb !== b
    writeMixed(cur, i, frMix, reMix, fr, rest, a, b)
    // the more bouncy-prone body decides: a bouncy ground (threshold 0) bounces slow balls
    cur.restitutionThreshold[i] = rthr[a] < rthr[b] ? rthr[a] : rthr[b]
    let minSep = Infinity
    for (let j = 0; j < pc; j++) {
      const base = M_POINTS + M_POINT_STRIDE * j
      const k = 2 * i + j
      const s = out[base + P_SEP]
      // Anchors: the kernels give the midpoint between the surfaces. For a speculative point
      // (a gap, s > 0) each body gets its own surface point instead, so the velocity constraint
      // acts where the surfaces will meet: a midpoint metres away from a small fast body would
      // let spin, not stopping, satisfy the constraint (a bullet grazing a wall would tunnel).
      const hs = s > 0 ? 0.5 * s : 0
      const rax = out[base + P_AAX] - hs * nx
      const ray = out[base + P_AAY] - hs * ny
      const rbx = out[base + P_ABX] + hs * nx
      const rby = out[base + P_ABY] + hs * ny
      if (shifted) {
        cur.anchorAx[k] = rax + sax
        cur.anchorAy[k] = ray + say
        cur.anchorBx[k] = rbx + sbx
        cur.anchorBy[k] = rby + sby
      } else {
        cur.anchorAx[k] = rax
        cur.anchorAy[k] = ray
        cur.anchorBx[k] = rbx
        cur.anchorBy[k] = rby
      }
      cur.separation[k] = s
      if (s < minSep) minSep = s
      cur.id[k] = out[base + P_ID]
      cur.normalImpulse[k] = 0
      cur.tangentImpulse[k] = 0
      cur.stepImpulse[k] = 0
      // relative normal velocity at the start of the step (restitution uses it); a part's slots
      // hold the velocity of its centre, which the unshifted anchors are measured from
      const dvx = vx[b] - w[b] * rby - vx[a] + w[a] * ray
      const dvy = vy[b] + w[b] * rbx - vy[a] - w[a] * rax
      cur.relativeVelocity[k] = dvx * nx + dvy * ny
    }
    if (pc === 1) {
      // the unused slot holds no stale point (the store's content is then a function of the
      // state alone, as a restored snapshot's is)
      const k = 2 * i + 1
      cur.anchorAx[k] = cur.anchorAy[k] = cur.anchorBx[k] = cur.anchorBy[k] = 0
      cur.separation[k] = cur.normalImpulse[k] = cur.tangentImpulse[k] = cur.stepImpulse[k] = 0
      cur.relativeVelocity[k] = 0
      cur.id[k] = 0
    }
    let wasTouching = 0
    if (pi >= 0) {
      prev.matched[pi] = 1
      wasTouching = prev.touching[pi]
      // warm start: carry impulses of points with the same feature id (the same slot first: a
      // persisting manifold nearly always keeps its points' order)
      const ppc = prev.pointCount[pi]
      for (let j = 0; j < pc; j++) {
        const k = 2 * i + j
        const id = cur.id[k]
        let kp = 2 * pi + j
        if (!(j < ppc && prev.id[kp] === id)) {
          kp = -1
          for (let q = 0; q < ppc; q++) {
            if (prev.id[2 * pi + q] === id) {
              kp = 2 * pi + q
              break
            }
          }
        }
        if (kp >= 0) {
          cur.normalImpulse[k] = prev.normalImpulse[kp]
          cur.tangentImpulse[k] = prev.tangentImpulse[kp]
        }
      }
    }
    // touching is decided after the solve (emitContactEvents: an impulse was needed, or the
    // shapes overlap); until then it holds this step's overlap test
    cur.wasTouching[i] = wasTouching
    cur.touching[i] = minSep < 0 ? 1 : 0
    cur.flags[i] = ((fa | fb) & F_STICKY) !== 0 ? 1 : 0
    // An awake or kinematic body that may reach a sleeping one this step wakes it (and its
    // island) now, before the solver is prepared: the margin test above already covers this
    // step's motion, so a fast body hitting a sleeping stack meets dynamic boxes, not a wall.
    // (Waking only below the speculative distance let the ball of the README bounce off a
    // stack of sleeping crates, which were solved as immovable for the step of the impact.)
    // A neighbour at rest does not reach it: it must move this step by more than the gap (else
    // a settled pile whose islands fell asleep one after the other woke each other for ever,
    // and rain 1000 never slept).
    if (ca === SLEEPING && cb !== STATIC && !awake.has(ba) && minSep < ext[b]) {
      wakeBody(world, ba)
      bp.woke++
    } else if (cb === SLEEPING && ca !== STATIC && !awake.has(bb) && minSep < ext[a]) {
      wakeBody(world, bb)
      bp.woke++
    }
  }
  cur.count = count
  return carrySleepingContacts(world, bp, prev, cur)
}

/**
 * Manifold reuse: rebuild kept manifold pi of `prev` into the kernel output `out` at the current
 * pose. The kept normal and contact points turn with their shapes; each separation is corrected by
 * how far B's point moved along the normal in A's frame since the kernel ran,
 * s = s₀ + n_A·(Δt + (R − R₀)·l_B), exact to first order in the motion (the solver measures its
 * substeps' separations the same way). −1 when a point has left the margin (collide again).
 * @param {import('../src/collision/contact-store.js').ContactStore} prev
 * @param {number} pi @param {number} kept point count
 * @param {Float64Array} T cos/sin of A and B, B's pose in A's frame, margin (BroadPhase.reusePose)
 * @param {Float64Array} out
 * @returns {number} point count, or −1
 */
function rebuildManifold(prev, pi, kept, T, out) {
  const cA = T[0],
    sA = T[1],
    cB = T[2],
    sB = T[3],
    margin = T[8]
  const dtx = T[4] - prev.reuseTx[pi],
    dty = T[5] - prev.reuseTy[pi],
    dc = T[6] - prev.reuseC[pi],
    ds = T[7] - prev.reuseS[pi]
  const nx = prev.reuseNx[pi],
    ny = prev.reuseNy[pi]
  for (let j = 0; j < kept; j++) {
    const k = 2 * pi + j
    const lBx = prev.reuseBx[k],
      lBy = prev.reuseBy[k]
    const mx = dtx + dc * lBx - ds * lBy,
      my = dty + ds * lBx + dc * lBy
    const sep = prev.reuseSep[k] + nx * mx + ny * my
    if (!(sep < margin)) return -1
    const lAx = prev.reuseAx[k],
      lAy = prev.reuseAy[k]
    const base = M_POINTS + M_POINT_STRIDE * j
    out[base + P_AAX] = cA * lAx - sA * lAy
    out[base + P_AAY] = sA * lAx + cA * lAy
    out[base + P_ABX] = cB * lBx - sB * lBy
    out[base + P_ABY] = sB * lBx + cB * lBy
    out[base + P_SEP] = sep
    out[base + P_ID] = prev.id[k]
  }
  out[M_NX] = cA * nx - sA * ny
  out[M_NY] = sA * nx + cA * ny
  out[M_COUNT] = kept
  return kept
}

/**
 * Manifold reuse: keep the kernel output `out` (pc points) in manifold i, in the shapes' frames,
 * with the pose and margin it was found at (T, as rebuildManifold reads it), stamped with the step
 * (ContactStore.reuseStamp).
 * @param {import('../src/collision/contact-store.js').ContactStore} cur
 * @param {number} i @param {number} pc @param {Float64Array} T @param {Float64Array} out
 * @param {number} stamp 1 + the step number
 */
function keepKernelOutput(cur, i, pc, T, out, stamp) {
  const cA = T[0],
    sA = T[1],
    cB = T[2],
    sB = T[3]
  cur.reuseCount[i] = pc
  cur.reuseStamp[i] = stamp
  cur.reuseTx[i] = T[4]
  cur.reuseTy[i] = T[5]
  cur.reuseC[i] = T[6]
  cur.reuseS[i] = T[7]
  cur.reuseMargin[i] = T[8]
  const nx = out[M_NX],
    ny = out[M_NY]
  cur.reuseNx[i] = cA * nx + sA * ny
  cur.reuseNy[i] = cA * ny - sA * nx
  for (let j = 0; j < 2; j++) {
    const k = 2 * i + j
    if (j >= pc) {
      // no stale point in the unused slot (a restored snapshot holds zeros there)
      cur.reuseAx[k] = cur.reuseAy[k] = cur.reuseBx[k] = cur.reuseBy[k] = cur.reuseSep[k] = 0
      continue
    }
    const base = M_POINTS + M_POINT_STRIDE * j
    const ax = out[base + P_AAX],
      ay = out[base + P_AAY],
      bx = out[base + P_ABX],
      by = out[base + P_ABY]
    cur.reuseAx[k] = cA * ax + sA * ay
    cur.reuseAy[k] = cA * ay - sA * ax
    cur.reuseBx[k] = cB * bx + sB * by
    cur.reuseBy[k] = cB * by - sB * bx
    cur.reuseSep[k] = out[base + P_SEP]
  }
}

/**
 * Keep last step's manifolds between bodies that were all asleep or static at classification
 * (the broad phase does not test those pairs): a sleeping body has not moved, so its manifolds,
 * impulses and touching state still hold (Box2D v3 likewise keeps a sleeping island's contacts
 * in its sleeping set). So sleep changes nothing about what touches what: falling asleep raises
 * no end event, waking no begin, and removing the ground under a sleeping pile finds the pile
 * through these contacts and wakes it. Kept manifolds whose island woke this step (a body of
 * theirs is awake now) are solved; the others go after them, at [awakeCount, count), and are
 * not solved. A kept manifold linking an awake body to a still-sleeping one wakes the latter.
 * @param {import('../src/world.js').PhysicsWorld} world @param {BroadPhase} bp
 * @param {import('../src/collision/contact-store.js').ContactStore} prev
 * @param {import('../src/collision/contact-store.js').ContactStore} cur
 * @returns {import('../src/collision/contact-store.js').ContactStore} cur, or a larger copy
 */
function carrySleepingContacts(world, bp, prev, cur) {
  const cls = bp.cls
  const awake = world.q.awake
  let n = 0
  for (let i = 0; i < prev.count; i++) {
    if (prev.matched[i]) continue
    const ka = cls[prev.bodyA[i]],
      kb = cls[prev.bodyB[i]]
    if ((ka !== SLEEPING && ka !== STATIC) || (kb !== SLEEPING && kb !== STATIC)) continue
    if (n === bp.carry.length) {
      const bigger = new Int32Array(2 * n)
      bigger.set(bp.carry)
      bp.carry = bigger
    }
    bp.carry[n++] = i
    prev.matched[i] = 1
  }
  if (n === 0) {
    cur.awakeCount = cur.count
    return cur
  }
  const carry = bp.carry
  let count = cur.count
  if (count + n > cur.capacity) cur = growContactStore(cur, Math.max(2 * cur.capacity, count + n))
  if (bp.woke === 0) {
    // nothing woke this step (the common case): every kept manifold stays asleep, unsolved
    cur.awakeCount = count
    for (let t = 0; t < n; t++) keepManifold(prev, carry[t], cur, count++)
    cur.count = count
    return cur
  }
  // wake across kept links until no kept manifold joins an awake body to a sleeping one
  // (islands wake whole, so this settles in one or two passes)
  for (let changed = true; changed; ) {
    changed = false
    for (let t = 0; t < n; t++) {
      const a = prev.bodyA[carry[t]],
        b = prev.bodyB[carry[t]]
      const aw = awake.has(a),
        bw = awake.has(b)
      if (aw && !bw && cls[b] === SLEEPING) {
        wakeBody(world, b)
        changed = true
      } else if (bw && !aw && cls[a] === SLEEPING) {
        wakeBody(world, a)
        changed = true
      }
    }
  }
  for (let pass = 0; pass < 2; pass++) {
    if (pass === 1) cur.awakeCount = count
    for (let t = 0; t < n; t++) {
      const i = carry[t]
      const live = awake.has(prev.bodyA[i]) || awake.has(prev.bodyB[i])
      if (live === (pass === 0)) keepManifold(prev, i, cur, count++)
    }
  }
  cur.count = count
  return cur
}

/**
 * Copy kept manifold i of last step to slot k of this step's store.
 * @param {import('../src/collision/contact-store.js').ContactStore} prev @param {number} i
 * @param {import('../src/collision/contact-store.js').ContactStore} cur @param {number} k
 */
function keepManifold(prev, i, cur, k) {
  copyManifold(prev, i, cur, k)
  // the pair was at rest: no approach speed, no restitution; touching stays as decided
  cur.wasTouching[k] = prev.touching[i]
  cur.matched[k] = 0
  cur.relativeVelocity[2 * k] = cur.relativeVelocity[2 * k + 1] = 0
  cur.maxNormalImpulse[2 * k] = cur.maxNormalImpulse[2 * k + 1] = 0
  cur.stepImpulse[2 * k] = cur.stepImpulse[2 * k + 1] = 0
}

/** @type {readonly NonNullable<import('../src/pipeline.js').Hooks['preSolve']>[]} */
const NO_HOOKS = Object.freeze([])

/**
 * Ask every preSolve hook (src/pipeline.js Hooks) whether the contact between bodies a and b
 * (shapes sa and sb) in `out` is kept.
 * @param {import('../src/world.js').PhysicsWorld} world
 * @param {readonly NonNullable<import('../src/pipeline.js').Hooks['preSolve']>[]} hooks
 * @param {number} a @param {number} b @param {number} sa @param {number} sb @param {Float64Array} out @param {number} pc
 */
function allowContact(world, hooks, a, b, sa, sb, out, pc) {
  const s = minSeparation(out, pc)
  for (let h = 0; h < hooks.length; h++) {
    const keep = hooks[h](world, a, b, out[M_NX], out[M_NY], s, sa, sb)
    if (keep === false) return false
    if (keep !== true)
      throw new Error(
        `detectContacts: a preSolve hook must return true (keep the contact) or false (disable it), got ${String(keep)} for bodies ${a} and ${b}`,
      )
  }
  return true
}

/** Sensor sweep: at most this many conservative-advancement iterations per pair and step. */
const SWEEP_ITERATIONS = 32

/**
 * Does body b (or a) overlap the other at some time of this step? Overlap now (s0 < 0), or
 * else conservative advancement along the relative translation d = (v_b − v_a)·dt, the same
 * motion the swept boxes and contact margins use: the gap s can close at most |d| per unit of
 * step time, so advancing t by s/|d| never steps over a touch (Mirtich's conservative
 * advancement, translation only: rotation during the step is not swept). A gap below a quarter
 * of the linear slop counts as touching. Without this a body faster than the sensor's width per
 * step passed through it between two detections and raised no event. The kernels read the
 * positions from Position, so b's position is moved for each probe and restored bit for bit.
 * @param {import('../src/world.js').PhysicsWorld} world @param {BroadPhase} bp
 * @param {number} a @param {number} b @param {number} pc the pair's point count in bp.manifold
 */
function sweptOverlap(world, bp, a, b, pc) {
  // the pair's margin is in the kernel block, its separations in the manifold (only integers and
  // references are passed: see writeMixed)
  const out = bp.manifold
  const margin = bp.narrow.block[K_MARGIN]
  const dt = world.settings.dt
  const s0 = minSeparation(out, pc)
  if (s0 < 0) return true
  const V = world.components.Velocity
  const dx = (V.x[b] - V.x[a]) * dt,
    dy = (V.y[b] - V.y[a]) * dt
  const len = Math.sqrt(dx * dx + dy * dy)
  if (!(len > 0)) return false
  const tol = 0.25 * world.settings.linearSlop
  const P = world.components.Position
  const type = world.components.Shape.type
  const x0 = P.x[b],
    y0 = P.y[b]
  let t = 0
  let s = s0
  let hit = false
  for (let it = 0; it < SWEEP_ITERATIONS; it++) {
    t += s / len
    if (t > 1) break
    P.x[b] = x0 + t * dx
    P.y[b] = y0 + t * dy
    const pc = collidePair(bp.narrow, a, b, type[a], type[b], margin, out)
    if (pc === 0) break // farther than the whole remaining motion
    s = minSeparation(out, pc)
    if (s < tol) {
      hit = true
      break
    }
  }
  P.x[b] = x0
  P.y[b] = y0
  return hit
}

/** @param {Uint8Array} arr @param {ArrayLike<number>} ids @param {number} v */
function markAll(arr, ids, v) {
  for (let i = 0; i < ids.length; i++) arr[ids[i]] = v
}

/** @param {Uint8Array} arr @param {ArrayLike<number>} ids @param {number} bit */
function orAll(arr, ids, bit) {
  for (let i = 0; i < ids.length; i++) arr[ids[i]] |= bit
}

/** @param {Float64Array} out @param {number} pc */
function minSeparation(out, pc) {
  const s0 = out[M_POINTS + P_SEP]
  return pc === 2 ? Math.min(s0, out[M_POINTS + M_POINT_STRIDE + P_SEP]) : s0
}

/**
 * Manifold i's friction and restitution from its two shapes' materials, by the world's mixing
 * rules (friction: sqrt(a·b) by default; restitution: the larger). Written into the store here,
 * not returned: a double crossing a call V8 does not inline is boxed, and in a large narrow phase
 * the inlining budget can run out (half the processes allocated 6.5 KB a step on a 300-contact
 * pile that way).
 * @param {import('../src/collision/contact-store.js').ContactStore} cur @param {number} i
 * @param {string} frRule @param {string} reRule
 * @param {Float64Array} fr Material.friction @param {Float64Array} rest Material.restitution
 * @param {number} a @param {number} b shapes
 */
function writeMixed(cur, i, frRule, reRule, fr, rest, a, b) {
  const fa = fr[a],
    fb = fr[b]
  cur.friction[i] =
    frRule === 'sqrt'
      ? Math.sqrt(fa * fb)
      : frRule === 'min'
        ? Math.min(fa, fb)
        : frRule === 'max'
          ? Math.max(fa, fb)
          : 0.5 * (fa + fb)
  const ra = rest[a],
    rb = rest[b]
  cur.restitution[i] =
    reRule === 'max' ? Math.max(ra, rb) : reRule === 'min' ? Math.min(ra, rb) : 0.5 * (ra + rb)
}
