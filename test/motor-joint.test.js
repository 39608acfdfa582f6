import { describe, expect, it } from 'vitest'
import * as api from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'

// by name from the namespace, so that on a build without them each test fails on its own
const { attachPipeline, createPhysicsWorld, jointForce, restore, snapshot, spawnBox, spawnWeldJoint, step } =
  api
const spawnMotorJoint = /** @type {any} */ (api).spawnMotorJoint
const setMotorJoint = /** @type {any} */ (api).setMotorJoint

// Issue 30, build item 4: the motor joint (Box2D v3's), against closed forms (docs/physics.md,
// "Motor joint"). Default step: dt 1/60 s, 4 substeps; no gravity (a top-down world).

function world0() {
  const world = createPhysicsWorld({ gravity: { x: 0, y: 0 } })
  attachPipeline(world, rigidBodySystems)
  return world
}

describe('motor joint', () => {
  it('to the world with correctionFactor 0 is top-down friction: v(t) = v0 − (F/m)·t within 1 % until it stops, then it stays stopped', () => {
    const world = world0()
    const c = world.components
    const m = 2,
      F = 3
    const b = spawnBox(world, { x: 0, y: 0, width: 1, height: 0.5, mass: m })
    // sliding diagonally: the force limit bounds the vector, so it decelerates along −v̂
    c.Velocity.x[b] = 3
    c.Velocity.y[b] = -4
    const j = spawnMotorJoint(world, { a: 0, b, maxForce: F, maxTorque: 10, correctionFactor: 0 })
    const v0 = 5,
      dec = F / m
    const tStop = v0 / dec
    let worst = 0
    for (let i = 0; i < Math.ceil(tStop * 60) + 180; i++) {
      step(world)
      const t = world.time
      const v = Math.hypot(c.Velocity.x[b], c.Velocity.y[b])
      const want = Math.max(0, v0 - dec * t)
      if (want > 0.02 * v0) {
        worst = Math.max(worst, Math.abs(v - want) / want)
        // the direction stays that of the start
        expect(Math.abs(c.Velocity.x[b] / v - 0.6)).toBeLessThan(1e-9)
        // the reaction is the force limit, against the motion
        const f = jointForce(world, j)
        expect(Math.abs(Math.hypot(f.x, f.y) - F) / F).toBeLessThan(1e-9)
        expect(f.x * c.Velocity.x[b] + f.y * c.Velocity.y[b]).toBeLessThan(0)
      } else if (t > tStop + 1 / 60) expect(v).toBeLessThan(1e-12)
    }
    expect(worst).toBeLessThan(0.01)
    // 180 steps after it stopped it is where it stopped: v0²/(2a) along the start direction
    expect(Math.hypot(c.Position.x[b], c.Position.y[b]) / ((v0 * v0) / (2 * dec)) - 1).toBeLessThan(0.01)
    expect(Math.hypot(c.Position.x[b], c.Position.y[b]) / ((v0 * v0) / (2 * dec)) - 1).toBeGreaterThan(-0.01)
  })

  it('spins a body down as ω(t) = ω0 − (τ/I)·t within 1 %, then holds it still', () => {
    const world = world0()
    const c = world.components
    const b = spawnBox(world, { x: 0, y: 0, width: 2, height: 1, mass: 3 })
    const I = c.Mass.inertia[b]
    expect(I).toBeCloseTo((3 * (4 + 1)) / 12, 12)
    const w0 = 6,
      tau = 1.5
    c.AngularVelocity.value[b] = w0
    const j = spawnMotorJoint(world, { a: 0, b, maxForce: 100, maxTorque: tau, correctionFactor: 0 })
    const tStop = (w0 * I) / tau
    let worst = 0
    for (let i = 0; i < Math.ceil(tStop * 60) + 120; i++) {
      step(world)
      const t = world.time
      const w = c.AngularVelocity.value[b]
      const want = Math.max(0, w0 - (tau / I) * t)
      if (want > 0.02 * w0) {
        worst = Math.max(worst, Math.abs(w - want) / want)
        expect(jointForce(world, j).torque).toBeCloseTo(-tau, 9)
      } else if (t > tStop + 1 / 60) expect(Math.abs(w)).toBeLessThan(1e-12)
    }
    expect(worst).toBeLessThan(0.01)
    // the centre of mass never moved (the pure spin needs no force)
    expect(Math.hypot(c.Position.x[b], c.Position.y[b])).toBeLessThan(1e-12)
  })

  it('a body that follows a target moving on a circle lags it by the closed form R·q·2 sin(Ωdt/2)/|1 − q·e^(−iΩdt)|, q = (1 − c)^substeps', () => {
    // Derivation: within a step the target T is fixed and each substep closes the fraction c of
    // the error d = x − T (v = −c·d/h, then x += h·v), so a step maps d to q·d, q = (1 − c)^n.
    // The target then jumps to T_{j+1} = T_j·e^(iΩdt) (complex plane). In the steady state
    // x_j = A·e^(ijΩdt), and x_j = T_j + q·(x_{j−1} − T_j) gives A = R·(1 − q)/(1 − q·e^(−iΩdt)),
    // so |x_j − T_j| = |A − R| = R·q·|e^(−iΩdt) − 1|/|1 − q·e^(−iΩdt)|.
    const world = world0()
    const c = world.components
    const R = 2,
      W = 1.5,
      cf = 0.3
    const dt = world.settings.dt,
      n = world.settings.substeps
    const b = spawnBox(world, { x: R, y: 0, width: 0.5, height: 0.5, mass: 1 })
    const j = spawnMotorJoint(world, { a: 0, b, maxForce: 1e5, maxTorque: 1e3, correctionFactor: cf })
    const q = (1 - cf) ** n
    const th = W * dt
    const lag = (R * q * 2 * Math.sin(th / 2)) / Math.hypot(1 - q * Math.cos(th), q * Math.sin(th))
    let worst = 0
    for (let i = 1; i <= 600; i++) {
      const tx = R * Math.cos(W * i * dt),
        ty = R * Math.sin(W * i * dt)
      setMotorJoint(world, j, { linearOffset: { x: tx, y: ty } })
      step(world)
      const d = Math.hypot(c.Position.x[b] - tx, c.Position.y[b] - ty)
      // bounded from the first step: the error never exceeds one step's target motion
      expect(d).toBeLessThanOrEqual(2 * R * Math.sin(th / 2) + 1e-12)
      if (i > 60) worst = Math.max(worst, Math.abs(d - lag) / lag)
    }
    expect(lag).toBeGreaterThan(0.015) // 15.8 mm at these settings
    expect(worst).toBeLessThan(0.01)
    // the angle is held at its offset (0)
    expect(Math.abs(c.Angle.value[b])).toBeLessThan(1e-9)
  })

  it('drives b relative to a moving body a: b keeps the pose offset in a’s frame as a turns', () => {
    const world = world0()
    const c = world.components
    const a = spawnBox(world, { x: 0, y: 0, width: 1, height: 1, mass: 1e3 })
    const b = spawnBox(world, { x: 3, y: 0, width: 0.5, height: 0.5, mass: 1 })
    spawnMotorJoint(world, {
      a,
      b,
      linearOffset: { x: 0, y: 2 },
      angularOffset: 0.5,
      maxForce: 1e4,
      maxTorque: 1e4,
      correctionFactor: 0.3,
    })
    c.AngularVelocity.value[a] = 0.5
    for (let i = 0; i < 240; i++) step(world)
    // b's origin converges to a's point (0, 2) rotated by a's angle, with the lag of a moving
    // target: a's point moves at ω·2 = 1 m/s, one step's motion 1/60 m bounds it
    const th = c.Angle.value[a]
    const tx = c.Position.x[a] - 2 * Math.sin(th),
      ty = c.Position.y[a] + 2 * Math.cos(th)
    expect(Math.hypot(c.Position.x[b] - tx, c.Position.y[b] - ty)).toBeLessThan(1 / 60)
    expect(Math.abs(c.Angle.value[b] - th - 0.5)).toBeLessThan(0.01)
  })

  it('with maxForce 0 and maxTorque 0 does nothing: the body moves bit for bit as without it', () => {
    const run = (/** @type {boolean} */ joint) => {
      const world = world0()
      const c = world.components
      const b = spawnBox(world, { x: 0, y: 0, width: 1, height: 0.5, mass: 2 })
      c.Velocity.x[b] = 2
      c.Velocity.y[b] = 1
      c.AngularVelocity.value[b] = 3
      if (joint) spawnMotorJoint(world, { a: 0, b, linearOffset: { x: 5, y: 5 }, angularOffset: 1 })
      for (let i = 0; i < 120; i++) step(world)
      return [c.Position.x[b], c.Position.y[b], c.Angle.value[b], c.Velocity.x[b], c.AngularVelocity.value[b]]
    }
    expect(run(true)).toEqual(run(false))
  })

  it('snapshot and restore mid-run continue bit for bit', () => {
    const build = () => {
      const world = world0()
      const b = spawnBox(world, { x: 1, y: 0, width: 0.5, height: 0.5, mass: 1 })
      const j = spawnMotorJoint(world, { a: 0, b, maxForce: 50, maxTorque: 5 })
      return { world, b, j }
    }
    const drive = (
      /** @type {any} */ world,
      /** @type {number} */ j,
      /** @type {number} */ from,
      /** @type {number} */ to,
    ) => {
      for (let i = from; i < to; i++) {
        setMotorJoint(world, j, {
          linearOffset: { x: Math.cos(i / 30), y: Math.sin(i / 30) },
          angularOffset: i / 60,
        })
        step(world)
      }
    }
    const A = build()
    drive(A.world, A.j, 0, 50)
    const snap = JSON.parse(JSON.stringify(snapshot(A.world)))
    drive(A.world, A.j, 50, 150)
    const B = restore(snap, { systems: rigidBodySystems })
    drive(B, A.j, 50, 150)
    const c = A.world.components,
      d = B.components
    expect([d.Position.x[A.b], d.Position.y[A.b], d.Angle.value[A.b]]).toEqual([
      c.Position.x[A.b],
      c.Position.y[A.b],
      c.Angle.value[A.b],
    ])
  })

  it('rejects bad options, naming the function, the field and the value', () => {
    const world = world0()
    const b = spawnBox(world, { x: 0, y: 0, width: 1, height: 1 })
    const weld = spawnWeldJoint(world, { a: 0, b })
    expect(() => spawnMotorJoint(world, { a: 0, b: 0 })).toThrow(/spawnMotorJoint: b must be a body, got 0/)
    expect(() => spawnMotorJoint(world, { a: 0, b, maxForce: -1 })).toThrow(
      /spawnMotorJoint: maxForce must be >= 0, got -1/,
    )
    expect(() => spawnMotorJoint(world, { a: 0, b, maxTorque: Number.NaN })).toThrow(
      /spawnMotorJoint: maxTorque must be a finite number/,
    )
    expect(() => spawnMotorJoint(world, { a: 0, b, correctionFactor: 1.5 })).toThrow(
      /spawnMotorJoint: correctionFactor must be at most 1, got 1.5/,
    )
    expect(() => spawnMotorJoint(world, { a: 0, b, linearOffset: { x: 'a', y: 0 } })).toThrow(
      /spawnMotorJoint: linearOffset/,
    )
    expect(() => spawnMotorJoint(world, { a: 0, b, speed: 1 })).toThrow(
      /spawnMotorJoint: unknown option 'speed'/,
    )
    expect(() => setMotorJoint(world, weld, { maxForce: 1 })).toThrow(
      /setMotorJoint: e must be a motor joint entity/,
    )
    const j = spawnMotorJoint(world, { a: 0, b, maxForce: 1 })
    expect(() => setMotorJoint(world, j, { angularOffset: Number.POSITIVE_INFINITY })).toThrow(
      /setMotorJoint: angularOffset must be a finite number/,
    )
  })
})
