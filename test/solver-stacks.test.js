// Long-window stacking (issue: big stacks creep, heavy on light crushes through the ground).
// Targets: pyramid drift between 10 s and 30 s < 1 cm, drift at 10 s no worse than Rapier's on
// the same scene (base 20: 3 cm, base 40: 12.3 cm, base 60: 27 cm, from the benchmark); with
// sleeping on, base 40 and 60 fall asleep within 15 s and nothing wakes by itself; a 1000:1
// stack holds within 2 cm; at 10⁶:1 no box ever passes through the static ground.
import { describe, expect, it } from 'vitest'
import { createRng, loadScene, spawnBox, spawnCircle, step, stepN } from '../src/index.js'
import pyramid from '../scenes/pyramid.js'
import { rigidWorld } from './helpers/rigid.js'

/** @param {import('../src/world.js').PhysicsWorld} world */
const drift = (world) => Number(pyramid.metrics?.(world).maxDrift)

describe('big stacks settle and stop creeping', () => {
  // Base 60 (1,830 boxes, 1,800 steps: a third of this file's time) is measured by the bench's
  // stability part for every engine (bench/stability.js pyramidCreep, base 20, 40 and 60; the
  // README's "pyramid creep 10 → 30 s" line: bitphys 16.4 → 16.4 cm), not in every CI run.
  it.each([
    [20, 0.03],
    [40, 0.123],
  ])(
    'pyramid base %i, sleeping off: drift at 10 s ≤ %f m and grows < 1 cm from 10 s to 30 s',
    (base, rapier) => {
      const world = loadScene(pyramid, { params: { base }, settings: { enableSleep: false } })
      stepN(world, 600)
      const d10 = drift(world)
      stepN(world, 1200)
      const d30 = drift(world)
      expect(d10).toBeLessThanOrEqual(rapier)
      expect(d30 - d10).toBeLessThan(0.01)
      expect(pyramid.metrics?.(world).fallen).toBe(0)
    },
    300_000,
  ) // base 40 is 820 boxes for 1800 steps: seconds on a shared 2-core machine

  it.each([40, 60])(
    'pyramid base %i, sleeping on: all asleep within 15 s and never woken by itself (60 s)',
    (base) => {
      const world = loadScene(pyramid, { params: { base } })
      const n = world.q.dynamic.dense.length
      let asleepAt = -1
      let wakes = 0
      let prev = 0
      for (let i = 1; i <= 3600; i++) {
        step(world)
        const sleeping = world.q.sleeping.dense.length
        if (asleepAt >= 0 && sleeping < prev) wakes++
        if (asleepAt < 0 && sleeping === n) asleepAt = i / 60
        prev = sleeping
      }
      expect(asleepAt).toBeGreaterThan(0)
      expect(asleepAt).toBeLessThanOrEqual(15)
      expect(wakes).toBe(0)
      expect(world.q.sleeping.dense.length).toBe(n)
    },
  )
})

describe('heavy on light', () => {
  /** A 5-box stack of 1 kg boxes whose top box weighs `ratio` kg, on a 2 m thick static ground. */
  function stack(/** @type {number} */ ratio) {
    const world = rigidWorld({ enableSleep: false })
    spawnBox(world, { x: 0, y: 1, width: 20, height: 2, type: 'static' })
    const boxes = []
    for (let i = 0; i < 5; i++)
      boxes.push(spawnBox(world, { x: 0, y: -0.5 - i, width: 1, height: 1, mass: i === 4 ? ratio : 1 }))
    return { world, boxes }
  }

  it('1000:1 — every box of the stack stays within 2 cm of its place for 10 s', () => {
    const { world, boxes } = stack(1000)
    const P = world.components.Position
    let worst = 0
    for (let s = 0; s < 600; s++) {
      step(world)
      boxes.forEach((e, i) => {
        worst = Math.max(worst, Math.hypot(P.x[e], P.y[e] + 0.5 + i))
      })
    }
    expect(worst).toBeLessThan(0.02)
  })

  it('10⁶:1 — no box ever passes into the static ground (top face at y = 0)', () => {
    const { world, boxes } = stack(1e6)
    const P = world.components.Position
    let lowest = -Infinity
    for (let s = 0; s < 600; s++) {
      step(world)
      // the largest y of a box's centre (+y down); a box inside the ground has y > 0
      for (const e of boxes) lowest = Math.max(lowest, P.y[e])
    }
    expect(lowest).toBeLessThan(0)
  })
})

// A deep pile of discs, as games pile balls: 2,000 discs (r 0.2–0.4 m) dropped in rows of 22 into
// a 20 m box, about 45 layers. At rest from 10 s on, no disc should move faster than 0.5 m/s.
describe('a deep pile of discs stays at rest', () => {
  /** @param {Partial<import('../src/settings.js').WorldSettings>} settings @returns {number} m/s */
  function peakSpeedAfterSettling(settings) {
    const world = rigidWorld({ capacity: 4096, enableSleep: false, ...settings })
    const W = 20
    spawnBox(world, { x: W / 2, y: 1, width: W + 4, height: 2, type: 'static' })
    spawnBox(world, { x: -1, y: -100, width: 2, height: 200, type: 'static' })
    spawnBox(world, { x: W + 1, y: -100, width: 2, height: 200, type: 'static' })
    const rng = createRng(1)
    const cols = Math.floor(W / 0.9)
    for (let i = 0; i < 2000; i++)
      spawnCircle(world, {
        x: 0.45 + (i % cols) * 0.9 + rng.range(-0.04, 0.04),
        y: -2 - Math.floor(i / cols) * 0.9,
        radius: rng.range(0.2, 0.4),
        friction: 0.4,
        restitution: 0.1,
      })
    const V = world.components.Velocity
    let peak = 0
    for (let s = 1; s <= 1200; s++) {
      step(world)
      if (s < 600) continue
      for (const e of world.q.dynamic.dense) peak = Math.max(peak, Math.hypot(V.x[e], V.y[e]))
    }
    return peak
  }

  // With mass scaling (the default) this pile erupted now and then before the support links were
  // weighted: a disc at 5.75 m/s at 16.5 s (the bench's rain 4000, 91 layers: 96 m/s at 25 s).
  // Discs dropped in columns pack with their diagonal contacts at 60° to gravity, where a hard cut
  // flipped them in and out of the support graph from step to step; a body whose supported mass
  // dropped that way was kicked by the warm start, whose impulses balanced its scaled mass, by
  // about (1 + M/m)·g·h a substep (src/solver/support.js, supportWeight).
  it('with mass scaling (the default): every disc slower than 0.5 m/s from 10 s to 20 s', () => {
    expect(peakSpeedAfterSettling({})).toBeLessThan(0.5)
  }, 120_000)

  it('with mass scaling off: every disc slower than 0.5 m/s from 10 s to 20 s', () => {
    expect(peakSpeedAfterSettling({ massScaling: false })).toBeLessThan(0.5)
  }, 120_000)
})
