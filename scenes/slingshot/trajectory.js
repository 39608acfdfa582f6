/**
 * The aim preview: where the ball will fly if released now. Closed-form ballistics from the
 * sling: the release puts the ball at SLING with velocity launchGain × pull (aim-sling.js), and
 * nothing but gravity acts on it until its first contact (no damping), so
 *
 *   x(t) = x0 + vx·t + ½·gx·t²,   y(t) = y0 + vy·t + ½·gy·t²
 *
 * The solver's semi-implicit Euler substeps (h = dt / substeps) fall ½·g·h·t behind this
 * (2 cm after 1 s at 240 substeps per second): the dots are the arc the ball follows to within
 * that (test/scene-slingshot-games.test.js flies it).
 */
import { SLING } from './level.js'

/**
 * The launch velocity the current pull would give, m/s (0, 0 when not aiming).
 * @param {import('./level.js').GameState} G
 * @param {{ x: number, y: number }} out
 * @returns {{ x: number, y: number }} out
 */
export function launchVelocity(G, out) {
  out.x = G.rules.launchGain * G.pullX
  out.y = G.rules.launchGain * G.pullY
  return out
}

/**
 * The ball's position t s after a launch from the sling at (vx, vy) under gravity (gx, gy).
 * @param {number} vx @param {number} vy m/s
 * @param {number} gx @param {number} gy m/s²
 * @param {number} t s
 * @param {{ x: number, y: number }} out
 * @returns {{ x: number, y: number }} out
 */
export function flightPoint(vx, vy, gx, gy, t, out) {
  out.x = SLING.x + vx * t + 0.5 * gx * t * t
  out.y = SLING.y + vy * t + 0.5 * gy * t * t
  return out
}
