/**
 * The scene editor's pointer gestures (src/app/editor/editor.js owns the state they change):
 * picking what is under the pointer in the world built from the document, the select tool
 * (click, shift-click, box select, move, the resize corners and the rotate knob, a joint's
 * anchors) and the create tools (circle, box and capsule by press-drag-release; polygon, concave
 * outline and chain by clicking points; joints by picking body a, or empty space for the world,
 * then body b at the anchor). A drag previews its edit (ui.pending, built once per frame) and
 * makes it through the undo history on release: one gesture, one undo step.
 */
import { toWorldX, toWorldY } from '../../render/camera.js'
import { bodyContains } from '../pick.js'
import { freshId, moveEdit, newJoint, resizeChanges, rotateEdit, snap } from './geometry.js'
import { HANDLE_PX, bodyExtent, handlesOf, jointAnchors, toExtentFrame } from './overlay.js'

/** @typedef {import('../../document.js').DocumentEdit} DocumentEdit */
/** @typedef {import('../../world.js').PhysicsWorld} PhysicsWorld */
/** @typedef {import('./overlay.js').Extent} Extent */

/** rad: rotation snaps to 15° */
export const ANGLE_STEP = Math.PI / 12
/** px a press must travel to be a drag, not a click */
const CLICK_PX = 4

/**
 * What a gesture in progress shows and holds.
 * @returns {{ gesture: any, pending: DocumentEdit | null, draft: [number, number][],
 *   cursor: [number, number] | null, jointFirst: { id: string | null, p: { x: number, y: number } } | null,
 *   box: [number, number, number, number] | null }}
 */
export function createUi() {
  return { gesture: null, pending: null, draft: [], cursor: null, jointFirst: null, box: null }
}

/**
 * @typedef {object} EditorState  the scene editor's state (src/app/editor/editor.js)
 * @property {boolean} active     in Edit mode
 * @property {boolean} playing    Play is running the level
 * @property {ReturnType<typeof import('../../document.js').createHistory>} history  the document and its undo history
 * @property {string[]} selection selected body and joint ids
 * @property {string} tool        one of TOOLS (editor.js)
 * @property {string} jointKind   the kind the joint tool makes
 * @property {'dynamic' | 'static' | 'kinematic'} bodyType  the type new bodies get
 * @property {number} grid        m, the snapping grid (0: none)
 * @property {boolean} snapOn     the toolbar's Snap
 * @property {boolean} alt        Alt is held: no snapping
 * @property {PhysicsWorld | null} world  the world built from the document (or playing)
 * @property {Map<string, number>} ids    document id → entity in that world
 * @property {number} edits       edits made since the document was opened
 * @property {string} source      where the document came from: a scene id, a file name, or 'new'
 */

/**
 * @typedef {object} GestureHost  the editor's state and commands the gestures use
 * @property {EditorState} state
 * @property {ReturnType<typeof createUi>} ui
 * @property {import('../../render/camera.js').Camera} cam
 * @property {HTMLCanvasElement} canvas
 * @property {{ notice: (msg: string, kind?: 'error' | 'info') => void }} host
 * @property {(ids: string[]) => void} select
 * @property {(edit: DocumentEdit, what: string) => boolean} tryApply
 * @property {(doc?: import('../../document.js').SceneDocument) => boolean} rebuild
 * @property {() => string[]} selectedBodies
 */

/**
 * @param {GestureHost} ed
 */
export function createGestures(ed) {
  const { state, ui, cam, canvas, host, select, tryApply, rebuild, selectedBodies } = ed

  /** body id under the world point (any type, top-most), or null */
  /** @param {number} px @param {number} py @param {number} tol */
  function pickBodyAt(px, py, tol) {
    const world = state.world
    if (!world) return null
    const doc = state.history.doc
    // document order, last on top (drawn later): walk backwards
    for (let i = doc.bodies.length - 1; i >= 0; i--) {
      const b = doc.bodies[i]
      const e = state.ids.get(b.id)
      if (e === undefined) continue
      if (bodyContains(world, e, px, py, tol)) return b.id
      if (b.shape === 'chain' && nearChain(world, e, px, py, tol)) return b.id
    }
    return null
  }

  /** @param {PhysicsWorld} world @param {number} e @param {number} px @param {number} py @param {number} tol */
  function nearChain(world, e, px, py, tol) {
    const x = bodyExtent(world, e)
    const [lx, ly] = toExtentFrame(x, px, py)
    return (
      lx >= x.minX - tol &&
      lx <= x.maxX + tol &&
      ly >= x.minY - tol &&
      ly <= x.maxY + tol &&
      chainHit(world, e, px, py, tol)
    )
  }
  /** @param {PhysicsWorld} world @param {number} e @param {number} px @param {number} py @param {number} tol */
  function chainHit(world, e, px, py, tol) {
    const c = world.components
    for (let p = c.Compound.first[e]; p !== 0; p = c.Shape.next[p]) {
      const cs = Math.cos(c.Angle.value[e]),
        sn = Math.sin(c.Angle.value[e])
      const ox = c.Position.x[e] + cs * c.Shape.offsetX[p] - sn * c.Shape.offsetY[p],
        oy = c.Position.y[e] + sn * c.Shape.offsetX[p] + cs * c.Shape.offsetY[p]
      const ax = ox + cs * c.Capsule.p1x[p] - sn * c.Capsule.p1y[p],
        ay = oy + sn * c.Capsule.p1x[p] + cs * c.Capsule.p1y[p]
      const bx = ox + cs * c.Capsule.p2x[p] - sn * c.Capsule.p2y[p],
        by = oy + sn * c.Capsule.p2x[p] + cs * c.Capsule.p2y[p]
      const ex = bx - ax,
        ey = by - ay
      const t = Math.max(0, Math.min(1, ((px - ax) * ex + (py - ay) * ey) / (ex * ex + ey * ey || 1)))
      if (Math.hypot(px - ax - t * ex, py - ay - t * ey) <= tol + 0.05) return true
    }
    return false
  }

  /** joint id whose anchor is within tol of the world point, or null */
  /** @param {number} px @param {number} py @param {number} tol */
  function pickJointAt(px, py, tol) {
    const world = state.world
    if (!world) return null
    for (const j of state.history.doc.joints) {
      const e = state.ids.get(j.id)
      if (e === undefined) continue
      const { a, b } = jointAnchors(world, e)
      if (Math.hypot(px - a[0], py - a[1]) <= tol || Math.hypot(px - b[0], py - b[1]) <= tol) return j.id
    }
    return null
  }

  /** @param {string} id @returns {Extent | null} */
  function extentOf(id) {
    const e = state.ids.get(id)
    if (e === undefined || !state.world) return null
    if (!state.history.doc.bodies.some((b) => b.id === id)) return null
    return bodyExtent(state.world, e)
  }

  /** @param {PointerEvent} ev */
  const local = (ev) => {
    const r = canvas.getBoundingClientRect()
    return { x: ev.clientX - r.left, y: ev.clientY - r.top }
  }
  const snapping = () => state.snapOn && !state.alt && state.grid > 0
  /** @param {number} v */
  const sn = (v) => (snapping() ? snap(v, state.grid) : v)
  /** @param {PointerEvent} ev */
  const tolOf = (ev) => (ev.pointerType === 'touch' ? 14 : 6) / cam.scale
  const coarse = () => matchMedia('(pointer: coarse)').matches
  const handlePx = () => (coarse() ? HANDLE_PX.touch : HANDLE_PX.mouse)
  /** px: a finger needs room to press a small body without landing on its handles */
  const minHandlePx = () => (coarse() ? 34 : 12)

  /** pointers down on the canvas (a second one turns the ui.gesture into the camera's pinch) */
  const down = new Set()

  /** @param {PointerEvent} ev */
  function onDown(ev) {
    if (!state.active || state.playing) return
    down.add(ev.pointerId)
    if (down.size > 1) {
      // two fingers: the camera pinches (input.js); whatever this finger began is dropped
      ui.gesture = null
      ui.pending = null
      ui.box = null
      rebuild()
      return
    }
    if (ev.button !== 0) return
    state.alt = ev.altKey
    const s = local(ev)
    const wx = toWorldX(cam, s.x),
      wy = toWorldY(cam, s.y)
    const tol = tolOf(ev)
    canvas.focus({ preventScroll: true })
    if (state.tool === 'select') return beginSelect(ev, s, wx, wy, tol)
    if (state.tool === 'joint') return jointClick(wx, wy, tol)
    const p = /** @type {[number, number]} */ ([sn(wx), sn(wy)])
    if (state.tool === 'polygon' || state.tool === 'concave' || state.tool === 'chain')
      return outlineClick(p, s, ev.detail)
    ui.gesture = { kind: 'create', start: p, end: p, sx: s.x, sy: s.y }
  }

  /**
   * @param {PointerEvent} ev @param {{x: number, y: number}} s @param {number} wx @param {number} wy @param {number} tol
   */
  function beginSelect(ev, s, wx, wy, tol) {
    const doc = state.history.doc
    // the single selection's handles come first
    const one = state.selection.length === 1 ? extentOf(state.selection[0]) : null
    if (one) {
      const h = handlesOf(cam, one, minHandlePx())
      const r = handlePx() + 4
      if (Math.hypot(s.x - h.knob[0], s.y - h.knob[1]) <= r) {
        ui.gesture = {
          kind: 'rotate',
          id: state.selection[0],
          extent: one,
          a0: Math.atan2(wy - one.cy, wx - one.cx),
          sx: s.x,
          sy: s.y,
        }
        return
      }
      for (let k = 0; k < 4; k++) {
        if (Math.abs(s.x - h.corners[k][0]) <= r && Math.abs(s.y - h.corners[k][1]) <= r) {
          ui.gesture = {
            kind: 'resize',
            id: state.selection[0],
            extent: one,
            corner: k,
            sx: s.x,
            sy: s.y,
            hx: h.hx,
            hy: h.hy,
          }
          return
        }
      }
    }
    // a selected joint's anchors
    for (const id of state.selection) {
      const j = doc.joints.find((x) => x.id === id)
      const e = state.ids.get(id)
      if (!j || e === undefined || !state.world) continue
      const { a, b } = jointAnchors(state.world, e)
      for (const [side, p] of /** @type {const} */ ([
        ['b', b],
        ['a', a],
      ])) {
        if (Math.hypot(wx - p[0], wy - p[1]) <= tol + handlePx() / cam.scale) {
          ui.gesture = { kind: 'anchor', id, side, sx: s.x, sy: s.y }
          return
        }
      }
    }
    const joint = pickJointAt(wx, wy, tol + 4 / cam.scale)
    const hit = joint ?? pickBodyAt(wx, wy, tol)
    if (hit === null) {
      ui.gesture = { kind: 'box', sx: s.x, sy: s.y, add: ev.shiftKey }
      ui.box = [s.x, s.y, s.x, s.y]
      return
    }
    if (ev.shiftKey) {
      select(
        state.selection.includes(hit) ? state.selection.filter((x) => x !== hit) : [...state.selection, hit],
      )
      return
    }
    const wasSelected = state.selection.includes(hit)
    if (!wasSelected) select([hit])
    if (joint !== null) return
    const body = doc.bodies.find((b) => b.id === hit)
    ui.gesture = {
      kind: 'move',
      hit,
      wasSelected,
      wx,
      wy,
      sx: s.x,
      sy: s.y,
      ox: Number(body?.x ?? 0),
      oy: Number(body?.y ?? 0),
      moved: false,
    }
  }

  /** @param {PointerEvent} ev */
  function onMove(ev) {
    if (!state.active || state.playing) return
    state.alt = ev.altKey
    const s = local(ev)
    const wx = toWorldX(cam, s.x),
      wy = toWorldY(cam, s.y)
    if (state.tool !== 'select') ui.cursor = [sn(wx), sn(wy)]
    if (!ui.gesture || down.size > 1) return
    const doc = state.history.doc
    const far = Math.hypot(s.x - ui.gesture.sx, s.y - ui.gesture.sy) > CLICK_PX
    switch (ui.gesture.kind) {
      case 'move': {
        if (!far && !ui.gesture.moved) return
        ui.gesture.moved = true
        // the pressed body's origin lands on the grid; the others keep their offsets to it
        const dx = sn(ui.gesture.ox + wx - ui.gesture.wx) - ui.gesture.ox,
          dy = sn(ui.gesture.oy + wy - ui.gesture.wy) - ui.gesture.oy
        ui.pending = moveEdit(doc, selectedBodies(), dx, dy)
        break
      }
      case 'rotate': {
        const x = ui.gesture.extent
        const body = doc.bodies.find((b) => b.id === ui.gesture.id)
        const a0 = Number(body?.angle ?? 0)
        let d = Math.atan2(wy - x.cy, wx - x.cx) - ui.gesture.a0
        if (snapping()) d = Math.round((a0 + d) / ANGLE_STEP) * ANGLE_STEP - a0
        ui.pending = rotateEdit(doc, [ui.gesture.id], x.cx, x.cy, d)
        break
      }
      case 'resize': {
        const x = ui.gesture.extent
        const body = doc.bodies.find((b) => b.id === ui.gesture.id)
        if (!body) return
        // scale about the centre so the dragged corner follows the pointer (in the body's frame)
        const [lx, ly] = toExtentFrame(x, wx, wy)
        // scaled by the pointer's distance from the middle over the handle's (which may sit
        // further out than the body's edge: handlesOf's minPx)
        const hx = ui.gesture.hx,
          hy = ui.gesture.hy
        const mx = (x.maxX + x.minX) / 2,
          my = (x.maxY + x.minY) / 2
        // the body's new half-sizes, snapped to half a grid step
        const bx = (x.maxX - x.minX) / 2,
          by = (x.maxY - x.minY) / 2
        let w = (bx * Math.abs(lx - mx)) / hx,
          h = (by * Math.abs(ly - my)) / hy
        if (snapping()) {
          w = Math.max(state.grid / 2, snap(w, state.grid / 2))
          h = Math.max(state.grid / 2, snap(h, state.grid / 2))
        }
        const sx = bx > 0 ? Math.max(w, 1e-3) / bx : 1,
          sy = by > 0 ? Math.max(h, 1e-3) / by : 1
        // the centre in the body's own frame (from its origin): the built world knows it
        const c0 = centreInFrame(body, x)
        const changes = resizeChanges(body, sx, sy, c0[0], c0[1])
        if (changes) ui.pending = { op: 'setBody', id: ui.gesture.id, changes }
        break
      }
      case 'anchor': {
        const j = doc.joints.find((x) => x.id === ui.gesture.id)
        if (!j) return
        const p = { x: sn(wx), y: sn(wy) }
        if (j.kind === 'distance' || j.kind === 'rope') {
          const key = ui.gesture.side === 'a' ? 'anchorA' : 'anchorB'
          const local = ui.gesture.side === 'a' ? 'localAnchorA' : 'localAnchorB'
          ui.pending = { op: 'setJoint', id: j.id, changes: { [key]: p, [local]: null } }
        } else if (j.kind !== 'motor')
          // a pin dragged is a world point again (a captured joint's local anchors give way to it)
          ui.pending = {
            op: 'setJoint',
            id: j.id,
            changes: { x: p.x, y: p.y, localAnchorA: null, localAnchorB: null },
          }
        break
      }
      case 'box':
        ui.box = [ui.gesture.sx, ui.gesture.sy, s.x, s.y]
        break
      case 'create':
        ui.gesture.end = [sn(wx), sn(wy)]
        break
    }
  }

  /**
   * The body's centre of mass in its own frame (from its origin): where the built world put it.
   * @param {import('../../document.js').DocumentBody} body @param {Extent} x
   * @returns {[number, number]}
   */
  function centreInFrame(body, x) {
    const a = Number(body.angle ?? 0)
    const dx = x.cx - Number(body.x ?? 0),
      dy = x.cy - Number(body.y ?? 0)
    const c = Math.cos(a),
      s = Math.sin(a)
    // the extent ui.box's middle, not the centre of mass, is what should stay put
    const mx = (x.minX + x.maxX) / 2,
      my = (x.minY + x.maxY) / 2
    const lx = c * dx + s * dy + mx,
      ly = -s * dx + c * dy + my
    return [lx, ly]
  }

  /** @param {PointerEvent} ev */
  function onUp(ev) {
    const wasDown = down.delete(ev.pointerId)
    if (!state.active || state.playing || !wasDown) return
    const g = ui.gesture
    ui.gesture = null
    if (!g) return
    const s = local(ev)
    if (g.kind === 'box') {
      finishBox(g, s)
      return
    }
    if (g.kind === 'create') {
      ui.pending = null
      createShape(g.start, g.end)
      return
    }
    if (g.kind === 'move' && !g.moved) {
      ui.pending = null
      // a click on one of several selected bodies selects it alone
      if (g.wasSelected && state.selection.length > 1) select([g.hit])
      return
    }
    const edit = ui.pending
    ui.pending = null
    if (edit) {
      if (!tryApply(edit, 'Edit')) rebuild()
    }
  }

  /** @param {any} g @param {{x: number, y: number}} s */
  function finishBox(g, s) {
    ui.box = null
    const x0 = Math.min(g.sx, s.x),
      x1 = Math.max(g.sx, s.x),
      y0 = Math.min(g.sy, s.y),
      y1 = Math.max(g.sy, s.y)
    if (x1 - x0 < CLICK_PX && y1 - y0 < CLICK_PX) {
      if (!g.add) select([])
      return
    }
    const wx0 = toWorldX(cam, x0),
      wx1 = toWorldX(cam, x1),
      wy0 = toWorldY(cam, y0),
      wy1 = toWorldY(cam, y1)
    /** @type {string[]} */
    const ids = []
    for (const b of state.history.doc.bodies) {
      const e = state.ids.get(b.id)
      if (e === undefined || !state.world) continue
      const c = state.world.components
      // a body is in the ui.box when its centre is
      const cx = c.Position.x[e],
        cy = c.Position.y[e]
      if (cx >= wx0 && cx <= wx1 && cy >= wy0 && cy <= wy1) ids.push(b.id)
    }
    select(g.add ? [...new Set([...state.selection, ...ids])] : ids)
  }

  /**
   * A circle, ui.box or capsule from the press (start) and release (end) points.
   * @param {[number, number]} start @param {[number, number]} end
   */
  function createShape(start, end) {
    const doc = state.history.doc
    const id = freshId(doc, state.tool)
    const dx = end[0] - start[0],
      dy = end[1] - start[1]
    const click = Math.hypot(dx, dy) < 1e-9
    /** @type {Record<string, unknown>} */
    let body
    if (state.tool === 'circle') {
      const r = click ? 0.5 : Math.hypot(dx, dy)
      body = { id, shape: 'circle', x: start[0], y: start[1], radius: r }
    } else if (state.tool === 'box') {
      const w = click ? 1 : Math.abs(dx),
        h = click ? 1 : Math.abs(dy)
      const cx = click ? start[0] : start[0] + dx / 2,
        cy = click ? start[1] : start[1] + dy / 2
      body = {
        id,
        shape: 'box',
        x: cx,
        y: cy,
        width: w || state.grid || 0.25,
        height: h || state.grid || 0.25,
      }
    } else {
      const ex = click ? 1 : dx,
        ey = click ? 0 : dy
      const cx = start[0] + ex / 2,
        cy = start[1] + ey / 2
      body = {
        id,
        shape: 'capsule',
        x: cx,
        y: cy,
        x1: -ex / 2,
        y1: -ey / 2,
        x2: ex / 2,
        y2: ey / 2,
        radius: 0.25,
      }
    }
    if (state.bodyType !== 'dynamic') body.type = state.bodyType
    if (tryApply({ op: 'addBody', body: /** @type {any} */ (body) }, `New ${state.tool}`)) select([id])
  }

  /**
   * A click of the polygon, concave and chain tools: adds a point, or ends the outline (a double
   * click, or a click on the first point).
   * @param {[number, number]} p @param {{x: number, y: number}} s @param {number} clicks
   */
  function outlineClick(p, s, clicks) {
    if (ui.draft.length >= 2) {
      const first = ui.draft[0]
      const near =
        Math.hypot(s.x - (cam.x + cam.scale * first[0]), s.y - (cam.y + cam.scale * first[1])) <=
        handlePx() + 6
      if (near) return finishOutline(true)
    }
    if (clicks >= 2 && ui.draft.length >= 2) return finishOutline(false)
    const last = ui.draft[ui.draft.length - 1]
    if (!last || last[0] !== p[0] || last[1] !== p[1]) ui.draft.push(p)
  }

  /**
   * The outline drawn so far as a body: a convex polygon, a concave outline or a chain (open
   * unless ended on its first point), its origin at the points' mean.
   * @param {boolean} closed
   */
  function finishOutline(closed) {
    const pts = ui.draft
    ui.draft = []
    const least = state.tool === 'chain' ? 2 : 3
    if (pts.length < least) return host.notice(`A ${state.tool} needs at least ${least} points`, 'info')
    const mx = pts.reduce((s, p) => s + p[0], 0) / pts.length,
      my = pts.reduce((s, p) => s + p[1], 0) / pts.length
    const doc = state.history.doc
    const id = freshId(doc, state.tool)
    /** @type {Record<string, unknown>} */
    let body
    if (state.tool === 'chain') {
      body = { id, shape: 'chain', x: mx, y: my, points: pts.map(([x, y]) => ({ x: x - mx, y: y - my })) }
      if (closed && pts.length >= 3) body.loop = true
    } else {
      body = { id, shape: state.tool, x: mx, y: my, vertices: pts.flatMap(([x, y]) => [x - mx, y - my]) }
      if (state.bodyType !== 'dynamic') body.type = state.bodyType
    }
    if (tryApply({ op: 'addBody', body: /** @type {any} */ (body) }, `New ${state.tool}`)) select([id])
  }

  /** @param {number} wx @param {number} wy @param {number} tol */
  function jointClick(wx, wy, tol) {
    const hit = pickBodyAt(wx, wy, tol)
    const p = { x: sn(wx), y: sn(wy) }
    if (ui.jointFirst === null) {
      ui.jointFirst = { id: hit, p }
      host.notice(`${state.jointKind} joint: now click body b${hit === null ? '' : ` (a is ${hit})`}`, 'info')
      return
    }
    const first = ui.jointFirst
    ui.jointFirst = null
    if (first.id === null && hit === null) return host.notice('A joint needs at least one body', 'info')
    if (first.id === hit)
      return host.notice('A joint needs two different bodies (or one and the world)', 'info')
    const doc = state.history.doc
    const id = freshId(doc, 'joint')
    const joint = newJoint(id, state.jointKind, first.id, hit, first.p, p)
    if (tryApply({ op: 'addJoint', joint }, `New ${state.jointKind} joint`)) {
      host.notice('', 'info')
      select([id])
    }
  }

  return {
    onDown,
    onMove,
    onUp,
    finishOutline,
    extentOf,
    centreInFrame,
    snapping,
    handlePx,
    minHandlePx,
  }
}
