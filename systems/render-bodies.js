/**
 * renderBodies (browser only, PixiJS v8): one Pixi Graphics per Renderable entity, posed each
 * frame between the previous and the current step by the loop's alpha.
 *
 * The app creates it with createRenderBodies(view) and passes it to loadScene as an
 * extraSystem, so scenes never list it and headless runs never load PixiJS.
 *
 * Lifetime: bitECS observers (onAdd / onRemove of Renderable, registered in setup, removed in
 * teardown) queue an entity for building and destroy its display object. Building waits for the
 * next frame because spawn adds Renderable before the shape component and writes fields after.
 * Display objects live in world.resources.render (arrays indexed by entity id), never in
 * components.
 *
 * Geometry is tessellated once per entity, in the body frame, at `geomScale` px per metre; the
 * body container is scaled by camera.scale / geomScale, and only when the zoom drifts more than
 * ×1.6 from geomScale is everything re-tessellated (crisp edges, no per-frame geometry).
 * Per frame a body costs a position, a rotation and two property writes; springs and pendulum
 * rods are unit strokes positioned, rotated and stretched.
 *
 * Extension point for joints: world.resources.jointDraw = { count, ax, ay, bx, by } (world
 * metres, typed arrays; the joint solver writes the anchor points after each step) is drawn as
 * one line per joint in the overlay. Until then Spring entities and Pendulum rods are drawn here.
 */
import { hasComponent, observe, onAdd, onRemove, registerQuery } from 'bitecs'
import { Container, Graphics, Text } from 'pixi.js'
import { defineSystem, Phase } from '../src/pipeline.js'

const KIND_NONE = 0
const KIND_BODY = 1
const KIND_SPRING = 2

/** line widths, px */
const OUTLINE = 1.5
const SPRING_WIDTH = 2
const ROD_WIDTH = 2
/** re-tessellate when the zoom leaves [geomScale / REBUILD, geomScale · REBUILD] */
const REBUILD = 1.6
/** tint of sleeping bodies when the debug toggle is on */
const SLEEP_TINT = 0x6a7380

/**
 * What the app shares with its render systems (the same objects across scene reloads).
 * @typedef {object} RenderView
 * @property {import('pixi.js').Container} stage  where the systems add their layers
 * @property {import('../src/app/camera.js').Camera} camera
 * @property {{ aabbs?: boolean, contacts?: boolean, velocities?: boolean, sleeping?: boolean }} [flags]  debug toggles
 */

/**
 * Mix a colour towards white (t > 0) or black (t < 0).
 * @param {number} c 0xRRGGBB @param {number} t -1..1
 * @returns {number}
 */
export function shade(c, t) {
  const r = (c >> 16) & 255,
    g = (c >> 8) & 255,
    b = c & 255
  const f = (/** @type {number} */ v) => Math.round(t >= 0 ? v + (255 - v) * t : v * (1 + t))
  return (f(r) << 16) | (f(g) << 8) | f(b)
}

/**
 * Create the body renderer for one app view.
 * @param {RenderView} view
 * @returns {import('../src/pipeline.js').System}
 */
export function createRenderBodies(view) {
  return defineSystem({
    name: 'renderBodies',
    phase: Phase.Render,
    setup(world) {
      const { Renderable } = world.components
      const n = world.settings.capacity
      const layer = new Container({ label: 'bitphys-render' })
      const bodies = new Container({ label: 'bodies', sortableChildren: true })
      const overlay = new Graphics({ label: 'scene-draw' })
      const labels = new Container({ label: 'scene-labels' })
      layer.addChild(bodies, overlay, labels)
      view.stage.addChild(layer)
      /** @type {number[]} */
      const pending = []
      const R = {
        layer,
        bodies,
        overlay,
        labels,
        /** @type {(Graphics | null)[]} */
        objs: new Array(n).fill(null),
        /** pendulum rods, by bob entity */
        /** @type {(Graphics | null)[]} */
        rods: new Array(n).fill(null),
        /** rod length the rod was built for, m */
        rodLength: new Float64Array(n),
        kind: new Uint8Array(n),
        pending,
        geomScale: view.camera.scale,
        renderables: registerQuery(world, [Renderable]),
        /** @type {Text[]} */
        texts: [],
        textsUsed: 0,
        /** @type {(() => void)[]} */
        unobserve: [],
        /** @type {import('../src/scene.js').DrawApi | null} */
        drawApi: null,
        camera: view.camera,
      }
      R.unobserve.push(observe(world, onAdd(Renderable), (e) => pending.push(e)))
      R.unobserve.push(observe(world, onRemove(Renderable), (e) => destroyObject(R, e)))
      for (const e of R.renderables.dense) pending.push(e)
      R.drawApi = createDrawApi(R)
      world.resources.render = R
    },
    teardown(world) {
      const R = world.resources.render
      if (!R) return
      for (const off of R.unobserve) off()
      R.layer.destroy({ children: true })
      world.resources.render = undefined
    },
    run(world, alpha) {
      const R = world.resources.render
      const cam = view.camera
      const c = world.components
      // Re-tessellate everything when the zoom moved far from the scale the geometry was built at.
      const ratio = cam.scale / R.geomScale
      if (ratio > REBUILD || ratio < 1 / REBUILD) {
        R.geomScale = cam.scale
        const ids = R.renderables.dense
        for (let i = 0; i < ids.length; i++) R.pending.push(ids[i])
      }
      if (R.pending.length > 0) buildPending(world, R)
      const G = R.geomScale
      R.bodies.position.set(cam.x, cam.y)
      R.bodies.scale.set(cam.scale / G)

      const px = c.Position.x,
        py = c.Position.y,
        qx = c.PrevPosition.x,
        qy = c.PrevPosition.y
      const an = c.Angle.value,
        qa = c.PrevAngle.value
      const vis = c.Renderable.visible,
        al = c.Renderable.alpha
      const sa = c.Spring.a,
        sb = c.Spring.b
      const pvx = c.Pendulum.pivotX,
        pvy = c.Pendulum.pivotY
      const Sleeping = c.Sleeping
      const tintSleeping = view.flags?.sleeping === true
      const a1 = alpha,
        a0 = 1 - alpha
      const objs = R.objs,
        kind = R.kind,
        rods = R.rods
      const ids = R.renderables.dense
      for (let i = 0; i < ids.length; i++) {
        const e = ids[i]
        const g = objs[e]
        if (g === null) continue
        const shown = vis[e] !== 0
        g.visible = shown
        if (!shown) {
          const rod = rods[e]
          if (rod !== null) rod.visible = false
          continue
        }
        g.alpha = al[e]
        if (kind[e] === KIND_BODY) {
          const x = a0 * qx[e] + a1 * px[e],
            y = a0 * qy[e] + a1 * py[e]
          g.position.set(x * G, y * G)
          g.rotation = a0 * qa[e] + a1 * an[e]
          g.tint = tintSleeping && hasComponent(world, e, Sleeping) ? SLEEP_TINT : 0xffffff
          const rod = rods[e]
          if (rod !== null) {
            // pendulum rod: from the pivot to the interpolated bob (fixed length, so only rotated)
            rod.visible = true
            rod.position.set(pvx[e] * G, pvy[e] * G)
            rod.rotation = Math.atan2(y - pvy[e], x - pvx[e])
          }
        } else {
          // spring: a unit stroke along +x, stretched to the distance between the two bodies
          const a = sa[e],
            b = sb[e]
          const ax = a0 * qx[a] + a1 * px[a],
            ay = a0 * qy[a] + a1 * py[a]
          const dx = a0 * qx[b] + a1 * px[b] - ax,
            dy = a0 * qy[b] + a1 * py[b] - ay
          g.position.set(ax * G, ay * G)
          g.rotation = Math.atan2(dy, dx)
          g.scale.x = Math.max(Math.hypot(dx, dy) * G, 1e-6)
        }
      }

      // Overlay (screen px): joint anchors from the joint solver, then the scene's own drawing.
      const ov = R.overlay
      ov.clear()
      R.textsUsed = 0
      const jd = world.resources.jointDraw
      if (jd && jd.count > 0) {
        for (let j = 0; j < jd.count; j++) {
          ov.moveTo(cam.x + cam.scale * jd.ax[j], cam.y + cam.scale * jd.ay[j])
          ov.lineTo(cam.x + cam.scale * jd.bx[j], cam.y + cam.scale * jd.by[j])
        }
        ov.stroke({ width: 2, color: 0xb0bec5, alpha: 0.9 })
      }
      const scene = world.scene
      if (scene?.draw && R.drawApi) scene.draw(world, R.drawApi)
      const texts = R.texts
      for (let j = R.textsUsed; j < texts.length; j++) texts[j].visible = false
    },
  })
}

/**
 * @param {any} R world.resources.render
 * @param {number} e
 */
function destroyObject(R, e) {
  const g = R.objs[e]
  if (g) g.destroy()
  const rod = R.rods[e]
  if (rod) rod.destroy()
  R.objs[e] = null
  R.rods[e] = null
  R.kind[e] = KIND_NONE
}

/**
 * Build (or rebuild) the display objects of the queued entities.
 * @param {any} world @param {any} R
 */
function buildPending(world, R) {
  const c = world.components
  const G = R.geomScale
  const list = R.pending
  for (let i = 0; i < list.length; i++) {
    const e = list[i]
    if (!hasComponent(world, e, c.Renderable)) {
      destroyObject(R, e)
      continue
    }
    let g = R.objs[e]
    if (g === null) {
      g = new Graphics()
      R.objs[e] = g
      R.bodies.addChild(g)
    } else {
      g.clear()
    }
    const color = c.Renderable.color[e]
    const layer = c.Renderable.layer[e]
    g.zIndex = layer
    if (hasComponent(world, e, c.Spring)) {
      R.kind[e] = KIND_SPRING
      g.rect(0, -SPRING_WIDTH / 2, 1, SPRING_WIDTH).fill({ color })
      continue
    }
    g.scale.set(1)
    if (drawShape(world, e, g, G, color)) {
      R.kind[e] = KIND_BODY
    } else {
      R.kind[e] = KIND_NONE
      destroyObject(R, e)
      continue
    }
    if (hasComponent(world, e, c.Pendulum)) {
      let rod = R.rods[e]
      if (rod === null) {
        rod = new Graphics()
        R.rods[e] = rod
        R.bodies.addChild(rod)
      } else {
        rod.clear()
      }
      rod.zIndex = layer - 0.5
      const L = c.Pendulum.length[e]
      R.rodLength[e] = L
      rod
        .rect(0, -ROD_WIDTH / 2, L * G, ROD_WIDTH)
        .fill({ color: 0xb0bec5 })
        .circle(0, 0, 4)
        .fill({ color: 0xeceff1 })
    }
  }
  list.length = 0
}

/**
 * Tessellate the entity's shape in its body frame at G px/m. Returns false when it has none.
 * @param {any} world @param {number} e @param {Graphics} g @param {number} G @param {number} color
 * @returns {boolean}
 */
function drawShape(world, e, g, G, color) {
  const c = world.components
  const fill = { color, alpha: 0.92 }
  const edge = { width: OUTLINE, color: shade(color, 0.45), alignment: 1 }
  if (hasComponent(world, e, c.Circle)) {
    const r = c.Circle.radius[e] * G
    g.circle(0, 0, r).fill(fill).stroke(edge)
    // the radius line makes the rotation visible
    if (r > 3)
      g.moveTo(0, 0)
        .lineTo(r, 0)
        .stroke({ width: OUTLINE, color: shade(color, -0.55) })
    return true
  }
  if (hasComponent(world, e, c.Polygon)) {
    const start = c.Polygon.start[e],
      count = c.Polygon.count[e]
    const v = world.shapes.verts
    const pts = new Array(2 * count)
    for (let k = 0; k < 2 * count; k++) pts[k] = v[2 * start + k] * G
    g.poly(pts, true).fill(fill).stroke(edge)
    return true
  }
  if (hasComponent(world, e, c.Capsule)) {
    const K = c.Capsule
    const x1 = K.p1x[e] * G,
      y1 = K.p1y[e] * G,
      x2 = K.p2x[e] * G,
      y2 = K.p2y[e] * G
    const r = K.radius[e] * G
    if (r < 0.75) {
      // a segment wall: drawn 2 px wide whatever the zoom
      g.moveTo(x1, y1)
        .lineTo(x2, y2)
        .stroke({ width: 2, color: shade(color, 0.2), cap: 'round' })
      return true
    }
    // stadium: half circle around p2 from its −normal side to its +normal side, then around p1
    const t = Math.atan2(y2 - y1, x2 - x1)
    const h = Math.PI / 2
    g.moveTo(x1 + r * Math.cos(t - h), y1 + r * Math.sin(t - h))
      .lineTo(x2 + r * Math.cos(t - h), y2 + r * Math.sin(t - h))
      .arc(x2, y2, r, t - h, t + h)
      .lineTo(x1 + r * Math.cos(t + h), y1 + r * Math.sin(t + h))
      .arc(x1, y1, r, t + h, t + 3 * h)
      .closePath()
      .fill(fill)
      .stroke(edge)
    return true
  }
  return false
}

/**
 * The scene's immediate-mode drawing in world metres, into the overlay Graphics (screen px).
 * @param {any} R
 * @returns {import('../src/scene.js').DrawApi}
 */
function createDrawApi(R) {
  const cam = R.camera
  const ov = /** @type {Graphics} */ (R.overlay)
  const stroke = { width: 1, color: 0xffffff, alpha: 1 }
  const fill = { color: 0xffffff, alpha: 1 }
  /** @param {number} x */
  const sx = (x) => cam.x + cam.scale * x
  /** @param {number} y */
  const sy = (y) => cam.y + cam.scale * y
  return {
    line(x1, y1, x2, y2, color, width = 1, alpha = 1) {
      stroke.width = width
      stroke.color = color
      stroke.alpha = alpha
      ov.moveTo(sx(x1), sy(y1)).lineTo(sx(x2), sy(y2)).stroke(stroke)
    },
    circle(x, y, r, color, alpha = 1) {
      fill.color = color
      fill.alpha = alpha
      ov.circle(sx(x), sy(y), Math.max(r * cam.scale, 0.5)).fill(fill)
    },
    ring(x, y, r, color, width = 1, alpha = 1) {
      stroke.width = width
      stroke.color = color
      stroke.alpha = alpha
      ov.circle(sx(x), sy(y), Math.max(r * cam.scale, 0.5)).stroke(stroke)
    },
    polygon(points, color, alpha = 1) {
      const n = points.length >> 1
      if (n < 3) return
      fill.color = color
      fill.alpha = alpha
      ov.moveTo(sx(points[0]), sy(points[1]))
      for (let k = 1; k < n; k++) ov.lineTo(sx(points[2 * k]), sy(points[2 * k + 1]))
      ov.closePath().fill(fill)
    },
    text(x, y, text, color = 0xe0e0e0) {
      // pooled Text objects: reused frame to frame, hidden when unused
      let t = R.texts[R.textsUsed]
      if (!t) {
        t = new Text({ text, style: { fontFamily: 'system-ui, sans-serif', fontSize: 13, fill: color } })
        R.texts.push(t)
        R.labels.addChild(t)
      }
      R.textsUsed++
      if (t.text !== text) t.text = text
      if (t.style.fill !== color) t.style.fill = color
      t.visible = true
      t.position.set(Math.round(sx(x)), Math.round(sy(y)))
    },
  }
}
