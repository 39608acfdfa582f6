// The character controller (src/character.js, systems/control-characters.js) against the
// numbers a platformer needs: walk speed reached at the set acceleration, jump apex v0²/2g,
// standing still on a walkable slope (docs/physics.md "Inclines": without the controller a
// frictionless box would accelerate at g·sin θ), sliding on a steep one, steps up to maxStep and
// not above, riding a moving platform, landing from a high fall without a bounce, bad input.
import { describe, expect, it } from 'vitest'
import {
  attachPipeline,
  createPhysicsWorld,
  isGrounded,
  moveKinematic,
  setCharacterInput,
  setVelocity,
  spawnBox,
  spawnCharacter,
  step,
} from '../src/index.js'
import { controlCharacters, rigidBodySystems } from '../systems/index.js'

const DEG = Math.PI / 180
const g = 9.81

function flat() {
  const w = createPhysicsWorld()
  attachPipeline(w, [controlCharacters, ...rigidBodySystems])
  spawnBox(w, { x: 0, y: 0.5, width: 400, height: 1, type: 'static' }) // top at y = 0
  return w
}

/** @param {any} w @param {number} e @param {number} n @param {number} [move] */
function walk(w, e, n, move = 0) {
  for (let i = 0; i < n; i++) {
    setCharacterInput(w, e, move)
    step(w)
  }
}

describe('character controller', () => {
  it('reaches the walking speed at the set acceleration, and stops again', () => {
    const w = flat()
    const p = spawnCharacter(w, { x: 0, y: -0.8, maxSpeed: 6, accel: 30 })
    walk(w, p, 30)
    expect(isGrounded(w, p)).toBe(true)
    const V = w.components.Velocity
    // 6 m/s at 30 m/s² takes 0.2 s = 12 steps: after 6 steps half way, after 13 there
    walk(w, p, 6, 1)
    expect(V.x[p]).toBeCloseTo(3, 6)
    walk(w, p, 7, 1)
    expect(V.x[p]).toBeCloseTo(6, 9)
    walk(w, p, 600, 1) // 10 s at full speed on the flat: stays at it
    expect(V.x[p]).toBeCloseTo(6, 9)
    walk(w, p, 25, -1) // 12 m/s of change at 30 m/s²: 0.4 s
    expect(V.x[p]).toBeCloseTo(-6, 9)
    walk(w, p, 13, 0)
    expect(V.x[p]).toBe(0)
  })

  it('jumps to h = v0²/(2g) above the take-off point (semi-implicit Euler: within 1%)', () => {
    for (const h of [1, 2.5, 5]) {
      const w = flat()
      const p = spawnCharacter(w, { x: 0, y: -0.8, jumpHeight: h })
      walk(w, p, 30)
      const P = w.components.Position
      const y0 = P.y[p]
      setCharacterInput(w, p, 0, true)
      let top = y0
      for (let i = 0; i < 240; i++) {
        step(w)
        setCharacterInput(w, p, 0)
        top = Math.min(top, P.y[p])
      }
      // the integrator's own error at substep s = dt/4 is −v0·s/2 (0.6% at 2.5 m): the bound is
      // the closed form ± 1%, not a copy of the engine's number
      expect(Math.abs(y0 - top - h) / h).toBeLessThan(0.01)
      expect(w.components.Character.jumps[p]).toBe(1)
    }
  })

  it('jump buffering and coyote time: a press just before landing jumps; so does one just after walking off a ledge', () => {
    const w = flat()
    const p = spawnCharacter(w, { x: 0, y: -3, jumpBuffer: 0.1, coyoteTime: 0.1 })
    const C = w.components.Character
    // falling: press 3 steps before touching down (it lands at about step 41)
    let landed = -1
    for (let i = 0; i < 80 && landed < 0; i++) {
      step(w)
      if (isGrounded(w, p)) landed = i
    }
    const w2 = flat()
    const q = spawnCharacter(w2, { x: 0, y: -3, jumpBuffer: 0.1 })
    for (let i = 0; i < 80; i++) {
      setCharacterInput(w2, q, 0, i === landed - 3)
      step(w2)
    }
    expect(w2.components.Character.jumps[q]).toBe(1)
    // coyote: walk off a ledge, press 3 steps (0.05 s) after leaving it
    const w3 = createPhysicsWorld()
    attachPipeline(w3, [controlCharacters, ...rigidBodySystems])
    spawnBox(w3, { x: -5, y: 0.5, width: 10, height: 1, type: 'static' }) // ends at x = 0
    const r = spawnCharacter(w3, { x: -1, y: -0.8, coyoteTime: 0.1 })
    walk(w3, r, 30)
    let left = -1
    for (let i = 0; i < 120; i++) {
      setCharacterInput(w3, r, 1, left >= 0 && i === left + 3)
      step(w3)
      if (left < 0 && !isGrounded(w3, r) && w3.components.Character.airTime[r] > 0) left = i
    }
    expect(left).toBeGreaterThan(0)
    expect(w3.components.Character.jumps[r]).toBe(1)
    expect(C.jumps[p]).toBe(0)
  })

  /** @param {number} deg @param {number} [maxSlope] */
  function onSlope(deg, maxSlope) {
    const w = createPhysicsWorld()
    attachPipeline(w, [controlCharacters, ...rigidBodySystems])
    const a = -deg * DEG // rising to the right (+y down: a negative angle turns counter-clockwise)
    spawnBox(w, { x: 0, y: 0, width: 60, height: 1, angle: a, type: 'static' })
    const nx = Math.sin(a),
      ny = -Math.cos(a)
    const p = spawnCharacter(w, { x: 2 * nx, y: 2 * ny, ...(maxSlope ? { maxSlope } : {}) })
    return { w, p }
  }

  it('stands still on a 30° slope for 10 s (drift < 1 cm), and walks up it at the set speed', () => {
    const { w, p } = onSlope(30)
    const P = w.components.Position
    walk(w, p, 60)
    expect(isGrounded(w, p)).toBe(true)
    const x0 = P.x[p],
      y0 = P.y[p]
    walk(w, p, 600)
    expect(Math.hypot(P.x[p] - x0, P.y[p] - y0)).toBeLessThan(0.01)
    walk(w, p, 30, 1)
    const V = w.components.Velocity
    expect(Math.hypot(V.x[p], V.y[p])).toBeCloseTo(6, 6)
    expect(V.y[p]).toBeLessThan(0) // up the slope
  })

  it('slides down a 60° slope (steeper than maxSlope 50°) at about g·sin θ', () => {
    const { w, p } = onSlope(60)
    const P = w.components.Position,
      V = w.components.Velocity
    walk(w, p, 45) // lands on the slope and starts sliding
    const v0 = Math.hypot(V.x[p], V.y[p])
    walk(w, p, 30)
    const v1 = Math.hypot(V.x[p], V.y[p])
    expect(isGrounded(w, p)).toBe(false)
    // frictionless slope: a = g·sin 60° = 8.50 m/s²; over 0.5 s that is 4.25 m/s more
    expect((v1 - v0) / 0.5).toBeGreaterThan(0.9 * g * Math.sin(60 * DEG))
    expect((v1 - v0) / 0.5).toBeLessThan(1.01 * g * Math.sin(60 * DEG))
    expect(P.x[p]).toBeLessThan(0) // down to the left
  })

  it('climbs a step of maxStep and lower, and is stopped by one higher', () => {
    /** @param {number} hs */
    const tryStep = (hs) => {
      const w = flat()
      spawnBox(w, { x: 8, y: -hs / 2, width: 8, height: hs, type: 'static' }) // face at x = 4
      const p = spawnCharacter(w, { x: 0, y: -0.8, maxStep: 0.3 })
      walk(w, p, 30)
      walk(w, p, 120, 1)
      const P = w.components.Position
      return { x: P.x[p], y: P.y[p] }
    }
    for (const hs of [0.1, 0.2, 0.3]) {
      const r = tryStep(hs)
      expect(r.x).toBeGreaterThan(5) // on the step
      expect(r.y).toBeCloseTo(-0.8 - hs, 2)
    }
    for (const hs of [0.31, 0.35, 0.6]) {
      const r = tryStep(hs)
      expect(r.x).toBeLessThan(3.61) // against the face (x = 4 − half width 0.4)
      expect(r.y).toBeCloseTo(-0.8, 2)
    }
  })

  it('rides a platform moving sideways: relative drift < 1 cm over 10 s', () => {
    const w = createPhysicsWorld()
    attachPipeline(w, [controlCharacters, ...rigidBodySystems])
    const plat = spawnBox(w, { x: 0, y: -2, width: 3, height: 0.4, type: 'kinematic' })
    const p = spawnCharacter(w, { x: 0, y: -3 })
    const P = w.components.Position
    walk(w, p, 60)
    const rx = P.x[p] - P.x[plat],
      ry = P.y[p] - P.y[plat]
    let drift = 0
    for (let i = 0; i < 600; i++) {
      const t = (i + 1) / 60
      // there and back, 4 m, peak 2 m/s, moved before the controller reads its velocity
      moveKinematic(w, plat, 2 * (1 - Math.cos(t)), -2)
      setCharacterInput(w, p, 0)
      step(w)
      drift = Math.max(drift, Math.hypot(P.x[p] - P.x[plat] - rx, P.y[p] - P.y[plat] - ry))
    }
    expect(drift).toBeLessThan(0.01)
  })

  // This failed until the step reset kinematic bodies' per-step displacement (src/loop.js): a
  // box on a platform rising at 0.5 m/s was thrown 14 cm above it, on one sinking fell through.
  it('rides a lift moving up and down: relative drift < 1 cm over 10 s (vertical kinematic supports)', () => {
    const w = createPhysicsWorld()
    attachPipeline(w, [controlCharacters, ...rigidBodySystems])
    const plat = spawnBox(w, { x: 0, y: -2, width: 3, height: 0.4, type: 'kinematic' })
    const p = spawnCharacter(w, { x: 0, y: -3 })
    const P = w.components.Position
    walk(w, p, 60)
    const ry = P.y[p] - P.y[plat]
    let drift = 0
    for (let i = 0; i < 600; i++) {
      moveKinematic(w, plat, 0, -2 - (1 - Math.cos((i + 1) / 60)))
      step(w)
      drift = Math.max(drift, Math.abs(P.y[p] - P.y[plat] - ry))
    }
    expect(drift).toBeLessThan(0.01)
  })

  it('lands from a 30 m fall without bouncing and rests on the ground', () => {
    const w = flat()
    const p = spawnCharacter(w, { x: 0, y: -30 })
    const P = w.components.Position,
      V = w.components.Velocity
    let landed = false,
      up = 0
    for (let i = 0; i < 600; i++) {
      step(w)
      if (isGrounded(w, p)) landed = true
      if (landed) up = Math.max(up, -V.y[p])
    }
    expect(landed).toBe(true)
    expect(up).toBeLessThan(0.05) // no bounce (it arrives at 24 m/s)
    expect(Math.abs(P.y[p] + 0.8)).toBeLessThan(0.006) // within the contact slop
  })

  it('30 s of random play on flat ground, a slope, a step and a ledge: never sinks into or leaves the level', async () => {
    const { createRng } = await import('../src/index.js')
    const w = flat()
    spawnBox(w, { x: 10, y: 0, width: 12, height: 1, angle: -25 * DEG, type: 'static' }) // a 25° ramp
    spawnBox(w, { x: -8, y: -0.15, width: 6, height: 0.3, type: 'static' }) // a step
    spawnBox(w, { x: 0, y: -3, width: 4, height: 0.3, type: 'static' }) // a ledge to jump onto
    spawnBox(w, { x: -30, y: -5, width: 1, height: 12, type: 'static' }) // walls
    spawnBox(w, { x: 30, y: -5, width: 1, height: 12, type: 'static' })
    const p = spawnCharacter(w, { x: 0, y: -0.8 })
    const rng = createRng(12)
    const P = w.components.Position
    let move = 0,
      lowest = -Infinity
    for (let i = 0; i < 1800; i++) {
      if (i % 20 === 0) move = rng.int(3) - 1
      setCharacterInput(w, p, move, rng.next() < 0.03)
      step(w)
      lowest = Math.max(lowest, P.y[p])
      expect(Number.isFinite(P.x[p]) && Number.isFinite(P.y[p])).toBe(true)
    }
    // the ground's top is y = 0 and the box half height 0.8: never deeper than the contact slop
    expect(lowest).toBeLessThan(-0.8 + 0.006)
    expect(Math.abs(P.x[p])).toBeLessThan(29.5)
    expect(w.components.Character.jumps[p]).toBeGreaterThan(10)
  })

  it('survives churn: 2000 characters spawned, walked and removed in turn', async () => {
    const { removeBody } = await import('../src/index.js')
    const w = flat()
    for (let k = 0; k < 2000; k++) {
      const p = spawnCharacter(w, { x: (k % 50) - 25, y: -0.8 })
      setCharacterInput(w, p, k % 2 ? 1 : -1, k % 3 === 0)
      step(w)
      removeBody(w, p)
    }
    const p = spawnCharacter(w, { x: 0, y: -0.8 })
    walk(w, p, 30)
    expect(w.components.Character.jumps[p]).toBe(0)
    expect(isGrounded(w, p)).toBe(true)
  })

  it('bad input is an error naming the function, the field and the value', () => {
    const w = flat()
    expect(() => spawnCharacter(w, /** @type {any} */ ({ x: 0 }))).toThrow(
      /spawnCharacter: x and y are required/,
    )
    expect(() => spawnCharacter(w, /** @type {any} */ ({ x: 0, y: 0, speed: 3 }))).toThrow(
      /spawnCharacter: unknown option 'speed'/,
    )
    expect(() => spawnCharacter(w, { x: 0, y: 0, maxSpeed: -1 })).toThrow(
      /spawnCharacter: maxSpeed must be >= 0, got -1/,
    )
    expect(() => spawnCharacter(w, { x: 0, y: 0, maxSlope: 2 })).toThrow(
      /spawnCharacter: maxSlope must be an angle in \(0, π\/2\) rad, got 2/,
    )
    expect(() => spawnCharacter(w, { x: 0, y: 0, maxStep: 1 })).toThrow(
      /spawnCharacter: maxStep must be at most half the height/,
    )
    expect(() => spawnCharacter(w, { x: 0, y: 0, jumpHeight: Number.NaN })).toThrow(
      /spawnCharacter: jumpHeight must be a finite number, got NaN/,
    )
    const p = spawnCharacter(w, { x: 0, y: -0.8 })
    expect(() => setCharacterInput(w, p, 2)).toThrow(/setCharacterInput: move must be in -1..1, got 2/)
    expect(() => setCharacterInput(w, p, 0, /** @type {any} */ (1))).toThrow(
      /setCharacterInput: jump must be true or false, got 1/,
    )
    const box = spawnBox(w, { x: 5, y: -1, width: 1, height: 1 })
    expect(() => setCharacterInput(w, box, 0)).toThrow(
      /setCharacterInput: e must be a character made by spawnCharacter, got/,
    )
    expect(() => isGrounded(w, 9999)).toThrow(/isGrounded/)
    // the failed spawns left nothing behind
    setVelocity(w, p, 0, 0)
    walk(w, p, 10)
    expect(isGrounded(w, p)).toBe(true)
  })
})
