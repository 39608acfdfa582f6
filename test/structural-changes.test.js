// Structural changes (removing and spawning bodies, removing joints and shapes, changing a body's
// type) made from inside a step (a preSolve hook, a system, another body's removal hook) or from
// an event loop between steps. The world must come out of every step whole: events of the step
// stay valid while a consumer removes bodies, and no contact, event, joint or sleeping island
// names a dead body (docs/architecture.md, "Structural changes").
import { describe, expect, it } from 'vitest'
import {
  attachPipeline,
  contactsOf,
  createPhysicsWorld,
  defineSystem,
  isAlive,
  Phase,
  removeBody,
  restore,
  snapshot,
  spawnBox,
  spawnCircle,
  spawnRevoluteJoint,
  step,
} from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'
import { checkWorldInvariants } from './helpers/invariants.js'

/**
 * A ball resting on `n` static pads in a row: every pad touches it, so the step in which it lands
 * raises one begin event per pad, each with the normal from the ball towards the pad (+y, down).
 * @param {import('../src/pipeline.js').System[]} [extra]
 */
function ballOnPads(extra = []) {
  const world = createPhysicsWorld({ capacity: 512, gravity: { x: 0, y: 0 } })
  attachPipeline(world, [...extra, ...rigidBodySystems])
  // three pads: left, centre (the ball lands on it) and right, all meeting the wide box
  const box = spawnBox(world, { x: 0, y: 0, width: 3, height: 0.5, vy: 2 })
  const pads = [-1, 0, 1].map((x) => spawnBox(world, { x, y: 0.5, width: 0.9, height: 0.5, type: 'static' }))
  return { world, box, pads }
}

describe('events stay valid while a consumer removes bodies (defect 1)', () => {
  it('removing the other body inside a loop over contactsOf leaves the next records (normal, other) as the step made them', () => {
    // three static pads under a falling wide box, all three touched in one step; the consumer
    // removes each pad as it reads it, then asks again for the box's begin events
    const { world, box, pads } = ballOnPads()
    let seen = 0
    for (let i = 0; i < 60 && seen === 0; i++) {
      step(world)
      const first = contactsOf(world, box, 'begin').map((c) => ({ ...c }))
      if (first.length < 3) continue
      seen = first.length
      for (let k = 0; k < first.length; k++) {
        // read again after every removal: the step's events must not have changed
        const again = contactsOf(world, box, 'begin')
        expect(again.length).toBe(first.length)
        for (let j = k; j < first.length; j++) {
          expect(again[j].other).toBe(first[j].other)
          expect(again[j].nx).toBe(first[j].nx)
          expect(again[j].ny).toBe(first[j].ny)
          expect(again[j].ny).toBeCloseTo(1, 9) // the pads are below the box (+y is down)
          expect(again[j].impulse).toBe(first[j].impulse)
        }
        removeBody(world, first[k].other)
        // an event's manifold index is either still the pair's manifold or −1 (its pair is gone)
        for (const c of contactsOf(world, box, 'begin')) {
          if (c.manifold < 0) continue
          const C = world.contacts
          expect([C.bodyA[c.manifold], C.bodyB[c.manifold]].sort()).toEqual([box, c.other].sort())
        }
      }
    }
    expect(seen).toBe(3)
    for (const p of pads) expect(isAlive(world, p)).toBe(false)
    step(world)
    checkWorldInvariants(world)
  })
})

describe('removal from inside a step is applied at the end of the step (defect 2)', () => {
  it('a preSolve hook that removes bodies from a settled pile leaves no dead id in the contacts; snapshot and restore work', () => {
    // on edc9daa the removal compacted the contact store while the narrow phase was filling it:
    // dead ids stayed in world.contacts and restore threw "entity 2 is not alive"
    const doomed = new Set()
    const hook = defineSystem({
      name: 'removeOnContact',
      phase: Phase.Forces,
      hooks: {
        preSolve(w, a, b) {
          for (const e of [a, b])
            if (doomed.has(e)) {
              removeBody(w, e)
              doomed.delete(e)
            }
          return true
        },
      },
      run() {},
    })
    const systems = [hook, ...rigidBodySystems]
    const world = createPhysicsWorld({ capacity: 512 })
    attachPipeline(world, systems)
    spawnBox(world, { x: 0, y: 5, width: 20, height: 1, type: 'static' })
    const boxes = []
    for (let i = 0; i < 6; i++)
      for (let j = 0; j < 6; j++) boxes.push(spawnBox(world, { x: -3 + i, y: 4 - j, width: 1, height: 1 }))
    for (let s = 0; s < 120; s++) {
      step(world)
      if (s === 60) for (const e of boxes.slice(0, 8)) doomed.add(e)
      checkWorldInvariants(world)
    }
    expect(doomed.size).toBe(0)
    for (const e of boxes.slice(0, 8)) expect(isAlive(world, e)).toBe(false)
    const back = restore(JSON.parse(JSON.stringify(snapshot(world))), { systems })
    for (let s = 0; s < 10; s++) {
      step(back)
      checkWorldInvariants(back)
    }
  })

  it('a body removed from a preSolve hook takes part in the rest of its step, and is gone before the Events phase', () => {
    let victim = 0
    let aliveInPostSolve = 0,
      aliveInEvents = 0
    const hook = defineSystem({
      name: 'removeInPreSolve',
      phase: Phase.Forces,
      hooks: {
        preSolve(w, a, b) {
          if ((a === victim || b === victim) && isAlive(w, victim)) removeBody(w, victim)
          return true
        },
      },
      run() {},
    })
    const late = defineSystem({
      name: 'probeLate',
      phase: Phase.PostSolve,
      run(w) {
        if (victim && isAlive(w, victim)) aliveInPostSolve++
      },
    })
    const events = defineSystem({
      name: 'probeEvents',
      phase: Phase.Events,
      run(w) {
        if (victim && isAlive(w, victim)) aliveInEvents++
      },
    })
    const world = createPhysicsWorld({ capacity: 64 })
    attachPipeline(world, [hook, ...rigidBodySystems, late, events])
    spawnBox(world, { x: 0, y: 1, width: 4, height: 0.5, type: 'static' })
    victim = spawnCircle(world, { x: 0, y: 0.5, radius: 0.26 })
    let steps = 0
    while (isAlive(world, victim) && steps < 60) {
      step(world)
      steps++
    }
    expect(steps).toBeLessThan(60)
    expect(aliveInPostSolve).toBe(steps) // alive through the whole step it was removed in
    expect(aliveInEvents).toBe(steps - 1) // and gone when the Events phase runs
    // that step's events do not name it (its touch began and ended within the step)
    for (let k = 0; k < world.events.begin.count; k++) {
      expect(world.events.begin.a[k]).not.toBe(victim)
      expect(world.events.begin.b[k]).not.toBe(victim)
    }
    step(world)
    expect(world.events.end.count).toBe(0)
    checkWorldInvariants(world)
  })

  it('a system in the Input phase (a level restart) removes at once, as between steps', () => {
    let target = 0
    let spawned = 0
    const restart = defineSystem({
      name: 'restartLevel',
      phase: Phase.Input,
      run(w) {
        if (w.stepCount !== 5) return
        removeBody(w, target)
        spawned = spawnCircle(w, { x: 0, y: 0, radius: 0.5 })
      },
    })
    const world = createPhysicsWorld({ capacity: 64 })
    attachPipeline(world, [restart, ...rigidBodySystems])
    target = spawnCircle(world, { x: 0, y: 0, radius: 0.5 })
    for (let i = 0; i < 10; i++) step(world)
    // the id was free again for the new body: the old one did not overlap it for a step
    expect(spawned).toBe(target)
    checkWorldInvariants(world)
  })

  it('removing the same body twice in one step removes it once; removing a dead id still throws', () => {
    const world = createPhysicsWorld({ capacity: 64 })
    let target = 0
    const twice = defineSystem({
      name: 'twice',
      phase: Phase.PostSolve,
      run(w) {
        if (target && isAlive(w, target)) {
          removeBody(w, target)
          removeBody(w, target)
        }
      },
    })
    attachPipeline(world, [twice, ...rigidBodySystems])
    target = spawnCircle(world, { x: 0, y: 0, radius: 0.5 })
    const other = spawnCircle(world, { x: 3, y: 0, radius: 0.5 })
    step(world)
    expect(isAlive(world, target)).toBe(false)
    expect(isAlive(world, other)).toBe(true)
    expect(() => removeBody(world, target)).toThrow(/removeBody/)
  })

  it('a jointed body removed from a hook takes its joint with it at the end of the step', () => {
    const world = createPhysicsWorld({ capacity: 64 })
    let victim = 0
    const sys = defineSystem({
      name: 'cut',
      phase: Phase.PostSolve,
      run(w) {
        if (victim && isAlive(w, victim) && w.stepCount === 10) removeBody(w, victim)
      },
    })
    attachPipeline(world, [...rigidBodySystems, sys])
    const anchor = spawnBox(world, { x: 0, y: 0, width: 0.2, height: 0.2, type: 'static' })
    victim = spawnCircle(world, { x: 1, y: 0, radius: 0.2 })
    const j = spawnRevoluteJoint(world, { a: anchor, b: victim, x: 0, y: 0 })
    for (let i = 0; i < 30; i++) {
      step(world)
      checkWorldInvariants(world)
    }
    expect(isAlive(world, victim)).toBe(false)
    expect(isAlive(world, j)).toBe(false)
  })
})
