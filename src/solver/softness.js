/**
 * Soft constraints, shared by the contact and joint solvers (Catto's mass-independent form, as
 * in Box2D v3 and Solver2D; see docs/physics.md "Soft constraints").
 *
 * A constraint with error C is solved as a damped spring of natural frequency f (Hz) and damping
 * ratio ζ over a substep h: ω = 2πf, a1 = 2ζ + hω, a2 = hω·a1, a3 = 1/(1 + a2), and then
 *   bias rate = ω/a1 (the velocity bias is biasRate·C), mass scale = a2·a3, impulse scale = a3,
 *   λ = −m_eff·massScale·(Jv + biasRate·C) − impulseScale·λ_accumulated.
 * The result is independent of the bodies' masses, so one stiffness fits every pair. Keep
 * f ≤ ¼ of the substep rate (the soft step's stability rule, which both solvers clamp to).
 * f = 0 means rigid: no bias, full mass, no impulse feedback.
 */

import { warnOnce } from '../world.js'

/**
 * Soft-constraint coefficients as a tuple, for setup-time use (per-constraint code calls
 * writeSoftness, which allocates nothing).
 * @param {number} hertz @param {number} zeta @param {number} h substep, s
 * @returns {[number, number, number]} biasRate (1/s), massScale, impulseScale
 */
export function softness(hertz, zeta, h) {
  const out = new Float64Array(3)
  writeSoftness(out, 0, hertz, zeta, h)
  return [out[0], out[1], out[2]]
}

/**
 * Soft-constraint coefficients written into out[o..o+2]: biasRate, massScale, impulseScale.
 * @param {Float64Array} out @param {number} o @param {number} hertz @param {number} zeta @param {number} h
 */
export function writeSoftness(out, o, hertz, zeta, h) {
  if (hertz === 0) {
    out[o] = 0
    out[o + 1] = 1
    out[o + 2] = 0
    return
  }
  const omega = 2 * Math.PI * hertz
  const a1 = 2 * zeta + h * omega
  const a2 = h * omega * a1
  const a3 = 1 / (1 + a2)
  out[o] = omega / a1
  out[o + 1] = a2 * a3
  out[o + 2] = a3
}

/** The longest substep the soft step is meant for, s (a substep rate of 60 Hz). */
export const MAX_SUBSTEP = 1 / 60

/**
 * One-time warning when the substep is longer than MAX_SUBSTEP: contacts and rigid joints are
 * clamped to ¼ of the substep rate, so at dt 1/15 s with one substep they are 3.75 Hz springs
 * (a chain's 0.5 m links stretched by 2.6 m; at dt 1/5 s boxes sank below the ground).
 * Called by the contact and joint solvers' setup.
 * @param {import('../world.js').PhysicsWorld} world
 */
export function warnLongSubstep(world) {
  const { dt, substeps } = world.settings
  const h = dt / substeps
  if (h <= MAX_SUBSTEP * (1 + 1e-9)) return
  const need = Math.ceil(dt / MAX_SUBSTEP - 1e-9)
  warnOnce(
    world,
    'long-substep',
    `settings.substeps: dt / substeps = ${h.toPrecision(3)} s is longer than the soft step's range ` +
      `(substeps of at most 1/60 s); contacts and joints soften to ${(0.25 / h).toPrecision(3)} Hz ` +
      `(¼ of the substep rate) and bodies sink or stretch. Use substeps >= ${need} for dt = ${dt.toPrecision(3)} s`,
  )
}
