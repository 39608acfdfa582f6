/**
 * Classic 4th-order Runge–Kutta on the first-order system y = (x, v), y' = (v, a(x, v)).
 *
 *   k1 = (v0,          a(x0, v0))
 *   k2 = (v0 + ½h·k1v, a(x0 + ½h·k1x, v0 + ½h·k1v))
 *   k3 = (v0 + ½h·k2v, a(x0 + ½h·k2x, v0 + ½h·k2v))
 *   k4 = (v0 + h·k3v,  a(x0 + h·k3x,  v0 + h·k3v))
 *   y1 = y0 + h/6·(k1 + 2k2 + 2k3 + k4)
 *
 * Order 4 (also for velocity-dependent forces). Not symplectic: on x'' = −ω²x one step is
 * |R(iωh)| times a rotation in (ωx, v), with |R(iy)|² = 1 − y⁶/72 + y⁸/576, so energy decays by
 * that factor every step (≈ 1 − 1.4e-8 at ωh = 0.1). Linear stability: bounded iff
 * ωh < 2·sqrt(2) ≈ 2.83 (where |R(iy)| = 1 again). Exact for constant acceleration.
 *
 * The x-slopes are stage velocities: k1x ≡ v0 and k4x ≡ the stage-4 velocity, so only k2x, k3x
 * are copied into scratch.
 */
import { checkStep } from './check.js'

/**
 * @param {number} n number of DOFs to advance
 * @param {Float64Array} x positions, advanced in place
 * @param {Float64Array} v velocities, advanced in place
 * @param {number} h step (s)
 * @template C
 * @param {import('./index.js').AccelFn<C>} accel writes a(x, v) into its `out`
 * @param {C} ctx passed to accel unchanged
 * @param {import('./index.js').IntegratorScratch} scratch from createIntegratorScratch(≥ n)
 * @returns {number} accel evaluations made (4)
 */
export function stepRK4(n, x, v, h, accel, ctx, scratch) {
  checkStep('stepRK4', n, x, v, h, accel, scratch)
  const { xt, vt, k1v, k2x, k2v, k3x, k3v, k4v } = scratch
  const hh = 0.5 * h

  accel(ctx, x, v, k1v)

  for (let i = 0; i < n; i++) {
    xt[i] = x[i] + hh * v[i]
    vt[i] = k2x[i] = v[i] + hh * k1v[i]
  }
  accel(ctx, xt, vt, k2v)

  for (let i = 0; i < n; i++) {
    xt[i] = x[i] + hh * k2x[i]
    vt[i] = k3x[i] = v[i] + hh * k2v[i]
  }
  accel(ctx, xt, vt, k3v)

  for (let i = 0; i < n; i++) {
    xt[i] = x[i] + h * k3x[i]
    vt[i] = v[i] + h * k3v[i] // = k4x
  }
  accel(ctx, xt, vt, k4v)

  const h6 = h / 6
  for (let i = 0; i < n; i++) {
    x[i] += h6 * (v[i] + 2 * (k2x[i] + k3x[i]) + vt[i])
    v[i] += h6 * (k1v[i] + 2 * (k2v[i] + k3v[i]) + k4v[i])
  }
  return 4
}
