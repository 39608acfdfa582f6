import { describe, expect, it } from 'vitest'
import {
  applyAngularImpulse,
  applyForceAtPoint,
  applyImpulseAtPoint,
  applyTorque,
  attachPipeline,
  bodyHandle,
  createPhysicsWorld,
  keepAwake,
  moveKinematic,
  putToSleep,
  raycast,
  removeBody,
  setAngularVelocity,
  setBodyType,
  setFixedRotation,
  setVelocity,
  spawnBox,
  spawnCircle,
  spawnParticle,
  step,
  stepN,
  teleport,
  wake,
} from '../src/index.js'
import { detectContacts, integratePositions, integrateVelocities, solveContacts } from '../systems/index.js'
import { rigidWorld } from './helpers/rigid.js'

const DT = 1 / 60

/** A box resting on a ground, run until it sleeps. */
function restingBox() {
  const world = rigidWorld()
  const ground = spawnBox(world, { x: 0, y: 0.5, width: 20, height: 1, type: 'static' })
  const box = spawnBox(world, { x: 0, y: -0.5, width: 1, height: 1 })
  for (let i = 0; i < 600 && !world.q.sleeping.has(box); i++) step(world)
  expect(world.q.sleeping.has(box)).toBe(true)
  return { world, ground, box }
}

describe('setVelocity / setAngularVelocity', () => {
  it('a sleeping body given a velocity wakes and moves (a raw write to Velocity would not)', () => {
    const { world, box } = restingBox()
    const x0 = world.components.Position.x[box]
    world.components.Velocity.x[box] = 3 // the raw write: the body sleeps on
    step(world)
    expect(world.components.Position.x[box]).toBe(x0)
    setVelocity(world, box, 3, 0)
    expect(world.q.sleeping.has(box)).toBe(false)
    step(world)
    // 3 m/s for one step, less what friction (μ g dt = 0.1 m/s per step) takes: 4.8..5 cm
    const dx = world.components.Position.x[box] - x0
    expect(dx).toBeGreaterThan(0.045)
    expect(dx).toBeLessThanOrEqual(0.05)
  })

  it('an angular velocity turns a free body by ω·dt per step', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 } })
    const box = spawnBox(world, { x: 0, y: 0, width: 1, height: 1 })
    setAngularVelocity(world, box, 2)
    step(world)
    expect(world.components.Angle.value[box]).toBeCloseTo(2 * DT, 12)
  })
})

describe('teleport', () => {
  it('moves a sleeping body, wakes it, sets the previous pose, the box and the queries', () => {
    const { world, box } = restingBox()
    teleport(world, box, { x: 5, y: -3, angle: 0.5 })
    const c = world.components
    expect([c.Position.x[box], c.Position.y[box], c.Angle.value[box]]).toEqual([5, -3, 0.5])
    expect([c.PrevPosition.x[box], c.PrevPosition.y[box], c.PrevAngle.value[box]]).toEqual([5, -3, 0.5])
    expect(world.q.sleeping.has(box)).toBe(false)
    const bp = /** @type {any} */ (world.broadphase)
    // a unit box turned 0.5 rad spans ±(cos 0.5 + sin 0.5)/2 about its centre
    const h = 0.5 * (Math.cos(0.5) + Math.sin(0.5))
    expect(bp.aabb[4 * box]).toBeLessThanOrEqual(5 - h)
    expect(bp.aabb[4 * box]).toBeGreaterThan(5 - h - world.settings.speculativeDistance)
    expect(bp.aabb[4 * box + 3]).toBeGreaterThanOrEqual(-3 + h)
    expect(raycast(world, { x: 5, y: -10, dx: 0, dy: 20 })?.entity).toBe(box)
    step(world) // it falls from its new place
    expect(c.Position.y[box]).toBeGreaterThan(-3)
    expect(c.Position.y[box]).toBeLessThan(-2.99)
  })

  it('teleporting a static platform away wakes the sleeping pile on it, which then falls', () => {
    const world = rigidWorld()
    const platform = spawnBox(world, { x: 0, y: 0.5, width: 4, height: 1, type: 'static' })
    const a = spawnBox(world, { x: 0, y: -0.5, width: 1, height: 1 })
    const b = spawnBox(world, { x: 0, y: -1.5, width: 1, height: 1 })
    for (let i = 0; i < 600 && !world.q.sleeping.has(b); i++) step(world)
    expect(world.q.sleeping.has(a) && world.q.sleeping.has(b)).toBe(true)
    teleport(world, platform, { x: 30 })
    expect(world.q.sleeping.has(a) || world.q.sleeping.has(b)).toBe(false)
    stepN(world, 30) // half a second of free fall: ½ g t² = 1.23 m
    expect(world.components.Position.y[a]).toBeGreaterThan(0.6)
    expect(world.components.Position.y[b]).toBeGreaterThan(-0.4)
  })

  it('drops the warm-start impulses of its contacts', () => {
    const { world, box } = restingBox()
    const C = world.contacts
    const i = [...Array(C.count).keys()].find((k) => C.bodyA[k] === box || C.bodyB[k] === box) ?? -1
    expect(C.normalImpulse[2 * i] + C.normalImpulse[2 * i + 1]).toBeGreaterThan(0)
    teleport(world, box, { x: 0.3 })
    expect([C.normalImpulse[2 * i], C.normalImpulse[2 * i + 1]]).toEqual([0, 0])
  })
})

describe('wake, putToSleep, keepAwake', () => {
  it('putToSleep sleeps the whole island at once; it then hangs where it was until woken', () => {
    const world = rigidWorld()
    spawnBox(world, { x: 0, y: 0.5, width: 20, height: 1, type: 'static' })
    const a = spawnBox(world, { x: 0, y: -0.5, width: 1, height: 1 })
    const b = spawnBox(world, { x: 0, y: -1.5, width: 1, height: 1 })
    const flying = spawnCircle(world, { x: 6, y: -5, radius: 0.3 })
    stepN(world, 5)
    putToSleep(world, b)
    expect(world.q.sleeping.has(a) && world.q.sleeping.has(b)).toBe(true) // touching: one island
    expect(world.q.sleeping.has(flying)).toBe(false)
    putToSleep(world, flying)
    const y = world.components.Position.y[flying]
    stepN(world, 60)
    expect(world.components.Position.y[flying]).toBe(y) // asleep in mid-air
    wake(world, flying)
    stepN(world, 10)
    expect(world.components.Position.y[flying]).toBeGreaterThan(y + 0.1)
  })

  it('keepAwake keeps a resting body (and its island) awake; released, it sleeps', () => {
    const world = rigidWorld()
    spawnBox(world, { x: 0, y: 0.5, width: 20, height: 1, type: 'static' })
    const box = spawnBox(world, { x: 0, y: -0.5, width: 1, height: 1 })
    const on = spawnBox(world, { x: 0, y: -1.5, width: 1, height: 1 })
    keepAwake(world, box, true)
    stepN(world, 300) // 5 s, ten times the sleep time
    expect(world.q.sleeping.has(box) || world.q.sleeping.has(on)).toBe(false)
    expect(() => putToSleep(world, on)).toThrow(
      `putToSleep: body ${box} in the island of ${on} is kept awake`,
    )
    keepAwake(world, box, false)
    stepN(world, 60)
    expect(world.q.sleeping.has(box) && world.q.sleeping.has(on)).toBe(true)
  })

  it('putToSleep needs the sleep system and enableSleep', () => {
    const world = createPhysicsWorld()
    attachPipeline(world, [detectContacts, integrateVelocities, solveContacts, integratePositions])
    const e = spawnCircle(world, { x: 0, y: 0, radius: 1 })
    expect(() => putToSleep(world, e)).toThrow('putToSleep: the world has no sleep system')
    const w2 = rigidWorld({ enableSleep: false })
    const e2 = spawnCircle(w2, { x: 0, y: 0, radius: 1 })
    expect(() => putToSleep(w2, e2)).toThrow('putToSleep: settings.enableSleep is false')
  })
})

describe('setBodyType', () => {
  it('static → dynamic: mass from the shape (density 1 when it had none), falls; back to static: stops', () => {
    const world = rigidWorld()
    const box = spawnBox(world, { x: 0, y: 0, width: 2, height: 1, type: 'static' })
    stepN(world, 10)
    expect(world.components.Position.y[box]).toBe(0)
    setBodyType(world, box, 'dynamic')
    const M = world.components.Mass
    expect(M.mass[box]).toBe(2) // 2 m² at 1 kg/m²
    expect(M.inertia[box]).toBeCloseTo((2 * (4 + 1)) / 12, 12) // m (w² + h²) / 12
    stepN(world, 30)
    expect(world.components.Position.y[box]).toBeGreaterThan(1)
    setBodyType(world, box, 'static')
    expect(world.components.Velocity.y[box]).toBe(0)
    expect(M.invMass[box]).toBe(0)
    const y = world.components.Position.y[box]
    stepN(world, 10)
    expect(world.components.Position.y[box]).toBe(y)
  })

  it('a platform turned dynamic drops the sleeping crates it carried', () => {
    const world = rigidWorld()
    const platform = spawnBox(world, { x: 0, y: 0.5, width: 4, height: 1, type: 'static', density: 3 })
    const crate = spawnBox(world, { x: 0, y: -0.5, width: 1, height: 1 })
    for (let i = 0; i < 600 && !world.q.sleeping.has(crate); i++) step(world)
    setBodyType(world, platform, 'dynamic')
    expect(world.components.Mass.mass[platform]).toBe(12) // its own density, 3 kg/m²
    expect(world.q.sleeping.has(crate)).toBe(false)
    stepN(world, 30)
    expect(world.components.Position.y[crate]).toBeGreaterThan(0.5)
  })

  it('kinematic: moves at its velocity, gravity and contacts do not change it', () => {
    const world = rigidWorld()
    const e = spawnBox(world, { x: 0, y: 0, width: 1, height: 1 })
    spawnCircle(world, { x: 0.5, y: -1, radius: 0.3 }) // falls on it
    setBodyType(world, e, 'kinematic')
    setVelocity(world, e, 1, 0)
    stepN(world, 60)
    expect(world.components.Position.x[e]).toBeCloseTo(1, 9)
    expect(world.components.Position.y[e]).toBe(0)
  })
})

describe('setFixedRotation', () => {
  it('a box dropped on its corner keeps its angle; unlocked, its inertia is back', () => {
    const world = rigidWorld()
    spawnBox(world, { x: 0, y: 0.5, width: 20, height: 1, type: 'static' })
    const fixed = spawnBox(world, { x: 0, y: -2, width: 1, height: 1, angle: 0.5 })
    const free = spawnBox(world, { x: 5, y: -2, width: 1, height: 1, angle: 0.5 })
    setFixedRotation(world, fixed, true)
    stepN(world, 120)
    expect(world.components.Angle.value[fixed]).toBe(0.5)
    expect(Math.abs(world.components.Angle.value[free] - 0.5)).toBeGreaterThan(0.1)
    setFixedRotation(world, fixed, false)
    expect(world.components.Mass.invInertia[fixed]).toBeCloseTo(6, 9) // I = m (1 + 1) / 12 = 1/6
  })

  it('survives a type change', () => {
    const world = rigidWorld()
    const e = spawnBox(world, { x: 0, y: 0, width: 1, height: 1, type: 'static' })
    setFixedRotation(world, e, true)
    setBodyType(world, e, 'dynamic')
    expect(world.components.Mass.invInertia[e]).toBe(0)
  })
})

describe('moveKinematic', () => {
  it('the body reaches the target pose at the end of the next step', () => {
    const world = rigidWorld()
    const e = spawnBox(world, { x: 0, y: 0, width: 2, height: 0.5, type: 'kinematic' })
    moveKinematic(world, e, 0.3, -0.1, 0.2)
    step(world)
    const c = world.components
    expect(c.Position.x[e]).toBeCloseTo(0.3, 12)
    expect(c.Position.y[e]).toBeCloseTo(-0.1, 12)
    expect(c.Angle.value[e]).toBeCloseTo(0.2, 12)
    expect(() => moveKinematic(world, spawnCircle(world, { x: 5, y: 0, radius: 1 }), 0, 0)).toThrow(
      'moveKinematic: e 2 is a dynamic body; moveKinematic drives kinematic bodies',
    )
  })

  it('a crate on a platform driven sideways rides with it (friction sees the velocity)', () => {
    const world = rigidWorld()
    const p = spawnBox(world, { x: 0, y: 0, width: 4, height: 0.5, type: 'kinematic' })
    const crate = spawnBox(world, { x: 0, y: -0.75, width: 1, height: 1, friction: 1 })
    stepN(world, 30)
    for (let i = 1; i <= 60; i++) {
      moveKinematic(world, p, i * 0.02, 0)
      step(world)
    }
    // the platform moved 1.2 m at 1.2 m/s; μ g = 9.8 m/s² brings the crate up to speed in 0.12 s
    expect(world.components.Position.x[crate]).toBeGreaterThan(1.0)
  })
})

describe('forces and impulses at points, torques', () => {
  // a 1 m box at 1 kg/m²: m = 1 kg, I = 1/6 kg·m²
  const free = () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 } })
    return { world, e: spawnBox(world, { x: 2, y: 3, width: 1, height: 1 }) }
  }
  it('applyImpulseAtPoint: Δv = J/m, Δω = r × J / I', () => {
    const { world, e } = free()
    applyImpulseAtPoint(world, e, 0, 1, 2.5, 3) // r = (0.5, 0): r × J = 0.5
    expect(world.components.Velocity.y[e]).toBeCloseTo(1, 12)
    expect(world.components.AngularVelocity.value[e]).toBeCloseTo(3, 12)
  })
  it('applyForceAtPoint for one step: Δv = F dt / m, Δω = (r × F) dt / I', () => {
    const { world, e } = free()
    applyForceAtPoint(world, e, 0, 6, 2.5, 3)
    step(world)
    expect(world.components.Velocity.y[e]).toBeCloseTo(6 * DT, 12)
    expect(world.components.AngularVelocity.value[e]).toBeCloseTo(3 * 6 * DT, 12)
    step(world) // forces last one step
    expect(world.components.Velocity.y[e]).toBeCloseTo(6 * DT, 12)
  })
  it('applyTorque and applyAngularImpulse', () => {
    const { world, e } = free()
    applyTorque(world, e, 1)
    step(world)
    expect(world.components.AngularVelocity.value[e]).toBeCloseTo(6 * DT, 12)
    applyAngularImpulse(world, e, 0.5)
    expect(world.components.AngularVelocity.value[e]).toBeCloseTo(6 * DT + 3, 12)
  })
  it('they wake a sleeping body', () => {
    const { world, box } = restingBox()
    applyAngularImpulse(world, box, 0.01)
    expect(world.q.sleeping.has(box)).toBe(false)
  })
})

describe('body control: bad input names function, field and value', () => {
  it('throws before touching the world', () => {
    const world = rigidWorld()
    const ground = spawnBox(world, { x: 0, y: 0, width: 5, height: 1, type: 'static' })
    const ball = spawnCircle(world, { x: 0, y: -3, radius: 0.5 })
    const h = bodyHandle(world, ball)
    expect(() => setVelocity(world, ball, Number.NaN, 0)).toThrow(
      'setVelocity: vx must be a finite number, got NaN',
    )
    expect(() => setVelocity(world, ground, 1, 0)).toThrow(
      `setVelocity: e ${ground} is a static body, which cannot move`,
    )
    expect(() => setAngularVelocity(world, ball, /** @type {any} */ ('1'))).toThrow(
      'setAngularVelocity: omega must be a finite number, got 1',
    )
    expect(() => teleport(world, ball, /** @type {any} */ ({ x: 1, z: 2 }))).toThrow(
      "teleport: pose: unknown key 'z'",
    )
    expect(() => teleport(world, ball, { angle: Number.POSITIVE_INFINITY })).toThrow(
      'teleport: angle must be a finite number, got Infinity',
    )
    expect(() => setBodyType(world, ball, /** @type {any} */ ('ghost'))).toThrow(
      "setBodyType: type must be 'dynamic', 'static' or 'kinematic', got 'ghost'",
    )
    const dot = spawnParticle(world, { x: 0, y: 0 })
    expect(() => setBodyType(world, dot, 'static')).toThrow(`setBodyType: e ${dot} has no collision shape`)
    expect(() => setFixedRotation(world, ball, /** @type {any} */ (1))).toThrow(
      'setFixedRotation: fixed must be true or false, got 1',
    )
    expect(() => keepAwake(world, ball, /** @type {any} */ ('yes'))).toThrow(
      'keepAwake: on must be true or false, got yes',
    )
    expect(() => putToSleep(world, ground)).toThrow(
      `putToSleep: e ${ground} is a static body; only dynamic bodies sleep`,
    )
    expect(() => moveKinematic(world, ball, 0, 0)).toThrow('moveKinematic: e')
    expect(() => applyForceAtPoint(world, ball, 1, 0, 0, /** @type {any} */ (undefined))).toThrow(
      'applyForceAtPoint: py must be a finite number, got undefined',
    )
    expect(() => applyImpulseAtPoint(world, ball, 1, Number.NaN, 0, 0)).toThrow(
      'applyImpulseAtPoint: jy must be a finite number, got NaN',
    )
    expect(() => applyTorque(world, ball, Number.NaN)).toThrow(
      'applyTorque: torque must be a finite number, got NaN',
    )
    expect(() => applyAngularImpulse(world, ball, Number.NaN)).toThrow(
      'applyAngularImpulse: impulse must be a finite number, got NaN',
    )
    expect(() => wake(world, 999)).toThrow('wake: e must be the entity id of a live body, got 999')
    const c = world.components
    expect([c.Velocity.x[ball], c.Velocity.y[ball], c.Position.x[ball]]).toEqual([0, 0, 0])
    removeBody(world, ball)
    expect(() => setVelocity(world, h, 1, 0)).toThrow('setVelocity: e: stale handle')
  })
})
