/**
 * Pointer picking: which body is under a world point. Pure (reads the world, writes nothing), so
 * it is unit-tested headless; the gallery calls it on pointer-down.
 *
 * Candidates are the bodies a pointer may grab: dynamic bodies, and pendulum bobs (kinematic,
 * moved in angle space by pendulumMotion; a scene may let the pointer swing them). Static and
 * other kinematic bodies are never picked, so pressing on a wall pans the camera.
 *
 * Shapes are tested in the body frame (rotate the point by −Angle about Position), with a
 * tolerance `tol` in metres so that thin and small bodies stay easy to hit with a finger.
 */
import { Or, hasComponent, query } from 'bitecs'

/**
 * Point inside a disc of radius r (+ tol) centred on (cx, cy)?
 * @param {number} px @param {number} py @param {number} cx @param {number} cy @param {number} r @param {number} tol
 * @returns {boolean}
 */
export function hitCircle(px, py, cx, cy, r, tol) {
  const dx = px - cx,
    dy = py - cy,
    rr = r + tol
  return dx * dx + dy * dy <= rr * rr
}

/**
 * Point within `tol` of a convex polygon whose local vertices/outward normals are
 * verts/norms[2·(start+k)], placed at (x, y) and rotated by `angle`. Tests the point against
 * every edge's supporting line (n·(p − v) ≤ tol): exact inside, and within tol of the edges
 * (corners extend a little further, which is what a finger wants).
 * @param {number} px @param {number} py
 * @param {number} x @param {number} y @param {number} angle
 * @param {ArrayLike<number>} verts @param {ArrayLike<number>} norms
 * @param {number} start @param {number} count
 * @param {number} tol
 * @returns {boolean}
 */
export function hitPolygon(px, py, x, y, angle, verts, norms, start, count, tol) {
  const c = Math.cos(angle),
    s = Math.sin(angle)
  const dx = px - x,
    dy = py - y
  // body frame: R(−angle)·d
  const lx = c * dx + s * dy,
    ly = -s * dx + c * dy
  for (let k = 0; k < count; k++) {
    const i = 2 * (start + k)
    if (norms[i] * (lx - verts[i]) + norms[i + 1] * (ly - verts[i + 1]) > tol) return false
  }
  return count >= 3
}

/**
 * Distance from a point to the segment a–b.
 * @param {number} px @param {number} py @param {number} ax @param {number} ay @param {number} bx @param {number} by
 * @returns {number}
 */
export function pointSegmentDistance(px, py, ax, ay, bx, by) {
  const ex = bx - ax,
    ey = by - ay
  const ll = ex * ex + ey * ey
  let t = ll > 0 ? ((px - ax) * ex + (py - ay) * ey) / ll : 0
  t = t < 0 ? 0 : t > 1 ? 1 : t
  return Math.hypot(px - (ax + t * ex), py - (ay + t * ey))
}

/**
 * Point within radius + tol of a capsule with local endpoints p1, p2, placed at (x, y), rotated.
 * @param {number} px @param {number} py
 * @param {number} x @param {number} y @param {number} angle
 * @param {number} p1x @param {number} p1y @param {number} p2x @param {number} p2y @param {number} r
 * @param {number} tol
 * @returns {boolean}
 */
export function hitCapsule(px, py, x, y, angle, p1x, p1y, p2x, p2y, r, tol) {
  const c = Math.cos(angle),
    s = Math.sin(angle)
  const dx = px - x,
    dy = py - y
  const lx = c * dx + s * dy,
    ly = -s * dx + c * dy
  return pointSegmentDistance(lx, ly, p1x, p1y, p2x, p2y) <= r + tol
}

/**
 * Does the body's shape contain the world point (within tol)? Bodies without a shape: false.
 * @param {import('../world.js').PhysicsWorld} world @param {number} e @param {number} px @param {number} py @param {number} tol
 * @returns {boolean}
 */
export function bodyContains(world, e, px, py, tol) {
  const { Position, Angle, Compound, Shape } = world.components
  if (hasComponent(world, e, Compound)) {
    // a compound body: any of its parts, each at its offset turned with the body (src/compound.js)
    const cs = Math.cos(Angle.value[e]),
      sn = Math.sin(Angle.value[e])
    for (let p = Compound.first[e]; p !== 0; p = Shape.next[p]) {
      const ox = Shape.offsetX[p],
        oy = Shape.offsetY[p]
      const cx = Position.x[e] + cs * ox - sn * oy,
        cy = Position.y[e] + sn * ox + cs * oy
      if (partContains(world, p, Angle.value[e], cx, cy, px, py, tol)) return true
    }
    return false
  }
  return partContains(world, e, Angle.value[e], Position.x[e], Position.y[e], px, py, tol)
}

/**
 * Does shape e, centred at (x, y) and turned by `angle`, contain the world point (within tol)?
 * @param {import('../world.js').PhysicsWorld} world @param {number} e @param {number} angle
 * @param {number} x @param {number} y @param {number} px @param {number} py @param {number} tol
 * @returns {boolean}
 */
function partContains(world, e, angle, x, y, px, py, tol) {
  const { Circle, Polygon, Capsule } = world.components
  if (hasComponent(world, e, Circle)) return hitCircle(px, py, x, y, Circle.radius[e], tol)
  if (hasComponent(world, e, Polygon)) {
    const pool = world.shapes
    return hitPolygon(px, py, x, y, angle, pool.verts, pool.norms, Polygon.start[e], Polygon.count[e], tol)
  }
  if (hasComponent(world, e, Capsule)) {
    return hitCapsule(
      px,
      py,
      x,
      y,
      angle,
      Capsule.p1x[e],
      Capsule.p1y[e],
      Capsule.p2x[e],
      Capsule.p2y[e],
      Capsule.radius[e],
      tol,
    )
  }
  return false
}

/**
 * The draggable body under the world point (px, py), or 0 when there is none. When several
 * overlap, the one drawn on top wins (higher Renderable.layer), then the one whose centre is
 * nearest. Exact hits beat hits that only fall inside the tolerance.
 * @param {import('../world.js').PhysicsWorld} world
 * @param {number} px m
 * @param {number} py m
 * @param {number} [tol] m, default 0
 * @returns {number} entity id, or 0
 */
export function pickBody(world, px, py, tol = 0) {
  const { Dynamic, Pendulum, Position, Renderable } = world.components
  const ids = query(world, [Or(Dynamic, Pendulum)])
  let best = 0,
    bestExact = false,
    bestLayer = Number.NEGATIVE_INFINITY,
    bestD = Number.POSITIVE_INFINITY
  for (let i = 0; i < ids.length; i++) {
    const e = ids[i]
    if (Renderable.visible[e] === 0 && hasComponent(world, e, Renderable)) continue
    if (!bodyContains(world, e, px, py, tol)) continue
    const exact = tol === 0 || bodyContains(world, e, px, py, 0)
    const layer = hasComponent(world, e, Renderable) ? Renderable.layer[e] : 0
    const d = Math.hypot(px - Position.x[e], py - Position.y[e])
    const better =
      exact !== bestExact
        ? exact
        : layer !== bestLayer
          ? layer > bestLayer
          : d < bestD || (d === bestD && e < best)
    if (best === 0 || better) {
      best = e
      bestExact = exact
      bestLayer = layer
      bestD = d
    }
  }
  return best
}
