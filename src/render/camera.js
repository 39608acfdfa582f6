/**
 * The gallery camera: world metres → canvas CSS pixels. Pure math on a small plain object, so
 * it is unit-tested headless and shared by the render systems, the input handlers and the tests.
 *
 *   screenX = x + scale · worldX,   screenY = y + scale · worldY
 *
 * `scale` is pixels per metre (the scene's pixelsPerMeter times the user's zoom); (x, y) is where
 * the world origin lands on the canvas. +y is down in both spaces, so there is no flip.
 */

/** Zoom limits, px/m: from a 2 km wide view on a phone down to millimetre detail. */
export const MIN_SCALE = 0.5
export const MAX_SCALE = 20000

/**
 * @typedef {object} Camera
 * @property {number} scale  px per metre
 * @property {number} x      canvas px of world x = 0
 * @property {number} y      canvas px of world y = 0
 * @property {number} width  canvas width, CSS px
 * @property {number} height canvas height, CSS px
 * @property {boolean} userMoved  the user panned or zoomed since the last fit (resize then keeps the view centre instead of refitting)
 */

/**
 * @typedef {{minX: number, minY: number, maxX: number, maxY: number}} Bounds  metres
 */

/**
 * A camera centred on the world origin at `pixelsPerMeter`.
 * @param {number} width CSS px
 * @param {number} height CSS px
 * @param {number} [pixelsPerMeter]
 * @returns {Camera}
 */
export function createCamera(width, height, pixelsPerMeter = 50) {
  return { scale: pixelsPerMeter, x: width / 2, y: height / 2, width, height, userMoved: false }
}

/**
 * @typedef {{ top?: number, right?: number, bottom?: number, left?: number }} Insets  CSS px of the
 *   canvas covered by overlays (panel, HUD, toolbar) on each side
 */

/**
 * Fit `bounds` into the canvas with a margin (fraction of each side), centred in the part of
 * the canvas not covered by overlays: `inset` is the px kept free on the right (a number, e.g.
 * the control panel) or on each side (an Insets object).
 * @param {Camera} cam
 * @param {Bounds | undefined} bounds  when absent, a 20 m × 12 m view centred on the origin
 * @param {number} width CSS px
 * @param {number} height CSS px
 * @param {number} [margin] 0..0.5, default 0.04
 * @param {number | Insets} [inset] CSS px kept free, default 0
 * @returns {Camera} the same camera
 */
export function fitCamera(cam, bounds, width, height, margin = 0.04, inset = 0) {
  const b = bounds ?? { minX: -10, minY: -6, maxX: 10, maxY: 6 }
  const ins = typeof inset === 'number' ? { right: inset } : inset
  const left = Math.max(ins.left ?? 0, 0),
    right = Math.max(ins.right ?? 0, 0),
    top = Math.max(ins.top ?? 0, 0),
    bottom = Math.max(ins.bottom ?? 0, 0)
  const bw = Math.max(b.maxX - b.minX, 1e-6)
  const bh = Math.max(b.maxY - b.minY, 1e-6)
  // an inset that would leave less than half the canvas is ignored on that axis (tiny screens)
  const useX = width - left - right >= width / 2
  const useY = height - top - bottom >= height / 2
  const x0 = useX ? left : 0,
    y0 = useY ? top : 0
  const w = Math.max(useX ? width - left - right : width, 1),
    h = Math.max(useY ? height - top - bottom : height, 1)
  const usable = 1 - 2 * margin
  cam.scale = clampScale(Math.min((w * usable) / bw, (h * usable) / bh))
  cam.x = x0 + w / 2 - cam.scale * (0.5 * (b.minX + b.maxX))
  cam.y = y0 + h / 2 - cam.scale * (0.5 * (b.minY + b.maxY))
  cam.width = width
  cam.height = height
  cam.userMoved = false
  return cam
}

/**
 * The canvas changed size: keep the world point at the centre of the view where it was.
 * @param {Camera} cam
 * @param {number} width
 * @param {number} height
 * @returns {Camera}
 */
export function resizeCamera(cam, width, height) {
  cam.x += (width - cam.width) / 2
  cam.y += (height - cam.height) / 2
  cam.width = width
  cam.height = height
  return cam
}

/**
 * @param {number} s
 * @returns {number}
 */
export function clampScale(s) {
  return Math.min(MAX_SCALE, Math.max(MIN_SCALE, s))
}

/**
 * World x (m) → canvas x (CSS px).
 * @param {Camera} cam @param {number} wx
 * @returns {number}
 */
export function toScreenX(cam, wx) {
  return cam.x + cam.scale * wx
}

/**
 * World y (m) → canvas y (CSS px).
 * @param {Camera} cam @param {number} wy
 * @returns {number}
 */
export function toScreenY(cam, wy) {
  return cam.y + cam.scale * wy
}

/**
 * Canvas x (CSS px) → world x (m).
 * @param {Camera} cam @param {number} sx
 * @returns {number}
 */
export function toWorldX(cam, sx) {
  return (sx - cam.x) / cam.scale
}

/**
 * Canvas y (CSS px) → world y (m).
 * @param {Camera} cam @param {number} sy
 * @returns {number}
 */
export function toWorldY(cam, sy) {
  return (sy - cam.y) / cam.scale
}

/**
 * Move the view by a screen displacement (drag).
 * @param {Camera} cam @param {number} dx CSS px @param {number} dy CSS px
 * @returns {Camera}
 */
export function panCamera(cam, dx, dy) {
  cam.x += dx
  cam.y += dy
  cam.userMoved = true
  return cam
}

/**
 * Zoom by `factor` keeping the world point under the canvas point (sx, sy) fixed (wheel, pinch).
 * @param {Camera} cam @param {number} factor >0 (2 = twice as close) @param {number} sx @param {number} sy
 * @returns {Camera}
 */
export function zoomCameraAt(cam, factor, sx, sy) {
  if (!(factor > 0) || !Number.isFinite(factor)) return cam
  const wx = toWorldX(cam, sx),
    wy = toWorldY(cam, sy)
  cam.scale = clampScale(cam.scale * factor)
  cam.x = sx - wx * cam.scale
  cam.y = sy - wy * cam.scale
  cam.userMoved = true
  return cam
}

/**
 * Wheel delta → zoom factor: one notch (100 px in line/pixel mode) zooms by about 12 %.
 * @param {number} deltaY WheelEvent.deltaY (positive: scroll down, zoom out)
 * @param {number} deltaMode WheelEvent.deltaMode (0 px, 1 lines, 2 pages)
 * @returns {number}
 */
export function wheelZoomFactor(deltaY, deltaMode) {
  const px = deltaMode === 1 ? deltaY * 33 : deltaMode === 2 ? deltaY * 400 : deltaY
  return Math.exp(-px * 0.0012)
}

/**
 * The nice length (1, 2 or 5 × 10^n) nearest to `x` on a log scale.
 * @param {number} x > 0
 * @returns {number}
 */
export function niceLength(x) {
  if (!(x > 0) || !Number.isFinite(x)) return 1
  const e = Math.floor(Math.log10(x))
  const base = 10 ** e
  const f = x / base
  const m = f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10
  return m * base
}

/**
 * A length in metres as a short label (cm below 1 m, km from 1000 m).
 * @param {number} m
 * @returns {string}
 */
export function lengthLabel(m) {
  if (m >= 1000) return `${Number((m / 1000).toPrecision(3))} km`
  if (m >= 1) return `${Number(m.toPrecision(3))} m`
  if (m >= 0.01) return `${Number((m * 100).toPrecision(3))} cm`
  return `${Number((m * 1000).toPrecision(3))} mm`
}
