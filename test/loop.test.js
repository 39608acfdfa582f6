import { describe, expect, it } from 'vitest'
import { attachPipeline, createLoop, createPhysicsWorld, spawnCircle, step } from '../src/index.js'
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
})
