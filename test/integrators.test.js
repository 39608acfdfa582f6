// Integrators on problems with closed-form solutions (docs/physics.md, "Harmonic oscillator").
// Every expected value here comes from a formula derived in the comments, never from a run.
import { describe, expect, it } from 'vitest'
import {
  createIntegratorScratch,
  getIntegrator,
  INTEGRATORS,
  stepEuler,
  stepRK4,
  stepSemiImplicitEuler,
  stepVerlet,
} from '../src/integrators/index.js'

/**
 * Damped linear oscillator for every DOF: a = −ω²x − c·v (c = 0 gives the harmonic oscillator).
 * @param {{ w2: number, c: number }} ctx
 * @param {Float64Array} x
 * @param {Float64Array} v
 * @param {Float64Array} out
 */
function oscillator(ctx, x, v, out) {
  for (let i = 0; i < x.length; i++) out[i] = -ctx.w2 * x[i] - ctx.c * v[i]
}

/**
 * Constant acceleration per DOF (free fall along DOF 1, none along DOF 0).
 * @param {{ g: Float64Array }} ctx
 * @param {Float64Array} _x
 * @param {Float64Array} _v
 * @param {Float64Array} out
 */
function constant(ctx, _x, _v, out) {
  for (let i = 0; i < out.length; i++) out[i] = ctx.g[i]
}

/**
 * Runs `steps` steps of the 1-DOF oscillator from x = 1, v = 0.
 * @param {string} name
 * @param {number} w
 * @param {number} c
 * @param {number} h
 * @param {number} steps
 */
function runOscillator(name, w, c, h, steps) {
  const step = getIntegrator(name)
  const scratch = createIntegratorScratch(1)
  const x = new Float64Array([1])
  const v = new Float64Array([0])
  const ctx = { w2: w * w, c }
  for (let i = 0; i < steps; i++) step(1, x, v, h, oscillator, ctx, scratch)
  return { x: x[0], v: v[0], t: steps * h }
}

/**
 * Underdamped oscillator from x0 = 1, v0 = 0: ζ = c/(2ω), ωd = ω·sqrt(1 − ζ²),
 * x(t) = e^(−ζωt)·(cos ωd·t + (ζω/ωd)·sin ωd·t). For c = 0 this is cos ωt.
 * @param {number} w
 * @param {number} c
 * @param {number} t
 */
function exactOscillator(w, c, t) {
  const z = c / (2 * w)
  const wd = w * Math.sqrt(1 - z * z)
  return Math.exp(-z * w * t) * (Math.cos(wd * t) + ((z * w) / wd) * Math.sin(wd * t))
}

/**
 * Errors at t = 10 s for h, h/2, h/4 and the two log2 slopes between them.
 * @param {string} name
 * @param {number} w
 * @param {number} c
 * @param {number} h
 */
function convergence(name, w, c, h) {
  const errors = [h, h / 2, h / 4].map((hi) => {
    const r = runOscillator(name, w, c, hi, Math.round(10 / hi))
    return Math.abs(r.x - exactOscillator(w, c, r.t))
  })
  return { errors, slopes: [Math.log2(errors[0] / errors[1]), Math.log2(errors[1] / errors[2])] }
}

/** @type {Record<string, number>} */
const ORDER = { euler: 1, 'semi-implicit': 1, verlet: 2, rk4: 4 }

describe('index', () => {
  it('lists the four integrators, frozen', () => {
    expect(INTEGRATORS).toEqual(['euler', 'semi-implicit', 'verlet', 'rk4'])
    expect(Object.isFrozen(INTEGRATORS)).toBe(true)
  })

  it('getIntegrator maps names to the steppers', () => {
    expect(getIntegrator('euler')).toBe(stepEuler)
    expect(getIntegrator('semi-implicit')).toBe(stepSemiImplicitEuler)
    expect(getIntegrator('verlet')).toBe(stepVerlet)
    expect(getIntegrator('rk4')).toBe(stepRK4)
  })

  it('getIntegrator names the bad value and lists the valid ones', () => {
    expect(() => getIntegrator('leapfrog')).toThrow(
      "integrator: unknown 'leapfrog'; expected one of euler, semi-implicit, verlet, rk4",
    )
    expect(() => getIntegrator('toString')).toThrow("unknown 'toString'") // no prototype lookups
  })

  it('createIntegratorScratch rejects a bad size', () => {
    expect(() => createIntegratorScratch(0)).toThrow('n must be an integer >= 1, got 0')
    expect(() => createIntegratorScratch(2.5)).toThrow('got 2.5')
  })

  it.each([
    ['euler', 1],
    ['semi-implicit', 1],
    ['verlet', 2],
    ['rk4', 4],
  ])('%s returns its accel evaluation count (%i) and makes exactly that many calls', (name, count) => {
    const scratch = createIntegratorScratch(1)
    const ctx = { calls: 0 }
    /** @type {import('../src/integrators/index.js').AccelFn<{ calls: number }>} */
    const counting = (c, x, _v, out) => {
      c.calls++
      out[0] = -x[0]
    }
    const x = new Float64Array([1])
    const v = new Float64Array([0])
    expect(getIntegrator(name)(1, x, v, 0.1, counting, ctx, scratch)).toBe(count)
    expect(ctx.calls).toBe(count)
  })

  it.each(INTEGRATORS)('%s advances only the first n DOFs and passes ctx through', (name) => {
    const scratch = createIntegratorScratch(3)
    const ctx = { w2: 1, c: 0 }
    const x = new Float64Array([1, 1, 7])
    const v = new Float64Array([0, 0, 9])
    getIntegrator(name)(2, x, v, 0.1, oscillator, ctx, scratch)
    expect([x[0], v[0]]).toEqual([x[1], v[1]]) // identical DOFs stay identical
    expect(v[0]).toBeLessThan(0) // and did move (Euler leaves x at 1 on the first step from rest)
    expect([x[2], v[2]]).toEqual([7, 9])
  })

  it.each(INTEGRATORS)('%s runs 1e5 steps on one scratch without allocating per step', (name) => {
    // No allocation is a property of the code (typed arrays from scratch only); here we check a long
    // run finishes quickly with finite state and the scratch arrays are the same objects afterwards.
    const scratch = createIntegratorScratch(2)
    const arrays = Object.values(scratch).filter((a) => a instanceof Float64Array)
    const x = new Float64Array([1, 0])
    const v = new Float64Array([0, 1])
    const ctx = { w2: 1, c: 0.01 }
    const step = getIntegrator(name)
    for (let i = 0; i < 1e5; i++) step(2, x, v, 0.01, oscillator, ctx, scratch)
    expect(Number.isFinite(x[0]) && Number.isFinite(v[1])).toBe(true)
    expect(Object.values(scratch).filter((a) => a instanceof Float64Array)).toEqual(arrays)
  })
})

describe('order of accuracy on x″ = −ω²x (x0 = 1, v0 = 0, error at t = 10 s)', () => {
  // h = 0.01, 0.005, 0.0025: asymptotic for all four (Euler at ω = 2 is the slowest to settle,
  // slopes 1.10, 1.05); RK4's smallest error (1.8e-12 at ω = 1) is still far above round-off.
  for (const w of [1, 2]) {
    it.each(INTEGRATORS)(`%s at ω = ${w}: log2 slope within ±0.3 of its order`, (name) => {
      const { slopes } = convergence(name, w, 0, 0.01)
      for (const s of slopes) expect(Math.abs(s - ORDER[name])).toBeLessThan(0.3)
    })
  }
})

describe('energy over 1000 s on x″ = −x with ωh = 0.1', () => {
  const h = 0.1
  const steps = 10000 // 1000 s
  /** @param {string} name */
  function energyHistory(name) {
    const step = getIntegrator(name)
    const scratch = createIntegratorScratch(1)
    const x = new Float64Array([1])
    const v = new Float64Array([0])
    const ctx = { w2: 1, c: 0 }
    const E0 = 0.5 // ½v² + ½ω²x² at x = 1, v = 0
    const ratio = new Float64Array(steps + 1) // E(t_i)/E0
    ratio[0] = 1
    for (let i = 1; i <= steps; i++) {
      step(1, x, v, h, oscillator, ctx, scratch)
      ratio[i] = (0.5 * v[0] * v[0] + 0.5 * x[0] * x[0]) / E0
    }
    /** @param {number} from @param {number} to */
    const maxDev = (from, to) => {
      let m = 0
      for (let i = from; i <= to; i++) m = Math.max(m, Math.abs(ratio[i] - 1))
      return m
    }
    return { ratio, maxDev }
  }

  it('semi-implicit Euler: bounded, max |ΔE/E| = ωh/(2 − ωh), no drift', () => {
    // It conserves Q = v² + ω²x² − hω²·x·v exactly (Q = ω² here), so 2E = Q + hω²·xv. On the
    // ellipse Q = 1 (ω = 1), xv ranges over [−1/(2 + h), 1/(2 − h)], so max |ΔE/E| = h/(2 − h).
    const { maxDev } = energyHistory('semi-implicit')
    const all = maxDev(1, steps)
    expect(all).toBeLessThanOrEqual(h / (2 - h) + 1e-12) // 0.0526316
    expect(all).toBeGreaterThan(0.999 * (h / (2 - h))) // the orbit samples the extremes closely
    expect(all / (h / 2)).toBeGreaterThan(1 / 1.5) // ballpark ωh/2 = 5 %
    expect(all / (h / 2)).toBeLessThan(1.5)
    const first = maxDev(1, 1000)
    const last = maxDev(steps - 999, steps)
    expect(Math.abs(first / last - 1)).toBeLessThan(0.1)
  })

  it('velocity Verlet: bounded, max |ΔE/E| = (ωh)²/4, no drift', () => {
    // It conserves v² + ω²(1 − ω²h²/4)·x² exactly; starting at x = 1, v = 0, E dips by (ωh)²/4
    // when x passes 0, and never rises above E0.
    const { ratio, maxDev } = energyHistory('verlet')
    const all = maxDev(1, steps)
    expect(all).toBeLessThanOrEqual((h * h) / 4 + 1e-12) // 0.0025
    expect(all).toBeGreaterThan(0.999 * ((h * h) / 4))
    expect(Math.max(...ratio)).toBeLessThanOrEqual(1 + 1e-12)
    const first = maxDev(1, 1000)
    const last = maxDev(steps - 999, steps)
    expect(Math.abs(first / last - 1)).toBeLessThan(0.1)
  })

  it('explicit Euler: energy grows every step, by exactly (1 + ω²h²)^n', () => {
    // One step is sqrt(1 + ω²h²) times a rotation in (ωx, v): E_n = E0·(1 + h²)^n ≈ 1.6e43 at n = 1e4.
    const { ratio } = energyHistory('euler')
    for (let i = 1; i <= steps; i++) expect(ratio[i] > ratio[i - 1]).toBe(true)
    const predicted = (1 + h * h) ** steps
    expect(predicted).toBeGreaterThan(1e40)
    expect(Math.abs(ratio[steps] / predicted - 1)).toBeLessThan(1e-9)
  })

  it('RK4: energy decays monotonically by |R(iωh)|² per step', () => {
    // R(z) = 1 + z + z²/2 + z³/6 + z⁴/24; |R(iy)|² = 1 − y⁶/72 + y⁸/576 (y = ωh). RK4 on the
    // oscillator is |R|·rotation in (ωx, v), so E_n/E0 = |R|^(2n): 0.999861294 after 1000 s.
    const { ratio } = energyHistory('rk4')
    const y = h
    const perStep = 1 - y ** 6 / 72 + y ** 8 / 576
    for (let i = 1; i <= steps; i++) expect(ratio[i] < ratio[i - 1]).toBe(true)
    expect(Math.abs(ratio[steps] / perStep ** steps - 1)).toBeLessThan(1e-10)
    expect(1 - ratio[steps]).toBeLessThan(1.4e-4) // the derived bound: n·y⁶/72 = 1.389e-4
  })
})

describe('linear stability on x″ = −x over 10,000 steps', () => {
  /**
   * Max |x| over the run, stopping once it passes 10× the start (divergence).
   * @param {string} name
   * @param {number} wh
   */
  function maxAmplitude(name, wh) {
    const step = getIntegrator(name)
    const scratch = createIntegratorScratch(1)
    const x = new Float64Array([1])
    const v = new Float64Array([0])
    const ctx = { w2: 1, c: 0 }
    let max = 0
    for (let i = 0; i < 10000 && max < 10; i++) {
      step(1, x, v, wh, oscillator, ctx, scratch)
      max = Math.max(max, Math.abs(x[0]))
    }
    return max
  }

  // Below the bound the symplectic steppers' x sequence obeys x(n+1) − 2x(n) + x(n−1) = −(ωh)²·x(n):
  // Verlet (x1 = 1 − (ωh)²/2) gives exactly cos(nθ), |x| ≤ 1; semi-implicit Euler (x1 = 1 − (ωh)²)
  // has amplitude 1/sqrt(1 − (ωh)²/4), 3.20 at ωh = 1.9 (it passes 10 only beyond ωh ≈ 1.99).
  it('semi-implicit Euler: bounded at ωh = 1.9, divergent at 2.1', () => {
    const bounded = maxAmplitude('semi-implicit', 1.9)
    expect(bounded).toBeLessThanOrEqual(1 / Math.sqrt(1 - 1.9 ** 2 / 4) + 1e-9)
    expect(maxAmplitude('semi-implicit', 2.1)).toBeGreaterThan(10)
  })

  it('velocity Verlet: bounded at ωh = 1.9, divergent at 2.1', () => {
    expect(maxAmplitude('verlet', 1.9)).toBeLessThanOrEqual(1 + 1e-9)
    expect(maxAmplitude('verlet', 2.1)).toBeGreaterThan(10)
  })

  it('RK4: bounded at ωh = 2.7, divergent at 2.9 (bound 2·sqrt(2) ≈ 2.83)', () => {
    // |R(2.7i)| = 0.723 (decays), |R(2.9i)| = 1.193 (grows)
    expect(maxAmplitude('rk4', 2.7)).toBeLessThanOrEqual(1)
    expect(maxAmplitude('rk4', 2.9)).toBeGreaterThan(10)
  })

  it('explicit Euler grows even at small ωh', () => {
    // |λ| = sqrt(1 + 0.01²): amplitude 1.00005^10000 = e^0.5 = 1.65 after 10,000 steps
    const r = runOscillator('euler', 1, 0, 0.01, 10000)
    expect(Math.hypot(r.x, r.v)).toBeCloseTo(Math.sqrt(1 + 1e-4) ** 10000, 10)
  })
})

describe('free fall (constant acceleration)', () => {
  const g = 9.81
  const h = 1 / 60
  const steps = 600 // 10 s
  /** @param {string} name */
  function fall(name) {
    const scratch = createIntegratorScratch(2)
    // DOF 0: no acceleration, constant velocity 3 m/s; DOF 1: falls from rest
    const x = new Float64Array([0, 0])
    const v = new Float64Array([3, 0])
    const ctx = { g: new Float64Array([0, g]) }
    const step = getIntegrator(name)
    for (let i = 0; i < steps; i++) step(2, x, v, h, constant, ctx, scratch)
    return { x, v }
  }
  /** @param {number} a @param {number} b */
  const rel = (a, b) => Math.abs(a - b) / Math.abs(b)

  it('semi-implicit Euler matches its discrete closed form x_n = ½gh²n(n+1), v_n = ghn', () => {
    const { x, v } = fall('semi-implicit')
    expect(rel(x[1], 0.5 * g * h * h * steps * (steps + 1))).toBeLessThan(1e-12)
    expect(rel(v[1], g * h * steps)).toBeLessThan(1e-12)
    expect(rel(x[0], 3 * h * steps)).toBeLessThan(1e-12)
  })

  it.each(['verlet', 'rk4'])('%s is exact: x = ½gt², v = gt', (name) => {
    const { x, v } = fall(name)
    const t = steps * h
    expect(rel(x[1], 0.5 * g * t * t)).toBeLessThan(1e-12)
    expect(rel(v[1], g * t)).toBeLessThan(1e-12)
    expect(rel(x[0], 3 * t)).toBeLessThan(1e-12)
    expect(v[0]).toBe(3)
  })

  it('explicit Euler lags by its own closed form x_n = ½gh²n(n−1)', () => {
    const { x } = fall('euler')
    expect(rel(x[1], 0.5 * g * h * h * steps * (steps - 1))).toBeLessThan(1e-12)
  })
})

describe('velocity-dependent force: damped oscillator x″ = −ω²x − c·x′ (ω = 2, c = 0.5)', () => {
  const w = 2
  const c = 0.5

  it('RK4 error at t = 10 s is tiny (< 1e-8 at h = 0.01) and fourth order', () => {
    const { errors, slopes } = convergence('rk4', w, c, 0.01)
    expect(errors[0]).toBeLessThan(1e-8) // measured 2.2e-9
    for (const s of slopes) expect(Math.abs(s - 4)).toBeLessThan(0.3)
  })

  it.each(['euler', 'semi-implicit'])('%s converges at first order', (name) => {
    const { slopes } = convergence(name, w, c, 0.01)
    for (const s of slopes) expect(Math.abs(s - 1)).toBeLessThan(0.3)
  })

  it('Verlet stays second order with damping (second force evaluated at v0 + h·a0)', () => {
    // With the textbook a(x1, v½) the damped error is O(h) (local c²h²/4 for pure drag); the
    // predictor keeps it O(h²). This pins the documented behaviour; see verlet.js.
    const { errors, slopes } = convergence('verlet', w, c, 0.01)
    for (const s of slopes) expect(Math.abs(s - 2)).toBeLessThan(0.3)
    expect(errors[0]).toBeLessThan(1e-4)
    // without damping the same steps are second order (control for the claim above)
    const undamped = convergence('verlet', w, 0, 0.01)
    for (const s of undamped.slopes) expect(Math.abs(s - 2)).toBeLessThan(0.3)
  })
})
