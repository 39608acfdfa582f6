import { describe, expect, it } from 'vitest'
import {
  applyImpulse,
  attachPipeline,
  createPhysicsWorld,
  removeBody,
  spawnBox,
  spawnCircle,
  spawnDistanceJoint,
  spawnRevoluteJoint,
  step,
} from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'

/** @param {Partial<import('../src/settings.js').WorldSettings>} [settings] */
function world0(settings = {}) {
  const world = createPhysicsWorld({ capacity: 256, ...settings })
  attachPipeline(world, rigidBodySystems)
  return world
}

/**
 * Step until every dynamic body sleeps (or give up), collecting the begin/end events seen.
 * @param {import('../src/world.js').PhysicsWorld} world @param {number} max
 */
function stepUntilAsleep(world, max) {
  const events = { begin: 0, end: 0 }
  for (let i = 0; i < max; i++) {
    step(world)
    events.begin += world.events.begin.count
    events.end += world.events.end.count
    if (world.q.awake.dense.length === 0) return { asleep: true, steps: i + 1, events }
  }
  return { asleep: false, steps: max, events }
}

/**
 * Is (a, b) in the contact store as touching?
 * @param {import('../src/world.js').PhysicsWorld} world @param {number} a @param {number} b
 */
function touching(world, a, b) {
  const C = world.contacts
  for (let i = 0; i < C.count; i++) {
    const x = C.bodyA[i],
      y = C.bodyB[i]
    if ((x === a && y === b) || (x === b && y === a)) return C.touching[i] === 1
  }
  return false
}

describe('sleep does not change what touches what (issue 10, items 4 and 6)', () => {
  it('falling asleep raises no end event and waking raises no begin; sleeping pairs stay touching', () => {
    const world = world0()
    const ground = spawnBox(world, { x: 0, y: 0.5, width: 10, height: 1, type: 'static' })
    const low = spawnBox(world, { x: 0, y: -0.5, width: 1, height: 1 })
    const high = spawnBox(world, { x: 0, y: -1.5, width: 1, height: 1 })
    // settle first (the first touches raise their begin events), then let the stack fall asleep
    for (let i = 0; i < 10; i++) step(world)
    expect(touching(world, ground, low)).toBe(true)
    expect(touching(world, low, high)).toBe(true)
    const sleep = stepUntilAsleep(world, 600)
    expect(sleep.asleep).toBe(true)
    // a few more steps asleep: the static–sleeping and sleeping–sleeping pairs are still there
    let ends = sleep.events.end
    for (let i = 0; i < 30; i++) {
      step(world)
      ends += world.events.end.count
    }
    expect(ends).toBe(0)
    expect(touching(world, ground, low)).toBe(true)
    expect(touching(world, low, high)).toBe(true)
    // waking (a tiny impulse) is not a new touch
    applyImpulse(world, high, 1e-4, 0)
    let begins = 0
    for (let i = 0; i < 5; i++) {
      step(world)
      begins += world.events.begin.count
    }
    expect(world.q.sleeping.dense.length).toBe(0)
    expect(begins).toBe(0)
    expect(touching(world, ground, low)).toBe(true)
  })

  it('removing the ground under a sleeping pile wakes the pile, which falls', () => {
    const world = world0()
    const ground = spawnBox(world, { x: 0, y: 0.5, width: 10, height: 1, type: 'static' })
    const floor = spawnBox(world, { x: 0, y: 10.5, width: 10, height: 1, type: 'static' })
    const boxes = [0, 1, 2].map((i) => spawnBox(world, { x: 0, y: -0.5 - i, width: 1, height: 1 }))
    expect(stepUntilAsleep(world, 600).asleep).toBe(true)
    for (let i = 0; i < 30; i++) step(world) // asleep for a while: its contacts with the ground are old
    const y0 = boxes.map((b) => world.components.Position.y[b])
    removeBody(world, ground)
    for (let i = 0; i < 30; i++) step(world)
    // free fall for 0.5 s moves about ½·g·t² ≈ 1.2 m; the floor 10 m below is not reached yet
    for (let k = 0; k < boxes.length; k++)
      expect(world.components.Position.y[boxes[k]] - y0[k]).toBeGreaterThan(1)
    expect(world.q.sleeping.dense.length).toBe(0)
    expect(floor).toBeGreaterThan(0)
  })

  it('a fast body hitting a sleeping box moves it as it moves an awake one', () => {
    /** @param {boolean} enableSleep */
    const run = (enableSleep) => {
      const world = world0({ enableSleep })
      spawnBox(world, { x: 0, y: 0.5, width: 30, height: 1, type: 'static' })
      const box = spawnBox(world, { x: 4, y: -0.5, width: 1, height: 1, friction: 0 })
      for (let i = 0; i < 90; i++) step(world)
      const asleep = world.q.sleeping.has(box)
      spawnCircle(world, { x: 0, y: -0.5, radius: 0.3, vx: 14, friction: 0, density: 4, restitution: 0.3 })
      for (let i = 0; i < 30; i++) step(world)
      return { asleep, x: world.components.Position.x[box] }
    }
    const sleeping = run(true)
    const awake = run(false)
    expect(sleeping.asleep).toBe(true)
    expect(awake.asleep).toBe(false)
    // the awake box is pushed well along; the sleeping one must be too (it used to stay put)
    expect(awake.x).toBeGreaterThan(5.5)
    expect(Math.abs(sleeping.x - awake.x)).toBeLessThan(0.05 * (awake.x - 4))
  })
})

describe('sleeping joints', () => {
  it('a body hanging from a joint stays exactly at rest while asleep (found by the property test)', () => {
    const world = world0()
    const bob = spawnCircle(world, { x: 0, y: 1, radius: 0.2 })
    const box = spawnBox(world, { x: 0, y: 1.6, width: 0.3, height: 0.3 })
    spawnRevoluteJoint(world, { a: 0, b: bob, x: 0, y: 0 })
    spawnDistanceJoint(world, { a: bob, b: box })
    expect(stepUntilAsleep(world, 2000).asleep).toBe(true)
    for (let i = 0; i < 30; i++) step(world)
    const V = world.components.Velocity
    const W = world.components.AngularVelocity.value
    for (const e of [bob, box]) {
      expect(world.q.sleeping.has(e)).toBe(true)
      expect([V.x[e], V.y[e], W[e]]).toEqual([0, 0, 0])
    }
  })
})
