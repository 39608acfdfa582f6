/**
 * Scenes: a simulation is a file that lists its systems, its settings and its parameters, and
 * builds its world in setup(). The same scene object drives the browser gallery, headless tests,
 * the `sim` CLI and the benchmarks.
 */
import { createPhysicsWorld } from './world.js'
import { resolveSettings } from './settings.js'
import { checkOptions, checkWorld, show } from './validate.js'
import { attachPipelineAs, checkState } from './pipeline.js'

/**
 * @typedef {object} ParamSpec
 * @property {number | boolean | string} value  default
 * @property {number} [min]
 * @property {number} [max]
 * @property {number} [step]
 * @property {readonly string[]} [options]       for a choice parameter
 * @property {string} [label]
 * @property {boolean} [integer]
 */

/**
 * A resolved parameter's value: a number, a boolean or one of a choice's strings.
 * @typedef {number | boolean | string} ParamValue
 */

/**
 * A scene's resolved parameters, by name (what setup, view and minSubsteps get).
 * @typedef {Record<string, ParamValue>} Params
 */

/**
 * The resolved values of parameters specified by S, each typed as its default is: a number, a
 * boolean, or a string (a choice). defineScene types a scene's setup, view and minSubsteps
 * with it, from the scene's own `params`.
 * @template {Record<string, ParamSpec>} S
 * @typedef {{ [K in keyof S]: S[K]['value'] extends number ? number : S[K]['value'] extends boolean ? boolean : string }} ParamValues
 */

/**
 * @template {Params} [P=Params]  the resolved parameters setup, view and minSubsteps get
 * @typedef {object} SceneSpec
 * @property {string} id                 url-safe id ('pendulum')
 * @property {string} title
 * @property {string} [description]
 * @property {string} [hint]             how to interact, shown in the gallery
 * @property {readonly import('./pipeline.js').System[]} systems   exactly what runs
 * @property {Partial<import('./settings.js').WorldSettings>} [settings]
 * @property {Record<string, ParamSpec>} [params]
 * @property {(world: import('./world.js').PhysicsWorld, params: P) => void} setup
 * @property {(world: import('./world.js').PhysicsWorld) => Record<string, number | string | boolean>} [metrics]  HUD, tests, benchmarks
 * @property {Region} [bounds]  the box every moving body must stay inside (headless tests), m
 * @property {Region | ((params: P) => Region)} [view]  the region the scene lives
 *   in, m: the gallery's camera frames it on load, resize, R and fit-view (default: bounds)
 * @property {Record<string, MetricSpec>} [metricsSpec]  how the gallery shows each metric
 * @property {readonly PlotSpec[]} [plots]  live plots of metrics over simulated time (gallery)
 * @property {(params: P, settings: import('./settings.js').WorldSettings) => number} [minSubsteps]
 *   fewest substeps the scene runs stably with at these params (the gallery, runScene and the
 *   `sim` CLI raise the substeps to it; loadScene alone, or runScene with minSubsteps: false, keeps
 *   the settings it is given, so a test can still step past the limit)
 * @property {(world: import('./world.js').PhysicsWorld, draw: DrawApi) => void} [draw]  extra scene drawing each frame over the bodies (browser only; in metres)
 * @property {(world: import('./world.js').PhysicsWorld, draw: DrawApi) => void} [drawUnder]  scene drawing under the bodies (a board, a frame)
 * @property {(world: import('./world.js').PhysicsWorld, screen: { width: number, height: number }) => CameraShot | null} [camera]
 *   a game camera (browser only): what to show this frame, a body to follow or a region to frame
 *   (bitphys/render updateFollowCamera eases the gallery camera to it; `screen` is the canvas the
 *   overlays leave free, CSS px); null leaves the camera to the user. Called once a frame.
 * @property {readonly string[]} [claimKeys]  KeyboardEvent.code values the scene takes from the
 *   gallery's shortcuts ('Space', 'KeyR', 'KeyF', 'Period'): the gallery then passes them to
 *   world.input instead of pausing or resetting (src/app/input.js shortcutFor)
 * @property {readonly TouchControl[]} [touchControls]  on-screen buttons the gallery shows on
 *   touch screens; each holds its key in world.input while pressed
 * @property {readonly string[]} [assets]  images under public/ the render system uses as sprites
 *   ('sprites/coin.png'); the gallery loads them before the scene's first frame
 * @property {import('./pipeline.js').SystemState} [state]  what setup() builds besides bodies and
 *   the scene's systems keep (world.resources entries: level data, trackers), for snapshots: saved
 *   with the scene and put back by restore after the systems' setup (src/snapshot-codec.js
 *   resourceState(...names) for plain data)
 * @typedef {Readonly<SceneSpec>} Scene  a defined scene (defineScene), its parameters by name
 */

/**
 * @typedef {{minX: number, minY: number, maxX: number, maxY: number}} Region  metres, +y down
 */

/**
 * An on-screen button for touch screens: pressing it is the same as holding `key`.
 * @typedef {{ key: string, label: string }} TouchControl
 */

/**
 * How a metric reads in the gallery. Metrics themselves stay plain numbers (tests, the CLI).
 * @typedef {object} MetricSpec
 * @property {string} label        words, not an identifier ('kinetic energy')
 * @property {string} [unit]       SI unit ('J', 'm/s', 's', '°'); '' for a pure number
 * @property {number} [digits]     significant digits (default 4)
 * @property {boolean} [integer]   a count: printed without decimals
 * @property {boolean} [percent]   a ratio shown ×100 with a % sign
 * @property {string} [group]      heading it is listed under
 * @property {boolean} [hidden]    computed for tests only, not shown
 */

/**
 * A live plot: metric series against simulated time.
 * @typedef {object} PlotSpec
 * @property {string} title
 * @property {readonly string[]} series  metric names
 * @property {string} [unit]
 */

/**
 * What a scene's draw() hook gets: immediate-mode drawing in world metres, no PixiJS types.
 * @typedef {object} DrawApi
 * @property {(x1: number, y1: number, x2: number, y2: number, color: number, width?: number, alpha?: number) => void} line  width in pixels
 * @property {(x: number, y: number, r: number, color: number, alpha?: number) => void} circle  filled, r in metres
 * @property {(x: number, y: number, r: number, color: number, width?: number, alpha?: number) => void} ring  outline
 * @property {(points: ArrayLike<number>, color: number, alpha?: number) => void} polygon  filled, flat [x0, y0, ...] in metres
 * @property {(x: number, y: number, text: string, color?: number) => void} text  label at a world point
 * @property {(x: number, y: number, text: string, style?: ScreenTextStyle) => void} [screenText]
 *   text at a canvas point, CSS px from the top left (a game's HUD, its win screen); absent where
 *   there is no canvas (thumbnails)
 * @property {(x: number, y: number, width: number, height: number, color: number, alpha?: number) => void} [screenRect]
 *   a filled rectangle in canvas CSS px
 * @property {{ x: number, y: number, width: number, height: number }} [screen]  the part of the
 *   canvas the page's overlays (panel, HUD, toolbar) leave free, CSS px (with screenText)
 */

/**
 * What a game asks its camera to show this frame (bitphys/render updateFollowCamera): a point to
 * follow, or a region to frame.
 * @typedef {object} CameraShot
 * @property {number} [x]       the point to follow, m (with y)
 * @property {number} [y]
 * @property {number} [vx]      its velocity, m/s, for the look-ahead (default 0)
 * @property {number} [vy]
 * @property {number} [width]   metres of the world shown around it at least, across (default 16)
 * @property {number} [height]  and down (default 10): the scale fits width × height into the canvas
 * @property {Region} [frame]   instead of following: show this region whole (with a 4 % margin)
 * @property {Region} [bounds]  the view never shows beyond this region (the level), m
 * @property {boolean} [snap]   jump to the shot now instead of easing
 */

/**
 * @typedef {object} ScreenTextStyle
 * @property {number} [size]      font size, CSS px (default 16)
 * @property {number} [color]     default 0xffffff
 * @property {'left' | 'center' | 'right'} [align]  which side of the text x is (default left)
 * @property {number} [maxWidth]  CSS px: a longer text is scaled down to fit
 * @property {boolean} [bold]
 */

/**
 * Check a scene's specification and freeze it. setup, view and minSubsteps get the scene's
 * parameters typed from `params` (ParamValues: a number where the default is a number, …).
 * @template {Record<string, ParamSpec>} [S={}]
 * @param {SceneSpec<ParamValues<S>> & { params?: S }} spec
 * @returns {Scene}
 */
export function defineScene(spec) {
  const where = `defineScene(${spec?.id})`
  if (!spec || typeof spec.id !== 'string' || !/^[a-z0-9-]+$/.test(spec.id)) {
    throw new Error(`defineScene: id must match [a-z0-9-]+, got ${spec ? String(spec.id) : spec}`)
  }
  if (typeof spec.title !== 'string') throw new Error(`${where}: title must be a string`)
  if (!Array.isArray(spec.systems) || spec.systems.length === 0)
    throw new Error(`${where}: systems must be a non-empty array`)
  if (typeof spec.setup !== 'function') throw new Error(`${where}: setup must be a function`)
  for (const [name, p] of Object.entries(spec.params ?? {})) {
    if (!p || !('value' in p)) throw new Error(`${where}: param '${name}' needs a default value`)
  }
  checkKeyList(`${where}: claimKeys`, spec.claimKeys)
  checkKeyList(
    `${where}: touchControls`,
    spec.touchControls?.map((t) => (t && typeof t.label === 'string' && t.label !== '' ? t.key : '')),
  )
  if (spec.assets !== undefined) {
    const ok =
      Array.isArray(spec.assets) &&
      spec.assets.every(
        (a) => typeof a === 'string' && /^[\w./-]+$/.test(a) && !a.startsWith('/') && !a.includes('..'),
      )
    if (!ok)
      throw new Error(
        `${where}: assets must be paths under public/ ('sprites/coin.png'), got ${JSON.stringify(spec.assets)}`,
      )
  }
  if (spec.state !== undefined) checkState(where, spec.state)
  if (spec.bounds !== undefined) checkRegion(`${where}: bounds`, spec.bounds)
  if (spec.view !== undefined && typeof spec.view !== 'function') checkRegion(`${where}: view`, spec.view)
  for (const [name, m] of Object.entries(spec.metricsSpec ?? {})) {
    // significant digits, as Number.prototype.toPrecision takes them (0 made the gallery's HUD throw)
    const d = m?.digits
    if (d !== undefined && !(Number.isInteger(d) && d >= 1 && d <= 17))
      throw new Error(
        `${where}: metricsSpec.${name}.digits must be an integer 1..17 (significant digits), got ${String(d)}`,
      )
  }
  for (const plot of spec.plots ?? []) {
    if (!plot || typeof plot.title !== 'string' || !Array.isArray(plot.series) || plot.series.length === 0)
      throw new Error(`${where}: a plot needs a title and a non-empty series list`)
  }
  // resolveParams gives setup exactly the names and types of `params` (ParamValues<S>), so the
  // scene is one of every scene's type, Scene (its parameters by name)
  return /** @type {Scene} */ (/** @type {unknown} */ (Object.freeze({ ...spec })))
}

/**
 * A list of KeyboardEvent.code values (claimKeys, touch buttons' keys), when given.
 * @param {string} where @param {unknown} v
 */
function checkKeyList(where, v) {
  if (v === undefined) return
  if (!Array.isArray(v) || !v.every((k) => typeof k === 'string' && /^[A-Za-z][A-Za-z0-9]*$/.test(k)))
    throw new Error(`${where} must be KeyboardEvent.code values ('Space', 'KeyR'), got ${JSON.stringify(v)}`)
}

/**
 * @param {string} where @param {any} r
 * @returns {Region}
 */
function checkRegion(where, r) {
  const ok =
    r &&
    ['minX', 'minY', 'maxX', 'maxY'].every((k) => typeof r[k] === 'number' && Number.isFinite(r[k])) &&
    r.maxX > r.minX &&
    r.maxY > r.minY
  if (!ok) {
    throw new Error(
      `${where} must be { minX, minY, maxX, maxY } in metres with max > min, got ${JSON.stringify(r)}`,
    )
  }
  return r
}

/**
 * The region a scene lives in for these parameters (scene.view, else scene.bounds), validated.
 * @param {Scene} scene
 * @param {Params} [params] resolved parameters (defaults when absent)
 * @returns {Region | undefined}
 */
export function sceneView(scene, params) {
  const v = scene.view ?? scene.bounds
  if (v === undefined) return undefined
  const r = typeof v === 'function' ? v(params ?? resolveParams(scene)) : v
  return checkRegion(`scene '${scene.id}': view`, r)
}

/**
 * Defaults merged with overrides, each checked against its spec.
 * @param {Scene} scene
 * @param {Record<string, unknown>} [overrides]
 * @returns {Params}
 */
export function resolveParams(scene, overrides = {}) {
  return paramsOf('resolveParams', scene, overrides)
}

/**
 * resolveParams for a public function `where` (resolveParams, loadScene, runScene, restore).
 * @param {string} where @param {Scene} scene @param {Record<string, unknown>} [overrides]
 * @returns {Params}
 */
export function paramsOf(where, scene, overrides = {}) {
  if (!scene || typeof scene !== 'object' || typeof scene.id !== 'string')
    throw new Error(`${where}: scene must be a scene made by defineScene, got ${show(scene)}`)
  if (overrides === null || typeof overrides !== 'object' || Array.isArray(overrides))
    throw new Error(`${where}: params must be an object, got ${show(overrides)}`)
  const specs = scene.params ?? {}
  const names = Object.keys(specs)
  /** @type {Params} */
  const out = {}
  for (const [k, p] of Object.entries(specs)) out[k] = p.value
  for (const [k, raw] of Object.entries(overrides)) {
    const p = specs[k]
    if (!p) {
      throw new Error(
        `${where}: scene '${scene.id}': unknown parameter '${k}'; valid parameters are ${names.length ? names.join(', ') : '(none)'}`,
      )
    }
    out[k] = checkParam(`${where}: scene '${scene.id}': parameter ${k}`, p, raw)
  }
  return out
}

/**
 * @param {string} where @param {ParamSpec} p @param {unknown} raw
 * @returns {ParamValue}
 */
function checkParam(where, p, raw) {
  if (p.options) {
    const v =
      typeof raw === 'string' || typeof raw === 'number' || typeof raw === 'boolean' ? String(raw) : show(raw)
    if (!p.options.includes(v)) throw new Error(`${where} must be one of ${p.options.join(', ')}, got '${v}'`)
    return v
  }
  if (typeof p.value === 'boolean') {
    if (raw === true || raw === 'true' || raw === 1 || raw === '1') return true
    if (raw === false || raw === 'false' || raw === 0 || raw === '0') return false
    throw new Error(`${where} must be true or false, got ${show(raw)}`)
  }
  const v = typeof raw === 'string' && raw.trim() !== '' ? Number(raw) : raw
  if (typeof v !== 'number' || !Number.isFinite(v))
    throw new Error(`${where} must be a finite number, got ${show(raw)}`)
  if (p.min !== undefined && v < p.min) throw new Error(`${where} must be >= ${p.min}, got ${v}`)
  if (p.max !== undefined && v > p.max) throw new Error(`${where} must be <= ${p.max}, got ${v}`)
  if (p.integer && !Number.isInteger(v)) throw new Error(`${where} must be an integer, got ${v}`)
  return v
}

/**
 * Build a fresh world for the scene: settings = defaults ← scene.settings ← overrides; the
 * pipeline is the scene's systems (checked); then setup(world, params).
 * @param {Scene} scene
 * `extraSystems` are appended to the scene's own (the browser app adds its render, input and
 * audio systems this way, so headless runs never load PixiJS).
 * @param {{ params?: Record<string, unknown>, settings?: Partial<import('./settings.js').WorldSettings>, extraSystems?: readonly import('./pipeline.js').System[] }} [options]
 */
export function loadScene(scene, options = {}) {
  return loadSceneAs('loadScene', scene, options)
}

/**
 * loadScene for a public function `where` (loadScene, runScene): what it checks before the
 * scene's setup runs throws naming `where`.
 * @param {string} where @param {Scene} scene
 * @param {{ params?: Record<string, unknown>, settings?: Partial<import('./settings.js').WorldSettings>, extraSystems?: readonly import('./pipeline.js').System[] }} [options]
 */
export function loadSceneAs(where, scene, options = {}) {
  if (
    !scene ||
    typeof scene !== 'object' ||
    typeof scene.setup !== 'function' ||
    !Array.isArray(scene.systems)
  )
    throw new Error(`${where}: not a scene: ${show(scene)}`)
  checkOptions(where, options, ['params', 'settings', 'extraSystems'])
  if (options.settings !== undefined && (options.settings === null || typeof options.settings !== 'object'))
    throw new Error(`${where}: settings must be an object, got ${show(options.settings)}`)
  if (options.extraSystems !== undefined && !Array.isArray(options.extraSystems))
    throw new Error(`${where}: extraSystems must be an array of systems, got ${show(options.extraSystems)}`)
  const merged = { ...(scene.settings ?? {}), ...(options.settings ?? {}) }
  const params = paramsOf(where, scene, options.params)
  resolveSettings(merged, where)
  const world = createPhysicsWorld(merged)
  world.scene = scene
  world.params = params
  attachPipelineAs(where, world, [...scene.systems, ...(options.extraSystems ?? [])])
  scene.setup(world, params)
  return world
}

/**
 * Run every system's teardown (the render system frees its display objects).
 * @param {import('./world.js').PhysicsWorld} world
 */
export function unloadScene(world) {
  checkWorld('unloadScene', world)
  for (const s of world.pipeline?.systems ?? []) s.teardown?.(world)
  world.pipeline = null
}

/**
 * Raise the world's substeps to the scene's own stability floor (scene.minSubsteps), for the
 * gallery, runScene (unless told minSubsteps: false), the CLI and the parameter-range test: every
 * value a control offers must run. Worlds built by loadScene alone keep exactly the settings they
 * asked for. The floor may exceed the 1..64
 * range resolveSettings accepts from users; the step itself runs any count.
 * @param {import('./world.js').PhysicsWorld} world a world loadScene built
 * @returns {number} the substeps now in force
 */
export function applyMinSubsteps(world) {
  const scene = world.scene
  const n = scene?.minSubsteps?.(world.params, world.settings) ?? 0
  if (Number.isInteger(n) && n > world.settings.substeps) world.settings.substeps = n
  return world.settings.substeps
}
