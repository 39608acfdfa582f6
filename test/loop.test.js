import { describe, expect, it } from 'vitest'
import { attachPipeline, createLoop, createPhysicsWorld, spawnCircle, step, stepN } from '../src/index.js'
import { integratePositions } from '../systems/integrate-positions.js'
import { integrateVelocities } from '../systems/integrate-velocities.js'

function world60() {
  const world = createPhysicsWorld({ dt: 1 / 60 })
  attachPipeline(world, [integrateVelocities, integratePositions])
  spawnCircle(world, { x: 0, y: 0, radius: 0.1 })
  return world
}

describe('fixed step and browser accumulator', () => {
  it('step advances exactly dt', () => {
    const world = world60()
    step(world)
    expect(world.time).toBe(1 / 60)
    expect(world.stepCount).toBe(1)
  })

  it('accumulates variable frames into whole steps and exposes alpha', () => {
    const loop = createLoop(world60())
    expect(loop.advance(0.01)).toBe(0)
    expect(loop.alpha).toBeCloseTo(0.6, 12)
    expect(loop.advance(0.01)).toBe(1) // 0.02 s accumulated ≥ 1/60
    expect(loop.alpha).toBeCloseTo((0.02 - 1 / 60) * 60, 9)
    let steps = 0
    for (let i = 0; i < 600; i++) steps += loop.advance(1 / 120)
    expect(steps).toBe(300) // 5 s of frames = 300 steps, none lost or invented
  })

  it('clamps a long stall (no spiral of death)', () => {
    const loop = createLoop(world60())
    expect(loop.advance(10)).toBe(15) // clamped to 0.25 s = 15 steps
  })

  it('pause stops the clock, single step advances exactly dt, time scale slows it', () => {
    const loop = createLoop(world60())
    loop.paused = true
    expect(loop.advance(1)).toBe(0)
    expect(loop.world.time).toBe(0)
    loop.singleStep()
    expect(loop.world.time).toBe(1 / 60)
    loop.paused = false
    loop.timeScale = 0.5
    let n = 0
    for (let i = 0; i < 120; i++) n += loop.advance(1 / 60)
    expect(n).toBe(60)
  })

  it('renders interpolate from the stored previous pose', () => {
    const world = world60()
    step(world)
    const { Position, PrevPosition } = world.components
    const e = world.q.bodies.dense[0]
    const y0 = PrevPosition.y[e]
    step(world)
    expect(PrevPosition.y[e]).toBeGreaterThan(y0)
    expect(Position.y[e]).toBeGreaterThan(PrevPosition.y[e])
  })

  describe('frame budget (an injected clock: each step "costs" costMs of wall time)', () => {
    /**
     * A loop whose clock reads the world's step count times `costMs`: time passes only while
     * stepping, as when the physics dominates the frame. No real timing.
     * @param {number} costMs @param {{ budgetMs?: number }} [opts]
     */
    function costly(costMs, opts = {}) {
      const world = world60()
      world.components.Velocity.x[world.q.bodies.dense[0]] = 1
      const loop = createLoop(world, { ...opts, now: () => world.stepCount * costMs })
      return { world, loop }
    }

    it('a step dearer than the budget: one step per frame, the rest of the frame dropped', () => {
      const { loop } = costly(40)
      // a 0.25 s frame would be 15 steps (600 ms of stepping): the default budget (12 ms) allows one
      expect(loop.advance(0.25)).toBe(1)
      expect(loop.accumulator).toBe(0)
      expect(loop.lastDropped).toBeCloseTo(0.25 - 1 / 60, 12)
      expect(loop.lastStepMs).toBe(40)
      // every frame moves the simulation by at least one step, never more than the budget allows
      for (let i = 0; i < 10; i++) expect(loop.advance(0.05)).toBe(1)
      expect(loop.world.stepCount).toBe(11)
      expect(loop.dropped).toBeCloseTo(0.25 - 1 / 60 + 10 * (0.05 - 1 / 60), 9)
    })

    it('stops starting steps once budgetMs of stepping has passed', () => {
      const { loop } = costly(5, { budgetMs: 12 })
      // 5, 10, 15 ms: the third step starts at 10 ms (< 12) and is the last
      expect(loop.advance(0.25)).toBe(3)
      expect(loop.lastDropped).toBeCloseTo(0.25 - 3 / 60, 12)
    })

    it('a cheap frame after dear ones runs in real time again (dropped time is not owed)', () => {
      const { world, loop } = costly(40)
      loop.advance(0.25)
      loop.advance(0.25)
      const n = world.stepCount
      // the clock now stands still (cheap steps): 1/60 s frames are one step each, no catch-up
      const cheap = createLoop(world, { now: () => 0 })
      let steps = 0
      for (let i = 0; i < 60; i++) steps += cheap.advance(1 / 60 + 1e-9)
      expect(steps).toBe(60)
      expect(world.stepCount).toBe(n + 60)
      expect(cheap.dropped).toBe(0)
    })

    it('a capped run is the same fixed steps: state equals stepN with as many steps, dt unchanged', () => {
      const { world, loop } = costly(9, { budgetMs: 20 })
      const frames = [0.25, 0.016, 0.1, 0.033, 0.2, 0.05, 0.016, 0.16]
      for (const f of frames) loop.advance(f)
      expect(world.settings.dt).toBe(1 / 60)
      const ref = world60()
      ref.components.Velocity.x[ref.q.bodies.dense[0]] = 1
      stepN(ref, world.stepCount)
      const e = world.q.bodies.dense[0]
      expect(world.time).toBe(ref.time)
      expect(world.components.Position.x[e]).toBe(ref.components.Position.x[e])
      expect(world.components.Position.y[e]).toBe(ref.components.Position.y[e])
    })

    it('in real time (cheap steps) nothing is dropped', () => {
      const { loop } = costly(0.5)
      for (let i = 0; i < 120; i++) loop.advance(1 / 60 + 1e-9)
      expect(loop.dropped).toBe(0)
      expect(loop.world.stepCount).toBe(120)
    })

    it('rejects a budget that is not a positive number and a clock that is not a function', () => {
      const world = world60()
      expect(() => createLoop(world, { budgetMs: 0 })).toThrow(/createLoop: budgetMs must be > 0, got 0/)
      expect(() => createLoop(world, { now: /** @type {any} */ (5) })).toThrow(
        /createLoop: options.now must be a function/,
      )
    })
  })
})
