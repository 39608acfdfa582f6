import { describe, expect, it } from 'vitest'
import { runScene } from '../src/headless.js'
import pendulum from '../scenes/pendulum.js'
import pendulumRigid from '../scenes/pendulum-rigid/index.js'
import { sceneResources } from '../scenes/resources.js'

const L = 2,
  g = 9.81,
  DEG = Math.PI / 180

// Independent references (docs/physics.md "Simple pendulum"), written here from the formulas.
/**
 * @param {number} a
 * @param {number} b
 */
function agm(a, b) {
  while (Math.abs(a - b) > 1e-15 * a) [a, b] = [(a + b) / 2, Math.sqrt(a * b)]
  return a
}
/** @param {number} k */
const K = (k) => Math.PI / (2 * agm(1, Math.sqrt(1 - k * k)))
/** @param {number} theta0 */
const period = (theta0) => 4 * Math.sqrt(L / g) * K(Math.sin(theta0 / 2))
/**
 * Jacobi sn(u | m) by the AGM / descending Landen scheme.
 * @param {number} u
 * @param {number} m
 */
function sn(u, m) {
  const a = [1],
    c = [Math.sqrt(m)]
  let b = Math.sqrt(1 - m)
  while (Math.abs(c[c.length - 1]) > 1e-16) {
    const an = a[a.length - 1]
    a.push((an + b) / 2)
    c.push((an - b) / 2)
    b = Math.sqrt(an * b)
  }
  const N = a.length - 1
  let phi = 2 ** N * a[N] * u
  for (let n = N; n >= 1; n--) phi = (phi + Math.asin((c[n] / a[n]) * Math.sin(phi))) / 2
  return Math.sin(phi)
}
/**
 * θ(t) = 2·asin(k·sn(K − t·sqrt(g/L) | k²)), release from rest at θ0.
 * @param {number} theta0
 * @param {number} t
 */
function exactTheta(theta0, t) {
  const k = Math.sin(theta0 / 2)
  return 2 * Math.asin(k * sn(K(k) - t * Math.sqrt(g / L), k * k))
}

describe('pendulum references', () => {
  it('reproduce the docs/physics.md check values', () => {
    expect(period(60 * DEG)).toBeCloseTo(3.044624551992, 11)
    expect(period(120 * DEG)).toBeCloseTo(3.894871188007, 11)
    expect(exactTheta(60 * DEG, 0.5)).toBeCloseTo(0.547166239076, 11)
    expect(exactTheta(60 * DEG, 1.0)).toBeCloseTo(-0.504965965726, 11)
    expect(exactTheta(60 * DEG, 2.5)).toBeCloseTo(0.461584749378, 11)
    expect(exactTheta(60 * DEG, 0)).toBeCloseTo(60 * DEG, 12)
  })
})

describe('pendulum scene (angle space, dt = 1/60)', () => {
  for (const [integrator, tol] of /** @type {[string, number][]} */ ([
    ['verlet', 1e-4],
    ['rk4', 1e-5],
  ])) {
    for (const deg of [30, 90, 150, 170]) {
      it(`${integrator}: measured period at θ0 = ${deg}° within ${tol} of 4·sqrt(L/g)·K(k)`, () => {
        const { metrics } = runScene(pendulum, {
          seconds: 120,
          params: { length: L, theta0: deg },
          settings: { integrator },
        })
        const exact = period(deg * DEG)
        expect(Math.abs(/** @type {number} */ (metrics.period) - exact) / exact).toBeLessThan(tol)
      })
    }
  }

  for (const deg of [10, 60, 120, 170]) {
    it(`rk4: trajectory within 1e-3 rad of the exact Jacobi solution over 10 periods (θ0 = ${deg}°)`, () => {
      let worst = 0
      runScene(pendulum, {
        seconds: 10 * period(deg * DEG),
        params: { length: L, theta0: deg },
        settings: { integrator: 'rk4' },
        onStep(world) {
          const th = world.components.Pendulum.theta[sceneResources(world).pendulum.bob]
          worst = Math.max(worst, Math.abs(th - exactTheta(deg * DEG, world.time)))
        },
      })
      expect(worst).toBeLessThan(1e-3)
    })
  }

  it('explicit Euler leaves the exact trajectory (the trajectory check can fail)', () => {
    let worst = 0
    runScene(pendulum, {
      seconds: 10 * period(60 * DEG),
      params: { theta0: 60 },
      settings: { integrator: 'euler' },
      onStep(world) {
        const th = world.components.Pendulum.theta[sceneResources(world).pendulum.bob]
        worst = Math.max(worst, Math.abs(th - exactTheta(60 * DEG, world.time)))
      },
    })
    expect(worst).toBeGreaterThan(1e-2)
  })

  it('the ghost is drawn at the exact solution and the HUD splits the energy', () => {
    const { world, metrics } = runScene(pendulum, { seconds: 1.3, params: { theta0: 60 } })
    /** @type {number[][]} */
    const rings = []
    pendulum.draw?.(world, {
      line() {},
      circle() {},
      polygon() {},
      text() {},
      ring(x, y) {
        rings.push([x, y])
      },
    })
    const th = exactTheta(60 * DEG, world.time)
    expect(rings.length).toBe(1)
    expect(rings[0][0]).toBeCloseTo(L * Math.sin(th), 9)
    expect(rings[0][1]).toBeCloseTo(L * Math.cos(th), 9)
    expect(/** @type {number} */ (metrics.exactTheta)).toBeCloseTo(th, 9)
    const P = world.components.Pendulum
    const bob = sceneResources(world).pendulum.bob
    expect(metrics.kinetic).toBeCloseTo(0.5 * L * L * P.omega[bob] ** 2, 12)
    expect(metrics.potential).toBeCloseTo(g * L * (1 - Math.cos(P.theta[bob])), 12)
  })
})

describe('rigid-body pendulum on a distance joint (θ0 = 60°, L = 2 m, dt = 1/60, 4 substeps)', () => {
  const run = () =>
    runScene(pendulumRigid, { seconds: 60, dt: 1 / 60, substeps: 4, params: { length: L, theta0: 60 } })

  it('keeps its rod length to 1e-3·L and its period within 0.05% of exact', () => {
    const { world, metrics } = run()
    const R = sceneResources(world).rigidPendulum
    expect(Math.abs(R.maxRodError)).toBeLessThan(1e-3 * L)
    const T = (R.last - R.first) / (R.crossings - 1)
    expect(R.crossings).toBeGreaterThan(15)
    expect(Math.abs(T - period(60 * DEG)) / period(60 * DEG)).toBeLessThan(5e-4)
    expect(metrics.rigidPeriod).toBe(T)
  })

  // Measured with the engine's joint softness (jointHertz 60, jointDampingRatio 1): worst 0.492%
  // (Box2D v3: 0.29%), an O(h) wobble within each swing rather than a drift; with ζ = 2 it was
  // 0.553% and failed, so this check is tight and can fail.
  it('keeps its energy within 0.5% over 60 s', () => {
    let worst = 0
    runScene(pendulumRigid, {
      seconds: 60,
      dt: 1 / 60,
      substeps: 4,
      params: { length: L, theta0: 60 },
      onStep(world) {
        const e = sceneResources(world).rigidPendulum.bob
        const P = world.components.Position,
          V = world.components.Velocity
        const E = 0.5 * (V.x[e] ** 2 + V.y[e] ** 2) + g * (L - P.y[e])
        const e0 = g * L * (1 - Math.cos(60 * DEG))
        worst = Math.max(worst, Math.abs(E - e0) / e0)
      },
    })
    expect(worst).toBeLessThan(0.005)
  })

  it('the same energy check passes with 8 substeps (so the measurement itself is sound)', () => {
    let worst = 0
    runScene(pendulumRigid, {
      seconds: 60,
      dt: 1 / 60,
      substeps: 8,
      params: { length: L, theta0: 60 },
      onStep(world) {
        const e = sceneResources(world).rigidPendulum.bob
        const P = world.components.Position,
          V = world.components.Velocity
        const E = 0.5 * (V.x[e] ** 2 + V.y[e] ** 2) + g * (L - P.y[e])
        worst = Math.max(worst, Math.abs(E - g * L * 0.5) / (g * L * 0.5))
      },
    })
    expect(worst).toBeLessThan(0.005)
  })
})
