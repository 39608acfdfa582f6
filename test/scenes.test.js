/**
 * Every registered scene as a fixture: loads headless with its default parameters, runs 600
 * steps, keeps every Float64 store finite, keeps its moving (dynamic and kinematic) bodies inside its declared bounds
 * (world.resources.sceneBounds when the scene sets one, else scene.bounds) and its metrics
 * finite, and holds its own invariants (the table below). A scene is tested the moment it is
 * registered; one without an entry in INVARIANTS still gets the generic checks.
 */
import { describe, expect, it } from 'vitest'
import { loadScene, step } from '../src/index.js'
import { SCENES } from '../scenes/index.js'

/** @typedef {(world: any, metrics: Record<string, any>, start: Record<string, any>) => void} Invariant */

/** @type {Record<string, Invariant>} */
const INVARIANTS = {
  pendulum(_w, m) {
    // Verlet at dt = 1/60: bounded energy error, far below 1e-3
    expect(Math.abs(m.energyError)).toBeLessThan(1e-3)
  },
  'pendulum-rigid'(w, m) {
    expect(Math.abs(m.energyError)).toBeLessThan(1e-3)
    expect(Math.abs(m.rigidRodError)).toBeLessThan(1e-3 * w.resources.pendulum.L)
  },
  pyramid(_w, m) {
    expect(m.fallen).toBe(0)
  },
  rain(_w, m) {
    expect(m.escaped).toBe(0)
  },
  'newtons-cradle'(_w, m, s) {
    // no external work: the total energy may only drift down a little (soft rods, relax pass)
    expect(m.energy).toBeLessThan(s.energy + 1e-6 * Math.abs(s.energy))
  },
  collisions(_w, m) {
    for (const k of ['elastic', 'inelastic', 'sticky']) {
      expect(m[`${k}Collided`]).toBe(true)
      expect(Math.abs(m[`${k}MomentumAfter`] - m[`${k}MomentumBefore`])).toBeLessThan(1e-9)
      expect(m[`${k}KineticAfter`]).toBeLessThanOrEqual(m[`${k}KineticBefore`] + 1e-9)
    }
  },
  circles(_w, m) {
    expect(m.outside).toBe(0)
  },
  rope(w, m) {
    expect(m.stepRatio).toBeLessThan(1) // the default settings are inside the stable range
    expect(w.warnings).toEqual([])
  },
  maze(w, m) {
    const T = w.resources.tilt
    expect(Math.abs(T.angleX)).toBeLessThanOrEqual(T.maxAngle)
    expect(Math.abs(T.angleY)).toBeLessThanOrEqual(T.maxAngle)
    expect(m.insideWall).toBe(false)
  },
  sat(_w, m) {
    expect(m.escaped).toBe(0)
  },
}

/**
 * Every Float64Array in the component stores.
 * @param {import('../src/world.js').PhysicsWorld} world
 */
function floatStores(world) {
  /** @type {[string, Float64Array][]} */
  const out = []
  for (const [cname, comp] of Object.entries(world.components)) {
    for (const [fname, arr] of Object.entries(comp))
      if (arr instanceof Float64Array) out.push([`${cname}.${fname}`, arr])
  }
  return out
}

describe('every registered scene runs headless (600 steps, default parameters)', () => {
  it('the registry holds the bundled scenes', () => {
    const ids = SCENES.map((s) => s.id)
    for (const id of [
      'pendulum',
      'pyramid',
      'rain',
      'newtons-cradle',
      'collisions',
      'circles',
      'rope',
      'maze',
    ])
      expect(ids).toContain(id)
    expect(new Set(ids).size).toBe(ids.length)
  })

  for (const entry of SCENES) {
    it(`${entry.id}: finite, inside its bounds, invariants hold`, async () => {
      const scene = (await entry.load()).default
      expect(scene.id).toBe(entry.id)
      expect(scene.bounds, 'the scene declares where the action is').toBeDefined()
      const world = loadScene(scene)
      const start = scene.metrics ? scene.metrics(world) : {}
      const box = world.resources.sceneBounds ?? scene.bounds
      const P = world.components.Position
      let outside = ''
      for (let i = 0; i < 600; i++) {
        step(world)
        if (outside) continue
        for (const e of [...world.q.dynamic.dense, ...world.q.kinematic.dense]) {
          const x = P.x[e],
            y = P.y[e]
          if (!(x >= box.minX && x <= box.maxX && y >= box.minY && y <= box.maxY)) {
            outside = `body ${e} at (${x}, ${y}) after step ${i + 1}`
            break
          }
        }
      }
      expect(world.failed).toBe(false)
      expect(outside, 'every dynamic body stays inside the scene bounds').toBe('')
      for (const [name, arr] of floatStores(world)) {
        const bad = arr.findIndex((v) => !Number.isFinite(v))
        expect(bad, `${name}[${bad}] is finite`).toBe(-1)
      }
      const m = scene.metrics ? scene.metrics(world) : {}
      for (const [k, v] of Object.entries(m)) {
        expect(['number', 'string', 'boolean']).toContain(typeof v)
        // NaN is allowed only for "not measured yet" figures; Infinity never
        if (typeof v === 'number') expect(v === Infinity || v === -Infinity, `metric ${k}`).toBe(false)
      }
      INVARIANTS[entry.id]?.(world, m, start)
    })
  }
})
