// documentFromWorld (src/document-capture.js): a live world as a scene document. Judged against
// the world itself, field by field from the component stores (test/helpers/world-fields.js):
// every bundled scene that is a pure layout, captured at load and rebuilt, is the same world
// (bit for bit where the rebuild retraces the spawn arithmetic, within 1e-12 where a spawn
// function recomputes a stored value from the options) and steps the same; a captured moving
// world tracks the original; random documents built, captured and built again give the same
// world; every joint kind keeps every option; what a document cannot express is named.
import { hasComponent } from 'bitecs'
import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import { SCENES } from '../scenes/index.js'
import {
  buildDocument,
  checkDocument,
  createPhysicsWorld,
  documentFromWorld,
  jointAngle,
  jointTranslation,
  loadScene,
  sceneFromDocument,
  spawnBox,
  spawnCircle,
  spawnDistanceJoint,
  spawnMotorJoint,
  spawnParticle,
  spawnPendulum,
  spawnPointerJoint,
  spawnPrismaticJoint,
  spawnRevoluteJoint,
  spawnRopeJoint,
  spawnSpring,
  spawnWeldJoint,
  spawnWheelJoint,
  attachPipeline,
  putToSleep,
  setBodyType,
  setFixedRotation,
  setLabel,
  setVelocity,
  spawnCompound,
  teleport,
  setTint,
  keepAwake,
  step,
} from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'
import { bodyFields, compareFields, jointFields } from './helpers/world-fields.js'

/**
 * The bundled scenes whose systems are not just the rigid-body pipeline, and the systems of
 * their own that make them more than a layout (a document has no systems of its own).
 */
const NOT_PURE = {
  pendulum: 'pendulumMotion, trackPendulumPeriod (an angle-space pendulum)',
  'pendulum-rigid': 'pendulumMotion, trackPendulumPeriod, trackRigidPendulum',
  'newtons-cradle': 'resolveImpacts in place of the contact solve',
  collisions: 'recordFirstImpacts, trackMaxRise (and its own step list)',
  circles: 'resolveImpacts in place of the contact solve',
  rope: 'warnUnstableSprings, holdRopeEnd, integrateParticles, groundPlane (particles on springs)',
  maze: 'tiltJoystick, tiltGravity, mazeRules',
  platformer:
    'updateActions, platformerInput, movePlatform, controlCharacters, oneWayPlatform, platformerRules',
  slingshot: 'updateActions, aimSling, scoreHits',
  car: 'updateActions, driveCar',
  mechanisms: 'updateActions, feedCrates, watchBridge',
  ragdolls: 'trackLimits',
}
/** the pure layouts: their systems are rigidBodySystems, by name */
const PURE = ['pyramid', 'rain', 'rope-crate', 'sat']

/**
 * Compares every captured body and joint of world a (through the capture's entities) with the
 * same id in world b (ids: id → entity, as buildDocument returns).
 * @param {any} a @param {ReturnType<typeof documentFromWorld>} cap @param {any} b
 * @param {Map<string, number>} ids
 */
function compareWorlds(a, cap, b, ids) {
  const nameA = new Map([...cap.entities].map(([k, v]) => [v, k]))
  const nameB = new Map([...ids].map(([k, v]) => [v, k]))
  /** @type {{ id: string, shape: string, inexact: string[], worst: number, worstField: string }[]} */
  const bodies = cap.doc.bodies.map((body) => ({
    id: body.id,
    shape: body.shape,
    ...compareFields(
      bodyFields(a, /** @type {number} */ (cap.entities.get(body.id))),
      bodyFields(b, /** @type {number} */ (ids.get(body.id))),
    ),
  }))
  const joints = cap.doc.joints.map((j) => ({
    id: j.id,
    kind: j.kind,
    ...compareFields(
      jointFields(
        a,
        /** @type {number} */ (cap.entities.get(j.id)),
        (e) => /** @type {string} */ (nameA.get(e)),
      ),
      jointFields(b, /** @type {number} */ (ids.get(j.id)), (e) => /** @type {string} */ (nameB.get(e))),
    ),
  }))
  const worst = Math.max(0, ...bodies.map((r) => r.worst), ...joints.map((r) => r.worst))
  return { bodies, joints, worst }
}

/** @param {any} doc the document as a scene, loaded: the world and its id → entity map */
function rebuild(doc) {
  const w = loadScene(sceneFromDocument(doc, { systems: rigidBodySystems }))
  const ids = new Map(
    Object.entries(/** @type {any} */ (w.resources.document).ids).map(([k, v]) => [k, Number(v)]),
  )
  return { w, ids }
}

/** what a rebuilt body may differ in, by shape, and why (the rest must be bit for bit) */
const RECOMPUTED = {
  // the spawn path is retraced: nothing may differ
  circle: /^$/,
  box: /^$/,
  // spawnCapsule measures the length from the endpoints again (p2 − p1 = −2·p1 here, not the
  // original x2 − x1): the mass, the inertia and the bounding radius may differ by ulps
  capsule: /^(mass\.|shape0\.boundRadius$)/,
  // spawnPolygon recentres the (centred) vertices again, about a centroid of ~1e-17
  polygon: /./,
  // spawnCompound places the centre at origin + R·c, the origin being centre − R·c: ulps; a
  // polygon part is recentred again; the mass sums the recomputed areas
  compound: /./,
  concave: /./,
  chain: /./,
}

/** asserts a comparison: within 1e-12, and bit for bit outside RECOMPUTED @param {ReturnType<typeof compareWorlds>} r @param {string} what */
function expectSameWorld(r, what) {
  for (const b of r.bodies) {
    expect(b.worst, `${what} ${b.id} (${b.shape}) ${b.worstField}`).toBeLessThanOrEqual(1e-12)
    const allowed = RECOMPUTED[/** @type {'circle'} */ (b.shape)]
    const unexpected = b.inexact.filter((f) => !allowed.test(f))
    expect(unexpected, `${what} ${b.id} (${b.shape})`).toEqual([])
  }
  // every joint option is kept as given (local anchors, axis, reference angle): bit for bit
  for (const j of r.joints) expect(j.inexact, `${what} ${j.id} (${j.kind})`).toEqual([])
}

describe('documentFromWorld: the bundled scenes that are pure layouts', () => {
  it('every bundled scene is captured as a valid document, naming what it leaves out; the pure layouts are the scenes whose systems are rigidBodySystems', async () => {
    const rb = rigidBodySystems.map((s) => s.name).join(',')
    /** @type {string[]} */
    const pure = []
    /** @type {Record<string, string[]>} */
    const left = {}
    for (const entry of SCENES) {
      const scene = (await entry.load()).default
      const world = loadScene(scene)
      const cap = documentFromWorld(world)
      checkDocument(cap.doc)
      // what it holds is the scene's layout as loaded, to the bit or within 1e-12 (RECOMPUTED)
      const { w: b, ids } = rebuild(cap.doc)
      expectSameWorld(compareWorlds(world, cap, b, ids), `${entry.id} at load`)
      left[entry.id] = [...new Set(cap.skipped.map((s) => s.reason.replace(/ [(:].*/, '')))]
      const names = scene.systems.map((/** @type {any} */ s) => s.name)
      if (names.join(',') === rb) pure.push(entry.id)
      else {
        expect(NOT_PURE, entry.id).toHaveProperty([entry.id])
        // the systems named in the table are the scene's own
        const own = names.filter((/** @type {string} */ n) => !rb.split(',').includes(n))
        for (const n of own) expect(NOT_PURE[/** @type {'maze'} */ (entry.id)], entry.id).toContain(n)
      }
    }
    expect(pure).toEqual(PURE)
    expect(pure.length + Object.keys(NOT_PURE).length).toBe(SCENES.length)
    // the angle-space bobs, the spring rope's particles and springs, the platformer's controller
    expect(left.pendulum).toEqual(['pendulum bob'])
    expect(left['pendulum-rigid']).toEqual(['pendulum bob'])
    expect(left.rope.sort()).toEqual(['particle', 'spring'])
    expect(left.platformer).toEqual(['character controller'])
    expect(left.pyramid).toEqual([])
  })

  for (const id of PURE)
    it(`${id}: captured at load and rebuilt, every body and joint is the original's; after 120 steps too`, async () => {
      const scene = (await /** @type {any} */ (SCENES.find((s) => s.id === id)).load()).default
      const a = loadScene(scene)
      const cap = documentFromWorld(a)
      checkDocument(cap.doc)
      // nothing of a pure layout is left out; a spawnRope rope's bookkeeping is named
      for (const s of cap.skipped) expect(s.reason).toMatch(/^rope bookkeeping \(spawnRope\)/)
      const { w: b, ids } = rebuild(cap.doc)
      expect(cap.doc.bodies.length).toBe(ids.size - cap.doc.joints.length)
      expectSameWorld(compareWorlds(a, cap, b, ids), `${id} at load`)
      for (let i = 0; i < 120; i++) {
        step(a)
        step(b)
      }
      const after = compareWorlds(a, cap, b, ids)
      if (id === 'pyramid' || id === 'rain') {
        // boxes and circles only, spawned in entity order: the same world, so the same steps
        for (const r of [...after.bodies, ...after.joints]) expect(r.inexact, `${id} ${r.id}`).toEqual([])
      } else {
        // capsules' masses (rope-crate) and polygons' vertices (sat) differ by ulps at load;
        // the contact and joint solves carry that along, far below anything visible
        expect(after.worst).toBeLessThan(1e-8)
      }
    })
})

describe('documentFromWorld: a world in motion', () => {
  for (const id of ['pyramid', 'rope-crate', 'sat'])
    it(`${id}: stepped 60 steps, captured, rebuilt and both stepped 60 more, the rebuilt world tracks the original`, async () => {
      const scene = (await /** @type {any} */ (SCENES.find((s) => s.id === id)).load()).default
      const a = loadScene(scene)
      for (let i = 0; i < 60; i++) step(a)
      const cap = documentFromWorld(a)
      const { w: b, ids } = rebuild(cap.doc)
      // the state at the capture: positions, velocities, joint options as in the world
      expectSameWorld(compareWorlds(a, cap, b, ids), `${id} at capture`)
      for (let i = 0; i < 60; i++) {
        step(a)
        step(b)
      }
      // not bit for bit: a document has no run-time state, so the rebuilt world's contacts and
      // joints start without the impulses the original warm-starts from (and its sleeping bodies
      // are awake; rope-crate's rope also loses its pins' push limit, the rope bookkeeping), so
      // the first substeps differ by about a step's sag, g·dt² ≈ 3 mm, per cold constraint in a
      // chain (measured: pyramid 1.5 mm, rope-crate 11 mm, sat 0.4 mm); 2 cm is a box's tenth
      let worst = 0
      const P = a.components.Position,
        Q = b.components.Position
      for (const body of cap.doc.bodies) {
        const ea = /** @type {number} */ (cap.entities.get(body.id)),
          eb = /** @type {number} */ (ids.get(body.id))
        worst = Math.max(worst, Math.hypot(P.x[ea] - Q.x[eb], P.y[ea] - Q.y[eb]))
      }
      expect(worst).toBeLessThan(0.02)
    })
})

/** random document bodies of every shape, with random options */
const bodyArb = fc
  .record({
    shape: fc.constantFrom('circle', 'box', 'capsule', 'polygon', 'compound', 'concave', 'chain'),
    x: fc.double({ min: -8, max: 8, noNaN: true }),
    y: fc.double({ min: -8, max: 8, noNaN: true }),
    angle: fc.double({ min: -4, max: 4, noNaN: true }),
    size: fc.double({ min: 0.1, max: 2, noNaN: true }),
    type: fc.constantFrom('dynamic', 'dynamic', 'static', 'kinematic'),
    vx: fc.double({ min: -5, max: 5, noNaN: true }),
    omega: fc.double({ min: -3, max: 3, noNaN: true }),
    massBy: fc.constantFrom('density', 'mass', 'default'),
    density: fc.double({ min: 0.1, max: 10, noNaN: true }),
    friction: fc.double({ min: 0, max: 1, noNaN: true }),
    restitution: fc.double({ min: 0, max: 1, noNaN: true }),
    layer: fc.integer({ min: 0, max: 0xffffffff }),
    group: fc.integer({ min: -5, max: 5 }),
    flags: fc.nat(255),
    color: fc.integer({ min: 0, max: 0xffffff }),
    n: fc.integer({ min: 3, max: 8 }),
    parts: fc.integer({ min: 1, max: 3 }),
  })
  .map((r) => {
    const s = r.size
    /** @type {Record<string, unknown>} */
    const body = { shape: r.shape, x: r.x, y: r.y }
    const flag = (/** @type {number} */ bit) => (r.flags & bit) !== 0
    const poly = Array.from(
      { length: 2 * r.n },
      (_, i) => (i % 2 === 0 ? Math.cos : Math.sin)((2 * Math.PI * (i >> 1)) / r.n + 0.3) * s,
    )
    if (r.shape === 'chain') {
      body.points = [
        { x: -3 * s, y: 0 },
        { x: -s, y: 0.5 * s },
        { x: s, y: 0.2 },
        { x: 3 * s, y: s },
      ]
      if (flag(1)) body.loop = true
    } else {
      body.angle = r.angle
      if (r.type !== 'dynamic') body.type = r.type
      else if (r.massBy === 'density') body.density = r.density
      else if (r.massBy === 'mass') body.mass = r.density
      if (r.type !== 'static') Object.assign(body, { vx: r.vx, omega: r.omega })
      if (flag(2)) body.bullet = true
      if (flag(4)) body.linearDrag = 0.5
      if (flag(8)) body.gravityScale = -0.5
      if (flag(16)) body.tangentSpeed = 1.5
      if (flag(32) && r.shape !== 'compound' && r.shape !== 'concave') body.sensor = true
      if (flag(64)) body.fixedRotation = true
    }
    Object.assign(body, { friction: r.friction, restitution: r.restitution, layer: r.layer, group: r.group })
    if (flag(128))
      Object.assign(body, { color: r.color, renderLayer: -2, alpha: 0.5, label: 'L', tint: r.color })
    if (r.shape === 'circle') body.radius = s
    else if (r.shape === 'box') Object.assign(body, { width: s, height: 0.7 * s })
    else if (r.shape === 'capsule') Object.assign(body, { x1: -s, y1: 0.1, x2: s, y2: -0.2, radius: 0.3 * s })
    else if (r.shape === 'polygon') body.vertices = poly
    else if (r.shape === 'concave') body.vertices = [0, 0, 2, 0, 2, 2, 1, 2, 1, 1, 0, 1].map((v) => v * s)
    else if (r.shape === 'compound')
      body.shapes = [
        { type: 'circle', x: s, y: 0, radius: 0.5 * s, density: r.density },
        { type: 'box', x: -s, y: 0.2, width: s, height: 0.5 * s, angle: r.angle, friction: 0.1 },
        { type: 'polygon', x: 0, y: s, vertices: poly, layer: 2 },
        { type: 'capsule', x1: 0, y1: 0, x2: s, y2: s, radius: 0.2 * s, sensor: true, density: 1 },
      ].slice(0, r.parts + 1)
    return body
  })

/** random joints between the document's dynamic bodies (indices taken modulo their count) */
const jointArb = fc.record({
  kind: fc.constantFrom('distance', 'rope', 'revolute', 'weld', 'prismatic', 'wheel', 'motor'),
  a: fc.nat(100),
  b: fc.nat(100),
  toWorld: fc.boolean(),
  on: fc.boolean(),
  v: fc.double({ min: 0.1, max: 3, noNaN: true }),
})

/**
 * @param {Record<string, unknown>[]} bodies @param {{ kind: string, a: number, b: number, toWorld: boolean, on: boolean, v: number }[]} joints
 */
function makeDoc(bodies, joints) {
  const docBodies = bodies.map((b, i) => /** @type {Record<string, any>} */ ({ id: `b${i}`, ...b }))
  const dyn = docBodies.filter((b) => b.shape !== 'chain' && b.type === undefined)
  /** @type {any[]} */
  const docJoints = []
  if (dyn.length >= 2)
    joints.forEach((j, k) => {
      const a = j.toWorld ? null : dyn[j.a % dyn.length].id
      const b = dyn[j.b % dyn.length].id
      if (a === b) return
      const on = j.on
      /** @type {Record<string, unknown>} */
      const o = /** @type {Record<string, Record<string, unknown>>} */ ({
        distance: { length: j.v, hertz: on ? 2 : 0, collideConnected: on, breakForce: 1e6 },
        rope: { length: j.v, collideConnected: !on },
        revolute: {
          x: j.v,
          y: 0,
          enableMotor: on,
          motorSpeed: j.v,
          maxMotorTorque: 5,
          enableLimit: !on,
          lowerAngle: -j.v,
          upperAngle: j.v,
          enableSpring: on,
          hertz: 3,
          breakTorque: 1e5,
        },
        weld: { collideConnected: on },
        prismatic: {
          axis: { x: 1, y: j.v },
          enableLimit: true,
          lowerTranslation: -j.v,
          upperTranslation: j.v,
          enableMotor: on,
          maxMotorForce: 10,
        },
        wheel: { axis: { x: 0, y: 1 }, hertz: j.v, enableMotor: on, maxMotorTorque: 3 },
        motor: { maxForce: 10, maxTorque: 2, correctionFactor: 0.5 },
      })[j.kind]
      docJoints.push({ id: `j${k}`, kind: j.kind, a, b, ...o })
    })
  return {
    format: 'bitphys-scene',
    version: 1,
    settings: { substeps: 2, gravity: { x: 1, y: 5 } },
    bodies: docBodies,
    joints: docJoints,
    properties: {},
  }
}

describe('documentFromWorld: random documents', () => {
  it('a random document built, captured and built again is the same world (bit for bit on the spawn path)', () => {
    /** what the runs covered: shapes and joint kinds */
    const seen = new Set()
    fc.assert(
      fc.property(
        fc.array(bodyArb, { minLength: 1, maxLength: 8 }),
        fc.array(jointArb, { maxLength: 5 }),
        (bodies, joints) => {
          const doc = /** @type {any} */ (makeDoc(bodies, joints))
          let ok = true
          try {
            checkDocument(doc)
          } catch {
            ok = false // e.g. a dynamic compound whose parts all weigh nothing, or a joint the library refuses
          }
          fc.pre(ok)
          for (const x of [
            ...doc.bodies.map((/** @type {any} */ b) => b.shape),
            ...doc.joints.map((/** @type {any} */ j) => j.kind),
          ])
            seen.add(x)
          const a = createPhysicsWorld({ substeps: 2, gravity: { x: 1, y: 5 } })
          buildDocument(a, doc)
          const cap = documentFromWorld(a)
          expect(cap.skipped).toEqual([])
          expect(cap.doc.settings).toEqual({ substeps: 2, gravity: { x: 1, y: 5 } })
          checkDocument(cap.doc)
          const b = createPhysicsWorld(/** @type {any} */ (cap.doc.settings))
          const ids = buildDocument(b, cap.doc)
          expectSameWorld(compareWorlds(a, cap, b, ids), 'rebuilt')
        },
      ),
      { numRuns: 150, seed: 31 },
    )
    expect([...seen].sort()).toEqual(
      ['box', 'capsule', 'chain', 'circle', 'compound', 'concave', 'polygon']
        .concat(['distance', 'motor', 'prismatic', 'revolute', 'rope', 'weld', 'wheel'])
        .sort(),
    )
  })
})

describe('documentFromWorld: joints', () => {
  it('every joint kind, with its limits, motor, spring and break limits set and its bodies moved, is rebuilt with every option to the bit', () => {
    const w = createPhysicsWorld({ gravity: { x: 0, y: 9.81 } })
    attachPipeline(w, rigidBodySystems)
    const box = (/** @type {number} */ x, /** @type {number} */ y) =>
      spawnBox(w, { x, y, width: 0.5, height: 0.3, angle: 0.1 * x })
    const ball = (/** @type {number} */ x, /** @type {number} */ y) => spawnCircle(w, { x, y, radius: 0.2 })
    const [b1, b2, b3, b4, b5, b6, b7, b8] = [
      box(0, 0),
      ball(1, 0),
      box(3, 0),
      box(4, 0.5),
      box(6, 0),
      ball(6, 1),
    ].concat([box(9, 0), ball(9.5, -1)])
    spawnDistanceJoint(w, {
      a: 0,
      b: b1,
      anchorA: { x: 0, y: -2 },
      localAnchorB: { x: 0.2, y: 0.1 },
      length: 1.5,
      hertz: 4,
      dampingRatio: 0.3,
      breakForce: 1e4,
    })
    spawnRopeJoint(w, { a: b1, b: b2, length: 1.2, collideConnected: false, breakTorque: 50 })
    spawnRevoluteJoint(w, {
      a: b2,
      b: b3,
      x: 2,
      y: 0,
      collideConnected: true,
      enableMotor: true,
      motorSpeed: 1.5,
      maxMotorTorque: 4,
      enableLimit: true,
      lowerAngle: -0.5,
      upperAngle: 0.75,
      enableSpring: true,
      hertz: 2,
      dampingRatio: 0.4,
      breakForce: 1e5,
      breakTorque: 1e3,
    })
    spawnWeldJoint(w, { a: b3, b: b4, x: 3.5, y: 0.25, breakForce: 2e5 })
    spawnPrismaticJoint(w, {
      a: 0,
      b: b5,
      axis: { x: 1, y: 0.5 },
      enableLimit: true,
      lowerTranslation: -1,
      upperTranslation: 0.5,
      enableMotor: true,
      motorSpeed: 0.3,
      maxMotorForce: 20,
      enableSpring: true,
      hertz: 1.5,
      dampingRatio: 0.2,
    })
    spawnWheelJoint(w, {
      a: b5,
      b: b6,
      axis: { x: 0.2, y: 1 },
      hertz: 3,
      dampingRatio: 0.5,
      enableLimit: true,
      lowerTranslation: -0.2,
      upperTranslation: 0.3,
      enableMotor: true,
      motorSpeed: -4,
      maxMotorTorque: 6,
      collideConnected: true,
    })
    spawnMotorJoint(w, {
      a: b7,
      b: b8,
      linearOffset: { x: 0.5, y: -0.5 },
      angularOffset: 0.3,
      maxForce: 30,
      maxTorque: 5,
      correctionFactor: 0.6,
      breakForce: 5e4,
    })
    // moved: the anchors drift apart and the angles leave the reference angles behind
    for (let i = 0; i < 40; i++) step(w)
    const cap = documentFromWorld(w)
    expect(cap.skipped).toEqual([])
    expect(cap.doc.joints.map((j) => j.kind)).toEqual([
      'distance',
      'rope',
      'revolute',
      'weld',
      'prismatic',
      'wheel',
      'motor',
    ])
    const rev = cap.doc.joints[2]
    expect(rev).toMatchObject({
      enableMotor: true,
      enableLimit: true,
      enableSpring: true,
      collideConnected: true,
    })
    const { w: b, ids } = rebuild(cap.doc)
    expectSameWorld(compareWorlds(w, cap, b, ids), 'joints')
    // read through the public API too: the same joint angles and translations
    for (const j of cap.doc.joints) {
      const ja = /** @type {number} */ (cap.entities.get(j.id)),
        jb = /** @type {number} */ (ids.get(j.id))
      if (['revolute', 'weld', 'prismatic', 'wheel'].includes(j.kind))
        expect(jointAngle(b, jb), j.kind).toBe(jointAngle(w, ja))
      if (j.kind === 'prismatic' || j.kind === 'wheel')
        expect(jointTranslation(b, jb), j.kind).toBe(jointTranslation(w, ja))
    }
  })
})

describe('the joint options a capture writes (localAnchorA/B, referenceAngle, localAxisA)', () => {
  it('are kept as given, and refused by name when they contradict the world point or axis', () => {
    const w = createPhysicsWorld()
    const a = spawnBox(w, { x: 0, y: 0, width: 1, height: 1, angle: 0.3 })
    const b = spawnCircle(w, { x: 2, y: 0, radius: 0.3 })
    const local = {
      localAnchorA: { x: 0.1, y: -0.2 },
      localAnchorB: { x: 0.3, y: 0.4 },
      referenceAngle: 1.25,
    }
    const J = w.components.Joint
    for (const spawn of [spawnRevoluteJoint, spawnWeldJoint, spawnPrismaticJoint, spawnWheelJoint]) {
      const j = spawn(w, /** @type {any} */ ({ a, b, ...local }))
      expect(
        [J.localAx[j], J.localAy[j], J.localBx[j], J.localBy[j], J.referenceAngle[j]],
        spawn.name,
      ).toEqual([0.1, -0.2, 0.3, 0.4, 1.25])
      expect(() => spawn(w, /** @type {any} */ ({ a, b, x: 1, y: 0, ...local })), spawn.name).toThrow(
        new RegExp(
          `^${spawn.name}: give x, y \\(a world point\\) or localAnchorA and localAnchorB, not both`,
        ),
      )
      expect(
        () => spawn(w, /** @type {any} */ ({ a, b, ...local, referenceAngle: 'up' })),
        spawn.name,
      ).toThrow(new RegExp(`^${spawn.name}: referenceAngle`))
    }
    // one local anchor: the other side is the world point (x, y)
    const half = spawnRevoluteJoint(w, { a, b, x: 1, y: 0, localAnchorB: { x: 0, y: 0 } })
    expect([J.localBx[half], J.localBy[half]]).toEqual([0, 0])
    expect(J.referenceAngle[half]).toBe(-0.3) // the bodies' angle difference, as before
    // the axis in a's frame, kept to the bit when it is a unit vector, else normalised
    const u = { x: Math.cos(0.7), y: Math.sin(0.7) }
    const p = spawnPrismaticJoint(w, { a, b, localAxisA: u })
    expect([J.axisX[p], J.axisY[p]]).toEqual([u.x, u.y])
    const q = spawnWheelJoint(w, { a, b, localAxisA: { x: 0, y: 2 } })
    expect([J.axisX[q], J.axisY[q]]).toEqual([0, 1])
    expect(() => spawnPrismaticJoint(w, { a, b, axis: { x: 1, y: 0 }, localAxisA: u })).toThrow(
      /^spawnPrismaticJoint: give axis \(a world direction\) or localAxisA \(in a's frame\), not both/,
    )
    expect(() => spawnWheelJoint(w, { a, b, localAxisA: { x: 0, y: 0 } })).toThrow(
      /^spawnWheelJoint: localAxisA must be a direction \(a non-zero vector\), got/,
    )
  })
})

describe('documentFromWorld: what a document cannot express', () => {
  it('particles, springs, pendulum bobs, pointer joints and joints to them are named in skipped; sleeping bodies come back awake; labels, tints, fixed rotation and keep-awake are kept', () => {
    const w = createPhysicsWorld()
    attachPipeline(w, rigidBodySystems)
    const floor = spawnBox(w, { type: 'static', x: 0, y: 3, width: 10, height: 0.5 })
    const crate = spawnBox(w, { x: 0, y: 2.5, width: 0.5, height: 0.5 })
    const ball = spawnCircle(w, { x: 2, y: 0, radius: 0.3 })
    const dot = spawnParticle(w, { x: 1, y: 1 })
    const spring = spawnSpring(w, { a: ball, b: crate, k: 10 })
    const bob = spawnPendulum(w, { pivotX: -3, length: 1, theta: 0.5 })
    const pin = spawnRevoluteJoint(w, { a: bob, b: ball, x: 2, y: 0 })
    const drag = spawnPointerJoint(w, { b: ball, x: 2, y: 0 })
    setLabel(w, crate, 'crate')
    setTint(w, crate, 0x112233)
    setFixedRotation(w, ball, true)
    keepAwake(w, ball, true)
    putToSleep(w, crate)
    expect(hasComponent(w, crate, w.components.Sleeping)).toBe(true)
    const cap = documentFromWorld(w)
    const reasons = new Map(cap.skipped.map((s) => [s.entity, s.reason]))
    expect(reasons.get(dot)).toMatch(/^particle \(spawnParticle\)/)
    expect(reasons.get(spring)).toMatch(/^spring \(spawnSpring\)/)
    expect(reasons.get(bob)).toMatch(/^pendulum bob \(spawnPendulum\)/)
    expect(reasons.get(pin)).toMatch(/^revolute joint to body \d+, which is skipped/)
    expect(reasons.get(drag)).toMatch(/^pointer joint/)
    expect(cap.skipped.length).toBe(5)
    expect([...cap.entities.values()]).toEqual([floor, crate, ball])
    const [, c, bl] = cap.doc.bodies
    expect(c).toMatchObject({ label: 'crate', tint: 0x112233 })
    expect(bl).toMatchObject({ fixedRotation: true, keepAwake: true })
    const { w: b, ids } = rebuild(cap.doc)
    expectSameWorld(compareWorlds(w, cap, b, ids), 'skips')
    // the sleeping crate is captured awake (a document has no sleep state)
    expect(hasComponent(b, /** @type {number} */ (ids.get(c.id)), b.components.Sleeping)).toBe(false)
  })

  it('bodies changed while the world ran (setBodyType, teleport, setVelocity) are captured as they are now', () => {
    const w = createPhysicsWorld()
    attachPipeline(w, rigidBodySystems)
    // a static compound whose parts weigh nothing, made dynamic: its parts count at 1 kg/m²
    const gate = spawnCompound(w, {
      type: 'static',
      x: 1,
      y: 1,
      shapes: [
        { type: 'box', width: 1, height: 0.2, density: 0 },
        { type: 'circle', x: 0.6, radius: 0.2, density: 0 },
      ],
    })
    const crate = spawnBox(w, { type: 'static', x: -2, y: 0, width: 0.5, height: 0.5, density: 3 })
    const ball = spawnCircle(w, { x: 4, y: 0, radius: 0.3 })
    setBodyType(w, gate, 'dynamic')
    setBodyType(w, crate, 'dynamic')
    teleport(w, ball, { x: 5, y: -1, angle: 0.4 })
    setVelocity(w, ball, 2, -3)
    step(w)
    const cap = documentFromWorld(w)
    checkDocument(cap.doc)
    expect(cap.doc.bodies.map((b) => b.type ?? 'dynamic')).toEqual(['dynamic', 'dynamic', 'dynamic'])
    const { w: b, ids } = rebuild(cap.doc)
    const r = compareWorlds(w, cap, b, ids)
    // the gate's parts are written at 1 kg/m² (their Material.density in the world stays 0)
    const gateRow = /** @type {any} */ (r.bodies[0])
    expect(
      gateRow.inexact.filter(
        (/** @type {string} */ f) => !/^(shape\d\.density|pose\.|velocity\.|mass\.)/.test(f),
      ),
    ).toEqual([])
    const g = /** @type {number} */ (ids.get('body1'))
    for (const k of /** @type {const} */ (['mass', 'inertia'])) {
      const want = w.components.Mass[k][gate]
      expect(Math.abs(b.components.Mass[k][g] - want) / want, k).toBeLessThanOrEqual(1e-12)
    }
    expectSameWorld({ ...r, bodies: r.bodies.slice(1) }, 'changed')
  })

  it('a value that is not a world is refused, naming the function and the value', () => {
    expect(() => documentFromWorld(/** @type {any} */ ({ components: {} }))).toThrow(
      /^documentFromWorld: world must be a world made by createPhysicsWorld, got /,
    )
    expect(() => documentFromWorld(/** @type {any} */ (42))).toThrow(/^documentFromWorld: .* got 42/)
  })
})
