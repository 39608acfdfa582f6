/**
 * Chains: smooth one-sided static terrain (Box2D's chain shape). A chain is a static compound
 * body (src/compound.js) whose parts are chain segments (SHAPE_CHAIN_SEGMENT, components/shape.js):
 * each segment is a part of its own, so it is its own broad-phase proxy and a 1000-segment
 * terrain is 1000 small boxes in the sweep, not one box that every body overlaps. Each segment
 * keeps the far ends of its neighbours (ghost vertices), which its kernels read to leave the
 * contacts of an inner vertex to one smooth surface (src/collide/chain.js).
 *
 * Side: a segment p → q collides on the side of its normal n = (d.y, −d.x)/|d|, d = q − p. With
 * +y down (screen) that is to the left of the direction of travel as drawn: a chain drawn left
 * to right is solid below and bodies rest on top. A loop wound like a polygon (positive shoelace
 * area Σ (xᵢyᵢ₊₁ − xᵢ₊₁yᵢ) in these coordinates, clockwise on screen) has its normals outwards
 * and holds bodies outside, as a solid would; wound the other way (counter-clockwise on screen)
 * it holds them inside, as a container. From the back side a chain lets everything through.
 *
 * An open chain's two end segments have no neighbour on their outer ends: there the ghost turns
 * 90° into the solid side, so the end is rounded over the free side's quarter (a body sliding
 * off the end tips over a rounded corner, and one coming from beyond the end at the height of
 * the surface is pushed back along the chain).
 */
import { addComponent } from 'bitecs'
import { SHAPE_CHAIN_SEGMENT } from '../components/shape.js'
import { compoundBody } from './compound.js'
import { bool, checkOptions, checkWorld, MAX_LENGTH, num, show } from './validate.js'

/** @typedef {import('./world.js').PhysicsWorld} PhysicsWorld */

/** Most segments one chain may have (a compound's part count, Compound.count). */
const MAX_SEGMENTS = 4096

/** spawnChain's options besides points and loop: a static body's (src/body.js BODY_KEYS) */
const CHAIN_BODY_KEYS = [
  'x',
  'y',
  'angle',
  'friction',
  'restitution',
  'restitutionThreshold',
  'material',
  'layer',
  'mask',
  'group',
  'color',
  'renderLayer',
  'alpha',
  'visible',
]

/**
 * @typedef {object} ChainOptions
 * @property {{ x: number, y: number }[]} points - m, the vertices in order, in the body frame from
 *   (x, y) (world coordinates when x, y, angle are left out): at least 2, 3 for a loop; consecutive
 *   points at least linearSlop apart
 * @property {boolean} [loop] - close the chain from the last point back to the first (default false)
 * @property {number} [x] - m, the body's origin (default 0)
 * @property {number} [y]
 * @property {number} [angle] - rad, turns the chain about (x, y)
 * @property {number} [friction] - default the material's, else 0.6
 * @property {number} [restitution] - 0..1
 * @property {number} [restitutionThreshold] - m/s
 * @property {string | Partial<import('./materials.js').Material>} [material]
 * @property {number} [layer] @property {number} [mask] @property {number} [group] - collision filter
 * @property {number} [color] - 0xRRGGBB
 * @property {number} [renderLayer] @property {number} [alpha] @property {boolean} [visible]
 */

/**
 * A static chain of one-sided segments through `points` (open, or closed with `loop`): smooth
 * terrain that bodies slide and roll across without catching on its inner vertices. Each
 * segment collides on the side to the left of its direction as drawn on screen (+y down): drawn
 * left to right, bodies rest on top (see the module comment for loops). Returns the body's id;
 * its segments are shapesOf(world, body), in order. removeBody removes it with its segments.
 * @param {PhysicsWorld} world
 * @param {ChainOptions} o
 * @returns {number} the chain body's entity id
 */
export function spawnChain(world, o) {
  const where = 'spawnChain'
  checkWorld(where, world)
  checkOptions(where, o, ['points', 'loop', ...CHAIN_BODY_KEYS])
  const loop = o.loop === undefined ? false : bool(where, 'loop', o.loop)
  const pts = chainPoints(world, where, o.points, loop)
  const n = pts.length / 2
  const m = loop ? n : n - 1
  /** @type {import('./compound.js').PartOptions[]} */
  const shapes = []
  for (let i = 0; i < m; i++) {
    const j = (i + 1) % n
    shapes.push({
      type: 'capsule',
      x1: pts[2 * i],
      y1: pts[2 * i + 1],
      x2: pts[2 * j],
      y2: pts[2 * j + 1],
      radius: 0,
    })
  }
  const { points: _p, loop: _l, ...body } = o
  const e = compoundBody(world, where, { ...body, type: 'static', shapes })
  const c = world.components
  const K = c.Capsule,
    G = c.ChainSegment
  let i = 0
  for (let s = c.Compound.first[e]; s !== 0; s = c.Shape.next[s], i++) {
    // the part's frame: its centre (the segment's midpoint) in the body's orientation, where its
    // endpoints are already (src/compound.js writePart)
    const mx = pts[2 * i] - K.p1x[s],
      my = pts[2 * i + 1] - K.p1y[s]
    const j = (i + 1) % n
    const dx = pts[2 * j] - pts[2 * i],
      dy = pts[2 * j + 1] - pts[2 * i + 1]
    const len = Math.sqrt(dx * dx + dy * dy)
    // an open end's ghost: 90° into the solid side, g = end − |d|·n with n = (d.y, −d.x)/|d|
    const hasPrev = loop || i > 0,
      hasNext = loop || i < m - 1
    const k = (i + n - 1) % n,
      l = (j + 1) % n
    G.g1x[s] = (hasPrev ? pts[2 * k] : pts[2 * i] - dy) - mx
    G.g1y[s] = (hasPrev ? pts[2 * k + 1] : pts[2 * i + 1] + dx) - my
    G.g2x[s] = (hasNext ? pts[2 * l] : pts[2 * j] - dy) - mx
    G.g2y[s] = (hasNext ? pts[2 * l + 1] : pts[2 * j + 1] + dx) - my
    if (!(len > 0)) throw new Error(`${where}: internal: segment ${i} has no length`)
    addComponent(world, s, G)
    c.Shape.type[s] = SHAPE_CHAIN_SEGMENT
  }
  return e
}

/**
 * The chain's points, validated, as a flat [x0, y0, …].
 * @param {PhysicsWorld} world @param {string} where @param {unknown} points @param {boolean} loop
 * @returns {number[]}
 */
function chainPoints(world, where, points, loop) {
  const least = loop ? 3 : 2
  if (!Array.isArray(points) || points.length < least)
    throw new Error(
      `${where}: points must be an array of at least ${least} {x, y} points${loop ? ' for a loop' : ''}, got ${Array.isArray(points) ? `${points.length}` : show(points)}`,
    )
  const segments = loop ? points.length : points.length - 1
  if (segments > MAX_SEGMENTS)
    throw new Error(`${where}: a chain may have at most ${MAX_SEGMENTS} segments, got ${segments}`)
  /** @type {number[]} */
  const pts = []
  for (let i = 0; i < points.length; i++) {
    const p = points[i]
    if (p === null || typeof p !== 'object' || Array.isArray(p))
      throw new Error(`${where}: points[${i}] must be an {x, y} object, got ${show(p)}`)
    pts.push(
      num(where, `points[${i}].x`, p.x, -MAX_LENGTH, MAX_LENGTH),
      num(where, `points[${i}].y`, p.y, -MAX_LENGTH, MAX_LENGTH),
    )
  }
  // Box2D's rule: a segment shorter than the linear slop has no direction worth trusting
  const slop = world.settings.linearSlop
  const n = points.length
  for (let i = 0; i < segments; i++) {
    const j = (i + 1) % n
    const d = Math.hypot(pts[2 * j] - pts[2 * i], pts[2 * j + 1] - pts[2 * i + 1])
    if (!(d >= slop))
      throw new Error(
        `${where}: points[${i}] and points[${j}] are ${d} m apart: a segment must be at least linearSlop = ${slop} m long (no duplicate consecutive points${loop && j === 0 ? '; a loop closes itself, do not repeat the first point' : ''})`,
      )
  }
  return pts
}
