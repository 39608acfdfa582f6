/**
 * What a change to a body wakes. Every change to a body or shape that something may sleep
 * against (a shape added or removed, a teleport, a type change, a static or kinematic body
 * spawned, a joint made or removed) goes through wakeTouching once the change is made: it wakes
 * the body's island, every sleeping body that rests on it (its manifolds, which the store keeps
 * for sleeping pairs too: what it touched before the change), and every sleeping body its shapes
 * now overlap (what it touches at its new place or with its new shape). The last is needed
 * because detection never tests a sleeping body against a static one (nothing there can move),
 * so a static block put into a sleeping pile would otherwise stay inside it, unseen.
 */
import { wakeBody } from './body.js'

/**
 * Wake body e, what rests on it and what its shapes now overlap (see the module comment); with
 * `shape` (a part of e being added or removed), only what rests on or overlaps that part, so a
 * part cut from a static terrain wakes the piles on that part, not on the whole terrain. Costs
 * nothing beyond waking e while no body sleeps; else one pass over the contacts and one over the
 * sleeping bodies (a game-time call, not a per-step one).
 * @param {import('./world.js').PhysicsWorld} world @param {number} e a body
 * @param {number} [shape] one of e's parts, or 0: all of e
 */
export function wakeTouching(world, e, shape = 0) {
  wakeBody(world, e)
  if (world.q.sleeping.dense.length === 0) return
  const C = world.contacts
  const dyn = world.q.dynamic
  for (let i = 0; i < C.count; i++) {
    if (shape !== 0 && C.shapeA[i] !== shape && C.shapeB[i] !== shape) continue
    const a = C.bodyA[i],
      b = C.bodyB[i]
    if (a === e && dyn.has(b)) wakeBody(world, b)
    else if (b === e && dyn.has(a)) wakeBody(world, a)
  }
  wakeOverlapped(world, e, shape)
}

/**
 * Wake every sleeping body one of whose shapes' broad-phase boxes (still those of where it fell
 * asleep: a sleeping body does not move) overlaps a shape of e, each taken as its bounding disc
 * grown by the speculative distance (conservative: a body merely close by wakes too, and sleeps
 * again; none that overlaps is missed).
 * @param {import('./world.js').PhysicsWorld} world @param {number} e @param {number} shape 0: all of e
 */
function wakeOverlapped(world, e, shape) {
  const bp = world.broadphase
  if (!bp) return
  const c = world.components
  const px = c.Position.x,
    py = c.Position.y,
    bound = c.Shape.boundRadius,
    next = c.Shape.next
  const compounds = world.q.compounds
  const colliders = world.q.colliders
  const aabb = bp.aabb
  const margin = world.settings.speculativeDistance
  const sleeping = world.q.sleeping.dense
  /** @type {number[]} */
  const hits = []
  const many = shape === 0 && compounds.has(e)
  for (let s = shape !== 0 ? shape : many ? c.Compound.first[e] : e; s !== 0; s = many ? next[s] : 0) {
    if (!colliders.has(s)) continue
    const r = bound[s] + margin
    const x0 = px[s] - r,
      x1 = px[s] + r,
      y0 = py[s] - r,
      y1 = py[s] + r
    for (let i = 0; i < sleeping.length; i++) {
      const b = sleeping[i]
      for (let t = compounds.has(b) ? c.Compound.first[b] : b; t !== 0; t = compounds.has(b) ? next[t] : 0) {
        const o = 4 * t
        if (aabb[o] <= x1 && aabb[o + 2] >= x0 && aabb[o + 1] <= y1 && aabb[o + 3] >= y0) {
          hits.push(b)
          break
        }
      }
    }
  }
  // woken after the search: waking changes the sleeping query being walked
  for (const b of hits) wakeBody(world, b)
}
