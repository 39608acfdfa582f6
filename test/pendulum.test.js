import { describe, expect, it } from 'vitest'
import { runScene } from '../src/headless.js'
import pendulum from '../scenes/pendulum.js'
import { sceneResources } from '../scenes/resources.js'

// Independent reference: T = 4·sqrt(L/g)·K(k), K by the arithmetic–geometric mean (docs/physics.md).
/**
 * @param {number} L
 * @param {number} g
 * @param {number} theta0
 */
function exactPeriod(L, g, theta0) {
  let a = 1
  let b = Math.sqrt(1 - Math.sin(theta0 / 2) ** 2)
  while (Math.abs(a - b) > 1e-16 * a) [a, b] = [(a + b) / 2, Math.sqrt(a * b)]
  return 4 * Math.sqrt(L / g) * (Math.PI / (2 * a))
}

describe('pendulum scene (angle space, dt = 1/60)', () => {
  it('the reference itself reproduces docs/physics.md check values', () => {
    expect(exactPeriod(2, 9.81, (60 * Math.PI) / 180)).toBeCloseTo(3.044624551992, 11)
    expect(exactPeriod(2, 9.81, (170 * Math.PI) / 180)).toBeCloseTo(6.920488396242, 11)
  })

  for (const [integrator, tol] of /** @type {[string, number][]} */ ([
    ['verlet', 1e-4],
    ['rk4', 1e-5],
  ])) {
    for (const deg of [10, 60, 120, 170]) {
      it(`${integrator}: period at θ0 = ${deg}° within ${tol} of exact`, () => {
        const { metrics } = runScene(pendulum, {
          seconds: 120,
          params: { length: 2, theta0: deg },
          settings: { integrator },
        })
        const T = /** @type {number} */ (metrics.period)
        const exact = exactPeriod(2, 9.81, (deg * Math.PI) / 180)
        expect(Number.isFinite(T)).toBe(true)
        expect(Math.abs(T - exact) / exact).toBeLessThan(tol)
      })
    }
  }

  it('verlet: energy stays within 1e-3 of its start over 600 s at every amplitude', () => {
    for (const deg of [10, 60, 120, 170]) {
      const L = 2,
        g = 9.81,
        th0 = (deg * Math.PI) / 180
      const e0 = g * L * (1 - Math.cos(th0))
      let worst = 0
      runScene(pendulum, {
        seconds: 600,
        params: { length: L, theta0: deg },
        settings: { integrator: 'verlet' },
        onStep(world) {
          const P = world.components.Pendulum
          const e = sceneResources(world).pendulum.bob
          const E = 0.5 * L * L * P.omega[e] ** 2 + g * L * (1 - Math.cos(P.theta[e]))
          worst = Math.max(worst, Math.abs(E - e0) / e0)
        },
      })
      expect(worst).toBeLessThan(1e-3)
    }
  })

  it('explicit Euler visibly gains energy (the error metric can fail)', () => {
    const { metrics } = runScene(pendulum, {
      seconds: 60,
      params: { theta0: 60 },
      settings: { integrator: 'euler' },
    })
    expect(/** @type {number} */ (metrics.energyError)).toBeGreaterThan(0.05)
  })

  it('places the bob at pivot + L·(sin θ, cos θ) with +y down', () => {
    const { world } = runScene(pendulum, { steps: 37, params: { length: 1.5, theta0: 45 } })
    const e = sceneResources(world).pendulum.bob
    const th = world.components.Pendulum.theta[e]
    expect(world.components.Position.x[e]).toBeCloseTo(1.5 * Math.sin(th), 12)
    expect(world.components.Position.y[e]).toBeCloseTo(1.5 * Math.cos(th), 12)
  })
})
