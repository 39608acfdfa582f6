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
 * computes, so the force is evaluated with v½ instead (explicit, no iteration). That keeps the cost
 * at two evaluations but makes the velocity-dependent part only first order: for pure drag
 * v' = −c·v one step multiplies v by (1 − ch/2)² = 1 − ch + c²h²/4 instead of e^(−ch), a local error
 * c²h²/4, so the global error gains a term ∝ c²·h·t. With small damping the O(h²) term still
 * dominates at game step sizes; tests/integrators measure both regimes.
 *
 * The second evaluation a(x1, ·) equals the next step's first one for position-only forces; we do
 * not cache it (that would need state between calls, and the caller may edit x between steps), so
 * this costs two evaluations per step.
 */

/**
 * @param {number} n number of DOFs to advance
 * @param {Float64Array} x positions, advanced in place
 * @param {Float64Array} v velocities, advanced in place
 * @param {number} h step (s)
 * @param {import('./index.js').AccelFn} accel writes a(x, v) into its `out`
 * @param {any} ctx passed to accel unchanged
 * @param {import('./index.js').IntegratorScratch} scratch from createIntegratorScratch(≥ n)
 * @returns {number} accel evaluations made (2)
 */
export function stepVerlet(n, x, v, h, accel, ctx, scratch) {
  const a = scratch.a
  const hh = 0.5 * h
  accel(ctx, x, v, a)
  for (let i = 0; i < n; i++) {
    v[i] += hh * a[i] // kick: v now holds v½
    x[i] += h * v[i] // drift
  }
  accel(ctx, x, v, a) // a(x1, v½): see the note on velocity-dependent forces above
  for (let i = 0; i < n; i++) v[i] += hh * a[i] // kick
  return 2
}
