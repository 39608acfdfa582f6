import { spawnScreenBounds } from '../src/bounds.js'
import { spawnConcave } from '../src/compound.js'
import { decomposePolygon } from '../src/math/decompose.js'
import { convexHull, makeRegularPolygon } from '../src/math/polygon.js'
import { createRng } from '../src/math/random.js'
import { defineScene } from '../src/scene.js'
import { resourceState } from '../src/snapshot-codec.js'
import { spawnPolygon } from '../src/body.js'
import { rigidBodySystems } from '../systems/index.js'
import { sceneResources } from './resources.js'

const W = 16,
  H = 10
const PALETTE = [0x4fc3f7, 0x81c784, 0xffb74d, 0xe57373, 0xba68c8]

/** Concave outlines (metres, around the origin), decomposed into convex parts at setup. */
const OUTLINES = [
  // an L
  [-0.6, -0.6, 0.9, -0.6, 0.9, -0.1, -0.1, -0.1, -0.1, 0.9, -0.6, 0.9],
  // an arrow
  [-0.9, -0.2, 0.2, -0.2, 0.2, -0.6, 0.9, 0, 0.2, 0.6, 0.2, 0.2, -0.9, 0.2],
  // a five-pointed star
  starOutline(5, 0.9, 0.4),
]

/**
 * @param {number} n @param {number} R @param {number} r
 * @returns {number[]}
 */
function starOutline(n, R, r) {
  const out = []
  for (let k = 0; k < 2 * n; k++) {
    const a = (Math.PI * k) / n - Math.PI / 2
    const q = k % 2 === 0 ? R : r
    out.push(q * Math.cos(a), q * Math.sin(a))
  }
  return out
}

/**
 * Convex parts of a simple polygon (flat [x, y, ...]), each flat: the library's decomposition
 * (ear clipping and Hertel–Mehlhorn merging, src/math/decompose.js), the split spawnConcave uses.
 * The scene builds its concave shapes with spawnConcave; the split itself also feeds the
 * welded-parts test of test/solver-welds.test.js (welds stay sound for breakable structures).
 * @param {readonly number[]} flat
 * @returns {number[][]}
 */
export function convexParts(flat) {
  return decomposePolygon(flat, 'convexParts')
}

/**
 * Separating-axis view of two convex polygons given as flat world vertices: for every edge
 * normal of both, the overlap of the two projections; the axis of least overlap gives the
 * minimum translation vector (MTV, pushing B out of A). Pure: used by the overlay and the tests.
 * @param {ArrayLike<number>} a @param {ArrayLike<number>} b flat world vertices, either winding
 * @returns {{ axes: number[], overlaps: number[], best: number, depth: number, nx: number, ny: number, aMin: number, aMax: number, bMin: number, bMax: number }}
 *   axes flat [nx, ny, ...]; depth < 0 means separated by −depth along the best axis
 */
export function satQuery(a, b) {
  const axes = [],
    overlaps = []
  let best = -1,
    depth = Infinity
  let res = { aMin: 0, aMax: 0, bMin: 0, bMax: 0 }
  for (const p of [a, b]) {
    const n = p.length / 2
    for (let i = 0; i < n; i++) {
      const j = (i + 1) % n
      let nx = p[2 * j + 1] - p[2 * i + 1],
        ny = -(p[2 * j] - p[2 * i])
      const len = Math.hypot(nx, ny)
      if (len === 0) continue
      nx /= len
      ny /= len
      const A = project(a, nx, ny),
        B = project(b, nx, ny)
      const overlap = Math.min(A[1], B[1]) - Math.max(A[0], B[0])
      axes.push(nx, ny)
      overlaps.push(overlap)
      if (overlap < depth) {
        depth = overlap
        best = axes.length / 2 - 1
        res = { aMin: A[0], aMax: A[1], bMin: B[0], bMax: B[1] }
      }
    }
  }
  let nx = axes[2 * best],
    ny = axes[2 * best + 1]
  // orient the MTV from A towards B
  if ((res.bMin + res.bMax) / 2 < (res.aMin + res.aMax) / 2) {
    nx = -nx
    ny = -ny
  }
  return { axes, overlaps, best, depth, nx, ny, ...res }
}

/** @param {ArrayLike<number>} p @param {number} nx @param {number} ny @returns {[number, number]} */
function project(p, nx, ny) {
  let lo = Infinity,
    hi = -Infinity
  for (let i = 0; i < p.length; i += 2) {
    const d = p[i] * nx + p[i + 1] * ny
    if (d < lo) lo = d
    if (d > hi) hi = d
  }
  return [lo, hi]
}

/**
 * World vertices of polygon shape e (a polygon body, or a polygon part of a compound body:
 * placed from its body's pose), flat.
 * @param {import('../src/world.js').PhysicsWorld} world @param {number} e
 * @returns {number[]}
 */
export function worldVertices(world, e) {
  const c = world.components
  const start = c.Polygon.start[e],
    count = c.Polygon.count[e]
  const v = world.shapes.verts
  const b = c.Shape.body[e]
  const cs = Math.cos(c.Angle.value[b]),
    sn = Math.sin(c.Angle.value[b])
  const ox = c.Shape.offsetX[e],
    oy = c.Shape.offsetY[e]
  const x = c.Position.x[b] + cs * ox - sn * oy,
    y = c.Position.y[b] + sn * ox + cs * oy
  const out = []
  for (let k = 0; k < count; k++) {
    const lx = v[2 * (start + k)],
      ly = v[2 * (start + k) + 1]
    out.push(x + cs * lx - sn * ly, y + sn * lx + cs * ly)
  }
  return out
}

/**
 * Convex polygons and the separating axis theorem: seeded random regular and irregular convex
 * polygons, plus concave outlines (an L, an arrow, a star), each one rigid compound body of
 * convex parts (spawnConcave, src/compound.js), falling into the screen box. Drag any of them with the pointer.
 * The overlay shows, for the dragged body's deepest contact (or the deepest contact in the
 * scene), every candidate axis (edge normals of both polygons), the two projections on the
 * chosen axis and the minimum translation vector.
 */
export default defineScene({
  id: 'sat',
  // what setup() builds besides the bodies, kept by snapshots (restore puts it back)
  state: resourceState('sat', 'sceneBounds'),
  title: 'SAT polygons',
  description:
    'Convex and decomposed concave polygons; the overlay shows the separating axes, projections and MTV.',
  hint: 'Drag a polygon into another one and watch the axes, the projections and the red MTV.',
  systems: rigidBodySystems,
  settings: { dt: 1 / 60, substeps: 4 },
  params: {
    count: { value: 14, min: 0, max: 80, step: 1, integer: true, label: 'convex polygons' },
    concave: { value: true, label: 'concave outlines (compound bodies)' },
    gravity: { value: 9.81, min: 0, max: 20, step: 0.1, label: 'gravity (m/s²)' },
    friction: { value: 0.4, min: 0, max: 1, step: 0.05 },
    restitution: { value: 0.2, min: 0, max: 1, step: 0.05 },
    seed: { value: 3, min: 0, max: 1e9, step: 1, integer: true },
  },
  bounds: { minX: -0.5, minY: -0.5, maxX: W + 0.5, maxY: H + 0.5 },
  view: { minX: -0.3, minY: -1.1, maxX: W + 0.3, maxY: H + 0.3 },
  metricsSpec: {
    shapes: { label: 'shapes placed', integer: true, group: 'Shapes' },
    wanted: { label: 'shapes asked for', integer: true, group: 'Shapes' },
    bodies: { label: 'bodies', integer: true, group: 'Shapes' },
    parts: { label: 'convex parts of the concave bodies', integer: true, group: 'Shapes' },
    escaped: { label: 'escaped the box', integer: true, group: 'Shapes' },
    contacts: { label: 'contact pairs', integer: true, group: 'Solver' },
  },
  setup(world, p) {
    world.gravity.y = p.gravity
    spawnScreenBounds(world, { width: W, height: H, friction: p.friction, restitution: p.restitution })
    const rng = createRng(p.seed)
    const bodies = []
    const common = { friction: p.friction, restitution: p.restitution }
    // One slot per shape on a grid of 2.2 m cells (shapes up to 0.8 m from their centre); when
    // more shapes are asked for than 28 slots hold, the shapes and the cells shrink together
    // until every one fits, so the count the panel shows is the count placed.
    const wanted = p.count + (p.concave ? OUTLINES.length : 0)
    let size = 1
    const fits = (/** @type {number} */ s) =>
      Math.floor((W - 0.2) / (2.2 * s)) * Math.floor((H - 0.8) / (2.2 * s))
    while (fits(size) < wanted && size > 0.2) size *= 0.95
    const pitch = 2.2 * size,
      cols = Math.floor((W - 0.2) / pitch),
      rows = Math.floor((H - 0.8) / pitch)
    /** @type {[number, number][]} */
    const slots = []
    for (let r = 0; r < rows; r++)
      for (let c = 0; c < cols; c++)
        slots.push([(W - cols * pitch) / 2 + (c + 0.5) * pitch, 0.2 + (r + 0.5) * pitch])
    // the default layout (size 1) keeps the historic slots exactly
    if (size === 1) {
      slots.length = 0
      for (let r = 0; r < 4; r++) for (let c = 0; c < 7; c++) slots.push([1.2 + c * 2.2, 1.2 + r * 2.2])
    }
    let slot = 0
    for (let i = 0; i < p.count && slot < slots.length; i++) {
      const [x, y] = slots[slot++]
      let verts
      if (i % 2 === 0) {
        verts = makeRegularPolygon(3 + rng.int(6), size * rng.range(0.35, 0.8), rng.range(0, Math.PI))
      } else {
        const pts = []
        for (let k = 0; k < 8; k++) pts.push(size * rng.range(-0.8, 0.8), size * rng.range(-0.8, 0.8))
        verts = convexHull(pts)
        if (verts.length < 6) verts = makeRegularPolygon(4, 0.6 * size)
      }
      bodies.push(
        spawnPolygon(world, {
          ...common,
          x,
          y,
          vertices: verts,
          vx: rng.range(-3, 3),
          vy: rng.range(-3, 3),
          omega: rng.range(-2, 2),
          color: PALETTE[i % PALETTE.length],
        }),
      )
    }
    /** @type {number[]} the concave shapes: one compound body each */
    const compounds = []
    if (p.concave) {
      for (const outline of OUTLINES) {
        if (slot >= slots.length) break
        const [x, y] = slots[slot++]
        const vx = rng.range(-2, 2),
          vy = rng.range(-2, 2)
        const vertices = outline.map((v) => size * v)
        const e = spawnConcave(world, { ...common, x, y, vertices, vx, vy, color: 0xfff176 })
        compounds.push(e)
        bodies.push(e)
      }
    }
    sceneResources(world).sat = { bodies, compounds, shapes: slot, wanted }
    sceneResources(world).sceneBounds = { minX: 0, minY: 0, maxX: W, maxY: H }
  },
  metrics(world) {
    const { bodies } = sceneResources(world).sat
    const P = world.components.Position
    let escaped = 0
    for (const e of bodies) if (!(P.x[e] > 0 && P.x[e] < W && P.y[e] > 0 && P.y[e] < H)) escaped++
    const { shapes, wanted, compounds } = sceneResources(world).sat
    let parts = 0
    for (const e of compounds) parts += world.components.Compound.count[e]
    return { bodies: bodies.length, parts, shapes, wanted, contacts: world.contacts?.count ?? 0, escaped }
  },
  draw(world, d) {
    const C = world.contacts
    if (!C) return
    const isPoly = world.components.Shape.type
    const drag = world.input.dragTarget
    // the pair to explain: the dragged body's deepest contact, else the deepest contact overall
    let pick = -1,
      deepest = Infinity
    for (let i = 0; i < C.count; i++) {
      // shapes (a compound's parts are explained one by one), and their bodies
      const a = C.shapeA[i],
        b = C.shapeB[i]
      const ba = C.bodyA[i],
        bb = C.bodyB[i]
      if (isPoly[a] !== 2 || isPoly[b] !== 2) continue
      if (drag !== 0 && ba !== drag && bb !== drag) continue
      // explain two moving polygons (a resting contact with a wall says little)
      if (drag === 0 && (world.components.Mass.invMass[ba] === 0 || world.components.Mass.invMass[bb] === 0))
        continue
      const s = C.separation[2 * i]
      if (s < deepest) {
        deepest = s
        pick = i
      }
    }
    if (pick < 0) return
    const a = C.shapeA[pick],
      b = C.shapeB[pick]
    const va = worldVertices(world, a),
      vb = worldVertices(world, b)
    const q = satQuery(va, vb)
    const P = world.components.Position
    const b0 = C.bodyB[pick]
    const mx = (P.x[C.bodyA[pick]] + P.x[b0]) / 2,
      my = (P.y[C.bodyA[pick]] + P.y[b0]) / 2
    // candidate axes: every edge normal, from the midpoint between the centres
    for (let i = 0; i < q.axes.length; i += 2) {
      const chosen = i / 2 === q.best
      d.line(
        mx,
        my,
        mx + q.axes[i] * 0.8,
        my + q.axes[i + 1] * 0.8,
        chosen ? 0xffeb3b : 0x90a4ae,
        chosen ? 3 : 1,
        chosen ? 1 : 0.6,
      )
    }
    // projections on the chosen axis, drawn on a parallel line offset to the side of the pair
    // that points up (away from the floor), kept inside the box
    const nx = q.axes[2 * q.best],
      ny = q.axes[2 * q.best + 1]
    let ox = -ny * 1.5,
      oy = nx * 1.5
    if (oy > 0) {
      ox = -ox
      oy = -oy
    }
    const lineAt = (
      /** @type {number} */ s0,
      /** @type {number} */ s1,
      /** @type {number} */ off,
      /** @type {number} */ color,
    ) => {
      // points on the axis through the origin, shifted next to the pair and clamped to the box
      const base = mx * nx + my * ny
      const clampX = (/** @type {number} */ v) => Math.min(W - 0.1, Math.max(0.1, v))
      const clampY = (/** @type {number} */ v) => Math.min(H - 0.1, Math.max(0.1, v))
      d.line(
        clampX(mx + ox + (s0 - base) * nx + off * -ny),
        clampY(my + oy + (s0 - base) * ny + off * nx),
        clampX(mx + ox + (s1 - base) * nx + off * -ny),
        clampY(my + oy + (s1 - base) * ny + off * nx),
        color,
        5,
        0.9,
      )
    }
    lineAt(q.aMin, q.aMax, 0, 0x4fc3f7)
    lineAt(q.bMin, q.bMax, 0.15, 0xe57373)
    // minimum translation vector (push B out of A), drawn from B's centre; its figure goes in the
    // caption above the box, where it never covers the shapes
    if (q.depth > 0) {
      const L = Math.max(q.depth, 0.05)
      d.line(P.x[b0], P.y[b0], P.x[b0] + q.nx * L * 4, P.y[b0] + q.ny * L * 4, 0xff1744, 3, 1)
      d.text(
        0.1,
        -0.85,
        `MTV ${(q.depth * 100).toFixed(1)} cm (drawn ×4) · projections: blue A, red B`,
        0xff8a80,
      )
    } else {
      d.text(0.1, -0.85, `separated by ${(-q.depth * 100).toFixed(1)} cm`, 0xcfd8dc)
    }
  },
})
