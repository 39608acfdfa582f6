import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import { isLocked } from '../src/structure.js'
import {
  addShape,
  attachPipeline,
  contactsOf,
  createPhysicsWorld,
  defineSystem,
  isAlive,
  Phase,
  removeBody,
  removeJoint,
  removeShape,
  restore,
  setBodyType,
  shapesOf,
  spawnCompound,
  spawnRevoluteJoint,
  teleport,
  snapshot,
  spawnBox,
  spawnCircle,
  spawnDistanceJoint,
  spawnMotorJoint,
  spawnPrismaticJoint,
  spawnRopeJoint,
  spawnWeldJoint,
  spawnWheelJoint,
  step,
} from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'
import { checkWorldInvariants } from './helpers/invariants.js'

/**
 * Random games that change the world's structure from every place a game can: a preSolve hook,
 * a system of each phase, a loop over the step's events between steps; with the world's
 * invariants (test/helpers/invariants.js) checked after every step, and a snapshot taken and
 * restored in the middle. Seeded, so a failure reproduces (fast-check prints the shrunk plan).
 *
 * A plan is a list of actions, each at a step; an action names where it runs and what it does.
 */

/**
 * Steps a plan runs: 3 s, so that the pile falls asleep (in about 1 s) and the later actions
 * change, remove, teleport and re-type bodies of sleeping islands too.
 */
const STEPS = 180

const WHERE = /** @type {const} */ ([
  'preSolve',
  'input',
  'detect',
  'postSolve',
  'events',
  'eventLoop',
  'jointBreak',
])
const WHAT = /** @type {const} */ ([
  'remove',
  'spawn',
  'removeJoint',
  'joint',
  'static',
  'dynamic',
  'removeOther',
  'addShape',
  'removeShape',
  'teleport',
])

/** @typedef {{ at: number, where: typeof WHERE[number], what: typeof WHAT[number], pick: number }} Action */

/** @type {fc.Arbitrary<Action>} */
const action = fc.record({
  at: fc.integer({ min: 0, max: STEPS - 1 }),
  where: fc.constantFrom(...WHERE),
  what: fc.constantFrom(...WHAT),
  pick: fc.nat({ max: 1000 }),
})

/**
 * Bodies and shapes removed by an Events-phase system in the step being played. The Events phase
 * runs unlocked, so a removal there is immediate and, by design, leaves the step's events as the
 * game is reading them (README, docs/architecture.md "Structural changes"): those events may
 * name them after the step, and only those.
 * @type {Set<number>}
 */
const removedInEvents = new Set()
/** where the action being run was planned ('' outside a system) */
let acting = ''

/** the static ground of the world being played (never made dynamic: the pile would fall away) */
let ground = 0

/**
 * @param {import('../src/world.js').PhysicsWorld} w @param {Action} a @param {number} [touched]
 *   a body the hook or event loop is looking at (0: none)
 */
function act(w, a, touched = 0) {
  const bodies = w.q.dynamic.dense
  const pickBody = () =>
    touched && isAlive(w, touched) && a.what !== 'removeOther' ? touched : bodies[a.pick % bodies.length]
  switch (a.what) {
    case 'remove':
    case 'removeOther': {
      if (bodies.length <= 2) return
      const e = pickBody()
      if (e && isAlive(w, e) && w.components.Shape.body[e] === e) {
        removeBody(w, e)
        if (acting === 'events') removedInEvents.add(e)
      }
      return
    }
    case 'spawn':
      spawnCircle(w, { x: ((a.pick % 9) - 4) * 0.7, y: -3 - (a.pick % 3), radius: 0.2 + (a.pick % 4) * 0.05 })
      return
    case 'removeJoint': {
      const joints = w.q.joints.dense
      if (joints.length > 0) removeJoint(w, joints[a.pick % joints.length])
      return
    }
    case 'joint': {
      if (bodies.length < 2) return
      const p = bodies[a.pick % bodies.length],
        q = bodies[(a.pick * 7 + 1) % bodies.length]
      if (p === q) return
      spawnAnyJoint(w, a.pick, p, q)
      return
    }
    case 'addShape': {
      const cs = w.q.compounds.dense
      if (cs.length === 0) return
      const e = cs[a.pick % cs.length]
      const part = { type: 'box', x: ((a.pick % 5) - 2) * 0.3, y: -0.3, width: 0.3, height: 0.3 }
      if (!isLocked(w)) addShape(w, e, /** @type {any} */ (part))
      // refused while the step holds indices (it returns an id, so it cannot wait)
      else expect(() => addShape(w, e, /** @type {any} */ (part))).toThrow(/addShape: .*locked/)
      return
    }
    case 'removeShape': {
      const cs = w.q.compounds.dense
      if (cs.length === 0) return
      const parts = shapesOf(w, cs[a.pick % cs.length])
      if (parts.length > 1) {
        const s = parts[a.pick % parts.length]
        removeShape(w, s)
        if (acting === 'events') removedInEvents.add(s)
      }
      return
    }
    case 'teleport': {
      const e = pickBody()
      if (e && isAlive(w, e)) teleport(w, e, { x: ((a.pick % 7) - 3) * 0.8, y: -1 - (a.pick % 3) * 0.6 })
      return
    }
    case 'static':
    case 'dynamic': {
      const all = w.q.colliders.dense
      const e = all[a.pick % all.length]
      if (e && w.components.Shape.body[e] === e && e !== ground) setBodyType(w, e, a.what)
    }
  }
}

/**
 * A joint of any kind between p and q (or q and the world), its options and break limits picked
 * by `pick`: every kind, motors, limits and springs on and off, and about one in three breakable
 * at a force the pile's own weight can reach (so joints break, and hooks act from their breaks).
 * @param {import('../src/world.js').PhysicsWorld} w @param {number} pick @param {number} p @param {number} q
 */
function spawnAnyJoint(w, pick, p, q) {
  const P = w.components.Position
  const at = { x: P.x[q], y: P.y[q] }
  const brk = pick % 3 === 0 ? { breakForce: 5 + (pick % 7) * 20, breakTorque: 2 + (pick % 5) * 5 } : {}
  const on = (/** @type {number} */ bit) => (pick & bit) !== 0
  const a = pick % 11 === 0 ? 0 : p // sometimes to the world
  switch ((pick >> 2) % 8) {
    case 0:
      spawnDistanceJoint(w, { a, b: q, anchorA: { x: P.x[p], y: P.y[p] }, anchorB: at, ...brk })
      return
    case 1:
      spawnRopeJoint(w, { a, b: q, anchorA: { x: P.x[p], y: P.y[p] }, anchorB: at, ...brk })
      return
    case 2:
      spawnRevoluteJoint(w, {
        a,
        b: q,
        ...at,
        ...brk,
        enableMotor: on(32),
        motorSpeed: (pick % 5) - 2,
        maxMotorTorque: pick % 40,
        enableLimit: on(64),
        lowerAngle: -0.5,
        upperAngle: 0.5,
        enableSpring: on(128),
        hertz: 1 + (pick % 4),
      })
      return
    case 3:
      spawnPrismaticJoint(w, {
        a,
        b: q,
        ...at,
        ...brk,
        axis: { x: 1, y: (pick % 3) - 1 },
        enableMotor: on(32),
        motorSpeed: (pick % 5) - 2,
        maxMotorForce: pick % 60,
        enableLimit: on(64),
        lowerTranslation: -0.5,
        upperTranslation: 0.5,
        enableSpring: on(128),
        hertz: 1 + (pick % 4),
      })
      return
    case 4:
      spawnWheelJoint(w, {
        a,
        b: q,
        ...at,
        ...brk,
        enableMotor: on(32),
        motorSpeed: (pick % 9) - 4,
        maxMotorTorque: pick % 30,
        enableLimit: on(64),
        lowerTranslation: -0.3,
        upperTranslation: 0.3,
        hertz: 2 + (pick % 3),
      })
      return
    case 5:
      spawnWeldJoint(w, { a, b: q, ...brk })
      return
    case 6:
      spawnMotorJoint(w, {
        a,
        b: q,
        maxForce: pick % 50,
        maxTorque: pick % 10,
        correctionFactor: (pick % 4) / 4,
        ...brk,
      })
      return
    default:
      spawnRevoluteJoint(w, { a, b: q, ...at, ...brk })
  }
}

/**
 * Right after detection (listed after it in the Detect phase): what the solver will solve is
 * exactly the awake set. The contact store's solved range [0, awakeCount) holds the manifolds
 * with an awake body and only those; a sleeping body is on no solved manifold (Box2D's awake
 * contact set).
 */
const solvedSetProbe = defineSystem({
  name: 'solvedSetProbe',
  phase: Phase.Detect,
  run(w) {
    const C = w.contacts
    const awake = w.q.awake
    for (let i = 0; i < C.count; i++) {
      const a = C.bodyA[i],
        b = C.bodyB[i]
      const anyAwake = awake.has(a) || awake.has(b)
      if (i < C.awakeCount && !anyAwake)
        throw new Error(`solved manifold ${i} (${a}, ${b}) has no awake body at step ${w.stepCount}`)
      if (i >= C.awakeCount && anyAwake)
        throw new Error(`unsolved manifold ${i} (${a}, ${b}) has an awake body at step ${w.stepCount}`)
    }
  },
})

/**
 * @param {Action[]} plan @param {number} restoreAt step at which the world is snapshotted and
 *   replaced by its restored copy (−1: never)
 * @returns {number} the most bodies asleep at once
 */
function play(plan, restoreAt) {
  /** @type {Map<string, Action[]>} */
  const byWhere = new Map()
  let now = 0
  const due = (/** @type {string} */ where) => (byWhere.get(where) ?? []).filter((a) => a.at === now)
  for (const a of plan) byWhere.set(a.where, [...(byWhere.get(a.where) ?? []), a])
  /** @param {string} name @param {string} phase @param {string} where */
  const system = (name, phase, where) =>
    defineSystem({
      name,
      phase: /** @type {any} */ (phase),
      run(w) {
        acting = where
        for (const a of due(where)) act(w, a)
        acting = ''
      },
    })
  const hook = defineSystem({
    name: 'gameHook',
    phase: Phase.Forces,
    hooks: {
      preSolve(w, a) {
        for (const x of due('preSolve')) act(w, x, a)
        return true
      },
      // a game reacting to a joint breaking (removing the body it held, spawning debris, …)
      jointBreak(w, _joint, _a, b) {
        for (const x of due('jointBreak')) act(w, x, b)
      },
    },
    run() {},
  })
  const systems = [
    hook,
    system('gameInput', Phase.Input, 'input'),
    system('gameDetect', Phase.Detect, 'detect'),
    ...rigidBodySystems,
    solvedSetProbe,
    system('gamePostSolve', Phase.PostSolve, 'postSolve'),
    system('gameEvents', Phase.Events, 'events'),
  ]
  let world = createPhysicsWorld({ capacity: 1024 })
  attachPipeline(world, systems)
  ground = spawnBox(world, { x: 0, y: 1, width: 12, height: 1, type: 'static' })
  // a compound hinged to the ground and held by the pointer, then a pile of discs and boxes
  const lever = spawnCompound(world, {
    x: 3.5,
    y: -1,
    shapes: [
      { type: 'box', x: 0, y: 0, width: 2, height: 0.3 },
      { type: 'circle', x: 0.9, y: -0.3, radius: 0.25 },
    ],
  })
  spawnRevoluteJoint(world, { a: ground, b: lever, x: 3.5, y: -1 })
  world.input.pointerX = 4.4
  world.input.pointerY = -1.3
  world.input.pointerDown = true
  world.input.dragTarget = lever
  for (let i = 0; i < 12; i++)
    if (i % 2) spawnBox(world, { x: -2.5 + (i % 6), y: -0.5 - Math.floor(i / 6), width: 0.9, height: 0.9 })
    else spawnCircle(world, { x: -2.5 + (i % 6), y: -0.5 - Math.floor(i / 6), radius: 0.45 })
  let slept = 0
  for (now = 0; now < STEPS; now++) {
    if (now === restoreAt) {
      world = restore(JSON.parse(JSON.stringify(snapshot(world))), { systems })
    }
    step(world)
    checkWorldInvariants(world, removedInEvents)
    removedInEvents.clear()
    if (world.q.sleeping.dense.length > slept) slept = world.q.sleeping.dense.length
    // an event consumer: for each body's begin events, act on the other body
    const loop = due('eventLoop')
    if (loop.length > 0) {
      const seen = [...world.q.dynamic.dense]
      for (const e of seen) {
        if (!isAlive(world, e)) continue
        for (const c of contactsOf(world, e, 'begin')) for (const a of loop) act(world, a, c.other)
      }
    }
  }
  return slept
}

describe('structural changes from hooks, systems and event loops keep the world whole', () => {
  it("positive control: left alone, the pile falls asleep within the plans' window", () => {
    expect(play([], -1)).toBeGreaterThan(6)
  })

  it('random plans: no contact, begin event, joint or spring names a dead body; sleeping bodies rest and touch nothing awake', () => {
    fc.assert(
      fc.property(
        fc.array(action, { minLength: 1, maxLength: 25 }),
        fc.integer({ min: -1, max: STEPS - 1 }),
        (plan, at) => {
          play(plan, at)
        },
      ),
      { numRuns: 60, seed: 28 },
    )
  })
})
