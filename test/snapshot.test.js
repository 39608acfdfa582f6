import { describe, expect, it } from 'vitest'
import {
  attachPipeline,
  createPhysicsWorld,
  createRng,
  removeBody,
  restore,
  snapshot,
  spawnBox,
  spawnCircle,
  spawnDistanceJoint,
  spawnPolygon,
  spawnScreenBounds,
  step,
} from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'

/**
 * Every Float64 store of the world (components, solver accumulators, broad-phase boxes and
 * rotations, sleep timers, contact store) as bytes, with the Int32/Uint8 id stores that say who
 * is who.
 * @param {import('../src/world.js').PhysicsWorld} world
 */
function stateBytes(world) {
  /** @type {Uint8Array[]} */
  const parts = []
  /** @param {ArrayBufferView} a */
  const add = (a) => parts.push(new Uint8Array(a.buffer, a.byteOffset, a.byteLength))
  for (const comp of Object.values(world.components))
    for (const arr of Object.values(comp)) add(/** @type {any} */ (arr))
  for (const arr of Object.values(world.solverBodies)) add(arr)
  const bp = /** @type {NonNullable<typeof world.broadphase>} */ (world.broadphase)
  add(bp.aabb)
  add(bp.cos)
  add(bp.sin)
  const C = world.contacts
  for (const k of /** @type {const} */ ([
    'bodyA',
    'bodyB',
    'normalX',
    'normalY',
    'touching',
    'friction',
    'reuseCount',
  ]))
    add(C[k].subarray(0, C.count))
  for (const k of /** @type {const} */ (['normalImpulse', 'tangentImpulse', 'separation']))
    add(C[k].subarray(0, 2 * C.count))
  // the kept kernel output is state only where something is kept (reuseCount > 0, the points it
  // counts): elsewhere the buffer holds whatever an earlier manifold left there, which no step
  // reads (a restored world's spare buffer starts at zero, the original's does not)
  const keptTx = new Float64Array(C.count),
    keptSep = new Float64Array(2 * C.count)
  for (let i = 0; i < C.count; i++) {
    if (C.reuseCount[i] > 0) keptTx[i] = C.reuseTx[i]
    for (let j = 0; j < C.reuseCount[i]; j++) keptSep[2 * i + j] = C.reuseSep[2 * i + j]
  }
  add(keptTx)
  add(keptSep)
  add(world.resources.sleep.sleepTime)
  const total = parts.reduce((s, p) => s + p.length, 0)
  const out = new Uint8Array(total)
  let o = 0
  for (const p of parts) {
    out.set(p, o)
    o += p.length
  }
  return out
}

/**
 * A seeded pile: 500 circles, boxes and triangles dropped into a box (a fifth of them in collision
 * groups), a few joints, a sensor;
 * bodies removed and spawned during the run so that ids are recycled.
 */
function build() {
  const world = createPhysicsWorld({ capacity: 1024 })
  attachPipeline(world, rigidBodySystems)
  spawnScreenBounds(world, { x: 0, y: -30, width: 24, height: 30, thickness: 1 })
  spawnBox(world, { x: 12, y: -3, width: 6, height: 2, type: 'static', sensor: true })
  const rng = createRng(7)
  /** @type {number[]} */
  const bodies = []
  for (let i = 0; i < 500; i++) {
    const x = 1 + (i % 22) + rng.range(-0.1, 0.1)
    const y = -1 - Math.floor(i / 22) * 1.1
    const k = rng.int(3)
    // every fifth body in one of two negative groups: the broad phase leaves their shared pairs
    // out of its kept list, and a restored world must keep that list as the original does
    const group = i % 5 === 0 ? -1 - (i % 2) : 0
    bodies.push(
      k === 0
        ? spawnCircle(world, { x, y, radius: rng.range(0.2, 0.45), restitution: 0.1, group })
        : k === 1
          ? spawnBox(world, {
              x,
              y,
              width: rng.range(0.4, 0.9),
              height: rng.range(0.4, 0.9),
              angle: rng.range(0, 3),
              group,
            })
          : spawnPolygon(world, { x, y, vertices: [0, -0.4, 0.4, 0.3, -0.4, 0.3], group }),
    )
  }
  for (let i = 0; i < 10; i++) spawnDistanceJoint(world, { a: bodies[40 * i], b: bodies[40 * i + 1] })
  return { world, bodies }
}

/**
 * The run's scripted events, applied identically to the original and the restored world.
 * @param {import('../src/world.js').PhysicsWorld} world @param {number} k step number
 */
function script(world, k) {
  if (k === 100 || k === 450) {
    // remove some bodies, then spawn as many: the ids come back in the entity index's order
    const alive = world.q.dynamic.dense.slice(0, 30).sort((p, q) => p - q)
    for (const e of alive) removeBody(world, e)
    for (let i = 0; i < 30; i++)
      spawnCircle(world, { x: 2 + (i % 20), y: -25 - Math.floor(i / 20), radius: 0.2 + 0.003 * i })
  }
}

describe('snapshot and restore', () => {
  it('a 500-body run restored at step 300 (through JSON) continues bit for bit', () => {
    const a = build()
    for (let k = 0; k < 300; k++) {
      script(a.world, k)
      step(a.world)
    }
    const json = JSON.stringify(snapshot(a.world))
    const restored = restore(JSON.parse(json), { systems: rigidBodySystems })
    expect(Buffer.compare(Buffer.from(stateBytes(restored)), Buffer.from(stateBytes(a.world)))).toBe(0)
    for (let k = 300; k < 600; k++) {
      script(a.world, k)
      step(a.world)
      script(restored, k)
      step(restored)
    }
    expect(a.world.q.sleeping.dense.length).toBeGreaterThan(0) // sleeping islands were carried too
    expect(Buffer.compare(Buffer.from(stateBytes(restored)), Buffer.from(stateBytes(a.world)))).toBe(0)
    expect([...restored.q.bodies.dense]).toEqual([...a.world.q.bodies.dense])
    expect(restored.stepCount).toBe(600)
  })

  // Snapshots written before the broad phase kept the groups its list was built with
  // (systems.detectContacts.groupSeen) restore with the snapshot's own groups taken for them.
  it('a snapshot without broadphase.groupSeen (an older one) restores and continues bit for bit', () => {
    const a = build()
    for (let k = 0; k < 200; k++) {
      script(a.world, k)
      step(a.world)
    }
    const snap = JSON.parse(JSON.stringify(snapshot(a.world)))
    expect(snap.systems.detectContacts.groupSeen).toBeDefined()
    delete snap.systems.detectContacts.groupSeen
    const restored = restore(snap, { systems: rigidBodySystems })
    for (let k = 200; k < 320; k++) {
      script(a.world, k)
      step(a.world)
      script(restored, k)
      step(restored)
    }
    expect(Buffer.compare(Buffer.from(stateBytes(restored)), Buffer.from(stateBytes(a.world)))).toBe(0)
  })
})

/** @returns {any} */
function freshSnap() {
  const world = createPhysicsWorld({ capacity: 64 })
  attachPipeline(world, rigidBodySystems)
  spawnBox(world, { x: 0, y: 1, width: 10, height: 1, type: 'static' })
  spawnCircle(world, { x: 0, y: 0, radius: 0.4 })
  for (let i = 0; i < 5; i++) step(world)
  return JSON.parse(JSON.stringify(snapshot(world)))
}

describe('restore rejects malformed snapshots, naming the field', () => {
  /** @type {[string, (s: any) => any, RegExp][]} */
  const cases = [
    ['not an object', () => 'x', /restore: snapshot must be an object/],
    ['wrong format', (s) => ({ ...s, format: 'other' }), /restore: format must be 'bitphys-snapshot'/],
    ['future version', (s) => ({ ...s, version: 8 }), /restore: version must be 7, got 8/],
    [
      'old version',
      (s) => ({ ...s, version: 1 }),
      /restore: version must be 7, got 1 \(a snapshot from bitphys before compound bodies/,
    ],
    [
      'version 2',
      (s) => ({ ...s, version: 2 }),
      /restore: version must be 7, got 2 \(a snapshot from bitphys before manifold reuse/,
    ],
    [
      'version 3',
      (s) => ({ ...s, version: 3 }),
      /restore: version must be 7, got 3 \(a snapshot from bitphys before systems owned their state/,
    ],
    [
      'version 4',
      (s) => ({ ...s, version: 4 }),
      /restore: version must be 7, got 4 \(a snapshot from bitphys before ropes marked their pins and tethers/,
    ],
    [
      'version 5',
      (s) => ({ ...s, version: 5 }),
      /restore: version must be 7, got 5 \(a snapshot from bitphys before revolute joints had motors, limits and springs/,
    ],
    [
      'version 6',
      (s) => ({ ...s, version: 6 }),
      /restore: version must be 7, got 6 \(before issue 30 items 2–7 \(prismatic, wheel, motor joints, breakable joints, chains, per-part filters\)/,
    ],
    [
      'truncated',
      (s) => {
        const { contacts: _c, ...rest } = s
        return rest
      },
      /snapshot is missing 'contacts'/,
    ],
    ['unknown key', (s) => ({ ...s, extra: 1 }), /unknown key 'extra'/],
    [
      '__proto__ key',
      (s) => JSON.parse(JSON.stringify(s).replace('{"format"', '{"__proto__":{"x":1},"format"')),
      /unknown key '__proto__'/,
    ],
    [
      'constructor in settings',
      (s) => ({ ...s, settings: { ...s.settings, constructor: 1 } }),
      /unknown setting 'constructor'/,
    ],
    [
      'array too short',
      (s) => {
        s.components.Position.fields.x.length = 1
        return s
      },
      /components\.Position\.fields\.x: length must be/,
    ],
    [
      'wrong array type',
      (s) => {
        s.components.Position.fields.x.type = 'Uint8Array'
        return s
      },
      /fields\.x: type must be Float64Array/,
    ],
    [
      'corrupt base64',
      (s) => {
        const f = s.components.Velocity.fields.y
        f.data = `*${f.data.slice(1)}`
        return s
      },
      /fields\.y: data is not base64/,
    ],
    [
      'id beyond capacity',
      (s) => {
        s.entities.maxId = 5000
        return s
      },
      /entities\.maxId must be an integer in 0\.\.63/,
    ],
    [
      'duplicate id',
      (s) => {
        s.entities.dense[1] = s.entities.dense[0]
        return s
      },
      /lists id \d+ twice/,
    ],
    [
      'contact count past capacity',
      (s) => {
        s.contacts.count = s.contacts.capacity + 1
        return s
      },
      /contacts\.count must be an integer/,
    ],
    [
      'member not alive',
      (s) => {
        s.components.Body.members.push(60)
        return s
      },
      /restore: components\.Body\.members/,
    ],
    [
      "tampered system state (the owner's load names the field)",
      (s) => {
        s.systems.updateSleep.root.type = 'Float64Array'
        return s
      },
      /restore: systems\.updateSleep\.root: type must be Int32Array/,
    ],
    [
      'state of a system that is not listed',
      (s) => {
        s.systems.ghost = {}
        return s
      },
      /restore: systems\.ghost: the snapshot has state of system 'ghost'/,
    ],
    [
      "a listed system's state missing",
      (s) => {
        delete s.systems.dragPointer
        return s
      },
      /restore: systems\.dragPointer is missing/,
    ],
    [
      'tampered actions',
      (s) => {
        s.modules.actions = {
          names: ['jump'],
          bindings: [['space bar']],
          down: [0],
          pressed: [0],
          released: [0],
        }
        return s
      },
      /restore: modules\.actions: defineActions: action 'jump': a binding must be a KeyboardEvent.code/,
    ],
    [
      'tampered sprite index',
      (s) => {
        s.modules.appearance = { sprites: [], labels: ['A'] }
        const R = s.components.Renderable.fields.label
        const bytes = Buffer.from(R.data, 'base64')
        bytes[bytes.length - 1] = 7
        R.data = bytes.toString('base64')
        return s
      },
      /restore: modules\.appearance: components\.Renderable\.label of entity \d+ is \d+, but 1 labels are saved/,
    ],
    ['missing options', (s) => s, /options must be an object/],
  ]
  for (const [name, mutate, msg] of cases) {
    it(name, () => {
      const s = mutate(freshSnap())
      const opts = name === 'missing options' ? undefined : { systems: rigidBodySystems }
      expect(() => restore(s, /** @type {any} */ (opts))).toThrow(msg)
    })
  }
  it('an untouched snapshot restores', () => {
    expect(() => restore(freshSnap(), { systems: rigidBodySystems })).not.toThrow()
  })
})
