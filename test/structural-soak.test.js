// A long window of churn, as a game makes it: 30 s of a 400-disc rain in which a preSolve hook
// removes one disc it sees touching another every 7th step, an event consumer removes what its begin
// events name, and an Input system respawns discs at the top; sleeping on and off, with a
// snapshot restored in the middle. The world's invariants are checked after every step
// (test/helpers/invariants.js), and nothing may escape, go non-finite or gain speed without bound.
import { describe, expect, it } from 'vitest'
import {
  attachPipeline,
  createPhysicsWorld,
  createRng,
  defineSystem,
  Phase,
  removeBody,
  restore,
  snapshot,
  spawnBox,
  spawnCircle,
  step,
} from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'
import { checkWorldInvariants } from './helpers/invariants.js'

/** @param {boolean} sleep */
function soak(sleep) {
  const rng = createRng(11)
  let removedByHook = 0,
    removedByLoop = 0,
    spawned = 0
  /** @type {Set<number>} */
  const discs = new Set()
  let ground = 0
  let hookStep = -1
  const hook = defineSystem({
    name: 'churnHook',
    phase: Phase.Forces,
    hooks: {
      preSolve(w, a, b) {
        // every 7th step, one disc resting on another disc goes (queued to the step's end)
        if (w.stepCount % 7 === 0 && w.stepCount !== hookStep && discs.has(a) && discs.has(b)) {
          hookStep = w.stepCount
          removeBody(w, a)
          discs.delete(a)
          removedByHook++
        }
        return true
      },
    },
    run() {},
  })
  const respawn = defineSystem({
    name: 'churnRespawn',
    phase: Phase.Input,
    run(w) {
      while (discs.size < 400) {
        discs.add(
          spawnCircle(w, { x: rng.range(-9, 9), y: rng.range(-25, -15), radius: rng.range(0.2, 0.35) }),
        )
        spawned++
      }
    },
  })
  const systems = [respawn, hook, ...rigidBodySystems]
  let world = createPhysicsWorld({ capacity: 2048, enableSleep: sleep })
  attachPipeline(world, systems)
  ground = spawnBox(world, { x: 0, y: 1, width: 22, height: 1, type: 'static' })
  spawnBox(world, { x: -10.5, y: -29, width: 1, height: 60, type: 'static' })
  spawnBox(world, { x: 10.5, y: -29, width: 1, height: 60, type: 'static' })
  for (let s = 0; s < 1800; s++) {
    if (s === 900) world = restore(JSON.parse(JSON.stringify(snapshot(world))), { systems })
    step(world)
    checkWorldInvariants(world)
    // the event consumer: every 13th step, the first disc a begin event names against the ground
    if (s % 13 === 0) {
      const l = world.events.begin
      for (let k = 0; k < l.count; k++) {
        const other = l.a[k] === ground ? l.b[k] : l.b[k] === ground ? l.a[k] : 0
        if (other && discs.has(other)) {
          removeBody(world, other)
          discs.delete(other)
          removedByLoop++
          break
        }
      }
    }
  }
  const P = world.components.Position,
    V = world.components.Velocity
  let fastest = 0
  for (const e of discs) {
    expect(Number.isFinite(P.x[e] + P.y[e] + V.x[e] + V.y[e])).toBe(true)
    expect(Math.abs(P.x[e])).toBeLessThan(10.5) // between the walls
    expect(P.y[e]).toBeLessThan(1) // above the ground
    fastest = Math.max(fastest, Math.hypot(V.x[e], V.y[e]))
  }
  // the discs named in the game's set are exactly the live dynamic bodies
  expect(world.q.dynamic.dense.length).toBe(discs.size)
  return {
    removedByHook,
    removedByLoop,
    spawned,
    fastest,
    asleep: world.q.sleeping.dense.length,
    left: discs.size,
  }
}

describe('30 s of churn: removal from a hook and an event loop, respawn from a system, a restore halfway', () => {
  for (const sleep of [true, false]) {
    it(`sleeping ${sleep ? 'on' : 'off'}`, () => {
      const r = soak(sleep)
      // the churn happened (positive controls), and the pile never erupted
      expect(r.removedByHook).toBeGreaterThan(200) // one in 7 of 1800 steps at most: 257
      expect(r.removedByLoop).toBeGreaterThan(5)
      // every disc spawned is either removed or still there (the last step's removals are not
      // respawned yet)
      expect(r.spawned).toBe(r.left + r.removedByHook + r.removedByLoop)
      expect(r.left).toBeGreaterThan(397)
      expect(r.fastest).toBeLessThan(30) // a disc falls in from 25 m at most ≈ 23 m/s
      if (!sleep) expect(r.asleep).toBe(0)
    }, 120_000)
  }
})
