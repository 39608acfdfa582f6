/**
 * The scene gallery (browser entry, loaded by index.html).
 *
 * One PixiJS Application for the page; a scene is fetched on demand through the registry's
 * dynamic import() (its own chunk) and loaded with the app's render, debug and audio systems as
 * extraSystems, so scenes and headless runs never touch PixiJS. The Pixi ticker drives the
 * fixed-step loop (src/loop.js) and then the Render phase with the loop's alpha.
 *
 * Routes: #/<scene-id> (shareable; the back button works); #/ is the landing page of scene cards
 * (src/app/landing.js: grouped, searchable; src/app/entry.js shows it before this module loads);
 * an unknown id opens the first scene with a notice.
 * For tests: window.__bitphys = { world, loop, app, sceneId, frames, ready, camera, plots, editor, ... }.
 *
 * Edit mode (E or the toolbar's Edit; #/editor opens a new level): the scene editor
 * (src/app/editor/editor.js) takes the canvas, with the scene captured as a document.
 *
 * The camera frames the scene's declared view region (src/scene.js sceneView) on load, on
 * resize (until the user pans or zooms), on R and on fit-view (F or the toolbar), leaving out the
 * part of the canvas the panel, the HUD and the toolbar cover.
 */
import { Application } from 'pixi.js'
import { SCENES, getScene } from '../../scenes/index.js'
import { createLoop } from '../loop.js'
import { renderFrame } from '../pipeline.js'
import { applyMinSubsteps, loadScene, sceneView, unloadScene } from '../scene.js'
import { loadSceneAssets } from '../render/assets.js'
import { createRenderBodies } from '../render/render-bodies.js'
import { createRenderGrid } from '../render/render-grid.js'
import { createRenderDebug } from '../render/render-debug.js'
import { createAudioState, createPlayContactSounds, setMuted } from '../render/play-contact-sounds.js'
import { createCamera, fitCamera, resizeCamera, toScreenX, toScreenY } from '../render/camera.js'
import { createGameCamera } from './game-camera.js'
import { createHud } from './hud.js'
import { attachInput, isTyping } from './input.js'
import { createPanel } from './panel.js'
import { cleanParam, paramsFromHash } from './params.js'
import { createPlots } from './plots.js'
import { createProfiler } from './profiler.js'
import { hashForScene, resolveRoute, sceneIdFromHash } from './router.js'
import { setupLanding } from './landing.js'
import { createTouchPad } from './touch-pad.js'
import { collapseWhenNarrow, scaleBarOffset, watchOverlays } from './layout.js'
import { createEditor, emptyDoc, restoreLevel } from './editor/editor.js'
import { captureScene } from './editor/capture.js'
import { runsInWorker, startInWorker, workerFlags } from './worker-mode.js'

/**
 * Does the scene take the pointer itself (a virtual joystick, a held rope end)? Then a press on
 * empty space must not pan the camera. A system says so with `provides: ['pointer']`.
 * @param {import('../world.js').PhysicsWorld} world
 * @returns {boolean}
 */
function takesPointer(world) {
  for (const s of world.pipeline?.systems ?? []) {
    if (s.provides.includes('pointer')) return true
  }
  return false
}

/** canvas background; the e2e test counts pixels that differ from it */
const BACKGROUND = 0x15181d

const el = (/** @type {string} */ id) => /** @type {HTMLElement} */ (document.getElementById(id))
const host = el('canvas-host')
const hudEl = el('hud')
const panelEl = el('panel')
const navEl = el('scene-list')
const titleEl = el('scene-title')
const descEl = el('scene-description')
const hintEl = el('scene-hint')
const noticeEl = el('notice')
const legendEl = el('legend')
const plotsEl = el('plots')
const sourceEl = el('source')
const toolbarEl = el('toolbar')
const pauseBtn = el('tb-pause')
const editorBarEl = el('editor-bar')
const inspectorEl = el('inspector')
/** phones and narrow windows: the panel starts collapsed, the sidebar is a drawer */
const narrow = window.matchMedia('(max-width: 700px)')

/** the scene files' sources, fetched only when "view source" is opened (Vite: own chunks) */
const SOURCES = import.meta.glob('../../scenes/**/*.js', { query: '?raw', import: 'default' })

// scene picker (grouped plain links) and the landing page's cards and search (src/app/landing.js),
// built before the renderer starts, so the sidebar does not shift once the canvas is up
setupLanding()

/**
 * Is WebGL drawn in software here (SwiftShader, llvmpipe: no GPU, as in a VM or headless)? Then
 * multisampling is paid for in every frame on the CPU (about a quarter of the frame time of the
 * scenes measured in headless Chromium), so the canvas is drawn without it.
 * @returns {boolean}
 */
function softwareWebGL() {
  try {
    const gl = document.createElement('canvas').getContext('webgl')
    const info = gl?.getExtension('WEBGL_debug_renderer_info')
    const name = gl && info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : ''
    gl?.getExtension('WEBGL_lose_context')?.loseContext()
    return /swiftshader|llvmpipe|softpipe|software/i.test(name)
  } catch {
    return false
  }
}

const app = new Application()
await app.init({
  resizeTo: host,
  background: BACKGROUND,
  antialias: !softwareWebGL(),
  resolution: window.devicePixelRatio || 1,
  autoDensity: true,
  preference: 'webgl',
})
app.canvas.setAttribute('aria-label', 'simulation canvas')
app.canvas.tabIndex = 0
host.appendChild(app.canvas)

const camera = createCamera(host.clientWidth, host.clientHeight)
const flags = { aabbs: false, contacts: false, velocities: false, sleeping: false }
/** @type {import('../render/render-bodies.js').RenderView} */
const view = { stage: app.stage, renderer: app.renderer, camera, flags }
const audio = createAudioState()
/** a game scene's own camera (its `camera` hook: follow the player, frame the tower) */
const gameCamera = createGameCamera(view, () => insets())
const extraSystems = [
  createRenderGrid(view),
  createRenderBodies(view),
  createRenderDebug(view),
  createPlayContactSounds(audio),
]

/** Panel model: survives reloads of the same scene (params, substeps) and is reset per scene. */
const model = {
  sim: {
    paused: false,
    timeScale: 1,
    substeps: 4,
    integrator: 'semi-implicit',
    muted: true,
    profiler: false,
    /** Worker mode: the scene steps in a worker, this thread draws (src/app/worker-mode.js) */
    worker: false,
  },
  /** @type {Record<string, any>} */
  params: {},
  flags,
}

/** Live state, also the test hook. */
const T = {
  app,
  camera,
  /** @type {any} */
  world: null,
  /** @type {ReturnType<typeof createLoop> | null} */
  loop: null,
  /** @type {import('../scene.js').Scene | null} */
  scene: null,
  sceneId: '',
  /** the scene uses the pointer itself: presses on empty space do not pan */
  scenePointer: false,
  frames: 0,
  ready: false,
  /** @type {string | null} */
  error: null,
  audio,
  flags,
  /** @type {import('./plots.js').LivePlots | null} */
  plots: null,
  /** the landing page is shown */
  landing: false,
  /** thumbnails drawn on the landing page */
  thumbnails: /** @type {number} */ (/** @type {any} */ (window).__bitphys?.thumbnails ?? 0),
  /** @type {any} the scene editor (src/app/editor/editor.js) */
  editor: null,
  /** Worker mode's state: on, poses on shared memory (tests read it) */
  worker: { on: false, shared: false },
  /** wall ms of the frame callback on this thread, the last frames' (at most 240) */
  frameMs: /** @type {number[]} */ ([]),
  /** world metres → canvas CSS px (tests aim the pointer with it) */
  toScreen: (/** @type {number} */ x, /** @type {number} */ y) => [
    toScreenX(camera, x),
    toScreenY(camera, y),
  ],
}
Object.assign(window, { __bitphys: T })

const hud = createHud(hudEl, el('metrics'))
const profiler = createProfiler(el('stage'))
/** @type {ReturnType<typeof createPanel> | null} */
let panel = null
/** bumps on every navigation, so a slow import() cannot overwrite a newer one */
let generation = 0

/**
 * The parts of the canvas that overlays cover, for fitting the scene beside them: the panel on
 * the right (on wide screens, when expanded), the HUD on the top left, the toolbar at the bottom.
 * @returns {import('../render/camera.js').Insets}
 */
function insets() {
  const host_ = host.getBoundingClientRect()
  const bottom = host_.bottom - toolbarEl.getBoundingClientRect().top + 6
  const panel = panelEl.getBoundingClientRect()
  const hudBox = hudEl.getBoundingClientRect()
  const wide = host.clientWidth >= 900
  if (editor?.state.active) {
    const bar = editorBarEl.getBoundingClientRect()
    const insp = inspectorEl.getBoundingClientRect()
    const phone = host.clientWidth < 700
    return {
      right: phone ? 0 : insp.width + 16,
      top: bar.bottom - host_.top + 6,
      bottom: phone ? host_.bottom - insp.top + 6 : bottom,
    }
  }
  return {
    right: wide ? panel.width + 16 : 0,
    // on narrow screens the collapsed panel and the HUD sit in a strip along the top
    top: wide ? 0 : Math.max(panel.bottom, hudBox.bottom) - host_.top + 6,
    bottom,
  }
}

/** Frame the scene's view region (load, R, F, the toolbar, a resize before any pan). */
function fitView() {
  if (editor?.state.active) {
    fitCamera(camera, editor.bounds(), host.clientWidth, host.clientHeight, 0.03, insets())
    return
  }
  const region = T.scene ? sceneView(T.scene, T.world?.params ?? undefined) : undefined
  const ins = insets()
  fitCamera(camera, region, host.clientWidth, host.clientHeight, 0.03, ins)
  gameCamera.setInsets(ins)
}

/**
 * @param {string} msg '' hides the notice
 * @param {'error' | 'info'} [kind]
 */
function notice(msg, kind = 'error') {
  noticeEl.textContent = msg
  noticeEl.hidden = msg === ''
  noticeEl.className = kind === 'info' ? 'info' : ''
}

/**
 * An error's message without the scene prefix the notice already has ("scene 'circles': …").
 * @param {unknown} err @param {string} id
 * @returns {string}
 */
function errorText(err, id) {
  const msg = String(/** @type {any} */ (err)?.message ?? err)
  const prefix = `scene '${id}': `
  return msg.startsWith(prefix) ? msg.slice(prefix.length) : msg
}

/** parameters the current scene last loaded with, to fall back to when new ones fail */
/** @type {Record<string, any> | null} */
let lastGood = null

/**
 * (Re)load the current scene with the panel's params and settings, keeping pause and speed.
 * @param {import('../scene.js').Scene} scene
 */
function start(scene) {
  disposeLoop()
  if (T.world) unloadScene(T.world)
  T.world = null
  T.loop = null
  /** @type {Record<string, any>} */
  const settings = { substeps: model.sim.substeps }
  if (model.sim.profiler) settings.profile = true
  if (scene.settings?.integrator !== undefined) settings.integrator = model.sim.integrator
  T.worker = { on: false, shared: false }
  T.frameMs.length = 0
  if (model.sim.worker && runsInWorker(scene.id)) {
    startWorker(scene, settings)
    return
  }
  try {
    const world = loadScene(scene, { params: { ...model.params }, settings, extraSystems })
    // a scene with a stability floor (stiff springs) runs at least that many substeps
    const raised = applyMinSubsteps(world) > model.sim.substeps
    const loop = createLoop(world)
    loop.paused = model.sim.paused
    loop.timeScale = model.sim.timeScale
    T.world = world
    T.loop = loop
    T.scenePointer = takesPointer(world)
    T.error = null
    lastGood = { ...model.params }
    // the HUD's lines now, not on the first frame: the fit reads the HUD's height (phone insets)
    hud.refresh(performance.now(), world, loop)
    const notes = [...world.warnings]
    if (raised) notes.push(`substeps raised to ${world.settings.substeps} so that this scene stays stable`)
    notice(notes.join(' · '), 'info')
    T.plots?.dispose()
    T.plots = createPlots(plotsEl, scene)
  } catch (err) {
    T.error = errorText(err, scene.id)
    console.error(err)
    const failed = { ...model.params }
    if (lastGood && JSON.stringify(lastGood) !== JSON.stringify(failed)) {
      // keep the scene running: back to the parameters that last worked, and say what failed
      model.params = { ...lastGood }
      panel?.refresh()
      start(scene)
      notice(
        `Could not load '${scene.id}' with these parameters: ${errorText(err, scene.id)}. Back to the previous values.`,
      )
      return
    }
    notice(`Could not load '${scene.id}': ${T.error}`)
    hud.message(`stopped: '${scene.id}' did not load\nsee the notice below`)
  }
}

/** End Worker mode's worker with its loop (an in-thread loop holds nothing to end). */
function disposeLoop() {
  const loop = /** @type {any} */ (T.loop)
  loop?.dispose?.()
}

/**
 * start() in Worker mode: the scene steps in a worker; this thread draws its mirror.
 * @param {import('../scene.js').Scene} scene @param {Record<string, any>} settings
 */
async function startWorker(scene, settings) {
  const gen = generation
  try {
    const loop = await startInWorker(scene, {
      params: { ...model.params },
      settings,
      systems: extraSystems.slice(0, 3), // render, grid, debug: no sounds from a mirror
      paused: model.sim.paused,
      timeScale: model.sim.timeScale,
      shared: workerFlags(location.hash).shared,
      onWorld: (w) => {
        T.world = w
      },
    })
    if (gen !== generation || T.scene !== scene) return loop.dispose()
    T.world = loop.world
    T.loop = /** @type {any} */ (loop)
    T.worker = { on: true, shared: loop.ww.shared }
    T.scenePointer = takesPointer(loop.world)
    T.error = null
    lastGood = { ...model.params }
    hud.refresh(performance.now(), loop.world, loop)
    notice(`Physics in a worker (poses ${loop.ww.shared ? 'on shared memory' : 'copied each step'})`, 'info')
    T.plots?.dispose()
    T.plots = createPlots(plotsEl, scene)
    fitView()
  } catch (err) {
    T.error = errorText(err, scene.id)
    console.error(err)
    notice(`Could not start '${scene.id}' in a worker: ${T.error}`)
  }
}

/** @param {string} id */
async function openScene(id) {
  const gen = ++generation
  const scene = await getScene(id)
  if (gen !== generation) return
  // the scene's images, before its first frame (a failure is shown; those bodies draw their shapes)
  const missing = await loadSceneAssets(scene)
  if (gen !== generation) return
  showLanding(false)
  T.scene = scene
  T.sceneId = id
  document.title = `${scene.title} · bitphys`
  titleEl.textContent = scene.title
  el('topbar-title').textContent = scene.title
  descEl.textContent = scene.description ?? ''
  hintEl.textContent = scene.hint ?? 'Drag bodies with the pointer; drag empty space to pan, wheel to zoom.'
  for (const a of navEl.querySelectorAll('a')) {
    if (a.dataset.id === id) a.setAttribute('aria-current', 'page')
    else a.removeAttribute('aria-current')
  }
  // previous / next scene, wrapping around the registry
  const i = SCENES.findIndex((s) => s.id === id)
  const prev = SCENES[(i - 1 + SCENES.length) % SCENES.length],
    next = SCENES[(i + 1) % SCENES.length]
  for (const [a, s, label] of /** @type {const} */ ([
    ['prev', prev, `‹ ${prev.title}`],
    ['next', next, `${next.title} ›`],
    ['top-prev', prev, '‹'],
    ['top-next', next, '›'],
  ])) {
    const link = /** @type {HTMLAnchorElement} */ (el(a))
    link.href = hashForScene(s.id)
    if (!a.startsWith('top')) link.textContent = label
    link.title = s.title
  }
  showSource(SCENES[i].file)
  touchPad.show(scene.touchControls)
  placeScaleBar()
  model.params = {}
  for (const [k, p] of Object.entries(scene.params ?? {})) model.params[k] = p.value
  Object.assign(model.params, paramsFromHash(location.hash, scene.params))
  model.sim.substeps = scene.settings?.substeps ?? 4
  model.sim.integrator = scene.settings?.integrator ?? 'semi-implicit'
  lastGood = null
  if (workerFlags(location.hash).worker) model.sim.worker = true
  panel?.dispose()
  panel = createPanel(panelEl, scene, model, actions, { expanded: !narrow.matches, worker: runsInWorker(id) })
  start(scene)
  fitView()
  if (missing.length > 0)
    notice(
      `Could not load ${missing.map((m) => `'${m.url}' (${m.reason})`).join(', ')}: drawn as shapes instead.`,
    )
}

/**
 * "view source": the scene file's path, and a button that shows its text in a dialog.
 * @param {string} file path in the repository
 */
function showSource(file) {
  sourceEl.textContent = 'Source: '
  const code = document.createElement('code')
  code.textContent = file
  const key = `../../${file}`
  if (SOURCES[key]) {
    const a = document.createElement('a')
    a.id = 'source-link'
    a.href = `#/${T.sceneId}`
    a.appendChild(code)
    a.addEventListener('click', async (ev) => {
      ev.preventDefault()
      const text = String(await SOURCES[key]())
      const dlg = document.createElement('dialog')
      dlg.style.cssText =
        'width:min(60rem,94vw);height:86vh;padding:0;border:1px solid #2a3038;background:#15181d;color:#dfe3e8'
      const bar = document.createElement('form')
      bar.method = 'dialog'
      bar.style.cssText =
        'display:flex;justify-content:space-between;align-items:center;padding:0.4rem 0.7rem;background:#1d2127'
      const title = document.createElement('code')
      title.textContent = file
      const close = document.createElement('button')
      close.textContent = 'Close'
      bar.append(title, close)
      const pre = document.createElement('pre')
      pre.style.cssText = 'margin:0;padding:0.7rem;overflow:auto;height:calc(100% - 2.6rem);font-size:12px'
      pre.textContent = text
      dlg.append(bar, pre)
      dlg.addEventListener('close', () => dlg.remove())
      document.body.appendChild(dlg)
      dlg.showModal()
    })
    sourceEl.appendChild(a)
  } else {
    sourceEl.appendChild(code)
  }
}

/** @param {boolean} on */
function showLanding(on) {
  T.landing = on
  document.body.classList.toggle('landing', on)
  if (on) {
    disposeLoop()
    if (T.world) unloadScene(T.world)
    T.world = null
    T.loop = null
    T.scene = null
    T.sceneId = ''
    T.ready = false
    T.plots?.dispose()
    T.plots = null
    panel?.dispose()
    panel = null
    document.title = 'bitphys · scene gallery'
    titleEl.textContent = 'All scenes'
    el('topbar-title').textContent = 'bitphys gallery'
    descEl.textContent = 'Pick a scene card, or a name in the list.'
    hintEl.textContent = 'Every scene runs the same in the browser, in headless tests and in the benchmarks.'
    sourceEl.textContent = ''
    touchPad.show(undefined)
    el('metrics').textContent = ''
    for (const a of navEl.querySelectorAll('a')) a.removeAttribute('aria-current')
    notice('')
  }
}

const actions = {
  pause() {
    // the panel's checkbox already wrote model.sim.paused; the keyboard toggles it here
    if (T.loop) T.loop.paused = model.sim.paused
  },
  togglePause() {
    model.sim.paused = !model.sim.paused
    if (T.loop) T.loop.paused = model.sim.paused
    panel?.refresh()
  },
  step() {
    if (!T.loop) return
    model.sim.paused = true
    T.loop.paused = true
    panel?.refresh()
    guarded(() => T.loop?.singleStep())
  },
  reset() {
    if (!T.scene) return
    start(T.scene)
    fitView()
  },
  fit() {
    fitView()
  },
  timeScale() {
    if (T.loop) T.loop.timeScale = model.sim.timeScale
  },
  reload() {
    if (!T.scene) return
    const specs = T.scene.params ?? {}
    for (const k of Object.keys(model.params)) model.params[k] = cleanParam(model.params[k], specs[k])
    panel?.refresh()
    start(T.scene)
    // a parameter may change the scene's extent (rows, box size): frame it again, unless panned
    if (!camera.userMoved) fitView()
  },
  mute() {
    setMuted(audio, model.sim.muted)
  },
  profiler() {
    if (T.world) T.world.settings.profile = model.sim.profiler
    profiler.show(model.sim.profiler)
  },
  worker() {
    if (T.scene) start(T.scene)
  },
}

/** @param {() => void} fn */
function guarded(fn) {
  try {
    fn()
  } catch (err) {
    // the NaN guard (or a system) threw: stop stepping and say so; reset or a parameter change recovers
    model.sim.paused = true
    if (T.loop) T.loop.paused = true
    T.error = String(/** @type {any} */ (err)?.message ?? err)
    notice(`Simulation stopped: ${T.error}`)
    panel?.refresh()
    console.error(err)
  }
}

/**
 * Load a scene for the editor (the document's world, paused, or Play), into the same view.
 * @param {import('../scene.js').Scene} scene @param {boolean} paused
 */
function runForEditor(scene, paused) {
  disposeLoop()
  if (T.world) unloadScene(T.world)
  T.world = null
  T.loop = null
  try {
    const world = loadScene(scene, { extraSystems })
    applyMinSubsteps(world)
    const loop = createLoop(world)
    loop.paused = paused
    T.world = world
    T.loop = loop
    T.scenePointer = false
    T.error = null
    T.plots?.dispose()
    T.plots = createPlots(plotsEl, scene)
    return world
  } catch (err) {
    T.error = errorText(err, scene.id)
    notice(`Could not build the level: ${T.error}`)
    return null
  }
}

const editor = createEditor({
  canvas: app.canvas,
  stage: app.stage,
  camera,
  bar: editorBarEl,
  panel: inspectorEl,
  inspector: el('inspector-body'),
  host: {
    run: runForEditor,
    loop: () => T.loop,
    notice,
    leave: () => leaveEditor(),
    toggle: (fromStart) => (editor.state.active ? leaveEditor() : enterEditor(fromStart)),
  },
})
T.editor = editor

/**
 * Edit mode over the current scene: its world now, captured as a document (what a document
 * cannot hold is named in the notice), or a new level on the landing page.
 */
function enterEditor(fromStart = false) {
  if (editor.state.active) return
  if (!T.world || !T.scene) {
    location.hash = '#/editor'
    return
  }
  // the editor edits an in-thread world: Worker mode ends here
  if (T.worker.on) {
    model.sim.worker = false
    fromStart = true
  }
  // at its start: the scene loaded afresh with the panel's parameters
  if (fromStart) start(T.scene)
  if (!T.world) return
  const { doc, note } = captureScene(T.world, T.scene)
  panel?.dispose()
  panel = null
  touchPad.show(undefined)
  editor.enter(doc, T.sceneId)
  notice(note, 'info')
}

/** Leave Edit mode: the gallery's scene again, from its start (or the landing page). */
function leaveEditor() {
  if (!editor.state.active) return
  editor.exit()
  notice('')
  if (T.scene && T.sceneId) {
    const scene = T.scene
    panel = createPanel(panelEl, scene, model, actions, {
      expanded: !narrow.matches,
      worker: runsInWorker(scene.id),
    })
    touchPad.show(scene.touchControls)
    start(scene)
  } else location.hash = '#/'
}

attachInput(app.canvas, {
  editing: () => editor.editing(),
  world: () => T.world,
  camera,
  actions: { pause: actions.togglePause, step: actions.step, reset: actions.reset, fit: actions.fit },
  scenePointer: () => T.scenePointer,
  claims: () => T.scene?.claimKeys,
})
const touchPad = createTouchPad(el('touch-pad'), () => T.world)

// keep the view centre on resize (or refit when the user has not moved the camera); observed on
// the canvas host itself, so layout changes that are not window resizes refit too
new ResizeObserver(() => {
  const w = host.clientWidth,
    h = host.clientHeight
  if (w === camera.width && h === camera.height) return
  placeScaleBar()
  if (camera.userMoved) resizeCamera(camera, w, h)
  else fitView()
  T.plots?.resize()
}).observe(host)

// the overlays the fit leaves out (HUD lines, panel folders) change size: refit unless panned
watchOverlays([hudEl, panelEl], () => {
  if (!camera.userMoved && !editor.state.active && T.scene) fitView()
})
/** the scale bar clear of the toolbar and the touch buttons (src/app/layout.js) */
function placeScaleBar() {
  view.scaleBar = scaleBarOffset(host, [toolbarEl, el('touch-pad')])
}
watchOverlays([toolbarEl, el('touch-pad')], placeScaleBar)
// a wide window shrunk to a phone's width: the open panel would cover half the canvas
collapseWhenNarrow(narrow, () => panel?.setExpanded(false))

// the touch toolbar: the same actions as Space, '.', R and F
el('tb-pause').addEventListener('click', () => actions.togglePause())
el('tb-step').addEventListener('click', () => actions.step())
el('tb-reset').addEventListener('click', () => actions.reset())
el('tb-fit').addEventListener('click', () => actions.fit())
el('tb-edit').addEventListener('click', () => (editor.state.active ? leaveEditor() : enterEditor()))
el('inspector-toggle').addEventListener('click', () => inspectorEl.classList.toggle('open'))

// Buttons and checkboxes never keep the keyboard after a pointer click (Space would press them
// again instead of pausing); text fields keep it until Enter, Escape or blur (src/app/input.js).
for (const box of [panelEl, toolbarEl, editorBarEl]) {
  box.addEventListener('pointerup', () => {
    setTimeout(() => {
      const a = document.activeElement
      if (a instanceof HTMLElement && box.contains(a) && !isTyping(a)) a.blur()
    }, 0)
  })
}
panelEl.addEventListener('click', (ev) => {
  // tweakpane folders change height: the fit insets change with them
  if (ev.target instanceof HTMLElement && ev.target.closest('.tp-rotv_b, .tp-fldv_b') && !camera.userMoved)
    setTimeout(fitView, 250)
})

// the phone drawer
const menuBtn = el('menu-button')
/** @param {boolean} open */
function drawer(open) {
  document.body.classList.toggle('drawer-open', open)
  menuBtn.setAttribute('aria-expanded', String(open))
  if (open) T.plots?.resize()
}
menuBtn.addEventListener('click', () => drawer(!document.body.classList.contains('drawer-open')))
el('drawer-backdrop').addEventListener('click', () => drawer(false))
navEl.addEventListener('click', () => drawer(false))

/** the debug-colour legend, rebuilt when the set of overlays changes */
let legendKey = ''
function updateLegend() {
  const key = `${flags.aabbs}${flags.contacts}${flags.velocities}${flags.sleeping}`
  if (key === legendKey) return
  legendKey = key
  /** @type {[string, string][]} */
  const rows = []
  if (flags.aabbs) rows.push(['#66bb6a', 'bounding box (AABB)'])
  if (flags.contacts)
    rows.push(
      ['#ff5252', 'contact point'],
      ['#ffd54f', 'normal A → B'],
      ['#e040fb', 'overlap (MTV, to scale)'],
    )
  if (flags.velocities) rows.push(['#40c4ff', 'velocity (0.1 s of motion)'])
  if (flags.sleeping) rows.push(['#6a7380', 'asleep (darker)'])
  legendEl.hidden = rows.length === 0
  legendEl.innerHTML = rows.map(([c, t]) => `<span style="background:${c}"></span>${t}`).join('<br>')
}

let shownPaused = false
app.ticker.add((ticker) => {
  const t0 = performance.now()
  let world = T.world
  const loop = T.loop
  updateLegend()
  if (!world || !loop) return
  guarded(() => loop.advance(ticker.deltaMS / 1000))
  // Worker mode rebuilds its mirror world when bodies are spawned or removed
  world = T.world
  if (!world) return
  if (!editor.state.active) gameCamera.frame(world, ticker.deltaMS / 1000)
  // paused: show the current state exactly (alpha 1), so a single step is visible at once
  renderFrame(world, loop.paused ? 1 : loop.alpha)
  editor.frame()
  T.frames++
  const refreshed = hud.frame(performance.now(), world, loop, T.error ? 'stopped: see the notice' : '')
  // the plots sample every frame (they keep one point per 1/20 s of simulated time)
  if (T.plots?.active) T.plots.sample(world, refreshed ?? world.scene?.metrics?.(world))
  profiler.frame(world, performance.now())
  if (loop.paused !== shownPaused) {
    shownPaused = loop.paused
    pauseBtn.textContent = loop.paused ? 'Play' : 'Pause'
    pauseBtn.setAttribute('aria-pressed', String(loop.paused))
  }
  T.ready = true
  if (T.frameMs.length >= 240) T.frameMs.shift()
  T.frameMs.push(performance.now() - t0)
})

window.addEventListener('hashchange', () => {
  route().catch(routeFailed)
})

/** Leave Edit mode because the page navigates elsewhere (the route then opens what it names). */
function leaveEditorQuietly() {
  editor.exit()
  notice('')
}

/** @param {unknown} err */
function routeFailed(err) {
  notice(`Could not open the scene: ${String(/** @type {any} */ (err)?.message ?? err)}`)
  console.error(err)
}

async function route() {
  if (editor.state.active) leaveEditorQuietly()
  // #/editor: the scene editor on a new level
  if (location.hash === '#/editor') {
    generation++
    showLanding(false)
    T.scene = null
    T.sceneId = ''
    document.title = 'Scene editor · bitphys'
    titleEl.textContent = 'Scene editor'
    el('topbar-title').textContent = 'Scene editor'
    descEl.textContent =
      'Build a level: pick a tool, click and drag on the canvas. Play runs it; Save keeps it as a file.'
    hintEl.textContent =
      'Drag to move, corners resize, the knob rotates; Ctrl/Cmd+Z undoes. Space plays and stops.'
    sourceEl.textContent = ''
    panel?.dispose()
    panel = null
    // the level this browser was editing last, else a new one
    const kept = restoreLevel()
    editor.enter(kept ?? emptyDoc(), kept ? 'kept' : 'new')
    if (kept)
      notice('Your last level, as you left it (New starts another; Undo after New brings it back)', 'info')
    fitView()
    return
  }
  // #/ (or no hash): the landing page of scene cards
  if (sceneIdFromHash(location.hash) === null) {
    if (location.hash !== '#/') history.replaceState(null, '', '#/')
    generation++
    showLanding(true)
    return
  }
  const { id, unknown } = resolveRoute(
    location.hash,
    SCENES.map((s) => s.id),
  )
  if (unknown !== null) {
    history.replaceState(null, '', hashForScene(id))
  }
  await openScene(id)
  if (unknown !== null) notice(`There is no scene '${unknown}'; showing '${id}'.`)
}

await route().catch(routeFailed)
