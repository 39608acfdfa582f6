import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import * as api from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'

// Issue 30, build item 3: the wheel joint against closed forms (docs/physics.md, "Prismatic and
// wheel joints"), and both slider joints' energy. Default step: dt 1/60 s, 4 substeps; y is down.
const { attachPipeline, createPhysicsWorld, removeBody, restore, snapshot, spawnBox, spawnCircle, step } = api
// by name from the namespace, so that on a build without them each test fails on its own
const A = /** @type {any} */ (api)

const G = 9.81
const DEG = Math.PI / 180

/** @param {{ x: number, y: number }} gravity @param {boolean} [enableSleep] */
function world0(gravity, enableSleep = true) {
  const world = createPhysicsWorld({ gravity, enableSleep })
  attachPipeline(world, rigidBodySystems)
  return world
}

describe('wheel joint suspension', () => {
  it('a disc hung on a wheel joint from the world sags m·g/k, k = m·(2π·hertz)², within 1 %', () => {
    for (const hz of [1, 3]) {
      // without sleep: the body would fall asleep while it still settles (short of the sag by up to 1.5 %)
      const world = world0({ x: 0, y: G }, false)
      const m = 2
      const b = spawnCircle(world, { x: 0, y: 0, radius: 0.3, mass: m })
      // the axis's effective mass is b's mass: a is the world and b's anchor is its centre of mass
      const j = A.spawnWheelJoint(world, { a: 0, b, hertz: hz })
      for (let n = 0; n < 600; n++) step(world)
      const k = m * (2 * Math.PI * hz) ** 2
      expect(Math.abs(A.jointTranslation(world, j) / ((m * G) / k) - 1)).toBeLessThan(0.01)
    }
  })

  it('a car at rest on flat ground sags M·g/(2k) on each wheel, k = m_u·(2π·hertz)² with m_u = 1/(1/M + 1/m + L²/I), within 1 %', () => {
    const world = world0({ x: 0, y: G }, false)
    spawnBox(world, { type: 'static', x: 0, y: 10, width: 40, height: 20 })
    const M = 20,
      mw = 2,
      r = 0.4,
      L = 0.8,
      hz = 3
    const ch = spawnBox(world, { x: 0, y: -1, width: 2.2, height: 0.4, mass: M })
    const joints = [-L, L].map((x) => {
      const w = spawnCircle(world, { x, y: -r - 0.01, radius: r, mass: mw })
      return A.spawnWheelJoint(world, { a: ch, b: w, hertz: hz, dampingRatio: 1 })
    })
    for (let n = 0; n < 600; n++) step(world)
    // the spring acts on the axis's effective mass: the chassis (M, inertia I about its centre,
    // the axis at arm L from it), the wheel (m; its anchor is its centre): the wheel rests on the
    // ground, the chassis's weight is shared by the two springs
    const I = world.components.Mass.inertia[ch]
    const mu = 1 / (1 / M + 1 / mw + (L * L) / I)
    const k = mu * (2 * Math.PI * hz) ** 2
    for (const j of joints) {
      expect(Math.abs(A.jointTranslation(world, j) / (-(M * G) / (2 * k)) - 1)).toBeLessThan(0.01)
      // each joint carries half the chassis's weight: it pushes its wheel down (+y) by M·g/2
      const f = A.jointForce(world, j)
      expect(Math.abs(f.y / ((M * G) / 2) - 1)).toBeLessThan(0.01)
      expect(Math.abs(f.x)).toBeLessThan(1e-6 * M * G)
    }
  })

  it('oscillates at its hertz (dampingRatio 0, within 1 %), hung from the world and between two free bodies', () => {
    for (const hz of [1, 2]) {
      // hung from the world under gravity, released at translation 0: oscillates about the sag
      const world = world0({ x: 0, y: G })
      const b = spawnCircle(world, { x: 0, y: 0, radius: 0.3, mass: 2 })
      const j = A.spawnWheelJoint(world, { a: 0, b, hertz: hz, dampingRatio: 0 })
      const sag = G / (2 * Math.PI * hz) ** 2
      expect(Math.abs(period(world, () => A.jointTranslation(world, j) - sag, 6 / hz) * hz - 1)).toBeLessThan(
        0.01,
      )
      // two free bodies (chassis 10 kg, wheel 1 kg straight below its centre) in no gravity: the
      // relative motion has the reduced mass, which is the axis's effective mass, so again hertz
      const w2 = world0({ x: 0, y: 0 })
      const ch = spawnBox(w2, { x: 0, y: 0, width: 2, height: 0.4, mass: 10 })
      const wh = spawnCircle(w2, { x: 0, y: 0.8, radius: 0.3, mass: 1, vy: 1 })
      const j2 = A.spawnWheelJoint(w2, { a: ch, b: wh, hertz: hz, dampingRatio: 0 })
      expect(Math.abs(period(w2, () => A.jointTranslation(w2, j2), 6 / hz) * hz - 1)).toBeLessThan(0.01)
    }
  })

  it('a limit on the suspension travel holds', () => {
    const world = world0({ x: 0, y: G })
    const b = spawnCircle(world, { x: 0, y: 0, radius: 0.3, mass: 2 })
    const j = A.spawnWheelJoint(world, {
      a: 0,
      b,
      hertz: 0.5,
      enableLimit: true,
      lowerTranslation: -0.1,
      upperTranslation: 0.2,
    })
    let past = 0
    for (let n = 0; n < 300; n++) {
      step(world)
      past = Math.max(past, A.jointTranslation(world, j) - 0.2)
    }
    // the 0.5 Hz spring alone would sag 0.99 m
    expect(past).toBeLessThan(0.002)
    expect(A.jointTranslation(world, j)).toBeGreaterThan(0.195)
  })
})

/**
 * The mean period (s) of f's upward zero crossings over `seconds` of steps.
 * @param {any} world @param {() => number} f @param {number} seconds
 */
function period(world, f, seconds) {
  const dt = world.settings.dt
  /** @type {number[]} */
  const ups = []
  let prev = f()
  for (let n = 1; n <= Math.round(seconds / dt); n++) {
    step(world)
    const s = f()
    if (prev < 0 && s >= 0) ups.push((n - 1 + -prev / (s - prev)) * dt)
    prev = s
  }
  expect(ups.length).toBeGreaterThanOrEqual(4)
  return (ups[ups.length - 1] - ups[0]) / (ups.length - 1)
}

/**
 * A car (a 20 kg chassis on two 2 kg, 0.4 m discs on wheel joints, both wheels driven) standing on
 * a slope of `deg` degrees that rises to the right, every body of friction μ (so each contact's
 * is μ), each motor at most maxMotorTorque = sinLimit·M·g·r/2 towards 10 rad/s (4 m/s uphill).
 * Returns how far it went up the slope in 5 s (m) and the motor torque at the end.
 * @param {number} deg @param {number} friction @param {number} sinLimit
 */
function climb(deg, friction, sinLimit) {
  const world = world0({ x: 0, y: G })
  const th = deg * DEG
  const ux = Math.cos(th),
    uy = -Math.sin(th) // up the slope
  const nx = Math.sin(th),
    ny = Math.cos(th) // into the slope
  spawnBox(world, { type: 'static', x: 10 * nx, y: 10 * ny, width: 200, height: 20, angle: -th, friction })
  const r = 0.4,
    Mc = 20,
    mw = 2,
    L = 0.8
  const M = Mc + 2 * mw
  /** @param {number} s along @param {number} h above */
  const at = (s, h) => ({ x: s * ux - h * nx, y: s * uy - h * ny })
  const c0 = at(0, 0.9)
  const ch = spawnBox(world, { ...c0, width: 2.2, height: 0.4, mass: Mc, angle: -th, friction })
  const tau = (sinLimit * M * G * r) / 2
  const joints = [-L, L].map((s) => {
    const w = spawnCircle(world, { ...at(s, r + 0.005), radius: r, mass: mw, friction })
    return A.spawnWheelJoint(world, {
      a: ch,
      b: w,
      axis: { x: -nx, y: -ny },
      hertz: 4,
      enableMotor: true,
      motorSpeed: 10,
      maxMotorTorque: tau,
    })
  })
  const V = world.components.Velocity
  /** @type {number[]} */
  const v = []
  for (let n = 1; n <= 300; n++) {
    step(world)
    if (n === 60 || n === 180) v.push(V.x[ch] * ux + V.y[ch] * uy)
  }
  const p = world.components.Position
  const Iw = world.components.Mass.inertia[world.components.Joint.b[joints[0]]]
  return {
    up: (p.x[ch] - c0.x) * ux + (p.y[ch] - c0.y) * uy,
    // the acceleration up the slope from 1 s to 3 s (the motors saturated, not yet at 4 m/s)
    acc: (v[1] - v[0]) / 2,
    // its closed forms: the motors at their limit (each wheel's friction τ/r less what spins it
    // up, I_w·a/r²), or the wheels slipping (friction μ·M·g·cos θ)
    torqueAcc: ((2 * tau) / r - M * G * Math.sin(th)) / (M + (2 * Iw) / (r * r)),
    slipAcc: G * (friction * Math.cos(th) - Math.sin(th)),
    torque: A.jointMotorTorque(world, joints[0]),
    tau,
  }
}

describe('a driven car on a slope', () => {
  // Along the slope the car (total mass M) is pushed by the ground's friction at its wheels and
  // pulled back by M·g·sin θ; each wheel turns at a steady rate only if its motor's torque τ is
  // matched by that friction times r, so the most it can push is 2τ/r (τ ≤ maxMotorTorque), and
  // the most friction can give is μ·N = μ·M·g·cos θ. It climbs iff sin θ < 2τ/(M·g·r) and
  // tan θ < μ. Measured: it climbs 19.5° and rolls back on 20.5° (torque), climbs 16° and slides
  // back on 17.5° (friction, tan⁻¹ 0.3 = 16.7°).
  it('torque-limited (2τ/(M·g·r) = sin 20°, μ = 1): climbs 14°, rolls back on 26°', () => {
    const s = Math.sin(20 * DEG)
    const up = climb(14, 1, s)
    expect(up.up).toBeGreaterThan(5)
    expect(Math.abs(up.acc / up.torqueAcc - 1)).toBeLessThan(0.01)
    const down = climb(26, 1, s)
    expect(down.up).toBeLessThan(-5)
    expect(Math.abs(down.acc / down.torqueAcc - 1)).toBeLessThan(0.01)
    // rolling back the motors are at their limit
    expect(Math.abs(down.torque)).toBeCloseTo(down.tau, 6)
  })

  it('friction-limited (μ = 0.3: tan θ < 0.3 below 16.7°; torque for 64°): climbs 11°, slides back on 22°', () => {
    const s = Math.sin(64 * DEG)
    const up = climb(11, 0.3, s)
    expect(up.up).toBeGreaterThan(5)
    expect(Math.abs(up.acc / up.slipAcc - 1)).toBeLessThan(0.01)
    const down = climb(22, 0.3, s)
    expect(down.up).toBeLessThan(-5)
    expect(Math.abs(down.acc / down.slipAcc - 1)).toBeLessThan(0.01)
  })
})

describe('wheel joint motor and options', () => {
  it('the motor spins a wheel as ω = τ·t/I (within 1 %) and holds motorSpeed (within 0.1 %); jointMotorTorque reads it', () => {
    const world = world0({ x: 0, y: G })
    const wh = spawnCircle(world, { x: 0, y: 0, radius: 0.4, mass: 2 })
    const tau = 0.5,
      target = 20
    const j = A.spawnWheelJoint(world, {
      a: 0,
      b: wh,
      enableMotor: true,
      motorSpeed: target,
      maxMotorTorque: tau,
    })
    const I = world.components.Mass.inertia[wh],
      w = world.components.AngularVelocity.value
    const tReach = (target * I) / tau // 6.4 s
    let ramp = 0,
      hold = 0
    for (let n = 1; n <= 480; n++) {
      step(world)
      const t = n * world.settings.dt
      if (t < tReach - 0.05) {
        ramp = Math.max(ramp, Math.abs(w[wh] / ((tau * t) / I) - 1))
        expect(Math.abs(A.jointMotorTorque(world, j) / tau - 1)).toBeLessThan(0.01)
      } else if (t > tReach + 0.5) hold = Math.max(hold, Math.abs(w[wh] / target - 1))
    }
    expect(ramp).toBeLessThan(0.01)
    expect(hold).toBeLessThan(0.001)
    expect(A.jointMotorForce(world, j)).toBe(0)
  })

  it('the motor turns a wheel against its chassis with equal and opposite torques (angular momentum stays 0)', () => {
    const world = world0({ x: 0, y: 0 })
    // the wheel's centre at the chassis's: no arm between them
    const ch = spawnBox(world, { x: 0, y: 0, width: 2, height: 0.4, mass: 10 })
    const wh = spawnCircle(world, { x: 0, y: 0, radius: 0.4, mass: 2 })
    const j = A.spawnWheelJoint(world, {
      a: ch,
      b: wh,
      enableMotor: true,
      motorSpeed: 20,
      maxMotorTorque: 0.5,
    })
    const M = world.components.Mass,
      w = world.components.AngularVelocity.value
    for (let n = 1; n <= 30; n++) step(world)
    // ω_b − ω_a = τ·t·(1/I_b + 1/I_a)
    const rel = 0.5 * 30 * world.settings.dt * (1 / M.inertia[wh] + 1 / M.inertia[ch])
    expect(Math.abs((w[wh] - w[ch]) / rel - 1)).toBeLessThan(1e-6)
    expect(Math.abs(M.inertia[ch] * w[ch] + M.inertia[wh] * w[wh])).toBeLessThan(1e-9)
    A.setWheelJoint(world, j, { motorSpeed: 0, maxMotorTorque: 1e3 })
    step(world)
    expect(Math.abs(w[wh] - w[ch])).toBeLessThan(1e-9)
  })

  it('the wheel turns freely: a spinning wheel keeps its spin with the motor off', () => {
    const world = world0({ x: 0, y: 0 })
    const wh = spawnCircle(world, { x: 0, y: 0, radius: 0.4, mass: 2, omega: 7 })
    const j = A.spawnWheelJoint(world, { a: 0, b: wh })
    for (let n = 0; n < 60; n++) step(world)
    expect(world.components.AngularVelocity.value[wh]).toBe(7)
    expect(A.jointAngle(world, j)).toBeCloseTo(7, 9)
  })

  it('validates its options and keeps them in snapshots (the restored world steps bit for bit)', () => {
    const world = world0({ x: 0, y: G })
    const ch = spawnBox(world, { x: 0, y: 0, width: 2, height: 0.4, mass: 10 })
    const wh = spawnCircle(world, { x: 0, y: 0.8, radius: 0.4, mass: 2 })
    expect(() => A.spawnWheelJoint(world, { a: ch, b: wh, maxMotorForce: 1 })).toThrow(
      /spawnWheelJoint: unknown option 'maxMotorForce'/,
    )
    expect(() => A.spawnWheelJoint(world, { a: ch, b: wh, hertz: -1 })).toThrow(
      /spawnWheelJoint: hertz must be >= 0, got -1/,
    )
    expect(() => A.spawnWheelJoint(world, { a: ch, b: wh, axis: { x: Number.NaN, y: 1 } })).toThrow(
      /spawnWheelJoint: axis/,
    )
    const j = A.spawnWheelJoint(world, { a: ch, b: wh, enableMotor: true, motorSpeed: 3, maxMotorTorque: 2 })
    expect(() => A.setWheelJoint(world, j, { lowerTranslation: 1 })).toThrow(
      /setWheelJoint: lowerTranslation must be <= upperTranslation, got 1 and 0/,
    )
    expect(() => A.setPrismaticJoint(world, j, {})).toThrow(
      /setPrismaticJoint: e must be a prismatic joint entity/,
    )
    A.setWheelJoint(world, j, { enableLimit: true, lowerTranslation: -0.2, upperTranslation: 0.1 })
    for (let n = 0; n < 20; n++) step(world)
    const twin = restore(JSON.parse(JSON.stringify(snapshot(world))), { systems: rigidBodySystems })
    for (let n = 0; n < 40; n++) {
      step(world)
      step(twin)
    }
    expect(JSON.stringify(snapshot(twin))).toBe(JSON.stringify(snapshot(world)))
  })
})

describe('prismatic and wheel joints never gain energy with their motors off', () => {
  it('random springs, limits, spins and removal of either body (property)', () => {
    const opts = fc.record({
      wheel: fc.boolean(),
      ma: fc.double({ min: 0.5, max: 20, noNaN: true }),
      mb: fc.double({ min: 0.5, max: 20, noNaN: true }),
      dir: fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
      hertz: fc.oneof(fc.constant(0), fc.double({ min: 0.3, max: 8, noNaN: true })),
      zeta: fc.oneof(fc.constant(0), fc.double({ min: 0, max: 1.5, noNaN: true })),
      limit: fc.boolean(),
      lo: fc.double({ min: -1, max: 0, noNaN: true }),
      hi: fc.double({ min: 0, max: 1, noNaN: true }),
      vx: fc.double({ min: -5, max: 5, noNaN: true }),
      vy: fc.double({ min: -5, max: 5, noNaN: true }),
      wa: fc.double({ min: -3, max: 3, noNaN: true }),
      wb: fc.double({ min: -6, max: 6, noNaN: true }),
      remove: fc.constantFrom('none', 'a', 'b'),
      at: fc.integer({ min: 1, max: 120 }),
    })
    fc.assert(
      fc.property(opts, (o) => {
        const world = world0({ x: 0, y: G })
        const ux = Math.cos(o.dir),
          uy = Math.sin(o.dir)
        // b sits on the axis through a's centre, its anchor its own centre: the axis's effective
        // mass stays 1/(1/m_a + 1/m_b) however a turns, so the spring's energy is ½·k·s² with
        // one k = m_u·(2π·hertz)²
        const a = spawnBox(world, { x: 0, y: 0, width: 1, height: 0.6, mass: o.ma, omega: o.wa })
        const at = { x: ux, y: uy, mass: o.mb, vx: o.vx, vy: o.vy }
        const b = o.wheel
          ? spawnCircle(world, { ...at, radius: 0.3 })
          : spawnBox(world, { ...at, width: 0.5, height: 0.5 })
        if (o.wheel) world.components.AngularVelocity.value[b] = o.wb
        const spring = o.hertz > 0
        const j = (o.wheel ? A.spawnWheelJoint : A.spawnPrismaticJoint)(world, {
          a,
          b,
          axis: { x: ux, y: uy },
          enableSpring: spring,
          hertz: o.hertz,
          dampingRatio: o.zeta,
          enableLimit: o.limit,
          lowerTranslation: o.lo,
          upperTranslation: o.hi,
        })
        const mu = 1 / (1 / o.ma + 1 / o.mb)
        const k = spring ? mu * (2 * Math.PI * o.hertz) ** 2 : 0
        let live = true
        const E = () => {
          let e = 0
          for (const id of [a, b]) if (api.isAlive(world, id)) e += bodyEnergy(world, id)
          if (live) e += 0.5 * k * A.jointTranslation(world, j) ** 2
          return e
        }
        let E0 = E()
        const scale = Math.max(
          E0 - bodyPotential(world, a) - bodyPotential(world, b),
          (o.ma + o.mb) * G * 0.1,
        )
        let rise = 0
        for (let n = 1; n <= 240; n++) {
          step(world)
          if (n === o.at && o.remove !== 'none') {
            // the removed body takes its energy (and the spring's) with it: the baseline drops by it
            const before = E()
            removeBody(world, o.remove === 'a' ? a : b)
            live = false
            E0 -= before - E()
          }
          rise = Math.max(rise, E() - E0)
        }
        // measured: at most 8e-15 of the scale over 300 runs (the soft springs and limits only take)
        expect(rise).toBeLessThan(1e-6 * scale)
      }),
      { numRuns: 60, seed: 30 },
    )
  })
})

/** ½mv² + ½Iω² − m·g·y (y down) of body e @param {any} world @param {number} e */
function bodyEnergy(world, e) {
  const c = world.components
  const m = c.Mass.mass[e],
    I = c.Mass.inertia[e]
  const v2 = c.Velocity.x[e] ** 2 + c.Velocity.y[e] ** 2
  const w = c.AngularVelocity.value[e]
  return 0.5 * m * v2 + 0.5 * I * w * w + bodyPotential(world, e)
}

/** −m·g·y @param {any} world @param {number} e */
function bodyPotential(world, e) {
  const c = world.components
  return -c.Mass.mass[e] * G * c.Position.y[e]
}
