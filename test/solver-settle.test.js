// Piles settle and stay asleep (issue: a 300-body pile never slept, with 27–58 sleep/wake cycles
// and ~5,000 begin/end events per 10 s; the settled rain pile woke by itself every ~2 s).
// Target: a seeded random pile of 300 boxes and circles, and rain 1000, all asleep by 20 s and
// still asleep at 60 s with zero wakes and zero begin/end events after settling.
import { describe, expect, it } from 'vitest'
import { createRng, loadScene, spawnBox, spawnCircle, step } from '../src/index.js'
import { getScene } from '../scenes/index.js'
import { rigidWorld } from './helpers/rigid.js'

/**
 * Step to 60 s; report when everything first slept and what happened after.
 * @param {import('../src/world.js').PhysicsWorld} world
 */
function settle(world) {
  const n = world.q.dynamic.dense.length
  let asleepAt = -1
  let wakes = 0
  let events = 0
  let prev = 0
  for (let s = 1; s <= 3600; s++) {
    step(world)
    const sleeping = world.q.sleeping.dense.length
    if (asleepAt >= 0) {
      if (sleeping < prev) wakes++
      events += world.events.begin.count + world.events.end.count
    } else if (sleeping === n) asleepAt = s / 60
    prev = sleeping
  }
  return { asleepAt, wakes, events, asleepAtEnd: world.q.sleeping.dense.length === n }
}

describe('piles settle and stay asleep', () => {
  it('a seeded random pile of 300 boxes and circles', () => {
    const world = rigidWorld()
    spawnBox(world, { x: 0, y: 1, width: 40, height: 2, type: 'static' })
    spawnBox(world, { x: -10.5, y: -10, width: 1, height: 20, type: 'static' })
    spawnBox(world, { x: 10.5, y: -10, width: 1, height: 20, type: 'static' })
    const rng = createRng(7)
    for (let i = 0; i < 300; i++) {
      const x = rng.range(-9, 9),
        y = -1 - (i / 300) * 30 - rng.range(0, 1)
      if (i % 2) spawnCircle(world, { x, y, radius: rng.range(0.2, 0.5) })
      else
        spawnBox(world, { x, y, width: rng.range(0.3, 1), height: rng.range(0.3, 1), angle: rng.range(0, 3) })
    }
    const r = settle(world)
    expect(r.asleepAt).toBeGreaterThan(0)
    expect(r.asleepAt).toBeLessThanOrEqual(20)
    expect(r.wakes).toBe(0)
    expect(r.events).toBe(0)
    expect(r.asleepAtEnd).toBe(true)
  }, 120_000)

  it('rain 1000', async () => {
    const world = loadScene(await getScene('rain'), { params: { count: 1000 } })
    const r = settle(world)
    expect(r.asleepAt).toBeGreaterThan(0)
    expect(r.asleepAt).toBeLessThanOrEqual(20)
    expect(r.wakes).toBe(0)
    expect(r.events).toBe(0)
    expect(r.asleepAtEnd).toBe(true)
  }, 120_000)
})
