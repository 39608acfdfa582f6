/**
 * What the scene editor reads from the world built from its document, and what it draws over
 * it: each body's frame and extent (for selection boxes and handles), joint anchors, and the
 * overlay (selection, handles, the box-select rectangle, the shape being drawn) in screen px.
 *
 * Frames: a body's extent is in its own frame about its centre (Position, the centre of mass) and
 * turned by Angle, the frame src/app/pick.js tests shapes in; parts sit at Shape.offset in it.
 */
import { hasComponent } from 'bitecs'
import { worldPoint } from '../../frame.js'
import { toScreenX, toScreenY } from '../../render/camera.js'

/** handle sizes, CSS px (larger on touch screens: a fingertip is ~9 mm) */
export const HANDLE_PX = { mouse: 6, touch: 13 }
/** the rotate knob's distance above the selection box, CSS px */
export const KNOB_PX = 28

/**
 * @typedef {{ cx: number, cy: number, angle: number, minX: number, minY: number, maxX: number, maxY: number }} Extent
 *   a body's box: centre (m, world), angle (rad), and the box in its frame about the centre (m)
 */

/**
 * Body e's extent, read from its shapes (circle, convex polygon, capsule, chain segments, a
 * compound's parts).
 * @param {import('../../world.js').PhysicsWorld} world @param {number} e
 * @returns {Extent}
 */
export function bodyExtent(world, e) {
  const c = world.components
  const out = {
    cx: c.Position.x[e],
    cy: c.Position.y[e],
    angle: c.Angle.value[e],
    minX: Number.POSITIVE_INFINITY,
    minY: Number.POSITIVE_INFINITY,
    maxX: Number.NEGATIVE_INFINITY,
    maxY: Number.NEGATIVE_INFINITY,
  }
  /** @param {number} x @param {number} y @param {number} r */
  const grow = (x, y, r) => {
    out.minX = Math.min(out.minX, x - r)
    out.minY = Math.min(out.minY, y - r)
    out.maxX = Math.max(out.maxX, x + r)
    out.maxY = Math.max(out.maxY, y + r)
  }
  /** @param {number} p @param {number} ox @param {number} oy */
  const part = (p, ox, oy) => {
    if (hasComponent(world, p, c.Circle)) grow(ox, oy, c.Circle.radius[p])
    else if (hasComponent(world, p, c.Polygon)) {
      const v = world.shapes.verts
      for (let k = 0; k < c.Polygon.count[p]; k++) {
        const i = 2 * (c.Polygon.start[p] + k)
        grow(ox + v[i], oy + v[i + 1], 0)
      }
    } else if (hasComponent(world, p, c.Capsule)) {
      grow(ox + c.Capsule.p1x[p], oy + c.Capsule.p1y[p], c.Capsule.radius[p])
      grow(ox + c.Capsule.p2x[p], oy + c.Capsule.p2y[p], c.Capsule.radius[p])
    }
  }
  if (hasComponent(world, e, c.Compound)) {
    for (let p = c.Compound.first[e]; p !== 0; p = c.Shape.next[p])
      part(p, c.Shape.offsetX[p], c.Shape.offsetY[p])
  } else part(e, 0, 0)
  if (!Number.isFinite(out.minX)) grow(0, 0, 0.05)
  return out
}

/**
 * The world point of (lx, ly) in an extent's frame.
 * @param {Extent} x @param {number} lx @param {number} ly
 * @returns {[number, number]}
 */
export function extentPoint(x, lx, ly) {
  const c = Math.cos(x.angle),
    s = Math.sin(x.angle)
  return [x.cx + c * lx - s * ly, x.cy + s * lx + c * ly]
}

/**
 * A world point in an extent's frame.
 * @param {Extent} x @param {number} px @param {number} py
 * @returns {[number, number]}
 */
export function toExtentFrame(x, px, py) {
  const c = Math.cos(x.angle),
    s = Math.sin(x.angle)
  const dx = px - x.cx,
    dy = py - x.cy
  return [c * dx + s * dy, -s * dx + c * dy]
}

/**
 * The handles of one selected body, screen px: four resize corners (index 0..3: −−, +−, ++, −+
 * in its frame) and the rotate knob above the top edge. A body smaller than minPx on screen gets
 * its handles on a box minPx from its middle, so a finger pressing the body moves it instead of
 * landing on a handle; hx, hy are the half-sizes (m) the corners sit at (a resize scales by the
 * pointer's distance over them).
 * @param {import('../../render/camera.js').Camera} cam @param {Extent} x @param {number} [minPx]
 * @returns {{ corners: [number, number][], knob: [number, number], top: [number, number], hx: number, hy: number }}
 */
export function handlesOf(cam, x, minPx = 0) {
  const mx = (x.minX + x.maxX) / 2,
    my = (x.minY + x.maxY) / 2
  const hx = Math.max((x.maxX - x.minX) / 2, minPx / cam.scale),
    hy = Math.max((x.maxY - x.minY) / 2, minPx / cam.scale)
  /** @type {[number, number][]} */
  const corners = [
    [mx - hx, my - hy],
    [mx + hx, my - hy],
    [mx + hx, my + hy],
    [mx - hx, my + hy],
  ].map(([lx, ly]) => {
    const [wx, wy] = extentPoint(x, lx, ly)
    return [toScreenX(cam, wx), toScreenY(cam, wy)]
  })
  const [tx, ty] = extentPoint(x, mx, my - hy)
  const top = /** @type {[number, number]} */ ([toScreenX(cam, tx), toScreenY(cam, ty)])
  // "up" in the body's frame is −y; the knob sits KNOB_PX beyond the top edge on screen
  const ux = Math.sin(x.angle),
    uy = -Math.cos(x.angle)
  return { corners, knob: [top[0] + KNOB_PX * ux, top[1] + KNOB_PX * uy], top, hx, hy }
}

/**
 * Joint j's two anchors in world m (a world point when that side is the world).
 * @param {import('../../world.js').PhysicsWorld} world @param {number} j
 * @returns {{ a: [number, number], b: [number, number] }}
 */
export function jointAnchors(world, j) {
  const J = world.components.Joint
  const a = J.a[j],
    b = J.b[j]
  const pa = a === 0 ? { x: J.localAx[j], y: J.localAy[j] } : worldPoint(world, a, J.localAx[j], J.localAy[j])
  // the motor joint's anchor on b is b's origin (components/joint.js)
  const pb = b === 0 ? { x: J.localBx[j], y: J.localBy[j] } : worldPoint(world, b, J.localBx[j], J.localBy[j])
  return { a: [pa.x, pa.y], b: [pb.x, pb.y] }
}

const SELECT = 0x4fc3f7
const HANDLE = 0xffffff
const DRAFT = 0xffd54f

/**
 * @typedef {object} OverlayState
 * @property {Extent[]} selected       extents of the selected bodies
 * @property {{ a: [number, number], b: [number, number] }[]} joints  anchors of the selected joints
 * @property {boolean} handles          draw one body's handles (a single body is selected)
 * @property {[number, number, number, number] | null} box  box select, screen px (x0, y0, x1, y1)
 * @property {[number, number][]} draft  the outline being drawn, world m
 * @property {boolean} draftClosed       the draft is a closed outline (polygon) or open (chain)
 * @property {[number, number] | null} cursor  the snapped pointer, world m (create tools)
 * @property {number} grid               grid step (m) drawn under, 0: none
 * @property {number} handlePx
 * @property {number} minPx  the handles' box is at least this far from a body's middle (px)
 */

/**
 * Draw the editor's overlay into g (cleared first), screen px.
 * @param {import('pixi.js').Graphics} g @param {import('../../render/camera.js').Camera} cam @param {OverlayState} s
 */
export function drawOverlay(g, cam, s) {
  g.clear()
  if (s.grid > 0 && s.grid * cam.scale >= 8) drawGrid(g, cam, s.grid)
  for (const x of s.selected) {
    const pts = [
      [x.minX, x.minY],
      [x.maxX, x.minY],
      [x.maxX, x.maxY],
      [x.minX, x.maxY],
    ].map(([lx, ly]) => extentPoint(x, lx, ly))
    g.moveTo(toScreenX(cam, pts[0][0]), toScreenY(cam, pts[0][1]))
    for (let i = 1; i <= 4; i++) g.lineTo(toScreenX(cam, pts[i % 4][0]), toScreenY(cam, pts[i % 4][1]))
    g.stroke({ width: 1.5, color: SELECT, alpha: 0.95 })
    g.circle(toScreenX(cam, x.cx), toScreenY(cam, x.cy), 2.5).fill({ color: SELECT })
  }
  if (s.handles && s.selected.length === 1) {
    const h = handlesOf(cam, s.selected[0], s.minPx)
    const r = s.handlePx
    g.moveTo(h.top[0], h.top[1]).lineTo(h.knob[0], h.knob[1]).stroke({ width: 1.5, color: SELECT })
    g.circle(h.knob[0], h.knob[1], r).fill({ color: HANDLE }).stroke({ width: 1.5, color: SELECT })
    for (const [x, y] of h.corners)
      g.rect(x - r, y - r, 2 * r, 2 * r)
        .fill({ color: HANDLE })
        .stroke({ width: 1.5, color: SELECT })
  }
  for (const j of s.joints) {
    const ax = toScreenX(cam, j.a[0]),
      ay = toScreenY(cam, j.a[1]),
      bx = toScreenX(cam, j.b[0]),
      by = toScreenY(cam, j.b[1])
    g.moveTo(ax, ay).lineTo(bx, by).stroke({ width: 2, color: SELECT, alpha: 0.8 })
    g.circle(ax, ay, s.handlePx).stroke({ width: 2, color: SELECT })
    g.circle(bx, by, s.handlePx).fill({ color: HANDLE, alpha: 0.9 }).stroke({ width: 2, color: SELECT })
  }
  if (s.box) {
    const [x0, y0, x1, y1] = s.box
    g.rect(Math.min(x0, x1), Math.min(y0, y1), Math.abs(x1 - x0), Math.abs(y1 - y0))
      .fill({ color: SELECT, alpha: 0.12 })
      .stroke({ width: 1, color: SELECT, alpha: 0.9 })
  }
  if (s.draft.length > 0) {
    const p = s.draft.map(([x, y]) => [toScreenX(cam, x), toScreenY(cam, y)])
    g.moveTo(p[0][0], p[0][1])
    for (let i = 1; i < p.length; i++) g.lineTo(p[i][0], p[i][1])
    if (s.cursor) g.lineTo(toScreenX(cam, s.cursor[0]), toScreenY(cam, s.cursor[1]))
    if (s.draftClosed && p.length > 1) g.lineTo(p[0][0], p[0][1])
    g.stroke({ width: 2, color: DRAFT })
    for (const [x, y] of p) g.circle(x, y, 3.5).fill({ color: DRAFT })
  }
  if (s.cursor) {
    const x = toScreenX(cam, s.cursor[0]),
      y = toScreenY(cam, s.cursor[1])
    g.moveTo(x - 6, y)
      .lineTo(x + 6, y)
      .moveTo(x, y - 6)
      .lineTo(x, y + 6)
      .stroke({ width: 1.5, color: DRAFT })
  }
}

/**
 * Grid lines every `step` m over the visible part of the world (faint; every fifth brighter).
 * @param {import('pixi.js').Graphics} g @param {import('../../render/camera.js').Camera} cam @param {number} step
 */
function drawGrid(g, cam, step) {
  const x0 = Math.floor(-cam.x / cam.scale / step),
    x1 = Math.ceil((cam.width - cam.x) / cam.scale / step)
  const y0 = Math.floor(-cam.y / cam.scale / step),
    y1 = Math.ceil((cam.height - cam.y) / cam.scale / step)
  if ((x1 - x0) * (y1 - y0) > 40000) return
  for (const major of [false, true]) {
    for (let i = x0; i <= x1; i++) {
      if ((i % 5 === 0) !== major) continue
      const x = toScreenX(cam, i * step)
      g.moveTo(x, 0).lineTo(x, cam.height)
    }
    for (let i = y0; i <= y1; i++) {
      if ((i % 5 === 0) !== major) continue
      const y = toScreenY(cam, i * step)
      g.moveTo(0, y).lineTo(cam.width, y)
    }
    g.stroke({ width: 1, color: 0x9aa3ad, alpha: major ? 0.16 : 0.07 })
  }
}
