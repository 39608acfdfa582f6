/**
 * Scene thumbnails for the landing page, generated from the scenes themselves: the scene is
 * loaded headless (no PixiJS), stepped for a moment of simulated time, and its bodies, joints
 * and the scene's own drawUnder/draw hooks are painted into a small 2D canvas, framed on the
 * scene's view region. Nothing is hand-drawn; a change to a scene changes its card.
 */
import { hasComponent, query } from 'bitecs'
import { JOINT_DISTANCE } from '../../components/joint.js'
import { frameToWorld } from '../frame.js'
import { step } from '../loop.js'
import { loadScene, sceneView } from '../scene.js'

/** simulated seconds before the picture is taken */
const SETTLE_S = 0.6

/** @param {number} c 0xRRGGBB @param {number} [a] */
const css = (c, a = 1) => `rgba(${(c >> 16) & 255}, ${(c >> 8) & 255}, ${c & 255}, ${a})`

/**
 * Paint the scene into the canvas (its CSS size × devicePixelRatio).
 * @param {HTMLCanvasElement} canvas
 * @param {import('../scene.js').Scene} scene
 */
export function drawThumbnail(canvas, scene) {
  const world = loadScene(scene)
  try {
    const steps = Math.ceil(SETTLE_S / world.settings.dt)
    for (let i = 0; i < steps; i++) step(world)
  } catch {
    // a thumbnail of the initial state is still a thumbnail
  }
  const ctx = /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d'))
  const W = canvas.width,
    H = canvas.height
  ctx.fillStyle = '#15181d'
  ctx.fillRect(0, 0, W, H)
  const v = sceneView(scene, world.params) ?? { minX: -10, minY: -6, maxX: 10, maxY: 6 }
  const s = 0.94 * Math.min(W / (v.maxX - v.minX), H / (v.maxY - v.minY))
  const ox = W / 2 - s * 0.5 * (v.minX + v.maxX),
    oy = H / 2 - s * 0.5 * (v.minY + v.maxY)
  const X = (/** @type {number} */ x) => ox + s * x
  const Y = (/** @type {number} */ y) => oy + s * y
  /** @type {import('../scene.js').DrawApi} */
  const draw = {
    line(x1, y1, x2, y2, color, width = 1, alpha = 1) {
      ctx.strokeStyle = css(color, alpha)
      ctx.lineWidth = Math.max(0.5, width * 0.6)
      ctx.beginPath()
      ctx.moveTo(X(x1), Y(y1))
      ctx.lineTo(X(x2), Y(y2))
      ctx.stroke()
    },
    circle(x, y, r, color, alpha = 1) {
      ctx.fillStyle = css(color, alpha)
      ctx.beginPath()
      ctx.arc(X(x), Y(y), Math.max(r * s, 0.5), 0, 2 * Math.PI)
      ctx.fill()
    },
    ring(x, y, r, color, width = 1, alpha = 1) {
      ctx.strokeStyle = css(color, alpha)
      ctx.lineWidth = Math.max(0.5, width * 0.6)
      ctx.beginPath()
      ctx.arc(X(x), Y(y), Math.max(r * s, 0.5), 0, 2 * Math.PI)
      ctx.stroke()
    },
    polygon(points, color, alpha = 1) {
      if (points.length < 6) return
      ctx.fillStyle = css(color, alpha)
      ctx.beginPath()
      ctx.moveTo(X(points[0]), Y(points[1]))
      for (let k = 2; k < points.length; k += 2) ctx.lineTo(X(points[k]), Y(points[k + 1]))
      ctx.closePath()
      ctx.fill()
    },
    text() {
      // labels are unreadable at thumbnail size
    },
  }
  world.scene?.drawUnder?.(world, draw)
  const c = world.components
  const P = c.Position,
    A = c.Angle
  for (const e of world.q.bodies.dense) {
    if (!hasComponent(world, e, c.Renderable) || c.Renderable.visible[e] === 0) continue
    const color = c.Renderable.color[e]
    const a = A.value[e]
    ctx.fillStyle = css(color)
    ctx.strokeStyle = css(color, 1)
    if (hasComponent(world, e, c.Pendulum)) {
      draw.line(c.Pendulum.pivotX[e], c.Pendulum.pivotY[e], P.x[e], P.y[e], 0xb0bec5, 2)
    }
    // a compound body draws each part at its offset, turned with the body (src/compound.js)
    const compound = hasComponent(world, e, c.Compound)
    const ca = Math.cos(a),
      sa = Math.sin(a)
    for (
      let part = compound ? c.Compound.first[e] : e;
      part !== 0;
      part = compound ? c.Shape.next[part] : 0
    ) {
      const ox = compound ? c.Shape.offsetX[part] : 0,
        oy = compound ? c.Shape.offsetY[part] : 0
      const x = P.x[e] + ca * ox - sa * oy,
        y = P.y[e] + sa * ox + ca * oy
      if (compound) {
        // a part's own colour (components/shape.js)
        ctx.fillStyle = css(c.Renderable.color[part])
        ctx.strokeStyle = css(c.Renderable.color[part], 1)
      }
      if (hasComponent(world, part, c.Circle)) {
        draw.circle(x, y, c.Circle.radius[part], compound ? c.Renderable.color[part] : color)
      } else if (hasComponent(world, part, c.Polygon)) {
        const start = c.Polygon.start[part],
          n = c.Polygon.count[part]
        const vv = world.shapes.verts
        const cs = Math.cos(a),
          sn = Math.sin(a)
        ctx.beginPath()
        for (let k = 0; k < n; k++) {
          const lx = vv[2 * (start + k)],
            ly = vv[2 * (start + k) + 1]
          const px = X(x + cs * lx - sn * ly),
            py = Y(y + sn * lx + cs * ly)
          if (k === 0) ctx.moveTo(px, py)
          else ctx.lineTo(px, py)
        }
        ctx.closePath()
        ctx.fill()
      } else if (hasComponent(world, part, c.Capsule)) {
        const K = c.Capsule
        const cs = Math.cos(a),
          sn = Math.sin(a)
        ctx.lineCap = 'round'
        ctx.lineWidth = Math.max(1.5, 2 * K.radius[part] * s)
        ctx.beginPath()
        ctx.moveTo(X(x + cs * K.p1x[part] - sn * K.p1y[part]), Y(y + sn * K.p1x[part] + cs * K.p1y[part]))
        ctx.lineTo(X(x + cs * K.p2x[part] - sn * K.p2y[part]), Y(y + sn * K.p2x[part] + cs * K.p2y[part]))
        ctx.stroke()
      }
    }
  }
  for (const sp of world.q.springs?.dense ?? []) {
    const a = c.Spring.a[sp],
      b = c.Spring.b[sp]
    draw.line(P.x[a], P.y[a], P.x[b], P.y[b], 0x4fc3f7, 3)
  }
  const J = c.Joint
  if (J) {
    for (const j of query(world, [J])) {
      if (J.type[j] !== JOINT_DISTANCE) continue
      // anchors are stored in each body's frame from its origin (src/frame.js)
      const pa = frameToWorld(c, J.a[j], J.localAx[j], J.localAy[j], { x: 0, y: 0 })
      const pb = frameToWorld(c, J.b[j], J.localBx[j], J.localBy[j], { x: 0, y: 0 })
      draw.line(pa.x, pa.y, pb.x, pb.y, 0xb0bec5, 1.5)
    }
  }
  world.scene?.draw?.(world, draw)
}
