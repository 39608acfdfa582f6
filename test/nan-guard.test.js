import { describe, expect, it } from 'vitest'
import {
  attachPipeline,
  createPhysicsWorld,
  defineSystem,
  Phase,
  spawnBox,
  spawnCircle,
  spawnDistanceJoint,
  spawnRevoluteJoint,
  step,
} from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'
import { integratePositions } from '../systems/integrate-positions.js'
import { integrateVelocities } from '../systems/integrate-velocities.js'

describe('NaN guard', () => {
  it('a NaN produced during a step is caught and reported with entity, field and step', () => {
    const world = createPhysicsWorld()
    const poison = defineSystem({
      name: 'poison',
      phase: Phase.Forces,
      run(w) {
        if (w.stepCount === 3)
          w.components.Velocity.x[/** @type {number} */ (w.resources.victim)] = Number.NaN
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

describe('NaN blame (issue 10, item 10)', () => {
  /**
   * A static ground and a dynamic anchor body spawned first (lower ids), a victim pinned to
   * both: a NaN on the victim reaches them through the joints within the substep (0·NaN = NaN
   * even for the static body), so "the first non-finite id" names the ground.
   * @param {(w: import('../src/world.js').PhysicsWorld, victim: number) => void} poison
   */
  const run = (poison) => {
    const world = createPhysicsWorld({ capacity: 32 })
    const sys = defineSystem({
      name: 'poison',
      phase: Phase.Forces,
      run(w) {
        if (w.stepCount === 2) poison(w, /** @type {number} */ (w.resources.victim))
      },
    })
    attachPipeline(world, [sys, ...rigidBodySystems])
    const ground = spawnBox(world, { x: 0, y: 1, width: 10, height: 1, type: 'static' })
    const anchor = spawnCircle(world, { x: 3, y: -2, radius: 0.2 })
    const victim = spawnCircle(world, { x: 0, y: -2, radius: 0.2 })
    world.resources.victim = victim
    spawnRevoluteJoint(world, { a: ground, b: victim, x: 0, y: -1 })
    spawnDistanceJoint(world, { a: anchor, b: victim })
    step(world)
    step(world)
    let message = ''
    try {
      step(world)
    } catch (err) {
      message = String(/** @type {Error} */ (err).message)
    }
    const P = world.components.Velocity.x
    return {
      world,
      ground,
      anchor,
      victim,
      message,
      infected: [ground, anchor].filter((e) => !Number.isFinite(P[e])),
    }
  }

  it('a NaN force on a body jointed to the ground blames that body, not the ground', () => {
    const r = run((w, v) => {
      w.components.Force.x[v] = Number.NaN // written directly, as a buggy forces system would
    })
    expect(r.infected.length).toBeGreaterThan(0) // the NaN did spread to a lower id
    expect(r.message).toMatch(new RegExp(`on entity ${r.victim} after step 3`))
    expect(r.world.failedEntity).toBe(r.victim)
    expect(r.message).toMatch(new RegExp(`the cause: non-finite Force\\.x = NaN on entity ${r.victim}`))
  })

  it('a NaN velocity written before detection blames that body', () => {
    const r = run((w, v) => {
      w.components.Velocity.y[v] = Number.NaN
    })
    expect(r.infected.length).toBeGreaterThan(0)
    expect(r.world.failedEntity).toBe(r.victim)
    expect(r.message).toMatch(
      new RegExp(`first appeared in Velocity\\.y = NaN on entity ${r.victim} before detection`),
    )
  })
})
