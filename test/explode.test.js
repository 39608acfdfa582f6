import { hasComponent } from 'bitecs'
import { describe, expect, it } from 'vitest'
import {
  attachPipeline,
  createPhysicsWorld,
  defineSystem,
  explode,
  Phase,
  spawnBox,
  spawnCapsule,
  spawnCircle,
  spawnCompound,
  step,
  stepN,
} from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'

// Issue 30 item 7: explode(world, { x, y, radius, falloff, impulsePerLength, mask }) gives each
// dynamic shape in reach the impulse J = impulsePerLength · L · s · u at its point p closest to
// the centre c (src/explode.js, docs/physics.md "Explosions"): u = (p − c)/|p − c|, L the shape's
// width across u, s = 1 within the radius, (radius + falloff − d)/falloff beyond. Each expectation
// below is worked out by hand from the geometry; the momentum the body gets must match to 1e-9.

const ZERO_G = { x: 0, y: 0 }

/** @param {Partial<import('../src/settings.js').WorldSettings>} [settings] */
function world0(settings = {}) {
  const world = createPhysicsWorld({ capacity: 256, gravity: ZERO_G, ...settings })
  attachPipeline(world, rigidBodySystems)
  return world
}

/**
 * The momentum body e got from an explosion: m·Δv and I·Δω against the impulse J = (jx, jy)
 * at lever arm r = (rx, ry) from its centre of mass.
 * @param {import('../src/world.js').PhysicsWorld} world @param {number} e
 * @param {number} jx @param {number} jy @param {number} rx @param {number} ry
 */
function expectMomentum(world, e, jx, jy, rx, ry) {
  const c = world.components
  const m = c.Mass.mass[e],
    I = c.Mass.inertia[e]
  expect(Math.abs(m * c.Velocity.x[e] - jx)).toBeLessThan(1e-9)
  expect(Math.abs(m * c.Velocity.y[e] - jy)).toBeLessThan(1e-9)
  expect(Math.abs(I * c.AngularVelocity.value[e] - (rx * jy - ry * jx))).toBeLessThan(1e-9)
}

describe('explode: the momentum each body gets (1e-9)', () => {
  // centre (0, 0), radius 2, falloff 2: full impulse up to d = 2, none beyond d = 4
  const blast = { x: 0, y: 0, radius: 2, falloff: 2, impulsePerLength: 3 }

  it('a disc: J along the line to its centre, L = 2r, no spin', () => {
    const world = world0()
    const ball = spawnCircle(world, { x: 3, y: 0, radius: 0.5 })
    expect(explode(world, blast)).toBe(1)
    // closest point (2.5, 0): d = 2.5, s = (4 − 2.5)/2 = 0.75, L = 1
    expectMomentum(world, ball, 3 * 1 * 0.75, 0, -0.5, 0)
  })

  it('a box off the line through its centre: J at its nearest corner, L its width across u, and a spin', () => {
    const world = world0()
    const box = spawnBox(world, { x: 2, y: 3, width: 1, height: 1 })
    explode(world, blast)
    // nearest corner p = (1.5, 2.5), d = √8.5; a unit square's width across u is |u_x| + |u_y|
    const d = Math.hypot(1.5, 2.5)
    const ux = 1.5 / d,
      uy = 2.5 / d
    const L = ux + uy
    const mag = 3 * L * ((4 - d) / 2)
    expectMomentum(world, box, mag * ux, mag * uy, 1.5 - 2, 2.5 - 3)
    expect(world.components.AngularVelocity.value[box]).not.toBe(0)
  })

  it('a turned box within the radius: full impulse, L its long side', () => {
    const world = world0()
    const plank = spawnBox(world, { x: -2.5, y: 0, width: 2, height: 0.5, angle: Math.PI / 2 })
    explode(world, blast)
    // turned upright: its near face at x = −2.25, d = 2.25 > 2 (s = 0.875), seen 2 m wide
    expectMomentum(world, plank, -3 * 2 * 0.875, 0, 0.25, 0)
  })

  it('a capsule side-on: L = its length + 2r', () => {
    const world = world0()
    const cap = spawnCapsule(world, { x1: -1, y1: -3, x2: 1, y2: -3, radius: 0.25 })
    explode(world, blast)
    // closest point (0, −2.75): u = (0, −1), L = 2 + 0.5, s = (4 − 2.75)/2
    expectMomentum(world, cap, 0, -3 * 2.5 * 0.625, 0, 0.25)
  })

  it('a compound: one impulse per part in reach, each at its part, summed on the body', () => {
    const world = world0()
    const body = spawnCompound(world, {
      x: -2.5,
      y: 1.5,
      shapes: [
        { type: 'circle', radius: 0.3 },
        { type: 'circle', x: 1, radius: 0.3 },
        { type: 'box', x: -3, width: 0.4, height: 0.4 }, // 5.2 m away: out of reach
      ],
    })
    explode(world, blast)
    const P = world.components.Position
    let jx = 0,
      jy = 0,
      torque = 0
    for (const [cx, cy] of [
      [-2.5, 1.5],
      [-1.5, 1.5],
    ]) {
      const dc = Math.hypot(cx, cy)
      const ux = cx / dc,
        uy = cy / dc
      const d = dc - 0.3
      const s = d <= 2 ? 1 : (4 - d) / 2
      const mag = 3 * 0.6 * s
      const px = cx - 0.3 * ux,
        py = cy - 0.3 * uy
      jx += mag * ux
      jy += mag * uy
      torque += (px - P.x[body]) * mag * uy - (py - P.y[body]) * mag * ux
    }
    const c = world.components
    expect(Math.abs(c.Mass.mass[body] * c.Velocity.x[body] - jx)).toBeLessThan(1e-9)
    expect(Math.abs(c.Mass.mass[body] * c.Velocity.y[body] - jy)).toBeLessThan(1e-9)
    expect(Math.abs(c.Mass.inertia[body] * c.AngularVelocity.value[body] - torque)).toBeLessThan(1e-9)
  })

  it('the centre inside a shape: J at its centre, along +x when the centre is its centre', () => {
    const world = world0()
    const box = spawnBox(world, { x: 0, y: 0, width: 1, height: 3 })
    explode(world, { x: 0, y: 0, radius: 1, impulsePerLength: 2 })
    // d = 0, p = the centroid = c: u = (1, 0), L = the height 3 (its extent along y)
    expectMomentum(world, box, 2 * 3, 0, 0, 0)
    const off = world0()
    const b2 = spawnBox(off, { x: 0.2, y: 0, width: 1, height: 3 })
    explode(off, { x: 0, y: 0, radius: 1, impulsePerLength: 2 })
    expectMomentum(off, b2, 2 * 3, 0, 0, 0)
  })

  it('a negative impulsePerLength pulls in (an implosion)', () => {
    const world = world0()
    const ball = spawnCircle(world, { x: 0, y: 1.5, radius: 0.5 })
    explode(world, { x: 0, y: 0, radius: 2, impulsePerLength: -1 })
    expectMomentum(world, ball, 0, -1 * 1, 0, -0.5)
  })

  it('without falloff nothing beyond the radius; at the radius the full impulse', () => {
    const world = world0()
    const at = spawnCircle(world, { x: 2.5, y: 0, radius: 0.5 })
    const past = spawnCircle(world, { x: 0, y: 2.5 + 1e-6, radius: 0.5 })
    expect(explode(world, { x: 0, y: 0, radius: 2, impulsePerLength: 1 })).toBe(1)
    expectMomentum(world, at, 1, 0, -0.5, 0)
    expect(world.components.Velocity.y[past]).toBe(0)
  })
})

describe('explode: what it does not reach', () => {
  it('bodies beyond radius + falloff, static and kinematic bodies, sensors and masked-out layers get nothing', () => {
    const world = world0()
    const far = spawnCircle(world, { x: 4.6, y: 0, radius: 0.5 }) // d = 4.1
    const corner = spawnCircle(world, { x: 3.2, y: 3.2, radius: 0.3 }) // its box meets the reach's, d = 4.23
    const wall = spawnBox(world, { x: 0, y: 2, width: 4, height: 0.5, type: 'static' })
    const lift = spawnBox(world, { x: 0, y: -2, width: 2, height: 0.5, type: 'kinematic', vx: 1 })
    const trigger = spawnCircle(world, { x: -2, y: 0, radius: 0.5, sensor: true })
    const other = spawnCircle(world, { x: 1, y: 1, radius: 0.3, layer: 2 })
    const near = spawnCircle(world, { x: -1, y: -1, radius: 0.3 })
    const V = world.components.Velocity,
      W = world.components.AngularVelocity.value
    expect(explode(world, { x: 0, y: 0, radius: 2, falloff: 2, impulsePerLength: 5, mask: 1 })).toBe(1)
    for (const e of [far, corner, wall, trigger, other]) expect([V.x[e], V.y[e], W[e]]).toEqual([0, 0, 0])
    expect([V.x[lift], V.y[lift], W[lift]]).toEqual([1, 0, 0])
    expect(V.x[near]).toBeLessThan(0)
    // the default mask reaches every layer
    explode(world, { x: 0, y: 0, radius: 2, impulsePerLength: 5 })
    expect(V.x[other]).toBeGreaterThan(0)
  })

  it('a sleeping body in reach wakes and takes the impulse', () => {
    const world = createPhysicsWorld({ capacity: 256 })
    attachPipeline(world, rigidBodySystems)
    spawnBox(world, { x: 0, y: 0.5, width: 20, height: 1, type: 'static' })
    const crate = spawnBox(world, { x: 0, y: -0.5, width: 1, height: 1 })
    for (let i = 0; i < 600 && !hasComponent(world, crate, world.components.Sleeping); i++) step(world)
    expect(hasComponent(world, crate, world.components.Sleeping)).toBe(true)
    explode(world, { x: -1, y: -0.5, radius: 1, impulsePerLength: 2 })
    expect(hasComponent(world, crate, world.components.Sleeping)).toBe(false)
    // its near face (x = −0.5) at d = 0.5: J = 2 · 1 (its height) along +x
    expect(world.components.Mass.mass[crate] * world.components.Velocity.x[crate]).toBeCloseTo(2, 9)
    step(world)
    expect(world.components.Position.x[crate]).toBeGreaterThan(0)
  })
})

describe('explode: validation', () => {
  const ok = { x: 0, y: 0, radius: 1, impulsePerLength: 1 }
  const cases = /** @type {[string, unknown, string][]} */ ([
    ['not an object', 5, 'explode: options must be an object'],
    ['unknown key', { ...ok, radious: 1 }, "explode: unknown option 'radious'"],
    ['x missing', { ...ok, x: undefined }, 'explode: x must be a finite number, got undefined'],
    ['y NaN', { ...ok, y: Number.NaN }, 'explode: y must be a finite number, got NaN'],
    [
      'radius missing',
      { x: 0, y: 0, impulsePerLength: 1 },
      'explode: radius must be a finite number, got undefined',
    ],
    ['radius negative', { ...ok, radius: -1 }, 'explode: radius must be >= 0, got -1'],
    ['radius huge', { ...ok, radius: 1e7 }, 'explode: radius must be at most 1000000, got 10000000'],
    ['falloff negative', { ...ok, falloff: -0.5 }, 'explode: falloff must be >= 0, got -0.5'],
    [
      'falloff a string',
      { ...ok, falloff: '1' },
      'explode: falloff must be a finite number, got 1 (a string)',
    ],
    [
      'impulsePerLength missing',
      { x: 0, y: 0, radius: 1 },
      'explode: impulsePerLength must be a finite number, got undefined',
    ],
    [
      'impulsePerLength infinite',
      { ...ok, impulsePerLength: Number.POSITIVE_INFINITY },
      'explode: impulsePerLength must be a finite number, got Infinity',
    ],
    ['mask negative', { ...ok, mask: -1 }, 'explode: mask must be a 32-bit unsigned integer, got -1'],
    ['mask fractional', { ...ok, mask: 1.5 }, 'explode: mask must be a 32-bit unsigned integer, got 1.5'],
  ])
  for (const [what, o, msg] of cases) {
    it(`${what}: ${msg}`, () => {
      const world = world0()
      const ball = spawnCircle(world, { x: 0.5, y: 0, radius: 0.2 })
      expect(() => explode(world, /** @type {any} */ (o))).toThrow(msg)
      expect(world.components.Velocity.x[ball]).toBe(0)
    })
  }

  it('not a world', () => {
    expect(() => explode(/** @type {any} */ ({}), ok)).toThrow(
      'explode: world must be a world made by createPhysicsWorld',
    )
  })

  it('an impulse that would give a body a speed above the limit is refused, and changes nothing', () => {
    const world = world0()
    const a = spawnCircle(world, { x: 0.5, y: 0, radius: 0.2 })
    const b = spawnCircle(world, { x: -0.5, y: 0, radius: 0.2, density: 1e-6 })
    expect(() => explode(world, { ...ok, impulsePerLength: 1e3 })).toThrow(
      /^explode: impulsePerLength would give the body a speed of/,
    )
    expect([world.components.Velocity.x[a], world.components.Velocity.x[b]]).toEqual([0, 0])
  })

  it('not while the world is locked (from a preSolve hook)', () => {
    const world = createPhysicsWorld({ capacity: 64 })
    let error = ''
    const bomb = defineSystem({
      name: 'bomb',
      phase: Phase.Forces,
      run() {},
      hooks: {
        preSolve(w) {
          try {
            explode(w, ok)
          } catch (e) {
            error = /** @type {Error} */ (e).message
          }
          return true
        },
      },
    })
    attachPipeline(world, [bomb, ...rigidBodySystems])
    spawnBox(world, { x: 0, y: 0.5, width: 10, height: 1, type: 'static' })
    spawnBox(world, { x: 0, y: -0.5, width: 1, height: 1 })
    stepN(world, 2)
    expect(error).toMatch(/^explode: called while the world is locked/)
  })
})
