// Bodies spawned on top of each other separate at the push-out speed, not at n times it (issue:
// 10 / 100 / 1000 coincident circles reached 11.6 / 99.6 / 558 m/s within a second and were
// thrown 460 m up). Target: no body faster than 2·maxPushout + g·t while they separate.
import { describe, expect, it, vi } from 'vitest'
import { spawnCircle, step } from '../src/index.js'
import { rigidWorld } from './helpers/rigid.js'

describe('coincident bodies', () => {
  // 1000 coincident circles start with ~500,000 overlapping pairs, so that case runs 0.5 s
  // (the push-out is over by then) to keep the suite's time reasonable
  it.each([
    [10, 60],
    [100, 60],
    [1000, 30],
  ])(
    '%i circles spawned at one point: |v| ≤ 2·maxPushout + g·t for %i steps',
    (n, steps) => {
      const world = rigidWorld({ enableSleep: false })
      const ids = []
      for (let i = 0; i < n; i++) ids.push(spawnCircle(world, { x: 0, y: -30, radius: 0.2 }))
      const V = world.components.Velocity,
        P = world.components.Position
      const push = world.settings.maxPushout,
        g = world.gravity.y
      let excess = 0
      let highest = Infinity
      for (let s = 1; s <= steps; s++) {
        step(world)
        const t = s / 60
        for (const e of ids) {
          excess = Math.max(excess, Math.hypot(V.x[e], V.y[e]) - (2 * push + g * t))
          highest = Math.min(highest, P.y[e])
        }
      }
      expect(excess).toBeLessThanOrEqual(0)
      // nothing is thrown up: within a couple of metres of where they were spawned (push-out only)
      expect(highest).toBeGreaterThan(-32)
    },
    120_000,
  )
})

describe('settings outside the stable envelope', () => {
  it('a substep longer than 1/60 s warns once, naming the setting and the range', () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {})
    try {
      const slow = rigidWorld({ dt: 1 / 15, substeps: 1 })
      expect(slow.warnings.length).toBe(1)
      expect(slow.warnings[0]).toMatch(
        /settings\.substeps: dt \/ substeps = 0\.0667 s .*at most 1\/60 s.*substeps >= 4/,
      )
      spawnCircle(slow, { x: 0, y: 0, radius: 0.2 })
      for (let i = 0; i < 10; i++) step(slow)
      expect(slow.warnings.length).toBe(1) // once
      const fine = rigidWorld({ dt: 1 / 15, substeps: 4 })
      expect(fine.warnings).toEqual([])
      expect(rigidWorld().warnings).toEqual([])
    } finally {
      warn.mockRestore()
    }
  })
})
