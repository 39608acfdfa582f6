import { describe, expect, it } from 'vitest'
import { attachPipeline, createPhysicsWorld, runScene, spawnCircle, step } from '../src/index.js'
import circles from '../scenes/circles.js'
import { rigidBodySystems } from '../systems/index.js'

/**
 * Total kinetic energy of the scene's balls, computed here from the state.
 * @param {import('../src/world.js').PhysicsWorld} world
 */
function kinetic(world) {
  const V = world.components.Velocity,
    M = world.components.Mass
  let ke = 0
  for (const e of world.resources.circles.balls) ke += 0.5 * M.mass[e] * (V.x[e] ** 2 + V.y[e] ** 2)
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
      const { balls, width, height } = w.resources.circles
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
    for (const e of world.resources.circles.balls) {
      expect(world.components.Material.restitution[e]).toBe(1)
      expect(world.components.Material.friction[e]).toBe(0)
      expect(M[e] / (Math.PI * R[e] * R[e])).toBeCloseTo(1, 12)
    }
  })

  it('an isolated pair collision is exact to 1e-9 (normal part by the 1D formula, tangential kept)', () => {
    const world = createPhysicsWorld({ ...circles.settings, capacity: 64 })
    attachPipeline(world, rigidBodySystems)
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
  })

  // ENGINE (physics lead): fails today. The default 40-ball box (now stepped at 240 Hz) keeps
  // 70% of its kinetic energy after 60 s (at 60 Hz: 37%; dt 1/960: 0.97 after 20 s; more substeps
  // do not help; even 10 balls lose 8% in 60 s at 60 Hz, all of it in two steps where three
  // bodies met). The
  // restitution pass rebounds each point with −e × its approach speed at the START of the step,
  // so a ball squeezed between a wall and another ball within one step (the wall contact reverses
  // it, then the ball–ball contact closes during the same step) rebounds with the stale, much
  // smaller approach speed. Remove `.fails` when the engine is fixed.
  it.fails('the default 40-ball box keeps its kinetic energy within 2% over 60 s', () => {
    const { ratio } = soakDefault()
    expect(Math.abs(ratio - 1)).toBeLessThan(0.02)
  })

  // The it.fails above passes on any failure, a crash or a NaN included. This one passes today
  // and pins the figure the engine reaches now (about 70% kept after 60 s, see above), so it
  // can only get better: a regression below 65%, a NaN (every comparison false) or a gain of
  // energy (an elastic, frictionless box cannot gain any) fails it. Raise the bound as the
  // restitution fix lands; delete it with the `.fails` above.
  it('regression bound: the default 40-ball box keeps at least 65% of its kinetic energy over 60 s, and gains none', () => {
    const { ratio } = soakDefault()
    expect(ratio).toBeGreaterThan(0.65)
    expect(ratio).toBeLessThan(1 + 1e-6)
  })

  it('no ball ever leaves the screen (default scene, 60 s)', () => {
    const { worst, centreOutside } = soakDefault()
    expect(centreOutside).toBe(0)
    // a ball's edge may sink into a wall by the soft contact's slop, never further than 1 cm
    expect(worst).toBeLessThan(0.01)
  })
})
