/**
 * Complete elliptic integral K, Jacobi sn, and the exact simple pendulum built on them.
 * Formulas: docs/physics.md ("Simple pendulum"); Abramowitz & Stegun 17.6 (AGM for K)
 * and 16.4 (descending Landen / AGM scheme for sn). Nothing here allocates, so the pendulum
 * "ghost" can call pendulumTheta every frame.
 */
import { num } from '../validate.js'

// Stop the AGM when |a − b| ≤ AGM_TOL·a. Convergence is quadratic (c(n+1) = c(n)²/(4a(n+1))), so
// once the gap is 1e-8 the next step takes it to ~1e-17; the tolerance just has to sit a few ulps
// above rounding so the loop can always meet it. MAX_AGM_STEPS is a safety cap: even m = 1 − 1e-16
// converges in about 10 steps.
const AGM_TOL = 4e-16
const MAX_AGM_STEPS = 40

/**
 * Arithmetic–geometric mean: a, b → (a + b)/2, sqrt(a·b) until they agree.
 * @param {number} a ≥ 0
 * @param {number} b ≥ 0
 * @returns {number} agm(a, b); 0 if either argument is 0
 */
export function agm(a, b) {
  num('agm', 'a', a)
  num('agm', 'b', b)
  if (!(a >= 0) || !(b >= 0)) throw new Error(`agm: a and b must be >= 0, got a = ${a}, b = ${b}`)
  if (a === 0 || b === 0) return 0 // the limit; the iteration would only halve a forever
  for (let i = 0; i < MAX_AGM_STEPS && Math.abs(a - b) > AGM_TOL * a; i++) {
    const an = 0.5 * (a + b)
    b = Math.sqrt(a * b)
    a = an
  }
  return a
}

/**
 * Complete elliptic integral of the first kind, K(k) = ∫0^{π/2} dφ / sqrt(1 − k²sin²φ),
 * by the AGM: K = π / (2·agm(1, sqrt(1 − k²))).
 * @param {number} k modulus, |k| ≤ 1 (K(±1) = Infinity)
 * @returns {number}
 */
export function ellipticK(k) {
  num('ellipticK', 'k', k)
  if (!(Math.abs(k) <= 1)) throw new Error(`ellipticK: modulus k must satisfy |k| <= 1, got ${k}`)
  // 1 − k² as (1 − k)(1 + k): no cancellation when k is close to 1
  return Math.PI / (2 * agm(1, Math.sqrt((1 - k) * (1 + k))))
}

/**
 * One level of the descending Landen scheme (A&S 16.4.3), written as recursion so the c(n)/a(n)
 * ratios live on the call stack instead of in an array: no allocation and no module state.
 * Given level n − 1 (a, b), forms level n, recurses until c(N) ≈ 0 where φ(N) = 2^N·a(N)·u, and on
 * the way back returns φ(n − 1) = (φ(n) + asin(c(n)/a(n)·sin φ(n)))/2.
 * The principal asin is right for any size of φ: 2φ(n − 1) − φ(n) stays in (−π/2, π/2) because
 * c(n)/a(n) < 1, so large u needs no range reduction.
 * @param {number} a a(n − 1)
 * @param {number} b b(n − 1)
 * @param {number} u argument
 * @param {number} pow2 2^n
 * @returns {number} φ(n − 1)
 */
function landenPhi(a, b, u, pow2) {
  const an = 0.5 * (a + b)
  const bn = Math.sqrt(a * b)
  const cn = 0.5 * (a - b)
  const phi =
    Math.abs(cn) <= AGM_TOL * an || pow2 >= 2 ** MAX_AGM_STEPS
      ? pow2 * an * u
      : landenPhi(an, bn, u, 2 * pow2)
  return 0.5 * (phi + Math.asin((cn / an) * Math.sin(phi)))
}

/**
 * Jacobi elliptic sine sn(u | m), parameter m = k², by the AGM / descending Landen scheme:
 * a0 = 1, b0 = sqrt(1 − m), c0 = sqrt(m); iterate the AGM to c(N) ≈ 0; φ(N) = 2^N·a(N)·u;
 * φ(n − 1) = (φ(n) + asin(c(n)/a(n)·sin φ(n)))/2; sn = sin φ(0).
 * Limits: m = 0 gives sin u exactly; m = 1 gives tanh u (the AGM of (1, 0) never converges, so it is
 * special-cased). Close to 1 the scheme stays accurate: b0 = sqrt(1 − m) is formed from the exact
 * input and the AGM still converges quadratically after a few halvings (≈ 10 levels at 1 − 1e-15).
 * @param {number} u argument
 * @param {number} m parameter, 0 ≤ m ≤ 1
 * @returns {number}
 */
export function jacobiSn(u, m) {
  num('jacobiSn', 'u', u)
  num('jacobiSn', 'm', m)
  if (!(m >= 0 && m <= 1)) throw new Error(`jacobiSn: parameter m must be in [0, 1], got ${m}`)
  if (m === 0) return Math.sin(u)
  if (m === 1) return Math.tanh(u)
  return Math.sin(landenPhi(1, Math.sqrt(1 - m), u, 2))
}

/**
 * @param {string} fn
 * @param {number} L
 * @param {number} g
 * @param {number} theta0
 */
function validatePendulum(fn, L, g, theta0) {
  num(fn, 'L', L)
  num(fn, 'g', g)
  num(fn, 'theta0', theta0)
  if (!(L > 0 && L < Infinity)) throw new Error(`${fn}: L must be a finite length > 0 (m), got ${L}`)
  if (!(g > 0 && g < Infinity)) throw new Error(`${fn}: g must be a finite acceleration > 0 (m/s²), got ${g}`)
  if (!(Math.abs(theta0) < Math.PI)) {
    throw new Error(`${fn}: theta0 must satisfy |theta0| < π (rad), got ${theta0}`)
  }
}

/**
 * Exact period of a simple pendulum released from rest at θ0: T = 4·sqrt(L/g)·K(sin(θ0/2)).
 * @param {number} L rod length (m), > 0
 * @param {number} g gravitational acceleration (m/s²), > 0
 * @param {number} theta0 release angle from the downward vertical (rad), |θ0| < π
 * @returns {number} period (s)
 */
export function pendulumPeriod(L, g, theta0) {
  validatePendulum('pendulumPeriod', L, g, theta0)
  return 4 * Math.sqrt(L / g) * ellipticK(Math.sin(0.5 * theta0))
}

/**
 * Exact angle of a simple pendulum released from rest at θ0 (θ'' = −(g/L)·sin θ):
 * θ(t) = 2·asin(k·sn(K − t·sqrt(g/L) | k²)), k = sin(θ0/2). Since sn(K − u) = cd(u), θ(0) = θ0 and the
 * signed k also covers θ0 < 0.
 * @param {number} L rod length (m), > 0
 * @param {number} g gravitational acceleration (m/s²), > 0
 * @param {number} theta0 release angle from the downward vertical (rad), |θ0| < π
 * @param {number} t time since release (s), finite
 * @returns {number} θ(t) (rad)
 */
export function pendulumTheta(L, g, theta0, t) {
  validatePendulum('pendulumTheta', L, g, theta0)
  if (typeof t !== 'number' || !Number.isFinite(t))
    throw new Error(`pendulumTheta: t must be a finite time (s), got ${t}`)
  const k = Math.sin(0.5 * theta0)
  const K = ellipticK(k)
  return 2 * Math.asin(k * jacobiSn(K - t * Math.sqrt(g / L), k * k))
}
