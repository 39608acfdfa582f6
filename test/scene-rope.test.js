import { describe, expect, it } from 'vitest'
import { createRng } from '../src/math/random.js'
import { loadScene, runScene, step } from '../src/index.js'
import rope from '../scenes/rope/index.js'
import { sceneResources } from '../scenes/resources.js'

const g = 9.81

/**
 * Spring extensions from the top, and the analytic ones: spring i carries the n − i + 1 masses below it.
 * @param {import('../src/world.js').PhysicsWorld} world
 */
function stretches(world) {
  const P = world.components.Position,
    S = world.components.Spring
  /** @type {{ springs: number[], m: number, k: number }} */
  const { springs, m, k } = sceneResources(world).rope
  return springs.map((s, i) => {
    const ext = Math.hypot(P.x[S.a[s]] - P.x[S.b[s]], P.y[S.a[s]] - P.y[S.b[s]]) - S.restLength[s]
    return [ext, ((springs.length - i) * m * g) / k]
  })
}

/**
 * Total energy computed here from the state: kinetic + gravity (+y down) + spring.
 * @param {import('../src/world.js').PhysicsWorld} world
 */
function energy(world) {
  const { Position: P, Velocity: V, Mass: M, Spring: S } = world.components
  let E = 0
  for (const e of sceneResources(world).rope.ids) {
    if (M.invMass[e] === 0) continue
    E += 0.5 * M.mass[e] * (V.x[e] ** 2 + V.y[e] ** 2) - M.mass[e] * g * P.y[e]
  }
  for (const s of sceneResources(world).rope.springs) {
    const x = Math.hypot(P.x[S.a[s]] - P.x[S.b[s]], P.y[S.a[s]] - P.y[S.b[s]]) - S.restLength[s]
    E += 0.5 * S.k[s] * x * x
  }
  return E
}

/**
 * Bytes of every Float64 store of the world.
 * @param {import('../src/world.js').PhysicsWorld} world
 */
function stateBytes(world) {
  const parts = []
  for (const comp of Object.values(world.components))
    for (const arr of Object.values(comp))
      if (arr instanceof Float64Array) parts.push(Buffer.from(arr.buffer))
  return Buffer.concat(parts)
}

describe('rope scene', () => {
  for (const integrator of ['semi-implicit', 'verlet', 'rk4']) {
    it(`${integrator}: a hanging rope settles (60 s, friction on) to extension n_below·m·g/k within 1e-4`, () => {
      const { world } = runScene(rope, {
        seconds: 60,
        params: { startAngle: 0, groundY: 50 },
        settings: { integrator },
      })
      const list = stretches(world)
      expect(list.length).toBe(19)
      for (const [ext, exact] of list) expect(Math.abs(ext - exact) / exact).toBeLessThan(1e-4)
    })
  }

  it('the same check fails on an unsettled rope (no friction, 60 s)', () => {
    const { world } = runScene(rope, {
      seconds: 60,
      params: { startAngle: 0, groundY: 50, innerFriction: 0, airFriction: 0 },
    })
    const worst = Math.max(...stretches(world).map(([ext, exact]) => Math.abs(ext - exact) / exact))
    expect(worst).toBeGreaterThan(1e-4)
  })

  it('with friction the total energy decays: each 1 s window mean is below the previous one (20 s)', () => {
    /** @type {number[]} */
    const means = []
    let acc = 0,
      n = 0
    runScene(rope, {
      seconds: 20,
      onStep(world) {
        acc += energy(world)
        if (++n === 60) {
          means.push(acc / 60)
          acc = 0
          n = 0
        }
      },
    })
    expect(means.length).toBe(20)
    for (let i = 1; i < means.length; i++) expect(means[i], `window ${i}`).toBeLessThan(means[i - 1])
  })

  it('reports the stable step sqrt(m/k) and stays quiet inside it', () => {
    const { world, metrics } = runScene(rope, { steps: 30 })
    expect(metrics.stableStep).toBeCloseTo(Math.sqrt(0.1 / 500), 12)
    expect(metrics.stepRatio).toBeCloseTo(1 / 60 / 4 / Math.sqrt(0.1 / 500), 12)
    expect(world.warnings).toEqual([])
  })

  it('above the stability limit the warning fires, once, and names the limit', () => {
    const k = 2e5 // sqrt(0.1 / 2e5) = 7.1e-4 s < h = 1/240 s
    const warn = console.warn
    const printed = []
    console.warn = (msg) => printed.push(msg)
    try {
      const world = loadScene(rope, { params: { k } })
      for (let i = 0; i < 5; i++) {
        try {
          step(world)
        } catch {
          break // it may blow up: that is the point of the warning
        }
      }
      expect(world.warnings.length).toBe(1)
      expect(world.warnings[0]).toMatch(/unstable/)
      expect(world.warnings[0]).toContain(String(Number(Math.sqrt(0.1 / k).toPrecision(3))))
      expect(printed.length).toBe(1)
    } finally {
      console.warn = warn
    }
  })

  it('RK4 reaches further: sqrt(2)·sqrt(m/k) before it warns', () => {
    // h = 1/240 s is 1.2·sqrt(m/k): beyond the symplectic limit, inside RK4's sqrt(2)·sqrt(m/k)
    const semi = loadScene(rope, { params: { k: 0.1 * (240 * 1.2) ** 2 } })
    const rk4 = loadScene(rope, { params: { k: 0.1 * (240 * 1.2) ** 2 }, settings: { integrator: 'rk4' } })
    const warn = console.warn
    console.warn = () => {}
    try {
      step(semi)
      step(rk4)
    } finally {
      console.warn = warn
    }
    expect(semi.warnings.length).toBe(1)
    expect(rk4.warnings).toEqual([])
  })

  it('the pointer holds the end: it follows the pointer while held and stays when let go', () => {
    const world = loadScene(rope)
    const end = sceneResources(world).ropeHold.end
    const P = world.components.Position
    world.input.pointerX = 0.1
    world.input.pointerY = 0.1
    world.input.pointerDown = true
    step(world)
    expect(sceneResources(world).ropeHold.holding).toBe(true)
    // 0.3 m per step (18 m/s): within the end's speed cap, so it lands on the pointer each step
    for (let i = 1; i <= 5; i++) {
      world.input.pointerX = 0.3 * i
      world.input.pointerY = -0.1 * i
      step(world)
    }
    expect(P.x[end]).toBeCloseTo(1.5, 9)
    expect(P.y[end]).toBeCloseTo(-0.5, 9)
    world.input.pointerDown = false
    world.input.pointerX = 3
    for (let i = 0; i < 10; i++) step(world)
    expect(P.x[end]).toBeCloseTo(1.5, 9)
  })

  it('the ground holds the rope: no particle below the floor, friction stops sliding', () => {
    let lowest = -Infinity
    const { world } = runScene(rope, {
      seconds: 20,
      params: { groundY: 3 },
      onStep(w) {
        const P = w.components.Position
        for (const e of sceneResources(w).rope.ids)
          lowest = Math.max(lowest, P.y[e] + w.components.Circle.radius[e])
      },
    })
    expect(lowest).toBeLessThanOrEqual(3 + 1e-12)
    const V = world.components.Velocity
    for (const e of sceneResources(world).rope.ids) expect(Math.hypot(V.x[e], V.y[e])).toBeLessThan(0.05)
  })

  it('two runs with the same scripted pointer are bit-identical', () => {
    const run = () => {
      const rng = createRng(42)
      const world = loadScene(rope, { settings: { integrator: 'rk4' } })
      for (let i = 0; i < 600; i++) {
        world.input.pointerDown = i % 200 < 150
        world.input.pointerX = rng.range(-2, 2)
        world.input.pointerY = rng.range(-1, 1)
        step(world)
      }
      return stateBytes(world)
    }
    const a = run(),
      b = run()
    expect(a.length).toBeGreaterThan(0)
    expect(Buffer.compare(a, b)).toBe(0)
  })
})
