/**
 * The scene editor's edits as document edits (src/document.js): pure functions from a document
 * and a gesture (a move, a turn, a resize, a duplicate, a group) to one DocumentEdit, so every
 * gesture is one undo step and is unit-tested headless (test/editor-geometry.test.js).
 *
 * Frames: a body's options place its origin (x, y, default 0) turned by `angle` (rad, clockwise
 * on screen, +y down); its shape's coordinates (box centre, polygon vertices, capsule endpoints,
 * chain points, compound parts) are in that frame. A gesture's pivot is a world point (m), e.g.
 * the body's centre of mass read from the built world.
 */

/** @typedef {import('../../document.js').SceneDocument} SceneDocument */
/** @typedef {import('../../document.js').DocumentBody} DocumentBody */
/** @typedef {import('../../document.js').DocumentJoint} DocumentJoint */
/** @typedef {import('../../document.js').DocumentEdit} DocumentEdit */

/** the joint kinds the joint tool makes (newJoint) */
export const JOINT_KINDS = Object.freeze([
  'revolute',
  'distance',
  'rope',
  'weld',
  'prismatic',
  'wheel',
  'motor',
])

/** joint options that are world points (moved and turned with the bodies when both move) */
const WORLD_POINTS = Object.freeze(['anchorA', 'anchorB'])
/** joint kinds whose (x, y) option is a world point */
const XY_KINDS = new Set(['revolute', 'weld', 'prismatic', 'wheel'])
/** joint kinds whose `axis` is a world direction (turned with the bodies) */
const AXIS_KINDS = new Set(['prismatic', 'wheel'])

/**
 * v rounded to the nearest multiple of step (step <= 0: v unchanged).
 * @param {number} v @param {number} step @returns {number}
 */
export function snap(v, step) {
  if (!(step > 0)) return v
  const s = Math.round(v / step) * step
  // 0.1·3 is 0.30000000000000004: keep a few significant digits of the step so saved files read well
  return Number(s.toFixed(Math.max(0, Math.min(12, Math.ceil(-Math.log10(step)) + 2))))
}

/**
 * A fresh id for the document: prefix + the smallest n ≥ 1 not used by any body or joint.
 * @param {SceneDocument} doc @param {string} prefix @param {Set<string>} [taken] ids reserved already
 * @returns {string}
 */
export function freshId(doc, prefix, taken = new Set()) {
  const used = new Set([...doc.bodies.map((b) => b.id), ...doc.joints.map((j) => j.id), ...taken])
  let n = 1
  while (used.has(`${prefix}${n}`)) n++
  return `${prefix}${n}`
}

/** @param {unknown} v @returns {number} */
const num = (v) => (typeof v === 'number' ? v : 0)

/**
 * The edit that moves bodies `ids` by (dx, dy) m; joints between two moved bodies (or a moved
 * body and the world? no: the world does not move) carry their world anchors along, so a jointed
 * group moves as one. Joints with one moved body keep their world anchors: the pin stays where
 * it was and now holds that body at a new point.
 * @param {SceneDocument} doc @param {readonly string[]} ids @param {number} dx @param {number} dy
 * @returns {DocumentEdit}
 */
export function moveEdit(doc, ids, dx, dy) {
  return transformEdit(doc, ids, (x, y) => [x + dx, y + dy], 0)
}

/**
 * The edit that turns bodies `ids` by dθ rad about the world point (px, py): each origin turns
 * about the pivot and each angle grows by dθ; joints between two turned bodies turn with them.
 * @param {SceneDocument} doc @param {readonly string[]} ids @param {number} px @param {number} py @param {number} dTheta
 * @returns {DocumentEdit}
 */
export function rotateEdit(doc, ids, px, py, dTheta) {
  const c = Math.cos(dTheta),
    s = Math.sin(dTheta)
  return transformEdit(
    doc,
    ids,
    (x, y) => [px + c * (x - px) - s * (y - py), py + s * (x - px) + c * (y - py)],
    dTheta,
  )
}

/**
 * @param {SceneDocument} doc @param {readonly string[]} ids
 * @param {(x: number, y: number) => [number, number]} map a rigid map of world points
 * @param {number} dTheta its turn, rad
 * @returns {DocumentEdit}
 */
function transformEdit(doc, ids, map, dTheta) {
  const moved = new Set(ids)
  /** @type {DocumentEdit[]} */
  const edits = []
  for (const b of doc.bodies) {
    if (!moved.has(b.id)) continue
    const [x, y] = map(num(b.x), num(b.y))
    /** @type {Record<string, unknown>} */
    const changes = { x, y }
    if (dTheta !== 0) changes.angle = num(b.angle) + dTheta
    edits.push({ op: 'setBody', id: b.id, changes })
  }
  for (const j of doc.joints) {
    const both =
      (j.a === null || moved.has(j.a)) && (j.b === null || moved.has(j.b)) && !(j.a === null && j.b === null)
    // a joint to the world stays put (the world does not move), unless both ends are bodies that move
    if (!both || j.a === null || j.b === null) continue
    /** @type {Record<string, unknown>} */
    const changes = {}
    for (const k of WORLD_POINTS) {
      const p = /** @type {{x: number, y: number} | undefined} */ (j[k])
      if (p && typeof p === 'object') {
        const [x, y] = map(p.x, p.y)
        changes[k] = { x, y }
      }
    }
    if (XY_KINDS.has(j.kind) && typeof j.x === 'number' && typeof j.y === 'number') {
      const [x, y] = map(j.x, j.y)
      changes.x = x
      changes.y = y
    }
    if (AXIS_KINDS.has(j.kind) && dTheta !== 0 && j.axis && typeof j.axis === 'object') {
      const a = /** @type {{x: number, y: number}} */ (j.axis)
      const c = Math.cos(dTheta),
        s = Math.sin(dTheta)
      changes.axis = { x: c * a.x - s * a.y, y: s * a.x + c * a.y }
    }
    if (Object.keys(changes).length > 0) edits.push({ op: 'setJoint', id: j.id, changes })
  }
  return { op: 'batch', edits }
}

/**
 * The shape changes that scale a body by (sx, sy) along its own axes about the point (cx, cy) of
 * its frame (its centre, so the body grows in place). Circles scale by the larger factor and
 * capsules' radii by the one across them; null when the shape cannot be resized this way (a
 * compound: resize its parts after ungrouping).
 * @param {DocumentBody} body @param {number} sx @param {number} sy @param {number} cx @param {number} cy
 * @returns {Record<string, unknown> | null}
 */
export function resizeChanges(body, sx, sy, cx, cy) {
  const ax = Math.abs(sx),
    ay = Math.abs(sy)
  /** @param {number} x @param {number} y @returns {[number, number]} */
  const at = (x, y) => [cx + ax * (x - cx), cy + ay * (y - cy)]
  switch (body.shape) {
    case 'circle':
      return { radius: num(body.radius) * Math.max(ax, ay) }
    case 'box': {
      return { width: num(body.width) * ax, height: num(body.height) * ay }
    }
    case 'capsule': {
      const [x1, y1] = at(num(body.x1), num(body.y1))
      const [x2, y2] = at(num(body.x2), num(body.y2))
      // the radius scales with the extent across the segment
      const along = Math.abs(num(body.x2) - num(body.x1)) >= Math.abs(num(body.y2) - num(body.y1))
      const changes = { x1, y1, x2, y2 }
      if (typeof body.radius === 'number') return { ...changes, radius: body.radius * (along ? ay : ax) }
      return changes
    }
    case 'polygon':
    case 'concave': {
      const v = /** @type {number[]} */ (body.vertices)
      const out = v.slice()
      for (let i = 0; i + 1 < v.length; i += 2) [out[i], out[i + 1]] = at(v[i], v[i + 1])
      return { vertices: out }
    }
    case 'chain': {
      const pts = /** @type {{x: number, y: number}[]} */ (body.points)
      return {
        points: pts.map((p) => {
          const [x, y] = at(p.x, p.y)
          return { x, y }
        }),
      }
    }
    default:
      return null
  }
}

/**
 * The edit that adds copies of bodies `ids` (and of the joints among them), offset by (dx, dy)
 * m, with fresh ids; names are dropped (a name is a metric key and must stay unique).
 * @param {SceneDocument} doc @param {readonly string[]} ids @param {number} dx @param {number} dy
 * @returns {{ edit: DocumentEdit, ids: string[] }} the edit and the copies' ids
 */
export function duplicateEdit(doc, ids, dx, dy) {
  const chosen = new Set(ids)
  /** @type {Map<string, string>} */
  const rename = new Map()
  /** @type {Set<string>} */
  const taken = new Set()
  /** @type {DocumentEdit[]} */
  const edits = []
  for (const b of doc.bodies) {
    if (!chosen.has(b.id)) continue
    const id = freshId(doc, 'body', taken)
    taken.add(id)
    rename.set(b.id, id)
    const copy = structuredClone(b)
    copy.id = id
    delete copy.name
    edits.push({ op: 'addBody', body: copy })
  }
  const moved = moveEdit(
    { ...doc, bodies: edits.map((e) => /** @type {any} */ (e).body), joints: [] },
    [...rename.values()],
    dx,
    dy,
  )
  for (const e of /** @type {{ edits: DocumentEdit[] }} */ (moved).edits) {
    const add = /** @type {{ body: DocumentBody }} */ (
      edits.find((a) => /** @type {any} */ (a).body.id === /** @type {any} */ (e).id)
    )
    Object.assign(add.body, /** @type {any} */ (e).changes)
  }
  const copies = [...rename.values()]
  for (const j of doc.joints) {
    if (j.a === null || j.b === null || !chosen.has(j.a) || !chosen.has(j.b)) continue
    const id = freshId(doc, 'joint', taken)
    taken.add(id)
    const copy = structuredClone(j)
    copy.id = id
    copy.a = /** @type {string} */ (rename.get(j.a))
    copy.b = /** @type {string} */ (rename.get(j.b))
    delete copy.name
    for (const k of WORLD_POINTS) {
      const p = /** @type {{x: number, y: number} | undefined} */ (copy[k])
      if (p && typeof p === 'object') copy[k] = { x: p.x + dx, y: p.y + dy }
    }
    if (XY_KINDS.has(j.kind) && typeof copy.x === 'number' && typeof copy.y === 'number') {
      copy.x += dx
      copy.y += dy
    }
    edits.push({ op: 'addJoint', joint: copy })
  }
  return { edit: { op: 'batch', edits }, ids: copies }
}

/** body options that describe the whole body (a compound keeps the first body's) */
const BODY_LEVEL = Object.freeze([
  'type',
  'vx',
  'vy',
  'omega',
  'linearDrag',
  'angularDrag',
  'gravityScale',
  'bullet',
  'sticky',
  'fixedRotation',
  'renderLayer',
  'alpha',
  'visible',
])
/** options that move to each part when grouping (and back to the body when ungrouping) */
const PART_LEVEL = Object.freeze([
  'density',
  'friction',
  'restitution',
  'restitutionThreshold',
  'material',
  'sensor',
  'layer',
  'mask',
  'group',
  'tangentSpeed',
  'color',
])
/** shapes a compound can hold as parts, and the option keys of their geometry */
const PART_GEOMETRY = Object.freeze({
  circle: ['radius'],
  box: ['width', 'height'],
  polygon: ['vertices'],
  capsule: ['x1', 'y1', 'x2', 'y2', 'radius'],
})

/**
 * The edit that replaces bodies `ids` (circles, boxes, convex polygons, capsules) by one compound
 * body whose parts they become, its origin at (ox, oy) with angle 0; joints that named them name
 * the compound. Throws when a body cannot be a part (a chain, a compound, a concave outline:
 * ungroup it first) or fewer than two are given.
 * @param {SceneDocument} doc @param {readonly string[]} ids @param {number} ox @param {number} oy
 * @returns {{ edit: DocumentEdit, id: string }}
 */
export function groupEdit(doc, ids, ox, oy) {
  const bodies = doc.bodies.filter((b) => ids.includes(b.id))
  if (bodies.length < 2) throw new Error('group: select two or more bodies')
  /** @type {Record<string, unknown>[]} */
  const shapes = []
  for (const b of bodies) {
    const geometry = /** @type {Record<string, readonly string[]>} */ (PART_GEOMETRY)[b.shape]
    if (!geometry)
      throw new Error(
        `group: ${b.id} is a ${b.shape}; only circles, boxes, polygons and capsules can be parts`,
      )
    /** @type {Record<string, unknown>} */
    const part = { type: b.shape, x: num(b.x) - ox, y: num(b.y) - oy }
    if (num(b.angle) !== 0) part.angle = num(b.angle)
    for (const k of [...geometry, ...PART_LEVEL]) if (b[k] !== undefined) part[k] = structuredClone(b[k])
    shapes.push(part)
  }
  const first = bodies[0]
  const id = freshId(doc, 'compound')
  /** @type {DocumentBody} */
  const compound = { id, shape: 'compound', x: ox, y: oy, shapes: /** @type {any} */ (shapes) }
  for (const k of BODY_LEVEL) if (first[k] !== undefined) compound[k] = structuredClone(first[k])
  for (const k of ['name', 'label', 'sprite', 'tint']) if (first[k] !== undefined) compound[k] = first[k]
  /** @type {DocumentEdit[]} */
  const edits = []
  // the joints that name a grouped body name the compound (a joint inside the group is dropped:
  // the parts are rigid together)
  const inGroup = new Set(ids)
  /** @type {DocumentJoint[]} */
  const rejoin = []
  for (const j of doc.joints) {
    const a = j.a !== null && inGroup.has(j.a),
      b = j.b !== null && inGroup.has(j.b)
    if (a || b) {
      edits.push({ op: 'removeJoint', id: j.id })
      if (!(a && b)) rejoin.push({ ...structuredClone(j), a: a ? id : j.a, b: b ? id : j.b })
    }
  }
  const index = doc.bodies.findIndex((b) => b.id === first.id)
  for (const b of bodies) edits.push({ op: 'removeBody', id: b.id })
  edits.push({ op: 'addBody', body: compound, index: Math.min(index, doc.bodies.length - bodies.length) })
  for (const j of rejoin) edits.push({ op: 'addJoint', joint: j })
  return { edit: { op: 'batch', edits }, id }
}

/**
 * The edit that splits compound body `id` into one body per part, each placed where its part is
 * (the compound's origin and angle applied), keeping the compound's body options; joints that
 * named the compound name its first part.
 * @param {SceneDocument} doc @param {string} id
 * @returns {{ edit: DocumentEdit, ids: string[] }}
 */
export function ungroupEdit(doc, id) {
  const index = doc.bodies.findIndex((b) => b.id === id)
  const body = doc.bodies[index]
  if (!body || body.shape !== 'compound') throw new Error(`ungroup: ${id} is not a compound body`)
  const parts = /** @type {Record<string, unknown>[]} */ (body.shapes)
  const c = Math.cos(num(body.angle)),
    s = Math.sin(num(body.angle))
  /** @type {Set<string>} */
  const taken = new Set()
  /** @type {DocumentEdit[]} */
  const edits = [{ op: 'removeBody', id }]
  /** @type {string[]} */
  const ids = []
  parts.forEach((p, i) => {
    const nid = freshId(doc, 'body', taken)
    taken.add(nid)
    ids.push(nid)
    const px = num(p.x),
      py = num(p.y)
    /** @type {DocumentBody} */
    const out = {
      id: nid,
      shape: /** @type {any} */ (p.type),
      x: num(body.x) + c * px - s * py,
      y: num(body.y) + s * px + c * py,
    }
    const angle = num(body.angle) + num(p.angle)
    if (angle !== 0) out.angle = angle
    for (const k of BODY_LEVEL) if (body[k] !== undefined) out[k] = structuredClone(body[k])
    for (const k of PART_LEVEL) {
      if (p[k] !== undefined) out[k] = structuredClone(p[k])
      else if (body[k] !== undefined) out[k] = structuredClone(body[k])
    }
    const geometry = /** @type {Record<string, readonly string[]>} */ (PART_GEOMETRY)[String(p.type)] ?? []
    for (const k of geometry) if (p[k] !== undefined) out[k] = structuredClone(p[k])
    if (i === 0)
      for (const k of ['name', 'label', 'sprite', 'tint']) if (body[k] !== undefined) out[k] = body[k]
    edits.push({ op: 'addBody', body: out, index: index + i })
  })
  for (const j of doc.joints) {
    if (j.a !== id && j.b !== id) continue
    // removeBody drops the joints that name it: add them back, naming the first part
    edits.push({
      op: 'addJoint',
      joint: { ...structuredClone(j), a: j.a === id ? ids[0] : j.a, b: j.b === id ? ids[0] : j.b },
    })
  }
  return { edit: { op: 'batch', edits }, ids }
}

/**
 * The edit that removes bodies and joints `ids` (a removed body's joints go with it).
 * @param {SceneDocument} doc @param {readonly string[]} ids
 * @returns {DocumentEdit}
 */
export function deleteEdit(doc, ids) {
  const chosen = new Set(ids)
  /** @type {DocumentEdit[]} */
  const edits = []
  const bodies = new Set(doc.bodies.filter((b) => chosen.has(b.id)).map((b) => b.id))
  for (const j of doc.joints) {
    // joints of a removed body are removed by removeBody itself
    if (chosen.has(j.id) && !(j.a !== null && bodies.has(j.a)) && !(j.b !== null && bodies.has(j.b)))
      edits.push({ op: 'removeJoint', id: j.id })
  }
  for (const id of bodies) edits.push({ op: 'removeBody', id })
  return { op: 'batch', edits }
}

/**
 * A new joint of `kind` between bodies a and b (document ids, null: the world), made from the
 * two points the user clicked (world m): p on a, q on b. Distance and rope joints anchor at both
 * points (their length: the distance between them); revolute, weld, prismatic and wheel joints
 * at q; the motor joint holds b's current pose relative to a with a force and torque to hold it.
 * @param {string} id @param {string} kind @param {string | null} a @param {string | null} b
 * @param {{x: number, y: number}} p @param {{x: number, y: number}} q
 * @returns {DocumentJoint}
 */
export function newJoint(id, kind, a, b, p, q) {
  switch (kind) {
    case 'distance':
    case 'rope':
      return { id, kind, a, b, anchorA: { x: p.x, y: p.y }, anchorB: { x: q.x, y: q.y } }
    case 'motor':
      return { id, kind, a, b, maxForce: 1000, maxTorque: 1000 }
    default:
      return { id, kind: /** @type {any} */ (kind), a, b, x: q.x, y: q.y }
  }
}

/**
 * The edit that turns doc into next (another level: New, Open), as one undoable step: every
 * joint and body removed, the settings and properties swapped, next's bodies and joints added.
 * @param {SceneDocument} doc @param {SceneDocument} next
 * @returns {DocumentEdit}
 */
export function replaceEdit(doc, next) {
  /** @type {DocumentEdit[]} */
  const edits = []
  for (const j of doc.joints) edits.push({ op: 'removeJoint', id: j.id })
  for (const b of doc.bodies) edits.push({ op: 'removeBody', id: b.id })
  /** @param {Record<string, unknown>} from @param {Record<string, unknown>} to */
  const swap = (from, to) => {
    /** @type {Record<string, unknown>} */
    const changes = {}
    for (const k of Object.keys(from)) if (!(k in to)) changes[k] = null
    for (const [k, v] of Object.entries(to)) changes[k] = structuredClone(v)
    return changes
  }
  edits.push({ op: 'setSettings', changes: swap(doc.settings, next.settings) })
  edits.push({ op: 'setProperties', changes: swap(doc.properties, next.properties) })
  for (const b of next.bodies) edits.push({ op: 'addBody', body: structuredClone(b) })
  for (const j of next.joints) edits.push({ op: 'addJoint', joint: structuredClone(j) })
  return { op: 'batch', edits }
}
