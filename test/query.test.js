import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import { SHAPE_CIRCLE, SHAPE_POLYGON } from '../components/shape.js'
import { capsuleAABB, circleAABB, polygonAABB } from '../src/collide/aabb.js'
import { createManifold, createPairBlock, M_POINT_STRIDE, M_POINTS, P_SEP } from '../src/collide/manifold.js'
import {
  pointInCapsule,
  pointInCircle,
  pointInPolygon,
  raycastCapsule,
  raycastCircle,
  raycastPolygon,
} from '../src/collide/raycast.js'
import { collidePair } from '../src/collision/narrowphase.js'
import {
  createRng,
  overlapShape,
  queryAABB,
  queryPoint,
  raycast,
  raycastAll,
  refreshQueries,
  removeBody,
  shapeCast,
  spawnBox,
  spawnCapsule,
  spawnCircle,
  spawnCompound,
  spawnPolygon,
  spawnSegment,
  step,
  stepN,
} from '../src/index.js'
import { makeRegularPolygon } from '../src/math/polygon.js'
import { rigidWorld } from './helpers/rigid.js'

/**
 * A random world: circles, boxes, pentagons, capsules, static segments and compound bodies (two
 * or three parts: discs, boxes, capsules, each part maybe a sensor or on layer 2), some sensors,
 * some on layer 2, with random angles; optionally stepped so that bodies fall, touch and sleep.
 * @param {number} seed @param {number} n @param {number} steps
 */
function randomWorld(seed, n, steps) {
  const rng = createRng(seed)
  const world = rigidWorld({ enableSleep: true })
  const u = (/** @type {number} */ a, /** @type {number} */ b) => a + (b - a) * rng.next()
  spawnBox(world, { x: 0, y: 6, width: 40, height: 1, type: 'static' })
  for (let i = 0; i < n; i++) {
    const k = Math.floor(u(0, 6))
    const common = {
      x: u(-8, 8),
      y: u(-8, 4),
      angle: u(-3, 3),
      sensor: rng.next() < 0.1,
      layer: rng.next() < 0.2 ? 2 : 1,
      type: /** @type {'dynamic' | 'static'} */ (rng.next() < 0.2 ? 'static' : 'dynamic'),
    }
    if (k === 0) spawnCircle(world, { ...common, radius: u(0.1, 0.8) })
    else if (k === 1) spawnBox(world, { ...common, width: u(0.2, 1.5), height: u(0.2, 1.5) })
    else if (k === 2) spawnPolygon(world, { ...common, vertices: makeRegularPolygon(5, u(0.2, 0.8)) })
    else if (k === 3) {
      // endpoints as world points: no pose (spawnCapsule takes them in body coordinates)
      const { x, y, angle: _a, ...rest } = common
      const a = u(-3, 3),
        h = u(0.2, 1)
      spawnCapsule(world, {
        ...rest,
        x1: x - h * Math.cos(a),
        y1: y - h * Math.sin(a),
        x2: x + h * Math.cos(a),
        y2: y + h * Math.sin(a),
        radius: u(0.1, 0.4),
      })
    } else if (k === 4) {
      const x = common.x,
        y = common.y
      spawnSegment(world, { x1: x - 1, y1: y, x2: x + u(0, 1), y2: y + u(-1, 1) })
    } else {
      const { sensor: _s, layer: _l, ...rest } = common
      const shapes = []
      const np = 2 + Math.floor(u(0, 2))
      for (let j = 0; j < np; j++) {
        const part = {
          x: u(-1, 1),
          y: u(-1, 1),
          angle: u(-3, 3),
          sensor: j > 0 && rng.next() < 0.2,
          layer: rng.next() < 0.2 ? 2 : 1,
        }
        const t = Math.floor(u(0, 3))
        if (t === 0) shapes.push({ ...part, type: /** @type {const} */ ('circle'), radius: u(0.1, 0.6) })
        else if (t === 1)
          shapes.push({
            ...part,
            type: /** @type {const} */ ('box'),
            width: u(0.2, 1.2),
            height: u(0.2, 1.2),
          })
        else
          shapes.push({
            ...part,
            type: /** @type {const} */ ('capsule'),
            x1: -0.4,
            y1: 0,
            x2: 0.4,
            y2: 0,
            radius: u(0.1, 0.3),
          })
      }
      spawnCompound(world, { ...rest, shapes })
    }
  }
  stepN(world, steps)
  return world
}

/**
 * Shape e's pose, from its body's (a compound's part sits at its offset, turned with the body).
 * @param {any} world @param {number} e
 */
function pose(world, e) {
  const S = world.components.Shape
  const b = S.body[e]
  const a = world.components.Angle.value[b]
  const c = Math.cos(a),
    s = Math.sin(a)
  // the body's position plus the turned offset, summed in this order as src/compound.js does (a
  // graze at the ray's end, fraction 1, depends on the last bit)
  return {
    x: world.components.Position.x[b] + (c * S.offsetX[e] - s * S.offsetY[e]),
    y: world.components.Position.y[b] + (s * S.offsetX[e] + c * S.offsetY[e]),
    c,
    s,
  }
}

/** The bodies of shapes `ids`, each once, sorted. @param {any} world @param {number[]} ids */
function bodiesOf(world, ids) {
  return [...new Set(ids.map((e) => world.components.Shape.body[e]))].sort((a, b) => a - b)
}

/** Brute force: every collider, straight from the components. @param {any} world */
function colliders(world) {
  return [...world.q.colliders.dense].sort((a, b) => a - b)
}

/** @param {any} world @param {number} e @param {number} mask @param {boolean} sensors */
function passes(world, e, mask, sensors) {
  return (world.components.CollisionFilter.layer[e] & mask) !== 0 && (sensors || !world.q.sensors.has(e))
}

const out = new Float64Array(3)
/**
 * @param {any} world @param {number} e
 * @param {number} ox @param {number} oy @param {number} dx @param {number} dy
 */
function bruteRay(world, e, ox, oy, dx, dy) {
  const c = world.components
  const p = pose(world, e)
  const t = c.Shape.type[e]
  const hit =
    t === SHAPE_CIRCLE
      ? raycastCircle(ox, oy, dx, dy, 1, p.x, p.y, c.Circle.radius[e], out)
      : t === SHAPE_POLYGON
        ? raycastPolygon(
            ox,
            oy,
            dx,
            dy,
            1,
            p.x,
            p.y,
            p.c,
            p.s,
            world.shapes.verts,
            world.shapes.norms,
            c.Polygon.start[e],
            c.Polygon.count[e],
            out,
          )
        : raycastCapsule(
            ox,
            oy,
            dx,
            dy,
            1,
            p.x,
            p.y,
            p.c,
            p.s,
            c.Capsule.p1x[e],
            c.Capsule.p1y[e],
            c.Capsule.p2x[e],
            c.Capsule.p2y[e],
            c.Capsule.radius[e],
            out,
          )
  return hit ? out[0] : -1
}

/** @param {any} world @param {number} e @param {number} x @param {number} y */
function bruteInside(world, e, x, y) {
  const c = world.components
  const p = pose(world, e)
  const t = c.Shape.type[e]
  if (t === SHAPE_CIRCLE) return pointInCircle(x, y, p.x, p.y, c.Circle.radius[e])
  if (t === SHAPE_POLYGON)
    return pointInPolygon(
      x,
      y,
      p.x,
      p.y,
      p.c,
      p.s,
      world.shapes.verts,
      world.shapes.norms,
      c.Polygon.start[e],
      c.Polygon.count[e],
    )
  const K = c.Capsule
  return pointInCapsule(x, y, p.x, p.y, p.c, p.s, K.p1x[e], K.p1y[e], K.p2x[e], K.p2y[e], K.radius[e])
}

/** @param {any} world @param {number} e */
function bruteBox(world, e) {
  const c = world.components
  const p = pose(world, e)
  const b = [0, 0, 0, 0]
  const t = c.Shape.type[e]
  if (t === SHAPE_CIRCLE) circleAABB(p.x, p.y, c.Circle.radius[e], b, 0)
  else if (t === SHAPE_POLYGON)
    polygonAABB(p.x, p.y, p.c, p.s, world.shapes.verts, c.Polygon.start[e], c.Polygon.count[e], b, 0)
  else {
    const K = c.Capsule
    capsuleAABB(p.x, p.y, p.c, p.s, K.p1x[e], K.p1y[e], K.p2x[e], K.p2y[e], K.radius[e], b, 0)
  }
  return b
}

const seedArb = fc.integer({ min: 1, max: 1e6 })
const coord = fc.double({ min: -9, max: 9, noNaN: true })

describe('queries equal brute force on random worlds (property)', () => {
  it('raycast: the closest hit is the minimum over all shapes; raycastAll lists every hit', () => {
    fc.assert(
      fc.property(
        seedArb,
        fc.integer({ min: 0, max: 90 }),
        coord,
        coord,
        coord,
        coord,
        fc.boolean(),
        fc.boolean(),
        (seed, steps, ox, oy, dx, dy, sensors, layer2) => {
          fc.pre(Math.hypot(dx, dy) > 1e-3)
          const world = randomWorld(seed, 40, steps)
          // twice: as built, and after more steps (the tree must follow the bodies)
          for (let round = 0; round < 2; round++) {
            if (round === 1) stepN(world, 5)
            const mask = layer2 ? 2 : 0xffffffff
            const opts = { x: ox, y: oy, dx, dy, mask, includeSensors: sensors }
            let best = -1,
              bestT = Infinity
            const all = []
            for (const e of colliders(world)) {
              if (!passes(world, e, mask, sensors)) continue
              const t = bruteRay(world, e, ox, oy, dx, dy)
              if (t < 0) continue
              all.push(e)
              if (t < bestT) {
                bestT = t
                best = e
              }
            }
            const hit = raycast(world, opts)
            if (best < 0) expect(hit).toBeNull()
            else {
              expect(hit?.shape).toBe(best)
              expect(hit?.entity).toBe(world.components.Shape.body[best])
              expect(hit?.fraction).toBe(bestT)
              expect(hit?.x).toBeCloseTo(ox + bestT * dx, 12)
            }
            const hits = raycastAll(world, opts)
            expect(hits.map((h) => h.shape).sort((a, b) => a - b)).toEqual(all)
            for (const h of hits) expect(h.entity).toBe(world.components.Shape.body[h.shape])
            for (let i = 1; i < hits.length; i++)
              expect(hits[i].fraction).toBeGreaterThanOrEqual(hits[i - 1].fraction)
          }
        },
      ),
      { seed: 1201, numRuns: 60 },
    )
  })

  it('queryPoint and queryAABB', () => {
    fc.assert(
      fc.property(
        seedArb,
        fc.integer({ min: 0, max: 90 }),
        coord,
        coord,
        fc.double({ min: 0, max: 4, noNaN: true }),
        fc.double({ min: 0, max: 4, noNaN: true }),
        fc.boolean(),
        (seed, steps, x, y, w, h, sensors) => {
          const world = randomWorld(seed, 40, steps)
          const ids = colliders(world).filter((e) => passes(world, e, 0xffffffff, sensors))
          const inside = ids.filter((e) => bruteInside(world, e, x, y))
          expect(queryPoint(world, x, y, { includeSensors: sensors })).toEqual(bodiesOf(world, inside))
          expect(queryPoint(world, x, y, { includeSensors: sensors, shapes: true })).toEqual(inside)
          const inBox = ids.filter((e) => {
            const b = bruteBox(world, e)
            return b[0] <= x + w && b[2] >= x && b[1] <= y + h && b[3] >= y
          })
          expect(queryAABB(world, x, y, x + w, y + h, { includeSensors: sensors })).toEqual(
            bodiesOf(world, inBox),
          )
          expect(queryAABB(world, x, y, x + w, y + h, { includeSensors: sensors, shapes: true })).toEqual(
            inBox,
          )
        },
      ),
      { seed: 1202, numRuns: 60 },
    )
  })

  it('overlapShape equals the narrow phase run on every collider', () => {
    const shapes = [
      { type: /** @type {const} */ ('circle'), radius: 0.7 },
      { type: /** @type {const} */ ('box'), width: 1.6, height: 0.6 },
      { type: /** @type {const} */ ('polygon'), vertices: makeRegularPolygon(6, 0.8) },
      { type: /** @type {const} */ ('capsule'), x1: -0.6, y1: 0, x2: 0.6, y2: 0, radius: 0.3 },
    ]
    fc.assert(
      fc.property(
        seedArb,
        fc.integer({ min: 0, max: 60 }),
        coord,
        coord,
        fc.double({ min: -3, max: 3, noNaN: true }),
        fc.integer({ min: 0, max: 3 }),
        (seed, steps, x, y, angle, k) => {
          const world = randomWorld(seed, 40, steps)
          const shape = shapes[k]
          const got = overlapShape(world, shape, { x, y, angle })
          // brute force: the query shape as a real body (mask 0: it takes no part), then the
          // narrow phase's own dispatch against every collider
          const ids = colliders(world).filter((e) => passes(world, e, 0xffffffff, false))
          const o = { x, y, angle, type: /** @type {const} */ ('static'), mask: 0, layer: 0 }
          const q =
            k === 0
              ? spawnCircle(world, { ...o, radius: 0.7 })
              : k === 1
                ? spawnBox(world, { ...o, width: 1.6, height: 0.6 })
                : k === 2
                  ? spawnPolygon(world, { ...o, vertices: makeRegularPolygon(6, 0.8) })
                  : // endpoints in body coordinates, placed at (x, y) turned by angle
                    spawnCapsule(world, { ...o, x1: -0.6, y1: 0, x2: 0.6, y2: 0, radius: 0.3 })
          const c = world.components
          const n = world.settings.capacity
          const cos = new Float64Array(n),
            sin = new Float64Array(n),
            px = new Float64Array(n),
            py = new Float64Array(n)
          for (const e of [...ids, q]) {
            const p = pose(world, e)
            cos[e] = p.c
            sin[e] = p.s
            px[e] = p.x
            py[e] = p.y
          }
          const ctx = {
            px,
            py,
            cos,
            sin,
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
          }
          const m = createManifold()
          const T = c.Shape.type
          const want = ids.filter((e) => {
            const [a, b] = T[e] > T[q] || (T[e] === T[q] && e < q) ? [e, q] : [q, e]
            const pc = collidePair(ctx, a, b, T[a], T[b], 0, m)
            const s =
              pc === 2
                ? Math.min(m[M_POINTS + P_SEP], m[M_POINTS + M_POINT_STRIDE + P_SEP])
                : m[M_POINTS + P_SEP]
            return pc > 0 && s < 0
          })
          expect(got).toEqual(bodiesOf(world, want))
        },
      ),
      { seed: 1203, numRuns: 80 },
    )
  })

  it('shapeCast of a disc: the exact first touch over discs and capsules (a disc swept against a disc of radius r or a capsule is a ray against radius r + R)', () => {
    fc.assert(
      fc.property(
        seedArb,
        coord,
        coord,
        coord,
        coord,
        fc.double({ min: 0.05, max: 0.6, noNaN: true }),
        (seed, x, y, dx, dy, R) => {
          fc.pre(Math.hypot(dx, dy) > 0.05)
          const rng = createRng(seed)
          const world = rigidWorld()
          for (let i = 0; i < 30; i++) {
            const px = -8 + 16 * rng.next(),
              py = -8 + 16 * rng.next()
            if (rng.next() < 0.5) spawnCircle(world, { x: px, y: py, radius: 0.1 + 0.7 * rng.next() })
            else
              spawnCapsule(world, {
                x1: px - 0.5,
                y1: py,
                x2: px + 0.5,
                y2: py + rng.next(),
                radius: 0.1 + 0.3 * rng.next(),
              })
          }
          // only when the disc starts clear of everything (an overlap is a hit at fraction 0)
          fc.pre(overlapShape(world, { type: 'circle', radius: R }, { x, y }).length === 0)
          let best = -1,
            bestT = Infinity
          const c = world.components
          for (const e of colliders(world)) {
            const p = pose(world, e)
            const hit =
              c.Shape.type[e] === SHAPE_CIRCLE
                ? raycastCircle(x, y, dx, dy, 1, p.x, p.y, c.Circle.radius[e] + R, out)
                : raycastCapsule(
                    x,
                    y,
                    dx,
                    dy,
                    1,
                    p.x,
                    p.y,
                    p.c,
                    p.s,
                    c.Capsule.p1x[e],
                    c.Capsule.p1y[e],
                    c.Capsule.p2x[e],
                    c.Capsule.p2y[e],
                    c.Capsule.radius[e] + R,
                    out,
                  )
            if (hit && out[0] < bestT) {
              bestT = out[0]
              best = e
            }
          }
          const got = shapeCast(world, { type: 'circle', radius: R }, { x, y }, { x: dx, y: dy })
          const tol = 0.25 * world.settings.linearSlop
          // never later than the exact first touch, and where it stops the disc is within the
          // stopping gap of the body it names (a near miss closer than that counts as a touch)
          if (best >= 0) {
            expect(got).not.toBeNull()
            expect(got?.fraction).toBeLessThanOrEqual(bestT + 1e-12)
          }
          if (got) {
            const e = got.entity
            const cx = x + got.fraction * dx,
              cy = y + got.fraction * dy
            const p = pose(world, e)
            let gap
            if (c.Shape.type[e] === SHAPE_CIRCLE)
              gap = Math.hypot(cx - p.x, cy - p.y) - c.Circle.radius[e] - R
            else {
              const K = c.Capsule
              const ax = p.x + p.c * K.p1x[e] - p.s * K.p1y[e],
                ay = p.y + p.s * K.p1x[e] + p.c * K.p1y[e]
              const ex = p.c * (K.p2x[e] - K.p1x[e]) - p.s * (K.p2y[e] - K.p1y[e]),
                ey = p.s * (K.p2x[e] - K.p1x[e]) + p.c * (K.p2y[e] - K.p1y[e])
              const u = Math.max(0, Math.min(1, ((cx - ax) * ex + (cy - ay) * ey) / (ex * ex + ey * ey)))
              gap = Math.hypot(cx - ax - u * ex, cy - ay - u * ey) - K.radius[e] - R
            }
            expect(gap).toBeGreaterThanOrEqual(-1e-9)
            expect(gap).toBeLessThan(tol)
          }
        },
      ),
      { seed: 1204, numRuns: 150 },
    )
  })

  it('shapeCast of any shape: clear of everything up to the hit, and along the whole way on a miss', () => {
    const shapes = [
      { type: /** @type {const} */ ('box'), width: 0.8, height: 0.5 },
      { type: /** @type {const} */ ('polygon'), vertices: makeRegularPolygon(5, 0.4) },
      { type: /** @type {const} */ ('capsule'), x1: -0.4, y1: 0, x2: 0.4, y2: 0, radius: 0.2 },
    ]
    fc.assert(
      fc.property(
        seedArb,
        fc.integer({ min: 0, max: 60 }),
        coord,
        coord,
        coord,
        coord,
        fc.double({ min: -3, max: 3, noNaN: true }),
        fc.integer({ min: 0, max: 2 }),
        (seed, steps, x, y, dx, dy, angle, k) => {
          fc.pre(Math.hypot(dx, dy) > 0.05)
          const world = randomWorld(seed, 30, steps)
          const shape = shapes[k]
          fc.pre(overlapShape(world, shape, { x, y, angle }).length === 0)
          const got = shapeCast(world, shape, { x, y, angle }, { x: dx, y: dy })
          const end = got ? got.fraction : 1
          for (let i = 0; i <= 20; i++) {
            const t = (end * i) / 20
            expect(overlapShape(world, shape, { x: x + t * dx, y: y + t * dy, angle })).toEqual([])
          }
          if (got) {
            // and it stops within the stopping gap (a quarter of the slop) of the body it names: the
            // shape grown by twice that gap overlaps it there (a grown box or a scaled regular
            // polygon contains the shape's rounded offset; a capsule grows its radius)
            const g = 0.5 * world.settings.linearSlop
            const grown =
              k === 0
                ? { type: /** @type {const} */ ('box'), width: 0.8 + 2 * g, height: 0.5 + 2 * g }
                : k === 1
                  ? {
                      type: /** @type {const} */ ('polygon'),
                      vertices: makeRegularPolygon(5, 0.4 * (1 + g / (0.4 * Math.cos(Math.PI / 5)))),
                    }
                  : { ...shapes[2], radius: 0.2 + g }
            const t = got.fraction
            expect(overlapShape(world, grown, { x: x + t * dx, y: y + t * dy, angle })).toContain(got.entity)
          }
        },
      ),
      { seed: 1205, numRuns: 80 },
    )
  })
})

describe('queries: cases', () => {
  it('raycast reports the point, the normal, the fraction; filters by mask, sensors and a predicate', () => {
    const world = rigidWorld()
    const wall = spawnBox(world, { x: 5, y: 0, width: 2, height: 4, type: 'static' })
    const sensor = spawnCircle(world, { x: 2, y: 0, radius: 0.5, type: 'static', sensor: true })
    const far = spawnBox(world, { x: 9, y: 0, width: 1, height: 1, type: 'static', layer: 2 })
    const hit = raycast(world, { x: 0, y: 0, dx: 10, dy: 0 })
    expect(hit).toEqual({ entity: wall, shape: wall, x: 4, y: 0, nx: -1, ny: 0, fraction: 0.4 })
    expect(raycast(world, { x: 0, y: 0, dx: 10, dy: 0, includeSensors: true })?.entity).toBe(sensor)
    expect(raycast(world, { x: 0, y: 0, dx: 10, dy: 0, mask: 2 })?.entity).toBe(far)
    expect(raycast(world, { x: 0, y: 0, dx: 10, dy: 0, filter: (e) => e !== wall })?.entity).toBe(far)
    expect(raycast(world, { x: 0, y: 0, dx: 3, dy: 0 })).toBeNull()
    expect(raycast(world, { x: 0, y: 0, dx: 10, dy: 0, maxFraction: 0.3 })).toBeNull()
    const all = raycastAll(world, { x: 0, y: 0, dx: 10, dy: 0, includeSensors: true })
    expect(all.map((h) => h.entity)).toEqual([sensor, wall, far])
    expect(all.map((h) => h.fraction)).toEqual([0.15, 0.4, 0.85])
    // reuse: the same objects are filled again
    const again = raycastAll(world, { x: 0, y: 0, dx: 10, dy: 0 }, all)
    expect(again).toBe(all)
    expect(all.length).toBe(2)
    const reused = { entity: 0, shape: 0, x: 0, y: 0, nx: 0, ny: 0, fraction: 0 }
    expect(raycast(world, { x: 0, y: 0, dx: 10, dy: 0 }, reused)).toBe(reused)
  })

  it('sees spawns, removals and steps without being told; refreshQueries after a direct write', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 } })
    expect(raycast(world, { x: 0, y: 0, dx: 10, dy: 0 })).toBeNull()
    const a = spawnCircle(world, { x: 5, y: 0, radius: 1, vx: -30 })
    expect(raycast(world, { x: 0, y: 0, dx: 10, dy: 0 })?.fraction).toBeCloseTo(0.4, 12)
    step(world) // moved 0.5 m towards the origin
    expect(raycast(world, { x: 0, y: 0, dx: 10, dy: 0 })?.fraction).toBeCloseTo(0.35, 12)
    world.components.Position.x[a] = 8
    refreshQueries(world)
    expect(raycast(world, { x: 0, y: 0, dx: 10, dy: 0 })?.fraction).toBeCloseTo(0.7, 12)
    removeBody(world, a)
    expect(raycast(world, { x: 0, y: 0, dx: 10, dy: 0 })).toBeNull()
    expect(queryPoint(world, 8, 0)).toEqual([])
  })

  it('equal fractions go to the lower id', () => {
    const world = rigidWorld()
    const b = spawnBox(world, { x: 5, y: 1, width: 2, height: 2, type: 'static' })
    const a = spawnBox(world, { x: 5, y: -1, width: 2, height: 2, type: 'static' })
    expect(raycast(world, { x: 0, y: 0, dx: 10, dy: 0 })?.entity).toBe(Math.min(a, b))
  })

  it('shapeCast: a box dropped onto the ground stops on it, with the ground normal', () => {
    const world = rigidWorld()
    const ground = spawnBox(world, { x: 0, y: 5, width: 20, height: 2, type: 'static' }) // top at y = 4
    const hit = shapeCast(world, { type: 'box', width: 1, height: 1 }, { x: 0, y: 0 }, { x: 0, y: 10 })
    expect(hit?.entity).toBe(ground)
    // the box's bottom (y + 0.5) reaches 4 at y = 3.5: fraction 0.35, within the stopping gap
    const tol = (0.25 * world.settings.linearSlop) / 10
    expect(hit?.fraction).toBeLessThanOrEqual(0.35)
    expect(hit?.fraction).toBeGreaterThan(0.35 - tol)
    expect(hit?.nx).toBeCloseTo(0, 12)
    expect(hit?.ny).toBeCloseTo(-1, 12)
    expect(hit?.y).toBeCloseTo(4, 3)
    // already overlapping: fraction 0
    expect(shapeCast(world, { type: 'circle', radius: 1 }, { x: 0, y: 3.5 }, { x: 1, y: 0 })?.fraction).toBe(
      0,
    )
    expect(shapeCast(world, { type: 'circle', radius: 1 }, { x: 0, y: 0 }, { x: 1, y: 0 })).toBeNull()
  })

  it('overlapShape: touching is not overlapping', () => {
    const world = rigidWorld()
    const box = spawnBox(world, { x: 0, y: 0, width: 2, height: 2, type: 'static' })
    expect(overlapShape(world, { type: 'circle', radius: 0.5 }, { x: 1.4, y: 0 })).toEqual([box])
    expect(overlapShape(world, { type: 'circle', radius: 0.5 }, { x: 1.6, y: 0 })).toEqual([])
    // a corner of the small box reaches (0.9, 0.9), inside the big one
    expect(overlapShape(world, { type: 'box', width: 1, height: 1 }, { x: 1.4, y: 1.4 })).toEqual([box])
    // turned 45°, its corners lie on its axes: at x = 1.4 the left one reaches x = 0.69 (inside),
    // at x = 1.75 only x = 1.04 (outside)
    expect(
      overlapShape(world, { type: 'box', width: 1, height: 1 }, { x: 1.4, y: 0.5, angle: Math.PI / 4 }),
    ).toEqual([box])
    expect(
      overlapShape(world, { type: 'box', width: 1, height: 1 }, { x: 1.75, y: 0.5, angle: Math.PI / 4 }),
    ).toEqual([])
  })

  it('bad input names the function, the field and the value', () => {
    const world = rigidWorld()
    spawnCircle(world, { x: 0, y: 0, radius: 1 })
    expect(() => raycast(world, { x: 0, y: 0, dx: 0, dy: 0 })).toThrow(
      'raycast: the translation (dx, dy) must not be zero, got (0, 0)',
    )
    expect(() => raycast(world, { x: Number.NaN, y: 0, dx: 1, dy: 0 })).toThrow(
      'raycast: x must be a finite number, got NaN',
    )
    expect(() => raycast(world, /** @type {any} */ ({ x: 0, y: 0, dx: 1, dy: 0, mask: -1 }))).toThrow(
      'raycast: mask must be a 32-bit unsigned integer, got -1',
    )
    expect(() => raycast(world, /** @type {any} */ ({ x: 0, y: 0, dx: 1, dy: 0, maks: 1 }))).toThrow(
      "raycast: unknown option 'maks'",
    )
    expect(() => raycastAll(world, { x: 0, y: 0, dx: 1, dy: 0, maxFraction: -1 })).toThrow(
      'raycastAll: maxFraction must be >= 0, got -1',
    )
    expect(() => raycast(/** @type {any} */ (null), { x: 0, y: 0, dx: 1, dy: 0 })).toThrow(
      'raycast: world must be a world',
    )
    expect(() => queryPoint(world, 0, Number.POSITIVE_INFINITY)).toThrow(
      'queryPoint: y must be a finite number, got Infinity',
    )
    expect(() => queryPoint(world, 0, 0, /** @type {any} */ ({ includeSensors: 1 }))).toThrow(
      'queryPoint: includeSensors must be true or false, got 1',
    )
    expect(() => queryAABB(world, 1, 0, 0, 1)).toThrow('queryAABB: minX must be <= maxX, got 1 > 0')
    expect(() => queryAABB(world, 0, 0, 1, 1, /** @type {any} */ ({ filter: 3 }))).toThrow(
      'queryAABB: filter must be a function',
    )
    expect(() => overlapShape(world, /** @type {any} */ ({ type: 'star' }), { x: 0, y: 0 })).toThrow(
      "overlapShape: shape.type must be 'circle', 'box', 'polygon' or 'capsule', got 'star'",
    )
    expect(() => overlapShape(world, { type: 'circle', radius: -1 }, { x: 0, y: 0 })).toThrow(
      'overlapShape: shape.radius must be > 0, got -1',
    )
    expect(() => overlapShape(world, /** @type {any} */ ({ type: 'box', width: 1 }), { x: 0, y: 0 })).toThrow(
      'overlapShape: shape.height must be a finite number, got undefined',
    )
    expect(() =>
      overlapShape(world, { type: 'polygon', vertices: [0, 0, 1, 0, 2, 0] }, { x: 0, y: 0 }),
    ).toThrow('overlapShape: shape.vertices')
    expect(() =>
      overlapShape(world, { type: 'circle', radius: 1 }, /** @type {any} */ ({ x: 0, y: 0, z: 1 })),
    ).toThrow("overlapShape: pose: unknown key 'z'")
    expect(() => shapeCast(world, { type: 'circle', radius: 1 }, { x: 0, y: 0 }, { x: 0, y: 0 })).toThrow(
      'shapeCast: translation must not be zero, got (0, 0)',
    )
    expect(() =>
      shapeCast(world, { type: 'circle', radius: 1 }, { x: 0, y: 0 }, /** @type {any} */ ({ x: 1 })),
    ).toThrow('shapeCast: translation.y must be a finite number, got undefined')
  })
})
