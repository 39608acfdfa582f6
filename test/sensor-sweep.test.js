import { describe, expect, it } from 'vitest'
import { attachPipeline, createPhysicsWorld, spawnBox, spawnCircle, step } from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'

/**
 * A ball shot along +x past a thin static sensor at x = 5; returns the sensor events seen.
 * @param {number} y ball height (the sensor spans y in [-1, 1])
 * @param {number} vx m/s
 * @param {'circle' | 'box'} shape
 */
function shoot(y, vx, shape) {
  const world = createPhysicsWorld({ capacity: 32, gravity: { x: 0, y: 0 } })
  attachPipeline(world, rigidBodySystems)
  const sensor = spawnBox(world, { x: 5, y: 0, width: 0.1, height: 2, type: 'static', sensor: true })
  const body =
    shape === 'circle'
      ? spawnCircle(world, { x: 0.05, y, radius: 0.05, vx })
      : spawnBox(world, { x: 0.05, y, width: 0.1, height: 0.1, vx })
  let begins = 0
  let ends = 0
  /** @type {number[]} */
  const ended = []
  for (let i = 0; i < 60; i++) {
    step(world)
    const { sensorBegin, sensorEnd } = world.events
    for (let k = 0; k < sensorBegin.count; k++)
      if (sensorBegin.a[k] === sensor && sensorBegin.b[k] === body) begins++
    for (let k = 0; k < sensorEnd.count; k++) {
      if (sensorEnd.a[k] === sensor && sensorEnd.b[k] === body) {
        ends++
        ended.push(world.components.Position.x[body])
      }
    }
  }
  return { begins, ends, ended, x: world.components.Position.x[body] }
}

describe('sensors see fast bodies (issue 10, item 7)', () => {
  // 40 m/s at 60 Hz is 0.67 m a step: no step ends with the 0.1 m ball inside the 0.1 m sensor
  // (its x at the ends of steps are 0.05 + 0.667·k: 4.72, 5.38)
  for (const shape of /** @type {const} */ (['circle', 'box'])) {
    it(`a ${shape} crossing a sensor in less than a step raises one begin and one end`, () => {
      const r = shoot(0, 40, shape)
      expect(r.x).toBeGreaterThan(20) // it flew through (a sensor does not stop it)
      expect(r.begins).toBe(1)
      expect(r.ends).toBe(1)
      expect(r.ended[0]).toBeGreaterThan(5.1) // the end comes once it is past
    })
  }
  it('a fast ball passing beside the sensor raises nothing', () => {
    const r = shoot(1.2, 40, 'circle')
    expect(r.begins).toBe(0)
    expect(r.ends).toBe(0)
  })
  it('a slow ball still begins and ends once', () => {
    const r = shoot(0, 8, 'circle')
    expect(r.begins).toBe(1)
    expect(r.ends).toBe(1)
  })
})

describe('sleep inside a sensor (issue 10, item 6)', () => {
  it('a body that falls asleep inside a sensor raises no sensorEnd', () => {
    const world = createPhysicsWorld({ capacity: 32 })
    attachPipeline(world, rigidBodySystems)
    spawnBox(world, { x: 0, y: 0.5, width: 10, height: 1, type: 'static' })
    const zone = spawnBox(world, { x: 0, y: -1, width: 4, height: 2, type: 'static', sensor: true })
    const box = spawnBox(world, { x: 0, y: -0.5, width: 1, height: 1 })
    let begins = 0
    let ends = 0
    for (let i = 0; i < 240; i++) {
      step(world)
      begins += world.events.sensorBegin.count
      ends += world.events.sensorEnd.count
    }
    expect(world.q.sleeping.has(box)).toBe(true)
    expect(begins).toBe(1)
    expect(ends).toBe(0)
    expect(zone).toBeGreaterThan(0)
  })
})

/**
 * A disc (r 0.05) from (0, 0) at `speed` along `deg` below +x (+y is down, no gravity) over a
 * thin static sensor slab (top at y = 0.2, 0.02 thick) spanning x in [x0, x1]; the sensor
 * events it raised in 10 steps.
 * @param {number} speed m/s @param {number} deg @param {number} x0 @param {number} x1
 */
function graze(speed, deg, x0, x1) {
  const world = createPhysicsWorld({ capacity: 32, gravity: { x: 0, y: 0 } })
  attachPipeline(world, rigidBodySystems)
  const th = (deg * Math.PI) / 180
  const sensor = spawnBox(world, {
    x: 0.5 * (x0 + x1),
    y: 0.21,
    width: x1 - x0,
    height: 0.02,
    type: 'static',
    sensor: true,
  })
  const body = spawnCircle(world, {
    x: 0,
    y: 0,
    radius: 0.05,
    vx: speed * Math.cos(th),
    vy: speed * Math.sin(th),
  })
  let begins = 0
  let ends = 0
  for (let i = 0; i < 10; i++) {
    step(world)
    const { sensorBegin, sensorEnd } = world.events
    for (let k = 0; k < sensorBegin.count; k++)
      if (sensorBegin.a[k] === sensor && sensorBegin.b[k] === body) begins++
    for (let k = 0; k < sensorEnd.count; k++) if (sensorEnd.a[k] === sensor && sensorEnd.b[k] === body) ends++
  }
  return { begins, ends }
}

describe('sensors see bodies that cross them at a grazing angle within one step', () => {
  // at 0.9° the disc's lowest point reaches the slab's top (0.15 m below it) after
  // 0.15 / tan(0.9°) = 9.55 m and has left its underside by 17.2 m: at 1500 m/s (25 m a step)
  // and 3000 m/s (50 m a step) both happen inside the first step, and no step ends with the disc
  // inside the 0.02 m slab. Advancing by gap / |d| closed 1.6% of the gap a
  // probe and gave up before the touch.
  for (const speed of [1500, 3000]) {
    it(`at ${speed} m/s, 0.9° onto a slab it passes through: one begin, one end`, () => {
      const r = graze(speed, 0.9, -10, 40)
      expect(r.begins).toBe(1)
      expect(r.ends).toBe(1)
    })
  }
  it('a disc on the same path over a slab that ends before the touch raises nothing', () => {
    // the slab ends at x = 9 (its corner 0.14 m above the disc's lowest point there)
    const r = graze(3000, 0.9, -10, 9)
    expect(r.begins).toBe(0)
    expect(r.ends).toBe(0)
  })
})
