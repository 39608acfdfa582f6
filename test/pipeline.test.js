import { describe, expect, it } from 'vitest'
import {
  Phase,
  Stage,
  attachPipeline,
  buildPipeline,
  createPhysicsWorld,
  defineScene,
  defineSystem,
  loadScene,
  step,
} from '../src/index.js'

/**
 * A system that appends its name to world.resources.log when it runs.
 * @param {string} name
 * @param {string} phase
 * @param {Partial<import('../src/pipeline.js').SystemSpec>} [extra]
 */
const logger = (name, phase, extra = {}) =>
  defineSystem({
    name,
    phase,
    ...extra,
    run(world) {
      const R = /** @type {{ log?: string[] }} */ (world.resources)
      R.log ??= []
      R.log.push(name)
    },
  })

describe('pipeline', () => {
  it('orders by phase, then substep stage, then list order; substeps repeat', () => {
    const world = createPhysicsWorld({ substeps: 2 })
    const systems = [
      logger('events', Phase.Events),
      logger('relax', Phase.Substep, { stage: Stage.Relax }),
      logger('ipos', Phase.Substep, { stage: Stage.IntegratePositions }),
      logger('ivel', Phase.Substep, { stage: Stage.IntegrateVelocities }),
      logger('post', Phase.PostSolve),
      logger('detect', Phase.Detect),
      logger('forces', Phase.Forces),
      logger('input', Phase.Input),
      logger('render', Phase.Render),
    ]
    attachPipeline(world, systems)
    step(world)
    expect(world.resources.log).toEqual([
      'input',
      'forces',
      'detect',
      'ivel',
      'ipos',
      'relax',
      'ivel',
      'ipos',
      'relax',
      'post',
      'events',
    ])
  })

  it('a system with several stages runs each at its place', () => {
    const world = createPhysicsWorld({ substeps: 1 })
    const multi = defineSystem({
      name: 'solver',
      phase: Phase.Substep,
      stages: {
        warmStart: (w) => /** @type {string[]} */ (w.resources.log).push('warm'),
        solve: (w) => /** @type {string[]} */ (w.resources.log).push('solve'),
        relax: (w) => /** @type {string[]} */ (w.resources.log).push('relax'),
      },
    })
    world.resources.log = []
    attachPipeline(world, [multi, logger('ipos', Phase.Substep, { stage: Stage.IntegratePositions })])
    step(world)
    expect(world.resources.log).toEqual(['warm', 'solve', 'ipos', 'relax'])
  })

  it('a missing prerequisite fails at load time, naming both systems', () => {
    const solver = logger('solveContacts', Phase.Substep, { requires: ['contacts'] })
    expect(() => buildPipeline([solver])).toThrow(
      "buildPipeline: system 'solveContacts' requires 'contacts', which no listed system provides",
    )
    const detect = logger('detectContacts', Phase.Detect, { provides: ['contacts'] })
    expect(() => buildPipeline([detect, solver])).not.toThrow()
    const scene = defineScene({ id: 'broken', title: 'Broken', systems: [solver], setup() {} })
    expect(() => loadScene(scene)).toThrow(/requires 'contacts'/)
  })

  it('a system not listed by the scene never runs', () => {
    let ran = 0
    const unlisted = defineSystem({ name: 'unlisted', phase: Phase.Forces, run: () => ran++ })
    const listed = logger('listed', Phase.Forces)
    const scene = defineScene({ id: 'only-listed', title: 'x', systems: [listed], setup() {} })
    const world = loadScene(scene)
    for (let i = 0; i < 10; i++) step(world)
    expect(ran).toBe(0)
    expect(/** @type {string[]} */ (world.resources.log).length).toBe(10)
    void unlisted
  })

  it('rejects malformed systems clearly', () => {
    expect(() => defineSystem(/** @type {any} */ ({ name: 'x', phase: 'later', run() {} }))).toThrow(
      "defineSystem(x): phase must be one of input, forces, detect, substep, postSolve, events, render, got 'later'",
    )
    expect(() => defineSystem(/** @type {any} */ ({ name: 'x', phase: Phase.Forces }))).toThrow(
      'defineSystem(x): run must be a function',
    )
    const a = logger('dup', Phase.Forces)
    expect(() => buildPipeline([a, a])).toThrow("buildPipeline: system 'dup' is listed twice")
    expect(() => buildPipeline(/** @type {any} */ ([{ name: 'fake' }]))).toThrow(
      'systems[0] is not a system made by defineSystem',
    )
  })

  it('a state declaration must be { save, load } (systems and scenes), named in the error', () => {
    const base = { name: 'keeper', phase: Phase.Events, run() {} }
    expect(() => defineSystem(/** @type {any} */ ({ ...base, state: { save() {} } }))).toThrow(
      /defineSystem\(keeper\): state must be \{ save\(world\), load\(world, data, ctx\) \}/,
    )
    expect(() => defineSystem(/** @type {any} */ ({ ...base, state: null }))).toThrow(
      /defineSystem\(keeper\): state must be/,
    )
    expect(defineSystem({ ...base, state: { save: () => null, load() {} } }).state).toBeDefined()
    const scene = { id: 'kept', title: 'k', systems: [logger('s', Phase.Forces)], setup() {} }
    expect(() => defineScene(/** @type {any} */ ({ ...scene, state: { load() {} } }))).toThrow(
      /defineScene\(kept\): state must be \{ save\(world\), load\(world, data, ctx\) \}/,
    )
  })

  it('stepping without a pipeline is an error', () => {
    expect(() => step(createPhysicsWorld())).toThrow(/no pipeline/)
  })
})
