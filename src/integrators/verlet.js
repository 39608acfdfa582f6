/**
 * Velocity Verlet (kick–drift–kick).
 *
 *   v½ = v0 + ½h·a(x0, v0);  x1 = x0 + h·v½;  v1 = v½ + ½h·a(x1, v½)
 *
 * Order 2 and symplectic (time-reversible) for position-dependent forces. On x'' = −ω²x it
 * conserves v² + ω²(1 − ω²h²/4)·x² exactly, so the energy oscillates with relative amplitude
 * ≈ (ωh)²/4 and never drifts. Linear stability: bounded iff ωh < 2 (same position recurrence as
 * symplectic Euler, x(n+1) − 2x(n) + x(n−1) = −ω²h²·x(n)). Exact for constant acceleration.
 *
 * Velocity-dependent forces (damping, air drag): the second kick needs a(x1, v1), but v1 is what it
 * computes. Evaluating it with v½ (the textbook shortcut) makes the velocity-dependent part only
 * first order (for pure drag a local error c²h²/4). Instead the force is evaluated with the
 * predicted velocity v0 + h·a0 (a Heun-style predictor): the same two evaluations, identical
 * results for position-only forces, and second order with damping too (measured in
 * test/integrators: slope 2.0 on the damped oscillator, 32× less error at h = 0.01).
 *
 * The second evaluation a(x1, ·) equals the next step's first one for position-only forces; we do
 * not cache it (that would need state between calls, and the caller may edit x between steps), so
 * this costs two evaluations per step.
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
 * @returns {number} accel evaluations made (2)
 */
export function stepVerlet(n, x, v, h, accel, ctx, scratch) {
  checkStep('stepVerlet', n, x, v, h, accel, scratch)
  const a = scratch.a
  const hh = 0.5 * h
  accel(ctx, x, v, a)
  for (let i = 0; i < n; i++) {
    v[i] += hh * a[i] // kick: v now holds v½
    x[i] += h * v[i] // drift
  }
  const vp = scratch.vt
  for (let i = 0; i < n; i++) vp[i] = v[i] + hh * a[i] // predicted v1 = v0 + h·a0
  accel(ctx, x, vp, a) // a(x1, v0 + h·a0): see the note on velocity-dependent forces above
  for (let i = 0; i < n; i++) v[i] += hh * a[i] // kick
  return 2
}
