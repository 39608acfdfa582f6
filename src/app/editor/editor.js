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
import { rigidBodySystems } from '../../../systems/index.js'
import { teleport } from '../../control.js'
import {
  deleteEdit,
  duplicateEdit,
  groupEdit,
  replaceEdit,
  moveEdit,
  resizeChanges,
  rotateEdit,
  ungroupEdit,
} from './geometry.js'
import { bodyExtent, drawOverlay, jointAnchors } from './overlay.js'
import { createInspector } from './inspector.js'
import { ANGLE_STEP, createGestures, createUi } from './gestures.js'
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
  /** @type {import('./gestures.js').EditorState} */
  const state = {
    active: false,
    playing: false,
    history: createHistory(emptyDoc()),
    selection: [],
    tool: 'select',
    jointKind: 'revolute',
    bodyType: 'dynamic',
    grid: 0.25,
    snapOn: true,
    alt: false,
    world: null,
    ids: new Map(),
    edits: 0,
    source: '',
  }
  /** what a gesture in progress shows (shared with src/app/editor/gestures.js) */
  const ui = createUi()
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
    fresh: () => {
      // one edit like any other: Undo brings the old level back
      if (tryApply(replaceEdit(state.history.doc, emptyDoc()), 'New')) state.source = 'new'
    },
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
    const ids =
      /** @type {{ ids: Record<string, number> } | undefined} */ (world?.resources.document)?.ids ?? {}
    for (const [id, e] of Object.entries(ids)) {
      state.ids.set(id, e)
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
    autosave(doc)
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
    ui.gesture = null
    ui.pending = null
    ui.draft = []
    ui.jointFirst = null
    ui.box = null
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
      // opening is one edit too: Undo returns to the level that was open
      state.history.apply(replaceEdit(state.history.doc, doc))
      state.edits++
      state.selection = []
      state.source = name
      afterChange()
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

  /** the pending edit last previewed (a frame without pointer motion previews nothing new) */
  /** @type {DocumentEdit | null} */
  let previewed = null

  /**
   * Preview an edit that only moves and turns bodies by teleporting them in the world built from
   * the document as it was before the gesture; false when the edit is another kind.
   * @param {DocumentEdit} edit
   * @returns {boolean}
   */
  function teleportPreview(edit) {
    const world = state.world
    if (!world || edit.op !== 'batch') return false
    const sets = edit.edits.filter((e) => e.op === 'setBody')
    for (const e of sets) {
      if (e.op !== 'setBody') return false
      for (const k of Object.keys(e.changes)) if (k !== 'x' && k !== 'y' && k !== 'angle') return false
    }
    const bodies = new Map(state.history.doc.bodies.map((b) => [b.id, b]))
    for (const e of sets) {
      if (e.op !== 'setBody') continue
      const b = bodies.get(e.id)
      const ent = state.ids.get(e.id)
      if (!b || ent === undefined) continue
      const pose = { x: Number(b.x ?? 0), y: Number(b.y ?? 0), angle: Number(b.angle ?? 0), ...e.changes }
      teleport(world, ent, /** @type {{ x: number, y: number, angle: number }} */ (pose))
    }
    return true
  }

  const gestures = createGestures({ state, ui, cam, canvas, host, select, tryApply, rebuild, selectedBodies })
  const { onDown, onMove, onUp, finishOutline, extentOf, centreInFrame, snapping, handlePx, minHandlePx } =
    gestures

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
      if (ui.draft.length > 0 || ui.jointFirst || ui.gesture) cancelGesture()
      else if (state.tool !== 'select') setTool('select')
      else select([])
      return done(ev)
    }
    if (k === 'Enter' && ui.draft.length > 0) return done(ev, finishOutline(false))
    if ((k === 'Delete' || k === 'Backspace') && ui.draft.length > 0) return done(ev, ui.draft.pop())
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
    if (state.active && ui.draft.length >= 2) finishOutline(false)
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
      for (const b of state.history.doc.bodies) {
        const e = state.ids.get(b.id)
        if (e === undefined) continue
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
      if (ui.pending && ui.gesture && ui.pending !== previewed) {
        previewed = ui.pending
        // preview the drag: a move or turn places the bodies where the edit puts them (teleport,
        // no rebuild: a level of a thousand bodies drags at the frame rate); a resize or an anchor
        // builds the edited document (a value the library refuses keeps the last good preview)
        if (!teleportPreview(ui.pending))
          try {
            rebuild(applyEdit(state.history.doc, ui.pending).doc)
          } catch {
            /* an intermediate shape the library refuses */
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
      if (ui.jointFirst) {
        const p = ui.jointFirst.p
        joints.push({ a: [p.x, p.y], b: ui.cursor ?? [p.x, p.y] })
      }
      drawOverlay(overlay, cam, {
        selected,
        joints,
        handles: selected.length === 1 && joints.length === 0 && ui.gesture?.kind !== 'move',
        box: ui.box,
        draft: ui.draft,
        draftClosed: state.tool !== 'chain',
        cursor: state.tool === 'select' ? null : ui.cursor,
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

/** where the level being edited is kept between visits (this browser only) */
const AUTOSAVE_KEY = 'bitphys.editor.level'

/**
 * Keep the level in the browser's storage, so a reload or a visit to another scene does not
 * lose it (#/editor opens it again). Storage may be full or off: the editor works without it.
 * @param {SceneDocument} doc
 */
function autosave(doc) {
  try {
    localStorage.setItem(AUTOSAVE_KEY, serializeDocument(doc))
  } catch {
    /* no storage: nothing kept */
  }
}

/**
 * The level kept by autosave, if there is one that still loads.
 * @returns {SceneDocument | null}
 */
export function restoreLevel() {
  try {
    const text = localStorage.getItem(AUTOSAVE_KEY)
    return text === null ? null : parseDocument(text)
  } catch {
    return null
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
