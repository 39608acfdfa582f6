import { afterEach, describe, expect, it, vi } from 'vitest'
import {
  applyImpulse,
  attachPipeline,
  createPhysicsWorld,
  loadScene,
  spawnBox,
  step,
  stepN,
} from '../src/index.js'
import { PROFILE_STAGES, worldCounters } from '../src/profile.js'
import { rigidBodySystems } from '../systems/index.js'
import pyramid from '../scenes/pyramid.js'

/**
 * A fake clock in place of performance.now: every read is 1 ms after the one before, so a task's
 * time is exactly one tick and the test times nothing.
 */
function tickingClock() {
  let t = 0
  return vi.spyOn(performance, 'now').mockImplementation(() => ++t)
}

afterEach(() => vi.restoreAllMocks())

describe('settings.profile: the step by stage (world.stepProfile)', () => {
  it('with the profile on, every stage has a time ≥ 0 and their sum is within the step', () => {
    const world = loadScene(pyramid, { params: { base: 8 }, settings: { profile: true } })
    for (let i = 0; i < 30; i++) {
      step(world)
      const sp = world.stepProfile
      let sum = 0
      for (const s of PROFILE_STAGES) {
        const ms = sp.stages[s]
        expect(ms, s).toBeGreaterThanOrEqual(0)
        expect(Number.isFinite(ms), s).toBe(true)
        sum += ms
      }
      expect(sp.total).toBeGreaterThan(0)
      expect(sum).toBeLessThanOrEqual(sp.total)
      expect(sp.step).toBe(world.stepCount)
      // the stages add up exactly what the per-task profile holds
      const tasks = Object.values(world.profile).reduce((a, b) => a + b, 0)
      expect(sum).toBeCloseTo(tasks, 9)
    }
  })

  it('each task is counted in its stage: relax, integrate and the others, substeps included', () => {
    const world = loadScene(pyramid, { params: { base: 4 }, settings: { profile: true, substeps: 4 } })
    tickingClock()
    step(world)
    const st = world.stepProfile.stages
    // rigidBodySystems: detectContacts; solveContacts and solveJoints relax, 4 substeps each;
    // integrateVelocities' two halves, the joints' finish and integratePositions, 4 substeps
    expect(st.detect).toBe(1)
    expect(st.relax).toBe(2 * 4)
    expect(st.solve).toBe(2 * 4)
    expect(st.warmStart).toBe(2 * 4)
    expect(st.integrate).toBe(4 * 4)
    expect(st.prepare).toBe(3) // integrateVelocities, solveContacts, solveJoints
    expect(st.restitution).toBe(1)
    expect(st.store).toBe(2)
    expect(st.sleep).toBe(1) // updateSleep
    expect(st.postSolve).toBe(1) // clampChainCrossings
    expect(st.input).toBe(1) // dragPointer
    expect(st.events).toBe(0)
    // two clock reads a task, plus the step's own two
    const tasks = Object.values(st).reduce((a, b) => a + b, 0)
    expect(world.stepProfile.total).toBeGreaterThan(tasks)
  })

  it('with the profile off nothing is recorded and no clock is read', () => {
    const world = loadScene(pyramid, { params: { base: 8 } })
    const now = tickingClock()
    stepN(world, 20)
    expect(now).not.toHaveBeenCalled()
    expect(world.profile).toEqual({})
    expect(world.stepProfile.total).toBe(0)
    expect(world.stepProfile.step).toBe(0)
    for (const s of PROFILE_STAGES) expect(world.stepProfile.stages[s]).toBe(0)
    // turned on for a running world, the next step is timed; off again, the clock is left alone
    world.settings.profile = true
    step(world)
    expect(world.stepProfile.step).toBe(21)
    const calls = now.mock.calls.length
    world.settings.profile = false
    stepN(world, 5)
    expect(now.mock.calls.length).toBe(calls)
    expect(world.stepProfile.step).toBe(21)
  })
})

describe('worldCounters', () => {
  /** two stacks of boxes on the ground, 6 m apart: two islands */
  function twoStacks() {
    const world = createPhysicsWorld()
    attachPipeline(world, rigidBodySystems)
    spawnBox(world, { x: 0, y: 1, width: 40, height: 2, type: 'static' })
    /** @type {number[]} */
    const left = []
    for (let i = 0; i < 3; i++) {
      left.push(spawnBox(world, { x: -3, y: -0.5 - i, width: 1, height: 1 }))
      spawnBox(world, { x: 3, y: -0.5 - i, width: 1, height: 1 })
    }
    return { world, left }
  }

  it('counts bodies, contacts and islands awake and asleep', () => {
    const { world, left } = twoStacks()
    step(world)
    let c = worldCounters(world)
    expect(c).toMatchObject({
      awakeBodies: 6,
      sleepingBodies: 0,
      staticBodies: 1,
      kinematicBodies: 0,
      joints: 0,
    })
    expect(c.awakeIslands).toBe(2)
    expect(c.sleepingIslands).toBe(0)
    // every box rests on the one below or the ground: at least 6 touching manifolds
    expect(c.touchingContacts).toBeGreaterThanOrEqual(6)
    for (let i = 0; i < 600 && worldCounters(world).sleepingBodies < 6; i++) step(world)
    // the contacts are sorted at detection: the step after the islands fell asleep solves none
    step(world)
    c = worldCounters(world)
    expect(c).toMatchObject({
      awakeBodies: 0,
      sleepingBodies: 6,
      awakeIslands: 0,
      sleepingIslands: 2,
      awakeContacts: 0,
    })
    expect(c.sleepingContacts).toBeGreaterThanOrEqual(6)
    // a push wakes the left stack only
    applyImpulse(world, left[2], 0.01, 0)
    step(world)
    c = worldCounters(world)
    expect(c).toMatchObject({ awakeBodies: 3, sleepingBodies: 3, awakeIslands: 1, sleepingIslands: 1 })
    expect(c.awakeContacts).toBeGreaterThanOrEqual(3)
  })

  it('islands are null where nothing finds them (sleeping off)', () => {
    const { world } = twoStacks()
    world.settings.enableSleep = false
    step(world)
    expect(worldCounters(world)).toMatchObject({ awakeBodies: 6, awakeIslands: null, sleepingIslands: null })
  })
})
