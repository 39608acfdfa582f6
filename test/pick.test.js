import { describe, expect, it } from 'vitest'
import { createPhysicsWorld } from '../src/world.js'
import { spawnBox, spawnCapsule, spawnCircle, spawnPendulum, spawnSegment } from '../src/body.js'
import { hitCapsule, hitCircle, hitPolygon, pickBody, pointSegmentDistance } from '../src/app/pick.js'

describe('hit kernels', () => {
  it('circle: inside, on the rim, outside, and within the tolerance', () => {
    expect(hitCircle(0.5, 0, 0, 0, 1, 0)).toBe(true)
    expect(hitCircle(1, 0, 0, 0, 1, 0)).toBe(true)
    expect(hitCircle(1.01, 0, 0, 0, 1, 0)).toBe(false)
    expect(hitCircle(1.01, 0, 0, 0, 1, 0.02)).toBe(true)
  })

  it('segment distance: interior, beyond each end, degenerate segment', () => {
    expect(pointSegmentDistance(1, 2, 0, 0, 2, 0)).toBeCloseTo(2, 12)
    expect(pointSegmentDistance(-3, 4, 0, 0, 2, 0)).toBeCloseTo(5, 12)
    expect(pointSegmentDistance(5, 4, 0, 0, 2, 0)).toBeCloseTo(5, 12)
    expect(pointSegmentDistance(3, 4, 0, 0, 0, 0)).toBeCloseTo(5, 12)
  })

  it('capsule: rotated by 90° the long axis becomes vertical', () => {
    // local axis from (-1, 0) to (1, 0), radius 0.2; rotated +90° (clockwise on screen, +y down)
    expect(hitCapsule(0, 1.1, 0, 0, Math.PI / 2, -1, 0, 1, 0, 0.2, 0)).toBe(true)
    expect(hitCapsule(1.1, 0, 0, 0, Math.PI / 2, -1, 0, 1, 0, 0.2, 0)).toBe(false)
    expect(hitCapsule(1.1, 0, 0, 0, 0, -1, 0, 1, 0, 0.2, 0)).toBe(true)
  })

  it('polygon: square of half-size 1 at (5, 5), rotated 45°', () => {
    const verts = [-1, -1, 1, -1, 1, 1, -1, 1]
    // outward normals of that square in the same order as its edges
    const norms = [0, -1, 1, 0, 0, 1, -1, 0]
    const q = Math.PI / 4
    expect(hitPolygon(5, 5, 5, 5, 0, verts, norms, 0, 4, 0)).toBe(true)
    expect(hitPolygon(5.9, 5.9, 5, 5, 0, verts, norms, 0, 4, 0)).toBe(true)
    // the corner region (0.9, 0.9) leaves the square once it is turned by 45° (half-diagonal √2 along the axes)
    expect(hitPolygon(5.9, 5.9, 5, 5, q, verts, norms, 0, 4, 0)).toBe(false)
    expect(hitPolygon(5 + 1.4, 5, 5, 5, q, verts, norms, 0, 4, 0)).toBe(true)
    expect(hitPolygon(5 + 1.5, 5, 5, 5, q, verts, norms, 0, 4, 0)).toBe(false)
    expect(hitPolygon(6.05, 5, 5, 5, 0, verts, norms, 0, 4, 0.1)).toBe(true)
  })
})

describe('pickBody', () => {
  it('finds dynamic circles, boxes and capsules; ignores static bodies and empty space', () => {
    const w = createPhysicsWorld()
    const ball = spawnCircle(w, { x: 0, y: 0, radius: 0.5 })
    const box = spawnBox(w, { x: 3, y: 0, width: 2, height: 1, angle: Math.PI / 2 })
    const cap = spawnCapsule(w, { x1: 6, y1: 0, x2: 8, y2: 0, radius: 0.25 })
    spawnSegment(w, { x1: -10, y1: 2, x2: 10, y2: 2 })
    spawnCircle(w, { x: 0, y: 5, radius: 1, type: 'static' })
    expect(pickBody(w, 0.2, 0.2)).toBe(ball)
    // the box is 2 wide and 1 high, turned upright: (3, 0.9) is inside, (3.9, 0) is not
    expect(pickBody(w, 3, 0.9)).toBe(box)
    expect(pickBody(w, 3.9, 0)).toBe(0)
    expect(pickBody(w, 8.2, 0)).toBe(cap)
    expect(pickBody(w, 0, 2)).toBe(0) // static wall
    expect(pickBody(w, 0, 5)).toBe(0) // static disc
    expect(pickBody(w, 20, 20)).toBe(0)
  })

  it('uses the tolerance, and prefers an exact hit over a near miss', () => {
    const w = createPhysicsWorld()
    const a = spawnCircle(w, { x: 0, y: 0, radius: 0.1 })
    const b = spawnCircle(w, { x: 0.35, y: 0, radius: 0.2 })
    expect(pickBody(w, -0.15, 0)).toBe(0)
    expect(pickBody(w, -0.15, 0, 0.1)).toBe(a)
    // (0.16, 0) is inside b and only within tolerance of a
    expect(pickBody(w, 0.16, 0, 0.1)).toBe(b)
  })

  it('higher render layer wins where bodies overlap', () => {
    const w = createPhysicsWorld()
    spawnCircle(w, { x: 0, y: 0, radius: 1, renderLayer: 0 })
    const top = spawnCircle(w, { x: 0.5, y: 0, radius: 1, renderLayer: 2 })
    expect(pickBody(w, 0.1, 0)).toBe(top)
  })

  it('picks a pendulum bob (kinematic, swung by pendulumMotion)', () => {
    const w = createPhysicsWorld()
    const bob = spawnPendulum(w, { length: 2, theta: 0, radius: 0.15 })
    expect(pickBody(w, 0.05, 2)).toBe(bob)
    expect(pickBody(w, 0, 1)).toBe(0)
  })
})

describe('picking a compound body', () => {
  it('picks the body by any of its parts, turned with it, and not in the gap between them', async () => {
    const { spawnCompound } = await import('../src/compound.js')
    const w = createPhysicsWorld()
    // a dumbbell turned a quarter turn: its discs at (0, ±2) around (5, 0)
    const e = spawnCompound(w, {
      x: 5,
      angle: Math.PI / 2,
      shapes: [
        { type: 'circle', x: -2, radius: 0.5 },
        { type: 'box', x: 2, width: 1, height: 1 },
      ],
    })
    expect(pickBody(w, 5, -2.3)).toBe(e) // the disc, now above the centre
    expect(pickBody(w, 5.4, 2.4)).toBe(e) // the box, below it
    expect(pickBody(w, 5, 0)).toBe(0) // the gap between the parts
    expect(pickBody(w, 3, 0)).toBe(0) // where the disc was before the turn
  })
})
