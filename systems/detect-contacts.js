import { observe, onAdd, onRemove } from 'bitecs'
import { SHAPE_CIRCLE, SHAPE_POLYGON } from '../components/shape.js'
import { sortByMin, sweepPairs } from '../src/collision/broadphase-sap.js'
import { createGridScratch, gridPairs } from '../src/collision/broadphase-grid.js'
import { capsuleAABB, circleAABB, polygonAABB } from '../src/collide/aabb.js'
import { collideCapsuleCircle, collideCapsulePolygon, collideCapsules } from '../src/collide/capsules.js'
import { collideCircles } from '../src/collide/circles.js'
import { createManifold } from '../src/collide/manifold.js'
import { collidePolygonCircle } from '../src/collide/polygon-circle.js'
import { collidePolygons } from '../src/collide/polygons.js'
import { createContactStore, growContactStore, pairKey } from '../src/collision/contact-store.js'
import { createPairTable, pairTableGet, pairTableSet, resetPairTable } from '../src/collision/pair-table.js'
import { defineSystem, Phase } from '../src/pipeline.js'

/**
 * Collision detection, once per step (not per substep): AABBs → sort-and-sweep pairs → layer,
 * group and joint filters → narrow-phase kernels → contact manifolds in world.contacts, with
 * last step's impulses carried over by pair key + feature id (warm starting), contact begin/end
 * and sensor events in world.events, and sleeping islands woken by touching bodies.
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
 * CollisionFilter, Sensor, Sticky, Sleeping; writes world.contacts, world.events, world.broadphase.
 */
export const detectContacts = defineSystem({
  name: 'detectContacts',
  phase: Phase.Detect,
  provides: ['contacts', 'events'],
  setup(world) {
    const n = world.settings.capacity
    const bp = {
      aabb: new Float64Array(4 * n),
      cos: new Float64Array(n).fill(1),
      sin: new Float64Array(n),
      ext: new Float64Array(n),
      cls: new Uint8Array(n),
      /** per body: 1 sensor, 2 sticky, 4 bullet (from the tags, refreshed every step) */
      flags: new Uint8Array(n),
      order: new Int32Array(n),
      count: 0,
      /** sweep axis: 0 = x, 1 = y */
      axis: 0,
      dirty: true,
      pairs: new Int32Array(8192),
      pairCount: 0,
      manifold: createManifold(),
      table: createPairTable(1024),
      prevMatched: new Uint8Array(1024),
      sensorTouching: /** @type {Map<number, number>} */ (new Map()),
      sensorPairs: /** @type {Map<number, [number, number]>} */ (new Map()),
      unobserve: /** @type {(() => void)[]} */ ([]),
    }
    const markDirty = () => {
      bp.dirty = true
    }
    bp.unobserve.push(observe(world, onAdd(world.components.Shape), markDirty))
    bp.unobserve.push(observe(world, onRemove(world.components.Shape), markDirty))
    world.broadphase = bp
    world.contacts = createContactStore(1024)
    world.contactsPrev = createContactStore(1024)
    world.events = createEvents(256)
  },
  teardown(world) {
    for (const u of world.broadphase.unobserve) u()
  },
  run(world, dt) {
    const bp = world.broadphase
    const S = world.settings
    const c = world.components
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
    const { aabb, cos, sin, ext, cls, flags } = bp
    const sensors = world.q.sensors,
      stickies = world.q.sticky,
      bullets = world.q.bullets
    const colliders = world.q.colliders.dense
    const dynamic = world.q.dynamic,
      awake = world.q.awake,
      kinematic = world.q.kinematic
    const continuous = S.enableContinuous
    const halfSpec = 0.5 * S.speculativeDistance

    // 1. motion class and flags from the tag queries (no per-body component lookups), then
    // transforms and swept AABBs
    for (let i = 0; i < colliders.length; i++) {
      cls[colliders[i]] = 0
      flags[colliders[i]] = 0
    }
    markAll(cls, dynamic.dense, 3)
    markAll(cls, awake.dense, 2)
    markAll(cls, kinematic.dense, 1)
    orAll(flags, sensors.dense, 1)
    orAll(flags, stickies.dense, 2)
    orAll(flags, bullets.dense, 4)
    for (let i = 0; i < colliders.length; i++) {
      const e = colliders[i]
      // a sleeping body has not moved since it fell asleep: its transform and box still hold
      if (cls[e] === 3) continue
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
      const k = cls[e]
      const x = px[e],
        y = py[e]
      let m = 0
      if (continuous && (k === 1 || k === 2))
        m = (Math.sqrt(vx[e] * vx[e] + vy[e] * vy[e]) + Math.abs(w[e]) * bound[e]) * dt
      ext[e] = m
      const o = 4 * e
      if (t === SHAPE_CIRCLE) circleAABB(x, y, rad[e], aabb, o)
      else if (t === SHAPE_POLYGON) polygonAABB(x, y, cs, sn, verts, pstart[e], pcount[e], aabb, o)
      else capsuleAABB(x, y, cs, sn, k1x[e], k1y[e], k2x[e], k2y[e], krad[e], aabb, o)
      // sweep the box along the motion (conservatively: by the full motion in every direction)
      const g = halfSpec + m
      aabb[o] -= g
      aabb[o + 1] -= g
      aabb[o + 2] += g
      aabb[o + 3] += g
    }

    let np
    if (S.broadphase === 'grid') {
      // 2'. uniform grid; cell = twice the mean box of the dynamic bodies unless set
      let cell = S.gridCellSize
      if (!(cell > 0)) {
        const dyn = dynamic.dense
        let sum = 0
        for (let i = 0; i < dyn.length; i++) {
          const o = 4 * dyn[i]
          sum += Math.max(aabb[o + 2] - aabb[o], aabb[o + 3] - aabb[o + 1])
        }
        cell = dyn.length ? (2 * sum) / dyn.length : 1
      }
      bp.grid ??= createGridScratch(world.settings.capacity)
      np = gridPairs(colliders, aabb, cls, cell, bp.grid, bp.pairs)
      while (np < 0) {
        bp.pairs = new Int32Array(bp.pairs.length * 2)
        np = gridPairs(colliders, aabb, cls, cell, bp.grid, bp.pairs)
      }
    } else {
      // 2. sort and sweep, along the axis the boxes spread over most (switch only when the other
      // axis spreads 1.5× more, so the order stays coherent from step to step)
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
      const varX = sxx / nc - (sx / nc) ** 2,
        varY = syy / nc - (sy / nc) ** 2
      const other = 1 - bp.axis
      if ((other === 1 ? varY : varX) > 1.5 * (other === 1 ? varX : varY)) {
        bp.axis = other
        bp.dirty = true
      }
      const axis = bp.axis
      if (bp.dirty || bp.count !== colliders.length) {
        const ids = Int32Array.from(colliders).sort(
          (p, q) => aabb[4 * p + axis] - aabb[4 * q + axis] || p - q,
        )
        bp.order.set(ids)
        bp.count = ids.length
        bp.dirty = false
      } else {
        sortByMin(bp.order, bp.count, aabb, axis)
      }
      np = sweepPairs(bp.order, bp.count, aabb, cls, bp.pairs, axis)
      while (np < 0) {
        bp.pairs = new Int32Array(bp.pairs.length * 2)
        np = sweepPairs(bp.order, bp.count, aabb, cls, bp.pairs, axis)
      }
    }
    bp.pairCount = np

    // 3. swap contact buffers; index last step's manifolds by pair key
    const prev = world.contacts
    let cur = world.contactsPrev
    if (cur.capacity < prev.capacity) cur = createContactStore(prev.capacity)
    const table = (bp.table = resetPairTable(bp.table, prev.count))
    for (let i = 0; i < prev.count; i++) pairTableSet(table, prev.key[i], i)
    if (bp.prevMatched.length < prev.count) bp.prevMatched = new Uint8Array(prev.capacity)
    const matched = bp.prevMatched
    matched.fill(0, 0, prev.count)
    const ev = world.events
    ev.begin.count = 0
    ev.end.count = 0
    ev.sensorBegin.count = 0
    ev.sensorEnd.count = 0

    const layer = c.CollisionFilter.layer,
      mask = c.CollisionFilter.mask,
      group = c.CollisionFilter.group
    const fr = c.Material.friction,
      rest = c.Material.restitution
    const noCollide = world.noCollide
    const hasNoCollide = noCollide.size > 0
    const frMix = S.frictionMixing,
      reMix = S.restitutionMixing
    const out = bp.manifold
    const pairs = bp.pairs
    let count = 0

    // 4. narrow phase
    for (let p = 0; p < np; p++) {
      let a = pairs[2 * p],
        b = pairs[2 * p + 1]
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
      }
      const key = pairKey(a, b, world.settings.capacity)
      if (hasNoCollide && noCollide.has(key)) continue
      const ca = cls[a],
        cb = cls[b]
      const fa = flags[a],
        fb = flags[b]
      const fullSweep = ca < 2 || cb < 2 || ((fa | fb) & 4) !== 0
      let motion = ext[a] + ext[b]
      if (!fullSweep) motion = Math.min(motion, 0.5 * Math.min(bound[a], bound[b]))
      const margin = S.speculativeDistance + motion
      // circle pairs (the common case in particle-like scenes) skip the dispatcher
      const pc =
        type[a] === SHAPE_CIRCLE
          ? collideCircles(px[a], py[a], rad[a], px[b], py[b], rad[b], margin, out)
          : collidePair(world, a, b, type[a], type[b], margin, out)
      if (((fa | fb) & 1) !== 0) {
        if (pc > 0 && minSeparation(out, pc) < 0)
          sensorOverlap(bp, ev, key, (fa & 1) !== 0 ? a : b, (fa & 1) !== 0 ? b : a, world.stepCount)
        continue
      }
      const pi = pairTableGet(table, key)
      if (pc === 0) continue
      if (count === cur.capacity) cur = growContactStore(cur, 2 * cur.capacity)
      const i = count++
      cur.key[i] = key
      cur.bodyA[i] = a
      cur.bodyB[i] = b
      cur.normalX[i] = out[1]
      cur.normalY[i] = out[2]
      cur.pointCount[i] = pc
      cur.round[i] = (type[a] === SHAPE_CIRCLE ? 1 : 0) | (type[b] === SHAPE_CIRCLE ? 2 : 0)
      cur.friction[i] = mixFriction(frMix, fr[a], fr[b])
      cur.restitution[i] = mixRestitution(reMix, rest[a], rest[b])
      let minSep = Infinity
      for (let j = 0; j < pc; j++) {
        const base = 3 + 6 * j
        const k = 2 * i + j
        const s = out[base + 4]
        // Anchors: the kernels give the midpoint between the surfaces. For a speculative point
        // (a gap, s > 0) each body gets its own surface point instead, so the velocity constraint
        // acts where the surfaces will meet: a midpoint metres away from a small fast body would
        // let spin, not stopping, satisfy the constraint (a bullet grazing a wall would tunnel).
        const hs = s > 0 ? 0.5 * s : 0
        const rax = out[base] - hs * out[1]
        const ray = out[base + 1] - hs * out[2]
        const rbx = out[base + 2] + hs * out[1]
        const rby = out[base + 3] + hs * out[2]
        cur.anchorAx[k] = rax
        cur.anchorAy[k] = ray
        cur.anchorBx[k] = rbx
        cur.anchorBy[k] = rby
        cur.separation[k] = s
        if (s < minSep) minSep = s
        cur.id[k] = out[base + 5]
        cur.normalImpulse[k] = 0
        cur.tangentImpulse[k] = 0
        // relative normal velocity at the start of the step (restitution uses it)
        const dvx = vx[b] - w[b] * rby - vx[a] + w[a] * ray
        const dvy = vy[b] + w[b] * rbx - vy[a] - w[a] * rax
        cur.relativeVelocity[k] = dvx * out[1] + dvy * out[2]
      }
      let wasTouching = 0
      cur.hertz[i] = 0
      if (pi >= 0) {
        matched[pi] = 1
        cur.hertz[i] = prev.hertz[pi]
        wasTouching = prev.touching[pi]
        // warm start: carry impulses of points with the same feature id
        for (let j = 0; j < pc; j++) {
          const k = 2 * i + j
          for (let q = 0; q < prev.pointCount[pi]; q++) {
            const kp = 2 * pi + q
            if (prev.id[kp] === cur.id[k]) {
              cur.normalImpulse[k] = prev.normalImpulse[kp]
              cur.tangentImpulse[k] = prev.tangentImpulse[kp]
              break
            }
          }
        }
      }
      // touching is decided after the solve (solveContacts: an impulse was needed, or the
      // shapes overlap); until then it holds this step's overlap test
      cur.wasTouching[i] = wasTouching
      cur.touching[i] = minSep < 0 ? 1 : 0
      cur.flags[i] = ((fa | fb) & 2) !== 0 ? 1 : 0
      // a touching awake or kinematic body wakes a sleeping one (and its whole island)
      if (minSep < S.speculativeDistance) {
        if (ca === 3 && cb !== 0) world.wake(world, a)
        else if (cb === 3 && ca !== 0) world.wake(world, b)
      }
    }
    cur.count = count
    if (bp.sensorTouching.size > 0) sensorEnds(bp, ev, world.stepCount)
    for (let i = 0; i < prev.count; i++) {
      if (!matched[i] && prev.touching[i]) pushEnd(ev, prev.bodyA[i], prev.bodyB[i])
    }
    world.contacts = cur
    world.contactsPrev = prev
  },
})

/** @param {Uint8Array} arr @param {readonly number[]} ids @param {number} v */
function markAll(arr, ids, v) {
  for (let i = 0; i < ids.length; i++) arr[ids[i]] = v
}

/** @param {Uint8Array} arr @param {readonly number[]} ids @param {number} bit */
function orAll(arr, ids, bit) {
  for (let i = 0; i < ids.length; i++) arr[ids[i]] |= bit
}

/** @param {Float64Array} out @param {number} pc */
function minSeparation(out, pc) {
  return pc === 2 ? Math.min(out[7], out[13]) : out[7]
}

/**
 * Dispatch to the kernel for the two shape types (A has the higher type).
 * @param {any} world @param {number} a @param {number} b @param {number} ta @param {number} tb
 * @param {number} margin @param {Float64Array} out
 * @returns {number} pointCount
 */
function collidePair(world, a, b, ta, tb, margin, out) {
  const c = world.components
  const bp = world.broadphase
  const px = c.Position.x,
    py = c.Position.y,
    cos = bp.cos,
    sin = bp.sin
  const verts = world.shapes.verts,
    norms = world.shapes.norms
  if (ta === SHAPE_CIRCLE)
    return collideCircles(px[a], py[a], c.Circle.radius[a], px[b], py[b], c.Circle.radius[b], margin, out)
  if (ta === SHAPE_POLYGON) {
    const P = c.Polygon
    if (tb === SHAPE_CIRCLE) {
      return collidePolygonCircle(
        px[a],
        py[a],
        cos[a],
        sin[a],
        verts,
        norms,
        P.start[a],
        P.count[a],
        px[b],
        py[b],
        c.Circle.radius[b],
        margin,
        out,
      )
    }
    return collidePolygons(
      px[a],
      py[a],
      cos[a],
      sin[a],
      P.start[a],
      P.count[a],
      px[b],
      py[b],
      cos[b],
      sin[b],
      P.start[b],
      P.count[b],
      verts,
      norms,
      margin,
      out,
    )
  }
  const K = c.Capsule
  if (tb === SHAPE_CIRCLE) {
    return collideCapsuleCircle(
      px[a],
      py[a],
      cos[a],
      sin[a],
      K.p1x[a],
      K.p1y[a],
      K.p2x[a],
      K.p2y[a],
      K.radius[a],
      px[b],
      py[b],
      c.Circle.radius[b],
      margin,
      out,
    )
  }
  if (tb === SHAPE_POLYGON) {
    const P = c.Polygon
    return collideCapsulePolygon(
      px[a],
      py[a],
      cos[a],
      sin[a],
      K.p1x[a],
      K.p1y[a],
      K.p2x[a],
      K.p2y[a],
      K.radius[a],
      px[b],
      py[b],
      cos[b],
      sin[b],
      P.start[b],
      P.count[b],
      verts,
      norms,
      margin,
      out,
    )
  }
  return collideCapsules(
    px[a],
    py[a],
    cos[a],
    sin[a],
    K.p1x[a],
    K.p1y[a],
    K.p2x[a],
    K.p2y[a],
    K.radius[a],
    px[b],
    py[b],
    cos[b],
    sin[b],
    K.p1x[b],
    K.p1y[b],
    K.p2x[b],
    K.p2y[b],
    K.radius[b],
    margin,
    out,
  )
}

/**
 * @param {string} rule @param {number} a @param {number} b
 */
function mixFriction(rule, a, b) {
  return rule === 'sqrt'
    ? Math.sqrt(a * b)
    : rule === 'min'
      ? Math.min(a, b)
      : rule === 'max'
        ? Math.max(a, b)
        : 0.5 * (a + b)
}

/** @param {string} rule @param {number} a @param {number} b */
function mixRestitution(rule, a, b) {
  return rule === 'max' ? Math.max(a, b) : rule === 'min' ? Math.min(a, b) : 0.5 * (a + b)
}

/** @param {number} n */
function eventList(n) {
  return {
    count: 0,
    a: new Int32Array(n),
    b: new Int32Array(n),
    manifold: new Int32Array(n),
    impulse: new Float64Array(n),
    speed: new Float64Array(n),
  }
}

/**
 * Event buffers, rewritten every step: begin (with the manifold, and after the solve the total
 * normal impulse, N·s, and the approach speed, m/s), end, sensorBegin and sensorEnd (a = sensor side).
 * @param {number} n
 */
export function createEvents(n) {
  return { begin: eventList(n), end: eventList(n), sensorBegin: eventList(n), sensorEnd: eventList(n) }
}

/**
 * Append an event (a, b, manifold i) to ev[kind], doubling the buffer when full (rare: only when
 * more events happen in one step than ever before).
 * @param {any} ev @param {'begin' | 'end' | 'sensorBegin' | 'sensorEnd'} kind
 * @param {number} a @param {number} b @param {number} i manifold index (−1 if none)
 */
function pushEvent(ev, kind, a, b, i) {
  let l = ev[kind]
  if (l.count === l.a.length) {
    const bigger = eventList(l.a.length * 2)
    for (const f of /** @type {const} */ (['a', 'b', 'manifold', 'impulse', 'speed'])) bigger[f].set(l[f])
    bigger.count = l.count
    l = ev[kind] = bigger
  }
  l.a[l.count] = a
  l.b[l.count] = b
  l.manifold[l.count] = i
  l.impulse[l.count] = 0
  l.speed[l.count] = 0
  l.count++
}

/** @param {any} ev @param {number} a @param {number} b @param {number} i */
export function pushBegin(ev, a, b, i) {
  pushEvent(ev, 'begin', a, b, i)
}

/** @param {any} ev @param {number} a @param {number} b */
export function pushEnd(ev, a, b) {
  pushEvent(ev, 'end', a, b, -1)
}

/**
 * A sensor pair overlaps this step: begin event if it did not before. sensorTouching maps the
 * pair key to the last step it was seen overlapping.
 * @param {any} bp @param {any} ev @param {number} key @param {number} sensor @param {number} other @param {number} stepNo
 */
function sensorOverlap(bp, ev, key, sensor, other, stepNo) {
  const t = bp.sensorTouching
  if (!t.has(key)) {
    pushEvent(ev, 'sensorBegin', sensor, other, -1)
    bp.sensorPairs.set(key, [sensor, other])
  }
  t.set(key, stepNo)
}

/**
 * Pairs not seen overlapping this step end.
 * @param {any} bp @param {any} ev @param {number} stepNo
 */
function sensorEnds(bp, ev, stepNo) {
  for (const [key, last] of bp.sensorTouching) {
    if (last === stepNo) continue
    const [a, b] = bp.sensorPairs.get(key)
    bp.sensorTouching.delete(key)
    bp.sensorPairs.delete(key)
    pushEvent(ev, 'sensorEnd', a, b, -1)
  }
}
