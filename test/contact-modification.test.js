import { describe, expect, it } from 'vitest'
import {
  attachPipeline,
  createPhysicsWorld,
  defineSystem,
  Phase,
  restore,
  setContactFriction,
  setContactRestitution,
  setContactTangentSpeed,
  snapshot,
  spawnBox,
  spawnCircle,
  spawnCompound,
  step,
  stepN,
} from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'

// Issue 30 item 6: a preSolve hook changes a contact's friction, restitution and tangent speed
// for the step (setContactFriction, setContactRestitution, setContactTangentSpeed: src/contacts.js),
// shapes have a surface speed of their own (tangentSpeed: a conveyor belt), and a compound's
// parts have their own collision group. Closed forms: a box on a belt accelerates at μ·g until
// it moves with the belt; a frictionless box slides down a slope at g·sin θ; a ball bounces to
// e²·h.

/**
 * A world running the rigid-body pipeline, with `hook` as a preSolve hook when given.
 * @param {import('../src/pipeline.js').Hooks['preSolve']} [hook]
 * @param {Partial<import('../src/settings.js').WorldSettings>} [settings]
 */
function worldWith(hook, settings = {}) {
  const world = createPhysicsWorld({ capacity: 512, ...settings })
  const systems = hook
    ? [
        defineSystem({ name: 'modify', phase: Phase.Forces, run() {}, hooks: { preSolve: hook } }),
        ...rigidBodySystems,
      ]
    : rigidBodySystems
  attachPipeline(world, systems)
  return world
}

/**
 * Box on a static belt (both μ = 0.5), the belt at `speed` m/s by `how`: 'hook' (the preSolve
 * hook sets the contact's tangent speed) or 'shape' (the belt's own tangentSpeed).
 * @param {'hook' | 'shape'} how @param {number} speed
 */
function conveyor(how, speed) {
  const ids = { belt: 0 }
  const world = worldWith(
    how === 'hook'
      ? (w, a, b) => {
          if (a === ids.belt || b === ids.belt) setContactTangentSpeed(w, speed)
          return true
        }
      : undefined,
  )
  ids.belt = spawnBox(world, {
    x: 0,
    y: 0.5,
    width: 200,
    height: 1,
    type: 'static',
    friction: 0.5,
    tangentSpeed: how === 'shape' ? speed : 0,
  })
  const box = spawnBox(world, { x: 0, y: -0.5, width: 1, height: 1, friction: 0.5 })
  return { world, box }
}

describe('a conveyor belt (tangent speed)', () => {
  for (const how of /** @type {const} */ (['hook', 'shape'])) {
    it(`${how}: a box on a belt at 2 m/s, μ = 0.5, accelerates at μ·g (1%) and then moves with it (1e-3 m/s), no creep`, () => {
      const { world, box } = conveyor(how, 2)
      const g = world.settings.gravity.y
      const dt = world.settings.dt
      const V = world.components.Velocity
      const P = world.components.Position
      // while it slips (v < 2 − μ·g·dt): the acceleration of every step
      let reached = -1
      let prev = 0
      for (let i = 0; i < 120 && reached < 0; i++) {
        step(world)
        const v = V.x[box]
        if (v < 2 - 0.5 * g * dt) {
          if (i > 0) expect(Math.abs((v - prev) / dt / (0.5 * g) - 1)).toBeLessThan(0.01)
        } else reached = i
        prev = v
      }
      // it reaches the belt's speed when μ·g·t = 2 (0.41 s), within two steps
      expect(reached * dt).toBeGreaterThan(2 / (0.5 * g) - 2 * dt)
      expect(reached * dt).toBeLessThan(2 / (0.5 * g) + 2 * dt)
      stepN(world, 30) // the last of the slip dies out
      // then with the belt: at its speed, no creep past it over 3 s
      const x0 = P.x[box]
      for (let i = 0; i < 180; i++) {
        step(world)
        expect(Math.abs(V.x[box] - 2)).toBeLessThan(1e-3)
      }
      expect(Math.abs((P.x[box] - x0) / 3 - 2)).toBeLessThan(1e-3)
    })
  }

  it('the sign does not depend on which body is A: a box on the belt and a belt on a box both go to +x', () => {
    // a static floor with a dynamic "tread" (tangentSpeed 2) lying on it crawls to +x, as the
    // surface of a body turning clockwise on screen would carry it
    const world = worldWith(undefined)
    spawnBox(world, { x: 0, y: 0.5, width: 200, height: 1, type: 'static', friction: 0.5 })
    const tread = spawnBox(world, { x: 0, y: -0.5, width: 1, height: 1, friction: 0.5, tangentSpeed: 2 })
    const ball = spawnCircle(world, { x: 5, y: -0.3, radius: 0.3, friction: 0.5, tangentSpeed: 2 })
    stepN(world, 120)
    expect(world.components.Velocity.x[tread]).toBeCloseTo(2, 3)
    // a disc's surface speed is taken along its outline as well (it rolls at ω = v/r then)
    expect(world.components.Velocity.x[ball]).toBeGreaterThan(0)
  })
})

describe('friction and restitution set by the hook', () => {
  it('friction 0 by the hook: a box slides down a 30° slope (μ = 0.8) at g·sin θ (0.5%)', () => {
    const theta = Math.PI / 6
    const ids = { slope: 0 }
    const world = worldWith((w, a, b) => {
      if (a === ids.slope || b === ids.slope) setContactFriction(w, 0)
      return true
    })
    const g = world.settings.gravity.y
    // a slope going down to +x (y down): a box turned by θ, its top face through the origin
    const L = 40,
      H = 2
    ids.slope = spawnBox(world, {
      x: -Math.sin(theta) * (H / 2),
      y: Math.cos(theta) * (H / 2),
      angle: theta,
      width: L,
      height: H,
      type: 'static',
      friction: 0.8,
    })
    const box = spawnBox(world, {
      x: Math.sin(theta) * 0.5 - 10 * Math.cos(theta),
      y: -Math.cos(theta) * 0.5 - 10 * Math.sin(theta),
      angle: theta,
      width: 1,
      height: 1,
      friction: 0.8,
    })
    const V = world.components.Velocity
    stepN(world, 10)
    const along = () => V.x[box] * Math.cos(theta) + V.y[box] * Math.sin(theta)
    const v0 = along()
    const steps = 60
    stepN(world, steps)
    const a = (along() - v0) / (steps * world.settings.dt)
    expect(Math.abs(a / (g * Math.sin(theta)) - 1)).toBeLessThan(0.005)
    // without the hook the box sticks (μ = 0.8 > tan 30°)
    const still = worldWith(undefined)
    spawnBox(still, {
      x: -Math.sin(theta) * (H / 2),
      y: Math.cos(theta) * (H / 2),
      angle: theta,
      width: L,
      height: H,
      type: 'static',
      friction: 0.8,
    })
    const held = spawnBox(still, {
      x: Math.sin(theta) * 0.5 - 10 * Math.cos(theta),
      y: -Math.cos(theta) * 0.5 - 10 * Math.sin(theta),
      angle: theta,
      width: 1,
      height: 1,
      friction: 0.8,
    })
    stepN(still, 70)
    expect(Math.abs(still.components.Velocity.x[held])).toBeLessThan(0.01)
  })

  // at 240 Hz: the restitution pass reverses the approach speed at the start of the impact step,
  // which at 60 Hz is g·dt = 0.16 m/s short of the 6.3 m/s at contact (the bounce 2.4% low, as
  // with a material's restitution: test/solver-collisions.test.js allows 5% there)
  it('restitution 0.8 by the hook on a dead floor: a ball dropped from 2 m bounces to e²·h (1%, at 240 Hz)', () => {
    const ids = { floor: 0 }
    const world = worldWith(
      (w, a, b) => {
        if (a === ids.floor || b === ids.floor) setContactRestitution(w, 0.8)
        return true
      },
      { dt: 1 / 240 },
    )
    ids.floor = spawnBox(world, { x: 0, y: 0.5, width: 20, height: 1, type: 'static', restitution: 0 })
    const r = 0.25,
      h = 2
    const ball = spawnCircle(world, { x: 0, y: -r - h, radius: r, restitution: 0 })
    const P = world.components.Position
    const V = world.components.Velocity
    // down, the bounce, then the highest point of the flight up
    let bounced = false
    let top = Infinity
    for (let i = 0; i < 960; i++) {
      step(world)
      if (!bounced && V.y[ball] < 0) bounced = true
      if (bounced) {
        top = Math.min(top, P.y[ball])
        if (V.y[ball] > 0) break
      }
    }
    expect(bounced).toBe(true)
    const height = -r - top
    expect(Math.abs(height / (0.8 * 0.8 * h) - 1)).toBeLessThan(0.01)
  })
})

/**
 * Two boxes dropped side by side on a ground and pushed sideways; the hook (when given) changes
 * box A's contacts only.
 * @param {boolean} hooked
 */
function twoBoxes(hooked) {
  const ids = { a: 0 }
  const world = worldWith(
    hooked
      ? (w, a, b) => {
          if (a === ids.a || b === ids.a) {
            setContactFriction(w, 0.1)
            setContactRestitution(w, 0.5)
            setContactTangentSpeed(w, -1)
          }
          return true
        }
      : undefined,
  )
  spawnBox(world, { x: 0, y: 0.5, width: 60, height: 1, type: 'static' })
  ids.a = spawnBox(world, { x: -10, y: -2, width: 1, height: 1, vx: 3 })
  const b = spawnBox(world, { x: 10, y: -2, width: 1, height: 1, vx: 3, angle: 0.3 })
  const c = spawnCircle(world, { x: 12, y: -3, radius: 0.4, vx: -1 })
  return { world, a: ids.a, b, c }
}

describe('a hook that modifies some contacts', () => {
  it('leaves the others bit for bit as without a hook', () => {
    const hooked = twoBoxes(true)
    const plain = twoBoxes(false)
    const H = hooked.world.components,
      N = plain.world.components
    let differs = false
    for (let i = 0; i < 240; i++) {
      step(hooked.world)
      step(plain.world)
      for (const e of [hooked.b, hooked.c]) {
        for (const [x, y] of [
          [H.Position.x, N.Position.x],
          [H.Position.y, N.Position.y],
          [H.Angle.value, N.Angle.value],
          [H.Velocity.x, N.Velocity.x],
          [H.Velocity.y, N.Velocity.y],
          [H.AngularVelocity.value, N.AngularVelocity.value],
        ])
          expect(Object.is(x[e], y[e])).toBe(true)
      }
      if (H.Position.x[hooked.a] !== N.Position.x[plain.a]) differs = true
    }
    expect(differs).toBe(true) // and box A did change
  })

  it('a change holds for its step only: a kept (reused) manifold takes the materials back when the hook stops, and keeps the change while it goes on', () => {
    const ids = { floor: 0, on: true }
    // awake throughout (a sleeping body's contacts are kept as they fell asleep, hook and all)
    const world = worldWith(
      (w, a, b) => {
        if (ids.on && (a === ids.floor || b === ids.floor)) {
          setContactFriction(w, 0.05)
          setContactRestitution(w, 0.3)
          // slow enough that the box stays within manifold reuse's reach for several steps
          setContactTangentSpeed(w, 1e-4)
        }
        return true
      },
      { enableSleep: false },
    )
    ids.floor = spawnBox(world, { x: 0, y: 0.5, width: 200, height: 1, type: 'static', friction: 0.4 })
    spawnBox(world, { x: 0, y: -0.5, width: 1, height: 1, friction: 0.9 })
    const C = () => world.contacts
    const bp = () => /** @type {import('../src/collision/broadphase.js').BroadPhase} */ (world.broadphase)
    let reusedWhileOn = 0
    for (let i = 0; i < 120; i++) {
      step(world)
      expect(C().count).toBe(1)
      expect(C().friction[0]).toBe(0.05)
      expect(C().restitution[0]).toBe(0.3)
      expect(C().tangentSpeed[0]).toBe(1e-4)
      reusedWhileOn += bp().reused
    }
    expect(reusedWhileOn).toBeGreaterThan(0) // the manifold was rebuilt from its kept output
    ids.on = false
    let reusedAfter = 0
    for (let i = 0; i < 60; i++) {
      step(world)
      expect(C().friction[0]).toBe(Math.sqrt(0.4 * 0.9))
      expect(C().restitution[0]).toBe(0)
      expect(C().tangentSpeed[0]).toBe(0)
      reusedAfter += bp().reused
    }
    expect(reusedAfter).toBeGreaterThan(0)
  })

  it('a snapshot keeps the tangent speeds and the restored world continues bit for bit', () => {
    const { world, box } = conveyor('shape', 2)
    stepN(world, 20)
    const copy = restore(JSON.parse(JSON.stringify(snapshot(world))), { systems: rigidBodySystems })
    stepN(world, 40)
    stepN(copy, 40)
    expect(copy.components.Material.tangentSpeed[1]).toBe(2)
    expect(Object.is(copy.components.Position.x[box], world.components.Position.x[box])).toBe(true)
    expect(Object.is(copy.components.Velocity.x[box], world.components.Velocity.x[box])).toBe(true)
  })
})

describe('contact modification: validation', () => {
  it('the setters refuse to run outside a preSolve hook', () => {
    const world = worldWith(undefined)
    expect(() => setContactFriction(world, 0.5)).toThrow(
      /^setContactFriction: may be called only inside a preSolve hook/,
    )
    expect(() => setContactRestitution(world, 0.5)).toThrow(
      /^setContactRestitution: may be called only inside a preSolve hook/,
    )
    expect(() => setContactTangentSpeed(world, 1)).toThrow(
      /^setContactTangentSpeed: may be called only inside a preSolve hook/,
    )
    expect(() => setContactFriction(/** @type {any} */ ({}), 0.5)).toThrow(
      /^setContactFriction: world must be a world/,
    )
  })

  const bad = /** @type {const} */ ([
    [
      (/** @type {any} */ w) => setContactFriction(w, -0.1),
      'setContactFriction: friction must be >= 0, got -0.1',
    ],
    [
      (/** @type {any} */ w) => setContactFriction(w, Number.NaN),
      'setContactFriction: friction must be a finite number, got NaN',
    ],
    [
      (/** @type {any} */ w) => setContactFriction(w, /** @type {any} */ ('0.5')),
      'setContactFriction: friction must be a finite number, got 0.5 (a string)',
    ],
    [
      (/** @type {any} */ w) => setContactRestitution(w, 1.5),
      'setContactRestitution: restitution must be in 0..1, got 1.5',
    ],
    [
      (/** @type {any} */ w) => setContactRestitution(w, -1),
      'setContactRestitution: restitution must be in 0..1, got -1',
    ],
    [
      (/** @type {any} */ w) => setContactTangentSpeed(w, Number.POSITIVE_INFINITY),
      'setContactTangentSpeed: tangentSpeed must be a finite number, got Infinity',
    ],
    [
      (/** @type {any} */ w) => setContactTangentSpeed(w, 2e6),
      'setContactTangentSpeed: tangentSpeed must be in -1000000..1000000, got 2000000',
    ],
  ])
  for (const [call, message] of bad) {
    it(message, () => {
      const world = worldWith((w) => {
        call(w)
        return true
      })
      spawnBox(world, { x: 0, y: 0.5, width: 10, height: 1, type: 'static' })
      spawnBox(world, { x: 0, y: -0.5, width: 1, height: 1 })
      expect(() => step(world)).toThrow(message)
      // the failed hook left nothing behind: outside a hook the setters are refused again
      expect(() => setContactFriction(world, 0.5)).toThrow(/only inside a preSolve hook/)
    })
  }

  it('spawn options: tangentSpeed must be a finite speed', () => {
    const world = worldWith(undefined)
    expect(() => spawnBox(world, { width: 1, height: 1, tangentSpeed: Number.NaN })).toThrow(
      'spawnBox: tangentSpeed must be a finite number, got NaN',
    )
    expect(() =>
      spawnCompound(world, {
        shapes: [{ type: 'circle', radius: 1, tangentSpeed: /** @type {any} */ ('x') }],
      }),
    ).toThrow('spawnCompound: shapes[0].tangentSpeed must be a finite number, got x (a string)')
    expect(() => spawnCompound(world, { shapes: [{ type: 'circle', radius: 1, group: 0.5 }] })).toThrow(
      'spawnCompound: shapes[0].group must be an integer',
    )
  })
})

describe('per-part collision filters on compounds', () => {
  /**
   * A compound of two boxes side by side falling onto two posts (one under each part); the left
   * part and the left post share a negative group (or the left part ignores the posts' layer).
   * @param {'group' | 'layer' | 'none'} filter
   */
  function dropOnPosts(filter) {
    const world = worldWith(undefined, { gravity: { x: 0, y: 9.81 } })
    const postL = spawnBox(world, {
      x: -1,
      y: 0,
      width: 1,
      height: 1,
      type: 'static',
      group: filter === 'group' ? -3 : 0,
      layer: filter === 'layer' ? 2 : 1,
    })
    spawnBox(world, { x: 1, y: 0, width: 1, height: 1, type: 'static' })
    spawnBox(world, { x: 0, y: 5.5, width: 20, height: 1, type: 'static' })
    /** @type {Record<string, number>} */
    const own = filter === 'group' ? { group: -3 } : filter === 'layer' ? { mask: 1 } : {}
    const body = spawnCompound(world, {
      x: 0,
      y: -2,
      shapes: [
        { type: 'box', x: -1, width: 0.8, height: 0.4, ...own },
        { type: 'box', x: 1, width: 0.8, height: 0.4 },
      ],
    })
    return { world, body, postL }
  }

  // the group case is new (a part's own group); the layer case held before it (a part's layer
  // and mask were already its own) and is here as the check of per-part filters
  for (const filter of /** @type {const} */ (['group', 'layer'])) {
    it(`${filter}: the filtered part passes through the left post while the other part lands on the right one`, () => {
      const { world, body } = dropOnPosts(filter)
      stepN(world, 120)
      // resting on the right post only, it tips over to the left and falls off it
      const a = world.components.Angle.value[body]
      expect(Math.abs(a)).toBeGreaterThan(0.3)
      const plain = dropOnPosts('none')
      stepN(plain.world, 120)
      // on both posts it lies flat on them
      expect(Math.abs(plain.world.components.Angle.value[plain.body])).toBeLessThan(1e-3)
      expect(plain.world.components.Position.y[plain.body]).toBeCloseTo(-0.7, 2)
    })
  }

  it("a part's group: given, else the body's; kept by snapshots", () => {
    const world = worldWith(undefined)
    const e = spawnCompound(world, {
      group: 4,
      shapes: [
        { type: 'circle', radius: 0.5, group: -2 },
        { type: 'circle', x: 2, radius: 0.5 },
      ],
    })
    const G = world.components.CollisionFilter.group
    const first = world.components.Compound.first[e]
    const second = world.components.Shape.next[first]
    expect([G[e], G[first], G[second]]).toEqual([4, -2, 4])
    const copy = restore(JSON.parse(JSON.stringify(snapshot(world))), { systems: rigidBodySystems })
    const G2 = copy.components.CollisionFilter.group
    expect([G2[e], G2[first], G2[second]]).toEqual([4, -2, 4])
  })
})
