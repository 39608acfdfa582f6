import { describe, expect, it } from 'vitest'
import { removeBody, runScene, spawnBox, spawnCircle, stepN } from '../src/index.js'
import pyramid from '../scenes/pyramid.js'
import rain from '../scenes/rain.js'
import { rigidWorld } from './helpers/rigid.js'
import { sceneResources } from '../scenes/resources.js'

describe('continuous collision (no tunnelling)', () => {
  it('a 0.05 m circle at 500 m/s never passes a 0.1 m thick static wall', () => {
    for (const angle of [0, 0.3, -0.6]) {
      const world = rigidWorld({ gravity: { x: 0, y: 0 }, enableSleep: false })
      spawnBox(world, { x: 10, y: 0, width: 0.1, height: 40, type: 'static' })
      const ball = spawnCircle(world, {
        x: 0,
        y: 0,
        radius: 0.05,
        vx: 500 * Math.cos(angle),
        vy: 500 * Math.sin(angle),
        restitution: 0,
      })
      const P = world.components.Position
      let maxX = -Infinity
      for (let i = 0; i < 120; i++) {
        stepN(world, 1)
        maxX = Math.max(maxX, P.x[ball])
      }
      expect(maxX).toBeLessThan(10 - 0.05 + 0.01) // stopped at the wall's near face (within slop)
    }
  })

  it('a 20 m/s bullet-tagged circle never passes a thin dynamic box', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 }, enableSleep: false })
    const plank = spawnBox(world, { x: 1, y: 0, width: 0.02, height: 2, density: 5 })
    const bullet = spawnCircle(world, { x: 0, y: 0, radius: 0.02, vx: 20, bullet: true, density: 5 })
    const P = world.components.Position
    let ok = true
    for (let i = 0; i < 120; i++) {
      stepN(world, 1)
      if (P.x[bullet] > P.x[plank]) ok = false
    }
    expect(ok).toBe(true)
    // and momentum went into the plank
    expect(world.components.Velocity.x[plank]).toBeGreaterThan(0)
  })

  it('the same non-bullet dynamic pair is allowed to tunnel (the bullet flag is what matters)', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 }, enableSleep: false })
    const plank = spawnBox(world, { x: 1, y: 0, width: 0.02, height: 2, density: 5 })
    const ball = spawnCircle(world, { x: 0, y: 0, radius: 0.02, vx: 200, density: 5 })
    stepN(world, 60)
    expect(world.components.Position.x[ball]).toBeGreaterThan(world.components.Position.x[plank])
  })
})

describe('deep overlap', () => {
  it('two boxes spawned 50% overlapping separate without NaN and without exceeding maxPushout', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 }, enableSleep: false, maxPushout: 3 })
    const a = spawnBox(world, { x: 0, y: 0, width: 1, height: 1 })
    const b = spawnBox(world, { x: 0.5, y: 0, width: 1, height: 1 })
    const P = world.components.Position,
      V = world.components.Velocity
    let maxSpeed = 0
    for (let i = 0; i < 120; i++) {
      stepN(world, 1)
      maxSpeed = Math.max(maxSpeed, Math.hypot(V.x[a], V.y[a]), Math.hypot(V.x[b], V.y[b]))
      expect(Number.isFinite(P.x[a] + P.x[b] + V.x[a] + V.x[b])).toBe(true)
    }
    expect(P.x[b] - P.x[a]).toBeGreaterThan(1 - 0.01)
    // push-out is split between the equal boxes: each at most maxPushout (no explosion)
    expect(maxSpeed).toBeLessThanOrEqual(3 + 1e-9)
  })
})

describe('sleeping', () => {
  it('a settled pyramid sleeps; a dropped ball wakes it; removing a bottom box wakes the ones above', () => {
    const { world } = runScene(pyramid, { seconds: 6, params: { base: 6 } })
    /** @type {number[]} */
    const boxes = sceneResources(world).pyramid.boxes
    const sleeping = () => boxes.filter((e) => world.q.sleeping.has(e)).length
    expect(sleeping()).toBe(boxes.length)
    // asleep costs nothing: no contact between sleeping bodies is tested or solved (they are kept,
    // unsolved, after the awake ones, so sleep changes nothing about what touches what)
    expect(world.contacts.awakeCount).toBe(0)
    expect(world.contacts.count).toBeGreaterThan(0)
    const top = boxes[boxes.length - 1]
    const P = world.components.Position
    spawnCircle(world, { x: P.x[top], y: P.y[top] - 2, radius: 0.3, density: 2 })
    stepN(world, 40)
    expect(sleeping()).toBe(0)
    // let it settle again, then pull a bottom box
    stepN(world, 600)
    expect(sleeping()).toBe(boxes.length)
    removeBody(world, boxes[0])
    expect(boxes.slice(1).every((e) => !world.q.sleeping.has(e))).toBe(true)
  })

  it('a 20-box-base pyramid (210 boxes) settles and falls asleep within 10 s', () => {
    const { world } = runScene(pyramid, { seconds: 10, params: { base: 20 } })
    expect(world.q.sleeping.dense.length).toBe(sceneResources(world).pyramid.boxes.length)
  })

  it('sleeping can be turned off per world', () => {
    const { world } = runScene(pyramid, { seconds: 6, params: { base: 4 }, settings: { enableSleep: false } })
    expect(world.q.sleeping.dense.length).toBe(0)
  })
})

describe('determinism', () => {
  it('the rain scene run twice gives bit-identical positions', () => {
    const run = () => {
      const { world } = runScene(rain, { seconds: 4, params: { count: 300 } })
      const P = world.components.Position
      return Buffer.concat([Buffer.from(P.x.buffer), Buffer.from(P.y.buffer)])
    }
    const a = run()
    const b = run()
    expect(a.equals(b)).toBe(true)
  })

  it('rain keeps every circle inside its box', () => {
    const { metrics } = runScene(rain, { seconds: 8, params: { count: 400 } })
    expect(metrics.escaped).toBe(0)
  })
})
