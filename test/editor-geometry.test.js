// The scene editor's gestures as document edits (src/app/editor/geometry.js), checked against
// the world the library builds from the edited document, not against the edit's own numbers: a
// box turned about its centre keeps its centre and gets the angle; a jointed pair moved together
// keeps its joint's anchors on the same body points; a resize scales the built shape about its
// centre; a duplicate builds the same bodies one offset away; a gesture is one undo step.
import { describe, expect, it } from 'vitest'
import { buildDocument, createDocument, createHistory, createPhysicsWorld, localPoint } from '../src/index.js'
import {
  deleteEdit,
  duplicateEdit,
  freshId,
  groupEdit,
  moveEdit,
  newJoint,
  replaceEdit,
  resizeChanges,
  rotateEdit,
  snap,
  ungroupEdit,
} from '../src/app/editor/geometry.js'
import { bodyExtent, jointAnchors } from '../src/app/editor/overlay.js'

/** @param {any} doc */
function built(doc) {
  const world = createPhysicsWorld({ capacity: 256 })
  const ids = buildDocument(world, doc)
  return { world, ids }
}

/** a level: static ground, a box, a capsule, a polygon, a ball pinned to the box */
function level() {
  const h = createHistory(createDocument())
  h.apply({
    op: 'addBody',
    body: { id: 'ground', shape: 'box', type: 'static', x: 0, y: 5, width: 20, height: 0.5 },
  })
  h.apply({ op: 'addBody', body: { id: 'box', shape: 'box', x: 1, y: 0, width: 2, height: 1, angle: 0.2 } })
  h.apply({
    op: 'addBody',
    body: { id: 'cap', shape: 'capsule', x1: -2, y1: -3, x2: 0, y2: -2, radius: 0.3 },
  })
  h.apply({
    op: 'addBody',
    body: { id: 'tri', shape: 'polygon', x: 4, y: 1, vertices: [0, 0, 2, 0, 0, 1.5] },
  })
  h.apply({ op: 'addBody', body: { id: 'ball', shape: 'circle', x: 3, y: 0, radius: 0.4 } })
  h.apply({
    op: 'addJoint',
    joint: newJoint('pin', 'revolute', 'box', 'ball', { x: 0, y: 0 }, { x: 2, y: 0 }),
  })
  h.apply({
    op: 'addJoint',
    joint: newJoint('rod', 'distance', 'ground', 'tri', { x: 4, y: 4.75 }, { x: 4.5, y: 1.5 }),
  })
  return h
}

describe('snap', () => {
  it('rounds to the nearest multiple of the step, and leaves values alone with no step', () => {
    expect(snap(0.37, 0.25)).toBe(0.25)
    expect(snap(0.38, 0.25)).toBe(0.5)
    expect(snap(-1.13, 0.1)).toBe(-1.1)
    expect(snap(0.1 * 3, 0.1)).toBe(0.3)
    expect(snap(1.2345, 0)).toBe(1.2345)
  })
})

describe('gestures are edits the library builds', () => {
  it('rotating about the centre of mass keeps the centre and adds the angle, for every shape', () => {
    const h = level()
    const before = built(h.doc)
    for (const id of ['box', 'cap', 'tri', 'ball']) {
      const e = /** @type {number} */ (before.ids.get(id))
      const c = before.world.components
      const cx = c.Position.x[e],
        cy = c.Position.y[e],
        a = c.Angle.value[e]
      const after = built(h.apply(rotateEdit(h.doc, [id], cx, cy, 0.7)))
      const f = /** @type {number} */ (after.ids.get(id))
      const d = after.world.components
      expect(Math.hypot(d.Position.x[f] - cx, d.Position.y[f] - cy)).toBeLessThan(1e-12)
      expect(d.Angle.value[f] - a).toBeCloseTo(0.7, 12)
      h.undo()
    }
  })

  it('moving a jointed pair together keeps each joint anchor on the same point of its bodies', () => {
    const h = level()
    const before = built(h.doc)
    const pin = /** @type {number} */ (before.ids.get('pin'))
    const box = /** @type {number} */ (before.ids.get('box'))
    const ball = /** @type {number} */ (before.ids.get('ball'))
    const la = localPoint(before.world, box, ...jointAnchors(before.world, pin).a)
    const lb = localPoint(before.world, ball, ...jointAnchors(before.world, pin).b)
    const after = built(h.apply(moveEdit(h.doc, ['box', 'ball'], 1.5, -2.25)))
    const pin2 = /** @type {number} */ (after.ids.get('pin'))
    const A = jointAnchors(after.world, pin2)
    const la2 = localPoint(after.world, /** @type {number} */ (after.ids.get('box')), ...A.a)
    const lb2 = localPoint(after.world, /** @type {number} */ (after.ids.get('ball')), ...A.b)
    for (const [p, q] of [
      [la, la2],
      [lb, lb2],
    ]) {
      expect(Math.abs(p.x - q.x)).toBeLessThan(1e-12)
      expect(Math.abs(p.y - q.y)).toBeLessThan(1e-12)
    }
    // and the bodies moved by exactly that much
    const c0 = before.world.components,
      c1 = after.world.components
    expect(c1.Position.x[/** @type {number} */ (after.ids.get('ball'))] - c0.Position.x[ball]).toBeCloseTo(
      1.5,
      12,
    )
    expect(c1.Position.y[/** @type {number} */ (after.ids.get('box'))] - c0.Position.y[box]).toBeCloseTo(
      -2.25,
      12,
    )
  })

  it('moving one body of a joint to the world keeps the world anchor where it was', () => {
    const h = level()
    const before = built(h.doc)
    const rod = jointAnchors(before.world, /** @type {number} */ (before.ids.get('rod')))
    const after = built(h.apply(moveEdit(h.doc, ['ground'], 0, 1)))
    const rod2 = jointAnchors(after.world, /** @type {number} */ (after.ids.get('rod')))
    // the rod's anchor on the triangle is a world point the triangle did not leave
    expect(rod2.b).toEqual(rod.b)
  })

  it('turning a selection turns the joints between its bodies with it', () => {
    const h = level()
    const before = built(h.doc)
    const pin = /** @type {number} */ (before.ids.get('pin'))
    const lb = localPoint(
      before.world,
      /** @type {number} */ (before.ids.get('ball')),
      ...jointAnchors(before.world, pin).b,
    )
    const after = built(h.apply(rotateEdit(h.doc, ['box', 'ball'], 2, 0, 1.1)))
    const pin2 = /** @type {number} */ (after.ids.get('pin'))
    const lb2 = localPoint(
      after.world,
      /** @type {number} */ (after.ids.get('ball')),
      ...jointAnchors(after.world, pin2).b,
    )
    expect(Math.abs(lb.x - lb2.x) + Math.abs(lb.y - lb2.y)).toBeLessThan(1e-12)
  })

  it('a resize scales the built shape about its centre along the body axes', () => {
    const h = level()
    for (const id of ['box', 'cap', 'tri', 'ball']) {
      const before = built(h.doc)
      const e = /** @type {number} */ (before.ids.get(id))
      const x0 = bodyExtent(before.world, e)
      const body = /** @type {any} */ (h.doc.bodies.find((b) => b.id === id))
      // the extent's middle in the body's own frame (from its origin)
      const a = body.angle ?? 0
      const dx = x0.cx - (body.x ?? 0),
        dy = x0.cy - (body.y ?? 0)
      const mx = (x0.minX + x0.maxX) / 2,
        my = (x0.minY + x0.maxY) / 2
      const cx = Math.cos(a) * dx + Math.sin(a) * dy + mx,
        cy = -Math.sin(a) * dx + Math.cos(a) * dy + my
      const ch = /** @type {Record<string, unknown>} */ (resizeChanges(body, 1.5, 2, cx, cy))
      const after = built(h.apply({ op: 'setBody', id, changes: ch }))
      const x1 = bodyExtent(after.world, /** @type {number} */ (after.ids.get(id)))
      const w0 = x0.maxX - x0.minX,
        h0 = x0.maxY - x0.minY
      const w1 = x1.maxX - x1.minX,
        h1 = x1.maxY - x1.minY
      if (id === 'ball') {
        expect(w1 / w0).toBeCloseTo(2, 12)
      } else if (id === 'cap') {
        // the segment scales; its radius scales with the extent across it (the larger share)
        expect(w1).toBeGreaterThan(w0 * 1.4)
      } else {
        expect(w1 / w0).toBeCloseTo(1.5, 12)
        expect(h1 / h0).toBeCloseTo(2, 12)
      }
      // the box's middle stays where it was
      const m0 = [x0.cx, x0.cy],
        m1 = [x1.cx, x1.cy]
      if (id === 'box' || id === 'ball') expect(Math.hypot(m1[0] - m0[0], m1[1] - m0[1])).toBeLessThan(1e-9)
      h.undo()
    }
  })

  it('a duplicate builds the same bodies and joints, offset, with fresh ids, in one undo step', () => {
    const h = level()
    const n = h.doc.bodies.length,
      nj = h.doc.joints.length
    const { edit, ids } = duplicateEdit(h.doc, ['box', 'ball'], 2, 3)
    const doc = h.apply(edit)
    expect(doc.bodies.length).toBe(n + 2)
    expect(doc.joints.length).toBe(nj + 1)
    const { world, ids: map } = built(doc)
    const c = world.components
    for (const [orig, copy] of [
      ['box', ids[0]],
      ['ball', ids[1]],
    ]) {
      const e = /** @type {number} */ (map.get(orig)),
        f = /** @type {number} */ (map.get(copy))
      expect(c.Position.x[f] - c.Position.x[e]).toBeCloseTo(2, 12)
      expect(c.Position.y[f] - c.Position.y[e]).toBeCloseTo(3, 12)
      expect(c.Mass.mass[f]).toBe(c.Mass.mass[e])
      expect(c.Angle.value[f]).toBe(c.Angle.value[e])
    }
    h.undo()
    expect(h.doc.bodies.length).toBe(n)
    expect(h.doc.joints.length).toBe(nj)
  })

  it('deleting bodies and joints is one step, and undo puts back every joint of a body', () => {
    const h = level()
    const start = JSON.stringify(h.doc)
    h.apply(deleteEdit(h.doc, ['ball', 'rod']))
    expect(h.doc.bodies.map((b) => b.id)).not.toContain('ball')
    expect(h.doc.joints).toEqual([])
    h.undo()
    expect(JSON.stringify(h.doc)).toBe(start)
  })

  it('fresh ids never collide with bodies or joints', () => {
    const h = level()
    expect(freshId(h.doc, 'box')).toBe('box1')
    h.apply({ op: 'addBody', body: { id: 'box1', shape: 'circle', radius: 1 } })
    expect(freshId(h.doc, 'box')).toBe('box2')
    expect(freshId(h.doc, 'pin')).toBe('pin1')
  })

  it('New and Open replace the level in one undoable edit', () => {
    const h = level()
    const before = JSON.stringify(h.doc)
    const next = createHistory(createDocument({ settings: { substeps: 8 }, properties: { title: 'other' } }))
    next.apply({ op: 'addBody', body: { id: 'ball', shape: 'circle', x: 1, y: 2, radius: 0.5 } })
    h.apply(replaceEdit(h.doc, next.doc))
    expect(h.doc).toEqual(next.doc)
    h.undo()
    expect(JSON.stringify(h.doc)).toBe(before)
  })

  it('grouping bodies makes one compound of the same mass and centre; ungrouping gives them back', () => {
    const h = level()
    const before = built(h.doc)
    const c0 = before.world.components
    const ids = ['box', 'tri']
    const mass = ids.reduce((m, id) => m + c0.Mass.mass[/** @type {number} */ (before.ids.get(id))], 0)
    // the centre of mass of the two, weighted
    let cx = 0,
      cy = 0
    for (const id of ids) {
      const e = /** @type {number} */ (before.ids.get(id))
      cx += (c0.Mass.mass[e] * c0.Position.x[e]) / mass
      cy += (c0.Mass.mass[e] * c0.Position.y[e]) / mass
    }
    const { edit, id } = groupEdit(h.doc, ids, 1, 0)
    h.apply(edit)
    const g = built(h.doc)
    const e = /** @type {number} */ (g.ids.get(id))
    const c1 = g.world.components
    expect(c1.Mass.mass[e]).toBeCloseTo(mass, 12)
    expect(c1.Position.x[e]).toBeCloseTo(cx, 12)
    expect(c1.Position.y[e]).toBeCloseTo(cy, 12)
    // the pin that held the box now holds the compound
    expect(h.doc.joints.find((j) => j.id === 'pin')?.a).toBe(id)
    const back = ungroupEdit(h.doc, id)
    h.apply(back.edit)
    const u = built(h.doc)
    const c2 = u.world.components
    // each part is a body again, where it was and as heavy
    for (const [k, nid] of back.ids.entries()) {
      const orig = /** @type {number} */ (before.ids.get(ids[k]))
      const f = /** @type {number} */ (u.ids.get(nid))
      expect(c2.Mass.mass[f]).toBeCloseTo(c0.Mass.mass[orig], 12)
      expect(c2.Position.x[f]).toBeCloseTo(c0.Position.x[orig], 12)
      expect(c2.Position.y[f]).toBeCloseTo(c0.Position.y[orig], 12)
      expect(c2.Angle.value[f]).toBeCloseTo(c0.Angle.value[orig], 12)
    }
    // one undo step each
    h.undo()
    h.undo()
    expect(h.doc.bodies.map((b) => b.id)).toEqual(level().doc.bodies.map((b) => b.id))
  })
})
