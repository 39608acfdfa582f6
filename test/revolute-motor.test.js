import { describe, expect, it } from 'vitest'
import * as api from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'

// by name from the namespace, so that on a build without them each test fails on its own
const {
  attachPipeline,
  createPhysicsWorld,
  restore,
  setAngularVelocity,
  setVelocity,
  snapshot,
  spawnBox,
  spawnCircle,
  spawnRevoluteJoint,
  step,
} = api
const jointMotorTorque = /** @type {any} */ (api).jointMotorTorque
const setRevoluteJoint = /** @type {any} */ (api).setRevoluteJoint

// Issue 30, build item 1: the revolute joint's motor, limits and spring, against closed forms
// (docs/physics.md, "Revolute motors, limits and springs"). Default step: dt 1/60 s, 4 substeps.

const DEG = Math.PI / 180

/** @param {{ x: number, y: number }} [gravity] */
function world0(gravity = { x: 0, y: 0 }) {
  const world = createPhysicsWorld({ gravity })
  attachPipeline(world, rigidBodySystems)
  return world
}

/**
 * A 1 kg, 1 m rod (0.05 m thick) pinned at its end to the world at the origin, lying along +x
 * (side 1) or −x (side −1); its joint angle is its body angle (made at angle 0).
 * @param {any} world @param {number} side @param {Record<string, unknown>} opts
 */
function rod(world, side, opts) {
  const b = spawnBox(world, { x: 0.5 * side, y: 0, width: 1, height: 0.05, mass: 1 })
  const j = spawnRevoluteJoint(world, /** @type {any} */ ({ a: 0, b, x: 0, y: 0, ...opts }))
  return { b, j }
}

/**
 * Energy of body b (J): ½mv² + ½I_cω² − m·g·y (y down), plus a revolute spring's ½·k·θ² with
 * k = I_c·(2πf)² (the soft constraint's stiffness on the axial mass, here the body's I_c).
 * @param {any} world @param {number} b @param {number} g @param {number} k
 */
function energy(world, b, g, k) {
  const c = world.components
  const m = c.Mass.mass[b],
    I = c.Mass.inertia[b]
  const v2 = c.Velocity.x[b] ** 2 + c.Velocity.y[b] ** 2
  const w = c.AngularVelocity.value[b]
  const th = c.Angle.value[b]
  return 0.5 * m * v2 + 0.5 * I * w * w - m * g * c.Position.y[b] + 0.5 * k * th * th
}

describe('revolute motor', () => {
  it('a wheel driven at its torque limit τ spins up as ω = τ·t/I (within 1 %), then holds ω within 0.1 %', () => {
    const world = world0()
    const wheel = spawnCircle(world, { x: 0, y: 0, radius: 0.5, mass: 2 })
    const I = world.components.Mass.inertia[wheel]
    const tau = 1.5,
      target = 20
    const j = spawnRevoluteJoint(world, {
      a: 0,
      b: wheel,
      x: 0,
      y: 0,
      enableMotor: true,
      motorSpeed: target,
      maxMotorTorque: tau,
    })
    const w = world.components.AngularVelocity.value
    const tReach = (target * I) / tau // 3.33 s
    let worstRamp = 0,
      worstHold = 0
    for (let n = 1; n <= 600; n++) {
      step(world)
      const t = n * world.settings.dt
      if (t < tReach - 0.05) {
        worstRamp = Math.max(worstRamp, Math.abs(w[wheel] - (tau * t) / I) / ((tau * t) / I))
        expect(Math.abs(jointMotorTorque(world, j) - tau)).toBeLessThan(0.01 * tau)
      } else if (t > tReach + 0.5) worstHold = Math.max(worstHold, Math.abs(w[wheel] - target) / target)
    }
    expect(worstRamp).toBeLessThan(0.01)
    expect(worstHold).toBeLessThan(0.001)
    // holding speed without load takes no torque
    expect(Math.abs(jointMotorTorque(world, j))).toBeLessThan(0.01 * tau)
  })

  it('drives the relative speed of two bodies (equal and opposite torques: the angular momentum stays 0)', () => {
    const world = world0()
    const a = spawnCircle(world, { x: 0, y: 0, radius: 0.5, mass: 2 })
    const b = spawnCircle(world, { x: 0, y: 0, radius: 0.3, mass: 1 })
    spawnRevoluteJoint(world, { a, b, x: 0, y: 0, enableMotor: true, motorSpeed: 3, maxMotorTorque: 100 })
    for (let n = 0; n < 120; n++) step(world)
    const M = world.components.Mass,
      w = world.components.AngularVelocity.value
    expect(Math.abs(w[b] - w[a] - 3)).toBeLessThan(3e-3)
    expect(Math.abs(M.inertia[a] * w[a] + M.inertia[b] * w[b])).toBeLessThan(1e-9)
  })

  it('setRevoluteJoint changes the motor speed and torque while it runs; a motor at speed 0 brakes', () => {
    const world = world0()
    const wheel = spawnCircle(world, { x: 0, y: 0, radius: 0.5, mass: 2 })
    const j = spawnRevoluteJoint(world, { a: 0, b: wheel, x: 0, y: 0 })
    setAngularVelocity(world, wheel, 5)
    for (let n = 0; n < 30; n++) step(world)
    expect(world.components.AngularVelocity.value[wheel]).toBeCloseTo(5, 9)
    setRevoluteJoint(world, j, { enableMotor: true, motorSpeed: 0, maxMotorTorque: 1000 })
    step(world)
    expect(Math.abs(world.components.AngularVelocity.value[wheel])).toBeLessThan(1e-9)
    setRevoluteJoint(world, j, { motorSpeed: -2 })
    step(world)
    expect(world.components.AngularVelocity.value[wheel]).toBeCloseTo(-2, 6)
    setRevoluteJoint(world, j, { enableMotor: false })
    setAngularVelocity(world, wheel, 1)
    step(world)
    expect(world.components.AngularVelocity.value[wheel]).toBeCloseTo(1, 9)
    expect(jointMotorTorque(world, j)).toBe(0)
  })
})

describe('revolute limits', () => {
  for (const side of [1, -1]) {
    it(`a 1 kg, 1 m rod held against a 30° ${side > 0 ? 'upper' : 'lower'} limit by gravity stays within 0.5° of it for 60 s`, () => {
      const world = world0({ x: 0, y: 9.81 })
      // gravity turns the rod along +x to positive angles, the rod along −x to negative ones
      const lim = side * 30 * DEG
      const { b } = rod(world, side, {
        enableLimit: true,
        lowerAngle: side > 0 ? -Math.PI / 2 : lim,
        upperAngle: side > 0 ? lim : Math.PI / 2,
      })
      const ang = world.components.Angle.value
      let worst = 0
      for (let n = 1; n <= 3600; n++) {
        step(world)
        if (n >= 60) worst = Math.max(worst, Math.abs(ang[b] - lim))
        // never past the limit by more than that either, even as it swings in
        expect(side * (ang[b] - lim)).toBeLessThan(0.5 * DEG)
      }
      expect(worst).toBeLessThan(0.5 * DEG)
    })
  }

  for (const speed of [5, -5, 30]) {
    it(`a rod swinging into its limit at ${speed} rad/s passes it by at most 2° and comes away slower`, () => {
      const world = world0()
      const lim = 30 * DEG
      const { b } = rod(world, 1, { enableLimit: true, lowerAngle: -lim, upperAngle: lim })
      // rigid rotation about the pin: v = ω × r, r = (0.5, 0)
      setVelocity(world, b, 0, 0.5 * speed)
      setAngularVelocity(world, b, speed)
      const ang = world.components.Angle.value,
        w = world.components.AngularVelocity.value
      let over = 0
      for (let n = 0; n < 240; n++) {
        step(world)
        over = Math.max(over, Math.abs(ang[b]) - lim)
      }
      expect(over).toBeLessThan(2 * DEG)
      // no energy from the stop: the rod (no gravity, rotating about the pin) leaves slower
      expect(Math.abs(w[b])).toBeLessThan(Math.abs(speed))
    })
  }
})

describe('revolute spring', () => {
  for (const hertz of [0.5, 1, 3]) {
    it(`oscillates freely with period 1/hertz (within 1 %) at dampingRatio 0: ${hertz} Hz`, () => {
      const world = world0()
      // a disc pinned at its centre: its inertia about the pin is the axial mass, so the spring
      // k = I·(2πf)² on inertia I has period exactly 1/f
      const disc = spawnCircle(world, { x: 0, y: 0, radius: 0.4, mass: 3 })
      spawnRevoluteJoint(world, { a: 0, b: disc, x: 0, y: 0, enableSpring: true, hertz, dampingRatio: 0 })
      setAngularVelocity(world, disc, 1)
      const ang = world.components.Angle.value
      const dt = world.settings.dt
      /** @type {number[]} */
      const ups = []
      let prev = 0
      for (let n = 1; n <= Math.round(6 / hertz / dt); n++) {
        step(world)
        const th = ang[disc]
        if (prev < 0 && th >= 0) ups.push((n - 1 + -prev / (th - prev)) * dt)
        prev = th
      }
      expect(ups.length).toBeGreaterThanOrEqual(4)
      const period = (ups[ups.length - 1] - ups[0]) / (ups.length - 1)
      expect(Math.abs(period * hertz - 1)).toBeLessThan(0.01)
    })
  }
})

describe('revolute energy', () => {
  /** @type {[string, Record<string, unknown>, number?][]} */
  const cases = []
  for (const hertz of [0.5, 2, 10])
    for (const dampingRatio of [0, 0.3, 1])
      cases.push([`spring ${hertz} Hz ζ ${dampingRatio}`, { enableSpring: true, hertz, dampingRatio }])
  cases.push(['limits ±45°', { enableLimit: true, lowerAngle: -Math.PI / 4, upperAngle: Math.PI / 4 }])
  cases.push(['limits 0..60°', { enableLimit: true, lowerAngle: 0, upperAngle: Math.PI / 3 }])
  cases.push([
    'limits ±45° and a spring',
    {
      enableLimit: true,
      lowerAngle: -Math.PI / 4,
      upperAngle: Math.PI / 4,
      enableSpring: true,
      hertz: 3,
      dampingRatio: 0,
    },
  ])
  cases.push(['brake', { enableMotor: true, motorSpeed: 0, maxMotorTorque: 0.5 }])
  // at its torque limit throughout (a target it never reaches): the work is τ·Δθ exactly
  cases.push(['driven motor at its limit', { enableMotor: true, motorSpeed: 50, maxMotorTorque: 3 }])
  // holding 8 rad/s, its torque changes within a step: the work of a step is measured with the
  // torque of its last substep, exact as dt → 0, so this one steps at 1/960 s (at dt 1/60 s
  // the measurement's error alone, 0.27 J, shrinks as dt²: 0.057 J at 1/240 s)
  cases.push([
    'driven motor holding its speed',
    { enableMotor: true, motorSpeed: 8, maxMotorTorque: 3 },
    1 / 960,
  ])
  cases.push([
    'driven motor, limited',
    { enableMotor: true, motorSpeed: 8, maxMotorTorque: 3, enableLimit: true, lowerAngle: -1, upperAngle: 1 },
  ])
  cases.push([
    'everything',
    {
      enableMotor: true,
      motorSpeed: -4,
      maxMotorTorque: 1,
      enableLimit: true,
      lowerAngle: -1.2,
      upperAngle: 0.8,
      enableSpring: true,
      hertz: 1,
      dampingRatio: 0.1,
    },
  ])

  for (const [name, opts, dt] of cases) {
    it(`energy minus motor work never rises (a rod swinging under gravity): ${name}`, () => {
      const g = 9.81
      const world = createPhysicsWorld({ gravity: { x: 0, y: g }, ...(dt ? { dt } : {}) })
      attachPipeline(world, rigidBodySystems)
      const { b, j } = rod(world, 1, opts)
      const I = world.components.Mass.inertia[b]
      const k = opts.enableSpring ? I * (2 * Math.PI * /** @type {number} */ (opts.hertz)) ** 2 : 0
      const ang = world.components.Angle.value
      const E0 = energy(world, b, g, k)
      const scale = 1 * g * 0.5 // m·g·L/2, the swing's energy
      let work = 0,
        rise = 0
      for (let n = 0; n < 10 / world.settings.dt; n++) {
        const th = ang[b]
        step(world)
        // the motor's torque is constant over a step when it is saturated and changes only as
        // it locks in: work = τ·Δθ, with the torque of the step's last substep
        work += jointMotorTorque(world, j) * (ang[b] - th)
        rise = Math.max(rise, energy(world, b, g, k) - work - E0)
      }
      expect(rise).toBeLessThan(0.005 * scale)
    })
  }
})

describe('revolute options are validated and saved', () => {
  it('refuses bad options naming the function, the field and the value', () => {
    const world = world0()
    const b = spawnCircle(world, { x: 0, y: 0, radius: 0.5 })
    const pin = (/** @type {Record<string, unknown>} */ o) => () =>
      spawnRevoluteJoint(world, /** @type {any} */ ({ a: 0, b, x: 0, y: 0, ...o }))
    expect(pin({ maxMotorTorque: -1 })).toThrow(/spawnRevoluteJoint: maxMotorTorque must be >= 0, got -1/)
    expect(pin({ motorSpeed: Number.NaN })).toThrow(
      /spawnRevoluteJoint: motorSpeed must be a finite number, got NaN/,
    )
    expect(pin({ enableMotor: 1 })).toThrow(/spawnRevoluteJoint: enableMotor must be/)
    expect(pin({ lowerAngle: 1, upperAngle: 0 })).toThrow(
      /spawnRevoluteJoint: lowerAngle must be <= upperAngle, got 1 and 0/,
    )
    expect(pin({ hertz: -2 })).toThrow(/spawnRevoluteJoint: hertz must be >= 0, got -2/)
    expect(pin({ enableLimits: true })).toThrow(/spawnRevoluteJoint: unknown option 'enableLimits'/)
    const j = spawnRevoluteJoint(world, {
      a: 0,
      b,
      x: 0,
      y: 0,
      enableLimit: true,
      lowerAngle: -1,
      upperAngle: 1,
    })
    expect(() => setRevoluteJoint(world, j, { upperAngle: -2 })).toThrow(
      /setRevoluteJoint: lowerAngle must be <= upperAngle, got -1 and -2/,
    )
    expect(() => setRevoluteJoint(world, b, { motorSpeed: 1 })).toThrow(
      /setRevoluteJoint: e must be a revolute joint entity/,
    )
    expect(() => setRevoluteJoint(world, j, { motorspeed: 1 })).toThrow(
      /setRevoluteJoint: unknown option 'motorspeed'/,
    )
    expect(() => jointMotorTorque(world, b)).toThrow(/jointMotorTorque: e must be a joint entity/)
  })

  it('a snapshot holds the motor, limits and spring and their impulses: the restored world steps bit for bit', () => {
    const world = world0({ x: 0, y: 9.81 })
    const { b } = rod(world, 1, {
      enableMotor: true,
      motorSpeed: 2,
      maxMotorTorque: 1,
      enableLimit: true,
      lowerAngle: -0.5,
      upperAngle: 0.7,
      enableSpring: true,
      hertz: 2,
      dampingRatio: 0.2,
    })
    for (let n = 0; n < 40; n++) step(world)
    const copy = restore(snapshot(world), { systems: rigidBodySystems })
    for (let n = 0; n < 60; n++) {
      step(world)
      step(copy)
    }
    expect(copy.components.Angle.value[b]).toBe(world.components.Angle.value[b])
    expect(copy.components.Joint.motorImpulse).toEqual(world.components.Joint.motorImpulse)
  })

  it('restore refuses a snapshot whose revolute options spawnRevoluteJoint would refuse', () => {
    const world = world0()
    const { j } = rod(world, 1, { enableLimit: true, lowerAngle: -0.5, upperAngle: 0.7 })
    const J = world.components.Joint
    J.lowerAngle[j] = 1
    expect(() => restore(snapshot(world), { systems: rigidBodySystems })).toThrow(
      /restore: components.Joint of joint \d+: .*lowerAngle <= upperAngle, got .* 1 and 0.7/,
    )
    J.lowerAngle[j] = -0.5
    J.maxMotorTorque[j] = -3
    expect(() => restore(snapshot(world), { systems: rigidBodySystems })).toThrow(
      /maxMotorTorque.* must be >= 0/,
    )
  })
})
