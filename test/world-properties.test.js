import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import {
  applyImpulse,
  attachPipeline,
  bodyHandle,
  createPhysicsWorld,
  defineSystem,
  isAlive,
  Phase,
  removeBody,
  removeJoint,
  restore,
  snapshot,
  spawnBox,
  spawnCircle,
  spawnDistanceJoint,
  step,
} from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'

/**
 * Random command sequences against a small world, with the world's invariants checked after
 * every command (issue 10: lifecycle, sleep and snapshot properties). Seeded, so a failure
 * reproduces; the shrunk counterexample is the command list fast-check prints.
 */

/**
 * @typedef {{ kind: 'circle' | 'box', x: number, y: number, size: number, sensor: boolean }
 *   | { kind: 'remove', pick: number }
 *   | { kind: 'joint', pick: number, pick2: number }
 *   | { kind: 'unjoint', pick: number }
 *   | { kind: 'impulse', pick: number, jx: number, jy: number }
 *   | { kind: 'step', n: number }
 *   | { kind: 'sleep', on: boolean }
 *   | { kind: 'snapshot' }} Command
 */

/** @type {fc.Arbitrary<Command>} */
const command = fc.oneof(
  fc.record({
    kind: fc.constantFrom(/** @type {const} */ ('circle'), /** @type {const} */ ('box')),
    x: fc.double({ min: -4, max: 4, noNaN: true }),
    y: fc.double({ min: -6, max: -0.5, noNaN: true }),
    size: fc.double({ min: 0.1, max: 0.8, noNaN: true }),
    sensor: fc.boolean(),
  }),
  fc.record({ kind: fc.constant(/** @type {const} */ ('remove')), pick: fc.nat() }),
  fc.record({ kind: fc.constant(/** @type {const} */ ('joint')), pick: fc.nat(), pick2: fc.nat() }),
  fc.record({ kind: fc.constant(/** @type {const} */ ('unjoint')), pick: fc.nat() }),
  fc.record({
    kind: fc.constant(/** @type {const} */ ('impulse')),
    pick: fc.nat(),
    jx: fc.double({ min: -20, max: 20, noNaN: true }),
    jy: fc.double({ min: -20, max: 20, noNaN: true }),
  }),
  fc.record({ kind: fc.constant(/** @type {const} */ ('step')), n: fc.integer({ min: 1, max: 40 }) }),
  fc.record({ kind: fc.constant(/** @type {const} */ ('sleep')), on: fc.boolean() }),
  fc.record({ kind: fc.constant(/** @type {const} */ ('snapshot')) }),
)

/**
 * Runs between detection and the solver (prepare stage, before the solvers' own prepare): the
 * manifolds the solver will treat, [0, awakeCount), have no sleeping body, and the kept
 * sleeping ones beyond have no awake body.
 */
const probe = defineSystem({
  name: 'probeContacts',
  phase: Phase.Substep,
  stage: 'prepare',
  run(world) {
    const C = world.contacts
    const q = world.q
    for (let i = 0; i < C.count; i++) {
      const a = C.bodyA[i],
        b = C.bodyB[i]
      if (i < C.awakeCount) expect(q.sleeping.has(a) || q.sleeping.has(b)).toBe(false)
      else expect(q.awake.has(a) || q.awake.has(b)).toBe(false)
    }
  },
})
const SYSTEMS = [probe, ...rigidBodySystems]

/** @param {boolean} enableSleep */
function newWorld(enableSleep) {
  const world = createPhysicsWorld({ capacity: 128, enableSleep, sleepTime: 0.2 })
  attachPipeline(world, SYSTEMS)
  spawnBox(world, { x: 0, y: 0.5, width: 12, height: 1, type: 'static' })
  spawnBox(world, { x: -6, y: -4, width: 1, height: 9, type: 'static' })
  spawnBox(world, { x: 6, y: -4, width: 1, height: 9, type: 'static' })
  return world
}

/** @param {import('../src/world.js').PhysicsWorld} world */
function stateBytes(world) {
  /** @type {number[]} */
  const out = []
  for (const comp of Object.values(world.components))
    for (const arr of Object.values(comp))
      if (arr instanceof Float64Array) out.push(...new Uint8Array(arr.buffer))
  return Buffer.from(out)
}

/**
 * Every invariant the world must keep between commands.
 * @param {import('../src/world.js').PhysicsWorld} world
 * @param {number[]} staleHandles handles of removed bodies
 */
function checkInvariants(world, staleHandles) {
  const c = world.components
  const q = world.q
  const live = (/** @type {number} */ e) => e > 0 && q.bodies.has(e)
  // 1. finite state; sleeping bodies are at rest
  for (const e of q.bodies.dense) {
    for (const v of [c.Position.x[e], c.Position.y[e], c.Velocity.x[e], c.Velocity.y[e], c.Angle.value[e]])
      expect(Number.isFinite(v)).toBe(true)
  }
  for (const e of q.sleeping.dense) {
    expect(q.dynamic.has(e)).toBe(true)
    expect(c.Velocity.x[e] === 0 && c.Velocity.y[e] === 0 && c.AngularVelocity.value[e] === 0).toBe(true)
  }
  // 2. awake and sleeping partition the dynamic bodies
  for (const e of q.dynamic.dense) expect(q.awake.has(e) !== q.sleeping.has(e)).toBe(true)
  // 3. contacts name live bodies, once per pair (the solved/kept partition is checked by the
  //    probe system, inside the step, where it is defined)
  const C = world.contacts
  expect(C.awakeCount).toBeLessThanOrEqual(C.count)
  const keys = new Set()
  for (let i = 0; i < C.count; i++) {
    const a = C.bodyA[i],
      b = C.bodyB[i]
    expect(live(a) && live(b)).toBe(true)
    expect(keys.has(C.key[i])).toBe(false)
    keys.add(C.key[i])
  }
  // 4. sensor overlaps, joints and no-collide pairs name live bodies only
  const bp = /** @type {NonNullable<typeof world.broadphase>} */ (world.broadphase)
  for (const [s, o] of bp.sensors.pairs.values()) expect(live(s) && live(o)).toBe(true)
  for (const j of q.joints.dense) {
    expect(c.Joint.a[j] === 0 || live(c.Joint.a[j])).toBe(true)
    expect(live(c.Joint.b[j])).toBe(true)
  }
  const cap = world.settings.capacity
  for (const k of world.noCollide) expect(live(Math.floor(k / cap)) && live(k % cap)).toBe(true)
  // 5. a sleeping body is on its island's list (waking any member wakes it)
  const R = world.resources.sleep
  for (const e of q.sleeping.dense) {
    let m = R.first[R.root[e]]
    let found = false
    for (let guard = 0; m !== 0 && guard < cap; guard++) {
      if (m === e) found = true
      m = R.next[m]
    }
    expect(found).toBe(true)
  }
  // 6. vertex blocks of live polygons and free blocks never overlap
  const owner = new Int32Array(world.shapes.used)
  const P = c.Polygon
  for (const e of q.colliders.dense) {
    if (!world.q.bodies.has(e) || P.count[e] === 0 || c.Shape.type[e] !== 2) continue
    for (let v = P.start[e]; v < P.start[e] + P.count[e]; v++) {
      expect(owner[v]).toBe(0)
      owner[v] = e
    }
  }
  world.shapes.free.forEach((blocks, n) => {
    for (const s of blocks ?? []) for (let v = s; v < s + n; v++) expect(owner[v]).toBe(0)
  })
  // 7. stale handles are errors, never another body
  for (const h of staleHandles) {
    expect(isAlive(world, h)).toBe(false)
    expect(() => applyImpulse(world, h, 1, 0)).toThrow(/stale handle/)
  }
}

/**
 * Apply one command to a world; returns the handles it made stale.
 * @param {import('../src/world.js').PhysicsWorld} world @param {Command} cmd
 * @returns {number[]}
 */
function apply(world, cmd) {
  const dyn = [...world.q.dynamic.dense].sort((p, r) => p - r)
  const pick = (/** @type {number} */ i) => dyn[i % dyn.length]
  switch (cmd.kind) {
    case 'circle':
    case 'box': {
      if (world.q.bodies.dense.length > 100) return []
      const o = { x: cmd.x, y: cmd.y, sensor: cmd.sensor, gravityScale: cmd.sensor ? 0 : 1 }
      if (cmd.kind === 'circle') spawnCircle(world, { ...o, radius: cmd.size / 2 })
      else spawnBox(world, { ...o, width: cmd.size, height: cmd.size })
      return []
    }
    case 'remove': {
      if (dyn.length === 0) return []
      const h = bodyHandle(world, pick(cmd.pick))
      removeBody(world, h)
      return [h]
    }
    case 'joint': {
      if (dyn.length < 2) return []
      const a = pick(cmd.pick),
        b = pick(cmd.pick + 1 + (cmd.pick2 % (dyn.length - 1)))
      const P = world.components.Position
      if (a !== b && Math.hypot(P.x[a] - P.x[b], P.y[a] - P.y[b]) > 1e-3) spawnDistanceJoint(world, { a, b })
      return []
    }
    case 'unjoint': {
      const js = [...world.q.joints.dense].sort((p, r) => p - r)
      if (js.length > 0) removeJoint(world, js[cmd.pick % js.length])
      return []
    }
    case 'impulse':
      if (dyn.length > 0) applyImpulse(world, pick(cmd.pick), cmd.jx, cmd.jy)
      return []
    case 'step':
      for (let i = 0; i < cmd.n; i++) step(world)
      return []
    case 'sleep':
      world.settings.enableSleep = cmd.on
      return []
    default:
      return []
  }
}

describe('world properties under random command sequences', () => {
  it('invariants hold after every command; a restored snapshot tracks the original bit for bit', () => {
    fc.assert(
      fc.property(fc.boolean(), fc.array(command, { minLength: 1, maxLength: 40 }), (sleepOn, cmds) => {
        let world = newWorld(sleepOn)
        /** @type {import('../src/world.js').PhysicsWorld | null} */
        let twin = null
        /** @type {number[]} */
        const stale = []
        for (const cmd of cmds) {
          if (cmd.kind === 'snapshot') {
            // restore through JSON; from here on the twin gets the same commands
            twin = restore(JSON.parse(JSON.stringify(snapshot(world))), { systems: SYSTEMS })
            // and now and then carry on in the restored world itself
            if (stale.length % 2 === 0) {
              world = twin
              twin = null
            }
            continue
          }
          stale.push(...apply(world, cmd))
          if (twin) apply(twin, cmd)
          checkInvariants(world, stale)
          if (twin) expect(stateBytes(twin).equals(stateBytes(world))).toBe(true)
        }
      }),
      { seed: 42, numRuns: 100 },
    )
  })
})
