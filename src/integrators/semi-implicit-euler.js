/**
 * Semi-implicit (symplectic) Euler, velocity first.
 *
 *   v1 = v0 + h·a(x0, v0);  x1 = x0 + h·v1
 *
 * Order 1, but symplectic for position-dependent forces: on x'' = −ω²x it exactly conserves the
 * modified energy v² + ω²x² − hω²·x·v, so the true energy oscillates with relative amplitude
 * ≈ ωh/2 and never drifts. Linear stability on x'' = −ω²x: bounded iff ωh < 2 (the x sequence obeys
 * x(n+1) − 2x(n) + x(n−1) = −ω²h²·x(n), whose roots leave the unit circle at ωh = 2).
 * For free fall (constant a) it gives x_n = ½·a·h²·n(n+1), v_n = a·h·n: the position leads ½at² by
 * ½·a·h·t.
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
 * @returns {number} accel evaluations made (1)
 */
export function stepSemiImplicitEuler(n, x, v, h, accel, ctx, scratch) {
  checkStep('stepSemiImplicitEuler', n, x, v, h, accel, scratch)
  const a = scratch.a
  accel(ctx, x, v, a)
  for (let i = 0; i < n; i++) {
    v[i] += h * a[i]
    x[i] += h * v[i] // the new velocity: this is what makes the map symplectic
  }
  return 1
}
