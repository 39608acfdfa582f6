import { describe, expect, it } from 'vitest'
import {
  addShape,
  attachPipeline,
  createPhysicsWorld,
  overlapShape,
  removeJoint,
  removeShape,
  restore,
  setBodyType,
  setVelocity,
  shapesOf,
  snapshot,
  spawnBox,
  spawnCircle,
  spawnCompound,
  spawnRevoluteJoint,
  step,
  teleport,
} from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'

// Issue 28, defects 3 and 4: every change to a body or shape that something sleeps against wakes
// what touches it (before the change and at its new place or shape), and a kinematic body that
// stands still is, for sleep, a floor like any other.

/** @param {Partial<import('../src/settings.js').WorldSettings>} [settings] */
function world0(settings = {}) {
  const world = createPhysicsWorld({ capacity: 256, ...settings })
  attachPipeline(world, rigidBodySystems)
  return world
}

/** @param {import('../src/world.js').PhysicsWorld} world @param {number} e */
const asleep = (world, e) => world.q.sleeping.has(e)

/** @param {import('../src/world.js').PhysicsWorld} world @param {number} max */
function stepUntilAsleep(world, max) {
  for (let i = 0; i < max; i++) {
    step(world)
    if (world.q.awake.dense.length === 0) return true
  }
  return false
}

/**
 * A 4 × 4 pile of 1 m boxes on a static ground (top at y = 0; y points down), asleep.
 * @param {import('../src/world.js').PhysicsWorld} world
 */
function sleepingPile(world) {
  spawnBox(world, { x: 0, y: 0.5, width: 40, height: 1, type: 'static' })
  const boxes = []
  for (let row = 0; row < 4; row++)
    for (let col = 0; col < 4; col++)
      boxes.push(spawnBox(world, { x: col - 1.5, y: -0.5 - row, width: 1, height: 1 }))
  expect(stepUntilAsleep(world, 600)).toBe(true)
  for (const b of boxes) expect(asleep(world, b)).toBe(true)
  return boxes
}

// the block put into the pile: 1 × 1 m, centred on the seam between the two middle boxes of the
// second row from the top (it overlaps both by half their width)
const BLOCK = { x: 0, y: -2.5, width: 1, height: 1 }

/**
 * The boxes overlapping the block by more than 1 cm (an exact shape test, independent of the
 * contact store: a query box 2 cm smaller than the block).
 * @param {import('../src/world.js').PhysicsWorld} world @param {number} block @param {number[]} boxes
 */
function overlapping(world, block, boxes) {
  const P = world.components.Position
  const hits = overlapShape(
    world,
    { type: 'box', width: BLOCK.width - 0.02, height: BLOCK.height - 0.02 },
    { x: P.x[block], y: P.y[block], angle: world.components.Angle.value[block] },
  )
  return hits.filter((e) => boxes.includes(e))
}

/**
 * After the block is in: the boxes it overlaps wake at the next step, and after 2 s none overlaps it.
 * @param {import('../src/world.js').PhysicsWorld} world @param {number} block @param {number[]} boxes
 */
function expectPushedOut(world, block, boxes) {
  const inside = overlapping(world, block, boxes)
  expect(inside.length).toBe(2) // the scenario: it overlaps two boxes
  step(world)
  for (const b of inside) expect(asleep(world, b)).toBe(false)
  for (let i = 0; i < 120; i++) step(world)
  expect(overlapping(world, block, boxes)).toEqual([])
}

describe('a change under a sleeping body wakes it (issue 28, defect 3)', () => {
  it('removeShape of the static part a sleeping crate rests on: the crate wakes and falls within 1 s', () => {
    const world = world0()
    spawnBox(world, { x: 0, y: 20, width: 40, height: 1, type: 'static' }) // far floor
    const shelf = spawnCompound(world, {
      x: 0,
      y: 0.5,
      type: 'static',
      shapes: [
        { type: 'box', x: -2, y: 0, width: 2, height: 1 },
        { type: 'box', x: 2, y: 0, width: 2, height: 1 },
      ],
    })
    const crate = spawnBox(world, { x: 2, y: -0.5, width: 1, height: 1 })
    const other = spawnBox(world, { x: -2, y: -0.5, width: 1, height: 1 })
    expect(stepUntilAsleep(world, 600)).toBe(true)
    const y0 = world.components.Position.y[crate]
    const right = shapesOf(world, shelf)[1]
    removeShape(world, right)
    step(world)
    expect(asleep(world, crate)).toBe(false)
    // what rests on the other part is not disturbed
    expect(asleep(world, other)).toBe(true)
    for (let i = 0; i < 59; i++) step(world)
    // 1 s of free fall is 4.9 m
    expect(world.components.Position.y[crate] - y0).toBeGreaterThan(4)
  })

  it('a static block teleported into a sleeping 16-box pile wakes the boxes it overlaps and is pushed out of', () => {
    const world = world0()
    const boxes = sleepingPile(world)
    const block = spawnBox(world, { x: 30, y: -0.5, width: 1, height: 1, type: 'static' })
    step(world)
    teleport(world, block, { x: BLOCK.x, y: BLOCK.y })
    expectPushedOut(world, block, boxes)
  })

  it('a static block spawned into a sleeping 16-box pile wakes the boxes it overlaps and is pushed out of', () => {
    const world = world0()
    const boxes = sleepingPile(world)
    const block = spawnBox(world, { ...BLOCK, type: 'static' })
    expectPushedOut(world, block, boxes)
  })

  it('a block spawned into a sleeping pile and made static by setBodyType wakes the boxes it overlaps', () => {
    const world = world0()
    const boxes = sleepingPile(world)
    const block = spawnBox(world, { ...BLOCK })
    setBodyType(world, block, 'static')
    expectPushedOut(world, block, boxes)
  })

  it('a static floor teleported away from under a sleeping pile: the pile falls', () => {
    const world = world0()
    spawnBox(world, { x: 0, y: 30, width: 40, height: 1, type: 'static' }) // far floor
    const floor = spawnBox(world, { x: 0, y: 0.5, width: 6, height: 1, type: 'static' })
    const boxes = []
    for (let row = 0; row < 3; row++)
      boxes.push(spawnBox(world, { x: 0, y: -0.5 - row, width: 1, height: 1 }))
    expect(stepUntilAsleep(world, 600)).toBe(true)
    const y0 = boxes.map((b) => world.components.Position.y[b])
    teleport(world, floor, { x: 20 })
    step(world)
    for (const b of boxes) expect(asleep(world, b)).toBe(false)
    for (let i = 0; i < 59; i++) step(world)
    // 1 s of free fall is 4.9 m
    for (let i = 0; i < boxes.length; i++)
      expect(world.components.Position.y[boxes[i]] - y0[i]).toBeGreaterThan(4)
  })

  it('a joint added to or removed from a sleeping body wakes it', () => {
    const world = world0()
    spawnBox(world, { x: 0, y: 0.5, width: 40, height: 1, type: 'static' })
    const crate = spawnBox(world, { x: 0, y: -0.5, width: 1, height: 1 })
    const other = spawnBox(world, { x: 3, y: -0.5, width: 1, height: 1 })
    expect(stepUntilAsleep(world, 600)).toBe(true)
    const j = spawnRevoluteJoint(world, { a: crate, b: other, x: 1.5, y: -0.5 })
    expect(asleep(world, crate)).toBe(false)
    expect(asleep(world, other)).toBe(false)
    expect(stepUntilAsleep(world, 600)).toBe(true)
    removeJoint(world, j)
    expect(asleep(world, crate)).toBe(false)
    expect(asleep(world, other)).toBe(false)
  })
})

describe('a kinematic lift that stands still is slept on (issue 28, defect 4)', () => {
  it('a crate on a still lift falls asleep once in 10 s and stays asleep; moved 3 m, the lift carries it', () => {
    const world = world0()
    const lift = spawnBox(world, { x: 0, y: 0.5, width: 4, height: 1, type: 'kinematic' })
    const crate = spawnBox(world, { x: 0, y: -0.5, width: 1, height: 1 })
    let transitions = 0
    let was = asleep(world, crate)
    for (let i = 0; i < 600; i++) {
      step(world)
      const now = asleep(world, crate)
      if (now !== was) transitions++
      was = now
    }
    expect(transitions).toBe(1)
    expect(asleep(world, crate)).toBe(true)
    // up 3 m at 1 m/s (y points down), then stop
    setVelocity(world, lift, 0, -1)
    for (let i = 0; i < 180; i++) step(world)
    setVelocity(world, lift, 0, 0)
    for (let i = 0; i < 30; i++) step(world)
    const P = world.components.Position
    expect(P.y[lift]).toBeCloseTo(-2.5, 6)
    // the crate's bottom on the lift's top, within 1 mm
    expect(Math.abs(P.y[crate] + 0.5 - (P.y[lift] - 0.5))).toBeLessThan(1e-3)
  })
})

describe('a fully asleep world costs nothing per step (issue 28, the asleep cost)', () => {
  it('its step copies no manifold, walks no sleeping body and solves nothing; a ball dropped on it wakes it', () => {
    const world = world0()
    const boxes = sleepingPile(world)
    step(world) // the step after the last island fell asleep moves its manifolds to the asleep ones
    const C = world.contacts
    const count = C.count
    expect(count).toBeGreaterThan(16)
    const keys = C.key.slice(0, count)
    // the render's previous pose of a sleeping box, marked: a step that renews it walks the box
    const P = world.components.PrevPosition
    const b = boxes[5]
    const mark = P.x[b] + 0.25
    P.x[b] = mark
    for (let i = 0; i < 10; i++) {
      step(world)
      // the same store, the same manifolds in it: nothing was copied to the spare buffer
      expect(world.contacts).toBe(C)
      expect(world.contactsPrev.count).toBe(0)
      expect(C.count).toBe(count)
      expect(C.key.slice(0, count)).toEqual(keys)
      // nothing to solve, nothing awake
      expect(C.awakeCount).toBe(0)
      expect(world.q.awake.dense.length).toBe(0)
      expect(P.x[b]).toBe(mark)
    }
    // and it still wakes: a ball dropped on the pile
    const ball = spawnBox(world, { x: -1.5, y: -6, width: 0.5, height: 0.5, vy: 5 })
    for (let i = 0; i < 30; i++) step(world)
    expect(world.q.awake.has(ball)).toBe(true)
    expect(asleep(world, boxes[12])).toBe(false) // the top left box, struck
  })
})

describe('more changes something sleeps against', () => {
  it('addShape to a static compound: the sleeping box the new part overlaps wakes and is pushed out', () => {
    const world = world0()
    spawnBox(world, { x: 0, y: 0.5, width: 40, height: 1, type: 'static' })
    const post = spawnCompound(world, {
      x: -3,
      y: -1,
      type: 'static',
      shapes: [{ type: 'box', x: 0, y: 0, width: 1, height: 1 }],
    })
    const crate = spawnBox(world, { x: 0, y: -0.5, width: 1, height: 1 })
    expect(stepUntilAsleep(world, 600)).toBe(true)
    // a part reaching from the post into the crate's left half
    addShape(world, post, { type: 'box', x: 2.5, y: 0.5, width: 1, height: 1 })
    step(world)
    expect(asleep(world, crate)).toBe(false)
    for (let i = 0; i < 120; i++) step(world)
    // pushed right, out of the part (whose right side is at x = 0)
    expect(world.components.Position.x[crate]).toBeGreaterThan(0.49)
  })

  it('a still kinematic block teleported or spawned into a sleeping pile wakes the boxes it overlaps', () => {
    for (const how of ['teleport', 'spawn']) {
      const world = world0()
      const boxes = sleepingPile(world)
      let block
      if (how === 'spawn') block = spawnBox(world, { ...BLOCK, type: 'kinematic' })
      else {
        block = spawnBox(world, { x: 30, y: -0.5, width: 1, height: 1, type: 'kinematic' })
        step(world)
        teleport(world, block, { x: BLOCK.x, y: BLOCK.y })
      }
      expectPushedOut(world, block, boxes)
    }
  })
})

describe('a step at rest and snapshots', () => {
  it('a world restored from a snapshot taken at rest continues bit for bit as the original', () => {
    const world = world0()
    sleepingPile(world)
    for (let i = 0; i < 5; i++) step(world) // at rest now
    const copy = restore(JSON.parse(JSON.stringify(snapshot(world))), { systems: rigidBodySystems })
    /** @param {import('../src/world.js').PhysicsWorld} w */
    const go = (w) => {
      for (let i = 0; i < 200; i++) {
        if (i === 20) spawnCircle(w, { x: -1.5, y: -8, radius: 0.3, vy: 8 })
        step(w)
      }
      return JSON.stringify(snapshot(w))
    }
    expect(go(copy)).toBe(go(world))
  })
})
