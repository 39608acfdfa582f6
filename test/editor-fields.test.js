// The scene editor's inspector schema (src/app/editor/fields.js, issue 31 item 3), headless.
// The expected options come from the library itself: each spawn function's and resolveSettings'
// own list of valid keys (the message of an unknown key). For every field, a wrong-typed value
// goes through the undo history and is refused with a message naming the field (so the field
// writes an option the library validates); a valid one is accepted and builds; an empty one
// removes the key.
import { describe, expect, it } from 'vitest'
import {
  buildDocument,
  createDocument,
  createHistory,
  createPhysicsWorld,
  DEFAULT_SETTINGS,
  spawnCompound,
  spawnConcave,
} from '../src/index.js'
import {
  degreesText,
  editFor,
  fieldsFor,
  MIXED,
  optionsOf,
  renamePropertyEdit,
  SETTING_FIELDS,
  toRadians,
} from '../src/app/editor/fields.js'

/** @typedef {import('../src/document.js').SceneDocument} SceneDocument */
/** @typedef {import('../src/app/editor/fields.js').Field} Field */

/** the list of "valid ones are a, b, c" in a library message @param {() => unknown} fn */
function validKeys(fn) {
  try {
    fn()
  } catch (err) {
    const m = /valid (?:ones|settings) are (.*)$/.exec(/** @type {Error} */ (err).message)
    if (m) return m[1].split(', ').sort()
    throw err
  }
  throw new Error('no error')
}

/** the message fn throws ('' when it does not) @param {() => unknown} fn */
function refusal(fn) {
  try {
    fn()
  } catch (err) {
    return /** @type {Error} */ (err).message
  }
  return ''
}

/** a document with one item @param {any} body @param {any} [joint] @returns {SceneDocument} */
function docWith(body, joint) {
  const h = createHistory(createDocument({ properties: { title: 't' } }))
  h.apply({ op: 'addBody', body })
  if (joint) {
    h.apply({ op: 'addBody', body: { id: 'q', shape: 'circle', radius: 0.5, x: 2 } })
    h.apply({ op: 'addBody', body: { id: 'r', shape: 'circle', radius: 0.5, x: 4 } })
    h.apply({ op: 'addJoint', joint })
  }
  return h.doc
}

const BODIES = /** @type {Record<string, any>} */ ({
  circle: { id: 'p', shape: 'circle', radius: 0.5 },
  box: { id: 'p', shape: 'box', width: 1, height: 0.5 },
  capsule: { id: 'p', shape: 'capsule', x1: -0.5, y1: 0, x2: 0.5, y2: 0, radius: 0.2 },
  polygon: { id: 'p', shape: 'polygon', vertices: [0, 0, 1, 0, 0.5, 1] },
  chain: {
    id: 'p',
    shape: 'chain',
    points: [
      { x: -2, y: 0 },
      { x: 0, y: 1 },
      { x: 2, y: 0 },
    ],
  },
})

/** a valid input per option and the document value it must store: [text, value] */
const VALID = /** @type {Record<string, [unknown, unknown]>} */ ({
  name: ['ball', 'ball'],
  label: ['hello', 'hello'],
  sprite: ['sprites/coin.png', 'sprites/coin.png'],
  tint: ['#00ff80', 0x00ff80],
  radius: ['0.7', 0.7],
  width: ['2', 2],
  height: ['1.5', 1.5],
  x1: ['-1', -1],
  y1: ['0.25', 0.25],
  x2: ['1', 1],
  y2: ['-0.25', -0.25],
  vertices: ['0, 0; 2, 0; 1, 1.5', [0, 0, 2, 0, 1, 1.5]],
  points: [
    '-3, 0; 0, 1; 3, 0; 0, 3',
    [
      { x: -3, y: 0 },
      { x: 0, y: 1 },
      { x: 3, y: 0 },
      { x: 0, y: 3 },
    ],
  ],
  loop: [true, true],
  x: ['3', 3],
  y: ['-2', -2],
  angle: ['90', Math.PI / 2],
  vx: ['1.5', 1.5],
  vy: ['-1', -1],
  omega: ['2', 2],
  type: ['static', 'static'],
  material: ['wood', 'wood'],
  density: ['2.5', 2.5],
  mass: ['3', 3],
  friction: ['0.2', 0.2],
  restitution: ['0.4', 0.4],
  restitutionThreshold: ['0.5', 0.5],
  tangentSpeed: ['2', 2],
  linearDrag: ['0.1', 0.1],
  angularDrag: ['0.2', 0.2],
  gravityScale: ['0.5', 0.5],
  bullet: [true, true],
  sensor: [true, true],
  sticky: [true, true],
  fixedRotation: [true, true],
  keepAwake: [true, true],
  referenceAngle: ['30', Math.PI / 6],
  localAxisA: ['0, 1', { x: 0, y: 1 }],
  layer: ['0x2', 2],
  mask: ['6', 6],
  group: ['-3', -3],
  color: ['#ff0000', 0xff0000],
  renderLayer: ['4', 4],
  alpha: ['0.5', 0.5],
  visible: [false, false],
  // joints
  anchorA: ['0.1, 0.2', { x: 0.1, y: 0.2 }],
  anchorB: ['2.1, 0', { x: 2.1, y: 0 }],
  localAnchorA: ['0.1, 0', { x: 0.1, y: 0 }],
  localAnchorB: ['-0.1, 0', { x: -0.1, y: 0 }],
  length: ['1.5', 1.5],
  hertz: ['2', 2],
  dampingRatio: ['0.5', 0.5],
  collideConnected: [true, true],
  breakForce: ['100', 100],
  breakTorque: ['50', 50],
  enableMotor: [true, true],
  motorSpeed: ['1', 1],
  maxMotorTorque: ['10', 10],
  maxMotorForce: ['10', 10],
  enableLimit: [true, true],
  lowerAngle: ['-45', -Math.PI / 4],
  upperAngle: ['45', Math.PI / 4],
  lowerTranslation: ['-1', -1],
  upperTranslation: ['1', 1],
  enableSpring: [true, true],
  axis: ['1, 1', { x: 1, y: 1 }],
  linearOffset: ['1, 0', { x: 1, y: 0 }],
  angularOffset: ['30', Math.PI / 6],
  maxForce: ['10', 10],
  maxTorque: ['10', 10],
  correctionFactor: ['0.5', 0.5],
  a: ['', null],
  b: ['r', 'r'],
})

/** a wrong value per field kind (text the library refuses) @param {Field} f */
function wrong(f) {
  if (f.option === 'label') return 'x'.repeat(201)
  if (f.option === 'sprite') return '../secret.png'
  if (f.option === 'a' || f.option === 'b') return 'nobody'
  return (
    { number: 'abc', angle: 'abc', bool: 'abc', select: 'zzz', color: 'zzz' }[
      /** @type {'number'} */ (f.kind)
    ] ?? 'abc'
  )
}

/** item id's value of the field's option @param {SceneDocument} doc @param {string} id @param {Field} f */
function stored(doc, id, f) {
  const item = /** @type {Record<string, unknown>} */ (
    [...doc.bodies, ...doc.joints].find((x) => x.id === id)
  )
  return item[f.option]
}

/**
 * Every field of the selection: a wrong value is refused naming it and changes nothing, a valid
 * one is stored (and builds), an empty one removes the key.
 * @param {SceneDocument} doc @param {string} id
 */
function checkEveryField(doc, id) {
  const fields = fieldsFor(doc, [id]).filter((f) => f.option !== 'properties' && !f.readOnly)
  for (const f of fields) {
    const h = createHistory(doc)
    // (a name is any string: there is no wrong one to type)
    if (f.option !== 'name') {
      const bad = wrong(f)
      const msg = refusal(() => h.apply(editFor(h.doc, [id], f.key, bad)))
      expect(msg, `${f.key}: ${JSON.stringify(bad).slice(0, 20)} refused`).not.toBe('')
      expect(msg, f.key).toMatch(new RegExp(`(^|[ :.(])${f.option}\\b`))
      expect(h.doc).toEqual(doc)
    }
    expect(VALID[f.option], `a valid value for ${f.option}`).toBeDefined()
    const [text, value] = VALID[f.option]
    h.apply(editFor(h.doc, [id], f.key, text))
    expect(stored(h.doc, id, f), f.key).toEqual(value)
    buildDocument(createPhysicsWorld(), h.doc)
    if (f.kind === 'bool' || f.option === 'a' || f.option === 'b') continue
    const e = editFor(h.doc, [id], f.key, '')
    expect(e, f.key).toEqual({ op: id === 'j' ? 'setJoint' : 'setBody', id, changes: { [f.option]: null } })
    // required options (radius, width …) cannot be removed: the library says so
    const gone = refusal(() => h.apply(e))
    if (gone === '') expect(stored(h.doc, id, f), f.key).toBeUndefined()
    else expect(gone, f.key).toMatch(new RegExp(`(^|[ :.(])${f.option}\\b`))
  }
}

describe('inspector fields (src/app/editor/fields.js)', () => {
  for (const [shape, body] of Object.entries(BODIES))
    it(`a ${shape} has a field for every option its spawn function takes, each judged by the library`, () => {
      const doc = docWith(body)
      const lib = validKeys(() => createHistory(doc).apply({ op: 'setBody', id: 'p', changes: { zzz: 1 } }))
      expect(optionsOf('body', shape).sort()).toEqual(lib)
      const keys = fieldsFor(doc, ['p']).map((f) => f.option)
      for (const k of [...lib, 'name', 'label', 'sprite', 'tint', 'fixedRotation', 'keepAwake'])
        expect(keys, k).toContain(k)
      checkEveryField(doc, 'p')
    })

  for (const kind of ['distance', 'rope', 'revolute', 'weld', 'prismatic', 'wheel', 'motor'])
    it(`a ${kind} joint has a field for every option, each judged by the library; bodies a and b are selects`, () => {
      const joint = { id: 'j', kind, a: 'p', b: 'q', ...(kind === 'revolute' ? { x: 1, y: 0 } : {}) }
      const doc = docWith({ id: 'p', shape: 'circle', radius: 0.5 }, joint)
      const lib = validKeys(() => createHistory(doc).apply({ op: 'setJoint', id: 'j', changes: { zzz: 1 } }))
      expect(['a', 'b', ...optionsOf('joint', kind)].sort()).toEqual(lib)
      const fields = fieldsFor(doc, ['j'])
      const a = /** @type {Field} */ (fields.find((f) => f.key === 'a'))
      expect(a.kind).toBe('select')
      expect(a.value).toBe('p')
      expect(a.options?.map((o) => o.value)).toEqual(['', 'p', 'q', 'r'])
      checkEveryField(doc, 'j')
    })

  it('compound and concave bodies: every option of spawnCompound / spawnConcave, parts shown read-only', () => {
    const w = createPhysicsWorld()
    const parts = [
      { type: 'circle', radius: 0.3 },
      { type: 'box', x: 1, width: 1, height: 0.5 },
    ]
    const lib = validKeys(() => spawnCompound(w, /** @type {any} */ ({ shapes: parts, zzz: 1 })))
    expect(optionsOf('body', 'compound').sort()).toEqual(lib)
    const verts = [0, 0, 2, 0, 2, 2, 1, 1, 0, 2]
    expect(optionsOf('body', 'concave').sort()).toEqual(
      validKeys(() => spawnConcave(w, /** @type {any} */ ({ vertices: verts, zzz: 1 }))),
    )
    // the document model that stores them is another part of issue 31: judge the edits with the
    // spawn functions directly
    const doc = /** @type {any} */ ({
      ...createDocument(),
      bodies: [
        // density given: a sensor compound has no mass unless it is
        { id: 'c', shape: 'compound', shapes: parts, density: 1 },
        { id: 'v', shape: 'concave', vertices: verts, density: 1 },
      ],
    })
    const summary = /** @type {Field} */ (fieldsFor(doc, ['c']).find((f) => f.key === 'shapes'))
    expect(summary.readOnly).toBe(true)
    expect(summary.value).toBe('1. circle r 0.3 m at (0, 0)\n2. box 1 × 0.5 m at (1, 0)')
    expect(() => editFor(doc, ['c'], 'shapes', 'x')).toThrow(/shapes is read-only/)
    for (const [id, spawn] of /** @type {const} */ ([
      ['c', spawnCompound],
      ['v', spawnConcave],
    ])) {
      const body = doc.bodies.find((/** @type {any} */ b) => b.id === id)
      const { id: _i, shape: _s, ...base } = body
      for (const f of fieldsFor(doc, [id])) {
        if (
          f.readOnly ||
          ['name', 'label', 'sprite', 'tint', 'fixedRotation', 'keepAwake'].includes(f.option)
        )
          continue
        const bad = wrong(f)
        const msg = refusal(() => {
          const e = /** @type {any} */ (editFor(doc, [id], f.key, bad))
          spawn(createPhysicsWorld(), { ...base, ...e.changes })
        })
        expect(msg, f.key).toMatch(new RegExp(`(^|[ :.(])${f.option}\\b`))
        const e = /** @type {any} */ (editFor(doc, [id], f.key, VALID[f.option][0]))
        expect(e.changes[f.option], f.key).toEqual(VALID[f.option][1])
        // (a dynamic sensor compound weighs nothing unless its parts have densities: static here)
        spawn(createPhysicsWorld(), {
          ...base,
          ...e.changes,
          ...(f.option === 'sensor' ? { type: 'static' } : {}),
        })
      }
    }
  })

  it('nothing selected: every world setting and the title, judged by resolveSettings', () => {
    const doc = docWith(BODIES.circle)
    const lib = validKeys(() => createHistory(doc).apply({ op: 'setSettings', changes: { zzz: 1 } }))
    expect(lib).toEqual(Object.keys(DEFAULT_SETTINGS).sort())
    expect(
      SETTING_FIELDS.map((k) => k.split('.')[0])
        .filter((k, i, a) => a.indexOf(k) === i)
        .sort(),
    ).toEqual(lib)
    const fields = fieldsFor(doc, [])
    expect(fields[0]).toMatchObject({ key: 'properties.title', value: 't' })
    /** @type {Record<string, [unknown, unknown]>} */
    const valid = {
      dt: ['0.01', 0.01],
      substeps: ['8', 8],
      integrator: ['rk4', 'rk4'],
      capacity: ['20000', 20000],
      workers: ['2', 2],
      lengthUnit: ['2', 2],
      broadphase: ['grid', 'grid'],
      frictionMixing: ['min', 'min'],
      restitutionMixing: ['mean', 'mean'],
    }
    for (const f of fields.filter((g) => g.key.startsWith('settings.'))) {
      const h = createHistory(doc)
      const msg = refusal(() => h.apply(editFor(h.doc, [], f.key, wrong(f))))
      expect(msg, f.key).toMatch(new RegExp(`(^|[ :.(])${f.key.slice(9)}\\b`))
      expect(h.doc).toEqual(doc)
      const [text, value] =
        valid[f.option] ?? (f.kind === 'bool' ? [f.value !== true, f.value !== true] : ['0.25', 0.25])
      h.apply(editFor(h.doc, [], f.key, text))
      const got = /** @type {any} */ (h.doc.settings)[f.option]
      if (f.option === 'gravity') expect(got[f.key.slice(-1)]).toBe(0.25)
      else expect(got, f.key).toEqual(value)
      buildDocument(createPhysicsWorld(), h.doc)
    }
    // gravity: one component set keeps the other; back to the default removes the setting
    const h = createHistory(doc)
    h.apply(editFor(h.doc, [], 'settings.gravity.x', '2'))
    expect(h.doc.settings.gravity).toEqual({ x: 2, y: 9.81 })
    h.apply(editFor(h.doc, [], 'settings.gravity.x', ''))
    expect(h.doc.settings).toEqual({})
    expect(fieldsFor(h.doc, []).find((f) => f.key === 'settings.substeps')?.placeholder).toBe('4')
  })

  it('several items: the common fields, mixed values shown as mixed, one batch edit undone in one step', () => {
    const h = createHistory(docWith({ ...BODIES.circle, friction: 0.1 }))
    h.apply({ op: 'addBody', body: { id: 'b2', shape: 'box', width: 1, height: 1, friction: 0.3, x: 3 } })
    h.apply({ op: 'addBody', body: { id: 'b3', shape: 'box', width: 1, height: 1, friction: 0.3, x: 6 } })
    const before = h.doc
    const fields = fieldsFor(before, ['p', 'b2', 'b3'])
    const keys = fields.map((f) => f.key)
    expect(keys).toContain('friction')
    expect(keys).not.toContain('radius')
    expect(keys).not.toContain('width')
    expect(fields.find((f) => f.key === 'friction')).toMatchObject({
      mixed: true,
      value: '',
      placeholder: MIXED,
    })
    expect(fields.find((f) => f.key === 'y')).toMatchObject({ mixed: false, value: '' })
    expect(fieldsFor(before, ['b2', 'b3']).find((f) => f.key === 'width')).toMatchObject({ value: '1' })
    const e = editFor(before, ['p', 'b2', 'b3'], 'friction', '0.25')
    expect(e.op).toBe('batch')
    h.apply(e)
    expect(h.doc.bodies.map((b) => b.friction)).toEqual([0.25, 0.25, 0.25])
    h.undo()
    expect(h.doc).toEqual(before)
    // a body's default colour is its type's
    expect(fieldsFor(before, ['p']).find((f) => f.key === 'color')?.placeholder).toBe('#4fc3f7')
    expect(fieldsFor(before, ['p', 'b2']).find((f) => f.key === 'x')).toMatchObject({ mixed: true })
    // bodies with joints: only the name is common
    h.apply({ op: 'addJoint', joint: { id: 'j', kind: 'weld', a: 'p', b: 'b2', name: 'glue' } })
    expect(fieldsFor(h.doc, ['p', 'j']).map((f) => f.key)).toEqual(['name'])
    h.undo()
    // a value one item refuses changes none of them
    const msg = refusal(() => h.apply(editFor(h.doc, ['p', 'b2'], 'y', 'abc')))
    expect(msg).toMatch(/y must be a finite number, got abc \(a string\)/)
    expect(h.doc).toEqual(before)
  })

  it('angles: degrees shown, radians stored, the text shown converts back to the same double', () => {
    for (const d of [0, 15, 30, 45, 60, 90, 180, -90, 360]) expect(toRadians(d)).toBe((d * Math.PI) / 180)
    expect(toRadians(90)).toBe(Math.PI / 2)
    expect(degreesText(Math.PI / 2)).toBe('90')
    expect(degreesText(-Math.PI / 4)).toBe('-45')
    // an angle typed in degrees shows as typed
    for (const d of [17.5, 0.1, -33.3333, 1e-5, 123.456, 359.99, 7.123456789])
      expect(degreesText(toRadians(d)), String(d)).toBe(String(d))
    // one set in radians elsewhere: the shortest text that converts back exactly, when there is
    // one, else the nearest decimal of its degrees (0.3 rad is not toRadians of any double)
    for (const rad of [1, -2.5, 0.25]) expect(toRadians(Number(degreesText(rad))), String(rad)).toBe(rad)
    expect(Math.abs(toRadians(Number(degreesText(0.3))) - 0.3)).toBeLessThan(1e-16)
    const doc = docWith({ ...BODIES.box, angle: 0.3 })
    const f = /** @type {Field} */ (fieldsFor(doc, ['p']).find((g) => g.key === 'angle'))
    expect(f).toMatchObject({ kind: 'angle', unit: '°' })
    expect(Math.abs(toRadians(Number(f.value)) - 0.3)).toBeLessThan(1e-16)
    expect(editFor(doc, ['p'], 'angle', '180')).toEqual({
      op: 'setBody',
      id: 'p',
      changes: { angle: Math.PI },
    })
  })

  it('custom properties: add, edit, rename, remove (values JSON); bad JSON refused naming the key', () => {
    const h = createHistory(docWith(BODIES.circle))
    h.apply(editFor(h.doc, ['p'], 'properties.coins', '3'))
    h.apply(editFor(h.doc, ['p'], 'properties.tags', '["a", "b"]'))
    expect(h.doc.bodies[0].properties).toEqual({ coins: 3, tags: ['a', 'b'] })
    expect(
      fieldsFor(h.doc, ['p'])
        .filter((f) => f.option === 'properties')
        .map((f) => [f.key, f.value]),
    ).toEqual([
      ['properties.coins', '3'],
      ['properties.tags', '["a","b"]'],
    ])
    expect(() => editFor(h.doc, ['p'], 'properties.coins', '{oops')).toThrow(/properties\.coins must be JSON/)
    h.apply(renamePropertyEdit(h.doc, ['p'], 'coins', 'gold'))
    expect(h.doc.bodies[0].properties).toEqual({ gold: 3, tags: ['a', 'b'] })
    expect(() => renamePropertyEdit(h.doc, ['p'], 'gold', 'tags')).toThrow(/properties\.tags exists/)
    h.apply(editFor(h.doc, ['p'], 'properties.gold', ''))
    h.apply(editFor(h.doc, ['p'], 'properties.tags', ''))
    expect(h.doc.bodies[0].properties).toBeUndefined()
    // the document's own
    h.apply(editFor(h.doc, [], 'properties.level', '{"n": 2}'))
    h.apply(editFor(h.doc, [], 'properties.title', 'Ramp'))
    expect(h.doc.properties).toEqual({ title: 'Ramp', level: { n: 2 } })
    expect(fieldsFor(h.doc, []).find((f) => f.key === 'properties.level')).toMatchObject({ kind: 'json' })
  })

  it('a point or vertex list that cannot be read is refused naming the field; a key not in the selection too', () => {
    const doc = docWith(BODIES.polygon)
    expect(() => editFor(doc, ['p'], 'vertices', '0, 0; 1; 2, 2')).toThrow(
      /inspector: vertices point 2 must be two numbers 'x, y', got '1'/,
    )
    expect(() => editFor(doc, ['p'], 'radius', '1')).toThrow(/editFor: the selection p has no field 'radius'/)
    expect(() => fieldsFor(doc, ['ghost'])).toThrow(/no body or joint with id "ghost"/)
  })
})
