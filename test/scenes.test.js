/**
 * Every registered scene as a fixture: loads headless with its default parameters, runs 600
 * steps, keeps every Float64 store finite, keeps its moving (dynamic and kinematic) bodies inside its declared bounds
 * (sceneResources(world).sceneBounds when the scene sets one, else scene.bounds) and its metrics
 * finite, and holds its own invariants (the table below). A scene is tested the moment it is
 * registered; one without an entry in INVARIANTS still gets the generic checks.
 */
import { describe, expect, it } from 'vitest'
import { loadScene, step } from '../src/index.js'
import { SCENES } from '../scenes/index.js'
import { sceneResources } from '../scenes/resources.js'

/** @typedef {(world: any, metrics: Record<string, any>, start: Record<string, any>, track: Record<string, any>) => void} Invariant */

/**
 * Per-step probes for invariants that need the history, not just the end state: called after
 * every step with the world and a scratch object that the scene's invariant receives as `track`.
 * @type {Record<string, (world: any, track: Record<string, any>) => void>}
 */
const TRACKERS = {
  'newtons-cradle'(w, t) {
    // the last ball's peak speed, and how fast the others move at that moment
    const { balls } = sceneResources(w).cradle
    const V = w.components.Velocity
    const last = balls[balls.length - 1]
    const v = Math.hypot(V.x[last], V.y[last])
    if (!(v <= (t.lastPeak ?? 0))) {
      t.lastPeak = v
      t.othersAtPeak = Math.max(
        ...balls.slice(0, -1).map((/** @type {number} */ e) => Math.hypot(V.x[e], V.y[e])),
      )
    }
  },
}

/**
 * Swing energy of the cradle: Σ m·(½|v|² + g·(L − y)), the kinetic plus potential energy above
 * the balls' rest height y = L under their pivots at y = 0 (+y down). At rest it is 0, so a
 * cradle that stops dead shows as a loss of 100%, unlike the energy measured from the pivot,
 * which a cradle at rest keeps almost all of.
 * @param {any} w @param {number} L rod length (the rest height of a hanging ball)
 */
function cradleSwingEnergy(w, L) {
  const V = w.components.Velocity,
    P = w.components.Position,
    M = w.components.Mass
  let e = 0
  for (const b of sceneResources(w).cradle.balls)
    e += M.mass[b] * (0.5 * (V.x[b] ** 2 + V.y[b] ** 2) + w.gravity.y * (L - P.y[b]))
  return e
}

/** @type {Record<string, Invariant>} */
const INVARIANTS = {
  pendulum(_w, m) {
    // Verlet at dt = 1/60: bounded energy error, far below 1e-3
    expect(Math.abs(m.energyError)).toBeLessThan(1e-3)
  },
  'pendulum-rigid'(w, m) {
    // the angle-space ghost pendulum (Verlet) drawn beside the rigid body
    expect(Math.abs(m.energyError)).toBeLessThan(1e-3)
    // the rigid body itself (circle on a distance joint, semi-implicit Euler substeps h): the
    // energy budget of test/solver-joints-events.test.js, 0.5% net plus the bounded oscillation
    // of the symplectic step, about ωh/2 with ω = sqrt(g/L), at every step and at the end
    const { L, g } = sceneResources(w).pendulum
    const h = w.settings.dt / w.settings.substeps
    const bound = 5e-3 + (Math.sqrt(g / L) * h) / 2
    expect(Math.abs(m.rigidMaxEnergyError)).toBeGreaterThanOrEqual(Math.abs(m.rigidEnergyError))
    expect(Math.abs(m.rigidMaxEnergyError)).toBeLessThan(bound)
    expect(Math.abs(m.rigidRodError)).toBeLessThan(1e-3 * L)
  },
  pyramid(_w, m) {
    expect(m.fallen).toBe(0)
    // standing, not merely above the ground: no box has moved a tenth of its 1 m edge (a box
    // that slid half an edge would have lost its support; a collapsed pyramid moves metres)
    expect(m.maxDrift).toBeLessThan(0.1)
  },
  rain(_w, m) {
    expect(m.escaped).toBe(0)
  },
  'newtons-cradle'(w, m, s, t) {
    // no external work: the total energy may only drift down a little (soft rods, relax pass)
    expect(m.energy).toBeLessThan(s.energy + 1e-6 * Math.abs(s.energy))
    // the swing energy, two-sided: elastic (e = 1) and frictionless, the cradle keeps what it was
    // released with; 2% allows the soft rods' semi-implicit oscillation (ωh/2 ≈ 0.2% at
    // h = 1/480) and a little solver loss; a cradle that stops dead loses 100%
    const swing = cradleSwingEnergy(w, t.L)
    expect(swing / t.swing0).toBeGreaterThan(0.98)
    expect(swing / t.swing0).toBeLessThan(1.02)
    // the last ball leaves with the speed the first one arrives with, sqrt(2gL(1 − cos θ0)), while
    // the balls between stay nearly still (equal masses, separate elastic two-ball impacts);
    // a chain that shares the momentum would send it off at a fraction of that
    const vIn = Math.sqrt(2 * w.gravity.y * t.L * (1 - Math.cos((w.params.angle * Math.PI) / 180)))
    expect(t.lastPeak).toBeGreaterThan(0.95 * vIn)
    expect(t.lastPeak).toBeLessThan(1.02 * vIn)
    expect(t.othersAtPeak).toBeLessThan(0.1 * vIn)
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
    const T = sceneResources(w).tilt
    expect(Math.abs(T.angleX)).toBeLessThanOrEqual(T.maxAngle)
    expect(Math.abs(T.angleY)).toBeLessThanOrEqual(T.maxAngle)
    expect(m.insideWall).toBe(false)
  },
  sat(_w, m) {
    expect(m.escaped).toBe(0)
  },
  ragdolls(_w, m) {
    // the issue's bar for the ragdolls' limits (test/scene-ragdolls.test.js runs every slider's ends)
    expect(m.worst).toBeLessThan(2)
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
      /** @type {Record<string, any>} */
      const track = {}
      if (entry.id === 'newtons-cradle') {
        // ball 1 starts at rest, hanging its rod length below its pivot at y = 0
        track.L = world.components.Position.y[sceneResources(world).cradle.balls[1]]
        track.swing0 = cradleSwingEnergy(world, track.L)
      }
      const probe = TRACKERS[entry.id]
      const box = sceneResources(world).sceneBounds ?? scene.bounds
      const P = world.components.Position
      let outside = ''
      for (let i = 0; i < 600; i++) {
        step(world)
        probe?.(world, track)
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
      INVARIANTS[entry.id]?.(world, m, start, track)
    })
  }
})
