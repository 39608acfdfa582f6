/**
 * Pointer, wheel and keyboard → world.input and the camera.
 *
 * Every pointer event writes world.input.pointerX/pointerY (world metres, through the camera),
 * pointerPx/pointerPy (CSS px on the canvas) and pointerDown. A primary press over a draggable
 * body (src/app/pick.js) sets world.input.dragTarget to it; release sets 0. The physics side
 * (the pointer-joint system dragPointer, or a scene's own input system) reads that and moves
 * the body; the app never moves bodies itself. A press on empty space, or with the middle
 * button, pans the camera (unless the scene takes the pointer, see InputTarget.scenePointer);
 * the wheel and a two-finger pinch zoom it.
 *
 * The keyboard keeps world.input.keys (a Set of KeyboardEvent.code) current for scenes that
 * steer with arrows/WASD, and runs the gallery shortcuts (Space, '.', R, F) whatever has the
 * focus, except while the user types in a text field (see shortcutFor). A scene that claims
 * keys (defineScene({ claimKeys: ['Space', 'KeyR'] })) gets them in world.input instead of the
 * shortcut. Every key press and primary pointer press is also added to world.input.taps, so a
 * tap shorter than a step still reaches the scene's actions (src/actions.js).
 */
import { pickBody } from './pick.js'
import { panCamera, toWorldX, toWorldY, wheelZoomFactor, zoomCameraAt } from '../render/camera.js'

/** pick tolerance, CSS px (mouse / touch) */
const PICK_PX_MOUSE = 6
const PICK_PX_TOUCH = 14
/** keys whose default (page scroll) is prevented when the canvas area has them */
const STEERING = new Set(['ArrowUp', 'ArrowDown', 'ArrowLeft', 'ArrowRight', 'Space'])

/**
 * @typedef {object} InputTarget
 * @property {() => any} world       the current world (it changes when a scene reloads)
 * @property {import('../render/camera.js').Camera} camera
 * @property {{ pause: () => void, step: () => void, reset: () => void, fit: () => void }} actions
 * @property {() => boolean} scenePointer  the scene takes the pointer (joystick, held rope end):
 *   a primary press on empty space then does not pan (middle button, wheel and pinch still do)
 * @property {() => readonly string[] | undefined} [claims]  the keys the current scene claims
 * @property {() => boolean} [editing]  the scene editor has the canvas (src/app/editor/editor.js):
 *   single primary presses are its own (select, move, draw), the middle and right buttons pan,
 *   and two fingers pan and zoom
 */

/** input types that take typed text (the shortcuts pause while one has the keyboard) */
const TEXT_INPUTS = new Set(['text', 'number', 'search', 'email', 'url', 'tel', 'password', ''])

/**
 * Is the user typing into this element (a text field, a text area, an editable element)? Then
 * every key belongs to it; typing ends on Enter, Escape or blur.
 * @param {EventTarget | null} t
 * @returns {boolean}
 */
export function isTyping(t) {
  // duck-typed (tagName, type), so the rules also run headless in the unit tests
  const el = /** @type {HTMLInputElement | null} */ (t && typeof t === 'object' && 'tagName' in t ? t : null)
  if (el === null) return false
  if (el.isContentEditable || el.tagName === 'TEXTAREA') return true
  return el.tagName === 'INPUT' && TEXT_INPUTS.has(el.type)
}

/**
 * Does Space (or Enter) activate this element (a button, a checkbox, a select, a link)? Then a
 * keyboard user who tabbed to it gets the control's action, not the pause.
 * @param {EventTarget | null} t
 * @returns {boolean}
 */
export function activatesOnSpace(t) {
  if (!(t && typeof t === 'object' && 'tagName' in t)) return false
  const tag = t.tagName
  return tag === 'BUTTON' || tag === 'SELECT' || tag === 'A' || (tag === 'INPUT' && !isTyping(t))
}

/**
 * Which gallery shortcut a key runs, given what has the keyboard; null when the key belongs to
 * the focused control. Pure, so the focus rules are unit-tested.
 * @param {{ code: string, key: string, target: EventTarget | null }} ev
 * @param {boolean} inPanel the target is inside the control panel (its sliders take the arrows)
 * @param {readonly string[]} [claimed] codes the scene claims (scene.claimKeys): they steer the
 *   scene instead of running a shortcut, unless a focused control takes them (typing, Space on a
 *   button)
 * @returns {'pause' | 'step' | 'reset' | 'fit' | 'steer' | null}
 */
export function shortcutFor(ev, inPanel, claimed) {
  if (isTyping(ev.target)) return null
  if (claimed?.includes(ev.code)) {
    if (ev.code === 'Space' && activatesOnSpace(ev.target)) return null
    return inPanel && STEERING.has(ev.code) ? null : 'steer'
  }
  if (ev.code === 'Space') return activatesOnSpace(ev.target) ? null : 'pause'
  if (ev.code === 'Period' || ev.key === '.') return 'step'
  if (ev.code === 'KeyR') return 'reset'
  if (ev.code === 'KeyF') return 'fit'
  if (STEERING.has(ev.code)) return inPanel ? null : 'steer'
  return 'steer'
}

/**
 * Attach the handlers; returns a function that removes them.
 * @param {HTMLCanvasElement} canvas
 * @param {InputTarget} target
 * @returns {() => void}
 */
export function attachInput(canvas, target) {
  const cam = target.camera
  /** active pointers: id → last CSS px position */
  const pointers = new Map()
  /** 'none' | 'drag' (a body) | 'scene' (the scene's own pointer use) | 'pan' | 'pinch' */
  let mode = 'none'
  let pinchDist = 0,
    pinchX = 0,
    pinchY = 0

  /** @param {PointerEvent | WheelEvent} ev */
  const local = (ev) => {
    const r = canvas.getBoundingClientRect()
    return { x: ev.clientX - r.left, y: ev.clientY - r.top }
  }
  /** @param {number} x @param {number} y @param {boolean} down */
  const writePointer = (x, y, down) => {
    const input = target.world()?.input
    if (!input) return
    input.pointerPx = x
    input.pointerPy = y
    input.pointerX = toWorldX(cam, x)
    input.pointerY = toWorldY(cam, y)
    input.pointerDown = down
  }
  const pinchState = () => {
    const [a, b] = [...pointers.values()]
    pinchDist = Math.hypot(a.x - b.x, a.y - b.y)
    pinchX = (a.x + b.x) / 2
    pinchY = (a.y + b.y) / 2
  }

  /** @param {PointerEvent} ev */
  const onDown = (ev) => {
    const p = local(ev)
    pointers.set(ev.pointerId, p)
    canvas.setPointerCapture?.(ev.pointerId)
    const world = target.world()
    if (pointers.size === 2) {
      // a second finger turns whatever the first was doing into a pinch
      mode = 'pinch'
      if (world) world.input.dragTarget = 0
      pinchState()
      writePointer(p.x, p.y, true)
      return
    }
    if (pointers.size > 2) return
    writePointer(p.x, p.y, true)
    const editing = target.editing?.() ?? false
    if (ev.button === 1 || (editing && ev.button === 2)) {
      mode = 'pan'
      ev.preventDefault()
      return
    }
    if (ev.button !== 0) return
    if (editing) {
      mode = 'none'
      return
    }
    if (world) world.input.taps.add('pointer')
    const tol = (ev.pointerType === 'touch' ? PICK_PX_TOUCH : PICK_PX_MOUSE) / cam.scale
    const hit = world ? pickBody(world, world.input.pointerX, world.input.pointerY, tol) : 0
    if (hit !== 0) {
      mode = 'drag'
      world.input.dragTarget = hit
    } else {
      mode = target.scenePointer() ? 'scene' : 'pan'
    }
  }

  /** @param {PointerEvent} ev */
  const onMove = (ev) => {
    const p = local(ev)
    const prev = pointers.get(ev.pointerId)
    if (prev) pointers.set(ev.pointerId, p)
    if (mode === 'pinch' && pointers.size >= 2) {
      const d0 = pinchDist,
        x0 = pinchX,
        y0 = pinchY
      pinchState()
      panCamera(cam, pinchX - x0, pinchY - y0)
      if (d0 > 0) zoomCameraAt(cam, pinchDist / d0, pinchX, pinchY)
    } else if (mode === 'pan' && prev) {
      panCamera(cam, p.x - prev.x, p.y - prev.y)
    }
    writePointer(p.x, p.y, pointers.size > 0)
  }

  /** @param {PointerEvent} ev */
  const onUp = (ev) => {
    const p = local(ev)
    pointers.delete(ev.pointerId)
    if (canvas.hasPointerCapture?.(ev.pointerId)) canvas.releasePointerCapture(ev.pointerId)
    if (pointers.size === 1 && mode === 'pinch') {
      mode = 'pan'
      return
    }
    if (pointers.size > 0) return
    mode = 'none'
    writePointer(p.x, p.y, false)
    const world = target.world()
    if (world) world.input.dragTarget = 0
  }

  /** @param {WheelEvent} ev */
  const onWheel = (ev) => {
    ev.preventDefault()
    const p = local(ev)
    zoomCameraAt(cam, wheelZoomFactor(ev.deltaY, ev.deltaMode), p.x, p.y)
    writePointer(p.x, p.y, pointers.size > 0)
  }

  /** @param {KeyboardEvent} ev */
  const onKeyDown = (ev) => {
    if (ev.ctrlKey || ev.metaKey || ev.altKey) return
    const t = ev.target
    if (isTyping(t)) {
      // Enter or Escape ends typing in a field (the field commits on blur): the shortcuts are back
      if ((ev.key === 'Enter' || ev.key === 'Escape') && t instanceof HTMLElement) t.blur()
      return
    }
    const inPanel = t instanceof HTMLElement && t.closest('#panel') !== null
    const action = shortcutFor(ev, inPanel, target.claims?.())
    if (action === null) return
    const input = target.world()?.input
    input?.keys.add(ev.code)
    if (!ev.repeat) input?.taps.add(ev.code)
    if (STEERING.has(ev.code)) ev.preventDefault()
    if (ev.repeat) return
    if (action === 'pause') target.actions.pause()
    else if (action === 'step') target.actions.step()
    else if (action === 'reset') target.actions.reset()
    else if (action === 'fit') target.actions.fit()
  }
  /** @param {KeyboardEvent} ev */
  const onKeyUp = (ev) => {
    target.world()?.input.keys.delete(ev.code)
  }
  const onBlur = () => {
    target.world()?.input.keys.clear()
  }
  /** @param {Event} ev */
  const noMenu = (ev) => ev.preventDefault()

  canvas.addEventListener('pointerdown', onDown)
  canvas.addEventListener('pointermove', onMove)
  canvas.addEventListener('pointerup', onUp)
  canvas.addEventListener('pointercancel', onUp)
  canvas.addEventListener('wheel', onWheel, { passive: false })
  canvas.addEventListener('contextmenu', noMenu)
  window.addEventListener('keydown', onKeyDown)
  window.addEventListener('keyup', onKeyUp)
  window.addEventListener('blur', onBlur)
  return () => {
    canvas.removeEventListener('pointerdown', onDown)
    canvas.removeEventListener('pointermove', onMove)
    canvas.removeEventListener('pointerup', onUp)
    canvas.removeEventListener('pointercancel', onUp)
    canvas.removeEventListener('wheel', onWheel)
    canvas.removeEventListener('contextmenu', noMenu)
    window.removeEventListener('keydown', onKeyDown)
    window.removeEventListener('keyup', onKeyUp)
    window.removeEventListener('blur', onBlur)
  }
}
