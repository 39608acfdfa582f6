import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import * as bounds from '../src/bounds.js'
import * as headless from '../src/headless.js'
import * as api from '../src/index.js'
import * as joints from '../src/joints.js'
import * as systemsModule from '../systems/index.js'
import * as workerModule from '../src/worker/index.js'

// Issue 29, item 8 (the "Check" section's fuzz test): every exported function is called with
// wrong types, missing and extra fields and extreme values, each built from a valid call by one
// or two mutations. Each call either succeeds (and the world still steps to finite numbers) or
// throws an Error whose message names the function; a failed call leaves the world's state
// (its snapshot) exactly as it was. Seeded and bounded: a few seconds.

const { rigidBodySystems } = systemsModule
const {
  createPhysicsWorld,
  attachPipeline,
  snapshot,
  step,
  spawnBox,
  spawnCircle,
  spawnCapsule,
  spawnCompound,
  spawnDistanceJoint,
  spawnSpring,
  spawnRope,
  spawnCharacter,
  removeBody,
  bodyHandle,
  defineScene,
  encodeValue,
} = api

/** Every exported function, by name (the exports of package.json's entry points but render). */
const exported = /** @type {Record<string, Function>} */ ({})
for (const m of [api, joints, bounds, headless, systemsModule])
  for (const [k, v] of Object.entries(m)) if (typeof v === 'function') exported[k] = v

const tinyScene = defineScene({
  id: 'fuzz-tiny',
  title: 'fuzz',
  systems: rigidBodySystems,
  setup(world) {
    spawnBox(world, { x: 0, y: 0, width: 1, height: 1 })
  },
})

/**
 * The fixture: a small world running the rigid-body pipeline, with one of most kinds of
 * entity, and the ids the calls name.
 */
function fixture() {
  const world = createPhysicsWorld({ capacity: 96 })
  attachPipeline(world, rigidBodySystems)
  const ground = spawnBox(world, { x: 0, y: 5, width: 20, height: 1, type: 'static' })
  const box = spawnBox(world, { x: 0, y: 3, width: 1, height: 1 })
  const ball = spawnCircle(world, { x: 2, y: 3, radius: 0.4 })
  const cap = spawnCapsule(world, { x1: -3, y1: 3, x2: -2, y2: 3, radius: 0.2 })
  const compound = spawnCompound(world, {
    x: 4,
    y: 3,
    shapes: [
      { type: 'box', width: 1, height: 0.5 },
      { type: 'circle', x: 0.6, radius: 0.2 },
    ],
  })
  const joint = spawnDistanceJoint(world, { a: box, b: ball })
  const spring = spawnSpring(world, { a: ball, b: cap, k: 10 })
  const motor = api.spawnMotorJoint(world, { a: 0, b: cap, maxForce: 5, maxTorque: 1 })
  const rope = spawnRope(world, { from: { x: 6, y: 0 }, to: { x: 7, y: 0 }, segments: 2 })
  const character = spawnCharacter(world, { x: -5, y: 3 })
  // a chain under the ground's right end: smooth terrain in the fixture's queries and steps
  const chain = api.spawnChain(world, {
    points: [
      { x: 8, y: 4 },
      { x: 10, y: 4.5 },
      { x: 12, y: 4 },
    ],
  })
  const gone = spawnCircle(world, { x: 9, y: 0, radius: 0.1 })
  const goneHandle = bodyHandle(world, gone)
  removeBody(world, gone)
  step(world)
  const part = api.shapesOf(world, compound)[0]
  return {
    world,
    ground,
    box,
    ball,
    cap,
    compound,
    chain,
    joint,
    motor,
    spring,
    rope,
    character,
    gone,
    goneHandle,
    part,
  }
}

/** @typedef {ReturnType<typeof fixture>} Fix */

/** a small scene document: a floor, a ball, a box pinned to the ball */
function fuzzDoc() {
  return {
    format: 'bitphys-scene',
    version: 1,
    settings: { substeps: 4 },
    bodies: [
      { id: 'floor', shape: 'box', type: 'static', x: 0, y: 3, width: 8, height: 0.5 },
      { id: 'ball', shape: 'circle', x: 0, y: 0, radius: 0.3, label: 'b' },
      { id: 'crate', shape: 'box', x: 1, y: 0, width: 0.4, height: 0.4 },
    ],
    joints: [{ id: 'pin', kind: 'revolute', a: 'ball', b: 'crate', x: 0.5, y: 0 }],
    properties: {},
  }
}

/** The world's whole state (restore rebuilds a world from it bit for bit). */
const hash = (/** @type {any} */ world) => JSON.stringify(snapshot(world))

const opts = { mask: 0xffffffff, includeSensors: false }

/**
 * A valid call of every exported function: (fixture) => arguments. The fuzz mutates these.
 * @type {Record<string, (f: Fix) => unknown[]>}
 */
const VALID = {
  createPhysicsWorld: () => [{ capacity: 16, gravity: { x: 0, y: 9.81 } }],
  resolveSettings: () => [{ dt: 1 / 60, substeps: 4 }],
  warnOnce: (f) => [f.world, 'fuzz', 'a warning'],
  defineSystem: () => [{ name: 'fuzzSys', phase: 'forces', run() {} }],
  buildPipeline: () => [rigidBodySystems],
  attachPipeline: (f) => [f.world, rigidBodySystems],
  renderFrame: (f) => [f.world, 0.5],
  step: (f) => [f.world],
  stepN: (f) => [f.world, 2],
  createLoop: (f) => [f.world, { maxFrame: 0.25, maxStepsPerFrame: 4 }],
  checkFinite: (f) => [f.world],
  worldCounters: (f) => [f.world],
  solverThreads: (f) => [f.world],
  defineScene: () => [{ id: 'x', title: 'x', systems: rigidBodySystems, setup() {} }],
  loadScene: () => [tinyScene, { settings: { capacity: 16 } }],
  unloadScene: (f) => [f.world],
  resolveParams: () => [tinyScene, {}],
  runScene: () => [tinyScene, { steps: 2, settings: { capacity: 16 } }],
  snapshot: (f) => [f.world],
  restore: (f) => [snapshot(f.world), { systems: rigidBodySystems }],
  resourceState: () => ['level'],
  encodeValue: () => ['fuzz', { a: 1, b: [1, 2] }],
  decodeValue: () => ['fuzz', encodeValue('fuzz', { a: 1 })],
  spawnCircle: () => [{ x: 1, y: 1, radius: 0.3 }],
  spawnBox: () => [{ x: 1, y: 1, width: 1, height: 0.5, angle: 0.2 }],
  spawnPolygon: () => [{ x: 1, y: 1, vertices: [0, 0, 1, 0, 0, 1] }],
  spawnCapsule: () => [{ x1: 0, y1: 0, x2: 1, y2: 0, radius: 0.2 }],
  spawnSegment: () => [{ x1: 0, y1: 0, x2: 1, y2: 0 }],
  spawnParticle: () => [{ x: 1, y: 1, radius: 0.05 }],
  spawnPendulum: () => [{ length: 1, theta: 0.3 }],
  spawnSpring: (f) => [{ a: f.box, b: f.ball, k: 50, damping: 1 }],
  bodyHandle: (f) => [f.world, f.box],
  isAlive: (f) => [f.world, f.box],
  applyForce: (f) => [f.world, f.box, 1, 2, 0, 3],
  applyImpulse: (f) => [f.world, f.box, 1, 2],
  removeBody: (f) => [f.world, f.ball],
  spawnDistanceJoint: (f) => [{ a: f.box, b: f.ball, length: 1, hertz: 2, dampingRatio: 0.5 }],
  spawnRevoluteJoint: (f) => [{ a: f.box, b: f.ball, x: 1, y: 3 }],
  spawnWeldJoint: (f) => [{ a: f.box, b: f.ball, x: 1, y: 3 }],
  spawnPointerJoint: (f) => [{ b: f.box, x: 0, y: 2, maxForce: 100 }],
  spawnRopeJoint: (f) => [{ a: f.box, b: f.ball, length: 3 }],
  removeJoint: (f) => [f.world, f.joint],
  jointForce: (f) => [f.world, f.joint],
  setRevoluteJoint: (f) => [
    f.world,
    f.rope.joints[0],
    { enableMotor: true, motorSpeed: 1, maxMotorTorque: 2, enableLimit: true, lowerAngle: -1, upperAngle: 1 },
  ],
  jointMotorTorque: (f) => [f.world, f.joint],
  spawnPrismaticJoint: (f) => [
    {
      a: f.box,
      b: f.ball,
      axis: { x: 1, y: 1 },
      enableMotor: true,
      motorSpeed: 1,
      maxMotorForce: 5,
      enableLimit: true,
      lowerTranslation: -1,
      upperTranslation: 1,
    },
  ],
  setPrismaticJoint: (f) => [
    f.world,
    api.spawnPrismaticJoint(f.world, { a: 0, b: f.ball }),
    { enableSpring: true, hertz: 2, dampingRatio: 0.5, enableLimit: true, upperTranslation: 0.5 },
  ],
  spawnWheelJoint: (f) => [
    { a: f.box, b: f.ball, x: 2, y: 3, axis: { x: 0, y: 1 }, hertz: 4, enableMotor: true, maxMotorTorque: 3 },
  ],
  setWheelJoint: (f) => [
    f.world,
    api.spawnWheelJoint(f.world, { a: f.box, b: f.ball }),
    { enableMotor: true, motorSpeed: -3, maxMotorTorque: 2, enableLimit: true, lowerTranslation: -0.2 },
  ],
  jointMotorForce: (f) => [f.world, api.spawnPrismaticJoint(f.world, { a: 0, b: f.ball })],
  jointTranslation: (f) => [f.world, api.spawnWheelJoint(f.world, { a: 0, b: f.ball })],
  jointAngle: (f) => [f.world, f.rope.joints[0]],
  spawnMotorJoint: (f) => [
    { a: f.box, b: f.ball, linearOffset: { x: 1, y: 0 }, angularOffset: 0.5, maxForce: 20, maxTorque: 5 },
  ],
  setMotorJoint: (f) => [
    f.world,
    f.motor,
    { linearOffset: { x: 0.5, y: 1 }, maxForce: 10, correctionFactor: 0.5 },
  ],
  setJointBreak: (f) => [f.world, f.joint, { breakForce: 50, breakTorque: 20 }],
  spawnCompound: () => [{ x: 1, y: 1, shapes: [{ type: 'circle', radius: 0.2 }] }],
  spawnConcave: () => [{ x: 1, y: 1, vertices: [0, 0, 2, 0, 2, 2, 1, 1, 0, 2] }],
  spawnChain: () => [
    {
      points: [
        { x: -2, y: 1 },
        { x: 0, y: 1.5 },
        { x: 2, y: 1 },
      ],
      loop: false,
      friction: 0.5,
    },
  ],
  shapesOf: (f) => [f.world, f.compound],
  addShape: (f) => [f.world, f.compound, { type: 'circle', x: -0.6, radius: 0.2 }],
  removeShape: (f) => [f.world, f.part],
  bodyPose: (f) => [f.world, f.box],
  centerOfMass: (f) => [f.world, f.compound],
  worldCenterOfMass: (f) => [f.world, f.compound],
  worldPoint: (f) => [f.world, f.box, 0.5, 0],
  localPoint: (f) => [f.world, f.box, 0.5, 3],
  decomposePolygon: () => [[0, 0, 2, 0, 2, 2, 1, 1, 0, 2]],
  spawnRope: () => [{ from: { x: 0, y: -2 }, to: { x: 1, y: -2 }, segments: 2 }],
  removeRope: (f) => [f.world, f.rope],
  createDocument: () => [{ settings: { substeps: 4 }, properties: { title: 't' } }],
  validateDocument: () => [fuzzDoc()],
  checkDocument: () => [fuzzDoc()],
  buildDocument: (f) => [f.world, fuzzDoc()],
  serializeDocument: () => [fuzzDoc()],
  parseDocument: () => [JSON.stringify(fuzzDoc())],
  applyEdit: () => [fuzzDoc(), { op: 'setBody', id: 'ball', changes: { x: 1 } }],
  createHistory: () => [fuzzDoc(), { check: true }],
  sceneFromDocument: () => [fuzzDoc(), { systems: rigidBodySystems, id: 'doc' }],
  exportSceneModule: () => [fuzzDoc(), { id: 'doc', title: 'Doc' }],
  documentFromWorld: (f) => [f.world],
  spawnScreenBounds: () => [{ width: 10, height: 8, x: 0, y: 0, thickness: 1 }],
  contactsOf: (f) => [f.world, f.box, 'touching'],
  groundOf: (f) => [f.world, f.character, { maxSlope: 0.8 }],
  // outside a preSolve hook they throw, naming themselves (test/contact-modification.test.js
  // calls them inside one)
  setContactFriction: (f) => [f.world, 0.2],
  setContactRestitution: (f) => [f.world, 0.5],
  setContactTangentSpeed: (f) => [f.world, 2],
  explode: (f) => [f.world, { x: 0, y: 3, radius: 2, falloff: 1, impulsePerLength: 0.5, mask: 1 }],
  setSprite: (f) => [f.world, f.box, 'sprites/coin.png'],
  setLabel: (f) => [f.world, f.box, 'box'],
  setTint: (f) => [f.world, f.box, 0xff0000],
  spawnCharacter: () => [{ x: 1, y: 1, width: 0.8, height: 1.6 }],
  setCharacterInput: (f) => [f.world, f.character, 0.5, true],
  isGrounded: (f) => [f.world, f.character],
  defineActions: (f) => [f.world, { jump: ['Space'] }],
  isActionDown: (f) => [f.world, 'jump'],
  wasActionPressed: (f) => [f.world, 'jump'],
  wasActionReleased: (f) => [f.world, 'jump'],
  setVelocity: (f) => [f.world, f.box, 1, 0],
  setAngularVelocity: (f) => [f.world, f.box, 1],
  teleport: (f) => [f.world, f.box, { x: 1, y: 1, angle: 0 }],
  wake: (f) => [f.world, f.box],
  putToSleep: (f) => [f.world, f.box],
  keepAwake: (f) => [f.world, f.box, true],
  setBodyType: (f) => [f.world, f.box, 'kinematic'],
  setFixedRotation: (f) => [f.world, f.box, true],
  moveKinematic: (f) => [f.world, f.ground, 0, 5.1, 0],
  applyForceAtPoint: (f) => [f.world, f.box, 1, 0, 0, 3],
  applyImpulseAtPoint: (f) => [f.world, f.box, 1, 0, 0, 3],
  applyTorque: (f) => [f.world, f.box, 1],
  applyAngularImpulse: (f) => [f.world, f.box, 1],
  raycast: (f) => [f.world, { x: 0, y: -5, dx: 0, dy: 20 }],
  raycastAll: (f) => [f.world, { x: 0, y: -5, dx: 0, dy: 20 }],
  queryPoint: (f) => [f.world, 0, 3, opts],
  queryAABB: (f) => [f.world, -1, -1, 1, 4, opts],
  overlapShape: (f) => [f.world, { type: 'circle', radius: 0.5 }, { x: 0, y: 3, angle: 0 }, opts],
  shapeCast: (f) => [
    f.world,
    { type: 'circle', radius: 0.2 },
    { x: 0, y: -3, angle: 0 },
    { x: 0, y: 10 },
    opts,
  ],
  refreshQueries: (f) => [f.world],
  getIntegrator: () => ['verlet'],
  createIntegratorScratch: () => [4],
  stepEuler: () => [
    2,
    new Float64Array(2),
    new Float64Array(2),
    0.01,
    () => {},
    null,
    api.createIntegratorScratch(2),
  ],
  stepSemiImplicitEuler: () => [
    2,
    new Float64Array(2),
    new Float64Array(2),
    0.01,
    () => {},
    null,
    api.createIntegratorScratch(2),
  ],
  stepVerlet: () => [
    2,
    new Float64Array(2),
    new Float64Array(2),
    0.01,
    () => {},
    null,
    api.createIntegratorScratch(2),
  ],
  stepRK4: () => [
    2,
    new Float64Array(2),
    new Float64Array(2),
    0.01,
    () => {},
    null,
    api.createIntegratorScratch(2),
  ],
  agm: () => [1, 0.5],
  ellipticK: () => [0.5],
  jacobiSn: () => [0.3, 0.5],
  pendulumPeriod: () => [1, 9.81, 0.5],
  pendulumTheta: () => [0.3, 1, 9.81, 0.5],
  createRng: () => [42],
  checkOptions: () => ['fuzz', { a: 1 }, ['a']],
}

/**
 * Functions whose caller names itself in a `where` argument (at this index): their errors name
 * that caller when it is a non-empty string.
 * @type {Record<string, number>}
 */
const WHERE_ARG = { encodeValue: 0, decodeValue: 0, checkOptions: 0, resolveSettings: 1, decomposePolygon: 1 }

/** Functions that take the world first (a wrong world must be refused like any argument). */
const SPAWNS = new Set(
  Object.keys(VALID).filter(
    (k) => k.startsWith('spawn') && k !== 'spawnRope' && VALID[k].length <= 1 && k !== 'spawnSpring',
  ),
)
for (const k of ['spawnSpring', 'spawnRope', 'spawnCharacter', 'spawnScreenBounds']) SPAWNS.add(k)

/** The arguments of a valid call: the spawns' option object after the world. */
function validArgs(/** @type {string} */ name, /** @type {Fix} */ f) {
  const a = VALID[name](f)
  return SPAWNS.has(name) ? [f.world, ...a] : a
}

/** Wrong types and extreme values. */
const BAD = [
  undefined,
  null,
  Number.NaN,
  Number.POSITIVE_INFINITY,
  Number.NEGATIVE_INFINITY,
  1e200,
  -1e200,
  1e-300,
  2 ** 53,
  -1,
  0,
  -0,
  0.5,
  3,
  '1',
  '',
  'x',
  true,
  false,
  {},
  [],
  [1, 2],
  { x: Number.NaN, y: 0 },
  () => 0,
  1n,
]

const badValue = fc.constantFrom(...BAD)
/** What replaces an argument: a bad value, or (for world and id arguments) another entity. */
const argValue = fc.oneof(
  { weight: 4, arbitrary: badValue.map((v) => () => v) },
  {
    weight: 1,
    arbitrary: fc
      .constantFrom('box', 'ball', 'joint', 'spring', 'part', 'gone', 'goneHandle', 'world', 'ground')
      .map((k) => (/** @type {any} */ f) => f[k]),
  },
)

/**
 * One mutation of an argument list: replace an argument, drop the tail, or (for an object
 * argument) set a key to a bad value, delete a key or add an unknown key; keys of nested objects
 * (anchors, a rope's ends, a compound's parts) too.
 */
const mutation = fc.oneof(
  fc.record({ kind: fc.constant('arg'), i: fc.nat(7), v: argValue }),
  fc.record({ kind: fc.constant('truncate'), i: fc.nat(7) }),
  fc.record({ kind: fc.constant('set'), i: fc.nat(7), key: fc.nat(40), v: argValue }),
  fc.record({ kind: fc.constant('delete'), i: fc.nat(7), key: fc.nat(40) }),
  fc.record({
    kind: fc.constant('extra'),
    i: fc.nat(7),
    key: fc.constantFrom('thicknes', 'radius', 'k', 'x', 'foo', 'angle', 'toString', '__proto__'),
    v: argValue,
  }),
  fc.record({ kind: fc.constant('nested'), i: fc.nat(7), key: fc.nat(40), sub: fc.nat(40), v: argValue }),
)

/** @param {any} o */
const isPlain = (o) =>
  o !== null && typeof o === 'object' && !ArrayBuffer.isView(o) && !o.components && !Object.isFrozen(o)
/** @param {any} o @param {number} k */
const keyAt = (o, k) => {
  const keys = Object.keys(o)
  return keys.length ? keys[k % keys.length] : 'x'
}

/**
 * @param {unknown[]} args @param {any} m @param {Fix} f
 */
function mutate(args, m, f) {
  const out = args.map((a) => (isPlain(a) ? structuredCloneLoose(a) : a))
  const n = Math.max(out.length, 1)
  const i = m.i % (m.kind === 'arg' ? n + 1 : n)
  if (m.kind === 'arg') out[i] = m.v(f)
  else if (m.kind === 'truncate') out.length = i
  else if (isPlain(out[i])) {
    const o = /** @type {any} */ (out[i])
    if (m.kind === 'set') o[keyAt(o, m.key)] = m.v(f)
    else if (m.kind === 'delete') delete o[keyAt(o, m.key)]
    else if (m.kind === 'extra') Object.defineProperty(o, m.key, { value: m.v(f), enumerable: true })
    else {
      const inner = o[keyAt(o, m.key)]
      if (isPlain(inner)) inner[keyAt(inner, m.sub)] = m.v(f)
      else if (Array.isArray(inner) && inner.length && isPlain(inner[0]))
        inner[0][keyAt(inner[0], m.sub)] = m.v(f)
      else o[keyAt(o, m.key)] = m.v(f)
    }
  } else out[i] = m.v ? m.v(f) : undefined
  return out
}

/** A copy of plain option objects (arrays and nested objects too; functions and worlds kept). @returns {any} */
function structuredCloneLoose(/** @type {any} */ v) {
  if (Array.isArray(v)) return v.map(structuredCloneLoose)
  if (!isPlain(v)) return v
  /** @type {Record<string, unknown>} */
  const o = {}
  for (const k of Object.keys(v)) o[k] = structuredCloneLoose(v[k])
  return o
}

/** Every body's pose is finite (a call that was accepted left a world that can run). */
function finiteWorld(/** @type {any} */ world) {
  const c = world.components
  for (const e of world.q.bodies.dense)
    for (const v of [c.Position.x[e], c.Position.y[e], c.Angle.value[e], c.Velocity.x[e], c.Velocity.y[e]])
      if (!Number.isFinite(v)) return `body ${e} has ${v}`
  return ''
}

/**
 * Call `name` with mutated arguments; the outcome must be a success or an Error naming it.
 * @param {string} name @param {any[]} muts
 */
function probe(name, muts) {
  const f = fixture()
  let args = validArgs(name, f)
  for (const m of muts) args = mutate(args, m, f)
  const before = hash(f.world)
  /** @type {unknown} */
  let error = null
  try {
    exported[name](...args)
  } catch (e) {
    error = e
  }
  const shown = () => `${name}(${args.map(show).join(', ')})`
  if (error) {
    if (!(error instanceof Error) || error.constructor !== Error)
      throw new Error(`${shown()} threw a ${/** @type {any} */ (error)?.constructor?.name}: ${String(error)}`)
    const caller = args[WHERE_ARG[name] ?? -1]
    const named = typeof caller === 'string' && caller !== '' && error.message.startsWith(caller)
    if (!error.message.includes(name) && !named)
      throw new Error(`${shown()} threw an Error that does not name ${name}: ${error.message}`)
    if (hash(f.world) !== before) throw new Error(`${shown()} threw (${error.message}) but changed the world`)
    return
  }
  // accepted: the world must still step, to finite numbers (a world left without a pipeline
  // by a call such as unloadScene is not stepped)
  if (!f.world.pipeline) return
  try {
    step(f.world)
  } catch (e) {
    throw new Error(`${shown()} was accepted, then the next step threw: ${String(e)}`)
  }
  const bad = finiteWorld(f.world)
  if (bad) throw new Error(`${shown()} was accepted, then the next step left ${bad}`)
}

function show(/** @type {unknown} */ v) {
  if (typeof v === 'bigint') return `${v}n`
  if (typeof v === 'function') return 'fn'
  if (v && typeof v === 'object' && /** @type {any} */ (v).components) return 'world'
  if (ArrayBuffer.isView(v)) return v.constructor.name
  if (Number.isNaN(v)) return 'NaN'
  try {
    return JSON.stringify(v, (_k, x) =>
      typeof x === 'number' && !Number.isFinite(x)
        ? String(x)
        : typeof x === 'bigint'
          ? `${x}n`
          : x && typeof x === 'object' && typeof x.phase === 'string'
            ? `system ${x.name}`
            : x && typeof x === 'object' && x.format === 'bitphys-snapshot'
              ? 'a snapshot'
              : x && typeof x === 'object' && x.components
                ? 'world'
                : x,
    ).slice(0, 300)
  } catch {
    return String(v)
  }
}

describe('fuzz: every exported function refuses bad calls cleanly', () => {
  it('covers every exported function', () => {
    expect(Object.keys(exported).sort()).toEqual(Object.keys(VALID).sort())
  })
  it('the valid calls succeed', () => {
    for (const name of Object.keys(VALID)) probe(name, [])
  })
  for (const name of Object.keys(VALID)) {
    it(name, () => {
      fc.assert(
        fc.property(fc.array(mutation, { minLength: 1, maxLength: 2 }), (muts) => probe(name, muts)),
        { seed: 29, numRuns: 50 },
      )
    })
  }
})

// bitphys/worker: its functions start threads or talk to one, so they are fuzzed where they
// check their arguments, before a worker exists (the commands a worker runs are the library's
// functions above, and test/worker.test.js sends each kind of bad command across): every bad
// call throws or rejects with an Error naming the function.
describe('fuzz: bitphys/worker refuses bad arguments before it starts a worker', () => {
  const workerFns = Object.entries(workerModule).filter(([, v]) => typeof v === 'function')
  it('covers every exported function', () => {
    expect(workerFns.map(([k]) => k).sort()).toEqual(['createMirror', 'createWorkerWorld', 'hostWorld'])
  })
  const junk = fc.oneof(
    fc.constant(undefined),
    fc.constant(null),
    fc.constant(Number.NaN),
    fc.integer({ min: -5, max: 5 }),
    fc.string({ maxLength: 3 }),
    fc.constant([]),
    fc.constant(() => 0),
  )
  /** always refused: a scene that is no specifier, a flag that is no boolean, an unknown key */
  const badOptions = fc.oneof(
    fc.record({ scene: fc.oneof(fc.constant(''), fc.integer(), fc.constant(null), fc.constant({})) }),
    fc.record({
      scene: fc.constant('x'),
      paused: junk.filter((v) => typeof v !== 'boolean' && v !== undefined),
    }),
    fc.record({
      scene: fc.constant('x'),
      syncEvery: fc.oneof(fc.constant(-1), fc.constant(0.5), fc.constant('2')),
    }),
    fc.record({ scene: fc.constant('x'), shared: fc.oneof(fc.constant(1), fc.constant('yes')) }),
    fc.record({ scene: fc.constant('x'), sceen: junk }),
  )
  it('createWorkerWorld', async () => {
    await fc.assert(
      fc.asyncProperty(badOptions, async (o) => {
        await expect(workerModule.createWorkerWorld(/** @type {any} */ (o))).rejects.toThrow(
          /^createWorkerWorld: /,
        )
      }),
      { seed: 29, numRuns: 50 },
    )
  })
  it('createMirror', () => {
    fc.assert(
      fc.property(junk, junk, (ww, options) => {
        expect(() =>
          workerModule.createMirror(
            /** @type {any} */ (ww),
            /** @type {any} */ ({}),
            /** @type {any} */ (options ?? { x: 1 }),
          ),
        ).toThrow(/^createMirror: /)
      }),
      { seed: 29, numRuns: 50 },
    )
  })
  it('hostWorld', async () => {
    await fc.assert(
      fc.asyncProperty(
        fc.oneof(
          fc.record({ resolve: junk.filter((v) => typeof v !== 'function' && v !== undefined) }),
          fc.record({ port: fc.record({ postMessage: junk.filter((v) => typeof v !== 'function') }) }),
          fc.record({ prot: junk }),
        ),
        async (o) => {
          await expect(workerModule.hostWorld(/** @type {any} */ (o))).rejects.toThrow(/^hostWorld: /)
        },
      ),
      { seed: 29, numRuns: 50 },
    )
  })
})
