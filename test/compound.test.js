// Compound bodies (src/compound.js): one body, several shapes. Mass properties against closed
// forms, behaviour against the equivalent single shape, per-shape contacts, events, sensors and
// queries, churn, snapshots and bad input.
import { describe, expect, it } from 'vitest'
import {
  addShape,
  contactsOf,
  decomposePolygon,
  queryAABB,
  queryPoint,
  raycast,
  raycastAll,
  removeBody,
  removeShape,
  restore,
  setBodyType,
  shapeCast,
  shapesOf,
  snapshot,
  spawnBox,
  spawnCapsule,
  spawnCircle,
  spawnCompound,
  spawnConcave,
  step,
  teleport,
} from '../src/index.js'
import { polygonArea, polygonCentroid, polygonInertia } from '../src/math/polygon.js'
import { rigidBodySystems } from '../systems/index.js'
import { rigidWorld } from './helpers/rigid.js'

/** A five-pointed star (outer radius 1.1 m, inner 0.45 m) about the origin. */
function starOutline() {
  const pts = []
  for (let k = 0; k < 10; k++) {
    const r = k % 2 ? 0.45 : 1.1
    const a = -Math.PI / 2 + (k * Math.PI) / 5
    pts.push(r * Math.cos(a), r * Math.sin(a))
  }
  return pts
}

describe('compound mass properties', () => {
  it('two discs on a massless rod: m = 2ρπr², centre at the midpoint, I = 2(½m₁r² + m₁d²)', () => {
    const world = rigidWorld()
    const r = 0.3,
      d = 1.2,
      rho = 2.5
    const e = spawnCompound(world, {
      x: 1,
      y: -2,
      shapes: [
        { type: 'circle', x: -d, y: 0.5, radius: r, density: rho },
        { type: 'circle', x: d, y: 0.5, radius: r, density: rho },
      ],
    })
    const { Mass, Position } = world.components
    const m1 = rho * Math.PI * r * r
    expect(Mass.mass[e]).toBeCloseTo(2 * m1, 12)
    expect(Mass.inertia[e]).toBeCloseTo(2 * (0.5 * m1 * r * r + m1 * d * d), 12)
    expect(Position.x[e]).toBeCloseTo(1, 12)
    expect(Position.y[e]).toBeCloseTo(-1.5, 12)
  })

  it('an L of two boxes has the area, centroid and polar moment of its outline (shoelace and fan formulas)', () => {
    const world = rigidWorld()
    // L outline: 3 × 1 foot along +x, 1 × 2 leg above it (y down: the leg at y in [-2, 0])
    const outline = [0, -2, 1, -2, 1, 0, 3, 0, 3, 1, 0, 1]
    const e = spawnCompound(world, {
      shapes: [
        { type: 'box', x: 1.5, y: 0.5, width: 3, height: 1 },
        { type: 'box', x: 0.5, y: -1, width: 1, height: 2 },
      ],
    })
    const { Mass, Position } = world.components
    const A = Math.abs(polygonArea(outline))
    const cen = polygonCentroid(outline)
    expect(Mass.mass[e]).toBeCloseTo(A, 12) // density 1
    expect(Position.x[e]).toBeCloseTo(cen.x, 12)
    expect(Position.y[e]).toBeCloseTo(cen.y, 12)
    // by hand too: foot 3 m² at (1.5, 0.5), leg 2 m² at (0.5, −1): centroid (1.1, −0.1); each
    // box m(w² + h²)/12 about its centre, shifted by m·d² (parallel axes)
    const Ia = (3 * (9 + 1)) / 12 + 3 * ((1.5 - 1.1) ** 2 + (0.5 - -0.1) ** 2)
    const Ib = (2 * (1 + 4)) / 12 + 2 * ((0.5 - 1.1) ** 2 + (-1 - -0.1) ** 2)
    expect(cen.x).toBeCloseTo(1.1, 12)
    expect(cen.y).toBeCloseTo(-0.1, 12)
    expect(Mass.inertia[e]).toBeCloseTo(Ia + Ib, 12)
    expect(Mass.inertia[e]).toBeCloseTo(polygonInertia(outline), 12)
    // the same outline through spawnConcave (decomposed by ear clipping) weighs the same
    const f = spawnConcave(world, { vertices: outline })
    expect(Mass.mass[f]).toBeCloseTo(A, 12)
    expect(Mass.inertia[f]).toBeCloseTo(polygonInertia(outline), 12)
    expect(Position.x[f]).toBeCloseTo(cen.x, 12)
    expect(Position.y[f]).toBeCloseTo(cen.y, 12)
  })

  it('a box split in two halves has the mass properties of the box to 1e-12, turned or not', () => {
    const world = rigidWorld()
    const { Mass, Position, Angle } = world.components
    for (const angle of [0, 0.7]) {
      const one = spawnBox(world, { x: 3, y: -1, angle, width: 2, height: 0.6, density: 3 })
      const two = spawnCompound(world, {
        x: 3,
        y: -1,
        angle,
        density: 3,
        shapes: [
          { type: 'box', x: -0.5, y: 0, width: 1, height: 0.6 },
          { type: 'box', x: 0.5, y: 0, width: 1, height: 0.6 },
        ],
      })
      expect(Math.abs(Mass.mass[two] - Mass.mass[one])).toBeLessThan(1e-12)
      expect(Math.abs(Mass.inertia[two] - Mass.inertia[one])).toBeLessThan(1e-12)
      expect(Math.abs(Position.x[two] - Position.x[one])).toBeLessThan(1e-12)
      expect(Math.abs(Position.y[two] - Position.y[one])).toBeLessThan(1e-12)
      expect(Angle.value[two]).toBe(angle)
    }
  })

  it('part angles, capsules and a given total mass', () => {
    const world = rigidWorld()
    const { Mass } = world.components
    // a box turned 90° is the box with width and height swapped
    const a = spawnCompound(world, { shapes: [{ type: 'box', angle: Math.PI / 2, width: 2, height: 0.5 }] })
    const b = spawnBox(world, { x: 5, width: 0.5, height: 2 })
    expect(Mass.inertia[a]).toBeCloseTo(Mass.inertia[b], 12)
    // a capsule part weighs what spawnCapsule's capsule weighs
    const c = spawnCompound(world, {
      shapes: [{ type: 'capsule', x1: -1, y1: 0, x2: 1, y2: 0, radius: 0.2 }],
    })
    // area πr² + 2r·len
    expect(Mass.mass[c]).toBeCloseTo(Math.PI * 0.04 + 0.8, 12)
    const k = spawnCapsule(world, { x1: 4, y1: 0, x2: 6, y2: 0, radius: 0.2 })
    expect(Mass.inertia[c]).toBeCloseTo(Mass.inertia[k], 12)
    // mass scales the densities: the inertia scales with it
    const d = spawnCompound(world, {
      mass: 10,
      shapes: [
        { type: 'circle', x: -1, radius: 0.5 },
        { type: 'circle', x: 1, radius: 0.5, density: 3 },
      ],
    })
    const m1 = Math.PI * 0.25,
      m2 = 3 * m1
    const cx = (m2 - m1) / (m1 + m2)
    const I = 0.5 * m1 * 0.25 + m1 * (1 + cx) ** 2 + 0.5 * m2 * 0.25 + m2 * (1 - cx) ** 2
    expect(Mass.mass[d]).toBeCloseTo(10, 12)
    expect(Mass.inertia[d]).toBeCloseTo((I * 10) / (m1 + m2), 12)
  })
})

describe('a compound behaves like the single shape it equals', () => {
  it('a box made of two halves rests at the height of one box, and slides as far with friction', () => {
    /** @param {boolean} split */
    const run = (split) => {
      const world = rigidWorld({ enableSleep: false })
      spawnBox(world, { x: 0, y: 0.5, width: 40, height: 1, type: 'static', friction: 0.5 })
      // launched along the ground it rests on (centre 0.25 m above the top at y = 0)
      const o = { x: 0, y: -0.25, vx: 4, friction: 0.5 }
      const e = split
        ? spawnCompound(world, {
            ...o,
            shapes: [
              { type: 'box', x: -0.5, width: 1, height: 0.5 },
              { type: 'box', x: 0.5, width: 1, height: 0.5 },
            ],
          })
        : spawnBox(world, { ...o, width: 2, height: 0.5 })
      for (let i = 0; i < 240; i++) step(world)
      const P = world.components.Position
      return { x: P.x[e], y: P.y[e], angle: world.components.Angle.value[e] }
    }
    const one = run(false),
      two = run(true)
    // at rest on the ground top (y = 0): centre at −0.25 m, give or take the slop
    expect(Math.abs(two.y - one.y)).toBeLessThan(1e-3)
    expect(Math.abs(two.y + 0.25)).toBeLessThan(0.006)
    // sliding distance v²/(2μg) = 16/(2·0.5·9.81) = 1.63 m, the same for both to a few mm
    expect(Math.abs(two.x - one.x)).toBeLessThan(0.01)
    expect(Math.abs(two.x - 16 / (2 * 0.5 * 9.81))).toBeLessThan(0.05)
    expect(Math.abs(two.angle)).toBeLessThan(1e-3)
  })

  it('a compound five-pointed star dropped on a floor is at rest after 10 s (4 substeps)', () => {
    const world = rigidWorld({ enableSleep: false })
    spawnBox(world, { x: 0, y: 1, width: 40, height: 2, type: 'static' })
    const star = spawnConcave(world, { x: 0, y: -3, vertices: starOutline() })
    expect(shapesOf(world, star).length).toBeGreaterThan(2)
    const V = world.components.Velocity,
      W = world.components.AngularVelocity,
      P = world.components.Position
    let fastest = 0,
      spin = 0
    for (let s = 1; s <= 600; s++) {
      step(world)
      if (s > 540) {
        fastest = Math.max(fastest, Math.hypot(V.x[star], V.y[star]))
        spin = Math.max(spin, Math.abs(W.value[star]))
      }
    }
    expect(fastest).toBeLessThan(0.1)
    expect(spin).toBeLessThan(0.1)
    expect(Math.abs(P.x[star])).toBeLessThan(2)
    expect(P.y[star]).toBeLessThan(0)
  })

  it('a 10-box beam compound on two end supports does not bend (rigid: < 1 mm, the welded beam sags 138 mm)', () => {
    const world = rigidWorld({ enableSleep: false })
    spawnBox(world, { x: 0.25, y: 0.6, width: 0.5, height: 1, type: 'static' })
    spawnBox(world, { x: 9.75, y: 0.6, width: 0.5, height: 1, type: 'static' })
    const shapes = []
    for (let i = 0; i < 10; i++)
      shapes.push({ type: /** @type {const} */ ('box'), x: i + 0.5, width: 1, height: 0.2 })
    const beam = spawnCompound(world, { shapes })
    for (let s = 0; s < 600; s++) step(world)
    // every part's world centre, from the body's pose, as the kernels see it
    const c = world.components
    const parts = shapesOf(world, beam)
    const cs = Math.cos(c.Angle.value[beam]),
      sn = Math.sin(c.Angle.value[beam])
    const ys = parts.map((p) => c.Position.y[beam] + sn * c.Shape.offsetX[p] + cs * c.Shape.offsetY[p])
    const sag = Math.max(...ys) - (ys[0] + ys[9]) / 2
    expect(sag).toBeLessThan(0.001)
    // it rests on the supports (top at y = 0.1: centre at 0.0 ± slop)
    expect(Math.abs(c.Position.y[beam])).toBeLessThan(0.01)
  })
})

describe('contacts, events and sensors per shape', () => {
  it('each part that lands raises its own begin, naming the body and the shape', () => {
    const world = rigidWorld()
    const ground = spawnBox(world, { x: 0, y: 0.5, width: 20, height: 1, type: 'static' })
    const e = spawnCompound(world, {
      y: -0.5,
      shapes: [
        { type: 'circle', x: -1, radius: 0.25 },
        { type: 'circle', x: 1, radius: 0.25 },
        { type: 'box', y: -0.5, width: 2.4, height: 0.2 },
      ],
    })
    const parts = shapesOf(world, e)
    expect(parts.length).toBe(3)
    const begun = new Set()
    for (let i = 0; i < 120; i++) {
      step(world)
      for (const r of contactsOf(world, e, 'begin')) {
        expect(r.other).toBe(ground)
        expect(r.otherShape).toBe(ground)
        expect(r.ny).toBeGreaterThan(0.99) // from e down to the ground
        begun.add(r.shape)
      }
      const C = world.contacts
      for (let k = 0; k < C.count; k++) {
        // manifolds record the bodies, keyed by shape pair
        expect([C.bodyA[k], C.bodyB[k]].sort()).toEqual([e, ground].sort())
        expect(parts).toContain(C.shapeA[k] === ground ? C.shapeB[k] : C.shapeA[k])
      }
    }
    // the two wheels landed; the bar above them never touched
    expect([...begun].sort()).toEqual([parts[0], parts[1]].sort())
    // parts of one body never collide with each other (the bar overlaps neither wheel here, but
    // no manifold ever names e twice)
    const C = world.contacts
    for (let k = 0; k < C.count; k++) expect(C.bodyA[k]).not.toBe(C.bodyB[k])
  })

  it('a sensor part on a dynamic body reports sensorBegin with its shape, and adds no mass', () => {
    const world = rigidWorld()
    const ground = spawnBox(world, { x: 0, y: 0.5, width: 20, height: 1, type: 'static' })
    const player = spawnCompound(world, {
      y: -2,
      shapes: [
        { type: 'box', width: 0.8, height: 1 },
        { type: 'box', y: 0.55, width: 0.6, height: 0.3, sensor: true },
      ],
    })
    const [body, foot] = shapesOf(world, player)
    // parts take the body's colour unless given their own
    expect(world.components.Renderable.color[foot]).toBe(world.components.Renderable.color[player])
    expect(world.components.Mass.mass[player]).toBeCloseTo(0.8, 12)
    let seen = null
    for (let i = 0; i < 120 && !seen; i++) {
      step(world)
      const l = world.events.sensorBegin
      for (let k = 0; k < l.count; k++) seen = { a: l.a[k], b: l.b[k], sa: l.shapeA[k], sb: l.shapeB[k] }
    }
    expect(seen).toEqual({ a: player, b: ground, sa: foot, sb: ground })
    // the foot makes no contact: the body part stands on the ground
    for (let i = 0; i < 60; i++) step(world)
    const C = world.contacts
    for (let k = 0; k < C.count; k++) expect([C.shapeA[k], C.shapeB[k]]).not.toContain(foot)
    expect([...Array(C.count).keys()].some((k) => C.shapeA[k] === body || C.shapeB[k] === body)).toBe(true)
    // removing the body ends the overlap, naming the body and the shape
    removeBody(world, player)
    step(world)
    const l = world.events.sensorEnd
    expect(l.count).toBe(1)
    expect([l.a[0], l.shapeA[0], l.b[0]]).toEqual([player, foot, ground])
  })
})

describe('queries hit the right part', () => {
  /** a dumbbell: two discs r = 0.5 at x = ±2 around (0, -3), nothing between them */
  const dumbbell = () => {
    const world = rigidWorld()
    const e = spawnCompound(world, {
      x: 0,
      y: -3,
      type: 'static',
      shapes: [
        { type: 'circle', x: -2, radius: 0.5 },
        { type: 'circle', x: 2, radius: 0.5 },
      ],
    })
    return { world, e, parts: shapesOf(world, e) }
  }

  it('a ray hits the near disc with its outward normal; raycastAll lists both discs', () => {
    const { world, e, parts } = dumbbell()
    const hit = raycast(world, { x: -10, y: -3, dx: 20, dy: 0 })
    expect(hit?.entity).toBe(e)
    expect(hit?.shape).toBe(parts[0])
    expect(hit?.x).toBeCloseTo(-2.5, 12)
    expect(hit?.nx).toBeCloseTo(-1, 12)
    expect(hit?.ny).toBeCloseTo(0, 12)
    const back = raycast(world, { x: 10, y: -3, dx: -20, dy: 0 })
    expect(back?.shape).toBe(parts[1])
    expect(back?.x).toBeCloseTo(2.5, 12)
    expect(back?.nx).toBeCloseTo(1, 12)
    const all = raycastAll(world, { x: -10, y: -3, dx: 20, dy: 0 })
    expect(all.map((h) => [h.entity, h.shape])).toEqual([
      [e, parts[0]],
      [e, parts[1]],
    ])
  })

  it('a point in the gap between the parts finds nothing; a point in a part finds the body once', () => {
    const { world, e, parts } = dumbbell()
    expect(queryPoint(world, 0, -3)).toEqual([])
    expect(queryPoint(world, -2.2, -3.1)).toEqual([e])
    expect(queryPoint(world, 2.2, -3.1, { shapes: true })).toEqual([parts[1]])
    // the box around both parts: the body once, or both shapes
    expect(queryAABB(world, -3, -4, 3, -2)).toEqual([e])
    expect(queryAABB(world, -3, -4, 3, -2, { shapes: true })).toEqual(parts)
    // a box dropped through the gap passes; one above a disc lands on it
    expect(
      shapeCast(world, { type: 'box', width: 0.5, height: 0.5 }, { x: 0, y: -8 }, { x: 0, y: 10 }),
    ).toBeNull()
    const cast = shapeCast(world, { type: 'box', width: 0.5, height: 0.5 }, { x: 2, y: -8 }, { x: 0, y: 10 })
    expect(cast?.entity).toBe(e)
    expect(cast?.shape).toBe(parts[1])
    // the box's bottom (y + 0.25) meets the disc's top (−3.5) at y = −3.75: fraction 0.425
    expect(cast?.fraction).toBeCloseTo(0.425, 3)
  })

  it('queries follow a moving compound (after a step and a teleport)', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 } })
    const e = spawnCompound(world, {
      vx: 1,
      shapes: [
        { type: 'circle', x: -1, radius: 0.3 },
        { type: 'box', x: 1, width: 0.5, height: 0.5 },
      ],
    })
    const [disc, box] = shapesOf(world, e)
    const P = world.components.Position
    // the centre of mass is nearer the disc (0.28 m² at x = −1 against 0.25 m² at x = +1)
    const x0 = P.x[e]
    expect(x0).toBeCloseTo((0.25 - 0.09 * Math.PI) / (0.25 + 0.09 * Math.PI), 12)
    for (let i = 0; i < 60; i++) step(world)
    expect(P.x[e]).toBeCloseTo(x0 + 1, 9)
    expect(queryPoint(world, 0, 0, { shapes: true })).toEqual([disc]) // the disc is now at x = 0
    teleport(world, e, { x: 10, y: 0, angle: Math.PI })
    // turned half a turn: the disc, −1.06 m from the centre, is on its right now
    expect(queryPoint(world, 10 + 1 + x0, 0, { shapes: true })).toEqual([disc])
    expect(queryPoint(world, 10 - 1 - x0, 0, { shapes: true })).toEqual([box])
  })
})

describe('lifecycle', () => {
  it('spawning and removing 2000 compounds in contact leaks nothing: counts go back to zero, ids and vertex slots recycle', () => {
    const world = rigidWorld({ capacity: 512 })
    const ground = spawnBox(world, { x: 0, y: 0.5, width: 40, height: 1, type: 'static' })
    const base = world.q.colliders.dense.length
    const poolUsed = () => world.shapes.used
    let maxId = 0,
      firstPool = -1
    /** @type {number[]} */
    let live = []
    for (let round = 0; round < 200; round++) {
      for (let k = 0; k < 10; k++) {
        live.push(
          spawnCompound(world, {
            x: -9 + 2 * k,
            y: -0.3, // resting on the ground (the lowest points at y + 0.3)
            shapes: [
              { type: 'box', width: 0.6, height: 0.6 },
              { type: 'circle', x: 0.4, y: 0.1, radius: 0.2 },
              { type: 'polygon', vertices: [-0.4, 0.2, -0.1, 0.2, -0.25, -0.2] },
            ],
          }),
        )
      }
      for (let i = 0; i < 3; i++) step(world)
      if (round === 0) {
        expect(world.contacts.count).toBeGreaterThan(10) // each touches the ground with several parts
        firstPool = poolUsed()
      }
      for (const e of live) {
        maxId = Math.max(maxId, e, ...shapesOf(world, e))
        removeBody(world, e)
      }
      live = []
      step(world)
    }
    step(world)
    expect(world.contacts.count).toBe(0)
    expect(world.q.parts.dense.length).toBe(0)
    expect(world.q.compounds.dense.length).toBe(0)
    expect(world.q.colliders.dense.length).toBe(base)
    expect(world.q.bodies.dense).toEqual([ground])
    expect(world.broadphase?.sensors.pairs.size).toBe(0)
    expect(maxId).toBeLessThan(50) // 40 entities at a time: recycled ids, not new ones
    expect(poolUsed()).toBe(firstPool) // the polygon slots are reused
  })

  it('a snapshot of a world with compounds restores and continues bit for bit', () => {
    const world = rigidWorld()
    spawnBox(world, { x: 0, y: 0.5, width: 20, height: 1, type: 'static' })
    for (let i = 0; i < 6; i++)
      spawnConcave(world, { x: -5 + 2 * i, y: -2 - i, vertices: starOutline(), angle: i })
    spawnCompound(world, {
      x: 0,
      y: -8,
      shapes: [
        { type: 'capsule', x1: -1, y1: 0, x2: 1, y2: 0, radius: 0.2 },
        { type: 'circle', x: 1.2, radius: 0.3, sensor: true },
      ],
    })
    for (let i = 0; i < 120; i++) step(world)
    const snap = JSON.parse(JSON.stringify(snapshot(world)))
    const copy = restore(snap, { systems: rigidBodySystems })
    for (let i = 0; i < 120; i++) {
      step(world)
      step(copy)
    }
    const a = world.components,
      b = copy.components
    const n = world.settings.capacity
    for (const k of /** @type {const} */ (['Position', 'Velocity'])) {
      expect(Buffer.from(b[k].x.buffer, 0, 8 * n).equals(Buffer.from(a[k].x.buffer, 0, 8 * n))).toBe(true)
      expect(Buffer.from(b[k].y.buffer, 0, 8 * n).equals(Buffer.from(a[k].y.buffer, 0, 8 * n))).toBe(true)
    }
    expect(Array.from(b.Angle.value)).toEqual(Array.from(a.Angle.value))
    expect(copy.contacts.count).toBe(world.contacts.count)
    // a tampered part link is rejected, naming the field
    const bad = JSON.parse(JSON.stringify(snapshot(world)))
    const fields = bad.components.Shape.fields
    const bytes = new Uint8Array(Buffer.from(fields.body.data, 'base64'))
    const body = new Int32Array(bytes.buffer)
    const part = world.q.parts.dense[0]
    body[part] = part
    fields.body.data = Buffer.from(bytes).toString('base64')
    expect(() => restore(bad, { systems: rigidBodySystems })).toThrow(
      `components.Shape.body of entity ${part} must be a live compound body, got ${part}`,
    )
  })

  it('removing a part directly is an error naming the body; setBodyType turns a static compound dynamic with its parts’ mass', () => {
    const world = rigidWorld()
    const e = spawnCompound(world, {
      type: 'static',
      shapes: [
        { type: 'box', x: -0.5, width: 1, height: 1, density: 2 },
        { type: 'box', x: 0.5, width: 1, height: 1, density: 2 },
      ],
    })
    const [p] = shapesOf(world, e)
    expect(() => removeBody(world, p)).toThrow(`removeBody: e ${p} is a shape of compound body ${e}`)
    setBodyType(world, e, 'dynamic')
    const M = world.components.Mass
    expect(M.mass[e]).toBeCloseTo(4, 12)
    expect(M.inertia[e]).toBeCloseTo((4 * (4 + 1)) / 12, 12)
  })
})

describe('sleep, wake and long runs', () => {
  it('a resting compound falls asleep, and a ball thrown at it wakes it and moves it', () => {
    const world = rigidWorld()
    spawnBox(world, { x: 0, y: 0.5, width: 40, height: 1, type: 'static' })
    const star = spawnConcave(world, { x: 0, y: -1.5, vertices: starOutline() })
    let slept = -1
    for (let i = 0; i < 600 && slept < 0; i++) {
      step(world)
      if (world.q.sleeping.has(star)) slept = i
    }
    expect(slept).toBeGreaterThan(0)
    // the sleeping star's contacts are kept (unsolved) and its parts do not move
    const P = world.components.Position
    const x0 = P.x[star]
    for (let i = 0; i < 30; i++) step(world)
    expect(P.x[star]).toBe(x0)
    spawnCircle(world, { x: -6, y: -0.8, radius: 0.3, vx: 15, density: 5 })
    let woke = false
    for (let i = 0; i < 60; i++) {
      step(world)
      woke ||= !world.q.sleeping.has(star)
    }
    expect(woke).toBe(true)
    expect(P.x[star] - x0).toBeGreaterThan(0.05)
  })

  it('30 s of 24 concave and compound bodies piling up in a box: finite, none escape, all come to rest', () => {
    const world = rigidWorld()
    spawnBox(world, { x: 0, y: 0.5, width: 14, height: 1, type: 'static' })
    spawnBox(world, { x: -7.5, y: -5, width: 1, height: 12, type: 'static' })
    spawnBox(world, { x: 7.5, y: -5, width: 1, height: 12, type: 'static' })
    const L = [0, -1, 0.5, -1, 0.5, 0, 1.5, 0, 1.5, 0.5, 0, 0.5]
    const bodies = []
    for (let i = 0; i < 24; i++) {
      const x = -5 + (i % 6) * 2,
        y = -2 - 2 * Math.floor(i / 6)
      if (i % 3 === 0)
        bodies.push(spawnConcave(world, { x, y, angle: i, vertices: starOutline().map((v) => 0.6 * v) }))
      else if (i % 3 === 1) bodies.push(spawnConcave(world, { x, y, angle: i, vertices: L }))
      else
        bodies.push(
          spawnCompound(world, {
            x,
            y,
            angle: i,
            shapes: [
              { type: 'capsule', x1: -0.5, y1: 0, x2: 0.5, y2: 0, radius: 0.15 },
              { type: 'circle', x: 0.6, radius: 0.25 },
              { type: 'box', x: -0.6, width: 0.3, height: 0.5, density: 3 },
            ],
          }),
        )
    }
    const { Position: P, Velocity: V } = world.components
    for (let i = 0; i < 1800; i++) step(world)
    for (const e of bodies) {
      expect(Number.isFinite(P.x[e]) && Number.isFinite(P.y[e])).toBe(true)
      expect(Math.abs(P.x[e])).toBeLessThan(7)
      expect(P.y[e]).toBeLessThan(0.1)
      expect(P.y[e]).toBeGreaterThan(-6)
      expect(Math.hypot(V.x[e], V.y[e])).toBeLessThan(0.05)
    }
  })
})

describe('addShape and removeShape', () => {
  it('adding a part gives the mass properties of the compound spawned with it, keeps the parts where they are and the momentum', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 } })
    const { Mass, Position, Velocity, AngularVelocity } = world.components
    const e = spawnCompound(world, {
      x: 1,
      y: 2,
      angle: 0.4,
      vx: 1,
      omega: 0.5,
      shapes: [{ type: 'box', width: 2, height: 1 }],
    })
    // a disc 1.5 m along the box's x axis, in the body frame from the centre of mass (the box's centre)
    const disc = addShape(world, e, { type: 'circle', x: 1.5, radius: 0.5, density: 2 })
    const ref = spawnCompound(world, {
      x: 1,
      y: 2,
      angle: 0.4,
      shapes: [
        { type: 'box', width: 2, height: 1 },
        { type: 'circle', x: 1.5, radius: 0.5, density: 2 },
      ],
    })
    expect(Mass.mass[e]).toBeCloseTo(Mass.mass[ref], 12)
    expect(Mass.inertia[e]).toBeCloseTo(Mass.inertia[ref], 12)
    expect(Position.x[e]).toBeCloseTo(Position.x[ref], 12)
    expect(Position.y[e]).toBeCloseTo(Position.y[ref], 12)
    expect(shapesOf(world, e)).toEqual([shapesOf(world, e)[0], disc])
    // the new centre moves with the velocity its point had: v + ω × r
    const rx = Position.x[e] - 1,
      ry = Position.y[e] - 2
    expect(Velocity.x[e]).toBeCloseTo(1 - 0.5 * ry, 12)
    expect(Velocity.y[e]).toBeCloseTo(0.5 * rx, 12)
    expect(AngularVelocity.value[e]).toBe(0.5)
    // removing it again gives back the box alone, where it was (moved by the motion only)
    const box = spawnBox(world, { x: 5, width: 2, height: 1 })
    removeShape(world, disc)
    expect(Mass.mass[e]).toBeCloseTo(Mass.mass[box], 12)
    expect(Mass.inertia[e]).toBeCloseTo(Mass.inertia[box], 12)
    expect(Position.x[e]).toBeCloseTo(1, 12)
    expect(Position.y[e]).toBeCloseTo(2, 12)
    expect(Velocity.x[e]).toBeCloseTo(1, 12)
    expect(Velocity.y[e]).toBeCloseTo(0, 12)
  })

  it('a part knocked off a resting compound ends its contact (naming the shape); the rest falls on', () => {
    const world = rigidWorld()
    const ground = spawnBox(world, { x: 0, y: 0.5, width: 20, height: 1, type: 'static' })
    // a table: top and two legs; the legs stand on the ground
    const table = spawnCompound(world, {
      y: -1,
      shapes: [
        { type: 'box', y: -0.45, width: 3, height: 0.1 },
        { type: 'box', x: -1.4, y: 0.05, width: 0.2, height: 0.9 },
        { type: 'box', x: 1.4, y: 0.05, width: 0.2, height: 0.9 },
      ],
    })
    const [, left] = shapesOf(world, table)
    for (let i = 0; i < 120; i++) step(world)
    const Y = world.components.Position.y
    const y0 = Y[table]
    removeShape(world, left)
    step(world)
    const ended = contactsOf(world, table, 'end')
    expect(ended.length).toBeGreaterThan(0)
    for (const r of ended) {
      expect(r.shape).toBe(left)
      expect(r.other).toBe(ground)
    }
    expect(() => removeShape(world, left)).toThrow(
      `removeShape: shape must be the entity id of a live shape, got ${left} (removed, or never spawned)`,
    )
    // one leg left: the table tips over onto its top's end
    for (let i = 0; i < 180; i++) step(world)
    expect(Math.abs(world.components.Angle.value[table])).toBeGreaterThan(0.2)
    expect(Y[table]).not.toBeCloseTo(y0, 2)
    expect(shapesOf(world, table).length).toBe(2)
  })

  it('bad input: not a compound, a body id for removeShape, the last part, a part that would leave no mass', () => {
    const world = rigidWorld()
    const box = spawnBox(world, { width: 1, height: 1 })
    expect(() => addShape(world, box, { type: 'circle', radius: 1 })).toThrow(
      `addShape: e must be a compound body (spawnCompound, spawnConcave), got ${box} (a body with its own single shape)`,
    )
    const e = spawnCompound(world, { shapes: [{ type: 'circle', radius: 0.5 }] })
    const [only] = shapesOf(world, e)
    expect(() => removeShape(world, e)).toThrow(
      `removeShape: shape must be a part of a compound body (shapesOf), got ${e} (a body: use removeBody)`,
    )
    expect(() => removeShape(world, only)).toThrow(`removeShape: shape ${only} is the last part of body ${e}`)
    expect(() => addShape(world, e, { type: 'circle', radius: Number.NaN })).toThrow(
      'addShape: part.radius must be a finite number, got NaN',
    )
    const sensor = addShape(world, e, { type: 'box', width: 1, height: 1, sensor: true })
    expect(() => removeShape(world, only)).toThrow(`removeShape: body ${e} would have mass 0 kg`)
    expect(shapesOf(world, e)).toEqual([only, sensor])
    expect(world.components.Mass.mass[e]).toBeCloseTo(Math.PI * 0.25, 12)
  })
})

describe('bad input', () => {
  it('throws naming the function, the field and the value, and leaves the world unchanged', () => {
    const world = rigidWorld()
    const before = world.q.colliders.dense.length
    const idsBefore = world.q.bodies.dense.length
    /** @type {[any, string][]} */
    const cases = [
      [{ shapes: [] }, 'spawnCompound: shapes must be a non-empty array'],
      [{}, 'spawnCompound: shapes must be a non-empty array'],
      [
        { shapes: [{ type: 'star' }] },
        "spawnCompound: shapes[0].type must be 'circle', 'box', 'polygon' or 'capsule', got star",
      ],
      [
        {
          shapes: [
            { type: 'circle', radius: 1 },
            { type: 'polygon', vertices: [0, 0, 2, 0, 1, 0.2, 2, 2, 0, 2] },
          ],
        },
        'spawnCompound: shapes[1].vertices',
      ],
      [
        { shapes: [{ type: 'circle', radius: 1, density: 0 }] },
        'spawnCompound: a dynamic compound needs mass > 0, got 0 kg',
      ],
      [
        { shapes: [{ type: 'circle', radius: 1, sensor: true }] },
        'spawnCompound: a dynamic compound needs mass > 0',
      ],
      [
        { shapes: [{ type: 'circle', x: Number.NaN, radius: 1 }] },
        'spawnCompound: shapes[0].x must be a finite number, got NaN',
      ],
      [
        { shapes: [{ type: 'box', width: 1, height: 1, y: Infinity }] },
        'spawnCompound: shapes[0].y must be a finite number, got Infinity',
      ],
      [{ shapes: [{ type: 'circle', radius: -1 }] }, 'spawnCompound: shapes[0].radius must be > 0, got -1'],
      [
        { shapes: [{ type: 'circle', radius: 1, width: 2 }] },
        "spawnCompound: shapes[0]: a circle part takes radius, not 'width'",
      ],
      [
        { shapes: [{ type: 'circle', radius: 1, colour: 2 }] },
        "spawnCompound: shapes[0]: unknown option 'colour'",
      ],
      [{ shapes: [{ type: 'circle', radius: 1 }], spin: 1 }, "spawnCompound: unknown option 'spin'"],
      [
        { shapes: [{ type: 'circle', radius: 1, layer: -1 }] },
        'spawnCompound: shapes[0].layer must be a 32-bit unsigned integer, got -1',
      ],
      [
        { shapes: [{ type: 'circle', radius: 1 }], x: Number.NaN },
        'spawnCompound: x must be a finite number, got NaN',
      ],
      [
        { shapes: [{ type: 'capsule', x1: 0, y1: 0, x2: 0, y2: 0, radius: 1 }] },
        'spawnCompound: shapes[0]: capsule endpoints must differ',
      ],
      [{ shapes: [null] }, 'spawnCompound: shapes[0] must be an object'],
      [
        { shapes: [{ type: 'circle', radius: 1, color: 0x1000000 }] },
        'spawnCompound: shapes[0].color must be 0xRRGGBB, got 16777216',
      ],
    ]
    for (const [o, msg] of cases) expect(() => spawnCompound(world, o), msg).toThrow(msg)
    expect(() => spawnConcave(world, { vertices: [0, 0, 4, 0, 1, 3, 4, 3] })).toThrow(
      'spawnConcave: vertices must outline a simple polygon',
    )
    expect(() => spawnConcave(world, { vertices: [0, 0, 1, 1, 2, 2] })).toThrow(
      'spawnConcave: vertices have no area',
    )
    expect(() => spawnConcave(world, { vertices: [0, 0, 1, Number.NaN, 2, 0] })).toThrow(
      'spawnConcave: vertices[3] must be a finite number, got NaN',
    )
    expect(() => shapesOf(world, 3000)).toThrow('shapesOf: e must be the entity id of a live body, got 3000')
    expect(world.q.colliders.dense.length).toBe(before)
    expect(world.q.bodies.dense.length).toBe(idsBefore)
    expect(world.shapes.used).toBe(0)
    // capacity: a compound needs an id per part, checked before any is taken
    const small = rigidWorld({ capacity: 8 })
    const shapes = Array.from({ length: 10 }, (_, i) => ({
      type: /** @type {const} */ ('circle'),
      x: i,
      radius: 0.4,
    }))
    expect(() => spawnCompound(small, { shapes })).toThrow('spawnCompound: capacity exceeded')
    expect(small.q.bodies.dense.length).toBe(0)
  })
})

describe('decomposePolygon', () => {
  it('splits concave outlines into strictly convex pieces that tile them (areas sum, each piece convex)', () => {
    const outlines = [
      starOutline(),
      [0, -2, 1, -2, 1, 0, 3, 0, 3, 1, 0, 1],
      [-0.9, -0.2, 0.2, -0.2, 0.2, -0.6, 0.9, 0, 0.2, 0.6, 0.2, 0.2, -0.9, 0.2],
      // a comb: 4 teeth
      [0, 0, 4, 0, 4, 3, 3.5, 3, 3.5, 1, 2.5, 1, 2.5, 3, 2, 3, 2, 1, 1, 1, 1, 3, 0.5, 3, 0.5, 1, 0, 1],
    ]
    for (const outline of outlines) {
      const pieces = decomposePolygon(outline)
      let sum = 0
      for (const p of pieces) {
        const n = p.length / 2
        expect(n).toBeGreaterThanOrEqual(3)
        for (let i = 0; i < n; i++) {
          const a = i,
            b = (i + 1) % n,
            c = (i + 2) % n
          const cross =
            (p[2 * b] - p[2 * a]) * (p[2 * c + 1] - p[2 * b + 1]) -
            (p[2 * b + 1] - p[2 * a + 1]) * (p[2 * c] - p[2 * b])
          expect(cross).toBeGreaterThan(0)
        }
        sum += polygonArea(p)
      }
      expect(sum).toBeCloseTo(Math.abs(polygonArea(outline)), 12)
      // Hertel–Mehlhorn merges: far fewer pieces than the n − 2 triangles
      expect(pieces.length).toBeLessThan(outline.length / 2 - 2)
    }
    // a convex outline stays one piece
    expect(decomposePolygon([0, 0, 1, 0, 1, 1, 0, 1]).length).toBe(1)
  })
})
