/**
 * renderDebug (browser only, PixiJS v8): debug overlays toggled from the gallery panel, drawn in
 * screen pixels into one Graphics cleared every frame. Everything is drawn at the current
 * physics state (what the solver saw), not the interpolated pose.
 *
 * - AABBs: world.broadphase.aabb (Float64Array, body e at 4·e: minX, minY, maxX, maxY), for
 *   every collider.
 * - Contacts: world.contacts (manifold i has pointCount[i] points, point j at k = 2i + j; the
 *   point is Position[bodyA[i]] + anchorA[k]); a dot per point, the normal (A → B) as a short
 *   line, and when separation < 0 the minimum translation vector of B, −separation·normal,
 *   drawn to scale (and at least 4 px long so that shallow overlaps stay visible).
 * - Velocities: Velocity of awake dynamic bodies (the velocity of the centre of mass, drawn from
 *   Position, the centre; a compound's origin is elsewhere: src/frame.js), as the displacement
 *   over 0.1 s.
 * - Sleeping bodies are tinted by renderBodies (same flags object).
 * Each overlay is a no-op when its resource is absent (the pendulum has no broad phase).
 * In a dense scene (more than DENSE bodies) everything is drawn only inside a lens around the
 * pointer, outlined, so the overlays stay readable on thousands of circles.
 */
import { Graphics } from 'pixi.js'
import { defineSystem, Phase } from '../pipeline.js'

/**
 * Above this many bodies the overlays are drawn only inside a lens around the pointer (or the
 * view centre): a few hundred boxes, arrows and dots are readable, three thousand are not.
 */
const DENSE = 300
/** lens radius, CSS px */
const LENS_PX = 170

/**
 * Is the screen point (x, y) within sqrt(r2) px of (cx, cy)?
 * @param {number} x @param {number} y @param {number} cx @param {number} cy @param {number} r2
 * @returns {boolean}
 */
function within(x, y, cx, cy, r2) {
  return (x - cx) * (x - cx) + (y - cy) * (y - cy) <= r2
}

/** seconds of motion a velocity arrow shows */
const VELOCITY_SECONDS = 0.1
/** px */
const NORMAL_LENGTH = 14

/**
 * @param {import('./render-bodies.js').RenderView} view
 * @returns {import('../pipeline.js').System}
 */
export function createRenderDebug(view) {
  return defineSystem({
    name: 'renderDebug',
    phase: Phase.Render,
    setup(world) {
      const g = new Graphics({ label: 'debug-draw' })
      view.stage.addChild(g)
      world.resources.renderDebug = { g }
    },
    teardown(world) {
      const R = /** @type {{ g: Graphics } | undefined} */ (world.resources.renderDebug)
      if (!R) return
      R.g.destroy()
      world.resources.renderDebug = undefined
    },
    run(world) {
      const g = /** @type {{ g: Graphics }} */ (world.resources.renderDebug).g
      g.clear()
      const flags = view.flags
      if (!flags) return
      const cam = view.camera
      const s = cam.scale,
        ox = cam.x,
        oy = cam.y
      const { Position, Velocity } = world.components
      // the lens: in a dense scene only what lies within LENS_PX of the pointer is drawn
      const dense = world.q.bodies.dense.length > DENSE
      const lx = dense && world.input.pointerPx !== undefined ? world.input.pointerPx : cam.width / 2,
        ly = dense && world.input.pointerPy !== undefined ? world.input.pointerPy : cam.height / 2
      const R2 = dense ? LENS_PX * LENS_PX : Number.POSITIVE_INFINITY
      if (dense && (flags.aabbs || flags.contacts || flags.velocities)) {
        g.circle(lx, ly, LENS_PX).stroke({ width: 1, color: 0xffffff, alpha: 0.35 })
      }

      const aabb = world.broadphase?.aabb
      if (flags.aabbs && aabb) {
        const ids = world.q.colliders.dense
        let any = false
        for (let i = 0; i < ids.length; i++) {
          const o = 4 * ids[i]
          if (o + 3 >= aabb.length) continue
          const x0 = ox + s * aabb[o],
            y0 = oy + s * aabb[o + 1]
          if (dense && !within(x0, y0, lx, ly, R2)) continue
          g.rect(x0, y0, s * (aabb[o + 2] - aabb[o]), s * (aabb[o + 3] - aabb[o + 1]))
          any = true
        }
        if (any) g.stroke({ width: 1, color: 0x66bb6a, alpha: 0.8 })
      }

      const C = world.contacts
      if (flags.contacts && C && C.count > 0) {
        const px = Position.x,
          py = Position.y
        // points
        for (let i = 0; i < C.count; i++) {
          const a = C.bodyA[i]
          for (let j = 0; j < C.pointCount[i]; j++) {
            const k = 2 * i + j
            const x = ox + s * (px[a] + C.anchorAx[k]),
              y = oy + s * (py[a] + C.anchorAy[k])
            if (within(x, y, lx, ly, R2)) g.circle(x, y, 2.5)
          }
        }
        g.fill({ color: 0xff5252 })
        // normals, A → B
        for (let i = 0; i < C.count; i++) {
          const a = C.bodyA[i]
          const nx = C.normalX[i],
            ny = C.normalY[i]
          for (let j = 0; j < C.pointCount[i]; j++) {
            const k = 2 * i + j
            const x = ox + s * (px[a] + C.anchorAx[k]),
              y = oy + s * (py[a] + C.anchorAy[k])
            if (!within(x, y, lx, ly, R2)) continue
            g.moveTo(x, y).lineTo(x + NORMAL_LENGTH * nx, y + NORMAL_LENGTH * ny)
          }
        }
        g.stroke({ width: 1.5, color: 0xffd54f })
        // minimum translation vector of B where the pair overlaps
        let any = false
        for (let i = 0; i < C.count; i++) {
          const a = C.bodyA[i]
          const nx = C.normalX[i],
            ny = C.normalY[i]
          for (let j = 0; j < C.pointCount[i]; j++) {
            const k = 2 * i + j
            const sep = C.separation[k]
            if (!(sep < 0)) continue
            const len = Math.max(-sep * s, 4)
            const x = ox + s * (px[a] + C.anchorAx[k]),
              y = oy + s * (py[a] + C.anchorAy[k])
            if (!within(x, y, lx, ly, R2)) continue
            g.moveTo(x, y).lineTo(x + len * nx, y + len * ny)
            any = true
          }
        }
        if (any) g.stroke({ width: 3, color: 0xe040fb, alpha: 0.9 })
      }

      if (flags.velocities) {
        const ids = world.q.awake.dense
        const vx = Velocity.x,
          vy = Velocity.y,
          px = Position.x,
          py = Position.y
        const k = VELOCITY_SECONDS * s
        let any = false
        for (let i = 0; i < ids.length; i++) {
          const e = ids[i]
          if (vx[e] === 0 && vy[e] === 0) continue
          const x = ox + s * px[e],
            y = oy + s * py[e]
          if (!within(x, y, lx, ly, R2)) continue
          g.moveTo(x, y).lineTo(x + k * vx[e], y + k * vy[e])
          any = true
        }
        // pendulum bobs are kinematic: their velocity is written by pendulumMotion too
        const pend = world.q.pendulums.dense
        for (let i = 0; i < pend.length; i++) {
          const e = pend[i]
          const x = ox + s * px[e],
            y = oy + s * py[e]
          g.moveTo(x, y).lineTo(x + k * vx[e], y + k * vy[e])
          any = true
        }
        if (any) g.stroke({ width: 1.5, color: 0x40c4ff })
      }
    },
  })
}
