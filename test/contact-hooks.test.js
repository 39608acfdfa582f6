import { describe, expect, it } from 'vitest'
import {
  attachPipeline,
  contactsOf,
  groundOf,
  createPhysicsWorld,
  defineSystem,
  Phase,
  removeBody,
  spawnBox,
  spawnCircle,
  step,
  stepN,
} from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'
import { rigidWorld } from './helpers/rigid.js'

describe('begin.impulse is the whole normal impulse of the impact', () => {
  // A 2 kg ball at 10 m/s into a static wall, no gravity: it leaves at e·10 m/s, so the wall gave
  // it m (1 + e) v. Several starting points, so that the wall is met at different moments of the
  // step (the approach is then stopped over one substep or two).
  for (const e of [0, 0.5, 1]) {
    for (const x0 of [0, 0.1, 0.23, 0.37]) {
      it(`e = ${e}, start at x = ${x0} m: ${2 * (1 + e) * 10} N·s`, () => {
        const world = rigidWorld({ gravity: { x: 0, y: 0 } })
        spawnBox(world, { x: 5, y: 0, width: 1, height: 4, type: 'static' })
        const ball = spawnCircle(world, { x: x0, y: 0, radius: 0.5, mass: 2, vx: 10, restitution: e })
        const V = world.components.Velocity
        let impulse = -1,
          dp = 0
        for (let i = 0; i < 60 && impulse < 0; i++) {
          const before = V.x[ball]
          step(world)
          if (world.events.begin.count === 1) {
            impulse = world.events.begin.impulse[0]
            dp = 2 * (before - V.x[ball])
          }
        }
        expect(impulse).toBeCloseTo(2 * (1 + e) * 10, 9)
        expect(impulse).toBeCloseTo(dp, 9)
      })
    }
  }
})

describe('contactsOf', () => {
  it("one body's begin and end events, with the other body and the normal from this body", () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 } })
    const wall = spawnBox(world, { x: 5, y: 0, width: 1, height: 4, type: 'static' })
    const ball = spawnCircle(world, { x: 0, y: 0, radius: 0.5, mass: 2, vx: 10, restitution: 0.5 })
    const bystander = spawnCircle(world, { x: 0, y: 10, radius: 0.5 })
    const seen = []
    const ends = []
    const reuse = /** @type {import('../src/contacts.js').ContactOf[]} */ ([])
    for (let i = 0; i < 60; i++) {
      step(world)
      for (const c of contactsOf(world, ball, 'begin', reuse)) seen.push({ ...c })
      for (const c of contactsOf(world, ball, 'end')) ends.push(c.other)
      expect(contactsOf(world, bystander, 'begin')).toEqual([])
    }
    expect(seen.length).toBe(1)
    expect(seen[0].other).toBe(wall)
    expect(seen[0].nx).toBeCloseTo(1, 12) // from the ball towards the wall
    expect(seen[0].ny).toBeCloseTo(0, 12)
    expect(seen[0].impulse).toBeCloseTo(30, 9)
    expect(seen[0].speed).toBeCloseTo(10, 9)
    expect(ends).toEqual([wall])
  })

  it('the same event seen from the other body has the normal flipped', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 } })
    const a = spawnCircle(world, { x: 0, y: 0, radius: 0.5, vx: 4 })
    const b = spawnBox(world, { x: 3, y: 0, width: 1, height: 1 })
    for (let i = 0; i < 60 && world.events.begin.count === 0; i++) step(world)
    const [fromA] = contactsOf(world, a, 'begin')
    const [fromB] = contactsOf(world, b, 'begin')
    expect(fromA.other).toBe(b)
    expect(fromB.other).toBe(a)
    expect(fromA.nx).toBeCloseTo(1, 12)
    expect(fromB.nx).toBeCloseTo(-1, 12)
    expect(fromA.impulse).toBe(fromB.impulse)
  })

  it('sensor events, and the end events of a removed body by its old id', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 } })
    const coin = spawnCircle(world, { x: 2, y: 0, radius: 0.3, type: 'static', sensor: true })
    const player = spawnCircle(world, { x: 0, y: 0, radius: 0.3, vx: 3 })
    const hits = []
    for (let i = 0; i < 60; i++) {
      step(world)
      for (const c of contactsOf(world, player, 'sensorBegin')) hits.push(c.other)
    }
    expect(hits).toEqual([coin])
    const w2 = rigidWorld()
    const ground = spawnBox(w2, { x: 0, y: 5, width: 4, height: 1, type: 'static' })
    const crate = spawnBox(w2, { x: 0, y: 4, width: 1, height: 1 })
    stepN(w2, 30)
    expect(contactsOf(w2, crate, 'end')).toEqual([])
    removeBody(w2, crate)
    step(w2)
    expect(contactsOf(w2, crate, 'end').map((c) => c.other)).toEqual([ground])
  })

  it('bad input names function, field and value', () => {
    const world = rigidWorld()
    const e = spawnCircle(world, { x: 0, y: 0, radius: 1 })
    expect(() => contactsOf(world, e, /** @type {any} */ ('hit'))).toThrow(
      "contactsOf: kind must be one of begin, end, sensorBegin, sensorEnd, got 'hit'",
    )
    expect(() => contactsOf(world, 77, 'begin')).toThrow(
      'contactsOf: e must be the entity id of a live body, got 77',
    )
    expect(() => contactsOf(world, e, 'begin', /** @type {any} */ ({}))).toThrow(
      'contactsOf: out must be an array',
    )
  })
})

/**
 * A one-way platform through the preSolve hook: a contact with the platform is disabled while
 * the other body's bottom is more than 10 cm below the platform's top or it moves up.
 * @param {number} platformId filled in after spawning
 */
function oneWay(platformId) {
  const state = { platform: platformId, calls: 0 }
  const system = defineSystem({
    name: 'oneWayPlatforms',
    phase: Phase.Forces,
    run() {},
    hooks: {
      preSolve(world, a, b) {
        state.calls++
        if (a !== state.platform && b !== state.platform) return true
        const other = a === state.platform ? b : a
        const P = world.components.Position
        const top = P.y[state.platform] - 0.25 // half the platform's height
        const bottom = P.y[other] + world.components.Circle.radius[other]
        // kept once the body's bottom is above the top, give or take a resting overlap (a
        // tolerance of the slop would flicker on and off as the solver lets it sink that far),
        // and it is not moving up (−y): on its way up it would graze the top as it leaves
        return bottom <= top + 0.1 && world.components.Velocity.y[other] > -0.1
      },
    },
  })
  return { state, system }
}

describe('preSolve hook', () => {
  it('a ball thrown up through a one-way platform passes it, then lands on it', () => {
    const { state, system } = oneWay(0)
    const world = createPhysicsWorld({ capacity: 256 })
    attachPipeline(world, [system, ...rigidBodySystems])
    const platform = spawnBox(world, { x: 0, y: 0, width: 4, height: 0.5, type: 'static' })
    state.platform = platform
    // from 2 m below at 9 m/s: it rises 9²/(2 g) = 4.1 m, well above the platform, and falls back
    const ball = spawnCircle(world, { x: 0, y: 2, radius: 0.2, vy: -9 })
    const begins = []
    let highest = 2
    for (let i = 0; i < 240; i++) {
      step(world)
      highest = Math.min(highest, world.components.Position.y[ball])
      for (const c of contactsOf(world, ball, 'begin')) begins.push({ other: c.other, step: i, vy: c.ny })
    }
    expect(highest).toBeLessThan(-1.5) // went through
    expect(world.components.Position.y[ball]).toBeCloseTo(-0.25 - 0.2, 2) // resting on top
    expect(begins.length).toBe(1) // no touch on the way up
    expect(begins[0].other).toBe(platform)
    expect(begins[0].vy).toBeCloseTo(1, 9) // the normal from the ball points down onto the platform
    expect(state.calls).toBeGreaterThan(0)
  })

  it('without the hook the same ball bounces off the underside', () => {
    const world = rigidWorld()
    spawnBox(world, { x: 0, y: 0, width: 4, height: 0.5, type: 'static' })
    const ball = spawnCircle(world, { x: 0, y: 2, radius: 0.2, vy: -9 })
    let highest = 2
    for (let i = 0; i < 240; i++) {
      step(world)
      highest = Math.min(highest, world.components.Position.y[ball])
    }
    expect(highest).toBeGreaterThan(0.25 + 0.2 - 0.01)
  })

  it('is deterministic, and a hook that returns a non-boolean is an error', () => {
    const run = () => {
      const { state, system } = oneWay(0)
      const world = createPhysicsWorld({ capacity: 256 })
      attachPipeline(world, [system, ...rigidBodySystems])
      state.platform = spawnBox(world, { x: 0, y: 0, width: 4, height: 0.5, type: 'static' })
      const balls = []
      for (let i = 0; i < 10; i++)
        balls.push(spawnCircle(world, { x: -1.5 + 0.33 * i, y: 2 + 0.1 * i, radius: 0.15, vy: -8 - 0.2 * i }))
      stepN(world, 180)
      return balls.map((e) => [world.components.Position.x[e], world.components.Position.y[e]])
    }
    expect(run()).toEqual(run())
    const bad = defineSystem({
      name: 'bad',
      phase: Phase.Forces,
      run() {},
      hooks: { preSolve: () => /** @type {any} */ (1) },
    })
    const world = createPhysicsWorld({ capacity: 64 })
    attachPipeline(world, [bad, ...rigidBodySystems])
    spawnBox(world, { x: 0, y: 0, width: 4, height: 0.5, type: 'static' })
    spawnCircle(world, { x: 0, y: -0.4, radius: 0.2 })
    expect(() => step(world)).toThrow(
      'detectContacts: a preSolve hook must return true (keep the contact) or false (disable it), got 1',
    )
  })
})

describe('groundOf', () => {
  it('standing on flat ground, in the air, against a wall', () => {
    const world = rigidWorld()
    const ground = spawnBox(world, { x: 0, y: 0.5, width: 20, height: 1, type: 'static' })
    const wall = spawnBox(world, { x: 3, y: -3, width: 1, height: 6, type: 'static' })
    const box = spawnBox(world, { x: 0, y: -0.5, width: 1, height: 1 })
    const flyer = spawnCircle(world, { x: -5, y: -6, radius: 0.3 })
    // pressed against the wall, off the ground (gravity sideways for this one body is not
    // possible: a body pushed into the wall by a force instead)
    const leaner = spawnBox(world, { x: 2.25, y: -4, width: 0.5, height: 0.5, gravityScale: 0 })
    for (let i = 0; i < 30; i++) {
      world.components.Force.x[leaner] = 20
      world.forcesDirty = true
      step(world)
    }
    const g = groundOf(world, box)
    expect(g?.ground).toBe(ground)
    expect(g?.nx).toBeCloseTo(0, 9)
    expect(g?.ny).toBeCloseTo(-1, 9) // up, from the ground to the box
    expect(g?.slope).toBeCloseTo(0, 6)
    expect([g?.vx, g?.vy]).toEqual([0, 0])
    expect(groundOf(world, flyer)).toBeNull()
    expect(world.contacts.count).toBeGreaterThan(0)
    expect(groundOf(world, leaner)).toBeNull() // touches only the wall (slope 90°)
    expect(groundOf(world, leaner, { maxSlope: Math.PI / 2 })?.ground).toBe(wall)
  })

  it('a slope counts up to maxSlope', () => {
    const world = rigidWorld()
    const a = (30 * Math.PI) / 180
    const slope = spawnBox(world, { x: 0, y: 0, width: 10, height: 1, angle: a, type: 'static', friction: 1 })
    // a box resting on the slope's top face, turned with it
    const box = spawnBox(world, {
      x: -Math.sin(a) * 1,
      y: -Math.cos(a) * 1,
      width: 1,
      height: 1,
      angle: a,
      friction: 1,
    })
    stepN(world, 20)
    const g = groundOf(world, box)
    expect(g?.ground).toBe(slope)
    expect(g?.slope).toBeCloseTo(a, 2)
    expect(groundOf(world, box, { maxSlope: (20 * Math.PI) / 180 })).toBeNull()
  })

  it("a moving platform's velocity at the contact, to ride it", () => {
    const world = rigidWorld()
    const lift = spawnBox(world, { x: 0, y: 0, width: 4, height: 0.5, type: 'kinematic', vx: 2, vy: -1 })
    const box = spawnBox(world, { x: 0, y: -0.75, width: 1, height: 1, friction: 1 })
    stepN(world, 5)
    const g = groundOf(world, box)
    expect(g?.ground).toBe(lift)
    expect(g?.vx).toBeCloseTo(2, 12)
    expect(g?.vy).toBeCloseTo(-1, 12)
    // a turning platform: v + ω × r at the contact point
    const world2 = rigidWorld()
    const wheel = spawnBox(world2, { x: 0, y: 0, width: 6, height: 0.5, type: 'kinematic', omega: -0.1 })
    const rider = spawnBox(world2, { x: 2, y: -0.75, width: 0.5, height: 1, friction: 1 })
    step(world2)
    const h = groundOf(world2, rider)
    expect(h?.ground).toBe(wheel)
    const C = world2.contacts
    const i = [...Array(C.count).keys()].find((k) => C.bodyA[k] === rider || C.bodyB[k] === rider) ?? 0
    const gA = C.bodyA[i] === wheel
    const rx = gA ? C.anchorAx[2 * i] : C.anchorBx[2 * i]
    expect(h?.vy).toBeCloseTo(-0.1 * rx, 12) // ω × r, r about 2 m out along x (turning up under the rider)
    expect(rx).toBeGreaterThan(1.5)
  })

  it('bad input names function, field and value', () => {
    const world = rigidWorld()
    const e = spawnCircle(world, { x: 0, y: 0, radius: 1 })
    expect(() => groundOf(world, e, { maxSlope: -1 })).toThrow(
      'groundOf: maxSlope must be an angle in 0..π rad, got -1',
    )
    expect(() => groundOf(world, e, /** @type {any} */ ({ slope: 1 }))).toThrow(
      "groundOf: unknown option 'slope'",
    )
    expect(() => groundOf(world, 99, {})).toThrow('groundOf: e must be the entity id of a live body, got 99')
  })
})
