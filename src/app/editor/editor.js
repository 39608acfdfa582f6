/**
 * The scene editor (issue 31): an Edit mode over the gallery, on the public API only. Its model
 * is a scene document (src/document.js) in an undo history (createHistory, unlimited); the
 * canvas shows the world buildDocument makes of it, rebuilt after every edit (and once per frame
 * while a drag previews one), so what is edited is exactly what Play runs. Play loads the
 * document as a scene (sceneFromDocument with rigidBodySystems) and runs it as the gallery runs
 * any scene; Stop rebuilds the document's world, which is the edited state to the bit.
 *
 * Gestures (select tool): click / shift-click / drag a box to select; drag a body to move the
 * selection; the corner handles resize and the knob rotates one body; a selected joint's anchor
 * handles drag. Create tools: circle, box, capsule (press, drag, release), polygon, concave
 * outline and chain (click the points; Enter, a double click or a click on the first point ends),
 * joint (click body a — or empty space for the world — then body b at the anchor). Snapping to
 * the grid and to 15° is on unless Alt is held (or the toolbar turns it off). The camera pans with
 * the middle or right button and two fingers, and zooms with the wheel and a pinch
 * (src/app/input.js, which leaves single primary presses to the editor while it edits).
 */
import { Graphics } from 'pixi.js'
import {
  applyEdit,
  createHistory,
  exportSceneModule,
  parseDocument,
  sceneFromDocument,
  serializeDocument,
} from '../../document.js'
import { toWorldX, toWorldY } from '../../render/camera.js'
import { rigidBodySystems } from '../../../systems/index.js'
import { bodyContains } from '../pick.js'
import {
  deleteEdit,
  duplicateEdit,
  freshId,
  groupEdit,
  moveEdit,
  newJoint,
  resizeChanges,
  rotateEdit,
  snap,
  ungroupEdit,
} from './geometry.js'
import { HANDLE_PX, bodyExtent, drawOverlay, handlesOf, jointAnchors, toExtentFrame } from './overlay.js'
import { createInspector } from './inspector.js'
import { buildEditorBar } from './toolbar.js'

/** @typedef {import('../../document.js').SceneDocument} SceneDocument */
/** @typedef {import('../../document.js').DocumentEdit} DocumentEdit */
/** @typedef {import('../../world.js').PhysicsWorld} PhysicsWorld */
/** @typedef {import('./overlay.js').Extent} Extent */

/** the create tools and the select tool */
export const TOOLS = Object.freeze([
  'select',
  'circle',
  'box',
  'capsule',
  'polygon',
  'concave',
  'chain',
  'joint',
])
/** the joint kinds the joint tool makes */
export const JOINT_KINDS = Object.freeze([
  'revolute',
  'distance',
  'rope',
  'weld',
  'prismatic',
  'wheel',
  'motor',
])
/** rad: rotation snaps to 15° */
const ANGLE_STEP = Math.PI / 12
/** px a press must travel to be a drag, not a click */
const CLICK_PX = 4

/**
 * @typedef {object} EditorHost  what the gallery (src/app/main.js) lends the editor
 * @property {(scene: import('../../scene.js').Scene, paused: boolean) => PhysicsWorld | null} run
 *   load a scene into the gallery's view (its render systems), paused or running; null if it failed
 * @property {() => import('../../loop.js').createLoop extends (...a: any) => infer L ? L | null : never} loop
 * @property {(msg: string, kind?: 'error' | 'info') => void} notice
 * @property {() => void} leave  back to the gallery's scene
 * @property {(fromStart?: boolean) => void} toggle  enter Edit mode (the scene as it is now, or
 *   fromStart: as it starts), or leave it (E, Shift+E)
 */

/**
 * @param {{ canvas: HTMLCanvasElement, stage: import('pixi.js').Container,
 *   camera: import('../../render/camera.js').Camera, bar: HTMLElement, panel: HTMLElement,
 *   inspector: HTMLElement, host: EditorHost }} o  panel: the inspector's box (shown while editing);
 *   inspector: the element inside it the inspector fills
 */
export function createEditor(o) {
  const { canvas, camera: cam, host } = o
  const overlay = new Graphics({ label: 'editor-overlay' })
  const state = {
    active: false,
    playing: false,
    /** @type {ReturnType<typeof createHistory>} */
    history: createHistory(emptyDoc()),
    /** @type {string[]} selected body and joint ids */
    selection: [],
    tool: /** @type {string} */ ('select'),
    jointKind: 'revolute',
    /** the type new bodies get */
    bodyType: /** @type {'dynamic' | 'static' | 'kinematic'} */ ('dynamic'),
    /** m; 0 turns snapping off */
    grid: 0.25,
    snapOn: true,
    /** Alt is held: no snapping */
    alt: false,
    /** @type {PhysicsWorld | null} the world built from the document (or playing) */
    world: null,
    /** document id → entity, and back */
    /** @type {Map<string, number>} */
    ids: new Map(),
    /** @type {Map<number, string>} */
    byEntity: new Map(),
    /** edits since entering (a test reads it) */
    edits: 0,
    /** where the document came from: a scene id, or 'new' */
    source: '',
  }
  /** the gesture in progress */
  /** @type {any} */
  let gesture = null
  /** a drag's edit waiting to be previewed at the next frame */
  /** @type {DocumentEdit | null} */
  let pending = null
  /** the draft outline of a polygon / concave / chain tool, world m */
  /** @type {[number, number][]} */
  let draft = []
  /** @type {[number, number] | null} */
  let cursor = null
  /** the joint tool's first pick: body id (or null, the world) and the point */
  /** @type {{ id: string | null, p: {x: number, y: number} } | null} */
  let jointFirst = null
  /** @type {[number, number, number, number] | null} */
  let box = null

  const inspector = createInspector(o.inspector, {
    commit(edit) {
      apply(edit)
    },
  })
  const bar = buildEditorBar(o.bar, {
    tool: (t) => setTool(t),
    jointKind: (k) => {
      state.jointKind = k
      setTool('joint')
    },
    bodyType: (t) => {
      state.bodyType = /** @type {any} */ (t)
    },
    snap: (on) => {
      state.snapOn = on
    },
    undo: () => undo(),
    redo: () => redo(),
    play: () => (state.playing ? stop() : play()),
    duplicate: () => duplicate(),
    remove: () => removeSelection(),
    group: () => group(),
    ungroup: () => ungroup(),
    save: () => save(),
    open: (file) => openFile(file),
    exportModule: () => exportModule(),
    exit: () => host.leave(),
  })

  /** The document's world, rebuilt (paused); the ids map follows it. */
  function rebuild(doc = state.history.doc) {
    let scene
    try {
      scene = sceneFromDocument(doc, { systems: rigidBodySystems, id: 'editor', title: docTitle(doc) })
    } catch (err) {
      host.notice(`The level does not build: ${message(err)}`)
      return false
    }
    const world = host.run(scene, !state.playing)
    state.world = world
    state.ids = new Map()
    state.byEntity = new Map()
    const ids =
      /** @type {{ ids: Record<string, number> } | undefined} */ (world?.resources.document)?.ids ?? {}
    for (const [id, e] of Object.entries(ids)) {
      state.ids.set(id, e)
      state.byEntity.set(e, id)
    }
    o.stage.addChild(overlay)
    return true
  }

  /** @param {SceneDocument} doc */
  function docTitle(doc) {
    return typeof doc.properties.title === 'string' ? doc.properties.title : 'Edited level'
  }

  /**
   * Make an edit through the history (refused: it throws the library's message, nothing changes).
   * @param {DocumentEdit} edit
   */
  function apply(edit) {
    state.history.apply(edit)
    state.edits++
    afterChange()
  }

  function afterChange() {
    const doc = state.history.doc
    state.selection = state.selection.filter((id) => has(doc, id))
    rebuild()
    refreshPanels()
  }

  function refreshPanels() {
    inspector.show(state.history.doc, state.selection)
    bar.update({
      canUndo: state.history.canUndo,
      canRedo: state.history.canRedo,
      playing: state.playing,
      tool: state.tool,
      selection: state.selection.length,
      snapOn: state.snapOn,
    })
  }

  /** @param {DocumentEdit} edit @param {string} what */
  function tryApply(edit, what) {
    try {
      apply(edit)
      return true
    } catch (err) {
      host.notice(`${what}: ${message(err)}`)
      return false
    }
  }

  function undo() {
    if (state.playing) stop()
    state.history.undo()
    afterChange()
  }
  function redo() {
    if (state.playing) stop()
    state.history.redo()
    afterChange()
  }

  function play() {
    if (state.playing) return
    cancelGesture()
    state.playing = true
    rebuild()
    refreshPanels()
  }
  function stop() {
    if (!state.playing) return
    state.playing = false
    rebuild()
    refreshPanels()
  }

  /** @param {string} t */
  function setTool(t) {
    if (!TOOLS.includes(t)) return
    cancelGesture()
    state.tool = t
    refreshPanels()
  }

  function cancelGesture() {
    gesture = null
    pending = null
    draft = []
    jointFirst = null
    box = null
  }

  /** @param {string[]} ids */
  function select(ids) {
    state.selection = ids
    refreshPanels()
  }

  function selectedBodies() {
    const bodies = new Set(state.history.doc.bodies.map((b) => b.id))
    return state.selection.filter((id) => bodies.has(id))
  }

  function duplicate() {
    const ids = selectedBodies()
    if (ids.length === 0) return
    const step = state.grid > 0 ? state.grid * 2 : 0.5
    const { edit, ids: copies } = duplicateEdit(state.history.doc, ids, step, step)
    if (tryApply(edit, 'Duplicate')) select(copies)
  }
  function removeSelection() {
    if (state.selection.length === 0) return
    tryApply(deleteEdit(state.history.doc, state.selection), 'Delete')
  }
  function group() {
    const ids = selectedBodies()
    if (ids.length < 2) return host.notice('Group: select two or more bodies', 'info')
    const first = state.history.doc.bodies.find((b) => b.id === ids[0])
    try {
      const { edit, id } = groupEdit(state.history.doc, ids, Number(first?.x ?? 0), Number(first?.y ?? 0))
      if (tryApply(edit, 'Group')) select([id])
    } catch (err) {
      host.notice(message(err))
    }
  }
  function ungroup() {
    const ids = selectedBodies()
    /** @type {string[]} */
    const out = []
    for (const id of ids) {
      try {
        const r = ungroupEdit(state.history.doc, id)
        if (tryApply(r.edit, 'Ungroup')) out.push(...r.ids)
      } catch (err) {
        host.notice(message(err))
      }
    }
    if (out.length > 0) select(out)
  }

  function save() {
    download(`${fileStem()}.json`, serializeDocument(state.history.doc), 'application/json')
  }
  function exportModule() {
    try {
      download(
        `${fileStem()}.js`,
        exportSceneModule(state.history.doc, { id: fileStem(), title: docTitle(state.history.doc) }),
        'text/javascript',
      )
    } catch (err) {
      host.notice(`Export: ${message(err)}`)
    }
  }
  function fileStem() {
    const t = docTitle(state.history.doc)
      .toLowerCase()
      .replace(/[^a-z0-9]+/g, '-')
      .replace(/^-+|-+$/g, '')
    return t === '' ? 'level' : t
  }
  /** @param {File} file */
  async function openFile(file) {
    const text = await file.text()
    openText(text, file.name)
  }
  /** @param {string} text @param {string} name */
  function openText(text, name) {
    try {
      const doc = parseDocument(text)
      load(doc, name)
      host.notice(`Opened ${name}`, 'info')
    } catch (err) {
      // nothing is built and the document being edited stays as it was
      host.notice(`Could not open ${name}: ${message(err)}`)
    }
  }

  /**
   * Start editing a document (a new history).
   * @param {SceneDocument} doc @param {string} source
   */
  function load(doc, source) {
    state.history = createHistory(doc)
    state.selection = []
    state.edits = 0
    state.source = source
    state.playing = false
    cancelGesture()
    rebuild()
    refreshPanels()
  }

  // ---- picking ----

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

  // ---- pointer gestures ----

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

  /** pointers down on the canvas (a second one turns the gesture into the camera's pinch) */
  const down = new Set()

  /** @param {PointerEvent} ev */
  function onDown(ev) {
    if (!state.active || state.playing) return
    down.add(ev.pointerId)
    if (down.size > 1) {
      // two fingers: the camera pinches (input.js); whatever this finger began is dropped
      gesture = null
      pending = null
      box = null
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
    gesture = { kind: 'create', start: p, end: p, sx: s.x, sy: s.y }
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
        gesture = {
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
          gesture = {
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
          gesture = { kind: 'anchor', id, side, sx: s.x, sy: s.y }
          return
        }
      }
    }
    const joint = pickJointAt(wx, wy, tol + 4 / cam.scale)
    const hit = joint ?? pickBodyAt(wx, wy, tol)
    if (hit === null) {
      gesture = { kind: 'box', sx: s.x, sy: s.y, add: ev.shiftKey }
      box = [s.x, s.y, s.x, s.y]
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
    gesture = {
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
    if (state.tool !== 'select') cursor = [sn(wx), sn(wy)]
    if (!gesture || down.size > 1) return
    const doc = state.history.doc
    const far = Math.hypot(s.x - gesture.sx, s.y - gesture.sy) > CLICK_PX
    switch (gesture.kind) {
      case 'move': {
        if (!far && !gesture.moved) return
        gesture.moved = true
        // the pressed body's origin lands on the grid; the others keep their offsets to it
        const dx = sn(gesture.ox + wx - gesture.wx) - gesture.ox,
          dy = sn(gesture.oy + wy - gesture.wy) - gesture.oy
        pending = moveEdit(doc, selectedBodies(), dx, dy)
        break
      }
      case 'rotate': {
        const x = gesture.extent
        const body = doc.bodies.find((b) => b.id === gesture.id)
        const a0 = Number(body?.angle ?? 0)
        let d = Math.atan2(wy - x.cy, wx - x.cx) - gesture.a0
        if (snapping()) d = Math.round((a0 + d) / ANGLE_STEP) * ANGLE_STEP - a0
        pending = rotateEdit(doc, [gesture.id], x.cx, x.cy, d)
        break
      }
      case 'resize': {
        const x = gesture.extent
        const body = doc.bodies.find((b) => b.id === gesture.id)
        if (!body) return
        // scale about the centre so the dragged corner follows the pointer (in the body's frame)
        const [lx, ly] = toExtentFrame(x, wx, wy)
        // scaled by the pointer's distance from the middle over the handle's (which may sit
        // further out than the body's edge: handlesOf's minPx)
        const hx = gesture.hx,
          hy = gesture.hy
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
        if (changes) pending = { op: 'setBody', id: gesture.id, changes }
        break
      }
      case 'anchor': {
        const j = doc.joints.find((x) => x.id === gesture.id)
        if (!j) return
        const p = { x: sn(wx), y: sn(wy) }
        if (j.kind === 'distance' || j.kind === 'rope') {
          const key = gesture.side === 'a' ? 'anchorA' : 'anchorB'
          const local = gesture.side === 'a' ? 'localAnchorA' : 'localAnchorB'
          pending = { op: 'setJoint', id: j.id, changes: { [key]: p, [local]: null } }
        } else if (j.kind !== 'motor') pending = { op: 'setJoint', id: j.id, changes: { x: p.x, y: p.y } }
        break
      }
      case 'box':
        box = [gesture.sx, gesture.sy, s.x, s.y]
        break
      case 'create':
        gesture.end = [sn(wx), sn(wy)]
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
    // the extent box's middle, not the centre of mass, is what should stay put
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
    const g = gesture
    gesture = null
    if (!g) return
    const s = local(ev)
    if (g.kind === 'box') {
      finishBox(g, s)
      return
    }
    if (g.kind === 'create') {
      pending = null
      createShape(g.start, g.end)
      return
    }
    if (g.kind === 'move' && !g.moved) {
      pending = null
      // a click on one of several selected bodies selects it alone
      if (g.wasSelected && state.selection.length > 1) select([g.hit])
      return
    }
    const edit = pending
    pending = null
    if (edit) {
      if (!tryApply(edit, 'Edit')) rebuild()
    }
  }

  /** @param {any} g @param {{x: number, y: number}} s */
  function finishBox(g, s) {
    box = null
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
      // a body is in the box when its centre is
      const cx = c.Position.x[e],
        cy = c.Position.y[e]
      if (cx >= wx0 && cx <= wx1 && cy >= wy0 && cy <= wy1) ids.push(b.id)
    }
    select(g.add ? [...new Set([...state.selection, ...ids])] : ids)
  }

  /**
   * A circle, box or capsule from the press (start) and release (end) points.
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
    if (draft.length >= 2) {
      const first = draft[0]
      const near =
        Math.hypot(s.x - (cam.x + cam.scale * first[0]), s.y - (cam.y + cam.scale * first[1])) <=
        handlePx() + 6
      if (near) return finishOutline(true)
    }
    if (clicks >= 2 && draft.length >= 2) return finishOutline(false)
    const last = draft[draft.length - 1]
    if (!last || last[0] !== p[0] || last[1] !== p[1]) draft.push(p)
  }

  /**
   * The outline drawn so far as a body: a convex polygon, a concave outline or a chain (open
   * unless ended on its first point), its origin at the points' mean.
   * @param {boolean} closed
   */
  function finishOutline(closed) {
    const pts = draft
    draft = []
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
    if (jointFirst === null) {
      jointFirst = { id: hit, p }
      host.notice(`${state.jointKind} joint: now click body b${hit === null ? '' : ` (a is ${hit})`}`, 'info')
      return
    }
    const first = jointFirst
    jointFirst = null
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

  // ---- keyboard ----

  /**
   * The editor's keys (while it edits): they run before the gallery's shortcuts
   * (src/app/input.js), which stop for the keys handled here.
   * @param {KeyboardEvent} ev
   */
  function onKey(ev) {
    state.alt = ev.altKey
    const t = ev.target
    const typing =
      t instanceof HTMLElement &&
      (t.isContentEditable ||
        t.tagName === 'TEXTAREA' ||
        (t.tagName === 'INPUT' &&
          !['checkbox', 'radio', 'button', 'color', 'range'].includes(
            /** @type {HTMLInputElement} */ (t).type,
          )))
    if (typing || (t instanceof HTMLElement && t.tagName === 'SELECT')) return
    const mod = ev.ctrlKey || ev.metaKey
    // the inspector's controls keep their keys (Space on a checkbox, arrows), but undo/redo/save work there too
    if (t instanceof HTMLElement && t.closest('.insp') && !(mod && 'zZyYsS'.includes(ev.key))) return
    const k = ev.key
    if (ev.code === 'KeyE' && !mod && !ev.altKey) {
      if (ev.repeat) return done(ev)
      done(ev)
      // E edits the scene as it is now, Shift+E as it starts
      return host.toggle(ev.shiftKey)
    }
    if (!state.active) return
    if (mod && (k === 'z' || k === 'Z')) return done(ev, ev.shiftKey ? redo() : undo())
    if (mod && (k === 'y' || k === 'Y')) return done(ev, redo())
    if (mod && (k === 's' || k === 'S')) return done(ev, save())
    if (mod && (k === 'd' || k === 'D')) return done(ev, duplicate())
    if (mod && (k === 'g' || k === 'G')) return done(ev, ev.shiftKey ? ungroup() : group())
    if (mod && (k === 'a' || k === 'A')) return done(ev, select(state.history.doc.bodies.map((b) => b.id)))
    if (mod) return
    if (ev.code === 'Space' && !(t instanceof HTMLButtonElement))
      return done(ev, state.playing ? stop() : play())
    if (state.playing) return
    if (k === 'Escape') {
      if (draft.length > 0 || jointFirst || gesture) cancelGesture()
      else if (state.tool !== 'select') setTool('select')
      else select([])
      return done(ev)
    }
    if (k === 'Enter' && draft.length > 0) return done(ev, finishOutline(false))
    if ((k === 'Delete' || k === 'Backspace') && draft.length > 0) return done(ev, draft.pop())
    if (k === 'Delete' || k === 'Backspace') return done(ev, removeSelection())
    if (k === 'Tab' && t === canvas && state.history.doc.bodies.length + state.history.doc.joints.length > 0)
      return done(ev, cycle(ev.shiftKey ? -1 : 1))
    if (k.startsWith('Arrow') && selectedBodies().length > 0 && (t === canvas || t === document.body)) {
      const step = (ev.altKey ? 0.01 : state.grid > 0 ? state.grid : 0.1) * (ev.shiftKey ? 10 : 1)
      const dx = k === 'ArrowLeft' ? -step : k === 'ArrowRight' ? step : 0,
        dy = k === 'ArrowUp' ? -step : k === 'ArrowDown' ? step : 0
      return done(ev, tryApply(moveEdit(state.history.doc, selectedBodies(), dx, dy), 'Nudge'))
    }
    if ((k === '[' || k === ']') && selectedBodies().length === 1) {
      const x = extentOf(selectedBodies()[0])
      if (x)
        tryApply(
          rotateEdit(state.history.doc, selectedBodies(), x.cx, x.cy, (k === ']' ? 1 : -1) * ANGLE_STEP),
          'Rotate',
        )
      return done(ev)
    }
    if ((k === '+' || k === '=' || k === '-') && selectedBodies().length === 1)
      return done(ev, scaleSelected(k === '-' ? 1 / 1.1 : 1.1))
    const toolKey = /** @type {Record<string, string>} */ ({
      v: 'select',
      c: 'circle',
      b: 'box',
      k: 'capsule',
      p: 'polygon',
      o: 'concave',
      h: 'chain',
      j: 'joint',
    })[k.toLowerCase()]
    if (toolKey) return done(ev, setTool(toolKey))
    // the gallery's R (reset) and F (fit) keep working; '.' (step) does not apply while editing
    if (ev.code === 'KeyR' || ev.code === 'Period') done(ev)
  }

  /** @param {number} f */
  function scaleSelected(f) {
    const id = selectedBodies()[0]
    const body = state.history.doc.bodies.find((b) => b.id === id)
    const x = extentOf(id)
    if (!body || !x) return
    const changes = resizeChanges(body, f, f, ...centreInFrame(body, x))
    if (changes) tryApply({ op: 'setBody', id, changes }, 'Resize')
  }

  /** Tab through the bodies and joints (the keyboard's way to each one's handles and fields). @param {number} dir */
  function cycle(dir) {
    const items = [...state.history.doc.bodies, ...state.history.doc.joints]
    const i = items.findIndex((b) => b.id === state.selection[0])
    const j = i < 0 ? (dir > 0 ? 0 : items.length - 1) : i + dir
    // past the last item (or before the first) the keyboard leaves the canvas: no trap
    if (j < 0 || j >= items.length) {
      select([])
      return false
    }
    select([items[j].id])
    return true
  }

  /** @param {KeyboardEvent} ev @param {unknown} [_] */
  function done(ev, _) {
    ev.preventDefault()
    ev.stopImmediatePropagation()
  }

  /** @param {DragEvent} ev */
  function onDrop(ev) {
    if (!state.active) return
    ev.preventDefault()
    const file = ev.dataTransfer?.files?.[0]
    if (file) openFile(file)
  }
  /** @param {DragEvent} ev */
  const onDragOver = (ev) => {
    if (state.active) ev.preventDefault()
  }

  canvas.addEventListener('pointerdown', onDown)
  canvas.addEventListener('pointermove', onMove)
  canvas.addEventListener('pointerup', onUp)
  canvas.addEventListener('pointercancel', onUp)
  canvas.addEventListener('dragover', onDragOver)
  canvas.addEventListener('drop', onDrop)
  canvas.addEventListener('dblclick', () => {
    if (state.active && draft.length >= 2) finishOutline(false)
  })
  window.addEventListener('keydown', onKey)
  window.addEventListener('keyup', (ev) => {
    state.alt = ev.altKey
  })

  return {
    state,
    /** is the editor taking single pointer presses (editing, not playing)? */
    editing: () => state.active && !state.playing,
    /**
     * Enter Edit mode with a document.
     * @param {SceneDocument} doc @param {string} source
     */
    enter(doc, source) {
      state.active = true
      o.bar.hidden = false
      o.panel.hidden = false
      document.body.classList.add('editing')
      load(doc, source)
    },
    exit() {
      state.active = false
      state.playing = false
      cancelGesture()
      overlay.clear()
      overlay.removeFromParent()
      o.bar.hidden = true
      o.panel.hidden = true
      document.body.classList.remove('editing')
    },
    /**
     * The region the level's bodies cover (world m), for fitting the view; undefined when empty.
     * @returns {{ minX: number, minY: number, maxX: number, maxY: number } | undefined}
     */
    bounds() {
      const world = state.world
      if (!world) return undefined
      let minX = Number.POSITIVE_INFINITY,
        minY = Number.POSITIVE_INFINITY,
        maxX = Number.NEGATIVE_INFINITY,
        maxY = Number.NEGATIVE_INFINITY
      for (const e of state.byEntity.keys()) {
        if (!state.history.doc.bodies.some((b) => state.ids.get(b.id) === e)) continue
        const x = bodyExtent(world, e)
        const r = Math.hypot(Math.max(-x.minX, x.maxX), Math.max(-x.minY, x.maxY))
        minX = Math.min(minX, x.cx - r)
        minY = Math.min(minY, x.cy - r)
        maxX = Math.max(maxX, x.cx + r)
        maxY = Math.max(maxY, x.cy + r)
      }
      if (!Number.isFinite(minX)) return undefined
      // room around the level to build in
      const pad = Math.max(2, 0.15 * Math.max(maxX - minX, maxY - minY))
      return { minX: minX - pad, minY: minY - pad, maxX: maxX + pad, maxY: maxY + pad }
    },
    play,
    stop,
    undo,
    redo,
    /** @param {DocumentEdit} edit */
    apply,
    openText,
    /** The overlay, drawn once per frame after the world (src/app/main.js's ticker). */
    frame() {
      if (!state.active) return
      if (pending && gesture) {
        // preview the drag: the document with the edit, built (refused values keep the last preview)
        try {
          rebuild(applyEdit(state.history.doc, pending).doc)
        } catch {
          /* an intermediate shape the library refuses: keep the last good preview */
        }
      }
      if (state.playing || !state.world) {
        overlay.clear()
        return
      }
      /** @type {Extent[]} */
      const selected = []
      /** @type {{ a: [number, number], b: [number, number] }[]} */
      const joints = []
      for (const id of state.selection) {
        const e = state.ids.get(id)
        if (e === undefined) continue
        if (state.history.doc.bodies.some((b) => b.id === id)) selected.push(bodyExtent(state.world, e))
        else joints.push(jointAnchors(state.world, e))
      }
      if (jointFirst) {
        const p = jointFirst.p
        joints.push({ a: [p.x, p.y], b: cursor ?? [p.x, p.y] })
      }
      drawOverlay(overlay, cam, {
        selected,
        joints,
        handles: selected.length === 1 && joints.length === 0 && gesture?.kind !== 'move',
        box,
        draft,
        draftClosed: state.tool !== 'chain',
        cursor: state.tool === 'select' ? null : cursor,
        grid: snapping() ? state.grid : 0,
        handlePx: handlePx(),
        minPx: minHandlePx(),
      })
    },
  }
}

/** @param {SceneDocument} doc @param {string} id */
function has(doc, id) {
  return doc.bodies.some((b) => b.id === id) || doc.joints.some((j) => j.id === id)
}

/** @param {unknown} err */
function message(err) {
  return err instanceof Error ? err.message : String(err)
}

/**
 * A new level: a static ground to build on.
 * @returns {SceneDocument}
 */
export function emptyDoc() {
  return {
    format: 'bitphys-scene',
    version: 1,
    settings: {},
    bodies: [{ id: 'ground', shape: 'box', type: 'static', x: 0, y: 5, width: 20, height: 0.5 }],
    joints: [],
    properties: { title: 'New level' },
  }
}

/**
 * Offer text as a file download.
 * @param {string} name @param {string} text @param {string} type
 */
function download(name, text, type) {
  const url = URL.createObjectURL(new Blob([text], { type }))
  const a = document.createElement('a')
  a.href = url
  a.download = name
  document.body.appendChild(a)
  a.click()
  a.remove()
  setTimeout(() => URL.revokeObjectURL(url), 1000)
}
