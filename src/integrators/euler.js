/**
 * Explicit (forward) Euler.
 *
 *   a0 = a(x0, v0);  x1 = x0 + h·v0;  v1 = v0 + h·a0      (both updates from the start state)
 *
 * Order 1 (local error O(h²), global O(h)). Not symplectic.
 * Linear stability on x'' = −ω²x: unstable for every h > 0. In the scaled coordinates (ωx, v) one
 * step is sqrt(1 + ω²h²) times a rotation, so the energy grows by exactly (1 + ω²h²) per step:
 * E_n = E_0·(1 + ω²h²)^n. Kept as the textbook baseline, not for production scenes.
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
export function stepEuler(n, x, v, h, accel, ctx, scratch) {
  checkStep('stepEuler', n, x, v, h, accel, scratch)
  const a = scratch.a
  accel(ctx, x, v, a)
  for (let i = 0; i < n; i++) {
    // x first: it must see v0, not v1
    x[i] += h * v[i]
    v[i] += h * a[i]
  }
  return 1
}
