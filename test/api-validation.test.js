import { describe, expect, it } from 'vitest'
import {
  applyForce,
  applyImpulse,
  attachPipeline,
  bodyHandle,
  createPhysicsWorld,
  removeBody,
  restore,
  snapshot,
  spawnBox,
  spawnCapsule,
  spawnCharacter,
  spawnCircle,
  spawnCompound,
  spawnPolygon,
  spawnScreenBounds,
  spawnSegment,
  spawnSpring,
  step,
  stepN,
} from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'

// Issue 29, items 8 and 9: the cases the issue names, one by one. Every bad call throws an Error
// (not a TypeError) naming the function, the field and the value, and leaves the world's state
// (its snapshot) exactly as it was.

function world(capacity = 64) {
  const w = createPhysicsWorld({ capacity })
  attachPipeline(w, rigidBodySystems)
  spawnBox(w, { x: 0, y: 5, width: 20, height: 1, type: 'static' })
  return w
}

/**
 * @param {import('../src/world.js').PhysicsWorld} w @param {() => unknown} call @param {RegExp} msg
 */
function refused(w, call, msg) {
  const before = JSON.stringify(snapshot(w))
  /** @type {unknown} */
  let err = null
  try {
    call()
  } catch (e) {
    err = e
  }
  expect(err, 'the call must throw').toBeInstanceOf(Error)
  expect(/** @type {Error} */ (err).constructor).toBe(Error)
  expect(/** @type {Error} */ (err).message).toMatch(msg)
  expect(JSON.stringify(snapshot(w))).toBe(before)
}

describe('item 8: no coercion', () => {
  it('spawnBox({ x: "1" }) is refused (it landed at x = 10)', () => {
    const w = world()
    refused(
      w,
      () => spawnBox(w, /** @type {any} */ ({ x: '1', width: 1, height: 1 })),
      /^spawnBox: x .*got 1/,
    )
  })
  it('spawnBox({ x: true }) is refused (it landed at x = 1)', () => {
    const w = world()
    refused(
      w,
      () => spawnBox(w, /** @type {any} */ ({ x: true, width: 1, height: 1 })),
      /^spawnBox: x .*got true/,
    )
  })
  it('spawnPolygon({ x: "2" }) is refused (it landed at x = 20)', () => {
    const w = world()
    refused(
      w,
      () => spawnPolygon(w, /** @type {any} */ ({ x: '2', vertices: [0, 0, 1, 0, 0, 1] })),
      /^spawnPolygon: x .*got 2/,
    )
  })
  it('spawnCharacter({ x: "3" }) is refused (it landed at x = 30)', () => {
    const w = world()
    refused(w, () => spawnCharacter(w, /** @type {any} */ ({ x: '3', y: 0 })), /^spawnCharacter: x .*got 3/)
  })
  it('spawnScreenBounds({ x: "1" }) is refused', () => {
    const w = world()
    refused(
      w,
      () => spawnScreenBounds(w, /** @type {any} */ ({ x: '1', width: 10, height: 8 })),
      /^spawnScreenBounds: x .*got 1/,
    )
  })
})

describe('item 8: errors name the right function and field', () => {
  it('angle: NaN is reported as angle (not x)', () => {
    const w = world()
    refused(
      w,
      () => spawnBox(w, { x: 1, angle: Number.NaN, width: 1, height: 1 }),
      /^spawnBox: angle must be a finite number, got NaN/,
    )
  })
  it('spawnCharacter errors say spawnCharacter (not spawnBox)', () => {
    const w = world()
    refused(
      w,
      () => spawnCharacter(w, { x: 0, y: 0, color: -5 }),
      /^spawnCharacter: color must be 0xRRGGBB, got -5/,
    )
    refused(w, () => spawnCharacter(w, { x: 0, y: 1e300 }), /^spawnCharacter: y must be/)
  })
  it('spawnCapsule and spawnSegment name themselves', () => {
    const w = world()
    refused(
      w,
      () => spawnCapsule(w, { x1: 0, y1: 0, x2: 0, y2: 0, type: 'static' }),
      /^spawnCapsule: endpoints must differ/,
    )
    refused(
      w,
      () => spawnSegment(w, { x1: 0, y1: 0, x2: 0, y2: 0, radius: 0.2 }),
      /^spawnSegment: endpoints must differ/,
    )
  })
  it('a size of 1e200 is reported as a size (not as duplicate vertices)', () => {
    const w = world()
    refused(
      w,
      () => spawnBox(w, { width: 1e200, height: 1 }),
      /^spawnBox: width must be at most 1000000, got 1e\+200/,
    )
    refused(
      w,
      () => spawnBox(w, { width: 1, height: 1e200, type: 'static' }),
      /^spawnBox: height must be at most/,
    )
  })
  it('an outline is bounded as coordinates (1e9 m) and as a size across (1e6 m), not as a size from its origin', () => {
    const w = world()
    // level coordinates 1e6 m out are fine: the outline is 1 m across
    const far = 1e6
    const e = spawnPolygon(w, { vertices: [far, far, far + 1, far, far + 1, far + 1, far, far + 1] })
    expect(w.components.Position.x[e]).toBeCloseTo(far + 0.5, 6)
    refused(
      w,
      () => spawnPolygon(w, { vertices: [0, 0, 1e200, 0, 0, 1] }),
      /^spawnPolygon: vertices\[2\] must be within 1000000000 m of the body's origin, got 1e\+200/,
    )
    refused(
      w,
      () => spawnPolygon(w, { vertices: [0, 0, 3e6, 0, 0, 1] }),
      /^spawnPolygon: vertices must span at most 1000000 m, got 3000000/,
    )
    refused(
      w,
      () => spawnCompound(w, { shapes: [{ type: 'polygon', vertices: [0, 0, 1, 0, 0, 2e9] }] }),
      /^spawnCompound: shapes\[0\]\.vertices\[5\] must be within 1000000000 m of the part's origin/,
    )
  })
})

describe('item 8: bad values are refused, not accepted', () => {
  it('an unknown key (a typo) is refused, naming it', () => {
    const w = world()
    refused(
      w,
      () => spawnScreenBounds(w, /** @type {any} */ ({ width: 10, height: 8, thicknes: 2 })),
      /^spawnScreenBounds: unknown option 'thicknes'/,
    )
  })
  it('spring k = 1e200 is refused', () => {
    const w = world()
    const a = spawnCircle(w, { x: 0, y: 0, radius: 0.2 })
    const b = spawnCircle(w, { x: 1, y: 0, radius: 0.2 })
    refused(
      w,
      () => spawnSpring(w, { a, b, k: 1e200 }),
      /^spawnSpring: k must be at most 1000000000000, got 1e\+200/,
    )
  })
  it('spawnCapsule refuses x: NaN', () => {
    const w = world()
    refused(
      w,
      () => spawnCapsule(w, { x: Number.NaN, x1: 0, y1: 0, x2: 1, y2: 0, radius: 0.1 }),
      /^spawnCapsule: x must be a finite number, got NaN/,
    )
  })
  it("spawnCapsule's x, y and angle place the body (they were ignored)", () => {
    const w = world()
    const e = spawnCapsule(w, { x: 5, y: 2, angle: Math.PI / 2, x1: -1, y1: 0, x2: 1, y2: 0, radius: 0.1 })
    const c = w.components
    expect(c.Position.x[e]).toBe(5)
    expect(c.Position.y[e]).toBe(2)
    expect(c.Angle.value[e]).toBe(Math.PI / 2)
    expect(
      [c.Capsule.p1x[e], c.Capsule.p1y[e], c.Capsule.p2x[e], c.Capsule.p2y[e]].map((v) => v + 0),
    ).toEqual([-1, 0, 1, 0])
    // the endpoints given around (0, 0), as spawnPolygon's vertices: offset (1, 1), centre there
    const f = spawnCapsule(w, { x: 3, y: -1, x1: 0, y1: 1, x2: 2, y2: 1, radius: 0.1 })
    expect([c.Position.x[f], c.Position.y[f]]).toEqual([4, 0])
  })
  it('a failing spawnScreenBounds leaves no wall behind', () => {
    const w = world(8)
    for (let i = 0; i < 4; i++) spawnCircle(w, { x: i, y: 0, radius: 0.1 })
    refused(w, () => spawnScreenBounds(w, { width: 10, height: 8 }), /^spawnScreenBounds: capacity exceeded/)
  })
})

describe('item 8: other public functions refuse a missing or fake world', () => {
  /** @type {[string, (w: any) => unknown][]} */
  const calls = [
    ['applyImpulse', (w) => applyImpulse(w, 1, 1, 0)],
    ['applyForce', (w) => applyForce(w, 1, 1, 0)],
    ['removeBody', (w) => removeBody(w, 1)],
    ['bodyHandle', (w) => bodyHandle(w, 1)],
    ['step', (w) => step(w)],
    ['snapshot', (w) => snapshot(w)],
  ]
  for (const [name, call] of calls) {
    for (const [what, bad] of /** @type {const} */ ([
      ['missing', undefined],
      ['{}', {}],
    ])) {
      it(`${name} with a ${what} world`, () => {
        expect(() => call(bad)).toThrow(
          new RegExp(`^${name}: world must be a world made by createPhysicsWorld`),
        )
        try {
          call(bad)
        } catch (e) {
          expect(/** @type {Error} */ (e).constructor).toBe(Error)
        }
      })
    }
  }
  it('spawnCapsule(world, null)', () => {
    const w = world()
    refused(
      w,
      () => spawnCapsule(w, /** @type {any} */ (null)),
      /^spawnCapsule: options must be an object, got null/,
    )
  })
  for (const n of [-1, null, '3', 1.5]) {
    it(`stepN(world, ${String(n)}) is refused`, () => {
      const w = world()
      refused(
        w,
        () => stepN(w, /** @type {any} */ (n)),
        /^stepN: count must be an integer in 0\.\.9007199254740991/,
      )
      expect(w.stepCount).toBe(0)
    })
  }
})

/**
 * A snapshot with one number of one component field replaced.
 * @param {any} snap @param {string} comp @param {string} field @param {number} e @param {number} v
 */
function tamper(snap, comp, field, e, v) {
  const s = structuredClone(snap)
  const p = s.components[comp].fields[field]
  const bytes = Buffer.from(p.data, 'base64')
  const Ctor = /** @type {any} */ (globalThis)[p.type]
  const arr = new Ctor(bytes.buffer, bytes.byteOffset, p.length)
  arr[e] = v
  p.data = Buffer.from(arr.buffer, arr.byteOffset, arr.byteLength).toString('base64')
  return s
}

describe('item 9: restore checks what the engine can run', () => {
  const build = () => {
    const w = world()
    const box = spawnBox(w, { x: 0, y: 3, width: 1, height: 1 })
    stepN(w, 5)
    return { w, box, snap: snapshot(w) }
  }
  const systems = rigidBodySystems
  it('the untampered snapshot restores and runs', () => {
    const { snap } = build()
    const r = restore(snap, { systems })
    stepN(r, 2)
  })
  it('NaN in a position', () => {
    const { snap, box } = build()
    expect(() => restore(tamper(snap, 'Position', 'x', box, Number.NaN), { systems })).toThrow(
      new RegExp(
        `^restore: components\\.Position\\.fields\\.x of entity ${box} must be a finite number, got NaN`,
      ),
    )
  })
  it('a polygon with 0 vertices', () => {
    const { snap, box } = build()
    expect(() => restore(tamper(snap, 'Polygon', 'count', box, 0), { systems })).toThrow(
      new RegExp(
        `^restore: components\\.Polygon\\.count of entity ${box} must be in 3\\.\\.16 \\(vertices\\), got 0`,
      ),
    )
  })
  it('a shape type of 7', () => {
    const { snap, box } = build()
    expect(() => restore(tamper(snap, 'Shape', 'type', box, 7), { systems })).toThrow(
      new RegExp(
        `^restore: components\\.Shape\\.type of entity ${box} must be 1 \\(circle\\), 2 \\(polygon\\), 3 \\(capsule\\) or 4 \\(chain segment\\), got 7`,
      ),
    )
  })
  it('a negative inverse mass, an infinite velocity', () => {
    const { snap, box } = build()
    expect(() => restore(tamper(snap, 'Mass', 'invMass', box, -1), { systems })).toThrow(
      /^restore: components\.Mass\.fields\.invMass of body \d+ must be >= 0, got -1/,
    )
    expect(() => restore(tamper(snap, 'Velocity', 'y', box, Number.POSITIVE_INFINITY), { systems })).toThrow(
      /^restore: components\.Velocity\.fields\.y of entity \d+ must be a finite number, got Infinity/,
    )
  })
})
