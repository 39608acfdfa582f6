// A sleeping body struck by an awake one wakes, whatever detection judged about its reach: on
// edc9daa a ball falling beside the corner of a sleeping box got a speculative contact impulse
// (found from outside the ball's start-of-step motion, so detection did not wake the box) and the
// box was left asleep with a velocity, touching the awake ball (src/collision/events.js wakeStruck).
import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import { spawnBox, spawnCircle, step } from '../src/index.js'
import { checkWorldInvariants } from './helpers/invariants.js'
import { rigidWorld } from './helpers/rigid.js'

describe('a sleeping body struck by an awake one wakes', () => {
  it('balls dropped at any offset beside a sleeping row of boxes leave no sleeping body moving or touching an awake one', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -3, max: 3, noNaN: true }),
        fc.double({ min: 0.1, max: 0.3, noNaN: true }),
        fc.integer({ min: 20, max: 80 }),
        (x, r, height) => {
          const world = rigidWorld()
          spawnBox(world, { x: 0, y: 1, width: 12, height: 1, type: 'static' })
          for (let i = 0; i < 5; i++) spawnBox(world, { x: -2 + i, y: 0.05, width: 0.9, height: 0.9 })
          for (let s = 0; s < 120; s++) step(world)
          expect(world.q.sleeping.dense.length).toBe(5) // the row is asleep before the drop
          spawnCircle(world, { x, y: -height / 20, radius: r })
          for (let s = 0; s < 180; s++) {
            step(world)
            checkWorldInvariants(world)
          }
        },
      ),
      { numRuns: 40, seed: 53 },
    )
  })
})
