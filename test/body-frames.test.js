// Body frames (issue 28 defects 5 and 6; docs/architecture.md "Body frames"): a body has an origin,
// its pose as the user gave it, and a centre of mass at a local offset from it. What is fixed to
// the body (joint anchors, the pointer's grip, rope ends, compound parts) lives in the body frame
// from the origin, so a change of mass (addShape, removeShape) moves none of it.
//
// The material points these tests follow (a pin, a grip, a pivot) are tracked through a part's
// world pose, Position + R·Shape.offset (the part's centre, as the kernels see it), so what they
// measure is where the body's matter is, not what the engine says about its own frames.
import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import * as api from '../src/index.js'
import {
  addShape,
  moveKinematic,
  removeShape,
  restore,
  shapesOf,
  snapshot,
  spawnCompound,
  spawnDistanceJoint,
  spawnRevoluteJoint,
  spawnRope,
  step,
  teleport,
} from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'
import { rigidWorld } from './helpers/rigid.js'

/** @typedef {import('../src/world.js').PhysicsWorld} PhysicsWorld */

/**
 * World centre of part p of its body: the body's centre of mass plus the part's offset from it,
 * turned with the body (the pose syncParts writes and the kernels read).
 * @param {PhysicsWorld} world @param {number} p
 */
function partCentre(world, p) {
  const c = world.components
  const b = c.Shape.body[p]
  const a = c.Angle.value[b]
  const cs = Math.cos(a),
    sn = Math.sin(a)
  return {
    x: c.Position.x[b] + cs * c.Shape.offsetX[p] - sn * c.Shape.offsetY[p],
    y: c.Position.y[b] + sn * c.Shape.offsetX[p] + cs * c.Shape.offsetY[p],
  }
}

/**
 * A material point of body b, fixed to part p: recorded by `mark` (its coordinates in the part's
 * frame), found again in the world by `where`.
 * @param {PhysicsWorld} world @param {number} p @param {number} x @param {number} y world point now
 */
function mark(world, p, x, y) {
  const c = world.components
  const a = c.Angle.value[c.Shape.body[p]]
  const cs = Math.cos(a),
    sn = Math.sin(a)
  const q = partCentre(world, p)
  const dx = x - q.x,
    dy = y - q.y
  const u = cs * dx + sn * dy,
    v = -sn * dx + cs * dy
  return {
    where() {
      const a2 = c.Angle.value[c.Shape.body[p]]
      const c2 = Math.cos(a2),
        s2 = Math.sin(a2)
      const q2 = partCentre(world, p)
      return { x: q2.x + c2 * u - s2 * v, y: q2.y + s2 * u + c2 * v }
    },
  }
}

/** @param {{x: number, y: number}} p @param {{x: number, y: number}} q */
const dist = (p, q) => Math.hypot(p.x - q.x, p.y - q.y)

/** A plank 2 m × 0.4 m whose origin is its left end, pinned there to the world. */
function pinnedPlank(settings = {}) {
  const world = rigidWorld({ gravity: { x: 0, y: 0 }, enableSleep: false, ...settings })
  const e = spawnCompound(world, {
    x: 1,
    y: -2,
    angle: 0.3,
    shapes: [{ type: 'box', x: 1, width: 2, height: 0.4 }],
  })
  const pin = { x: 1, y: -2 }
  const j = spawnRevoluteJoint(world, { a: 0, b: e, x: pin.x, y: pin.y })
  return { world, e, j, pin }
}

describe('defect 5: a change of parts moves nothing attached to the body', () => {
  it('addShape and removeShape on a pinned compound: the pin stays closed (< 1e-9 m), no part moves', () => {
    const { world, e, pin } = pinnedPlank()
    const [plank] = shapesOf(world, e)
    for (let i = 0; i < 10; i++) step(world)
    const pinPoint = mark(world, plank, pin.x, pin.y)
    const before = partCentre(world, plank)
    // a heavy weight at the far end: the centre of mass moves about 1.4 m along the plank
    const weight = addShape(world, e, { type: 'circle', x: 2.2, radius: 0.3, density: 20 })
    const weightAt = partCentre(world, weight)
    let worst = 0
    for (let i = 0; i < 60; i++) {
      step(world)
      worst = Math.max(worst, dist(pinPoint.where(), pin), dist(partCentre(world, plank), before))
    }
    expect(worst).toBeLessThan(1e-9)
    expect(dist(partCentre(world, weight), weightAt)).toBeLessThan(1e-9)
    removeShape(world, weight)
    for (let i = 0; i < 60; i++) {
      step(world)
      worst = Math.max(worst, dist(pinPoint.where(), pin), dist(partCentre(world, plank), before))
    }
    expect(worst).toBeLessThan(1e-9)
  })

  it('addShape and removeShape on a dragged compound: the grip stays as far from the pointer as it was', () => {
    const world = rigidWorld({ enableSleep: false })
    const e = spawnCompound(world, {
      x: 0,
      y: 0,
      shapes: [
        { type: 'box', width: 1, height: 1 },
        { type: 'box', x: 0.9, width: 0.8, height: 0.4 },
      ],
    })
    const [core] = shapesOf(world, e)
    // grab the core's corner region and hold the pointer still
    world.input.dragTarget = e
    world.input.pointerX = -0.3
    world.input.pointerY = -0.3
    const grip = mark(world, core, -0.3, -0.3)
    const pointer = { x: -0.3, y: -0.3 }
    for (let i = 0; i < 180; i++) step(world)
    const settled = dist(grip.where(), pointer)
    // it hangs from the grip, a few mm to cm below the pointer (a 5 Hz spring under gravity)
    expect(settled).toBeLessThan(0.05)
    const arm = addShape(world, e, { type: 'box', x: 1.8, width: 1.2, height: 0.3, density: 3 })
    let worst = 0
    for (let i = 0; i < 180; i++) {
      step(world)
      worst = Math.max(worst, dist(grip.where(), pointer))
    }
    // the heavier body swings to hang under the grip; the grip itself stays near the pointer
    expect(worst).toBeLessThan(0.05)
    removeShape(world, arm)
    for (let i = 0; i < 180; i++) {
      step(world)
      worst = Math.max(worst, dist(grip.where(), pointer))
    }
    expect(worst).toBeLessThan(0.05)
    expect(world.q.joints.dense.length).toBe(1)
  })

  it('random addShape / removeShape on a pinned and dragged compound at rest: pin and grip never move (property)', () => {
    const op = fc.oneof(
      fc.record({
        kind: fc.constant(/** @type {const} */ ('add')),
        x: fc.double({ min: -2, max: 3, noNaN: true }),
        y: fc.double({ min: -1.5, max: 1.5, noNaN: true }),
        r: fc.double({ min: 0.05, max: 0.5, noNaN: true }),
        density: fc.double({ min: 0.1, max: 30, noNaN: true }),
        box: fc.boolean(),
      }),
      fc.record({ kind: fc.constant(/** @type {const} */ ('remove')), pick: fc.nat() }),
      fc.record({ kind: fc.constant(/** @type {const} */ ('step')), n: fc.integer({ min: 1, max: 5 }) }),
    )
    fc.assert(
      fc.property(fc.array(op, { minLength: 1, maxLength: 25 }), (ops) => {
        const { world, e, pin } = pinnedPlank()
        const [plank] = shapesOf(world, e)
        // the pointer holds the plank's far end where it is: both joints are satisfied, at rest
        const c = world.components
        const a = c.Angle.value[e]
        const tip = { x: pin.x + 1.9 * Math.cos(a), y: pin.y + 1.9 * Math.sin(a) }
        world.input.dragTarget = e
        world.input.pointerX = tip.x
        world.input.pointerY = tip.y
        step(world)
        const pinPoint = mark(world, plank, pin.x, pin.y)
        const gripPoint = mark(world, plank, tip.x, tip.y)
        const plankAt = partCentre(world, plank)
        for (const o of ops) {
          if (o.kind === 'add')
            addShape(
              world,
              e,
              o.box
                ? { type: 'box', x: o.x, y: o.y, width: 2 * o.r, height: o.r, density: o.density }
                : { type: 'circle', x: o.x, y: o.y, radius: o.r, density: o.density },
            )
          else if (o.kind === 'remove') {
            const parts = shapesOf(world, e).filter((p) => p !== plank)
            if (parts.length > 0) removeShape(world, parts[o.pick % parts.length])
          } else for (let i = 0; i < o.n; i++) step(world)
          step(world)
          expect(dist(pinPoint.where(), pin)).toBeLessThan(1e-9)
          expect(dist(gripPoint.where(), tip)).toBeLessThan(1e-9)
          expect(dist(partCentre(world, plank), plankAt)).toBeLessThan(1e-9)
          // and the joints' own anchors, read back through the body frame, are where they were
          const J = c.Joint
          for (const j of world.q.joints.dense) {
            const wb = api.worldPoint(world, J.b[j], J.localBx[j], J.localBy[j])
            const target = J.type[j] === 4 ? tip : pin
            expect(dist(wb, target)).toBeLessThan(1e-9)
          }
        }
      }),
      { numRuns: 40, seed: 2804 },
    )
  })
})

describe('defect 6: bodies have an origin apart from their centre of mass', () => {
  /** an L of two boxes, placed from an origin at its corner */
  const L = [
    { type: /** @type {const} */ ('box'), x: 1, y: 0.25, width: 2, height: 0.5 },
    { type: /** @type {const} */ ('box'), x: 0.25, y: 1.25, width: 0.5, height: 1.5 },
  ]
  // area-weighted centroid (one density): areas 1 and 0.75
  const cx = (1 * 1 + 0.75 * 0.25) / 1.75,
    cy = (1 * 0.25 + 0.75 * 1.25) / 1.75

  it('spawnCompound keeps the origin it is given; centerOfMass is the area-weighted centroid from it', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 } })
    const e = spawnCompound(world, { x: 3, y: -1, angle: 0.7, shapes: L })
    const pose = api.bodyPose(world, e)
    expect(pose.x).toBeCloseTo(3, 12)
    expect(pose.y).toBeCloseTo(-1, 12)
    expect(pose.angle).toBe(0.7)
    const com = api.centerOfMass(world, e)
    expect(com.x).toBeCloseTo(cx, 12)
    expect(com.y).toBeCloseTo(cy, 12)
    const cs = Math.cos(0.7),
      sn = Math.sin(0.7)
    const wc = api.worldCenterOfMass(world, e)
    expect(wc.x).toBeCloseTo(3 + cs * cx - sn * cy, 12)
    expect(wc.y).toBeCloseTo(-1 + sn * cx + cs * cy, 12)
    // parts sit where they were placed from the origin
    const [a, b] = shapesOf(world, e)
    expect(
      dist(partCentre(world, a), { x: 3 + cs * 1 - sn * 0.25, y: -1 + sn * 1 + cs * 0.25 }),
    ).toBeLessThan(1e-12)
    expect(
      dist(partCentre(world, b), { x: 3 + cs * 0.25 - sn * 1.25, y: -1 + sn * 0.25 + cs * 1.25 }),
    ).toBeLessThan(1e-12)
    // worldPoint / localPoint convert through the origin
    const p = api.worldPoint(world, e, 0.25, 1.25)
    expect(dist(p, partCentre(world, b))).toBeLessThan(1e-12)
    const q = api.localPoint(world, e, p.x, p.y)
    expect(dist(q, { x: 0.25, y: 1.25 })).toBeLessThan(1e-12)
    // addShape places a part from the origin too, and the origin stays where it is
    const d = addShape(world, e, { type: 'circle', x: 2, y: 2, radius: 0.3 })
    expect(dist(partCentre(world, d), { x: 3 + cs * 2 - sn * 2, y: -1 + sn * 2 + cs * 2 })).toBeLessThan(
      1e-12,
    )
    expect(dist(api.bodyPose(world, e), { x: 3, y: -1 })).toBeLessThan(1e-12)
  })

  it('the spawn velocity is the origin’s: the centre moves at v + ω × R·c', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 } })
    const e = spawnCompound(world, { x: 0, y: 0, vx: 1, vy: -2, omega: 3, shapes: L })
    const V = world.components.Velocity
    expect(V.x[e]).toBeCloseTo(1 - 3 * cy, 12)
    expect(V.y[e]).toBeCloseTo(-2 + 3 * cx, 12)
  })

  it('teleport places the origin, turned by the angle about it', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 } })
    const e = spawnCompound(world, { x: 0, y: 0, shapes: L })
    teleport(world, e, { x: 5, y: 4, angle: -1.1 })
    const cs = Math.cos(-1.1),
      sn = Math.sin(-1.1)
    const [a] = shapesOf(world, e)
    expect(dist(partCentre(world, a), { x: 5 + cs * 1 - sn * 0.25, y: 4 + sn * 1 + cs * 0.25 })).toBeLessThan(
      1e-12,
    )
    const pose = api.bodyPose(world, e)
    expect(dist(pose, { x: 5, y: 4 })).toBeLessThan(1e-12)
    expect(pose.angle).toBe(-1.1)
    // x alone: the origin moves, its y and the angle stay
    teleport(world, e, { x: 6 })
    expect(dist(api.bodyPose(world, e), { x: 6, y: 4 })).toBeLessThan(1e-12)
  })

  it('a flipper spawned at its pivot and driven by moveKinematic turns about the pivot (< 1e-9 m)', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 9.81 } })
    const pivot = { x: 2, y: 3 }
    // a paddle reaching 1.4 m from the pivot, thicker near it: its centre of mass is ~0.6 m out
    const flipper = spawnCompound(world, {
      x: pivot.x,
      y: pivot.y,
      type: 'kinematic',
      shapes: [
        { type: 'circle', radius: 0.15 },
        { type: 'box', x: 0.7, width: 1.4, height: 0.12 },
      ],
    })
    const [hub] = shapesOf(world, flipper)
    const hubPoint = mark(world, hub, pivot.x, pivot.y)
    // a ball resting on it, so the flipper has something to hit
    api.spawnCircle(world, { x: 3, y: 2.7, radius: 0.15 })
    let worst = 0
    const dt = world.settings.dt
    for (let i = 0; i < 180; i++) {
      const t = (i + 1) * dt
      moveKinematic(world, flipper, pivot.x, pivot.y, 0.5 * Math.sin(6 * t))
      step(world)
      worst = Math.max(worst, dist(hubPoint.where(), pivot))
      expect(world.components.Angle.value[flipper]).toBeCloseTo(0.5 * Math.sin(6 * t), 12)
    }
    expect(worst).toBeLessThan(1e-9)
  })

  it('joint anchors are stored from the origin; an anchor left out is the origin', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 } })
    const e = spawnCompound(world, { x: 1, y: 1, angle: 0.4, shapes: L })
    const ball = api.spawnCircle(world, { x: 6, y: 1, radius: 0.2 })
    const cs = Math.cos(0.4),
      sn = Math.sin(0.4)
    // the world point of the body-frame point (2, 0.5) from the origin
    const px = 1 + cs * 2 - sn * 0.5,
      py = 1 + sn * 2 + cs * 0.5
    const j = spawnRevoluteJoint(world, { a: e, b: 0, x: px, y: py })
    const J = world.components.Joint
    expect(J.localAx[j]).toBeCloseTo(2, 12)
    expect(J.localAy[j]).toBeCloseTo(0.5, 12)
    const d = spawnDistanceJoint(world, { a: e, b: ball })
    expect(J.localAx[d]).toBeCloseTo(0, 12)
    expect(J.localAy[d]).toBeCloseTo(0, 12)
    expect(J.length[d]).toBeCloseTo(Math.hypot(6 - 1, 0), 12)
  })

  it('distance and rope joints take anchors in the body frame from the origin (localAnchorA/B), kept exactly', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 } })
    const e = spawnCompound(world, { x: 1, y: 1, angle: 0.4, shapes: L })
    const ball = api.spawnCircle(world, { x: 6, y: 1, radius: 0.2 })
    const d = spawnDistanceJoint(world, { a: e, b: ball, localAnchorA: { x: 0.3, y: 1.7 } })
    const J = world.components.Joint
    expect([J.localAx[d], J.localAy[d]]).toEqual([0.3, 1.7])
    const w = api.worldPoint(world, e, 0.3, 1.7)
    expect(J.length[d]).toBeCloseTo(Math.hypot(6 - w.x, 1 - w.y), 12)
    const r = api.spawnRopeJoint(world, { a: ball, b: e, localAnchorB: { x: 2, y: 0 } })
    expect([J.localBx[r], J.localBy[r]]).toEqual([2, 0])
    expect(() =>
      spawnDistanceJoint(world, { a: e, b: ball, anchorA: { x: 0, y: 0 }, localAnchorA: { x: 0, y: 0 } }),
    ).toThrow(
      "spawnDistanceJoint: give anchorA (a world point) or localAnchorA (in the body's frame), not both",
    )
  })

  it('a rope tied to a compound by its body alone hangs from the origin, and a change of parts does not move it', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 }, enableSleep: false })
    const e = spawnCompound(world, { x: 0, y: 0, type: 'static', shapes: L })
    const [a] = shapesOf(world, e)
    const r = spawnRope(world, { from: { body: e }, to: { x: 3, y: 0 }, segments: 4 })
    const J = world.components.Joint
    const pinJ = r.joints[0]
    const side = J.a[pinJ] === e ? 'A' : 'B'
    const lx = side === 'A' ? J.localAx[pinJ] : J.localBx[pinJ],
      ly = side === 'A' ? J.localAy[pinJ] : J.localBy[pinJ]
    expect(Math.hypot(lx, ly)).toBeLessThan(1e-12)
    const originPoint = mark(world, a, 0, 0)
    addShape(world, e, { type: 'circle', x: -2, y: -2, radius: 0.5 })
    for (let i = 0; i < 30; i++) step(world)
    // the first link's pinned end is still at the origin
    const link = r.links[0]
    const lb =
      side === 'A' ? { x: J.localBx[pinJ], y: J.localBy[pinJ] } : { x: J.localAx[pinJ], y: J.localAy[pinJ] }
    const end = api.worldPoint(world, link, lb.x, lb.y)
    expect(dist(end, originPoint.where())).toBeLessThan(1e-3)
    expect(dist(originPoint.where(), { x: 0, y: 0 })).toBeLessThan(1e-12)
  })

  it('a snapshot carries the body frames: restored after addShape it keeps the origin and continues bit for bit', () => {
    const { world, e } = pinnedPlank({ gravity: { x: 0, y: 9.81 } })
    addShape(world, e, { type: 'circle', x: 2.2, radius: 0.3, density: 20 })
    for (let i = 0; i < 20; i++) step(world)
    const snap = JSON.parse(JSON.stringify(snapshot(world)))
    const twin = restore(snap, { systems: rigidBodySystems })
    expect(api.bodyPose(twin, e)).toEqual(api.bodyPose(world, e))
    expect(api.centerOfMass(twin, e)).toEqual(api.centerOfMass(world, e))
    for (let i = 0; i < 60; i++) {
      step(world)
      step(twin)
    }
    expect(Array.from(twin.components.Position.x.subarray(0, 8))).toEqual(
      Array.from(world.components.Position.x.subarray(0, 8)),
    )
    expect(Array.from(twin.components.Angle.value.subarray(0, 8))).toEqual(
      Array.from(world.components.Angle.value.subarray(0, 8)),
    )
    // a snapshot without the body frames (made before they existed) is refused, naming them
    const old = JSON.parse(JSON.stringify(snapshot(world)))
    delete old.components.LocalCenter
    expect(() => restore(old, { systems: rigidBodySystems })).toThrow(/LocalCenter/)
  })
})
