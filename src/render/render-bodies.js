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
 * Circles are Sprites of one shared, mipmapped disc texture (tinted with the body colour): two
 * triangles each instead of ~90 for a tessellated disc with outline, which is what lets a
 * thousand-circle scene run at frame rate even on a software rasteriser.
 * Per frame a body costs a position, a rotation and two property writes; springs and pendulum
 * rods are unit strokes positioned, rotated and stretched.
 *
 * Games (src/appearance.js): an entity with Renderable.sprite is drawn as that image (loaded
 * beforehand by loadSceneAssets, src/render/assets.js, and taken from PixiJS's Assets cache),
 * stretched over its shape's box in the body frame and turning with it; an image that is not in
 * the cache (it failed to load) falls back to the shape, with one warning naming the URL.
 * Renderable.label is an upright Text centred on the body; Renderable.tint multiplies the sprite
 * or the shape. A change of sprite or label rebuilds that entity's objects on the next frame; a
 * tint is written only when it changes.
 *
 * Joints: entities with a Joint component { type, a, b, localAx/Ay, localBx/By, targetX/Y }
 * (components/joint.js; body 0 is the world, whose anchor is a world point) are drawn every frame
 * in the overlay from the interpolated poses of their bodies: distance joints as a rod between
 * the anchors, revolute joints as a ring at the pin, weld joints as a small square, pointer
 * joints as a thin line from the grabbed point to the pointer target. Extension point for other
 * joint types or solver-computed anchors: world.resources.jointDraw = { count, ax, ay, bx, by }
 * (world metres, typed arrays, written after each step) is drawn as one line per entry.
 */
import { hasComponent, observe, onAdd, onRemove, registerQuery } from 'bitecs'
import { Assets, Container, Graphics, Sprite, Text } from 'pixi.js'
import {
  JOINT_DISTANCE,
  JOINT_MOTOR,
  JOINT_POINTER,
  JOINT_REVOLUTE,
  JOINT_WELD,
} from '../../components/joint.js'
import { SHAPE_CHAIN_SEGMENT } from '../../components/shape.js'
import { defineSystem, Phase } from '../pipeline.js'
import { destroyTree } from './destroy.js'
import { warnOnce } from '../world.js'

const KIND_NONE = 0
const KIND_BODY = 1
const KIND_SPRING = 2

/** line widths, px */
const OUTLINE = 1.5
const SPRING_WIDTH = 3.5
const ROD_WIDTH = 2
/** re-tessellate when the zoom leaves [geomScale / REBUILD, geomScale · REBUILD] */
const REBUILD = 1.6

/** diameter of the shared disc texture, px (mipmapped, so it stays smooth when drawn small) */
const DISC_TEXTURE = 128
/** tint of sleeping bodies when the debug toggle is on */
const SLEEP_TINT = 0x6a7380

/**
 * What the app shares with its render systems (the same objects across scene reloads).
 * @typedef {object} RenderView
 * @property {import('pixi.js').Container} stage  where the systems add their layers
 * @property {import('pixi.js').Renderer} [renderer]  when given, circles are sprites of a generated disc texture
 * @property {import('./camera.js').Camera} camera
 * @property {{ aabbs?: boolean, contacts?: boolean, velocities?: boolean, sleeping?: boolean }} [flags]  debug toggles
 * @property {{ x: number, y: number, width: number, height: number }} [free]  the part of the canvas
 *   the page's overlays leave free, CSS px (a scene's screen drawing lays its HUD out in it)
 * @property {{ right: number, bottom: number }} [scaleBar]  where renderGrid draws its scale bar: px
 *   from the canvas's lower right corner to the bar's right end and baseline (default: the corner)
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
 * @returns {import('../pipeline.js').System}
 */
export function createRenderBodies(view) {
  return defineSystem({
    name: 'renderBodies',
    phase: Phase.Render,
    setup(world) {
      const { Renderable } = world.components
      const n = world.settings.capacity
      const layer = new Container({ label: 'bitphys-render' })
      const under = new Graphics({ label: 'scene-draw-under' })
      const bodies = new Container({ label: 'bodies', sortableChildren: true })
      const overlay = new Graphics({ label: 'scene-draw' })
      const labels = new Container({ label: 'scene-labels' })
      layer.addChild(under, bodies, overlay, labels)
      view.stage.addChild(layer)
      /** @type {number[]} */
      const pending = []
      const R = {
        layer,
        under,
        bodies,
        overlay,
        labels,
        /** @type {(Graphics | Sprite | null)[]} */
        objs: new Array(n).fill(null),
        /** pendulum rods, by bob entity */
        /** @type {(Graphics | null)[]} */
        rods: new Array(n).fill(null),
        /** rod length the rod was built for, m */
        rodLength: new Float64Array(n),
        kind: new Uint8Array(n),
        /** distance from the centre that bounds the drawn shape, m (for culling) */
        cullRadius: new Float64Array(n),
        /** the tint last written (tint is only written when it changes); 0xffffffff: none yet */
        tintShown: new Uint32Array(n).fill(0xffffffff),
        /** Renderable.sprite / label the objects were built for */
        spriteShown: new Uint32Array(n),
        labelShown: new Uint32Array(n),
        /** Compound.version of the parts the object was built from (a compound's addShape / removeShape rebuilds it) */
        partsShown: new Uint32Array(n),
        /** 1 when the object is an image sprite (carries the tint alone, no body colour) */
        image: new Uint8Array(n),
        /** @type {(Text | null)[]} labels by entity */
        labelObjs: new Array(n).fill(null),
        pending,
        geomScale: view.camera.scale,
        renderables: registerQuery(world, [Renderable]),
        /** joint entities, when this world has joints at all */
        joints: world.components.Joint ? registerQuery(world, [world.components.Joint]) : null,
        /** two anchor points in screen px, reused every frame */
        jointScratch: new Float64Array(4),
        /** a shape's box in the body frame (minX, minY, maxX, maxY), m */
        box: new Float64Array(4),
        /** @type {Text[]} */
        texts: [],
        textsUsed: 0,
        /** @type {(() => void)[]} */
        unobserve: [],
        /** @type {import('../scene.js').DrawApi | null} */
        drawApi: null,
        /** @type {import('../scene.js').DrawApi | null} */
        drawUnderApi: null,
        camera: view.camera,
        /** @type {import('pixi.js').Texture | null} */
        disc: view.renderer ? makeDiscTexture(view.renderer) : null,
      }
      R.unobserve.push(observe(world, onAdd(Renderable), (e) => pending.push(e)))
      R.unobserve.push(observe(world, onRemove(Renderable), (e) => destroyObject(R, e)))
      for (const e of R.renderables.dense) pending.push(e)
      R.drawApi = createDrawApi(R, overlay, view)
      R.drawUnderApi = createDrawApi(R, under, view)
      world.resources.render = R
    },
    teardown(world) {
      const R = /** @type {any} */ (world.resources.render) // this module's own state (see destroyObject)
      if (!R) return
      for (const off of R.unobserve) off()
      destroyTree(R.layer)
      R.disc?.destroy(true)
      world.resources.render = undefined
    },
    run(world, alpha) {
      const R = /** @type {any} */ (world.resources.render) // this module's own state (see destroyObject)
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
        qa = c.PrevAngle.value,
        lcx = c.LocalCenter.x,
        lcy = c.LocalCenter.y,
        partsOf = c.Compound.version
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
        cull = R.cullRadius,
        rods = R.rods,
        tintShown = R.tintShown,
        spriteShown = R.spriteShown,
        labelShown = R.labelShown,
        partsShown = R.partsShown,
        image = R.image,
        labelObjs = R.labelObjs
      const color = c.Renderable.color,
        tintOf = c.Renderable.tint,
        sprite = c.Renderable.sprite,
        label = c.Renderable.label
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
          const t = labelObjs[e]
          if (t !== null) t.visible = false
          continue
        }
        g.alpha = al[e]
        if (kind[e] === KIND_BODY) {
          const x = a0 * qx[e] + a1 * px[e],
            y = a0 * qy[e] + a1 * py[e]
          // cull bodies entirely outside the view (zoomed in on a big scene)
          const sx = cam.x + cam.scale * x,
            sy = cam.y + cam.scale * y,
            sr = cam.scale * cull[e] + 2
          if (sx + sr < 0 || sy + sr < 0 || sx - sr > cam.width || sy - sr > cam.height) {
            g.visible = false
            const t = labelObjs[e]
            if (t !== null) t.visible = false
            if (rods[e] === null) continue // a pendulum's rod may still cross the view
          }
          // the object sits at the body's origin (a compound's parts are drawn from it, so a
          // change of mass that moves the centre leaves the drawing where it is): the
          // interpolated centre less the turned LocalCenter (components/body.js)
          const rot = a0 * qa[e] + a1 * an[e]
          let gx = x,
            gy = y
          if (lcx[e] !== 0 || lcy[e] !== 0) {
            const cs = Math.cos(rot),
              sn = Math.sin(rot)
            gx -= cs * lcx[e] - sn * lcy[e]
            gy -= sn * lcx[e] + cs * lcy[e]
          }
          g.position.set(gx * G, gy * G)
          g.rotation = rot
          // disc sprites carry the body colour in their tint, image sprites and graphics only the
          // game's tint; the debug toggle darkens sleeping bodies
          const asleep = tintSleeping && hasComponent(world, e, Sleeping)
          const base = g instanceof Sprite && image[e] === 0 ? color[e] : 0xffffff
          let want = mulColor(base, tintOf[e])
          if (asleep) want = base === 0xffffff ? mulColor(want, SLEEP_TINT) : shade(want, -0.5)
          if (want !== tintShown[e]) {
            tintShown[e] = want
            g.tint = want
          }
          if (sprite[e] !== spriteShown[e] || label[e] !== labelShown[e] || partsOf[e] !== partsShown[e])
            R.pending.push(e)
          const t = labelObjs[e]
          if (t !== null) {
            t.visible = g.visible
            t.position.set(Math.round(cam.x + cam.scale * gx), Math.round(cam.y + cam.scale * gy))
          }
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

      // Under the bodies: the scene's board, frame or ground (screen px).
      R.under.clear()
      R.textsUsed = 0
      const scene = world.scene
      if (scene?.drawUnder && R.drawUnderApi) scene.drawUnder(world, R.drawUnderApi)
      // Overlay (screen px): joint anchors from the joint solver, then the scene's own drawing.
      const ov = R.overlay
      ov.clear()
      if (R.joints !== null && R.joints.dense.length > 0) drawJoints(world, R, ov, a0, a1)
      const jd = world.resources.jointDraw
      if (jd && jd.count > 0) {
        for (let j = 0; j < jd.count; j++) {
          ov.moveTo(cam.x + cam.scale * jd.ax[j], cam.y + cam.scale * jd.ay[j])
          ov.lineTo(cam.x + cam.scale * jd.bx[j], cam.y + cam.scale * jd.by[j])
        }
        ov.stroke({ width: 2, color: 0xb0bec5, alpha: 0.9 })
      }
      drawGrab(world, R, ov, a0, a1)
      if (scene?.draw && R.drawApi) scene.draw(world, R.drawApi)
      const texts = R.texts
      for (let j = R.textsUsed; j < texts.length; j++) texts[j].visible = false
    },
  })
}

/**
 * The body the pointer holds stands out: a bright ring around it and a line from it to the
 * pointer (bodies dragged by a pointer joint also get the joint's own line from the grabbed
 * point; pendulum bobs and scene-held bodies have no joint, so this line is what shows the pull).
 * @param {import('../world.js').PhysicsWorld} world @param {any} R @param {Graphics} ov @param {number} a0 @param {number} a1
 */
function drawGrab(world, R, ov, a0, a1) {
  const e = world.input.dragTarget
  if (!e || R.objs[e] === null || R.objs[e] === undefined) return
  const cam = R.camera
  const c = world.components
  const x = cam.x + cam.scale * (a0 * c.PrevPosition.x[e] + a1 * c.Position.x[e]),
    y = cam.y + cam.scale * (a0 * c.PrevPosition.y[e] + a1 * c.Position.y[e])
  const px = cam.x + cam.scale * world.input.pointerX,
    py = cam.y + cam.scale * world.input.pointerY
  const r = Math.max(cam.scale * R.cullRadius[e], 4) + 4
  ov.circle(x, y, r).stroke({ width: 2.5, color: 0xffffff, alpha: 0.85 })
  ov.moveTo(x, y).lineTo(px, py).stroke({ width: 2, color: 0xffe082, alpha: 0.9 })
  ov.circle(px, py, 5).fill({ color: 0xffe082, alpha: 0.9 })
}

/**
 * Every Joint entity, at the interpolated poses, into the overlay (screen px).
 * @param {import('../world.js').PhysicsWorld} world @param {any} R @param {Graphics} ov @param {number} a0 @param {number} a1 1 − alpha, alpha
 */
function drawJoints(world, R, ov, a0, a1) {
  const cam = R.camera
  const s = cam.scale,
    ox = cam.x,
    oy = cam.y
  const c = world.components
  const J = c.Joint
  const px = c.Position.x,
    py = c.Position.y,
    qx = c.PrevPosition.x,
    qy = c.PrevPosition.y,
    an = c.Angle.value,
    qa = c.PrevAngle.value,
    lcx = c.LocalCenter.x,
    lcy = c.LocalCenter.y
  const ids = R.joints.dense
  const P = R.jointScratch
  /**
   * anchor of joint j on body e (0 = world) from local (lx, ly), stored from the body's origin,
   * → P[o], P[o + 1] in screen px: the interpolated centre plus the turned arm l − LocalCenter
   */
  const anchor = (
    /** @type {number} */ e,
    /** @type {number} */ lx,
    /** @type {number} */ ly,
    /** @type {number} */ o,
  ) => {
    if (e === 0) {
      P[o] = ox + s * lx
      P[o + 1] = oy + s * ly
      return
    }
    const t = a0 * qa[e] + a1 * an[e]
    const cs = Math.cos(t),
      sn = Math.sin(t)
    const rx = lx - lcx[e],
      ry = ly - lcy[e]
    P[o] = ox + s * (a0 * qx[e] + a1 * px[e] + cs * rx - sn * ry)
    P[o + 1] = oy + s * (a0 * qy[e] + a1 * py[e] + sn * rx + cs * ry)
  }
  let pointer = false
  // rods and pins first (one stroke for all), then the pointer lines
  for (let i = 0; i < ids.length; i++) {
    const j = ids[i]
    const type = J.type[j]
    if (type === JOINT_POINTER) {
      pointer = true
      continue
    }
    anchor(J.a[j], J.localAx[j], J.localAy[j], 0)
    anchor(J.b[j], J.localBx[j], J.localBy[j], 2)
    if (type === JOINT_DISTANCE) {
      ov.moveTo(P[0], P[1]).lineTo(P[2], P[3])
      ov.circle(P[0], P[1], 2.5).circle(P[2], P[3], 2.5)
    } else if (type === JOINT_REVOLUTE) {
      ov.circle(P[0], P[1], 4)
    } else if (type === JOINT_WELD) {
      ov.rect(P[0] - 3, P[1] - 3, 6, 6)
    } else if (type === JOINT_MOTOR) {
      // the target (b's origin's goal, a point of a's frame) and b's origin
      ov.moveTo(P[0], P[1]).lineTo(P[2], P[3])
      ov.rect(P[0] - 2.5, P[1] - 2.5, 5, 5)
    }
  }
  ov.stroke({ width: ROD_WIDTH, color: 0xb0bec5, alpha: 0.95 })
  if (!pointer) return
  for (let i = 0; i < ids.length; i++) {
    const j = ids[i]
    if (J.type[j] !== JOINT_POINTER) continue
    anchor(J.b[j], J.localBx[j], J.localBy[j], 0)
    const tx = ox + s * J.targetX[j],
      ty = oy + s * J.targetY[j]
    ov.moveTo(P[0], P[1]).lineTo(tx, ty).circle(tx, ty, 3)
  }
  ov.stroke({ width: 1.5, color: 0x80deea, alpha: 0.9 })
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
  R.tintShown[e] = 0xffffffff
  R.spriteShown[e] = R.labelShown[e] = 0
  R.image[e] = 0
  const t = R.labelObjs[e]
  if (t) t.destroy()
  R.labelObjs[e] = null
}

/**
 * Build (or rebuild) the display objects of the queued entities.
 * @param {import('../world.js').PhysicsWorld} world @param {any} R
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
    // a rebuild (new zoom, recycled id) starts from a fresh object: the shape may have changed kind
    const old = R.objs[e]
    if (old !== null) old.destroy()
    R.objs[e] = null
    R.tintShown[e] = 0xffffffff
    R.image[e] = 0
    const color = c.Renderable.color[e]
    const layer = c.Renderable.layer[e]
    buildLabel(world, R, e)
    R.spriteShown[e] = c.Renderable.sprite[e]
    R.partsShown[e] = c.Compound.version[e]
    const tex = c.Renderable.sprite[e] > 0 ? spriteTexture(world, e) : null
    /** @type {Graphics | Sprite} */
    let g
    if (tex !== null && !hasComponent(world, e, c.Spring) && boxOf(world, e, R.box)) {
      // an image over the shape's box, anchored at the body origin so that it turns about it
      R.kind[e] = KIND_BODY
      R.image[e] = 1
      const b = R.box
      const w = b[2] - b[0],
        h = b[3] - b[1]
      g = new Sprite({ texture: tex })
      g.anchor.set(-b[0] / w, -b[1] / h)
      g.width = w * G
      g.height = h * G
    } else if (hasComponent(world, e, c.Spring)) {
      R.kind[e] = KIND_SPRING
      g = new Graphics().rect(0, -SPRING_WIDTH / 2, 1, SPRING_WIDTH).fill({ color })
    } else if (
      R.disc !== null &&
      hasComponent(world, e, c.Circle) &&
      c.Circle.radius[e] * G <= DISC_TEXTURE / 2
    ) {
      // small on screen: a sprite; larger than the texture (zoomed in): tessellated, stays crisp
      R.kind[e] = KIND_BODY
      g = new Sprite({ texture: R.disc, anchor: 0.5, tint: color })
      g.scale.set((2 * c.Circle.radius[e] * G) / DISC_TEXTURE)
    } else {
      const gr = new Graphics()
      if (!drawShape(world, e, gr, G, color)) {
        gr.destroy()
        destroyObject(R, e)
        continue
      }
      R.kind[e] = KIND_BODY
      g = gr
    }
    g.zIndex = layer
    R.cullRadius[e] = hasComponent(world, e, c.Compound)
      ? c.Compound.boundRadius[e]
      : hasComponent(world, e, c.Shape)
        ? c.Shape.boundRadius[e]
        : hasComponent(world, e, c.Circle)
          ? c.Circle.radius[e]
          : 0
    R.objs[e] = g
    R.bodies.addChild(g)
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
 * Multiply two 0xRRGGBB colours channel by channel (a tint).
 * @param {number} a @param {number} b
 * @returns {number}
 */
export function mulColor(a, b) {
  if (b === 0xffffff) return a
  const r = Math.round((((a >> 16) & 255) * ((b >> 16) & 255)) / 255),
    g = Math.round((((a >> 8) & 255) * ((b >> 8) & 255)) / 255),
    bl = Math.round(((a & 255) * (b & 255)) / 255)
  return (r << 16) | (g << 8) | bl
}

/**
 * The texture of e's sprite from PixiJS's Assets cache, or null (then the shape is drawn) with
 * one warning naming the URL when it was not loaded.
 * @param {import('../world.js').PhysicsWorld} world @param {number} e
 * @returns {import('pixi.js').Texture | null}
 */
function spriteTexture(world, e) {
  const url = world.resources.appearance?.sprites[world.components.Renderable.sprite[e] - 1]
  if (url === undefined) return null
  const tex = Assets.cache.has(url) ? Assets.get(url) : undefined
  if (tex) return tex
  warnOnce(
    world,
    `sprite:${url}`,
    `renderBodies: sprite '${url}' is not loaded (missing from public/, or not listed in the scene's assets); drawing the shape instead`,
  )
  return null
}

/**
 * The box of e's shape in its body frame, into out; false when it has none.
 * @param {import('../world.js').PhysicsWorld} world @param {number} e @param {Float64Array} out
 * @returns {boolean}
 */
function boxOf(world, e, out) {
  const c = world.components
  if (hasComponent(world, e, c.Circle)) {
    const r = c.Circle.radius[e]
    out[0] = out[1] = -r
    out[2] = out[3] = r
    return r > 0
  }
  if (hasComponent(world, e, c.Polygon)) {
    const v = world.shapes.verts
    const s = c.Polygon.start[e],
      n = c.Polygon.count[e]
    out[0] = out[1] = Infinity
    out[2] = out[3] = -Infinity
    for (let k = 0; k < n; k++) {
      const x = v[2 * (s + k)],
        y = v[2 * (s + k) + 1]
      if (x < out[0]) out[0] = x
      if (y < out[1]) out[1] = y
      if (x > out[2]) out[2] = x
      if (y > out[3]) out[3] = y
    }
    return n > 0
  }
  if (hasComponent(world, e, c.Capsule)) {
    const K = c.Capsule
    const r = K.radius[e]
    out[0] = Math.min(K.p1x[e], K.p2x[e]) - r
    out[1] = Math.min(K.p1y[e], K.p2y[e]) - r
    out[2] = Math.max(K.p1x[e], K.p2x[e]) + r
    out[3] = Math.max(K.p1y[e], K.p2y[e]) + r
    return out[2] > out[0] && out[3] > out[1]
  }
  return false
}

/**
 * (Re)build e's upright label Text (screen px, in the labels layer), or drop it.
 * @param {import('../world.js').PhysicsWorld} world @param {any} R @param {number} e
 */
function buildLabel(world, R, e) {
  const k = world.components.Renderable.label[e]
  R.labelShown[e] = k
  const text = k > 0 ? world.resources.appearance?.labels[k - 1] : undefined
  let t = R.labelObjs[e]
  if (text === undefined) {
    if (t) t.destroy()
    R.labelObjs[e] = null
    return
  }
  if (t === null) {
    t = new Text({
      text,
      anchor: 0.5,
      style: {
        fontFamily: 'system-ui, sans-serif',
        fontSize: 14,
        fontWeight: '600',
        fill: 0xffffff,
        stroke: { color: 0x15181d, width: 3 },
      },
    })
    R.labelObjs[e] = t
    R.labels.addChild(t)
  } else if (t.text !== text) t.text = text
}

/**
 * A white disc with a faint dark rim and a dark radius line (+x), tinted per body: the fill
 * takes the body colour, the rim and the line stay darker shades of it.
 * @param {import('pixi.js').Renderer} renderer
 * @returns {import('pixi.js').Texture}
 */
function makeDiscTexture(renderer) {
  const r = DISC_TEXTURE / 2
  const g = new Graphics()
    .rect(0, 0, DISC_TEXTURE, DISC_TEXTURE)
    .fill({ color: 0x000000, alpha: 0 })
    .circle(r, r, r - 1)
    .fill({ color: 0xffffff })
    .stroke({ width: 6, color: 0x000000, alpha: 0.3, alignment: 1 })
    .moveTo(r, r)
    .lineTo(DISC_TEXTURE - 4, r)
    .stroke({ width: 7, color: 0x000000, alpha: 0.55 })
  const tex = renderer.generateTexture({
    target: g,
    resolution: 1,
    antialias: true,
    textureSourceOptions: { autoGenerateMipmaps: true, scaleMode: 'linear' },
  })
  g.destroy()
  return tex
}

/**
 * Tessellate the entity's shape in its body frame at G px/m. Returns false when it has none.
 * @param {import('../world.js').PhysicsWorld} world @param {number} e @param {Graphics} g @param {number} G @param {number} color
 * @returns {boolean}
 */
function drawShape(world, e, g, G, color) {
  const c = world.components
  if (hasComponent(world, e, c.Compound)) {
    if (c.Shape.type[c.Compound.first[e]] === SHAPE_CHAIN_SEGMENT) return drawChain(world, e, g, G)
    // every part at its place from the body's origin, in the body frame (the object sits at the
    // origin; parts turn with the body: src/compound.js)
    let any = false
    for (let p = c.Compound.first[e]; p !== 0; p = c.Shape.next[p])
      any =
        drawPart(world, p, g, G, c.Renderable.color[p], c.Shape.localX[p] * G, c.Shape.localY[p] * G) || any
    return any
  }
  return drawPart(world, e, g, G, color, 0, 0)
}

/**
 * A chain (src/chain.js) as one polyline through its segments' ends, 2 px wide whatever the zoom
 * (a segment that does not start where the previous one ended starts a new line).
 * @param {import('../world.js').PhysicsWorld} world @param {number} e @param {Graphics} g @param {number} G
 * @returns {boolean}
 */
function drawChain(world, e, g, G) {
  const c = world.components
  const K = c.Capsule,
    S = c.Shape
  let lx = Number.NaN,
    ly = Number.NaN
  for (let p = c.Compound.first[e]; p !== 0; p = S.next[p]) {
    const x1 = (S.localX[p] + K.p1x[p]) * G,
      y1 = (S.localY[p] + K.p1y[p]) * G
    if (!(Math.abs(x1 - lx) < 1e-6 && Math.abs(y1 - ly) < 1e-6)) g.moveTo(x1, y1)
    lx = (S.localX[p] + K.p2x[p]) * G
    ly = (S.localY[p] + K.p2y[p]) * G
    g.lineTo(lx, ly)
  }
  g.stroke({ width: 2, color: shade(c.Renderable.color[e], 0.2), cap: 'round', join: 'round' })
  return true
}

/**
 * Tessellate one shape, its centre at (ox, oy) px in the body frame.
 * @param {import('../world.js').PhysicsWorld} world @param {number} e @param {Graphics} g @param {number} G @param {number} color
 * @param {number} ox @param {number} oy
 * @returns {boolean}
 */
function drawPart(world, e, g, G, color, ox, oy) {
  const c = world.components
  const fill = { color, alpha: 0.92 }
  const edge = { width: OUTLINE, color: shade(color, 0.45), alignment: 1 }
  if (hasComponent(world, e, c.Circle)) {
    const r = c.Circle.radius[e] * G
    // same look as the disc sprite: a darker rim and radius line
    g.circle(ox, oy, r)
      .fill(fill)
      .stroke({ width: Math.max(OUTLINE, r * 0.05), color: shade(color, -0.3), alignment: 1 })
    // the radius line makes the rotation visible
    if (r > 3)
      g.moveTo(ox, oy)
        .lineTo(ox + r, oy)
        .stroke({ width: Math.max(OUTLINE, r * 0.055), color: shade(color, -0.55) })
    return true
  }
  if (hasComponent(world, e, c.Polygon)) {
    const start = c.Polygon.start[e],
      count = c.Polygon.count[e]
    const v = world.shapes.verts
    const pts = new Array(2 * count)
    for (let k = 0; k < 2 * count; k++) pts[k] = v[2 * start + k] * G + (k & 1 ? oy : ox)
    g.poly(pts, true).fill(fill).stroke(edge)
    return true
  }
  if (hasComponent(world, e, c.Capsule)) {
    const K = c.Capsule
    const x1 = K.p1x[e] * G + ox,
      y1 = K.p1y[e] * G + oy,
      x2 = K.p2x[e] * G + ox,
      y2 = K.p2y[e] * G + oy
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
 * The scene's immediate-mode drawing in world metres, into one of the render layer's Graphics
 * (screen px): the overlay over the bodies, or the layer under them.
 * @param {any} R
 * @param {Graphics} ov
 * @param {RenderView} view
 * @returns {import('../scene.js').DrawApi}
 */
function createDrawApi(R, ov, view) {
  const cam = R.camera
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
      t.anchor.set(0, 0)
      t.scale.set(1)
      if (t.style.fontSize !== 13) t.style.fontSize = 13
      if (t.style.fontWeight !== 'normal') t.style.fontWeight = 'normal'
      t.position.set(Math.round(sx(x)), Math.round(sy(y)))
    },
    screenText(x, y, text, style = {}) {
      const t = pooledText(R, text)
      const size = style.size ?? 16
      const color = style.color ?? 0xffffff
      const weight = style.bold ? 'bold' : 'normal'
      if (t.text !== text) t.text = text
      if (t.style.fill !== color) t.style.fill = color
      if (t.style.fontSize !== size) t.style.fontSize = size
      if (t.style.fontWeight !== weight) t.style.fontWeight = weight
      t.visible = true
      t.anchor.set(style.align === 'center' ? 0.5 : style.align === 'right' ? 1 : 0, 0)
      t.scale.set(1)
      // a text wider than maxWidth is scaled down to fit (a phone's 390 px)
      const max = style.maxWidth ?? Number.POSITIVE_INFINITY
      if (t.width > max) t.scale.set(max / t.width)
      t.position.set(Math.round(x), Math.round(y))
    },
    screenRect(x, y, width, height, color, alpha = 1) {
      fill.color = color
      fill.alpha = alpha
      ov.rect(x, y, width, height).fill(fill)
    },
    get screen() {
      return view.free ?? { x: 0, y: 0, width: cam.width, height: cam.height }
    },
  }
}

/**
 * The next pooled Text of this frame (made once, reused frame to frame, hidden when unused).
 * @param {any} R @param {string} text
 * @returns {Text}
 */
function pooledText(R, text) {
  let t = R.texts[R.textsUsed]
  if (!t) {
    t = new Text({ text, style: { fontFamily: 'system-ui, sans-serif', fontSize: 13, fill: 0xffffff } })
    R.texts.push(t)
    R.labels.addChild(t)
  }
  R.textsUsed++
  return t
}
