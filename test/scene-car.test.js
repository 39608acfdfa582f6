// The car on hills (scenes/car): a chassis on two wheel joints (suspension springs and wheel
// motors) driven over a chain. Played headless by holding keys in world.input, as the gallery's
// keyboard does. The climb checks follow from the closed forms of test/wheel-joint.test.js: a car
// of mass M on wheels of radius r with two motors of torque τ climbs a slope while
// M·g·sin θ < 2τ/r (and tan θ < μ): at the default τ = 120 N·m that is 43°, past the steepest hill
// (30°); at τ = 10 N·m it is 3.2°, and the hill stops it.
import { describe, expect, it } from 'vitest'
import { loadScene, restore, snapshot, step, teleport } from '../src/index.js'
import car from '../scenes/car/index.js'
import { groundY } from '../scenes/car/terrain.js'
import { sceneResources } from '../scenes/resources.js'

/** @param {any} w @param {string[]} keys @param {number} n @param {(w: any) => void} [each] */
function hold(w, keys, n, each) {
  for (let i = 0; i < n; i++) {
    w.input.keys.clear()
    for (const k of keys) w.input.keys.add(k)
    step(w)
    each?.(w)
  }
  w.input.keys.clear()
}

/** @param {any} w */
const metrics = (w) => /** @type {Record<string, any>} */ (car.metrics?.(w))

describe('car on hills', () => {
  it('→ drives it over the bumps and the 3 m hill; the suspension stays within its travel', () => {
    const w = loadScene(car)
    const S = sceneResources(w).car
    const P = w.components.Position
    let travel = 0,
      torque = 0,
      maxX = -Infinity
    hold(w, ['ArrowRight'], 8 * 60, () => {
      const m = metrics(w)
      travel = Math.max(travel, Math.abs(m.rearTravel), Math.abs(m.frontTravel))
      torque = Math.max(torque, Math.abs(m.rearTorque))
      maxX = Math.max(maxX, P.x[S.car.chassis])
    })
    expect(maxX).toBeGreaterThan(10) // past the hill (x −6 … 10, its top at x = 2, 3 m up)
    expect(travel).toBeLessThan(0.25 + 2e-3) // its limits: ±0.25 m
    expect(travel).toBeGreaterThan(0.02) // and it did move: the bumps and the landing work it
    expect(torque).toBeCloseTo(120, 6) // the motors ran at their torque limit while accelerating
    expect(metrics(w).upsideDown).toBe(false)
  })

  it('with 10 N·m a wheel (3.2° at most) it cannot climb the hill (30° at its steepest) and rolls back', () => {
    const w = loadScene(car, { params: { torque: 10 } })
    const S = sceneResources(w).car
    const P = w.components.Position
    let maxX = -Infinity
    hold(w, ['ArrowRight'], 30 * 60, () => {
      maxX = Math.max(maxX, P.x[S.car.chassis])
    })
    expect(maxX).toBeGreaterThan(-12) // it crossed the bumps: it does drive
    // but not over the hill: it runs up the lower part on the speed it has, and rolls back
    expect(maxX).toBeLessThan(-2)
    expect(P.x[S.car.chassis]).toBeLessThan(maxX - 1)
  })

  it('Space brakes it to a stop on the flat', () => {
    const w = loadScene(car)
    hold(w, ['ArrowRight'], 50)
    expect(metrics(w).speed).toBeGreaterThan(3)
    hold(w, ['Space'], 90)
    expect(metrics(w).speed).toBeLessThan(0.05)
  })

  it('rolled over, R puts it back on its wheels where it is, and it drives on', () => {
    const w = loadScene(car)
    const S = sceneResources(w).car
    const { chassis, wheels } = S.car
    const P = w.components.Position
    // turn it over: the chassis upside down on the ground at x = −20, the wheels above it
    teleport(w, chassis, { x: -20, y: -0.6, angle: Math.PI })
    teleport(w, wheels[0], { x: -19.15, y: -1.05 })
    teleport(w, wheels[1], { x: -20.85, y: -1.05 })
    hold(w, [], 120)
    expect(metrics(w).upsideDown).toBe(true)
    hold(w, ['KeyR'], 1)
    hold(w, [], 60)
    expect(metrics(w).upsideDown).toBe(false)
    expect(metrics(w).resets).toBe(1)
    expect(Math.cos(w.components.Angle.value[chassis])).toBeGreaterThan(0.99)
    expect(Math.abs(P.x[chassis] + 20)).toBeLessThan(1)
    const x0 = P.x[chassis]
    hold(w, ['ArrowRight'], 120)
    expect(P.x[chassis] - x0).toBeGreaterThan(3)
  })

  /** @type {Record<string, number>[]} */
  const extremes = [
    { torque: 400, topSpeed: 25, hills: 1.6, hertz: 10, dampingRatio: 0 },
    { torque: 10, topSpeed: 2, hills: 0, hertz: 1, dampingRatio: 2, friction: 0.1 },
    { torque: 400, topSpeed: 25, friction: 2, hertz: 1, dampingRatio: 0 },
  ]
  for (const params of extremes)
    it(`every slider's ends: 20 s of → then ←, finite, on the course: ${JSON.stringify(params)}`, () => {
      const w = loadScene(car, { params })
      const S = sceneResources(w).car
      const P = w.components.Position
      hold(w, ['ArrowRight'], 10 * 60)
      hold(w, ['ArrowLeft'], 10 * 60)
      for (const e of [S.car.chassis, ...S.car.wheels]) {
        expect(Number.isFinite(P.x[e]) && Number.isFinite(P.y[e])).toBe(true)
        expect(P.x[e]).toBeGreaterThan(-41)
        expect(P.x[e]).toBeLessThan(41)
        // above the ground (the chain is one-sided: nothing gets under it)
        expect(P.y[e]).toBeLessThan(groundY(P.x[e], S.hills) + 0.05)
      }
    })

  it('a snapshot while driving replays bit for bit', () => {
    const w = loadScene(car)
    hold(w, ['ArrowRight'], 100)
    w.input.keys.add('ArrowRight')
    const snap = JSON.parse(JSON.stringify(snapshot(w)))
    hold(w, ['ArrowRight'], 200)
    const after = metrics(w)
    const r = restore(snap, { scene: car })
    hold(r, ['ArrowRight'], 200)
    expect(metrics(r)).toEqual(after)
  })
})
