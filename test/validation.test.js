import { getAllEntities } from 'bitecs'
import { describe, expect, it } from 'vitest'
import {
  applyForce,
  createPhysicsWorld,
  spawnBox,
  spawnCircle,
  spawnDistanceJoint,
  spawnPointerJoint,
  spawnRevoluteJoint,
  spawnSpring,
  spawnWeldJoint,
} from '../src/index.js'

// Issue 10, item 8: every input is validated at the boundary; a bad one throws naming the
// function, the field and the value, and leaves the world as it was.

describe('spawn options', () => {
  /** @type {[string, Record<string, unknown>, RegExp][]} */
  const cases = [
    [
      'group above Int32',
      { group: 2 ** 31 },
      /spawnCircle: group must be an integer in -2147483648\.\.2147483647, got 2147483648/,
    ],
    ['group below Int32', { group: -(2 ** 31) - 1 }, /group must be an integer in/],
    ['group not a number', { group: '3' }, /group must be an integer in/],
    ['huge radius', { radius: 1e200 }, /spawnCircle: mass must be at most 1000000000000000 kg, got Infinity/],
    ['huge density', { density: 1e300 }, /spawnCircle: mass must be at most/],
    ['absurd mass', { mass: 1e30 }, /mass must be at most 1000000000000000 kg, got 1e\+30/],
    ['static with mass -1', { type: 'static', mass: -1 }, /spawnCircle: mass must be > 0, got -1/],
    [
      'static with NaN mass',
      { type: 'static', mass: Number.NaN },
      /spawnCircle: mass must be a finite number, got NaN/,
    ],
    ['static with density NaN', { type: 'static', density: Number.NaN }, /density must be a finite number/],
    [
      'renderLayer out of Int16',
      { renderLayer: 40000 },
      /renderLayer must be an integer in -32768\.\.32767, got 40000/,
    ],
    ['visible not boolean', { visible: 'yes' }, /visible must be true or false, got yes/],
    ['sensor not boolean', { sensor: 1 }, /sensor must be true or false, got 1/],
    ['alpha a string', { alpha: '0.5' }, /alpha must be in 0\.\.1, got 0\.5/],
  ]
  for (const [name, extra, msg] of cases) {
    it(name, () => {
      const world = createPhysicsWorld({ capacity: 32 })
      spawnCircle(world, { radius: 0.5 })
      const before = [...getAllEntities(world)]
      expect(() => spawnCircle(world, /** @type {any} */ ({ x: 0, y: 0, radius: 1, ...extra }))).toThrow(msg)
      expect([...getAllEntities(world)]).toEqual(before)
    })
  }
  it('null options', () => {
    const world = createPhysicsWorld({ capacity: 32 })
    expect(() => spawnBox(world, /** @type {any} */ (null))).toThrow(
      /spawnBox: options must be an object, got null/,
    )
  })
})

describe('settings', () => {
  /** @type {[string, unknown, RegExp][]} */
  const cases = [
    [
      'gravity a number',
      { gravity: 5 },
      /createPhysicsWorld: gravity must be an \{x, y\} object of finite numbers/,
    ],
    ['gravity null', { gravity: null }, /gravity must be an \{x, y\} object/],
    ['gravity missing y', { gravity: { x: 1 } }, /gravity\.y must be a finite number, got undefined/],
    ['gravity with a typo', { gravity: { x: 0, y: 9.81, z: 1 } }, /gravity: unknown key 'z'/],
    ['inherited name', { toString: 1 }, /unknown setting 'toString'/],
    ['null options', null, /createPhysicsWorld: settings must be an object, got null/],
  ]
  for (const [name, opts, msg] of cases) {
    it(name, () => {
      expect(() => createPhysicsWorld(/** @type {any} */ (opts))).toThrow(msg)
    })
  }
  it('a full gravity object is taken as given', () => {
    expect(createPhysicsWorld({ gravity: { x: 1, y: 2 } }).gravity).toEqual({ x: 1, y: 2 })
  })
})

describe('joints, springs and forces', () => {
  const setup = () => {
    const world = createPhysicsWorld({ capacity: 32 })
    const a = spawnCircle(world, { x: 0, y: 0, radius: 0.5 })
    const b = spawnCircle(world, { x: 2, y: 0, radius: 0.5 })
    return { world, a, b }
  }
  it('unknown option keys are rejected', () => {
    const { world, a, b } = setup()
    expect(() => spawnDistanceJoint(world, /** @type {any} */ ({ a, b, lenght: 2 }))).toThrow(
      /spawnDistanceJoint: unknown option 'lenght'/,
    )
    // hertz is a revolute option since its spring (issue 30); length is not one
    expect(() => spawnRevoluteJoint(world, /** @type {any} */ ({ a, b, x: 1, y: 0, length: 3 }))).toThrow(
      /spawnRevoluteJoint: unknown option 'length'/,
    )
    expect(() => spawnWeldJoint(world, /** @type {any} */ ({ a, b, angle: 1 }))).toThrow(
      /spawnWeldJoint: unknown option 'angle'/,
    )
    expect(() => spawnPointerJoint(world, /** @type {any} */ ({ b, x: 0, y: 0, stiffness: 1 }))).toThrow(
      /spawnPointerJoint: unknown option 'stiffness'/,
    )
    expect(() => spawnSpring(world, /** @type {any} */ ({ a, b, k: 10, dampng: 1 }))).toThrow(
      /spawnSpring: unknown option 'dampng'/,
    )
    expect(world.q.joints.dense.length + world.q.springs.dense.length).toBe(0)
  })
  it('null options and bad anchors are clear errors', () => {
    const { world, a, b } = setup()
    expect(() => spawnRevoluteJoint(world, /** @type {any} */ (null))).toThrow(
      /spawnRevoluteJoint: options must be an object, got null/,
    )
    expect(() => spawnSpring(world, /** @type {any} */ (null))).toThrow(
      /spawnSpring: options must be an object, got null/,
    )
    expect(() => spawnDistanceJoint(world, /** @type {any} */ ({ a, b, anchorA: 3 }))).toThrow(
      /spawnDistanceJoint: anchorA must be an \{x, y\} object, got 3/,
    )
    expect(() => spawnDistanceJoint(world, /** @type {any} */ ({ a, b, collideConnected: 'no' }))).toThrow(
      /collideConnected must be true or false/,
    )
  })
  it('applyForce at a point needs both coordinates', () => {
    const { world, a } = setup()
    expect(() => applyForce(world, a, 1, 0, 5)).toThrow(
      /applyForce: py must be a finite number, got undefined/,
    )
    expect(world.components.Force.x[a]).toBe(0)
  })
})
