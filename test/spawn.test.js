import { getAllEntities } from 'bitecs'
import { describe, expect, it } from 'vitest'
import {
  createPhysicsWorld,
  spawnCircle,
  spawnParticle,
  spawnPendulum,
  spawnSpring,
  removeBody,
} from '../src/index.js'
import { loadScene } from '../src/scene.js'
import pendulum from '../scenes/pendulum.js'

/**
 * A copy of every typed array of every component, to prove a failed spawn changed nothing.
 * @param {import('../src/world.js').PhysicsWorld} world
 */
function snapshot(world) {
  const out = []
  for (const comp of Object.values(world.components)) {
    for (const arr of Object.values(comp))
      if (ArrayBuffer.isView(arr)) out.push(Array.from(/** @type {any} */ (arr)))
  }
  return { arrays: out, entities: [...getAllEntities(world)] }
}

describe('spawn validation: bad input throws, naming field and value, and changes nothing', () => {
  /** @type {[string, any, RegExp][]} */
  const cases = [
    [
      'mass ≤ 0 on a dynamic body',
      { x: 0, y: 0, radius: 1, mass: 0 },
      /spawnCircle: mass must be > 0, got 0/,
    ],
    ['negative mass', { x: 0, y: 0, radius: 1, mass: -2 }, /mass must be > 0, got -2/],
    ['NaN position', { x: Number.NaN, y: 0, radius: 1 }, /spawnCircle: x must be a finite number, got NaN/],
    [
      'Infinity velocity',
      { x: 0, y: 0, vy: Number.POSITIVE_INFINITY, radius: 1 },
      /vy must be a finite number, got Infinity/,
    ],
    ['radius ≤ 0', { x: 0, y: 0, radius: 0 }, /spawnCircle: radius must be > 0, got 0/],
    ['negative radius', { x: 0, y: 0, radius: -1 }, /radius must be > 0, got -1/],
    ['density 0', { x: 0, y: 0, radius: 1, density: 0 }, /density must be > 0, got 0/],
    ['restitution > 1', { x: 0, y: 0, radius: 1, restitution: 1.5 }, /restitution must be in 0..1, got 1.5/],
    [
      'unknown type',
      { x: 0, y: 0, radius: 1, type: 'floating' },
      /type must be 'dynamic', 'static' or 'kinematic', got 'floating'/,
    ],
    ['unknown option', { x: 0, y: 0, radius: 1, radious: 2 }, /unknown option 'radious'/],
  ]
  for (const [name, opts, msg] of cases) {
    it(name, () => {
      const world = createPhysicsWorld({ capacity: 64 })
      spawnCircle(world, { x: 1, y: 2, radius: 0.5 })
      const before = snapshot(world)
      expect(() => spawnCircle(world, /** @type {any} */ (opts))).toThrow(msg)
      expect(snapshot(world)).toEqual(before)
    })
  }

  it('unknown integrator is rejected when the world is made, naming the value', () => {
    expect(() => createPhysicsWorld({ integrator: 'leapfrog' })).toThrow(
      "integrator: unknown 'leapfrog'; expected one of euler, semi-implicit, verlet, rk4",
    )
    expect(() => loadScene(pendulum, { settings: { integrator: 'midpoint' } })).toThrow(/unknown 'midpoint'/)
  })

  it('unknown setting is rejected, listing the valid ones', () => {
    expect(() => createPhysicsWorld(/** @type {any} */ ({ substep: 4 }))).toThrow(
      /unknown setting 'substep'; valid settings are dt, substeps/,
    )
    expect(() => createPhysicsWorld({ dt: 0 })).toThrow('createPhysicsWorld: dt must be > 0, got 0')
    expect(() => createPhysicsWorld({ substeps: 2.5 })).toThrow(
      /substeps must be an integer in 1..64, got 2.5/,
    )
  })

  it('pendulum and spring validate too', () => {
    const world = createPhysicsWorld()
    expect(() => spawnPendulum(world, { length: -1, theta: 0 })).toThrow(
      'spawnPendulum: length must be > 0, got -1',
    )
    const a = spawnParticle(world, { x: 0, y: 0 })
    expect(() => spawnSpring(world, { a, b: 999, k: 10 })).toThrow(
      'spawnSpring: b must be the entity id of a live body, got 999',
    )
    const b = spawnParticle(world, { x: 1, y: 0 })
    expect(() => spawnSpring(world, { a, b, k: -1 })).toThrow('spawnSpring: k must be > 0, got -1')
  })
})

describe('capacity', () => {
  it('throws a clear error past capacity (stores never grow) and leaves the world intact', () => {
    const world = createPhysicsWorld({ capacity: 8 })
    const ids = []
    for (let i = 0; i < 7; i++) ids.push(spawnCircle(world, { x: i, y: 0, radius: 0.1 }))
    expect(Math.max(...ids)).toBe(7)
    const before = snapshot(world)
    expect(() => spawnCircle(world, { x: 0, y: 0, radius: 0.1 })).toThrow(
      /spawnCircle: capacity exceeded: the world holds entity ids below 8; create the world with a larger capacity/,
    )
    expect(snapshot(world)).toEqual(before)
    // A removed id is recycled, so there is room again.
    removeBody(world, ids[3])
    expect(spawnCircle(world, { x: 0, y: 0, radius: 0.1 })).toBe(ids[3])
  })

  it('the default capacity is the documented 16384 entity ids (src/world.js): 16383 bodies fit, one more throws', () => {
    const world = createPhysicsWorld()
    expect(world.settings.capacity).toBe(16384)
    let last = 0
    // id 0 is the world body: 16383 more fill ids 1..16383
    for (let i = 1; i < 16384; i++)
      last = spawnCircle(world, { x: i % 128, y: Math.floor(i / 128), radius: 0.1 })
    expect(last).toBe(16383)
    expect(() => spawnCircle(world, { x: 0, y: 0, radius: 0.1 })).toThrow(
      /spawnCircle: capacity exceeded: the world holds entity ids below 16384/,
    )
  })

  it('a recycled id gets every field rewritten', () => {
    const world = createPhysicsWorld()
    const a = spawnCircle(world, {
      x: 5,
      y: 6,
      vx: 3,
      radius: 2,
      restitution: 0.9,
      friction: 0.1,
      bullet: true,
    })
    removeBody(world, a)
    const b = spawnCircle(world, { x: 1, y: 1, radius: 0.5 })
    expect(b).toBe(a)
    const c = world.components
    expect(c.Velocity.x[b]).toBe(0)
    expect(c.Material.restitution[b]).toBe(0)
    expect(c.Material.friction[b]).toBe(0.6)
    expect(c.Circle.radius[b]).toBe(0.5)
    expect(c.Mass.mass[b]).toBeCloseTo(Math.PI * 0.25, 12)
    expect(c.Mass.inertia[b]).toBeCloseTo(0.5 * Math.PI * 0.25 * 0.25, 12)
  })
})
