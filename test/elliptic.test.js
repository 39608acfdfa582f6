// Exact pendulum and its special functions, checked against docs/physics.md's table and against
// computations that share no code with src/math/elliptic.js (quadrature, an inline RK4 run).
import { describe, expect, it } from 'vitest'
import { agm, ellipticK, jacobiSn, pendulumPeriod, pendulumTheta } from '../src/math/elliptic.js'

const DEG = Math.PI / 180
const L = 2
const g = 9.81

/** @param {number} a @param {number} b */
const rel = (a, b) => Math.abs(a - b) / Math.abs(b)

/**
 * Incomplete elliptic integral F(φ | m) = ∫0^φ dθ / sqrt(1 − m·sin²θ) by composite Simpson.
 * The integrand is smooth and periodic-ish; 20,000 panels put the error far below 1e-13 for m ≤ 0.99.
 * @param {number} phi
 * @param {number} m
 */
function incompleteF(phi, m) {
  const N = 20000
  const h = phi / N
  const f = (/** @type {number} */ t) => 1 / Math.sqrt(1 - m * Math.sin(t) ** 2)
  let sum = f(0) + f(phi)
  for (let i = 1; i < N; i++) sum += (i % 2 ? 4 : 2) * f(i * h)
  return (sum * h) / 3
}

/**
 * θ(t) by integrating θ″ = −(g/L)·sin θ from rest with classic RK4 at a small step (written out here,
 * independent of src/integrators). Global error ~ h⁴: ~1e-13 at h = 1e-4.
 * @param {number} theta0
 * @param {number} t
 */
function pendulumOde(theta0, t) {
  const w2 = g / L
  const n = Math.ceil(t / 1e-4)
  const h = t / n
  let th = theta0
  let om = 0
  for (let i = 0; i < n; i++) {
    const a1 = -w2 * Math.sin(th)
    const a2 = -w2 * Math.sin(th + 0.5 * h * om)
    const a3 = -w2 * Math.sin(th + 0.5 * h * (om + 0.5 * h * a1))
    const a4 = -w2 * Math.sin(th + h * (om + 0.5 * h * a2))
    th += h * (om + (h / 6) * (a1 + a2 + a3))
    om += (h / 6) * (a1 + 2 * a2 + 2 * a3 + a4)
  }
  return th
}

describe('agm and K', () => {
  it('agm matches known values', () => {
    expect(agm(1, 1)).toBe(1)
    expect(rel(agm(24, 6), 13.45817148172561)).toBeLessThan(1e-15) // Gauss: 13.4581714817256154...
    expect(agm(3, 0)).toBe(0)
    expect(() => agm(-1, 1)).toThrow('agm: a and b must be >= 0, got a = -1, b = 1')
  })

  it('K(0) = π/2, K(±1) = ∞, K is even', () => {
    expect(ellipticK(0)).toBe(Math.PI / 2)
    expect(ellipticK(1)).toBe(Infinity)
    expect(ellipticK(-0.7)).toBe(ellipticK(0.7))
    expect(() => ellipticK(1.5)).toThrow('ellipticK: modulus k must satisfy |k| <= 1, got 1.5')
    expect(() => ellipticK(Number.NaN)).toThrow('got NaN')
  })

  it('K agrees with the quadrature F(π/2 | k²)', () => {
    for (const k of [0.1, 0.5, 0.9])
      expect(rel(ellipticK(k), incompleteF(Math.PI / 2, k * k))).toBeLessThan(1e-13)
  })

  // docs/physics.md check values, L = 2 m, g = 9.81
  it.each([
    [10, 1.573792130924768, 2.842417412439],
    [60, 1.685750354812596, 3.044624551992],
    [120, 2.156515647499643, 3.894871188007],
    [170, 3.831741999784148, 6.920488396242],
  ])('θ0 = %i°: K = %f, T = %f s', (deg, K, T) => {
    expect(rel(ellipticK(Math.sin((deg * DEG) / 2)), K)).toBeLessThan(1e-12)
    expect(rel(pendulumPeriod(L, g, deg * DEG), T)).toBeLessThan(1e-12)
  })

  it('small-amplitude period tends to 2π·sqrt(L/g)·(1 + θ0²/16)', () => {
    const theta0 = 0.01
    const T0 = 2 * Math.PI * Math.sqrt(L / g)
    // next term of the series is (11/3072)·θ0⁴ ≈ 3.6e-11
    expect(rel(pendulumPeriod(L, g, theta0), T0 * (1 + theta0 ** 2 / 16))).toBeLessThan(1e-10)
  })
})

describe('jacobiSn', () => {
  it('m = 0 is sin u, m = 1 is tanh u', () => {
    for (const u of [-2, 0.3, 1, 7]) {
      expect(jacobiSn(u, 0)).toBe(Math.sin(u))
      expect(jacobiSn(u, 1)).toBe(Math.tanh(u))
    }
  })

  it('inverts F(φ | m) computed by quadrature: sn(F(φ | m) | m) = sin φ', () => {
    for (const m of [0.1, 0.5, 0.9, 0.99]) {
      for (const phi of [0.3, 1.0, 1.5]) {
        expect(Math.abs(jacobiSn(incompleteF(phi, m), m) - Math.sin(phi))).toBeLessThan(1e-12)
      }
    }
  })

  it('has quarter period K: sn(K) = 1, sn(u + 2K) = −sn(u), odd', () => {
    for (const m of [0.3, 0.75, 0.999]) {
      const K = ellipticK(Math.sqrt(m))
      expect(Math.abs(jacobiSn(K, m) - 1)).toBeLessThan(1e-14)
      for (const u of [0.2, 1.3, 25]) {
        expect(Math.abs(jacobiSn(u + 2 * K, m) + jacobiSn(u, m))).toBeLessThan(1e-12)
        expect(jacobiSn(-u, m)).toBe(-jacobiSn(u, m))
      }
    }
  })

  it('near m = 1 follows tanh u + (1 − m)/4·(sinh u cosh u − u)·sech² u (A&S 16.15)', () => {
    // the neglected term is O((1 − m)²) ≈ 1e-12 for 1 − m = 1e-6
    for (const m1 of [1e-6, 1e-9, 1e-14]) {
      for (const u of [0.5, 1.5, 3]) {
        const approx = Math.tanh(u) + ((m1 / 4) * (Math.sinh(u) * Math.cosh(u) - u)) / Math.cosh(u) ** 2
        expect(Math.abs(jacobiSn(u, 1 - m1) - approx)).toBeLessThan(1e-11)
      }
    }
  })

  it('rejects m outside [0, 1]', () => {
    expect(() => jacobiSn(1, 1.2)).toThrow('jacobiSn: parameter m must be in [0, 1], got 1.2')
    expect(() => jacobiSn(1, -0.1)).toThrow('got -0.1')
  })
})

describe('pendulumTheta', () => {
  it.each([
    [0.5, 0.547166239076],
    [1.0, -0.504965965726],
    [2.5, 0.461584749378],
  ])('θ0 = 60°: θ(%f) = %f (docs/physics.md)', (t, expected) => {
    expect(Math.abs(pendulumTheta(L, g, 60 * DEG, t) - expected)).toBeLessThan(1e-10)
  })

  it('starts at θ0 (both signs)', () => {
    for (const deg of [-170, -60, 10, 60, 120, 170]) {
      expect(Math.abs(pendulumTheta(L, g, deg * DEG, 0) - deg * DEG)).toBeLessThan(1e-12)
    }
    expect(pendulumTheta(L, g, 0, 3)).toBe(0)
  })

  it('agrees with a fine RK4 integration of θ″ = −(g/L)·sin θ', () => {
    for (const deg of [60, 120, 170]) {
      for (const t of [0.37, 1.1, 2.9]) {
        expect(Math.abs(pendulumTheta(L, g, deg * DEG, t) - pendulumOde(deg * DEG, t))).toBeLessThan(1e-9)
      }
    }
  })

  it('is periodic with pendulumPeriod: θ(t + T) = θ(t), and θ(T/2) = −θ0', () => {
    for (const deg of [10, 60, 170]) {
      const T = pendulumPeriod(L, g, deg * DEG)
      for (const t of [0.1, 0.9, 2.2]) {
        expect(
          Math.abs(pendulumTheta(L, g, deg * DEG, t + T) - pendulumTheta(L, g, deg * DEG, t)),
        ).toBeLessThan(1e-10)
      }
      expect(Math.abs(pendulumTheta(L, g, deg * DEG, T / 2) + deg * DEG)).toBeLessThan(1e-10)
    }
  })

  it('small amplitude: θ0·cos(ω0 t), then θ0·cos(ω0(1 − θ0²/16)·t)', () => {
    const theta0 = 1e-3
    const w0 = Math.sqrt(g / L)
    const wCorrected = w0 * (1 - theta0 ** 2 / 16) // Lindstedt–Poincaré frequency shift
    for (let t = 0; t <= 10; t += 0.25) {
      const th = pendulumTheta(L, g, theta0, t)
      // linear limit: phase error w0·t·θ0²/16 ≤ 1.4e-6 (relative) at t = 10 s
      expect(Math.abs(th - theta0 * Math.cos(w0 * t)) / theta0).toBeLessThan(1.5e-6)
      // with the frequency shift only the O(θ0²/192) shape term remains (≈ 5e-9)
      expect(Math.abs(th - theta0 * Math.cos(wCorrected * t)) / theta0).toBeLessThan(2e-8)
    }
  })

  it('validates its inputs, naming the field and value', () => {
    expect(() => pendulumTheta(0, g, 1, 0)).toThrow('pendulumTheta: L must be a finite length > 0 (m), got 0')
    expect(() => pendulumTheta(L, -9.81, 1, 0)).toThrow('pendulumTheta: g must be')
    expect(() => pendulumTheta(L, g, Math.PI, 0)).toThrow('theta0 must satisfy |theta0| < π (rad), got 3.14')
    expect(() => pendulumTheta(L, g, 1, Number.NaN)).toThrow(
      'pendulumTheta: t must be a finite time (s), got NaN',
    )
    expect(() => pendulumPeriod(L, g, -4)).toThrow('pendulumPeriod: theta0 must satisfy')
  })
})
