import { query } from 'bitecs'
import { findGround } from '../src/contacts.js'
import { defineSystem, Phase } from '../src/pipeline.js'
import { shapeCast } from '../src/query.js'
import { teleport } from '../src/control.js'

/**
 * The character controller (src/character.js, components/character.js), once per step before
 * detection. For every Character:
 *
 * 1. Ground: groundOf's search (src/contacts.js findGround) with the character's maxSlope, on the last step's
 *    contacts. Not grounded for 0.15 s after a take-off (the contacts it jumped from are still
 *    listed) nor while leaving the ground faster than 0.5 m/s.
 * 2. Walk: the velocity relative to the ground along the ground's tangent t = (−n_y, n_x) moves
 *    towards move·maxSpeed by at most accel·dt; the relative velocity along the normal is set to
 *    0 (no bounce on landing, no hop over crests), so v = v_ground + u·t: a character on a moving
 *    platform moves with it exactly. In the air, while steering, only the x velocity changes, by
 *    airAccel·dt; without input it keeps its momentum.
 * 3. Standing on a slope: the character has friction 0 (walls do not hold it), so on walkable
 *    ground gravity's tangential part is cancelled by a force F = −m·(g − (g·n)·n); with its
 *    tangential velocity set, nothing moves it along a slope it stands on. Steeper than maxSlope
 *    groundOf finds no ground: nothing cancels gravity and it slides (frictionless slope:
 *    a = g·sin θ, docs/physics.md "Inclines").
 * 4. Jump: a buffered request (jumpBuffer) while grounded or within coyoteTime of leaving the
 *    ground sets the velocity along "up" to the ground's plus √(2·|g|·jumpHeight), the take-off
 *    speed that reaches jumpHeight at the apex (v² = 2·g·h).
 * 5. Steps: walking into a steep face, it casts its box (src/query.js shapeCast) up by maxStep,
 *    forward past the face, and down; if that lands on walkable ground no higher than maxStep
 *    above its feet it is teleported there (velocity kept), else the face stops it.
 *
 * Reads Character, Position, Velocity, Mass, GravityScale, world.contacts; writes Velocity,
 * Force, Character state; teleports on steps. No allocation per character per step: the cast's
 * shape, pose, translation, hit and filter are made once per world (setup).
 */
export const controlCharacters = defineSystem({
  name: 'controlCharacters',
  phase: Phase.Forces,
  setup(world) {
    /** @type {any} */
    const S = {
      self: 0,
      shape: { type: 'box', width: 1, height: 1 },
      pose: { x: 0, y: 0 },
      tr: { x: 0, y: 0 },
      hit: { entity: 0, x: 0, y: 0, nx: 0, ny: 0, fraction: 0 },
      ground: { ground: 0, nx: 0, ny: 0, slope: 0, vx: 0, vy: 0 },
      to: { x: 0, y: 0 },
    }
    S.opts = { filter: (/** @type {number} */ o) => o !== S.self }
    world.resources.characterControl = S
  },
  run(world, dt) {
    const c = world.components
    const C = c.Character
    const ents = query(world, [C])
    if (ents.length === 0) return
    const S = world.resources.characterControl
    const vx = c.Velocity.x,
      vy = c.Velocity.y,
      fx = c.Force.x,
      fy = c.Force.y,
      mass = c.Mass.mass,
      gs = c.GravityScale.value
    const gx0 = world.gravity.x,
      gy0 = world.gravity.y
    const g0 = Math.hypot(gx0, gy0)
    // "up": against gravity, −y without it
    const ux = g0 > 0 ? -gx0 / g0 : 0,
      uy = g0 > 0 ? -gy0 / g0 : -1
    for (let i = 0; i < ents.length; i++) {
      const e = ents[i]
      const gx = gx0 * gs[e],
        gy = gy0 * gs[e]
      let gr = findGround(world, e, C.maxSlope[e], S.ground)
      C.sinceJump[e] += dt
      if (gr !== null) {
        // leaving it: just jumped, or moving away from it faster than a landing settles
        const away = (vx[e] - gr.vx) * gr.nx + (vy[e] - gr.vy) * gr.ny
        if (C.sinceJump[e] < 0.15 || away > 0.5) gr = null
      }
      if (gr !== null) {
        C.grounded[e] = 1
        C.ground[e] = gr.ground
        C.groundVx[e] = gr.vx
        C.groundVy[e] = gr.vy
        C.airTime[e] = 0
      } else {
        C.grounded[e] = 0
        C.ground[e] = 0
        if (C.airTime[e] < Number.MAX_VALUE) C.airTime[e] += dt
      }
      const target = C.move[e] * C.maxSpeed[e]
      if (gr !== null) {
        const nx = gr.nx,
          ny = gr.ny
        // tangent along the ground, pointing towards +x on a floor (n = (0, −1) → t = (1, 0))
        const tx = -ny,
          ty = nx
        const rvx = vx[e] - gr.vx,
          rvy = vy[e] - gr.vy
        let u = rvx * tx + rvy * ty
        const du = C.accel[e] * dt
        u = u < target ? Math.min(target, u + du) : Math.max(target, u - du)
        vx[e] = gr.vx + u * tx
        vy[e] = gr.vy + u * ty
        // cancel gravity along the ground: F = −m·(g − (g·n)·n)
        const gn = gx * nx + gy * ny
        fx[e] -= mass[e] * (gx - gn * nx)
        fy[e] -= mass[e] * (gy - gn * ny)
        world.forcesDirty = true
        if (target !== 0 && C.maxStep[e] > 0) climbStep(world, S, e, target > 0 ? 1 : -1, Math.abs(u) * dt)
      } else if (target !== 0) {
        // air control only while steering: without input it keeps its momentum (a slide down a
        // steep slope, a jump off a moving platform)
        const du = C.airAccel[e] * dt
        const v = vx[e]
        vx[e] = v < target ? Math.min(target, v + du) : Math.max(target, v - du)
      }
      // jump: buffered request, on the ground or within coyote time of leaving it
      if (C.jumpPending[e] > 0) {
        if (C.airTime[e] <= C.coyoteTime[e] && C.sinceJump[e] >= 0.15) {
          const g = g0 * gs[e]
          const v0 = Math.sqrt(2 * Math.abs(g) * C.jumpHeight[e])
          // velocity along up := the ground's (last known) + v0; the rest is kept
          const bx = C.groundVx[e],
            by = C.groundVy[e]
          const along = (vx[e] - bx) * ux + (vy[e] - by) * uy
          vx[e] += (v0 - along) * ux
          vy[e] += (v0 - along) * uy
          if (gr !== null) {
            // the ground no longer carries it: undo this step's slope force
            const gn = gx * gr.nx + gy * gr.ny
            fx[e] += mass[e] * (gx - gn * gr.nx)
            fy[e] += mass[e] * (gy - gn * gr.ny)
          }
          C.jumpPending[e] = 0
          C.sinceJump[e] = 0
          C.airTime[e] = Number.MAX_VALUE
          C.grounded[e] = 0
          C.jumps[e]++
        } else {
          C.jumpPending[e] = Math.max(0, C.jumpPending[e] - dt)
        }
      }
      if (gr === null) {
        C.groundVx[e] = 0
        C.groundVy[e] = 0
      }
    }
  },
})

/** skin the probes keep above the ground, m (more than the contact slop, 5 mm) */
const SKIN = 0.02
/** how far past a step's edge the character is set down, m */
const OVER = 0.05

/**
 * Walking (dir ±1 along x, reach m this step) into a steep face: climb it if a box cast up by
 * maxStep, forward and down finds walkable ground at most maxStep above the feet.
 * @param {import('../src/world.js').PhysicsWorld} world @param {any} S @param {number} e
 * @param {number} dir @param {number} reach
 */
function climbStep(world, S, e, dir, reach) {
  const c = world.components
  const C = c.Character
  const x = c.Position.x[e],
    y = c.Position.y[e]
  const hw = C.halfWidth[e],
    hh = C.halfHeight[e],
    maxStep = C.maxStep[e]
  const minCos = Math.cos(C.maxSlope[e])
  S.self = e
  S.shape.width = 2 * hw
  S.shape.height = 2 * hh
  const look = reach + 0.03
  // 1. a face ahead, just above the ground?
  S.pose.x = x
  S.pose.y = y - SKIN
  S.tr.x = dir * look
  S.tr.y = 0
  const wall = shapeCast(world, S.shape, S.pose, S.tr, S.opts, S.hit)
  if (wall === null || -wall.ny >= minCos || wall.nx * dir >= 0) return
  const gap = wall.fraction * look
  // 2. room above?
  S.tr.x = 0
  S.tr.y = -maxStep
  const up = shapeCast(world, S.shape, S.pose, S.tr, S.opts, S.hit)
  const rise = up === null ? maxStep : up.fraction * maxStep
  const y1 = y - SKIN - rise
  // 3. forward over the edge
  const fwd = gap + OVER
  S.pose.y = y1
  S.tr.x = dir * fwd
  S.tr.y = 0
  if (shapeCast(world, S.shape, S.pose, S.tr, S.opts, S.hit) !== null) return
  // 4. down onto the step
  S.pose.x = x + dir * fwd
  S.tr.x = 0
  S.tr.y = rise + SKIN
  const down = shapeCast(world, S.shape, S.pose, S.tr, S.opts, S.hit)
  if (down === null || -down.ny < minCos) return
  const landY = y1 + down.fraction * (rise + SKIN)
  const height = y - landY
  // the cast stops within a quarter of the slop above the surface: allow that much
  if (height <= 0.25 * world.settings.linearSlop || height > maxStep + 0.25 * world.settings.linearSlop)
    return
  S.to.x = x + dir * fwd
  S.to.y = landY
  teleport(world, e, S.to)
}
