// A moving kinematic body's displacement within the step (world.solverBodies, which the contact
// and joint solvers measure separations from) starts at zero every step, like a dynamic body's.
// It used to be reset for awake dynamic bodies only, so it grew step after step on kinematic ones.
import { describe, expect, it } from 'vitest'
import {
  attachPipeline,
  createPhysicsWorld,
  moveKinematic,
  spawnBox,
  spawnDistanceJoint,
  step,
  stepN,
} from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'

/** @param {Partial<import('../src/settings.js').WorldSettings>} [s] */
function world(s = {}) {
  const w = createPhysicsWorld({ dt: 1 / 60, substeps: 4, ...s })
  attachPipeline(w, rigidBodySystems)
  return w
}

describe('kinematic bodies in the solver', () => {
  it('a box riding a lift that rises at 1 m/s for 4 s stays on it (it sank 17 cm into it before)', () => {
    const w = world()
    const lift = spawnBox(w, { x: 0, y: 0, width: 2, height: 0.5, type: 'kinematic' })
    const box = spawnBox(w, { x: 0, y: -0.75, width: 1, height: 1 })
    stepN(w, 30)
    const P = w.components.Position
    let worst = 0
    for (let i = 1; i <= 240; i++) {
      moveKinematic(w, lift, 0, -i / 60)
      step(w)
      worst = Math.max(worst, Math.abs(P.y[lift] - P.y[box] - 0.75))
    }
    // resting contact: the box's bottom within the linear slop (5 mm) of the lift's top
    expect(worst).toBeLessThan(0.005)
  })

  it('a rod to a kinematic hand moving at 2 m/s tows its box at 2 m/s, and wakes it when asleep', () => {
    const w = world({ gravity: { x: 0, y: 0 } })
    const box = spawnBox(w, { x: 0, y: 0, width: 1, height: 1, mass: 2 })
    const hand = spawnBox(w, { x: 2, y: 0, width: 0.2, height: 0.2, type: 'kinematic' })
    spawnDistanceJoint(w, { a: hand, b: box })
    stepN(w, 60) // at rest: the box falls asleep
    expect(w.q.sleeping.has(box)).toBe(true)
    const P = w.components.Position
    for (let i = 1; i <= 120; i++) {
      moveKinematic(w, hand, 2 + (2 * i) / 60, 0)
      step(w)
    }
    expect(w.q.sleeping.has(box)).toBe(false)
    // the rod keeps 2 m (it pulled the box ahead at twice the hand's speed before)
    expect(P.x[hand] - P.x[box]).toBeCloseTo(2, 2)
    expect(w.components.Velocity.x[box]).toBeCloseTo(2, 3)
  })
})
