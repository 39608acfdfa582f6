import { describe, expect, it } from 'vitest'
import * as api from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'

// Issue 30, build item 2: the prismatic joint against closed forms (docs/physics.md, "Prismatic
// and wheel joints"). Default step: dt 1/60 s, 4 substeps; y is down (gravity +y).
const { attachPipeline, createPhysicsWorld, removeBody, restore, snapshot, spawnBox, step } = api
// by name from the namespace, so that on a build without them each test fails on its own
const A = /** @type {any} */ (api)

/** @param {{ x: number, y: number }} gravity */
function world0(gravity) {
  const world = createPhysicsWorld({ gravity })
  attachPipeline(world, rigidBodySystems)
  return world
}

const G = 9.81

describe('prismatic joint', () => {
  it('a frictionless block on a 30° axis to the world accelerates at g·sin θ (within 0.1 %), stays on the axis and does not turn over 10 s', () => {
    const world = world0({ x: 0, y: G })
    const th = Math.PI / 6
    const ux = Math.cos(th),
      uy = Math.sin(th)
    const b = spawnBox(world, { x: 2, y: 1, width: 1, height: 0.5, mass: 3 })
    const j = A.spawnPrismaticJoint(world, { a: 0, b, axis: { x: 2 * ux, y: 2 * uy } })
    const c = world.components
    const dt = world.settings.dt
    let worstAcc = 0,
      lo = Number.POSITIVE_INFINITY,
      hi = Number.NEGATIVE_INFINITY,
      turn = 0
    for (let n = 1; n <= 600; n++) {
      step(world)
      const t = n * dt
      const s = A.jointTranslation(world, j)
      const v = c.Velocity.x[b] * ux + c.Velocity.y[b] * uy
      // s = ½·a·t², v = a·t with a = g·sin θ
      worstAcc = Math.max(worstAcc, Math.abs(v / t / (G * Math.sin(th)) - 1))
      worstAcc = Math.max(worstAcc, Math.abs(s / (0.5 * t * t) / (G * Math.sin(th)) - 1))
      // the off-axis offset of b's centre from the line through (2, 1)
      const off = -(c.Position.x[b] - 2) * uy + (c.Position.y[b] - 1) * ux
      if (n > 6) {
        lo = Math.min(lo, off)
        hi = Math.max(hi, off)
      }
      turn = Math.max(turn, Math.abs(c.Angle.value[b]), Math.abs(A.jointAngle(world, j)))
    }
    expect(worstAcc).toBeLessThan(0.001)
    // the rigid joint is a stiff soft constraint (jointHertz, ω = 2π·60/s): the load across the
    // axis, g·cos θ per kg, holds it off the axis by at most g·cos θ/ω² (60 µm) and that offset
    // does not drift
    expect(Math.abs(hi)).toBeLessThan((G * Math.cos(th)) / (2 * Math.PI * 60) ** 2)
    expect(hi - lo).toBeLessThan(1e-6)
    expect(turn).toBeLessThan(1e-9)
    // the joint's force is the normal load m·g·cos θ across the axis, none along it
    const f = A.jointForce(world, j)
    expect(Math.abs(f.x * ux + f.y * uy)).toBeLessThan(1e-9)
    expect(Math.abs(-f.x * uy + f.y * ux + 3 * G * Math.cos(th))).toBeLessThan(1e-6 * 3 * G)
  })

  it('a limit holds a 100 kg block within a few mm of it for 30 s, from a 1 m fall', () => {
    const world = world0({ x: 0, y: G })
    const b = spawnBox(world, { x: 0, y: 0, width: 0.5, height: 0.5, mass: 100 })
    const j = A.spawnPrismaticJoint(world, {
      a: 0,
      b,
      axis: { x: 0, y: 1 },
      enableLimit: true,
      lowerTranslation: -1,
      upperTranslation: 1,
    })
    let worst = 0,
      past = 0
    for (let n = 1; n <= 1800 + 60; n++) {
      step(world)
      const s = A.jointTranslation(world, j)
      past = Math.max(past, s - 1)
      if (n > 60) worst = Math.max(worst, Math.abs(s - 1))
    }
    expect(worst).toBeLessThan(0.003)
    expect(past).toBeLessThan(0.003)
    // it carries the weight: m·g along the axis
    expect(A.jointForce(world, j).y).toBeCloseTo(-100 * G, 3)
  })

  it('a limit on a 1 kg carriage holds a 100 kg block hanging from it (mass ratio 100) within 2 cm', () => {
    const world = world0({ x: 0, y: G })
    // a horizontal rail (the world) carries a 1 kg carriage; a vertical slider under it holds the block
    const car = spawnBox(world, { x: 0, y: 0, width: 0.4, height: 0.2, mass: 1 })
    A.spawnPrismaticJoint(world, { a: 0, b: car, axis: { x: 1, y: 0 } })
    const b = spawnBox(world, { x: 0, y: 1, width: 0.5, height: 0.5, mass: 100 })
    const j = A.spawnPrismaticJoint(world, {
      a: car,
      b,
      axis: { x: 0, y: 1 },
      enableLimit: true,
      lowerTranslation: 0,
      upperTranslation: 0.5,
    })
    let worst = 0
    for (let n = 1; n <= 1800; n++) {
      step(world)
      if (n > 120) worst = Math.max(worst, Math.abs(A.jointTranslation(world, j) - 0.5))
    }
    // each rigid joint is a soft constraint at jointHertz on its axis's effective mass, here
    // about the 1 kg carriage's: the 981 N load stretches the rail and the limit by about 14 mm
    // each, steadily (docs/physics.md, "Prismatic and wheel joints")
    expect(worst).toBeLessThan(0.02)
  })

  it('a motor with force limit F drives a block of mass m as v = F·t/m (within 1 %), then holds motorSpeed within 0.1 %', () => {
    const world = world0({ x: 0, y: G })
    const m = 4,
      F = 6,
      target = 3
    const b = spawnBox(world, { x: 0, y: 0, width: 1, height: 0.5, mass: m })
    const j = A.spawnPrismaticJoint(world, {
      a: 0,
      b,
      axis: { x: 1, y: 0 },
      enableMotor: true,
      motorSpeed: target,
      maxMotorForce: F,
    })
    const vx = world.components.Velocity.x
    const tReach = (target * m) / F // 2 s
    let worstRamp = 0,
      worstHold = 0,
      worstForce = 0
    for (let n = 1; n <= 360; n++) {
      step(world)
      const t = n * world.settings.dt
      if (t < tReach - 0.05) {
        worstRamp = Math.max(worstRamp, Math.abs(vx[b] / ((F * t) / m) - 1))
        worstForce = Math.max(worstForce, Math.abs(A.jointMotorForce(world, j) / F - 1))
      } else if (t > tReach + 0.5) worstHold = Math.max(worstHold, Math.abs(vx[b] / target - 1))
    }
    expect(worstRamp).toBeLessThan(0.01)
    expect(worstForce).toBeLessThan(0.01)
    expect(worstHold).toBeLessThan(0.001)
    expect(Math.abs(A.jointMotorForce(world, j))).toBeLessThan(0.01 * F)
    expect(A.jointMotorTorque(world, j)).toBe(0)
  })

  it('the motor drives the relative speed of two bodies with equal and opposite forces (momentum stays 0)', () => {
    const world = world0({ x: 0, y: 0 })
    const a = spawnBox(world, { x: 0, y: 0, width: 1, height: 1, mass: 2 })
    const b = spawnBox(world, { x: 2, y: 0, width: 0.5, height: 0.5, mass: 1 })
    A.spawnPrismaticJoint(world, { a, b, enableMotor: true, motorSpeed: 2, maxMotorForce: 50 })
    for (let n = 0; n < 120; n++) step(world)
    const v = world.components.Velocity.x
    expect(Math.abs(v[b] - v[a] - 2)).toBeLessThan(1e-3)
    expect(Math.abs(2 * v[a] + v[b])).toBeLessThan(1e-9)
  })

  it('the axis turns with a: a slider on a spinning body stays on its turning axis', () => {
    const world = world0({ x: 0, y: 0 })
    const a = spawnBox(world, { x: 0, y: 0, width: 4, height: 0.2, mass: 10, omega: 1 })
    const b = spawnBox(world, { x: 1, y: 0, width: 0.2, height: 0.2, mass: 0.1 })
    const j = A.spawnPrismaticJoint(world, { a, b, x: 0, y: 0, axis: { x: 1, y: 0 } })
    for (let n = 0; n < 120; n++) step(world)
    const c = world.components
    const th = c.Angle.value[a]
    expect(Math.abs(th)).toBeGreaterThan(1)
    // b stays on a's (turned) x axis, and at a's angle
    const rx = c.Position.x[b] - c.Position.x[a],
      ry = c.Position.y[b] - c.Position.y[a]
    expect(Math.abs(-rx * Math.sin(th) + ry * Math.cos(th))).toBeLessThan(1e-3)
    expect(Math.abs(A.jointAngle(world, j))).toBeLessThan(1e-3)
    // b slid outwards (the centrifugal pull)
    expect(A.jointTranslation(world, j)).toBeGreaterThan(1.01)
  })

  it('the spring oscillates at its hertz (dampingRatio 0, within 1 %) about the sag m·g/k, k = m·(2π·hertz)²', () => {
    const world = world0({ x: 0, y: G })
    const hz = 2
    const b = spawnBox(world, { x: 0, y: 0, width: 0.5, height: 0.5, mass: 5 })
    const j = A.spawnPrismaticJoint(world, {
      a: 0,
      b,
      axis: { x: 0, y: 1 },
      enableSpring: true,
      hertz: hz,
      dampingRatio: 0,
    })
    const sag = G / (2 * Math.PI * hz) ** 2
    const ups = []
    let prev = A.jointTranslation(world, j) - sag
    // 6 periods: the soft step's implicit spring loses amplitude at ζ = 0 (docs/physics.md)
    for (let n = 1; n <= 180; n++) {
      step(world)
      const s = A.jointTranslation(world, j) - sag
      if (prev < 0 && s >= 0) ups.push((n - 1 + -prev / (s - prev)) * world.settings.dt)
      prev = s
    }
    const period = (ups[ups.length - 1] - ups[0]) / (ups.length - 1)
    expect(ups.length).toBeGreaterThanOrEqual(5)
    expect(Math.abs(period * hz - 1)).toBeLessThan(0.01)
  })

  it('setPrismaticJoint changes the motor and limits while it runs; snapshots keep the joint bit-identical', () => {
    const world = world0({ x: 0, y: G })
    const b = spawnBox(world, { x: 0, y: 0, width: 1, height: 0.5, mass: 1 })
    const j = A.spawnPrismaticJoint(world, { a: 0, b, axis: { x: 1, y: 1 } })
    for (let n = 0; n < 30; n++) step(world)
    A.setPrismaticJoint(world, j, { enableMotor: true, motorSpeed: 0, maxMotorForce: 1e4 })
    step(world)
    const v = world.components.Velocity
    expect(Math.hypot(v.x[b], v.y[b])).toBeLessThan(1e-6)
    A.setPrismaticJoint(world, j, {
      enableMotor: false,
      enableLimit: true,
      lowerTranslation: -10,
      upperTranslation: A.jointTranslation(world, j) + 0.2,
    })
    for (let n = 0; n < 30; n++) step(world)
    const twin = restore(JSON.parse(JSON.stringify(snapshot(world))), { systems: rigidBodySystems })
    for (let n = 0; n < 60; n++) {
      step(world)
      step(twin)
    }
    expect(JSON.stringify(snapshot(twin))).toBe(JSON.stringify(snapshot(world)))
  })

  it('removing either body mid-run removes the joint', () => {
    for (const side of ['a', 'b']) {
      const world = world0({ x: 0, y: G })
      const a = spawnBox(world, { x: 0, y: 0, width: 1, height: 0.5, mass: 1 })
      const b = spawnBox(world, { x: 1, y: 0, width: 1, height: 0.5, mass: 1 })
      const j = A.spawnPrismaticJoint(world, { a, b, enableSpring: true, hertz: 3 })
      for (let n = 0; n < 10; n++) step(world)
      removeBody(world, side === 'a' ? a : b)
      expect(world.q.joints.dense.includes(j)).toBe(false)
      for (let n = 0; n < 10; n++) step(world)
    }
  })

  it('rejects bad options with errors that name the function, the field and the value', () => {
    const world = world0({ x: 0, y: 0 })
    const b = spawnBox(world, { x: 0, y: 0, width: 1, height: 1 })
    expect(() => A.spawnPrismaticJoint(world, { a: 0, b, axis: { x: 0, y: 0 } })).toThrow(
      /spawnPrismaticJoint: axis must be a direction/,
    )
    expect(() => A.spawnPrismaticJoint(world, { a: 0, b, maxMotorForce: -1 })).toThrow(
      /spawnPrismaticJoint: maxMotorForce/,
    )
    expect(() => A.spawnPrismaticJoint(world, { a: 0, b, lowerTranslation: 1, upperTranslation: 0 })).toThrow(
      /spawnPrismaticJoint: lowerTranslation must be <= upperTranslation, got 1 and 0/,
    )
    expect(() => A.spawnPrismaticJoint(world, { a: 0, b, maxMotorTorque: 1 })).toThrow(
      /spawnPrismaticJoint: .*maxMotorTorque/,
    )
    const r = api.spawnRevoluteJoint(world, { a: 0, b, x: 0, y: 0 })
    expect(() => A.setPrismaticJoint(world, r, { motorSpeed: 1 })).toThrow(
      /setPrismaticJoint: e must be a prismatic joint entity/,
    )
    expect(() => A.jointTranslation(world, r)).toThrow(
      /jointTranslation: e must be a prismatic or wheel joint/,
    )
    expect(A.jointAngle(world, r)).toBe(0)
    expect(() => A.jointAngle(world, api.spawnDistanceJoint(world, { a: 0, b, length: 1 }))).toThrow(
      /jointAngle: e must be a revolute, weld, prismatic or wheel joint/,
    )
  })

  it("jointAngle reads a revolute joint's angle θ_b − θ_a − θ_ref, not wrapped", () => {
    const world = world0({ x: 0, y: 0 })
    const disc = api.spawnCircle(world, { x: 0, y: 0, radius: 0.5, angle: 0.3, omega: 2 })
    const pin = api.spawnRevoluteJoint(world, { a: 0, b: disc, x: 0, y: 0 })
    for (let n = 0; n < 240; n++) step(world)
    // 4 s at 2 rad/s: 8 rad, past 2π
    expect(A.jointAngle(world, pin)).toBeCloseTo(8, 9)
  })
})
