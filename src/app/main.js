/**
 * The scene gallery (browser entry, loaded by index.html).
 *
 * One PixiJS Application for the page; a scene is fetched on demand through the registry's
 * dynamic import() (its own chunk) and loaded with the app's render, debug and audio systems as
 * extraSystems, so scenes and headless runs never touch PixiJS. The Pixi ticker drives the
 * fixed-step loop (src/loop.js) and then the Render phase with the loop's alpha.
 *
 * Routes: #/<scene-id> (shareable; the back button works; the default route opens the first
 * scene). For tests: window.__bitphys = { world, loop, app, sceneId, frames, ready, camera, ... }.
 */
import { Application } from 'pixi.js'
import { SCENES, getScene } from '../../scenes/index.js'
import { createLoop } from '../loop.js'
import { renderFrame } from '../pipeline.js'
import { loadScene, unloadScene } from '../scene.js'
import { createRenderBodies } from '../render/render-bodies.js'
import { createRenderDebug } from '../render/render-debug.js'
import { createAudioState, createPlayContactSounds, setMuted } from '../render/play-contact-sounds.js'
import { createCamera, fitCamera, resizeCamera, toScreenX, toScreenY } from '../render/camera.js'
import { createHud } from './hud.js'
import { attachInput } from './input.js'
import { createPanel } from './panel.js'
import { cleanParam } from './params.js'
import { hashForScene, resolveRoute } from './router.js'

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

// scene picker: plain links, so they are keyboard-usable and shareable; built before the renderer
// starts, so the sidebar does not shift once the canvas is up
for (const s of SCENES) {
  const li = document.createElement('li')
  const a = document.createElement('a')
  a.href = hashForScene(s.id)
  a.textContent = s.title
  a.dataset.id = s.id
  li.appendChild(a)
  navEl.appendChild(li)
}

const app = new Application()
await app.init({
  resizeTo: host,
  background: BACKGROUND,
  antialias: true,
  resolution: window.devicePixelRatio || 1,
  autoDensity: true,
  preference: 'webgl',
})
app.canvas.setAttribute('aria-label', 'simulation canvas')
app.canvas.tabIndex = 0
host.appendChild(app.canvas)

const camera = createCamera(host.clientWidth, host.clientHeight)
const flags = { aabbs: false, contacts: false, velocities: false, sleeping: false }
const view = { stage: app.stage, renderer: app.renderer, camera, flags }
const audio = createAudioState()
const extraSystems = [createRenderBodies(view), createRenderDebug(view), createPlayContactSounds(audio)]

/** Panel model: survives reloads of the same scene (params, substeps) and is reset per scene. */
const model = {
  sim: { paused: false, timeScale: 1, substeps: 4, integrator: 'semi-implicit', muted: true },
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
  /** world metres → canvas CSS px (tests aim the pointer with it) */
  toScreen: (/** @type {number} */ x, /** @type {number} */ y) => [
    toScreenX(camera, x),
    toScreenY(camera, y),
  ],
}
Object.assign(window, { __bitphys: T })

const hud = createHud(hudEl, el('metrics'))
/** @type {{ refresh: () => void, dispose: () => void } | null} */
let panel = null
/** bumps on every navigation, so a slow import() cannot overwrite a newer one */
let generation = 0

/** On wide screens the scene is fitted beside the control panel, not under it. */
function panelInset() {
  return host.clientWidth >= 900 ? panelEl.offsetWidth + 16 : 0
}

/** @param {string} msg */
function notice(msg) {
  noticeEl.textContent = msg
  noticeEl.hidden = msg === ''
}

/**
 * (Re)load the current scene with the panel's params and settings, keeping pause and speed.
 * @param {import('../scene.js').Scene} scene
 */
function start(scene) {
  if (T.world) unloadScene(T.world)
  T.world = null
  T.loop = null
  /** @type {Record<string, any>} */
  const settings = { substeps: model.sim.substeps }
  if (scene.settings?.integrator !== undefined) settings.integrator = model.sim.integrator
  try {
    const world = loadScene(scene, { params: { ...model.params }, settings, extraSystems })
    const loop = createLoop(world)
    loop.paused = model.sim.paused
    loop.timeScale = model.sim.timeScale
    T.world = world
    T.loop = loop
    T.scenePointer = takesPointer(world)
    T.error = null
    notice('')
  } catch (err) {
    T.error = String(/** @type {any} */ (err)?.message ?? err)
    notice(`Could not load '${scene.id}': ${T.error}`)
    console.error(err)
  }
}

/** @param {string} id */
async function openScene(id) {
  const gen = ++generation
  const scene = await getScene(id)
  if (gen !== generation) return
  T.scene = scene
  T.sceneId = id
  document.title = `${scene.title} · bitphys`
  titleEl.textContent = scene.title
  descEl.textContent = scene.description ?? ''
  hintEl.textContent = scene.hint ?? 'Drag bodies with the pointer; drag empty space to pan, wheel to zoom.'
  for (const a of navEl.querySelectorAll('a')) {
    if (a.dataset.id === id) a.setAttribute('aria-current', 'page')
    else a.removeAttribute('aria-current')
  }
  model.params = {}
  for (const [k, p] of Object.entries(scene.params ?? {})) model.params[k] = p.value
  model.sim.substeps = scene.settings?.substeps ?? 4
  model.sim.integrator = scene.settings?.integrator ?? 'semi-implicit'
  fitCamera(camera, scene.bounds, host.clientWidth, host.clientHeight, 0.04, panelInset())
  start(scene)
  panel?.dispose()
  panel = createPanel(panelEl, scene, model, actions)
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
    if (T.scene) start(T.scene)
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
  },
  mute() {
    setMuted(audio, model.sim.muted)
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

attachInput(app.canvas, {
  world: () => T.world,
  camera,
  actions: { pause: actions.togglePause, step: actions.step, reset: actions.reset },
  scenePointer: () => T.scenePointer,
})

// keep the view centre on resize (or refit when the user has not moved the camera)
app.renderer.on('resize', () => {
  const w = host.clientWidth,
    h = host.clientHeight
  if (camera.userMoved) resizeCamera(camera, w, h)
  else fitCamera(camera, T.scene?.bounds, w, h, 0.04, panelInset())
})

app.ticker.add((ticker) => {
  const world = T.world,
    loop = T.loop
  if (!world || !loop) return
  guarded(() => loop.advance(ticker.deltaMS / 1000))
  // paused: show the current state exactly (alpha 1), so a single step is visible at once
  renderFrame(world, loop.paused ? 1 : loop.alpha)
  T.frames++
  hud.frame(performance.now(), world, loop, T.error ? 'stopped: see the notice' : '')
  T.ready = true
})

window.addEventListener('hashchange', () => {
  route().catch(routeFailed)
})

/** @param {unknown} err */
function routeFailed(err) {
  notice(`Could not open the scene: ${String(/** @type {any} */ (err)?.message ?? err)}`)
  console.error(err)
}

async function route() {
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
