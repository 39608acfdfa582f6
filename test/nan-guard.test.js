import { describe, expect, it } from 'vitest'
import { attachPipeline, createPhysicsWorld, defineSystem, Phase, spawnCircle, step } from '../src/index.js'
import { integratePositions } from '../systems/integrate-positions.js'
import { integrateVelocities } from '../systems/integrate-velocities.js'

describe('NaN guard', () => {
  it('a NaN produced during a step is caught and reported with entity, field and step', () => {
    const world = createPhysicsWorld()
    const poison = defineSystem({
      name: 'poison',
      phase: Phase.Forces,
      run(w) {
        if (w.stepCount === 3) w.components.Velocity.x[w.resources.victim] = Number.NaN
      },
    })
    attachPipeline(world, [poison, integrateVelocities, integratePositions])
    spawnCircle(world, { x: 0, y: 0, radius: 0.1 })
    world.resources.victim = spawnCircle(world, { x: 1, y: 0, radius: 0.1 })
    step(world)
    step(world)
    step(world)
    expect(() => step(world)).toThrow(/step: non-finite Position\.x = NaN on entity 2 after step 4/)
    expect(world.failed).toBe(true)
  })
})
