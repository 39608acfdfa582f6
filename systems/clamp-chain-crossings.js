import { SHAPE_CHAIN_SEGMENT } from '../components/shape.js'
import { AWAKE, STATIC } from '../src/collision/broadphase.js'
import { defineSystem, Phase } from '../src/pipeline.js'

/**
 * Chains are one-sided, so a body whose centre ends a step behind a chain segment is let through
 * from then on. The speculative contacts stop a fast body where its path meets the chain, along
 * the normal found there; what is left of its motion along that contact's plane carries it on
 * within the step, and past the segment's end the plane is not the chain: a disc slanting onto a
 * wavy chain at 20–60 m/s ended behind it about once in 25 throws (a compound of two-sided
 * segments lets as many through). So after the solve, as Box2D's continuous collision does for
 * chain segments (the centroid's path from in front of a segment to behind it, within its span,
 * is a crossing), a dynamic body whose centre crossed a segment within the step is moved back
 * along its path to where its centre is its bounding radius in front of the segment's line (or
 * where it started, if that is nearer): its surface is then at the segment or in front of it, and
 * the next step's contact takes it. Its velocity is kept (Box2D keeps it at the time of impact).
 *
 * Candidates are this step's broad-phase pairs (a segment and a shape of an awake dynamic body:
 * the pairs' swept boxes cover the step's motion); a world without chains costs one test.
 */
export const clampChainCrossings = defineSystem({
  name: 'clampChainCrossings',
  phase: Phase.PostSolve,
  run(world) {
    const bp = world.broadphase
    if (bp === undefined || world.q.chainSegments.dense.length === 0 || world.q.awake.dense.length === 0)
      return
    const c = world.components
    // a body moved back may now cross another segment on its shorter path (in a valley the point
    // in front of one side can be behind the other): again, until a pass moves nothing
    for (let pass = 0; pass < 4; pass++) {
      const moved = clampCrossings(
        bp.pairs,
        bp.pairCount,
        bp.cls,
        bp.cos,
        bp.sin,
        c.Shape.type,
        c.Shape.body,
        c.Shape.boundRadius,
        c.Compound.boundRadius,
        c.Position.x,
        c.Position.y,
        c.PrevPosition.x,
        c.PrevPosition.y,
        c.Capsule,
        world.q.compounds,
      )
      if (moved === 0) break
    }
  },
})

/**
 * The loop over the pairs, alone in its function (docs/architecture.md, "Hot loops").
 * @param {Int32Array} pairs @param {number} np @param {Uint8Array} cls
 * @param {Float64Array} cos @param {Float64Array} sin the segments' rotations (the broad phase's)
 * @param {Uint8Array} type @param {Int32Array} owner @param {Float64Array} bound @param {Float64Array} reach
 * @param {Float64Array} px @param {Float64Array} py @param {Float64Array} qx @param {Float64Array} qy
 * @param {{ p1x: Float64Array, p1y: Float64Array, p2x: Float64Array, p2y: Float64Array }} K
 * @param {import('../src/world.js').Query} compounds
 * @returns {number} how many times a body was moved back
 */
function clampCrossings(pairs, np, cls, cos, sin, type, owner, bound, reach, px, py, qx, qy, K, compounds) {
  let moved = 0
  for (let p = 0; p < np; p++) {
    let s = pairs[2 * p],
      o = pairs[2 * p + 1]
    if (type[o] === SHAPE_CHAIN_SEGMENT) {
      const t = s
      s = o
      o = t
    }
    // (a chain made kinematic with setBodyType moves: its lines are not where the step began)
    if (type[s] !== SHAPE_CHAIN_SEGMENT || cls[s] !== STATIC || cls[o] !== AWAKE) continue
    const b = owner[o]
    // the segment in the world (a static part: its slots hold its world pose)
    const cs = cos[s],
      sn = sin[s]
    const ax = px[s] + cs * K.p1x[s] - sn * K.p1y[s],
      ay = py[s] + sn * K.p1x[s] + cs * K.p1y[s]
    const ex = cs * (K.p2x[s] - K.p1x[s]) - sn * (K.p2y[s] - K.p1y[s]),
      ey = sn * (K.p2x[s] - K.p1x[s]) + cs * (K.p2y[s] - K.p1y[s])
    const len = Math.sqrt(ex * ex + ey * ey)
    const nx = ey / len,
      ny = -ex / len
    // the centre's distances in front of the segment's line at the step's start and end
    const x0 = qx[b],
      y0 = qy[b],
      x1 = px[b],
      y1 = py[b]
    const d0 = nx * (x0 - ax) + ny * (y0 - ay),
      d1 = nx * (x1 - ax) + ny * (y1 - ay)
    if (!(d0 >= 0 && d1 < 0)) continue
    // where the path crosses the line: within the segment's span?
    const f = d0 / (d0 - d1)
    const u = ex * (x0 + f * (x1 - x0) - ax) + ey * (y0 + f * (y1 - y0) - ay)
    if (u < 0 || u > len * len) continue
    const r = compounds.has(b) ? reach[b] : bound[b]
    const keep = d0 < r ? d0 : r
    const g = (d0 - keep) / (d0 - d1)
    px[b] = x0 + g * (x1 - x0)
    py[b] = y0 + g * (y1 - y0)
    moved++
  }
  return moved
}
