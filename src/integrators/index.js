/**
 * Pure time steppers for n degrees of freedom, x'' = a(x, x').
 *
 * Every stepper has the signature `step(n, x, v, h, accel, ctx, scratch)`: it advances the
 * Float64Arrays `x` and `v` (length ≥ n) in place by one step h and returns how many times it
 * called `accel`, so benchmarks can compare work per unit of accuracy.
 *
 * | name            | order | stable on x'' = −ω²x | symplectic | accel calls |
 * |-----------------|-------|-----------------------|------------|-------------|
 * | `euler`         | 1     | never (|λ| = sqrt(1 + ω²h²)) | no  | 1 |
 * | `semi-implicit` | 1     | ωh < 2                | yes        | 1 |
 * | `verlet`        | 2     | ωh < 2                | yes        | 2 |
 * | `rk4`           | 4     | ωh < 2·sqrt(2) ≈ 2.83 | no (slightly dissipative) | 4 |
 *
 * (Stability bounds: docs/physics.md, "Harmonic oscillator, springs and ropes".)
 *
 * Nothing here allocates: all temporaries live in the scratch object from
 * `createIntegratorScratch(n)`, which one caller creates once and reuses for every stepper.
 */

import { stepEuler } from './euler.js'
import { stepRK4 } from './rk4.js'
import { stepSemiImplicitEuler } from './semi-implicit-euler.js'
import { stepVerlet } from './verlet.js'
import { show } from '../validate.js'

/**
 * Writes the accelerations of all n DOFs into `out`, given positions `x` and velocities `v`.
 * Must not modify `x` or `v` (the steppers pass their own temporaries), must not depend on time,
 * and should be defined once at module level (not a closure created per tick). `ctx` is passed
 * through unchanged: put the force parameters (ω², damping, masses, ...) there.
 * @template [C=unknown] the type of ctx
 * @typedef {(ctx: C, x: Float64Array, v: Float64Array, out: Float64Array) => void} AccelFn
 */

/**
 * Preallocated temporaries shared by all four steppers (each array has length n).
 * RK4 keeps its stage slopes: k1x ≡ v and k4x ≡ vt, so only k2x and k3x are stored.
 * @typedef {object} IntegratorScratch
 * @property {number} n       number of DOFs the arrays were sized for
 * @property {Float64Array} a    accelerations (Euler, semi-implicit Euler, Verlet)
 * @property {Float64Array} xt   stage positions (RK4)
 * @property {Float64Array} vt   stage velocities (RK4)
 * @property {Float64Array} k1v  RK4 stage 1 acceleration
 * @property {Float64Array} k2x  RK4 stage 2 velocity
 * @property {Float64Array} k2v  RK4 stage 2 acceleration
 * @property {Float64Array} k3x  RK4 stage 3 velocity
 * @property {Float64Array} k3v  RK4 stage 3 acceleration
 * @property {Float64Array} k4v  RK4 stage 4 acceleration
 */

/**
 * A stepper: ctx is whatever its accel takes.
 * @typedef {<C>(n: number, x: Float64Array, v: Float64Array, h: number, accel: AccelFn<C>, ctx: C,
 *   scratch: IntegratorScratch) => number} Stepper
 */

/** Integrator names accepted by `getIntegrator`, cheapest first. */
export const INTEGRATORS = Object.freeze(['euler', 'semi-implicit', 'verlet', 'rk4'])

/** @type {Readonly<Record<string, Stepper>>} */
const STEPPERS = Object.freeze({
  euler: stepEuler,
  'semi-implicit': stepSemiImplicitEuler,
  verlet: stepVerlet,
  rk4: stepRK4,
})

/**
 * Looks up a stepper by name (validated here, at the boundary, never inside a step).
 * @param {string} name one of INTEGRATORS
 * @returns {Stepper}
 */
export function getIntegrator(name) {
  if (typeof name !== 'string' || !Object.hasOwn(STEPPERS, name)) {
    const shown = typeof name === 'string' ? `'${name}'` : show(name)
    throw new Error(`getIntegrator: integrator: unknown ${shown}; expected one of ${INTEGRATORS.join(', ')}`)
  }
  return STEPPERS[name]
}

/**
 * Allocates every temporary any stepper needs for up to n DOFs. Create once, reuse every step.
 * @param {number} n number of degrees of freedom (integer ≥ 1)
 * @returns {IntegratorScratch}
 */
export function createIntegratorScratch(n) {
  if (typeof n !== 'number' || !Number.isInteger(n) || n < 1) {
    throw new Error(`createIntegratorScratch: n must be an integer >= 1, got ${show(n)}`)
  }
  if (n > 1 << 24) {
    throw new Error(`createIntegratorScratch: n must be at most ${1 << 24}, got ${n}`)
  }
  return {
    n,
    a: new Float64Array(n),
    xt: new Float64Array(n),
    vt: new Float64Array(n),
    k1v: new Float64Array(n),
    k2x: new Float64Array(n),
    k2v: new Float64Array(n),
    k3x: new Float64Array(n),
    k3v: new Float64Array(n),
    k4v: new Float64Array(n),
  }
}

export { stepEuler, stepRK4, stepSemiImplicitEuler, stepVerlet }
