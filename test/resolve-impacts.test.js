// Issue 11 items 7 and 8: the exact, time-ordered impact resolver (systems/resolve-impacts.js)
// and its time-of-impact kernels (src/collide/impact-time.js).
import { describe, expect, it } from 'vitest'
import {
  impactTimeDiscPolygon,
  impactTimeDiscs,
  TOI_NX,
  TOI_NY,
  TOI_SIZE,
} from '../src/collide/impact-time.js'
import { createRng } from '../src/math/random.js'
import { attachPipeline, createPhysicsWorld, loadScene, spawnBox, spawnCircle, step } from '../src/index.js'
import cradle from '../scenes/newtons-cradle.js'
import { impactSystems } from '../systems/index.js'
import { sceneResources } from '../scenes/resources.js'

describe('time-of-impact kernels', () => {
  it('two discs meet at the root of |d + v·t| = R, found by bisection on the distance', () => {
    const rng = createRng(11)
    const out = new Float64Array(TOI_SIZE)
    let hits = 0
    for (let k = 0; k < 500; k++) {
      const dx = rng.range(-3, 3),
        dy = rng.range(-3, 3),
        vx = rng.range(-20, 20),
        vy = rng.range(-20, 20),
        R = rng.range(0.1, 1)
      if (dx * dx + dy * dy <= R * R) continue
      const t = impactTimeDiscs(dx, dy, vx, vy, R, 1, out)
      // brute force: the first sample time at which the distance drops to R
      const dist = (/** @type {number} */ s) => Math.hypot(dx + vx * s, dy + vy * s)
      let first = -1
      for (let i = 0; i <= 20000; i++) {
        if (dist(i / 20000) <= R) {
          first = i / 20000
          break
        }
      }
      if (first < 0) {
        expect(t).toBe(-1)
        continue
      }
      hits++
      expect(Math.abs(t - first)).toBeLessThan(1e-4)
      expect(Math.abs(dist(t) - R)).toBeLessThan(1e-9)
      // the normal is the unit line of centres at contact, from A to B
      expect(out[TOI_NX]).toBeCloseTo((dx + vx * t) / R, 9)
      expect(out[TOI_NY]).toBeCloseTo((dy + vy * t) / R, 9)
    }
    expect(hits).toBeGreaterThan(20)
  })

  it('a disc meets a rotated box where its distance to the box first drops to r (faces and corners)', () => {
    // unit box, vertices CCW in the shoelace sense with outward normals (the pool's layout)
    const verts = new Float64Array([-0.5, -0.5, 0.5, -0.5, 0.5, 0.5, -0.5, 0.5])
    const norms = new Float64Array([0, -1, 1, 0, 0, 1, -1, 0])
    const th = 0.4,
      c = Math.cos(th),
      s = Math.sin(th)
    /** distance from a point to the box (0 inside) */
    const distance = (/** @type {number} */ px, /** @type {number} */ py) => {
      const lx = c * px + s * py,
        ly = -s * px + c * py
      const qx = Math.max(Math.abs(lx) - 0.5, 0),
        qy = Math.max(Math.abs(ly) - 0.5, 0)
      return Math.hypot(qx, qy)
    }
    const rng = createRng(5)
    const out = new Float64Array(TOI_SIZE)
    let faces = 0
    for (let k = 0; k < 400; k++) {
      const r = rng.range(0.05, 0.5)
      const ox = rng.range(-3, 3),
        oy = rng.range(-3, 3)
      if (distance(ox, oy) <= r) continue
      // aim near the box so most rays hit
      const tx = rng.range(-0.8, 0.8),
        ty = rng.range(-0.8, 0.8)
      const vx = (tx - ox) * rng.range(0.5, 2),
        vy = (ty - oy) * rng.range(0.5, 2)
      const t = impactTimeDiscPolygon(ox, oy, vx, vy, r, 1, 0, 0, c, s, verts, norms, 0, 4, out)
      let first = -1
      for (let i = 0; i <= 20000; i++) {
        if (distance(ox + (vx * i) / 20000, oy + (vy * i) / 20000) <= r) {
          first = i / 20000
          break
        }
      }
      if (first < 0) {
        expect(t).toBe(-1)
        continue
      }
      expect(Math.abs(t - first)).toBeLessThan(2e-4)
      expect(Math.abs(distance(ox + vx * t, oy + vy * t) - r)).toBeLessThan(1e-9)
      if (
        Math.abs(Math.abs(out[TOI_NX]) - Math.abs(c)) < 1e-12 ||
        Math.abs(Math.abs(out[TOI_NX]) - Math.abs(s)) < 1e-12
      )
        faces++
    }
    expect(faces).toBeGreaterThan(20)
  })
})

describe('resolveImpacts', () => {
  it("Newton's cradle: the far ball leaves at >= 95% of the incoming speed, the middle balls move < 1 cm in 30 s, energy within 0.1% over 60 s", () => {
    const world = loadScene(cradle)
    const { balls } = sceneResources(world).cradle
    const P = world.components.Position,
      V = world.components.Velocity
    const n = balls.length
    const rest = balls.map((/** @type {number} */ e) => P.x[e])
    rest[0] = P.x[balls[1]] - (P.x[balls[2]] - P.x[balls[1]])
    const energy = () => /** @type {number} */ (world.scene?.metrics?.(world).energy)
    const e0 = energy()
    let vin = 0,
      vout = 0,
      drift = 0,
      worstGain = 0
    for (let s = 1; s <= 3600; s++) {
      step(world)
      const t = s * world.settings.dt
      if (t < 1.5) {
        vin = Math.max(vin, V.x[balls[0]])
        vout = Math.max(vout, V.x[balls[n - 1]])
      }
      if (t <= 30) for (let i = 1; i < n - 1; i++) drift = Math.max(drift, Math.abs(P.x[balls[i]] - rest[i]))
      worstGain = Math.max(worstGain, energy() / e0 - 1)
    }
    expect(vin).toBeGreaterThan(3)
    expect(vout / vin).toBeGreaterThanOrEqual(0.95)
    expect(drift).toBeLessThan(0.01)
    expect(worstGain).toBeLessThan(0.001)
    expect(Math.abs(energy() / e0 - 1)).toBeLessThan(0.001)
  })

  it('a resting stack of elastic balls holds still for 60 s without gaining energy', () => {
    const w = createPhysicsWorld({ restitutionThreshold: 0, enableSleep: false })
    attachPipeline(w, impactSystems)
    spawnBox(w, { x: 0, y: 0.5, width: 20, height: 1, type: 'static', restitution: 1, friction: 0.5 })
    /** @type {number[]} */
    const balls = []
    for (let i = 0; i < 5; i++)
      balls.push(spawnCircle(w, { x: 0, y: -0.5 - i, radius: 0.5, restitution: 1, friction: 0.5 }))
    const { Position: P, Velocity: V, Mass: M } = w.components
    const energy = () =>
      balls.reduce((s, e) => s + 0.5 * M.mass[e] * (V.x[e] ** 2 + V.y[e] ** 2) - M.mass[e] * 9.81 * P.y[e], 0)
    const e0 = energy()
    let worst = 0
    for (let s = 0; s < 3600; s++) {
      step(w)
      for (let i = 0; i < 5; i++)
        worst = Math.max(worst, Math.abs(P.y[balls[i]] + 0.5 + i), Math.abs(P.x[balls[i]]))
    }
    expect(worst).toBeLessThan(w.settings.linearSlop)
    expect((energy() - e0) / Math.abs(e0)).toBeLessThan(0.001)
  })

  it('a ball dropped on a ball lying on the floor (e = 0.5) settles on it without sinking into the floor', () => {
    const w = createPhysicsWorld({ restitutionThreshold: 0 })
    attachPipeline(w, impactSystems)
    spawnBox(w, { x: 0, y: 0.5, width: 20, height: 1, type: 'static', restitution: 0.5 })
    const low = spawnCircle(w, { x: 0, y: -0.5, radius: 0.5, restitution: 0.5 })
    const high = spawnCircle(w, { x: 0, y: -4, radius: 0.5, restitution: 0.5 })
    const P = w.components.Position
    let deepest = 0
    for (let s = 0; s < 600; s++) {
      step(w)
      deepest = Math.max(deepest, P.y[low] + 0.5)
    }
    expect(deepest).toBeLessThan(2 * w.settings.linearSlop)
    expect(Math.abs(P.y[high] + 1.5)).toBeLessThan(2 * w.settings.linearSlop)
  })

  it('warns once, naming the bodies, about pairs it does not resolve (two dynamic boxes)', () => {
    const w = createPhysicsWorld()
    attachPipeline(w, impactSystems)
    const a = spawnBox(w, { x: 0, y: 0, width: 1, height: 1 })
    const b = spawnBox(w, { x: 0, y: -1.001, width: 1, height: 1 })
    step(w)
    step(w)
    const msg = w.warnings.filter((m) => m.includes('resolveImpacts'))
    expect(msg).toHaveLength(1)
    expect(msg[0]).toMatch(
      new RegExp(
        `bodies ${Math.max(a, b)} and ${Math.min(a, b)}|bodies ${Math.min(a, b)} and ${Math.max(a, b)}`,
      ),
    )
    expect(msg[0]).toMatch(/use solveContacts/)
  })
})
