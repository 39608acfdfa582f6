// Scene documents (src/document.js, issue 31 item 7): the editor's model, headless and pure.
// Random edit sequences undo to the start and redo to the end; save → load gives the same
// document; the world built from a document equals the world built by the same API calls, bit for
// bit, and steps the same; a loader given damaged files names the first bad field and builds
// nothing.
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs'
import { join } from 'node:path'
import { pathToFileURL } from 'node:url'
import fc from 'fast-check'
import { describe, expect, it } from 'vitest'
import {
  applyEdit,
  attachPipeline,
  buildDocument,
  checkDocument,
  createDocument,
  createHistory,
  createPhysicsWorld,
  exportSceneModule,
  loadScene,
  parseDocument,
  runScene,
  sceneFromDocument,
  serializeDocument,
  keepAwake,
  setFixedRotation,
  spawnBox,
  spawnCircle,
  spawnCompound,
  spawnConcave,
  spawnRevoluteJoint,
  spawnWeldJoint,
  step,
} from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'

/** a static ramp, a box, a ball and a pendulum on a revolute joint, as edits */
function level() {
  const h = createHistory(createDocument({ settings: { substeps: 4 }, properties: { title: 'ramp' } }))
  h.apply({
    op: 'addBody',
    body: { id: 'ramp', shape: 'box', type: 'static', x: 0, y: 2, width: 12, height: 0.5, angle: 0.3 },
  })
  h.apply({
    op: 'addBody',
    body: { id: 'box', shape: 'box', x: -3, y: -1, width: 0.8, height: 0.8, friction: 0.4 },
  })
  h.apply({
    op: 'addBody',
    body: { id: 'ball', name: 'ball', shape: 'circle', x: -4, y: -2, radius: 0.3, density: 2 },
  })
  h.apply({ op: 'addBody', body: { id: 'bob', shape: 'circle', x: 3, y: -2, radius: 0.2 } })
  h.apply({ op: 'addJoint', joint: { id: 'pin', kind: 'revolute', a: null, b: 'bob', x: 2, y: -3 } })
  return h
}

/** a hammer: a compound of a box handle and a disc head, its rotation fixed */
const COMPOUND = /** @type {const} */ ({
  id: 'hammer',
  shape: 'compound',
  x: -1,
  y: -3,
  angle: 0.2,
  vx: 0.5,
  omega: 1,
  fixedRotation: true,
  shapes: [
    { type: 'box', x: 0, y: 0, width: 1.2, height: 0.2, friction: 0.3 },
    { type: 'circle', x: 0.7, y: 0, radius: 0.25, density: 3 },
    { type: 'polygon', x: -0.6, y: 0, vertices: [0, -0.2, 0.3, 0, 0, 0.2], layer: 2 },
  ],
})
/** an L-shaped concave outline, split into convex parts, kept awake */
const CONCAVE = /** @type {const} */ ({
  id: 'ell',
  shape: 'concave',
  x: 1,
  y: -4,
  keepAwake: true,
  vertices: [0, 0, 1, 0, 1, 0.3, 0.3, 0.3, 0.3, 1, 0, 1],
  density: 2,
})

/** every Float64Array and Int32Array of the component stores, as arrays @param {any} w */
function stores(w) {
  /** @type {Record<string, number[]>} */
  const out = {}
  for (const [c, comp] of Object.entries(w.components))
    for (const [f, arr] of Object.entries(/** @type {Record<string, unknown>} */ (comp)))
      if (ArrayBuffer.isView(arr)) out[`${c}.${f}`] = Array.from(/** @type {Float64Array} */ (arr))
  return out
}

describe('scene documents', () => {
  it('the world built from a document is the world the same API calls build, bit for bit, and steps the same', () => {
    const doc = level().doc
    const a = createPhysicsWorld({ substeps: 4 })
    attachPipeline(a, rigidBodySystems)
    buildDocument(a, doc)
    const b = createPhysicsWorld({ substeps: 4 })
    attachPipeline(b, rigidBodySystems)
    spawnBox(b, { type: 'static', x: 0, y: 2, width: 12, height: 0.5, angle: 0.3 })
    spawnBox(b, { x: -3, y: -1, width: 0.8, height: 0.8, friction: 0.4 })
    spawnCircle(b, { x: -4, y: -2, radius: 0.3, density: 2 })
    const bob = spawnCircle(b, { x: 3, y: -2, radius: 0.2 })
    spawnRevoluteJoint(b, { a: 0, b: bob, x: 2, y: -3 })
    expect(stores(a)).toEqual(stores(b))
    for (let i = 0; i < 300; i++) {
      step(a)
      step(b)
    }
    expect(stores(a)).toEqual(stores(b))
  })

  it('compound and concave bodies (and fixed rotation, keep-awake) build the world spawnCompound and spawnConcave build, bit for bit, and step the same', () => {
    const h = level()
    h.apply({ op: 'addBody', body: COMPOUND })
    h.apply({ op: 'addBody', body: CONCAVE })
    h.apply({ op: 'addJoint', joint: { id: 'weld', kind: 'weld', a: 'hammer', b: 'ell', x: 0, y: -1 } })
    const a = createPhysicsWorld({ substeps: 4 })
    attachPipeline(a, rigidBodySystems)
    buildDocument(a, h.doc)
    const b = createPhysicsWorld({ substeps: 4 })
    attachPipeline(b, rigidBodySystems)
    spawnBox(b, { type: 'static', x: 0, y: 2, width: 12, height: 0.5, angle: 0.3 })
    spawnBox(b, { x: -3, y: -1, width: 0.8, height: 0.8, friction: 0.4 })
    spawnCircle(b, { x: -4, y: -2, radius: 0.3, density: 2 })
    const bob = spawnCircle(b, { x: 3, y: -2, radius: 0.2 })
    const { id: _h, shape: _s, fixedRotation: _f, ...hammer } = COMPOUND
    const ham = spawnCompound(b, /** @type {any} */ (hammer))
    setFixedRotation(b, ham, true)
    const { id: _c, shape: _t, keepAwake: _k, ...ell } = CONCAVE
    const el = spawnConcave(b, /** @type {any} */ (ell))
    keepAwake(b, el, true)
    spawnRevoluteJoint(b, { a: 0, b: bob, x: 2, y: -3 })
    spawnWeldJoint(b, { a: ham, b: el, x: 0, y: -1 })
    expect(stores(a)).toEqual(stores(b))
    for (let i = 0; i < 200; i++) {
      step(a)
      step(b)
    }
    expect(stores(a)).toEqual(stores(b))
    // the document's own messages for the new shapes name the part
    expect(() =>
      h.apply({ op: 'setBody', id: 'hammer', changes: { shapes: [{ type: 'hexagon', radius: 1 }] } }),
    ).toThrow(/bodies\[4\] \(hammer\): spawnCompound: shapes\[0\]\.type must be/)
    expect(() =>
      h.apply({ op: 'setBody', id: 'ell', changes: { vertices: [0, 0, 1, 1, 1, 0, 0, 1] } }),
    ).toThrow(/bodies\[5\] \(ell\): spawnConcave: /)
    expect(() => h.apply({ op: 'setBody', id: 'ell', changes: { fixedRotation: 1 } })).toThrow(
      /bodies\[5\]\.fixedRotation must be true or false, got 1/,
    )
  })

  it('played as a scene, the ball rolls down the ramp (runScene reads its position)', () => {
    const scene = sceneFromDocument(level().doc, { systems: rigidBodySystems })
    const start = /** @type {Record<string, number>} */ (runScene(scene, { steps: 0 }).metrics)
    const end = /** @type {Record<string, number>} */ (runScene(scene, { steps: 180 }).metrics)
    expect(end.bodies).toBe(4)
    expect(end['ball.x'] - start['ball.x']).toBeGreaterThan(1) // it rolled right, down the slope
    expect(end['ball.y']).toBeGreaterThan(start['ball.y'])
  })

  it('save → load gives the same document; a refused edit changes nothing', () => {
    const h = level()
    const text = serializeDocument(h.doc)
    expect(parseDocument(text)).toEqual(h.doc)
    const before = serializeDocument(h.doc)
    // the library's own validation judges the value, and its message names the item
    expect(() => h.apply({ op: 'setBody', id: 'ball', changes: { radius: -1 } })).toThrow(
      /bodies\[2\] \(ball\): spawnCircle: radius must be > 0/,
    )
    expect(() =>
      h.apply({ op: 'addJoint', joint: { id: 'j2', kind: 'weld', a: 'nobody', b: 'box' } }),
    ).toThrow(/joints\[1\]\.a must be a body id of the document/)
    expect(serializeDocument(h.doc)).toBe(before)
    // removing a body takes its joints; undo puts both back where they were
    h.apply({ op: 'removeBody', id: 'bob' })
    expect(h.doc.joints).toEqual([])
    h.undo()
    expect(serializeDocument(h.doc)).toBe(before)
  })

  // random edits: bodies added, changed, removed; joints between them; settings and properties
  const edit = fc.oneof(
    fc.record({
      op: fc.constant('addBody'),
      n: fc.nat(1000),
      shape: fc.constantFrom('circle', 'box', 'capsule', 'polygon', 'compound', 'concave'),
    }),
    fc.record({
      op: fc.constant('setBody'),
      n: fc.nat(1000),
      v: fc.double({ min: 0.1, max: 5, noNaN: true }),
    }),
    fc.record({ op: fc.constant('removeBody'), n: fc.nat(1000) }),
    fc.record({
      op: fc.constant('addJoint'),
      n: fc.nat(1000),
      kind: fc.constantFrom('distance', 'revolute', 'weld', 'prismatic', 'wheel', 'motor', 'rope'),
    }),
    fc.record({ op: fc.constant('removeJoint'), n: fc.nat(1000) }),
    fc.record({ op: fc.constant('setSettings'), n: fc.nat(1000) }),
  )

  /**
   * A random edit as a document edit (or null when it does not apply to this document).
   * @param {any} doc @param {any} r @param {number} k a counter for fresh ids
   * @returns {import('../src/document.js').DocumentEdit | null}
   */
  function toEdit(doc, r, k) {
    const bodies = doc.bodies
    const x = (r.n % 13) - 6,
      y = -((r.n >> 3) % 5)
    switch (r.op) {
      case 'addBody': {
        /** @type {Record<string, unknown>} */
        const shape = {
          circle: { radius: 0.3 },
          box: { width: 0.6, height: 0.4 },
          capsule: { x1: -0.3, y1: 0, x2: 0.3, y2: 0, radius: 0.1 },
          polygon: { vertices: [0, 0, 0.6, 0, 0.3, 0.5] },
          compound: {
            shapes: [
              { type: 'circle', radius: 0.2 },
              { type: 'box', x: 0.4, width: 0.4, height: 0.2 },
            ],
          },
          concave: { vertices: [0, 0, 0.6, 0, 0.6, 0.6, 0.3, 0.3, 0, 0.6] },
        }[/** @type {'circle'} */ (r.shape)]
        return {
          op: 'addBody',
          body: /** @type {any} */ ({
            id: `b${k}`,
            shape: r.shape,
            x,
            y,
            ...shape,
            ...(r.n % 4 === 0 ? { type: 'static' } : {}),
          }),
          index: r.n % (bodies.length + 1),
        }
      }
      case 'setBody':
        if (bodies.length === 0) return null
        return {
          op: 'setBody',
          id: bodies[r.n % bodies.length].id,
          changes: { x: r.v, friction: r.n % 2 ? r.v / 5 : null },
        }
      case 'removeBody':
        return bodies.length === 0 ? null : { op: 'removeBody', id: bodies[r.n % bodies.length].id }
      case 'addJoint': {
        if (bodies.length < 2) return null
        const a = bodies[r.n % bodies.length],
          b = bodies[(r.n * 7 + 1) % bodies.length]
        if (a.id === b.id || a.type === 'static' || b.type === 'static') return null
        /** @type {Record<string, unknown>} */
        const extra = {
          distance: {},
          rope: {},
          revolute: { x: 0, y: 0 },
          weld: {},
          prismatic: {},
          wheel: {},
          motor: { maxForce: 10 },
        }[/** @type {'weld'} */ (r.kind)]
        return {
          op: 'addJoint',
          joint: /** @type {any} */ ({ id: `j${k}`, kind: r.kind, a: a.id, b: b.id, ...extra }),
        }
      }
      case 'removeJoint':
        return doc.joints.length === 0
          ? null
          : { op: 'removeJoint', id: doc.joints[r.n % doc.joints.length].id }
      default:
        return {
          op: 'setSettings',
          changes: { substeps: 1 + (r.n % 8), gravity: r.n % 3 ? { x: 0, y: r.n % 20 } : null },
        }
    }
  }

  it('random edit sequences: undo all gives the start, redo all the end; save → load the same; every state builds', () => {
    fc.assert(
      fc.property(fc.array(edit, { minLength: 1, maxLength: 30 }), (plan) => {
        const h = createHistory(level().doc)
        const start = serializeDocument(h.doc)
        let applied = 0
        plan.forEach((r, k) => {
          const e = toEdit(h.doc, r, k)
          if (e === null) return
          h.apply(e)
          applied++
        })
        const end = serializeDocument(h.doc)
        expect(parseDocument(end)).toEqual(h.doc)
        for (let i = 0; i < applied; i++) h.undo()
        expect(serializeDocument(h.doc)).toBe(start)
        expect(h.canUndo).toBe(false)
        for (let i = 0; i < applied; i++) h.redo()
        expect(serializeDocument(h.doc)).toBe(end)
        checkDocument(h.doc)
      }),
      { numRuns: 60, seed: 31 },
    )
  })

  it('a damaged file: a clear error naming the first bad field, nothing built', () => {
    const good = serializeDocument(level().doc)
    /** @type {[string, RegExp][]} */
    const cases = [
      [good.slice(0, good.length / 2), /parseDocument: not JSON/],
      [good.replace('"bitphys-scene"', '"other"'), /format must be 'bitphys-scene'/],
      [good.replace('"version": 1', '"version": 9'), /version must be 1, got 9/],
      [good.replace('"shape": "circle"', '"shape": "hexagon"'), /bodies\[2\]\.shape must be one of/],
      [good.replace('"radius": 0.3', '"radius": "big"'), /bodies\[2\] \(ball\): spawnCircle: radius/],
      [good.replace('"id": "box"', '"id": "ramp"'), /bodies\[1\]\.id 'ramp' is used twice/],
      [good.replace('"b": "bob"', '"b": "ghost"'), /joints\[0\]\.b must be a body id of the document/],
      [good.replace('"substeps": 4', '"substeps": 0'), /settings: .*substeps/],
      [JSON.stringify({ ...JSON.parse(good), extra: 1 }), /unknown key 'extra'/],
      [JSON.stringify({ ...JSON.parse(good), bodies: { length: 1e9 } }), /bodies must be an array/],
    ]
    for (const [text, msg] of cases) expect(() => parseDocument(text), String(msg)).toThrow(msg)
    // huge counts: refused before anything is built
    const huge = { ...JSON.parse(good), bodies: new Array(100001).fill(null) }
    expect(() => parseDocument(JSON.stringify(huge))).toThrow(
      /bodies may hold at most 100000 items, got 100001/,
    )
    // a compound's and a concave body's damaged fields are named through the library's own checks
    const h2 = level()
    h2.apply({ op: 'addBody', body: COMPOUND })
    h2.apply({ op: 'addBody', body: CONCAVE })
    const good2 = serializeDocument(h2.doc)
    /** @type {[string, RegExp][]} */
    const compoundCases = [
      [
        good2.replace('"type": "circle"', '"type": "star"'),
        /bodies\[4\] \(hammer\): spawnCompound: shapes\[1\]\.type/,
      ],
      [
        good2.replace('"radius": 0.25', '"radius": -1'),
        /bodies\[4\] \(hammer\): spawnCompound: shapes\[1\]\.radius/,
      ],
      [
        good2.replace('"shape": "concave"', '"shape": "concav"'),
        /bodies\[5\]\.shape must be one of .*compound, concave/,
      ],
      [
        good2.replace('"keepAwake": true', '"keepAwake": "yes"'),
        /bodies\[5\]\.keepAwake must be true or false/,
      ],
      [
        JSON.stringify({
          ...JSON.parse(good2),
          bodies: JSON.parse(good2).bodies.map((/** @type {any} */ b) =>
            b.id === 'ell' ? { ...b, vertices: [0, 0, 1, 1, 1, 0, 0, 1] } : b,
          ),
        }),
        /bodies\[5\] \(ell\): spawnConcave: vertices have no area/,
      ],
    ]
    for (const [text, msg] of compoundCases) expect(() => parseDocument(text), String(msg)).toThrow(msg)
    fc.assert(
      fc.property(fc.nat(good2.length - 1), fc.string({ maxLength: 3 }), (at, junk) => {
        const text = good2.slice(0, at) + junk + good2.slice(at + 1)
        try {
          checkDocument(parseDocument(text))
        } catch (err) {
          expect(err).toBeInstanceOf(Error)
          expect(String(/** @type {Error} */ (err).message)).toMatch(/^[\w]+|^(bodies|joints|settings)/)
        }
      }),
      { numRuns: 200, seed: 31 },
    )
    // fuzz: any byte-level damage gives an Error with a message, or a document that checks
    fc.assert(
      fc.property(fc.nat(good.length - 1), fc.string({ maxLength: 3 }), (at, junk) => {
        const text = good.slice(0, at) + junk + good.slice(at + 1)
        try {
          checkDocument(parseDocument(text))
        } catch (err) {
          expect(err).toBeInstanceOf(Error)
          expect(String(/** @type {Error} */ (err).message)).toMatch(/^[\w]+|^(bodies|joints|settings)/)
        }
      }),
      { numRuns: 200, seed: 31 },
    )
  })

  it('applyEdit refuses malformed edits by name and never changes the document it is given', () => {
    const doc = level().doc
    const before = serializeDocument(doc)
    for (const [e, msg] of /** @type {[any, RegExp][]} */ ([
      [{ op: 'explode' }, /applyEdit: unknown op explode/],
      [{ op: 'setBody', id: 'nope', changes: {} }, /no body with id nope/],
      [{ op: 'setBody', id: 'ball', changes: { id: 'x' } }, /cannot change an id/],
      [
        { op: 'addBody', body: { id: 'n', shape: 'circle', radius: 1 }, index: 99 },
        /index must be an integer 0..4/,
      ],
      [null, /an edit must be/],
    ]))
      expect(() => applyEdit(doc, e)).toThrow(msg)
    expect(serializeDocument(doc)).toBe(before)
  })
})

describe('export to a scene module', () => {
  it('the exported defineScene module builds the world the document builds, bit for bit, and is refused by name when the id is bad', async () => {
    const h = level()
    h.apply({
      op: 'setBody',
      id: 'box',
      changes: { label: 'crate', tint: 0xff8800, sprite: 'sprites/coin.png' },
    })
    h.apply({
      op: 'addBody',
      body: { id: '3-odd.id', shape: 'capsule', x: 1, y: -1, x1: -0.3, y1: 0, x2: 0.3, y2: 0, radius: 0.1 },
    })
    h.apply({ op: 'addJoint', joint: { id: 'rod', kind: 'distance', a: 'box', b: '3-odd.id' } })
    h.apply({ op: 'addBody', body: COMPOUND })
    h.apply({ op: 'addBody', body: CONCAVE })
    h.apply({
      op: 'addJoint',
      joint: {
        id: 'hinge',
        kind: 'revolute',
        a: 'hammer',
        b: 'ell',
        localAnchorA: { x: 0.5, y: 0 },
        localAnchorB: { x: 0, y: 0 },
        referenceAngle: 0.1,
      },
    })
    const source = exportSceneModule(h.doc, { id: 'ramp-level' })
    expect(source).toContain('spawnCompound(world, ')
    expect(source).toContain('spawnConcave(world, ')
    expect(source).toContain('setFixedRotation(world, hammer, true)')
    // the sprites the bodies show are the scene's assets (setSprite takes no other)
    expect(source).toContain('assets: ["sprites/coin.png"]')
    expect(source).toContain('export default defineScene({')
    // written inside the repository so that 'bitphys' resolves to this package
    const dir = mkdtempSync(join(new URL('.', import.meta.url).pathname, '.export-'))
    try {
      const file = join(dir, 'ramp-level.js')
      writeFileSync(file, source)
      const scene = (await import(pathToFileURL(file).href)).default
      expect(scene.id).toBe('ramp-level')
      const a = loadScene(scene)
      const b = loadScene(sceneFromDocument(h.doc, { systems: rigidBodySystems }))
      expect(stores(a)).toEqual(stores(b))
      for (let i = 0; i < 120; i++) {
        step(a)
        step(b)
      }
      expect(stores(a)).toEqual(stores(b))
    } finally {
      rmSync(dir, { recursive: true, force: true })
    }
    expect(() => exportSceneModule(h.doc, { id: 'Bad Id' })).toThrow(/exportSceneModule: id must match/)
  })
})
