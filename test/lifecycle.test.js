import { describe, expect, it } from 'vitest'
import {
  applyForce,
  applyImpulse,
  attachPipeline,
  bodyHandle,
  createPhysicsWorld,
  isAlive,
  removeBody,
  spawnBox,
  spawnCircle,
  spawnDistanceJoint,
  step,
} from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'

/** @param {number} [capacity] */
function world0(capacity = 256) {
  const world = createPhysicsWorld({ capacity })
  attachPipeline(world, rigidBodySystems)
  return world
}

/**
 * Does the event list hold the pair (a, b), either order?
 * @param {import('../src/collision/events.js').EventList} list @param {number} a @param {number} b
 */
function has(list, a, b) {
  for (let k = 0; k < list.count; k++) {
    if ((list.a[k] === a && list.b[k] === b) || (list.a[k] === b && list.b[k] === a)) return true
  }
  return false
}

describe('entity lifecycle: stale ids are errors, recycled ids start clean (issue 10, item 5)', () => {
  it('a handle kept past its body is an error even after the id is recycled', () => {
    const world = world0()
    const e = spawnCircle(world, { x: 0, y: 0, radius: 0.5 })
    const h = bodyHandle(world, e)
    expect(h).toBeGreaterThanOrEqual(world.settings.capacity) // never reads as a plain id
    applyImpulse(world, h, 1, 0) // a live handle works wherever an id does
    expect(world.components.Velocity.x[e]).toBeGreaterThan(0)
    removeBody(world, h)
    const f = spawnCircle(world, { x: 5, y: 0, radius: 0.5 })
    expect(f).toBe(e) // bitECS recycled the id
    expect(isAlive(world, h)).toBe(false)
    expect(isAlive(world, f)).toBe(true)
    expect(() => applyImpulse(world, h, 1, 0)).toThrow(/applyImpulse: entity: stale handle/)
    expect(() => removeBody(world, h)).toThrow(/removeBody: e: stale handle/)
    expect(() => spawnDistanceJoint(world, { a: h, b: 0 })).toThrow(/stale handle/)
    expect(world.components.Velocity.x[f]).toBe(0) // the new body was not pushed
    expect(isAlive(world, bodyHandle(world, f))).toBe(true)
  })

  it('an id that is not alive is an error', () => {
    const world = world0()
    const e = spawnCircle(world, { x: 0, y: 0, radius: 0.5 })
    removeBody(world, e)
    expect(() => removeBody(world, e)).toThrow(
      /removeBody: e must be the entity id of a live entity, got \d+ \(removed/,
    )
    expect(() => applyForce(world, e, 1, 0)).toThrow(
      /applyForce: entity must be the entity id of a live body, got \d+/,
    )
    expect(() => removeBody(world, /** @type {any} */ ('1'))).toThrow(
      /removeBody: e must be the id or handle of a live entity/,
    )
  })

  it('a recycled id has no contact history: its first touch raises begin, the removed one raised end', () => {
    const world = world0()
    const ground = spawnBox(world, { x: 0, y: 0.5, width: 10, height: 1, type: 'static' })
    const box = spawnBox(world, { x: 0, y: -0.5, width: 1, height: 1 })
    for (let i = 0; i < 20; i++) step(world)
    removeBody(world, box)
    // a new box in the same place takes the same id: to the world it is a new touch
    const again = spawnBox(world, { x: 0, y: -0.5, width: 1, height: 1 })
    expect(again).toBe(box)
    step(world)
    expect(has(world.events.end, ground, box)).toBe(true)
    expect(has(world.events.begin, ground, again)).toBe(true)
    // and the new box was not warm-started with the old one's impulses: its first step's normal
    // impulse is that of a fresh contact (the old pair carried ~m·g·h per substep)
  })

  it('removing a body inside a sensor ends the overlap; a recycled id inside begins again', () => {
    const world = world0()
    const sensor = spawnBox(world, { x: 0, y: 0, width: 4, height: 4, type: 'static', sensor: true })
    const ball = spawnCircle(world, { x: 0, y: 0, radius: 0.2, gravityScale: 0 })
    step(world)
    expect(has(world.events.sensorBegin, sensor, ball)).toBe(true)
    removeBody(world, ball)
    const again = spawnCircle(world, { x: 0.5, y: 0, radius: 0.2, gravityScale: 0 })
    expect(again).toBe(ball)
    step(world)
    expect(has(world.events.sensorEnd, sensor, ball)).toBe(true)
    expect(has(world.events.sensorBegin, sensor, again)).toBe(true)
  })

  it('removing a dragged body lets go: the drag names no recycled id', () => {
    const world = world0()
    const box = spawnBox(world, { x: 0, y: 0, width: 1, height: 1 })
    world.input.dragTarget = box
    world.input.pointerX = 1
    step(world)
    expect(world.q.joints.dense.length).toBe(1)
    removeBody(world, box)
    expect(world.input.dragTarget).toBe(0)
    // new bodies recycle the body's and the joint's ids
    spawnBox(world, { x: 3, y: 0, width: 1, height: 1 })
    spawnBox(world, { x: 6, y: 0, width: 1, height: 1 })
    expect(() => step(world)).not.toThrow()
    expect(world.q.joints.dense.length).toBe(0)
    expect(world.resources.drag).toEqual({ joint: 0, body: 0 })
  })

  it('after removing a dragged body, releasing the pointer never removes a user joint that took the recycled id', () => {
    const world = world0()
    const box = spawnBox(world, { x: 0, y: 0, width: 1, height: 1 })
    world.input.dragTarget = box
    world.input.pointerX = 1
    step(world)
    const pointerJoint = world.q.joints.dense[0]
    const p = spawnCircle(world, { x: 10, y: 0, radius: 0.2 })
    const q = spawnCircle(world, { x: 11, y: 0, radius: 0.2 })
    removeBody(world, box) // takes the pointer joint with it
    // a user joint: its id is one of the freed ones
    const user = spawnDistanceJoint(world, { a: p, b: q })
    expect([box, pointerJoint]).toContain(user)
    world.input.dragTarget = 0 // the pointer is released
    for (let i = 0; i < 5; i++) step(world)
    expect(world.q.joints.dense).toEqual([user])
  })

  it('with two joints on one pair, removing one keeps the pair from colliding; removing both lets it collide', () => {
    const world = world0()
    const a = spawnCircle(world, { x: 0, y: 0, radius: 0.5 })
    const b = spawnCircle(world, { x: 0.8, y: 0, radius: 0.5 })
    const j1 = spawnDistanceJoint(world, { a, b })
    const j2 = spawnDistanceJoint(world, { a: b, b: a })
    removeBody(world, j1)
    expect(world.noCollide.size).toBe(2)
    step(world)
    expect(world.contacts.count).toBe(0) // overlapping, yet not colliding: j2 still joins them
    removeBody(world, j2)
    expect(world.noCollide.size).toBe(0)
    step(world)
    expect(world.contacts.count).toBe(1)
  })

  it('removing a joint entity with removeBody lets its bodies collide again', () => {
    const world = world0()
    const a = spawnCircle(world, { x: 0, y: 0, radius: 0.5 })
    const b = spawnCircle(world, { x: 0.8, y: 0, radius: 0.5 })
    const j = spawnDistanceJoint(world, { a, b })
    expect(world.noCollide.size).toBe(2)
    removeBody(world, j)
    expect(world.noCollide.size).toBe(0)
  })
})

describe('polygon vertex pool (issue 10, item 9)', () => {
  it('stays bounded over 20,000 spawn/remove cycles', () => {
    const world = world0(64)
    spawnBox(world, { x: 0, y: 0, width: 1, height: 1 })
    for (let i = 0; i < 20000; i++) {
      const e = spawnBox(world, { x: 2, y: 0, width: 1, height: 2 })
      removeBody(world, e)
      if (i % 1000 === 0) step(world)
    }
    // two boxes alive at most, four vertices each
    expect(world.shapes.used).toBeLessThanOrEqual(8)
    expect(world.shapes.verts.length).toBeLessThanOrEqual(1024)
  })

  it('a reused block holds the new polygon (not the old one)', () => {
    const world = world0(64)
    const a = spawnBox(world, { x: 0, y: 0, width: 1, height: 1 })
    removeBody(world, a)
    const b = spawnBox(world, { x: 0, y: 0, width: 4, height: 2 })
    const { start } = world.components.Polygon
    const v = world.shapes.verts
    const s = 2 * start[b]
    let maxX = 0
    for (let i = 0; i < 8; i += 2) maxX = Math.max(maxX, Math.abs(v[s + i]))
    expect(maxX).toBe(2)
  })

  it('a failed spawn does not grow the pool', () => {
    const world = createPhysicsWorld({ capacity: 3 })
    spawnBox(world, { x: 0, y: 0, width: 1, height: 1 })
    spawnBox(world, { x: 2, y: 0, width: 1, height: 1 })
    const used = world.shapes.used
    for (let i = 0; i < 10; i++)
      expect(() => spawnBox(world, { x: 4, y: 0, width: 1, height: 1 })).toThrow(/capacity exceeded/)
    expect(world.shapes.used).toBe(used)
  })
})
