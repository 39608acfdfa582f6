import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import * as api from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'
import { checkWorldInvariants } from './helpers/invariants.js'

// by name from the namespace, so that on a build without them each test fails on its own
const {
  applyForce,
  attachPipeline,
  createPhysicsWorld,
  defineSystem,
  isAlive,
  jointForce,
  removeBody,
  removeJoint,
  restore,
  snapshot,
  spawnBox,
  spawnCircle,
  spawnDistanceJoint,
  spawnRevoluteJoint,
  spawnRopeJoint,
  spawnWeldJoint,
  step,
} = api
const setJointBreak = /** @type {any} */ (api).setJointBreak
const spawnMotorJoint = /** @type {any} */ (api).spawnMotorJoint

// Issue 30, build item 4: breakable joints. A joint with breakForce / breakTorque breaks when
// its reaction (jointForce, after the substeps) passes the limit: it is listed in
// world.events.jointBreak, the jointBreak hooks run, and it is removed at the step's end
// (docs/physics.md, "Breakable joints"). Default step: dt 1/60 s, 4 substeps, g = 9.81 m/s², y down.

const G = 9.81

/** @param {readonly any[]} [extra] systems after the rigid-body ones */
function world0(extra = []) {
  const world = createPhysicsWorld({ gravity: { x: 0, y: G } })
  attachPipeline(world, [...rigidBodySystems, ...extra])
  return world
}

/** The breaks of the last step, as plain records. @param {any} world */
function breaks(world) {
  const l = world.events.jointBreak
  const out = []
  for (let k = 0; k < l.count; k++)
    out.push({ joint: l.joint[k], a: l.a[k], b: l.b[k], force: l.force[k], torque: l.torque[k] })
  return out
}

describe('breakable joints', () => {
  it('a weld holding a hanging mass breaks when a slowly growing load passes breakForce, at the step the statics predict', () => {
    const world = world0()
    const c = world.components
    const m = 1,
      limit = 50,
      rate = 10 // N/s of extra downward load
    const b = spawnBox(world, { x: 0, y: 1, width: 0.5, height: 0.5, mass: m })
    const j = spawnWeldJoint(world, { a: 0, b, x: 0, y: 1, breakForce: limit })
    // the reaction is m·g + F(t); it passes the limit at F = limit − m·g
    const tBreak = (limit - m * G) / rate
    let broke = /** @type {any} */ (null)
    let stepNo = 0
    while (broke === null && stepNo < 600) {
      applyForce(world, b, 0, rate * stepNo * world.settings.dt)
      step(world)
      stepNo++
      const l = breaks(world)
      if (l.length > 0) broke = { ...l[0], t: (stepNo - 1) * world.settings.dt }
      else expect(isAlive(world, j)).toBe(true)
    }
    expect(broke).not.toBeNull()
    expect(broke.joint).toBe(j)
    expect([broke.a, broke.b]).toEqual([0, b])
    // the step whose load first passes the limit (the load applied during step k is rate·k·dt)
    expect(Math.abs(broke.t - tBreak)).toBeLessThanOrEqual(world.settings.dt + 1e-12)
    expect(broke.force).toBeGreaterThan(limit)
    expect(broke.force / limit - 1).toBeLessThan(0.01)
    // gone before the next step: not a joint any more, and the body falls freely from here
    expect(isAlive(world, j)).toBe(false)
    expect(world.q.joints.dense.includes(j)).toBe(false)
    const v0 = c.Velocity.y[b]
    step(world)
    expect(breaks(world)).toEqual([])
    expect(c.Velocity.y[b] - v0).toBeCloseTo(G / 60, 9)
  })

  it('masses 2 % either side of breakForce/g: the lighter hangs for 5 s, the heavier breaks its weld on the first step', () => {
    const limit = 100
    for (const [m, breaksIt] of /** @type {const} */ ([
      [(0.98 * limit) / G, false],
      [(1.02 * limit) / G, true],
    ])) {
      const world = world0()
      const b = spawnBox(world, { x: 0, y: 1, width: 0.5, height: 0.5, mass: m })
      const j = spawnWeldJoint(world, { a: 0, b, x: 0, y: 1, breakForce: limit })
      let first = -1
      for (let i = 0; i < 300 && first < 0; i++) {
        step(world)
        if (breaks(world).length > 0) first = i
      }
      if (breaksIt) {
        expect(first).toBe(0)
        expect(isAlive(world, j)).toBe(false)
      } else {
        expect(first).toBe(-1)
        expect(Math.hypot(jointForce(world, j).x, jointForce(world, j).y) / (m * G) - 1).toBeLessThan(1e-6)
      }
    }
  })

  it('breakTorque: a weld holding a horizontal beam breaks when the moment m·g·L/2 passes it', () => {
    for (const [limit, breaksIt] of /** @type {const} */ ([
      [1.02 * G, false],
      [0.98 * G, true],
    ])) {
      const world = world0()
      // a 1 kg, 2 m beam welded at its left end: moment m·g·(L/2) = g N·m
      const b = spawnBox(world, { x: 1, y: 0, width: 2, height: 0.1, mass: 1 })
      const j = spawnWeldJoint(world, { a: 0, b, x: 0, y: 0, breakTorque: limit })
      let n = 0
      for (let i = 0; i < 120; i++) {
        step(world)
        n += breaks(world).length
      }
      expect(n).toBe(breaksIt ? 1 : 0)
      expect(isAlive(world, j)).toBe(!breaksIt)
    }
  })

  it('a bridge of revolute joints under a growing load breaks at its most-loaded joint, and the event names it', () => {
    const world = world0()
    const c = world.components
    // 10 planks of 1 m (1 kg each) hung in a V between anchors 9 m apart, pinned end to end
    const n = 10,
      span = 9
    const cos = span / n,
      sin = Math.sqrt(1 - cos * cos)
    const limit = 400
    /** @type {number[]} */
    const planks = []
    /** @type {number[]} */
    const joints = []
    const pts = [[0, 0]]
    for (let i = 0; i < n; i++) {
      const [x, y] = pts[i]
      const dy = i < n / 2 ? sin : -sin
      pts.push([x + cos, y + dy])
      planks.push(
        spawnBox(world, {
          x: x + cos / 2,
          y: y + dy / 2,
          width: 1,
          height: 0.1,
          angle: Math.atan2(dy, cos),
          mass: 1,
        }),
      )
    }
    for (let i = 0; i <= n; i++)
      joints.push(
        spawnRevoluteJoint(world, {
          a: i === 0 ? 0 : planks[i - 1],
          b: i === n ? 0 : planks[i],
          x: pts[i][0],
          y: pts[i][1],
          breakForce: limit,
        }),
      )
    // settle, then load plank 2 (left of the middle) with a force growing at 100 N/s: the
    // joints left of it carry its larger share (a cable's supports share a point load W at x as
    // W·(L − x)/L and W·x/L, plus the planks' weight), the anchor joint most of all
    for (let i = 0; i < 120; i++) step(world)
    expect(breaks(world)).toEqual([])
    let event = /** @type {any} */ (null)
    for (let i = 0; i < 600 && event === null; i++) {
      applyForce(world, planks[2], 0, 100 * i * world.settings.dt)
      step(world)
      const l = breaks(world)
      if (l.length > 0) {
        expect(l.length).toBe(1)
        event = l[0]
      }
    }
    expect(event).not.toBeNull()
    expect(event.joint).toBe(joints[0])
    expect([event.a, event.b]).toEqual([0, planks[0]])
    expect(event.force).toBeGreaterThan(limit)
    // the most loaded of all at that step: every joint left carries less
    for (const j of joints) {
      if (j === event.joint) continue
      const f = jointForce(world, j)
      expect(Math.hypot(f.x, f.y)).toBeLessThan(event.force)
    }
    // and the bridge gives way: plank 0 swings down from the right anchor's side of the chain
    const y0 = c.Position.y[planks[0]]
    for (let i = 0; i < 30; i++) step(world)
    expect(c.Position.y[planks[0]]).toBeGreaterThan(y0 + 0.1)
  })

  it('every joint type takes breakForce / breakTorque; a broken joint’s bodies collide again', () => {
    const world = world0()
    const a = spawnCircle(world, { x: 0, y: 0, radius: 0.5, type: 'static' })
    const bodies = [1, 2, 3, 4, 5].map((k) =>
      spawnCircle(world, { x: 3 * k, y: 0, radius: 0.5, type: 'static' }),
    )
    const made = [
      spawnDistanceJoint(world, { a, b: bodies[0], breakForce: 1 }),
      spawnRopeJoint(world, { a, b: bodies[1], breakForce: 1, collideConnected: false }),
      spawnRevoluteJoint(world, { a, b: bodies[2], x: 0, y: 0, breakTorque: 1 }),
      spawnWeldJoint(world, { a, b: bodies[3], breakForce: 1, breakTorque: 2 }),
      spawnMotorJoint(world, { a, b: bodies[4], maxForce: 1, breakForce: 0.5 }),
    ]
    const J = world.components.Joint
    for (const j of made)
      expect(J.breakForce[j] < Number.MAX_VALUE || J.breakTorque[j] < Number.MAX_VALUE).toBe(true)
    // the defaults: never (stored as the largest double: every float of the stores is finite)
    const plain = spawnWeldJoint(world, { a, b: bodies[0] })
    expect([J.breakForce[plain], J.breakTorque[plain]]).toEqual([Number.MAX_VALUE, Number.MAX_VALUE])
    expect(world.q.breakable.dense.includes(plain)).toBe(false)
    // a ball welded inside a falling box breaks loose when the box lands, and then collides with it
    const w2 = world0()
    const floor = spawnBox(w2, { x: 0, y: 2, width: 10, height: 0.2, type: 'static' })
    const box = spawnBox(w2, { x: 0, y: 0, width: 1, height: 1, mass: 1 })
    const ball = spawnCircle(w2, { x: 0, y: -1.2, radius: 0.2, mass: 1 })
    const weld = spawnWeldJoint(w2, { a: box, b: ball, breakForce: 30 })
    const key = (/** @type {number} */ p, /** @type {number} */ q) => p + q * w2.settings.capacity
    expect(w2.noCollide.has(key(box, ball))).toBe(true)
    let broke = false
    for (let i = 0; i < 120 && !broke; i++) {
      step(w2)
      broke = breaks(w2).some((e) => e.joint === weld)
    }
    expect(broke).toBe(true)
    expect(w2.noCollide.has(key(box, ball)) || w2.noCollide.has(key(ball, box))).toBe(false)
    void floor
  })

  it('sleeping joints do not break; woken, the same joint breaks on its next step', () => {
    const world = world0()
    const floor = spawnBox(world, { x: 0, y: 1, width: 10, height: 0.2, type: 'static' })
    const a = spawnBox(world, { x: 0, y: 0.4, width: 1, height: 1, mass: 1 })
    const b = spawnBox(world, { x: 1, y: 0.4, width: 1, height: 1, mass: 1 })
    const j = spawnWeldJoint(world, { a, b, x: 0.5, y: 0.4 })
    for (let i = 0; i < 600 && !world.q.sleeping.has(a); i++) step(world)
    expect(world.q.sleeping.has(a)).toBe(true)
    // a limit any reaction passes: the weld carries the pair's friction-free static load (> 0)
    const f = jointForce(world, j)
    expect(Math.hypot(f.x, f.y) + Math.abs(f.torque)).toBeGreaterThan(0)
    setJointBreak(world, j, { breakForce: 0, breakTorque: 0 })
    for (let i = 0; i < 60; i++) {
      step(world)
      expect(breaks(world)).toEqual([])
    }
    expect(isAlive(world, j)).toBe(true)
    api.wake(world, a)
    step(world)
    expect(breaks(world).map((e) => e.joint)).toEqual([j])
    expect(isAlive(world, j)).toBe(false)
    void floor
  })

  it('removing a body or the joint from the jointBreak hook, or the joint from a system in the same step, leaves the world consistent', () => {
    for (const what of ['body a', 'body b', 'joint', 'joint from a system', 'both bodies']) {
      const removals = defineSystem({
        name: 'removals',
        phase: 'postSolve',
        hooks: {
          jointBreak(world, joint, a, b) {
            if (what === 'body a' || what === 'both bodies') removeBody(world, a)
            if (what === 'body b' || what === 'both bodies') removeBody(world, b)
            if (what === 'joint') removeJoint(world, joint)
          },
        },
        run(world) {
          // the same step the break happens (postSolve runs after the joint solver)
          if (what === 'joint from a system' && world.events.jointBreak.count > 0)
            removeJoint(world, world.events.jointBreak.joint[0])
        },
      })
      const world = world0([removals])
      const a = spawnBox(world, { x: 0, y: 0, width: 1, height: 1, mass: 1 })
      const b = spawnBox(world, { x: 0, y: 1.5, width: 1, height: 1, mass: 5 })
      spawnWeldJoint(world, { a: 0, b: a, x: 0, y: 0 })
      const j = spawnRevoluteJoint(world, { a, b, x: 0, y: 0.75, breakForce: 20 })
      step(world)
      expect(breaks(world).map((e) => e.joint)).toEqual([j])
      expect(isAlive(world, j)).toBe(false)
      expect(isAlive(world, a)).toBe(!(what === 'body a' || what === 'both bodies'))
      expect(isAlive(world, b)).toBe(!(what === 'body b' || what === 'both bodies'))
      checkWorldInvariants(world)
      for (let i = 0; i < 30; i++) step(world)
      checkWorldInvariants(world)
    }
  })

  it('a restored snapshot breaks the same joint at the same step, bit for bit (replay hash)', () => {
    const build = () => {
      const world = world0()
      const chain = []
      let prev = 0
      for (let i = 0; i < 6; i++) {
        const b = spawnBox(world, { x: i + 0.5, y: 0, width: 1, height: 0.1, mass: 1 })
        spawnRevoluteJoint(world, { a: prev, b, x: i, y: 0, breakForce: 60 + 5 * i })
        chain.push(b)
        prev = b
      }
      return { world, chain }
    }
    /** @param {any} world @param {number[]} chain @param {number} from @param {number} to */
    const run = (world, chain, from, to) => {
      const log = []
      for (let i = from; i < to; i++) {
        applyForce(world, chain[5], 0, 2 * i)
        step(world)
        for (const e of breaks(world)) log.push([i, e.joint, e.force, e.torque])
      }
      return log
    }
    /** every body's pose and velocity, exactly */
    const hash = (/** @type {any} */ world) => {
      const c = world.components
      const parts = []
      for (const e of world.q.bodies.dense)
        parts.push(
          e,
          c.Position.x[e],
          c.Position.y[e],
          c.Angle.value[e],
          c.Velocity.x[e],
          c.AngularVelocity.value[e],
        )
      return parts.join(',')
    }
    const A = build()
    const before = run(A.world, A.chain, 0, 20)
    expect(before).toEqual([])
    const snap = JSON.stringify(snapshot(A.world))
    const logA = run(A.world, A.chain, 20, 200)
    expect(logA.length).toBeGreaterThan(0)
    const B = restore(JSON.parse(snap), { systems: rigidBodySystems })
    const logB = run(B, A.chain, 20, 200)
    expect(logB).toEqual(logA)
    expect(hash(B)).toBe(hash(A.world))
    // a snapshot taken between the break's step and the next names the same event
    expect(JSON.parse(JSON.stringify(snapshot(B))).events.jointBreak).toEqual(
      JSON.parse(JSON.stringify(snapshot(A.world))).events.jointBreak,
    )
  })

  it('the last joint of a world, removed, no longer acts (its weld tree and motor rows were solved on)', () => {
    // found by the break test: with no joint left the solver kept last step's weld tree and
    // revolute angular rows and solved them, so a body freed from its only weld hung in the air
    for (const kind of ['weld', 'motor']) {
      const world = world0()
      const c = world.components
      const b = spawnBox(world, { x: 0, y: 1, width: 0.5, height: 0.5, mass: 1 })
      const j =
        kind === 'weld'
          ? spawnWeldJoint(world, { a: 0, b, x: 0, y: 1 })
          : spawnRevoluteJoint(world, { a: 0, b, x: 0, y: 1, enableMotor: true, maxMotorTorque: 100 })
      c.AngularVelocity.value[b] = 0
      for (let i = 0; i < 10; i++) step(world)
      removeJoint(world, j)
      c.AngularVelocity.value[b] = 2
      const v0 = c.Velocity.y[b]
      step(world)
      expect(c.Velocity.y[b] - v0).toBeCloseTo(G / 60, 9)
      expect(c.AngularVelocity.value[b]).toBe(2)
    }
  })

  it('rejects bad break limits, naming the function, the field and the value', () => {
    const world = world0()
    const b = spawnBox(world, { x: 0, y: 0, width: 1, height: 1 })
    expect(() => spawnWeldJoint(world, { a: 0, b, breakForce: -1 })).toThrow(
      /spawnWeldJoint: breakForce must be >= 0, got -1/,
    )
    expect(() => spawnRevoluteJoint(world, { a: 0, b, x: 0, y: 0, breakTorque: Number.NaN })).toThrow(
      /spawnRevoluteJoint: breakTorque must be a number >= 0 or Infinity \(never breaks\), got NaN/,
    )
    expect(() => spawnDistanceJoint(world, /** @type {any} */ ({ a: 0, b, breakForce: '5' }))).toThrow(
      /spawnDistanceJoint: breakForce must be/,
    )
    expect(() => spawnRopeJoint(world, { a: 0, b, breakTorque: Number.NEGATIVE_INFINITY })).toThrow(
      /spawnRopeJoint: breakTorque must be/,
    )
    const j = spawnWeldJoint(world, { a: 0, b, breakForce: Number.POSITIVE_INFINITY })
    expect(world.q.breakable.dense.includes(j)).toBe(false)
    setJointBreak(world, j, { breakTorque: 5 })
    expect(world.q.breakable.dense.includes(j)).toBe(true)
    setJointBreak(world, j, { breakTorque: Number.POSITIVE_INFINITY })
    expect(world.q.breakable.dense.includes(j)).toBe(false)
    expect(() => setJointBreak(world, b, { breakForce: 1 })).toThrow(
      /setJointBreak: e must be a joint entity/,
    )
    expect(() => setJointBreak(world, j, { force: 1 })).toThrow(/setJointBreak: unknown option 'force'/)
    // a snapshot whose limits disagree with the tag is refused
    world.components.Joint.breakForce[j] = 3 // written past setJointBreak: no tag
    expect(() => restore(snapshot(world), { systems: rigidBodySystems })).toThrow(
      /components.JointBreakable must list joint \d+ exactly when its breakForce or breakTorque is finite/,
    )
  })

  it('property: random chains (pins, welds, rods, motor joints) with random limits, loads and removals of either body never leave a dead id', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: 5, max: 200, noNaN: true }), { minLength: 2, maxLength: 6 }),
        fc.array(fc.tuple(fc.nat(60), fc.nat(7), fc.constantFrom('a', 'b', 'joint', 'limit', 'hook')), {
          maxLength: 6,
        }),
        fc.double({ min: 0, max: 40, noNaN: true }),
        (limits, actions, load) => {
          /** @type {[number, string][]} */
          const hookRemovals = []
          const sys = defineSystem({
            name: 'hookRemovals',
            phase: 'postSolve',
            hooks: {
              jointBreak(w, joint, a, b) {
                const next = hookRemovals.shift()
                if (!next) return
                const target = next[1] === 'a' ? a : next[1] === 'b' ? b : joint
                if (target !== 0) (next[1] === 'joint' ? removeJoint : removeBody)(w, target)
              },
            },
            run() {},
          })
          const world = world0([sys])
          /** @type {number[]} */
          const bodies = []
          /** @type {number[]} */
          const joints = []
          let prev = 0
          limits.forEach((lim, i) => {
            const b = spawnBox(world, { x: i + 0.5, y: 0, width: 1, height: 0.2, mass: 1 })
            const kind = i % 4
            joints.push(
              kind === 0
                ? spawnRevoluteJoint(world, { a: prev, b, x: i, y: 0, breakForce: lim })
                : kind === 1
                  ? spawnWeldJoint(world, { a: prev, b, x: i, y: 0, breakForce: lim, breakTorque: lim / 2 })
                  : kind === 2
                    ? spawnDistanceJoint(world, {
                        a: prev,
                        b,
                        localAnchorB: { x: -0.5, y: 0 },
                        breakForce: lim,
                      })
                    : spawnMotorJoint(world, {
                        a: prev,
                        b,
                        maxForce: 2 * lim,
                        maxTorque: lim,
                        breakForce: lim,
                        breakTorque: lim / 4,
                      }),
            )
            bodies.push(b)
            prev = b
          })
          /** every jointBreak event ever raised, and the joints they named */
          const broken = new Set()
          for (let s = 0; s < 70; s++) {
            for (const [at, k, what] of actions) {
              if (at !== s) continue
              const j = joints[k % joints.length],
                b = bodies[k % bodies.length]
              if (what === 'hook') hookRemovals.push([s, k % 2 ? 'a' : 'b'])
              else if (what === 'limit' && isAlive(world, j)) setJointBreak(world, j, { breakForce: load })
              else if (what === 'joint' && isAlive(world, j)) removeJoint(world, j)
              else if (isAlive(world, b)) removeBody(world, b)
            }
            const last = bodies[bodies.length - 1]
            if (isAlive(world, last)) applyForce(world, last, 0, load * s)
            step(world)
            for (const e of breaks(world)) {
              // named once, gone when step() returns, never solved again
              expect(broken.has(e.joint)).toBe(false)
              broken.add(e.joint)
              expect(isAlive(world, e.joint)).toBe(false)
              expect(world.q.joints.dense.includes(e.joint)).toBe(false)
            }
            checkWorldInvariants(world)
            for (const j of world.q.joints.dense) {
              const J = world.components.Joint
              for (const e of [J.a[j], J.b[j]]) expect(e === 0 || isAlive(world, e)).toBe(true)
            }
          }
        },
      ),
      { numRuns: 40, seed: 30 },
    )
  })
})
