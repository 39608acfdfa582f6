import { describe, expect, it } from 'vitest'
import { pendulumPeriod, spawnBox, spawnCircle, stepN } from '../src/index.js'
import { spawnDistanceJoint, spawnRevoluteJoint } from '../src/joints.js'
import { spawnScreenBounds } from '../src/bounds.js'
import { rigidWorld } from './helpers/rigid.js'

describe('joints', () => {
  it('rigid distance joint pendulum (θ0 = 60°, L = 2 m, 60 Hz, 4 substeps): rod length within 1e-3 L, period within 0.05%, net energy at the turning points within 0.5% over 60 s, energy at every step within 0.5% + ωh/2 (0.96%)', () => {
    const L = 2,
      g = 9.81,
      th0 = Math.PI / 3
    const world = rigidWorld({ enableSleep: false })
    const bob = spawnCircle(world, { x: L * Math.sin(th0), y: L * Math.cos(th0), radius: 0.1, mass: 1 })
    spawnDistanceJoint(world, { a: 0, b: bob, anchorA: { x: 0, y: 0 }, length: L })
    const P = world.components.Position,
      V = world.components.Velocity
    const energy = () => 0.5 * (V.x[bob] ** 2 + V.y[bob] ** 2) - g * P.y[bob]
    const e0 = energy()
    const swing = g * L * (1 - Math.cos(th0)) // energy above the lowest point, per unit mass
    let worstLen = 0,
      worstE = 0
    let prevX = P.x[bob],
      prevT = 0,
      prevVx = 0
    const crossings = []
    const apexEnergy = [] // energy at the turning points, where the symplectic-Euler oscillation vanishes
    for (let i = 0; i < 3600; i++) {
      stepN(world, 1)
      worstLen = Math.max(worstLen, Math.abs(Math.hypot(P.x[bob], P.y[bob]) - L) / L)
      worstE = Math.max(worstE, Math.abs(energy() - e0) / swing)
      const x = P.x[bob]
      if (prevX < 0 && x >= 0) crossings.push(prevT + ((world.time - prevT) * -prevX) / (x - prevX))
      if (prevVx * V.x[bob] < 0) apexEnergy.push(energy())
      prevX = x
      prevT = world.time
      prevVx = V.x[bob]
    }
    const T = (crossings[crossings.length - 1] - crossings[0]) / (crossings.length - 1)
    const exact = pendulumPeriod(L, g, th0)
    expect(worstLen).toBeLessThan(1e-3)
    expect(Math.abs(T - exact) / exact).toBeLessThan(5e-4)
    // net energy change over 60 s, measured at the turning points
    expect(Math.abs(apexEnergy[apexEnergy.length - 1] - e0) / swing).toBeLessThan(5e-3)
    // instantaneous energy also includes semi-implicit Euler's bounded oscillation, ≈ ωh/2
    const omega = Math.sqrt(g / L),
      h = 1 / 240
    expect(worstE).toBeLessThan(5e-3 + (omega * h) / 2)
  })

  it('a spring distance joint oscillates at its set frequency (hertz, ζ = 0)', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 }, enableSleep: false, substeps: 8 })
    const b = spawnCircle(world, { x: 1.2, y: 0, radius: 0.05, mass: 1 })
    spawnDistanceJoint(world, { a: 0, b, anchorA: { x: 0, y: 0 }, length: 1, hertz: 2, dampingRatio: 0 })
    const P = world.components.Position
    let prev = P.x[b] - 1,
      prevT = 0
    const ups = []
    for (let i = 0; i < 600; i++) {
      stepN(world, 1)
      const x = P.x[b] - 1
      if (prev < 0 && x >= 0) ups.push(prevT + ((world.time - prevT) * -prev) / (x - prev))
      prev = x
      prevT = world.time
    }
    const T = (ups[ups.length - 1] - ups[0]) / (ups.length - 1)
    expect(Math.abs(T - 0.5) / 0.5).toBeLessThan(0.02)
  })

  it('revolute joint keeps two bodies pinned at the shared point', () => {
    const world = rigidWorld({ enableSleep: false })
    const a = spawnBox(world, { x: 0, y: 0, width: 2, height: 0.2, type: 'static' })
    const b = spawnBox(world, { x: 1.5, y: 0, width: 1, height: 0.2 })
    spawnRevoluteJoint(world, { a, b, x: 1, y: 0 })
    const P = world.components.Position,
      A = world.components.Angle
    let worst = 0
    for (let i = 0; i < 300; i++) {
      stepN(world, 1)
      // the pin on b: its centre minus half its length along its axis
      const px = P.x[b] - 0.5 * Math.cos(A.value[b]),
        py = P.y[b] - 0.5 * Math.sin(A.value[b])
      worst = Math.max(worst, Math.hypot(px - 1, py))
    }
    expect(worst).toBeLessThan(5e-3)
    expect(A.value[b]).toBeGreaterThan(0.5) // it swung down (+y is down, clockwise)
  })

  it('the pointer joint drags a body to the pointer', () => {
    const world = rigidWorld({ enableSleep: true })
    spawnBox(world, { x: 0, y: 1, width: 20, height: 2, type: 'static' })
    const box = spawnBox(world, { x: 0, y: -0.5, width: 1, height: 1 })
    stepN(world, 60)
    // press on the box, then move the pointer away
    world.input.pointerX = 0.2
    world.input.pointerY = -0.7
    world.input.dragTarget = box
    stepN(world, 1)
    world.input.pointerX = 3.2
    world.input.pointerY = -2.2
    stepN(world, 120)
    const P = world.components.Position
    // the grabbed point (0.28 m from the centre) follows the pointer; the box hangs from it
    expect(Math.hypot(P.x[box] - 3.2, P.y[box] + 2.2)).toBeLessThan(Math.hypot(0.2, 0.2) + 0.05)
    expect(P.y[box]).toBeLessThan(-1.5)
    world.input.dragTarget = 0
    stepN(world, 120)
    expect(P.y[box]).toBeGreaterThan(-Math.SQRT1_2 - 0.02) // dropped back down onto the ground (any orientation)
    expect(world.q.joints.dense.length).toBe(0)
  })
})

describe('events and filters', () => {
  it('contact begin (with impulse and approach speed) and end events', () => {
    const world = rigidWorld({ enableSleep: false, gravity: { x: 0, y: 0 } })
    const a = spawnCircle(world, { x: 0, y: 0, radius: 0.5, vx: 2, restitution: 1 })
    const b = spawnCircle(world, { x: 3, y: 0, radius: 0.5, restitution: 1 })
    let begins = 0,
      ends = 0,
      impulse = 0,
      speed = 0
    for (let i = 0; i < 120; i++) {
      stepN(world, 1)
      const ev = world.events
      for (let k = 0; k < ev.begin.count; k++) {
        begins++
        impulse = ev.begin.impulse[k]
        speed = ev.begin.speed[k]
        expect([ev.begin.a[k], ev.begin.b[k]].sort()).toEqual([a, b].sort())
      }
      ends += ev.end.count
    }
    expect(begins).toBe(1)
    expect(ends).toBe(1)
    expect(impulse).toBeGreaterThan(0)
    expect(speed).toBeCloseTo(2, 6)
  })

  it('sensors report overlap begin/end and do not push', () => {
    const world = rigidWorld({ enableSleep: false, gravity: { x: 0, y: 0 } })
    const s = spawnBox(world, { x: 2, y: 0, width: 1, height: 1, type: 'static', sensor: true })
    const ball = spawnCircle(world, { x: 0, y: 0, radius: 0.2, vx: 3 })
    let begin = 0,
      end = 0
    for (let i = 0; i < 120; i++) {
      stepN(world, 1)
      for (let k = 0; k < world.events.sensorBegin.count; k++) {
        begin++
        expect(world.events.sensorBegin.a[k]).toBe(s)
        expect(world.events.sensorBegin.b[k]).toBe(ball)
      }
      end += world.events.sensorEnd.count
    }
    expect(begin).toBe(1)
    expect(end).toBe(1)
    expect(world.components.Velocity.x[ball]).toBe(3)
  })

  it('layers/masks and negative groups stop collisions; positive groups force them', () => {
    /** @type {(oa: import('../src/body.js').BodyOptions, ob: import('../src/body.js').BodyOptions) => boolean} */
    const run = (oa, ob) => {
      const world = rigidWorld({ enableSleep: false, gravity: { x: 0, y: 0 } })
      const a = spawnCircle(world, { x: 0, y: 0, radius: 0.5, vx: 2, ...oa })
      spawnCircle(world, { x: 2, y: 0, radius: 0.5, ...ob })
      stepN(world, 90)
      return world.components.Velocity.x[a] < 1.99 // it hit something
    }
    expect(run({}, {})).toBe(true)
    expect(run({ layer: 2, mask: 2 }, { layer: 1, mask: 1 })).toBe(false)
    expect(run({ group: -3 }, { group: -3 })).toBe(false)
    expect(run({ group: 4, layer: 2, mask: 2 }, { group: 4, layer: 1, mask: 1 })).toBe(true)
  })

  it('screen bounds keep a fast ball inside the view', () => {
    const world = rigidWorld({ enableSleep: false, gravity: { x: 0, y: 0 }, restitutionThreshold: 0 })
    spawnScreenBounds(world, { width: 16, height: 9 })
    const ball = spawnCircle(world, {
      x: 8,
      y: 4.5,
      radius: 0.3,
      vx: 37,
      vy: -23,
      restitution: 1,
      friction: 0,
    })
    const P = world.components.Position
    for (let i = 0; i < 1200; i++) {
      stepN(world, 1)
      expect(P.x[ball]).toBeGreaterThan(0.3 - 0.02)
      expect(P.x[ball]).toBeLessThan(16 - 0.3 + 0.02)
      expect(P.y[ball]).toBeGreaterThan(0.3 - 0.02)
      expect(P.y[ball]).toBeLessThan(9 - 0.3 + 0.02)
    }
    expect(() => spawnScreenBounds(world, { width: 0, height: 1 })).toThrow(
      'spawnScreenBounds: width must be > 0, got 0',
    )
  })
})

describe('removing bodies', () => {
  it('removing a body removes the joints and springs attached to it', async () => {
    const { removeBody, spawnSpring } = await import('../src/index.js')
    const world = rigidWorld({ enableSleep: false })
    const a = spawnCircle(world, { x: 0, y: 0, radius: 0.1 })
    const b = spawnCircle(world, { x: 1, y: 0, radius: 0.1 })
    const c = spawnCircle(world, { x: 2, y: 0, radius: 0.1 })
    spawnDistanceJoint(world, { a, b })
    spawnDistanceJoint(world, { a: b, b: c })
    spawnSpring(world, { a: b, b: c, k: 10 })
    removeBody(world, b)
    expect(world.q.joints.dense.length).toBe(0)
    expect(world.q.springs.dense.length).toBe(0)
    expect(world.noCollide.size).toBe(0)
    stepN(world, 10) // still steps cleanly
    expect(world.q.bodies.dense.length).toBe(2)
  })
})
