// Supported mass (src/solver/support.js), computed alone on hand-made contact stores: the load a
// body passes down follows its support links' weights, 1 within 45° of gravity and 0 from 60°,
// and never jumps as a contact's normal turns through those angles.
import { describe, expect, it } from 'vitest'
import { createContactStore } from '../src/collision/contact-store.js'
import { computeSupport, createSupport, supportWeight } from '../src/solver/support.js'

const g = { x: 0, y: 9.81 } // +y down

/**
 * Body 1 (2 kg) rests on body 2 (1 kg) through one contact whose normal (from 1 to 2) is θ from
 * gravity; body 0 is static ground under body 2. Returns what rests on body 2, kg.
 * @param {number} theta rad
 */
function loadOnLower(theta) {
  const C = createContactStore(8)
  // 0: upper (1) on lower (2), normal from A = 1 to B = 2, turned θ from +y
  C.bodyA[0] = 1
  C.bodyB[0] = 2
  C.normalX[0] = Math.sin(theta)
  C.normalY[0] = Math.cos(theta)
  // 1: lower (2) on the ground (0), straight down
  C.bodyA[1] = 2
  C.bodyB[1] = 0
  C.normalX[1] = 0
  C.normalY[1] = 1
  C.pointCount[0] = C.pointCount[1] = 1
  C.count = C.awakeCount = 2
  const S = createSupport(8)
  // heights along gravity: the upper body above (smaller y)
  const px = new Float64Array([0, Math.sin(theta), 0])
  const py = new Float64Array([1, -Math.cos(theta), 0])
  const mass = new Float64Array([0, 2, 1])
  const invMass = new Float64Array([0, 0.5, 1])
  const sup = computeSupport(S, C, 2, px, py, mass, invMass, g)
  if (sup === null) throw new Error('no gravity direction')
  return sup[2]
}

describe('supported mass', () => {
  it('supportWeight: 1 within 45° of gravity (either way along it), 0 from 60°, linear in cos between', () => {
    const deg = Math.PI / 180
    for (const t of [0, 20, 44.9]) {
      expect(supportWeight(Math.cos(t * deg))).toBe(1)
      expect(supportWeight(-Math.cos(t * deg))).toBe(1)
    }
    // cos 60° rounds to just above ½: its weight is a rounding error
    expect(supportWeight(Math.cos(60 * deg))).toBeLessThan(1e-12)
    for (const t of [61, 75, 90]) expect(supportWeight(Math.cos(t * deg))).toBe(0)
    // halfway in cos between cos 60° = 0.5 and cos 45° = 0.7071
    expect(supportWeight((0.5 + Math.SQRT1_2) / 2)).toBeCloseTo(0.5, 12)
  })

  it('a 2 kg body on a 1 kg one passes its whole mass within 45°, none beyond 60°', () => {
    expect(loadOnLower(0)).toBe(2)
    expect(loadOnLower((40 * Math.PI) / 180)).toBe(2)
    expect(loadOnLower((60 * Math.PI) / 180)).toBeLessThan(1e-12)
    expect(loadOnLower((61 * Math.PI) / 180)).toBe(0)
  })

  it('the load never jumps as the normal turns from 40° to 65° (0.01° steps: < 0.01 kg a step)', () => {
    let prev = loadOnLower((40 * Math.PI) / 180)
    let worst = 0
    for (let t = 40.01; t <= 65; t += 0.01) {
      const l = loadOnLower((t * Math.PI) / 180)
      worst = Math.max(worst, Math.abs(l - prev))
      prev = l
    }
    // the ramp falls 2 kg over cos 45° − cos 60° ≈ 0.207: about 0.0025 kg per 0.01° near 60°
    expect(worst).toBeLessThan(0.01)
  })
})
