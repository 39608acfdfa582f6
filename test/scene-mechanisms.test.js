// The mechanisms board (scenes/mechanisms): a slider-crank on revolute and prismatic joints held
// to its closed form, a conveyor belt (a surface tangent speed) feeding crates through a one-way
// flap (a limited hinge) onto a bridge of breakable joints, which a dropped weight breaks; the
// scene names the joint. Crates are made and removed for as long as it runs (churn).
import { describe, expect, it } from 'vitest'
import { loadScene, restore, snapshot, step } from '../src/index.js'
import mechanisms from '../scenes/mechanisms/index.js'
import { sceneResources } from '../scenes/resources.js'

/** @param {any} w */
const metrics = (w) => /** @type {Record<string, any>} */ (mechanisms.metrics?.(w))

describe('mechanisms board', () => {
  // The joints are rigid constraints solved soft at the world's jointHertz, so they give a little
  // under the load they carry, the piston's acceleration r·ω²·(1 + r/L): the error grows as ω²
  // (0.03 mm at 0.5 rad/s, 0.23 mm at 2, 0.81 mm at 4, 3.0 mm at 8 when this was written), a
  // millimetre up to 4 rad/s and 4 mm at the slider's ends (8 rad/s: 59 m/s² at the piston).
  for (const [crankSpeed, bound] of [
    [2, 1e-3],
    [4, 1e-3],
    [0.5, 1e-3],
    [8, 4e-3],
    [-8, 4e-3],
  ]) {
    it(`the piston follows the slider-crank's closed form within ${bound * 1000} mm for 30 s (crank at ${crankSpeed} rad/s)`, () => {
      const w = loadScene(mechanisms, { params: { crankSpeed } })
      const M = sceneResources(w).mechanisms
      const omega = w.components.AngularVelocity.value
      let worst = 0
      let turned = 0
      for (let i = 0; i < 30 * 60; i++) {
        step(w)
        worst = Math.max(worst, metrics(w).pistonError)
        if (i > 60) turned = Math.max(turned, Math.abs(omega[M.crank.wheel] - crankSpeed))
      }
      expect(worst).toBeLessThan(bound)
      // the motor holds its speed against the piston's load (300 N·m is plenty)
      expect(turned).toBeLessThan(0.02 * Math.abs(crankSpeed) + 1e-6)
      // it turned: 30 s at ω is 30·ω rad
      expect(Math.abs(w.components.Angle.value[M.crank.wheel])).toBeGreaterThan(29 * Math.abs(crankSpeed))
    })
  }

  it('the belt carries a crate at its speed; the flap opens for it and never passes its limits', () => {
    const w = loadScene(mechanisms, { params: { beltSpeed: 3, interval: 5 } })
    const M = sceneResources(w).mechanisms
    const V = w.components.Velocity
    const P = w.components.Position
    let maxOpen = 0,
      past = 0,
      onBelt = 0,
      worstBelt = 0
    for (let i = 0; i < 12 * 60; i++) {
      step(w)
      const open = metrics(w).flapAngle
      maxOpen = Math.max(maxOpen, open)
      past = Math.max(past, open - 100, -open)
      const c = M.crates[0]
      // the first crate, riding the belt away from the flap (x from −9 to −5 and from −3 to 2)
      if (
        c !== undefined &&
        P.y[c] < -2.2 &&
        ((P.x[c] > -8 && P.x[c] < -5) || (P.x[c] > -2.5 && P.x[c] < 2))
      ) {
        onBelt++
        worstBelt = Math.max(worstBelt, Math.abs(V.x[c] - 3))
      }
    }
    expect(onBelt).toBeGreaterThan(60)
    expect(worstBelt).toBeLessThan(0.01) // static friction holds it at the belt's speed
    expect(maxOpen).toBeGreaterThan(25) // the crate (0.5 m) pushed the flap (1.5 m) open
    expect(past).toBeLessThan(2) // the hinge's limits: 0° (hanging) to 100° open
  })

  it('a dropped weight breaks the bridge at a joint past its break force, and the scene names it', () => {
    const w = loadScene(mechanisms)
    const M = sceneResources(w).mechanisms
    for (let i = 0; i < 120; i++) step(w)
    expect(metrics(w).broken).toBe('none')
    w.input.keys.add('KeyB')
    step(w)
    w.input.keys.clear()
    let broke = -1
    for (let i = 0; i < 240 && broke < 0; i++) {
      step(w)
      if (w.events.jointBreak.count > 0) broke = i
    }
    expect(broke).toBeGreaterThanOrEqual(0)
    const m = metrics(w)
    expect(m.broken).toMatch(/^joint \d+ of 11$/)
    expect(m.brokenForce).toBeGreaterThan(m.breakForce)
    expect(M.bridge.joints.filter((j) => j < 0).length).toBe(M.breaks)
  })

  it('crates alone do not break it at the default break force in 60 s, and the board never holds more than 40', () => {
    const w = loadScene(mechanisms)
    const M = sceneResources(w).mechanisms
    let most = 0
    for (let i = 0; i < 60 * 60; i++) {
      step(w)
      most = Math.max(most, M.crates.length)
    }
    expect(metrics(w).broken).toBe('none')
    expect(most).toBeLessThanOrEqual(40)
    expect(M.made).toBeGreaterThan(35)
  })

  it('churn: with the bridge broken, crates fall to the pit and are removed, 120 s, every body finite', () => {
    const w = loadScene(mechanisms, { params: { breakForce: 500, interval: 0.3 } })
    const M = sceneResources(w).mechanisms
    for (let i = 0; i < 120 * 60; i++) step(w)
    expect(M.broken).toBeGreaterThanOrEqual(0)
    expect(M.made).toBeGreaterThan(300)
    expect(M.removed).toBeGreaterThan(250)
    const P = w.components.Position
    for (const e of w.q.dynamic.dense) expect(Number.isFinite(P.x[e]) && Number.isFinite(P.y[e])).toBe(true)
  })

  it('a snapshot taken after the break replays bit for bit', () => {
    const w = loadScene(mechanisms, { params: { breakForce: 500 } })
    w.input.keys.add('KeyB')
    step(w)
    w.input.keys.clear()
    for (let i = 0; i < 300; i++) step(w)
    const snap = JSON.parse(JSON.stringify(snapshot(w)))
    for (let i = 0; i < 200; i++) step(w)
    const after = metrics(w)
    const x = [...w.components.Position.x.slice(0, 200)]
    const r = restore(snap, { scene: mechanisms })
    for (let i = 0; i < 200; i++) step(r)
    expect(metrics(r)).toEqual(after)
    expect([...r.components.Position.x.slice(0, 200)]).toEqual(x)
  })
})
