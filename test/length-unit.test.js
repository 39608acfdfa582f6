// Issue 11 item 9: a length-unit setting that scales every length tolerance, so stacks of
// centimetre and millimetre boxes stand. The physics of the scaling is in docs/physics.md
// ("Length unit"): a resting contact of stiffness ω sinks g/ω², so ω must grow as 1/√L for the
// sink to stay the same fraction of the body size L.
import { describe, expect, it } from 'vitest'
import { attachPipeline, createPhysicsWorld, DEFAULT_SETTINGS, spawnBox, step } from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'

/**
 * Five boxes of side s stacked on a static ground (alternate boxes offset by 2% of s, well
 * inside the toppling limit of half a box); returns the largest error, as a fraction of s, of any
 * box from its ideal place over the whole run.
 * @param {number} s box side, m
 * @param {Record<string, any>} settings
 * @param {number} seconds
 */
function stackError(s, settings, seconds) {
  const w = createPhysicsWorld(settings)
  attachPipeline(w, rigidBodySystems)
  spawnBox(w, { x: 0, y: s, width: 20 * s, height: 2 * s, type: 'static' })
  /** @type {number[]} */
  const ids = []
  for (let i = 0; i < 5; i++) {
    ids.push(spawnBox(w, { x: 0.02 * s * (i % 2), y: -s * (i + 0.5), width: s, height: s, friction: 0.6 }))
  }
  const P = w.components.Position
  let worst = 0
  const steps = Math.round(seconds / w.settings.dt)
  for (let n = 0; n < steps; n++) {
    step(w)
    for (let i = 0; i < 5; i++) {
      const e = ids[i]
      const err = Math.max(Math.abs(P.y[e] / s + i + 0.5), Math.abs(P.x[e] / s - 0.02 * (i % 2)))
      if (err > worst) worst = err
    }
  }
  return worst
}

describe('settings.lengthUnit', () => {
  it('scales the length tolerances by L, the stiffness by 1/√L and raises substeps to 4·hz·dt', () => {
    const w = createPhysicsWorld({ lengthUnit: 0.01 })
    const s = w.settings
    expect(s.linearSlop).toBeCloseTo(DEFAULT_SETTINGS.linearSlop * 0.01, 15)
    expect(s.speculativeDistance).toBeCloseTo(DEFAULT_SETTINGS.speculativeDistance * 0.01, 15)
    expect(s.maxPushout).toBeCloseTo(DEFAULT_SETTINGS.maxPushout * 0.01, 15)
    expect(s.restitutionThreshold).toBeCloseTo(DEFAULT_SETTINGS.restitutionThreshold * 0.01, 15)
    expect(s.sleepLinearSpeed).toBeCloseTo(DEFAULT_SETTINGS.sleepLinearSpeed * 0.01, 15)
    expect(s.contactHertz).toBeCloseTo(DEFAULT_SETTINGS.contactHertz * 10, 9)
    expect(s.jointHertz).toBeCloseTo(DEFAULT_SETTINGS.jointHertz * 10, 9)
    // 300 Hz needs a substep rate of 1200 Hz: 20 substeps of a 1/60 s step
    expect(s.substeps).toBe(20)
    // scale-free settings are untouched
    expect(s.sleepAngularSpeed).toBe(DEFAULT_SETTINGS.sleepAngularSpeed)
    expect(s.gravity).toEqual(DEFAULT_SETTINGS.gravity)
  })

  it('lets explicit settings win over the scaled defaults', () => {
    const s = createPhysicsWorld({
      lengthUnit: 0.01,
      linearSlop: 0.001,
      substeps: 8,
      contactHertz: 50,
    }).settings
    expect(s.linearSlop).toBe(0.001)
    expect(s.substeps).toBe(8)
    expect(s.contactHertz).toBe(50)
    expect(s.speculativeDistance).toBeCloseTo(2e-4, 15)
  })

  it('leaves the defaults alone at L = 1 and for large units keeps at least the default substeps', () => {
    expect(createPhysicsWorld({ lengthUnit: 1 }).settings).toEqual(createPhysicsWorld().settings)
    const big = createPhysicsWorld({ lengthUnit: 100 }).settings
    expect(big.substeps).toBe(DEFAULT_SETTINGS.substeps)
    expect(big.linearSlop).toBeCloseTo(0.5, 12)
  })

  it('rejects bad values naming the setting and the value', () => {
    expect(() => createPhysicsWorld({ lengthUnit: 0 })).toThrow(
      /createPhysicsWorld: lengthUnit must be > 0, got 0/,
    )
    expect(() => createPhysicsWorld({ lengthUnit: NaN })).toThrow(
      /lengthUnit must be a finite number, got NaN/,
    )
    expect(() => createPhysicsWorld({ lengthUnit: 1e-5 })).toThrow(
      /lengthUnit must be in 1e-4\.\.1e4 m, got 0\.00001|lengthUnit must be in 1e-4\.\.1e4 m, got 1e-5/,
    )
    // 0.1 mm at 60 Hz would need 200 substeps: an error that says what to do instead
    expect(() => createPhysicsWorld({ lengthUnit: 1e-4 })).toThrow(
      /lengthUnit 0\.0001 m needs 200 substeps at dt .* use dt <= 0\.00533 s/,
    )
  })

  it('without it, a stack of 1 cm boxes falls over (the defaults are for bodies from ~5 cm up)', () => {
    // sleeping off: it falls (measured 4 box sizes). With sleeping on, the unscaled sleep speed
    // (5 cm/s: five box sizes a second) puts the leaning stack to sleep half fallen (0.47 box)
    expect(stackError(0.01, { enableSleep: false }, 10)).toBeGreaterThan(0.5)
    expect(stackError(0.01, {}, 10)).toBeGreaterThan(0.2)
  })

  it('with it, stacks of 1 cm and 1 mm boxes stand for 10 s within 2% of a box', () => {
    expect(stackError(0.01, { lengthUnit: 0.01 }, 10)).toBeLessThan(0.02)
    expect(stackError(0.001, { lengthUnit: 0.001 }, 10)).toBeLessThan(0.02)
  })

  it('0.1 mm boxes stand at a smaller step (the error above names it), 100 m boxes at L = 100', () => {
    expect(stackError(1e-4, { lengthUnit: 1e-4, dt: 1 / 240 }, 5)).toBeLessThan(0.02)
    expect(stackError(100, { lengthUnit: 100 }, 10)).toBeLessThan(0.02)
  })
})
