/**
 * Which speculative contacts the narrow phase keeps, and as what (docs/physics.md, "Speculative
 * contacts", has the derivation and the figures).
 *
 * A pair's contact margin covers the speculative distance plus the step's motion (against static
 * and kinematic bodies and for bullets the whole motion: that is how a fast body is stopped at a
 * wall instead of passing through it). A speculative point (a gap s > 0) lets the solver close at
 * most s along the manifold's normal, the closest features' at the start of the step, so a body
 * that only passes near a shape met a wall across its path (a ball passing 7 cm beside the end of
 * a wall at 40 m/s was turned aside by 28 m/s). A manifold whose every point is apart by more
 * than MEET_TOLERANCE × linearSlop is therefore kept only where the shapes meet within the step:
 *
 *   - path d: the relative translation over the step, start velocities plus gravity's share over
 *     the substeps; threshold h: the tolerance, what turning can move a surface point, a free
 *     fall's share for a dynamic body (it may be held up instead), the parabola's distance from
 *     its chord;
 *   - inert (the path closes less than the gap along the normal, one substep past the step
 *     included: the relax pass looks that far): kept within the speculative distance, as with
 *     continuous collision off, dropped beyond it (the margin was widened for motion the pair
 *     does not have); the shapes cannot meet (s(t) is convex);
 *   - else Newton's method on s(t) − h with B moved along t·d (convex: the iterates never pass
 *     the first meeting, and a normal the path stops approaching is a miss): a miss is dropped; a
 *     meeting at t is solved with the manifold found there, moved back along the path
 *     (s₀ = s(t) + t·(−d·n)), so a graze is solved as a graze;
 *   - kept as they are: a pair that turns by more than its gap, one left undecided, a meeting after
 *     a motion shorter than the speculative distance, and between two dynamic bodies (bullets
 *     aside) every contact within the speculative distance and the start manifold of one that
 *     meets (their velocities change within the step by more than the start motion tells; those
 *     contacts keep a deep pile still, as Box2D keeps them).
 *
 * Scenes with exact impacts (sweepAll) keep every manifold, untouched by this (the narrow phase
 * does not call it): their resolver takes each one as a candidate and times its impacts itself.
 */
import { SHAPE_CIRCLE } from '../../components/shape.js'
import {
  K_FAR,
  K_MARGIN,
  M_COUNT,
  M_NX,
  M_NY,
  M_POINT_STRIDE,
  M_POINTS,
  P_AAX,
  P_AAY,
  P_ABX,
  P_ABY,
  P_ID,
  P_SEP,
} from '../collide/manifold.js'
import { circleCircle, collideShapes } from './narrowphase.js'
import { AWAKE, F_BULLET } from './broadphase.js'

/** A gap up to this many linear slops is a contact without a sweep (resting contacts sit there). */
export const MEET_TOLERANCE = 0.25

/** Newton iterations of the sweep; an undecided pair keeps its manifold. */
export const MEET_ITERATIONS = 16

/**
 * The manifold the pair (a, b) keeps this step, its kernel output (pc points) in bp.manifold: as
 * it is (its shapes touch, or the sweep is undecided), none (they do not meet within the step),
 * or, when the sweep finds them meeting at t, the manifold of the shapes met, written back into
 * bp.manifold at the start of the step: its normal and points are the ones at the meeting, each
 * separation the gap the path closes to reach it, s₀ = s(t) + t·(−d·n). So a grazing touch is
 * solved as a graze (the start-of-step normal of a ball meeting a wall's end made the end a wall
 * across its path) and a head-on one as before. bp.swept tells the narrow phase which it was (a
 * swept manifold is not kept for manifold reuse: it was not found at the start pose).
 * Only integers and references cross the call (doubles passed to a function V8 does not inline
 * are boxed: docs/architecture.md, "Hot loops").
 * @param {import('../world.js').PhysicsWorld} world
 * @param {import('./broadphase.js').BroadPhase} bp
 * @param {number} a @param {number} b the kernel's shapes (a has the higher type)
 * @param {number} pc the manifold's point count (> 0)
 * @returns {number} the point count kept: 0 drops the manifold
 */
export function speculativeContact(world, bp, a, b, pc) {
  bp.swept = false
  const out = bp.manifold
  const S = world.settings
  const tol = MEET_TOLERANCE * S.linearSlop
  const s0 =
    pc === 2 ? Math.min(out[M_POINTS + P_SEP], out[M_POINTS + M_POINT_STRIDE + P_SEP]) : out[M_POINTS + P_SEP]
  if (!(s0 > tol)) return pc
  const cls = bp.cls
  // between two dynamic bodies a contact within the speculative distance is kept as it is (as
  // Box2D keeps them): in a pile the velocities change within the step by more than the start
  // motion tells, and those contacts are what keeps a deep pile still
  if (cls[a] >= AWAKE && cls[b] >= AWAKE && s0 <= S.speculativeDistance) return pc
  const c = world.components
  const dt = S.dt
  const vx = c.Velocity.x,
    vy = c.Velocity.y,
    w = c.AngularVelocity.value
  const type = c.Shape.type,
    bound = c.Shape.boundRadius,
    owner = c.Shape.body
  const gs = c.GravityScale.value
  // gravity's share of each awake dynamic body's displacement over the n substeps (symplectic
  // Euler: v·dt + g·dt²·(n + 1)/2n), relative: B's minus A's
  const ga = cls[a] === AWAKE ? gs[owner[a]] : 0,
    gb = cls[b] === AWAKE ? gs[owner[b]] : 0
  const n = S.substeps
  const gk = (dt * dt * (n + 1)) / (2 * n)
  const agx = (gb - ga) * world.gravity.x,
    agy = (gb - ga) * world.gravity.y
  const dx = (vx[b] - vx[a]) * dt + agx * gk,
    dy = (vy[b] - vy[a]) * dt + agy * gk
  const len = Math.sqrt(dx * dx + dy * dy)
  // how far turning can move a surface point in the step (a disc's turning moves none)
  const R =
    ((type[a] === SHAPE_CIRCLE ? 0 : Math.abs(w[a]) * bound[a]) +
      (type[b] === SHAPE_CIRCLE ? 0 : Math.abs(w[b]) * bound[b])) *
    dt
  // a dynamic body may be held up by its other contacts instead of falling, so the path may bend
  // by a free fall's share either way
  const g = Math.sqrt(world.gravity.x * world.gravity.x + world.gravity.y * world.gravity.y)
  const held = g * gk * Math.max(Math.abs(ga), Math.abs(gb))
  const h = tol + R + held + 0.125 * Math.sqrt(agx * agx + agy * agy) * dt * dt
  if (!(s0 > h)) return pc // turning alone may close the gap: keep (never a missed wall)
  // The path does not close the manifold's gap along its normal, not even one substep past the
  // step (the solver's relax pass, after the last substep's positions, keeps the next substep's
  // motion within the gap too): then the manifold cannot act (its points move by at most R
  // besides), and the shapes cannot meet within the step (s is convex: s(t) ≥ s0 − t·closing). An
  // ordinary speculative contact within the speculative distance (kept as with continuous
  // collision off: it acts only if the velocities change within the step), none beyond it (the
  // margin was widened for motion the pair does not have).
  const ahead = (n + 1) / n
  if (!(ahead * (h - (dx * out[M_NX] + dy * out[M_NY])) > s0)) return s0 <= S.speculativeDistance ? pc : 0
  const P = c.Position
  const x0 = P.x[b],
    y0 = P.y[b]
  const narrow = bp.narrow
  const block = narrow.block
  const margin = block[K_MARGIN]
  // a probe farther apart than the whole path can close is a miss
  block[K_MARGIN] = len + h + S.speculativeDistance
  // a fast body's probes (its path longer than half its reach) meet a chain segment as a plain
  // one-sided segment: the neighbours' rules would leave a probe that lands over a neighbour to
  // the neighbour, whose own probes may land over this one, and a fast body slanting onto a chain
  // went through; a slow one keeps the rules (a disc rolling over a convex vertex met the next
  // segment's end as a corner and slipped by 0.5 %: src/collide/chain.js)
  const far = block[K_FAR]
  block[K_FAR] = len > 0.5 * bound[b] ? 0 : far
  const probe = bp.probe
  const ta = type[a],
    tb = type[b]
  let nx = out[M_NX],
    ny = out[M_NY]
  let s = s0
  let t = 0
  let k = pc // undecided after the iterations: keep the manifold as it is
  for (let it = 0; it < MEET_ITERATIONS; it++) {
    // s(t) convex: s(t') ≥ s + (t' − t)·(d·n), so a path that does not approach n never comes closer
    const closing = -(dx * nx + dy * ny)
    if (!(closing > 0)) {
      k = 0
      break
    }
    // aimed a quarter of the tolerance below h, so that a path that crosses h reaches it in a
    // few steps (Newton's iterates only approach a root from one side)
    t += (s - h + 0.25 * tol) / closing
    if (!(t < 1)) {
      k = 0
      break
    }
    P.x[b] = x0 + t * dx
    P.y[b] = y0 + t * dy
    const m =
      ta === SHAPE_CIRCLE ? circleCircle(narrow, a, b, probe) : collideShapes(narrow, a, b, ta, tb, probe)
    if (m === 0) {
      k = 0
      break
    }
    s =
      m === 2
        ? Math.min(probe[M_POINTS + P_SEP], probe[M_POINTS + M_POINT_STRIDE + P_SEP])
        : probe[M_POINTS + P_SEP]
    nx = probe[M_NX]
    ny = probe[M_NY]
    if (!(s > h)) {
      k = -m // met at t
      break
    }
  }
  // the kernels read Position: restored bit for bit, and the pair's margin with it
  P.x[b] = x0
  P.y[b] = y0
  block[K_MARGIN] = margin
  block[K_FAR] = far
  // kept as it is: undecided, or met after a motion too short for the normal to turn, or met by
  // two dynamic bodies (not bullets), whose start velocities tell less of where they meet than
  // of whether they can (both change within the step; the pile tests settle as before)
  if (k >= 0) return k
  if (len <= S.speculativeDistance) return pc
  if (cls[a] >= AWAKE && cls[b] >= AWAKE && ((bp.flags[a] | bp.flags[b]) & F_BULLET) === 0) return pc
  // met at t: the probe's manifold, moved back along the path to the start of the step; a point
  // the pair's margin would not have reported is left out (by convexity the nearest one's gap is
  // at most s0, within it)
  const m = -k
  const closing = -(dx * nx + dy * ny)
  let q = 0
  for (let j = 0; j < m; j++) {
    const o = M_POINTS + M_POINT_STRIDE * j
    const st = probe[o + P_SEP]
    const ss = st + t * closing
    if (!(ss < margin)) continue
    // each body's own surface point (B's relative to its centre is the same at the start: the
    // probe only translated it), then the midpoint convention of the kernels at gap ss
    const e = 0.5 * (ss - st)
    const r = M_POINTS + M_POINT_STRIDE * q++
    out[r + P_AAX] = probe[o + P_AAX] + e * nx
    out[r + P_AAY] = probe[o + P_AAY] + e * ny
    out[r + P_ABX] = probe[o + P_ABX] - e * nx
    out[r + P_ABY] = probe[o + P_ABY] - e * ny
    out[r + P_SEP] = ss
    out[r + P_ID] = probe[o + P_ID]
  }
  if (q === 0) return pc // (not convex after all: the start manifold, as it is)
  out[M_NX] = nx
  out[M_NY] = ny
  out[M_COUNT] = q
  bp.swept = true
  return q
}
