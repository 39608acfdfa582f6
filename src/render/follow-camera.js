/**
 * A game camera: follows a body (a dead zone, a look-ahead, smoothed, kept inside the level) or
 * frames a region on demand, by writing the gallery camera (src/render/camera.js) each frame.
 * Pure math on plain objects, no PixiJS, so it is unit-tested headless with fake frame times.
 *
 *   const follow = createFollowCamera({ deadZoneX: 1.5, lookAhead: 0.5 })
 *   // each frame, with the real frame time dt (s):
 *   updateFollowCamera(follow, camera, { x, y, vx, vy, width: 14, height: 9, bounds }, dt)
 *   updateFollowCamera(follow, camera, { frame: { minX, minY, maxX, maxY } }, dt)
 *
 * The follow point: the target led by its velocity (lead = lookAhead · v, at most maxLookAhead
 * m, itself eased), then a dead zone: the focus moves only as far as keeps that point within
 * ±deadZone of it, so small steps and jumps do not shake the view. The view centre and the
 * scale ease towards the focus (or the framed region) exponentially: each frame closes a
 * fraction 1 − exp(−dt/τ) of the gap, so 60 frames of 1/60 s end where 30 frames of 1/30 s do
 * (frame-rate independent; the scale eases in log space). The view is then clamped so it shows
 * nothing outside `bounds` (centred on them when it is larger than they are).
 *
 * The user's own pan and zoom win: a camera that changed since this module last wrote it, with
 * camera.userMoved set (panCamera, zoomCameraAt), is left alone until the user has not touched it
 * for resumeAfter s; then the game camera eases back from wherever the user left it. A camera
 * that changed without userMoved was refitted (R, a resize): the game camera jumps to its shot.
 */

/**
 * @typedef {import('./camera.js').Camera} Camera
 * @typedef {import('./camera.js').Bounds} Bounds
 * @typedef {import('./camera.js').Insets} Insets
 */

/** @typedef {import('../scene.js').CameraShot} CameraShot  what a game asks its camera to show this frame */

/**
 * @typedef {object} FollowOptions
 * @property {number} [deadZoneX]     half-width of the dead zone, m (default 1.5)
 * @property {number} [deadZoneY]     half-height, m (default 1)
 * @property {number} [lookAhead]     s of the target's velocity the view leads by (default 0.4)
 * @property {number} [maxLookAhead]  m, the most the lead can be (default 3)
 * @property {number} [smoothing]     τ of the view's easing, s (default 0.25; 0 snaps)
 * @property {number} [leadSmoothing] τ of the lead's easing, s (default 0.5)
 * @property {number} [resumeAfter]   s after the user's last pan or zoom before the game camera takes over again (default 3)
 */

/**
 * The follow camera's state (one per game view).
 * @typedef {object} FollowCamera
 * @property {Required<FollowOptions>} options
 * @property {boolean} started   a first shot has been taken (the next one eases; before it, snaps)
 * @property {number} focusX     the dead zone's centre, m
 * @property {number} focusY
 * @property {number} leadX      the current (eased) look-ahead, m
 * @property {number} leadY
 * @property {number} centerX    the view centre, m
 * @property {number} centerY
 * @property {number} scale      px per m
 * @property {number} hold       s left before the game camera takes over from the user again
 * @property {number} lastX      what this module last wrote into the camera (a change means someone else moved it)
 * @property {number} lastY
 * @property {number} lastScale
 */

/**
 * @param {FollowOptions} [options]
 * @returns {FollowCamera}
 */
export function createFollowCamera(options = {}) {
  /** @type {Required<FollowOptions>} */
  const o = {
    deadZoneX: 1.5,
    deadZoneY: 1,
    lookAhead: 0.4,
    maxLookAhead: 3,
    smoothing: 0.25,
    leadSmoothing: 0.5,
    resumeAfter: 3,
  }
  for (const [k, v] of Object.entries(options)) {
    if (!(k in o)) throw new Error(`createFollowCamera: unknown option '${k}'`)
    if (typeof v !== 'number' || !(v >= 0) || !Number.isFinite(v))
      throw new Error(`createFollowCamera: ${k} must be a finite number >= 0, got ${v}`)
    o[/** @type {keyof FollowOptions} */ (k)] = v
  }
  return {
    options: o,
    started: false,
    focusX: 0,
    focusY: 0,
    leadX: 0,
    leadY: 0,
    centerX: 0,
    centerY: 0,
    scale: 1,
    hold: 0,
    lastX: Number.NaN,
    lastY: Number.NaN,
    lastScale: Number.NaN,
  }
}

/**
 * The fraction of the gap an exponential approach with time constant tau closes in dt.
 * @param {number} dt s @param {number} tau s (0: all of it)
 * @returns {number} 0..1
 */
export function easeFraction(dt, tau) {
  if (!(tau > 0)) return 1
  if (!(dt > 0)) return 0
  return 1 - Math.exp(-dt / tau)
}

/**
 * Move a dead zone's centre the least that puts `target` within ±half of it.
 * @param {number} focus @param {number} target @param {number} half
 * @returns {number} the new centre
 */
export function deadZoneFocus(focus, target, half) {
  if (target > focus + half) return target - half
  if (target < focus - half) return target + half
  return focus
}

/**
 * Clamp a view centre so the view (±halfView around it) stays within [min, max]; a view wider
 * than the range is centred on it.
 * @param {number} center @param {number} halfView @param {number} min @param {number} max
 * @returns {number}
 */
export function clampViewCenter(center, halfView, min, max) {
  if (max - min <= 2 * halfView) return 0.5 * (min + max)
  return Math.min(max - halfView, Math.max(min + halfView, center))
}

/**
 * One frame of the game camera: ease the view towards `shot` and write it into `cam`.
 * @param {FollowCamera} fc
 * @param {Camera} cam          the gallery camera (its width and height are the canvas size)
 * @param {CameraShot} shot
 * @param {number} dt           real time since the last frame, s
 * @param {Insets} [inset]      canvas px covered by overlays: the shot is framed in the rest
 * @returns {boolean} whether the camera was written (false while the user holds the view)
 */
export function updateFollowCamera(fc, cam, shot, dt, inset = {}) {
  const o = fc.options
  const moved = cam.x !== fc.lastX || cam.y !== fc.lastY || cam.scale !== fc.lastScale
  if (cam.userMoved) {
    // the user panned or zoomed: theirs until they leave it alone for resumeAfter s
    if (moved) {
      fc.hold = o.resumeAfter
      fc.lastX = cam.x
      fc.lastY = cam.y
      fc.lastScale = cam.scale
    }
    fc.hold -= dt
    if (fc.hold > 0) return false
    cam.userMoved = false
    fc.hold = 0
    // ease back from the user's view
    fc.scale = cam.scale
    fc.centerX = (cam.width / 2 - cam.x) / cam.scale
    fc.centerY = (cam.height / 2 - cam.y) / cam.scale
  } else if (moved && fc.started) {
    fc.started = false // refitted (R, a resize): take the shot at once
  }
  const area = freeArea(cam.width, cam.height, inset)
  const snap = shot.snap === true || !fc.started
  // the wanted scale and centre
  let scale, cx, cy
  if (shot.frame) {
    const f = shot.frame
    const usable = 0.92
    scale = Math.min(
      (area.w * usable) / Math.max(f.maxX - f.minX, 1e-6),
      (area.h * usable) / Math.max(f.maxY - f.minY, 1e-6),
    )
    cx = 0.5 * (f.minX + f.maxX)
    cy = 0.5 * (f.minY + f.maxY)
  } else {
    const tx = shot.x ?? fc.focusX,
      ty = shot.y ?? fc.focusY
    scale = Math.min(area.w / Math.max(shot.width ?? 16, 1e-6), area.h / Math.max(shot.height ?? 10, 1e-6))
    const m = o.maxLookAhead
    const wantX = Math.max(-m, Math.min(m, o.lookAhead * (shot.vx ?? 0))),
      wantY = Math.max(-m, Math.min(m, o.lookAhead * (shot.vy ?? 0)))
    if (snap) {
      fc.leadX = wantX
      fc.leadY = wantY
      fc.focusX = tx + wantX
      fc.focusY = ty + wantY
    } else {
      const kl = easeFraction(dt, o.leadSmoothing)
      fc.leadX += (wantX - fc.leadX) * kl
      fc.leadY += (wantY - fc.leadY) * kl
      fc.focusX = deadZoneFocus(fc.focusX, tx + fc.leadX, o.deadZoneX)
      fc.focusY = deadZoneFocus(fc.focusY, ty + fc.leadY, o.deadZoneY)
    }
    cx = fc.focusX
    cy = fc.focusY
  }
  if (!(scale > 0) || !Number.isFinite(scale)) scale = fc.started ? fc.scale : cam.scale
  const k = snap ? 1 : easeFraction(dt, o.smoothing)
  // in log space: a zoom from 20 to 80 px/m passes 40 halfway (exp(0) = 1: a held scale stays exact)
  fc.scale = snap ? scale : fc.scale * Math.exp((Math.log(scale) - Math.log(fc.scale)) * k)
  fc.centerX += (cx - fc.centerX) * k
  fc.centerY += (cy - fc.centerY) * k
  if (snap) {
    fc.centerX = cx
    fc.centerY = cy
  }
  const b = shot.bounds
  if (b) {
    fc.centerX = clampViewCenter(fc.centerX, area.w / 2 / fc.scale, b.minX, b.maxX)
    fc.centerY = clampViewCenter(fc.centerY, area.h / 2 / fc.scale, b.minY, b.maxY)
  }
  fc.started = true
  cam.scale = fc.scale
  cam.x = area.x + area.w / 2 - fc.scale * fc.centerX
  cam.y = area.y + area.h / 2 - fc.scale * fc.centerY
  fc.lastX = cam.x
  fc.lastY = cam.y
  fc.lastScale = cam.scale
  return true
}

/**
 * The part of the canvas not covered by overlays (an inset that would leave less than half of
 * an axis is ignored on it, as fitCamera does).
 * @param {number} width @param {number} height @param {Insets} ins
 * @returns {{ x: number, y: number, w: number, h: number }}
 */
function freeArea(width, height, ins) {
  const left = Math.max(ins.left ?? 0, 0),
    right = Math.max(ins.right ?? 0, 0),
    top = Math.max(ins.top ?? 0, 0),
    bottom = Math.max(ins.bottom ?? 0, 0)
  const useX = width - left - right >= width / 2
  const useY = height - top - bottom >= height / 2
  return {
    x: useX ? left : 0,
    y: useY ? top : 0,
    w: Math.max(useX ? width - left - right : width, 1),
    h: Math.max(useY ? height - top - bottom : height, 1),
  }
}

/**
 * The free part of a canvas as a rectangle (the gallery's RenderView.free).
 * @param {number} width @param {number} height @param {Insets} inset
 * @returns {{ x: number, y: number, width: number, height: number }}
 */
export function freeRect(width, height, inset) {
  const a = freeArea(width, height, inset)
  return { x: a.x, y: a.y, width: a.w, height: a.h }
}
