import { describe, expect, it } from 'vitest'
import { attachPipeline, createPhysicsWorld, runScene, spawnCircle, step } from '../src/index.js'
import circles from '../scenes/circles.js'
import { impactSystems, rigidBodySystems } from '../systems/index.js'
import { sceneResources } from '../scenes/resources.js'

/**
 * Total kinetic energy of the scene's balls, computed here from the state.
 * @param {import('../src/world.js').PhysicsWorld} world
 */
function kinetic(world) {
  const V = world.components.Velocity,
    M = world.components.Mass
  let ke = 0
  for (const e of sceneResources(world).circles.balls) ke += 0.5 * M.mass[e] * (V.x[e] ** 2 + V.y[e] ** 2)
  return ke
}

/**
 * Run the scene for 60 s; KE ratio end/start and the worst excursion of a ball edge past the screen.
 * @param {Record<string, unknown>} params
 */
function soak(params) {
  let ke0 = Number.NaN
  let worst = -Infinity
  let centreOutside = 0
  const { world } = runScene(circles, {
    seconds: 60,
    params,
    onStep(w, i) {
      if (i === 0) ke0 = kinetic(w) // the first step: after it, nothing has collided yet (no contacts at t = 0)
      const { balls, width, height } = sceneResources(w).circles
      const P = w.components.Position,
        R = w.components.Circle.radius
      for (const e of balls) {
        const x = P.x[e],
          y = P.y[e],
          r = R[e]
        if (!(x > 0 && x < width && y > 0 && y < height)) centreOutside++
        worst = Math.max(worst, r - x, x + r - width, r - y, y + r - height)
      }
    },
  })
  return { ratio: kinetic(world) / ke0, worst, centreOutside, world }
}

/** @type {ReturnType<typeof soak> | undefined} */
let defaultSoak
/** The default scene's 60 s soak, run once for the tests that read it. */
const soakDefault = () => {
  defaultSoak ??= soak({})
  return defaultSoak
}

describe('circles scene (e = 1, no friction, restitution threshold 0, no gravity)', () => {
  it('the scene really is set up that way, with mass ∝ area', () => {
    const { world } = runScene(circles, { steps: 0 })
    expect(world.settings.restitutionThreshold).toBe(0)
    const M = world.components.Mass.mass,
      R = world.components.Circle.radius
    for (const e of sceneResources(world).circles.balls) {
      expect(world.components.Material.restitution[e]).toBe(1)
      expect(world.components.Material.friction[e]).toBe(0)
      expect(M[e] / (Math.PI * R[e] * R[e])).toBeCloseTo(1, 12)
    }
  })

  it.each([
    ['the soft contact solve', rigidBodySystems],
    ['the exact impact resolver', impactSystems],
  ])(
    'an isolated pair collision is exact to 1e-9 with %s (normal part by the 1D formula, tangential kept)',
    (_name, systems) => {
      const world = createPhysicsWorld({ ...circles.settings, capacity: 64 })
      attachPipeline(world, systems)
      // line of centres along n = (cos 30°, sin 30°); both share the tangential velocity w·t, so
      // the normal never turns and the 2D result is exactly the 1D formula along n
      const n = [Math.cos(Math.PI / 6), Math.sin(Math.PI / 6)],
        t = [-n[1], n[0]]
      const r1 = 0.3,
        r2 = 0.5
      const m1 = Math.PI * r1 * r1,
        m2 = Math.PI * r2 * r2
      const u1 = 2.5,
        u2 = -0.8,
        w = 0.7
      const a = spawnCircle(world, {
        x: 0,
        y: 0,
        radius: r1,
        restitution: 1,
        friction: 0,
        vx: u1 * n[0] + w * t[0],
        vy: u1 * n[1] + w * t[1],
      })
      const b = spawnCircle(world, {
        x: 2 * n[0],
        y: 2 * n[1],
        radius: r2,
        restitution: 1,
        friction: 0,
        vx: u2 * n[0] + w * t[0],
        vy: u2 * n[1] + w * t[1],
      })
      for (let i = 0; i < 120; i++) step(world)
      const V = world.components.Velocity
      const P = m1 * u1 + m2 * u2
      const u1x = (P + m2 * (u2 - u1)) / (m1 + m2),
        u2x = (P + m1 * (u1 - u2)) / (m1 + m2)
      /** @type {(e: number, d: number[]) => number} */
      const dot = (e, d) => V.x[e] * d[0] + V.y[e] * d[1]
      expect(Math.abs(dot(a, n) - u1x)).toBeLessThan(1e-9)
      expect(Math.abs(dot(b, n) - u2x)).toBeLessThan(1e-9)
      expect(Math.abs(dot(a, t) - w)).toBeLessThan(1e-9)
      expect(Math.abs(dot(b, t) - w)).toBeLessThan(1e-9)
    },
  )

  // Issue 11 item 7: the scene steps at the library default (60 Hz, 4 substeps) with the exact
  // impact resolver; an elastic, frictionless box can neither lose nor gain kinetic energy.
  it('the default 40-ball box keeps its kinetic energy within 2% over 60 s at 60 Hz × 4 substeps', () => {
    const { ratio, world } = soakDefault()
    expect(world.settings.dt).toBeCloseTo(1 / 60, 15)
    expect(world.settings.substeps).toBe(4)
    expect(Math.abs(ratio - 1)).toBeLessThan(0.02)
  })

  it('every slider extreme runs 20 s without NaN or escapes, and never gains energy without gravity', () => {
    /** @type {Record<string, unknown>[]} */
    const cases = [
      { count: 400, speed: 20 },
      { count: 400, speed: 20, friction: 1 },
      { count: 400, minRadius: 0.05, maxRadius: 0.05, speed: 20 },
      { count: 1, speed: 20, restitution: 0 },
      { count: 400, speed: 20, restitution: 0.5, gravity: 20 },
      { count: 400, speed: 20, gravity: 20 },
      { width: 4, height: 4, maxRadius: 1.5, count: 10, speed: 20 },
    ]
    for (const params of cases) {
      let ke0 = Number.NaN
      let outside = 0
      const { world } = runScene(circles, {
        seconds: 20,
        params,
        onStep(w, i) {
          if (i === 0) ke0 = kinetic(w)
          const { balls, width, height } = sceneResources(w).circles
          const P = w.components.Position
          for (const e of balls)
            if (!(P.x[e] > 0 && P.x[e] < width && P.y[e] > 0 && P.y[e] < height)) outside++
        },
      })
      const ke = kinetic(world)
      expect(Number.isFinite(ke), JSON.stringify(params)).toBe(true)
      expect(outside, JSON.stringify(params)).toBe(0)
      if (!params.gravity) expect(ke, JSON.stringify(params)).toBeLessThanOrEqual(ke0 * (1 + 1e-9))
    }
  })

  it('no ball ever leaves the screen (default scene, 60 s)', () => {
    const { worst, centreOutside } = soakDefault()
    expect(centreOutside).toBe(0)
    // impacts are exact: a ball's edge never passes a wall by more than round-off
    expect(worst).toBeLessThan(1e-9)
  })
})
