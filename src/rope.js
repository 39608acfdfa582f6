/**
 * Ropes that act on rigid bodies: a chain of small capsules pinned end to end by revolute joints,
 * whose ends hang from a world point or attach to a body. The links are ordinary dynamic bodies,
 * so they collide with everything (a ball dropped on the rope rests on it; a crate dragged by the
 * rope is pulled through friction contacts) and the joints carry the load: the pin that holds the
 * rope's top carries the weight below it (jointForce, src/joints.js).
 *
 * Why rigid links and pins, not particles on springs (the rope scene's chain): a pin is an
 * inextensible constraint solved with the contacts on the soft step, so the rope's stretch does
 * not depend on a spring constant that has to be tuned against the step, and a pin transmits the
 * load straight to whatever body it holds. A force spring chain stiff enough to hang a 1 kg crate
 * on 2 m of rope within 1% needs k ≥ 10 N / 1 mm = 10⁴ N/m per spring of 20; with 7 g particles
 * its highest mode is ω = 2·√(k/m) ≈ 2400 rad/s, so ω·h ≈ 10 at h = 1/240 s, far past the
 * symplectic step's bound ω·h < 2 (docs/physics.md, "Harmonic oscillator, springs and ropes"):
 * it would need about 20 substeps per step and still not collide with anything. Neighbouring links
 * do not collide (each pin registers its pair as no-collide); links further apart do, so a rope
 * that coils on the floor does not pass through itself (pass a negative `group` to turn that off).
 * A body pinned to an end does not collide with the second link from that end either. That pair
 * was added when a crate dropped into its slack rope gained up to 7 kJ after the catch; the cause
 * was the contact solver's mass scaling, which solved the link as if it carried the crate while
 * only its pins held it (src/solver/support.js, joinedApart). With that fixed the pair is no longer
 * needed for energy (the 24 drops of test/rope.test.js gain at most 0.44 J without it, a swing of
 * the crate, not a growth), but it keeps the crate off the link its own pin folds against it.
 * A rope is cut by removing any of its links or pins: the tethers that span the cut go with them
 * (src/remove.js), so what hung below falls.
 *
 * Every option is validated before the world is touched (including whether the world has room
 * for the links and pins), so a bad call throws naming the function, field and value and leaves
 * the world unchanged.
 */
import { $internal, entityExists, hasComponent } from 'bitecs'
import { entityId, finite, resolveBody, spawnCapsule } from './body.js'
import { MAX_COORD, MAX_LENGTH, bool, checkWorld, coord, nonNegative, point, show } from './validate.js'
import { removeBody } from './remove.js'
import { pairKey } from './collision/contact-store.js'
import { originOf } from './frame.js'
import { checkOptions, spawnRevoluteJoint, spawnRopeJoint } from './joints.js'

/** @typedef {import('./world.js').PhysicsWorld} PhysicsWorld */

/**
 * One end of a rope: a world point it is pinned to, a point where it hangs loose, or a body.
 * @typedef {{ x: number, y: number, free?: boolean } | { body: number, anchor?: { x: number, y: number } }} RopeEnd
 */

/**
 * @typedef {object} RopeOptions
 * @property {RopeEnd} from      where the rope starts (link 0)
 * @property {RopeEnd} to        where it ends (the last link)
 * @property {number} [segments] number of links (default 10)
 * @property {number} [length]   m, total length (default: the distance between the ends; longer ropes are laid out sagging in a V)
 * @property {number} [radius]   m, half the rope's thickness (default min(0.05, a quarter of a link))
 * @property {number} [density]  kg/m² of each capsule (default 1)
 * @property {number} [friction] default 0.6
 * @property {number} [restitution] default 0
 * @property {number} [linearDrag]  N·s/m per link (air friction, default 0)
 * @property {number} [angularDrag] N·m·s per link (default 0.001: damps the links' spin, not the swing)
 * @property {number} [layer]    collision layer bits of the links (default 1)
 * @property {number} [mask]     layers the links collide with (default all)
 * @property {number} [group]    collision group of the links (default 0; negative: the rope never collides with itself)
 * @property {number} [color]    colour as 0xRRGGBB (default 0xd7b98e)
 * @property {boolean} [tethers] tie every link to the pinned end with a rope joint of its arc
 *   length (default true): the rope then does not stretch under a heavy load (see spawnRope)
 */

const KEYS = [
  'from',
  'to',
  'segments',
  'length',
  'radius',
  'density',
  'friction',
  'restitution',
  'linearDrag',
  'angularDrag',
  'layer',
  'mask',
  'group',
  'color',
  'tethers',
]

/** most links one rope may have */
const MAX_SEGMENTS = 4096

/**
 * @param {PhysicsWorld} world @param {string} key @param {unknown} v
 * @returns {{ body: number, x: number, y: number, free: boolean }}
 */
function ropeEnd(world, key, v) {
  const where = 'spawnRope'
  if (v === null || typeof v !== 'object')
    throw new Error(`${where}: ${key} must be {x, y}, {x, y, free: true} or {body, anchor?}, got ${show(v)}`)
  const o = /** @type {Record<string, any>} */ (v)
  if ('body' in o) {
    checkOptions(`${where}: ${key}`, o, ['body', 'anchor'])
    const id = entityId(world, where, `${key}.body`, o.body, 'body')
    if (!hasComponent(world, id, world.components.Body))
      throw new Error(`${where}: ${key}.body must be the id of a live body, got ${show(o.body)} (not a body)`)
    if (o.anchor === undefined) {
      // the body's origin (its centre for a body with its own shape); stored from the origin by
      // the pin (src/joints.js), so a change of the body's mass does not move the rope's end
      const p = originOf(world.components, id, { x: 0, y: 0 })
      return { body: id, x: p.x, y: p.y, free: false }
    }
    const [x, y] = point(where, `${key}.anchor`, o.anchor)
    return { body: id, x, y, free: false }
  }
  checkOptions(`${where}: ${key}`, o, ['x', 'y', 'free'])
  if (o.free !== undefined) bool(where, `${key}.free`, o.free)
  return {
    body: 0,
    x: coord(where, `${key}.x`, o.x),
    y: coord(where, `${key}.y`, o.y),
    free: o.free === true,
  }
}

/** @param {PhysicsWorld} world @returns {number} entity ids that can still be created */
function freeIds(world) {
  const idx = /** @type {any} */ (world)[$internal].entityIndex
  return world.settings.capacity - (idx.maxId + 1) + (idx.dense.length - idx.aliveCount)
}

/**
 * The link end points: n + 1 points spaced `length / n` apart by arc length along the path from
 * the start to the end. A rope longer than the distance between its ends is laid out as a V
 * sagging along gravity (two straight legs of length / 2 each), so it starts slack instead of
 * snapping taut; links that straddle the V's corner are its chords, a little shorter.
 * @param {number} ax @param {number} ay @param {number} bx @param {number} by
 * @param {number} length @param {number} n @param {{x: number, y: number}} g
 * @returns {Float64Array} x0, y0, x1, y1, …
 */
function layout(ax, ay, bx, by, length, n, g) {
  const d = Math.hypot(bx - ax, by - ay)
  const pts = new Float64Array(2 * (n + 1))
  // the corner: the midpoint moved by the sag s = √((L/2)² − (d/2)²) along gravity (down when none)
  const sag = length > d ? Math.sqrt(Math.max(0, 0.25 * length * length - 0.25 * d * d)) : 0
  const gl = Math.hypot(g.x, g.y)
  let sx = gl > 0 ? g.x / gl : 0,
    sy = gl > 0 ? g.y / gl : 1
  // a rope hung straight along gravity sags sideways instead (it cannot sag "down" past its end)
  if (d > 0 && Math.abs(((bx - ax) * sy - (by - ay) * sx) / d) < 1e-9 && sag > 0) {
    const t = sx
    sx = -sy
    sy = t
  }
  const cx = 0.5 * (ax + bx) + sag * sx,
    cy = 0.5 * (ay + by) + sag * sy
  const leg1 = sag > 0 ? Math.hypot(cx - ax, cy - ay) : d
  const total = sag > 0 ? leg1 + Math.hypot(bx - cx, by - cy) : d
  for (let i = 0; i <= n; i++) {
    const s = (total * i) / n
    let x, y
    if (sag === 0) {
      const t = d > 0 ? s / d : 0
      x = ax + t * (bx - ax)
      y = ay + t * (by - ay)
    } else if (s <= leg1) {
      const t = s / leg1
      x = ax + t * (cx - ax)
      y = ay + t * (cy - ay)
    } else {
      const t = (s - leg1) / (total - leg1)
      x = cx + t * (bx - cx)
      y = cy + t * (by - cy)
    }
    pts[2 * i] = x
    pts[2 * i + 1] = y
  }
  return pts
}

/**
 * Spawn a rope of `segments` capsule links pinned end to end, from `from` to `to`. Each end is
 * `{ x, y }` (pinned to the world there), `{ x, y, free: true }` (a loose end placed there) or
 * `{ body, anchor? }` (pinned to that body at the world point `anchor`, default its origin:
 * bodyPose; its centre for a body with its own shape). The pin is held in the body's frame from
 * its origin, so addShape / removeShape on the body leave the rope's end where it is.
 * The links are dynamic capsules of `radius` and `density`; neighbours do not collide, the rest
 * of the world does. Remove it with removeRope (or remove its links one by one: removeBody drops
 * the pins that hold a link, and the tethers across them).
 * @param {PhysicsWorld} world
 * @param {RopeOptions} o
 * @returns {{ links: number[], joints: number[], tethers: number[], length: number }} the link
 *   bodies from `from` to `to`; the pins (joints[0] holds link 0 to `from` unless that end is
 *   free, the last one holds the last link to `to` unless free); the tethers (rope joints from the
 *   pinned end, `from` unless it is free, to the far end of each link, the last one to the body at
 *   the other end if there is one); and the rope's length (m)
 */
export function spawnRope(world, o) {
  const where = 'spawnRope'
  checkWorld(where, world)
  checkOptions(where, o, KEYS)
  if (o.from === undefined) throw new Error(`${where}: from is required ({x, y} or {body, anchor?})`)
  if (o.to === undefined) throw new Error(`${where}: to is required ({x, y} or {body, anchor?})`)
  const A = ropeEnd(world, 'from', o.from)
  const B = ropeEnd(world, 'to', o.to)
  if (A.free && B.free) throw new Error(`${where}: from and to are both free; pin at least one end`)
  if (A.body !== 0 && A.body === B.body && A.x === B.x && A.y === B.y)
    throw new Error(`${where}: from and to are the same point of body ${A.body}`)
  const n = o.segments ?? 10
  if (!Number.isInteger(n) || n < 1 || n > MAX_SEGMENTS)
    throw new Error(`${where}: segments must be an integer in 1..${MAX_SEGMENTS}, got ${show(n)}`)
  const d = Math.hypot(B.x - A.x, B.y - A.y)
  const length = o.length === undefined ? d : nonNegative(where, 'length', o.length, 3 * MAX_COORD)
  if (!(length > 0)) throw new Error(`${where}: length must be > 0, got ${length}`)
  // a rope shorter than the gap between its ends would start stretched (and snap): refuse it
  if (length < d * (1 - 1e-9))
    throw new Error(
      `${where}: length must be at least the distance between from and to (${d} m), got ${length}`,
    )
  const seg = length / n
  const radius =
    o.radius === undefined ? Math.min(0.05, 0.25 * seg) : nonNegative(where, 'radius', o.radius, MAX_LENGTH)
  // caps wider than half a link would make links two apart overlap while the rope is straight
  if (!(radius > 0) || radius >= 0.5 * seg)
    throw new Error(
      `${where}: radius must be > 0 and less than half a link (${0.5 * seg} m = length / segments / 2), got ${radius}`,
    )
  const density = finite(where, 'density', o.density ?? 1)
  if (!(density > 0)) throw new Error(`${where}: density must be > 0, got ${density}`)
  if (o.tethers !== undefined) bool(where, 'tethers', o.tethers)
  const tethers = o.tethers ?? true
  const need = 2 * n + 1 + (tethers ? n : 0)
  if (freeIds(world) < need)
    throw new Error(
      `${where}: capacity exceeded: ${n} links and their pins need ${need} entity ids, ${freeIds(world)} are free; ` +
        'create the world with a larger capacity (createPhysicsWorld({ capacity }))',
    )
  const pts = layout(A.x, A.y, B.x, B.y, length, n, world.gravity)
  /** @type {import('./body.js').BodyOptions} */
  const body = {
    density,
    friction: o.friction ?? 0.6,
    restitution: o.restitution ?? 0,
    linearDrag: o.linearDrag ?? 0,
    angularDrag: o.angularDrag ?? 0.001,
    layer: o.layer ?? 1,
    mask: o.mask ?? 0xffffffff,
    group: o.group ?? 0,
    color: o.color ?? 0xd7b98e,
  }
  // the links' body options and mass, checked here so an error names spawnRope and nothing is
  // made (the first link would check them too, under spawnCapsule's name)
  resolveBody(where, body, Math.PI * radius * radius + 2 * radius * seg, 0)
  const links = []
  for (let i = 0; i < n; i++) {
    const x1 = pts[2 * i],
      y1 = pts[2 * i + 1],
      x2 = pts[2 * i + 2],
      y2 = pts[2 * i + 3]
    links.push(spawnCapsule(world, { ...body, x1, y1, x2, y2, radius }))
  }
  const joints = []
  if (!A.free) joints.push(spawnRevoluteJoint(world, { a: A.body, b: links[0], x: pts[0], y: pts[1] }))
  for (let i = 1; i < n; i++)
    joints.push(spawnRevoluteJoint(world, { a: links[i - 1], b: links[i], x: pts[2 * i], y: pts[2 * i + 1] }))
  if (!B.free)
    joints.push(spawnRevoluteJoint(world, { a: links[n - 1], b: B.body, x: pts[2 * n], y: pts[2 * n + 1] }))
  // an end body and the link after the one pinned to it never collide (see above); removeBody of
  // either drops the pair, as it drops every no-collide pair naming a removed body
  const cap = world.settings.capacity
  if (n >= 2 && !A.free && A.body !== 0) {
    world.noCollide.add(pairKey(A.body, links[1], cap))
    world.noCollide.add(pairKey(links[1], A.body, cap))
  }
  if (n >= 2 && !B.free && B.body !== 0) {
    world.noCollide.add(pairKey(B.body, links[n - 2], cap))
    world.noCollide.add(pairKey(links[n - 2], B.body, cap))
  }
  // Long-range tethers (Kim, Chentanez & Müller 2012, "Long range attachments"): a rope joint
  // from the pinned end to the far end of every link, as long as the rope between them. A hanging
  // rope is then at its full length on every tether, so each link's and the load's weight goes
  // to the anchor through one constraint; the pins alone pass a 1 kg crate's weight through 20
  // links of 7 g and stretched the rope by 29% (measured, 4 substeps). Tethers never push, so the
  // rope still bends, coils and goes slack.
  const tetherJoints = []
  if (tethers) {
    const fromA = !A.free
    const root = fromA ? A : B
    for (let i = 1; i <= n; i++) {
      // the point at arc length i·seg from the root end, on its link
      const k = fromA ? i : n - i
      const link = fromA ? links[i - 1] : links[n - i]
      let body = link
      if (i === n && !(fromA ? B.free : A.free)) body = fromA ? B.body : A.body
      if (body === root.body) continue
      tetherJoints.push(
        spawnRopeJoint(world, {
          a: root.body,
          b: body,
          anchorA: { x: root.x, y: root.y },
          anchorB: { x: pts[2 * k], y: pts[2 * k + 1] },
          length: i * seg,
        }),
      )
    }
  }
  // a rope without tethers has nothing to cut and its pins carry its load (FIXED_PIN_PUSH in
  // systems/solve-joints.js): left unmarked
  if (tethers) markRope(world, joints, tetherJoints, !A.free, !B.free, n)
  return { links, joints, tethers: tetherJoints, length }
}

/**
 * Marks a tethered rope's pins and tethers (Joint.rope, ropeLo, ropeHi), so that a cut frees what
 * hangs below it (src/remove.js, cutTethers) and the joint solver knows the pins that carry no
 * load (systems/solve-joints.js, FIXED_PIN_PUSH). The rope's key is its first pin's id and generation (no
 * other rope's can equal it: an id is reused only with its generation bumped). A pin spans its
 * own point (0 … n along the rope); a tether spans the pins between the pinned end and the link
 * (or end body) it ties: from `from`, the tether to link i − 1 spans pins 0 … i − 1 (and the one
 * to the end body all n + 1); from `to` (when `from` is free), the one to link n − i spans
 * pins n − i + 1 … n.
 * @param {PhysicsWorld} world @param {number[]} joints @param {number[]} tethers
 * @param {boolean} pinA `from` is pinned (the tethers run from it) @param {boolean} pinB `to` is pinned
 * @param {number} n links
 */
function markRope(world, joints, tethers, pinA, pinB, n) {
  const J = world.components.Joint
  const key = joints[0] + world.settings.capacity * world.generation[joints[0]]
  for (let k = 0; k < joints.length; k++) {
    const j = joints[k]
    J.rope[j] = key
    // joints[0] is the pin at point 0 when `from` is pinned, else the one at point 1
    J.ropeLo[j] = J.ropeHi[j] = pinA ? k : k + 1
  }
  for (let k = 0; k < tethers.length; k++) {
    const t = tethers[k]
    const i = k + 1 // the tether to the end of the i-th link from the root
    J.rope[t] = key
    J.ropeLo[t] = pinA ? 0 : n - i + 1
    J.ropeHi[t] = pinA ? (i === n && pinB ? n : i - 1) : n
  }
}

/**
 * Remove a rope's links (and with them every pin that holds one, including the pins to the
 * bodies at its ends; the bodies themselves stay and wake). Links already removed are skipped.
 * @param {PhysicsWorld} world
 * @param {{ links: number[] }} rope what spawnRope returned
 */
export function removeRope(world, rope) {
  checkWorld('removeRope', world)
  if (rope === null || typeof rope !== 'object' || !Array.isArray(rope.links))
    throw new Error(`removeRope: rope must be what spawnRope returned ({ links, joints }), got ${show(rope)}`)
  for (const e of rope.links) {
    if (typeof e !== 'number' || !Number.isSafeInteger(e) || e <= 0)
      throw new Error(`removeRope: rope.links must hold entity ids, got ${show(e)}`)
  }
  for (const e of rope.links) {
    if (
      e < world.settings.capacity &&
      entityExists(world, e) &&
      hasComponent(world, e, world.components.Body)
    )
      removeBody(world, e)
  }
}
