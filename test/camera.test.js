import { describe, expect, it } from 'vitest'
import {
  MAX_SCALE,
  createCamera,
  fitCamera,
  panCamera,
  resizeCamera,
  toScreenX,
  toScreenY,
  toWorldX,
  toWorldY,
  wheelZoomFactor,
  zoomCameraAt,
} from '../src/render/camera.js'

describe('camera', () => {
  it('world ↔ screen round trip, +y down in both', () => {
    const c = createCamera(800, 600, 50)
    expect(toScreenX(c, 0)).toBe(400)
    expect(toScreenY(c, 2)).toBe(400) // 2 m below the origin is 100 px lower
    expect(toWorldX(c, toScreenX(c, -3.25))).toBeCloseTo(-3.25, 12)
    expect(toWorldY(c, toScreenY(c, 7.5))).toBeCloseTo(7.5, 12)
  })

  it('fit puts the bounds inside the canvas, centred, limited by the tighter axis', () => {
    const c = createCamera(1, 1)
    const b = { minX: -5, minY: -1, maxX: 5, maxY: 6 }
    fitCamera(c, b, 1000, 500, 0)
    expect(c.scale).toBeCloseTo(500 / 7, 12) // height limits: 7 m into 500 px
    expect(toScreenY(c, -1)).toBeCloseTo(0, 9)
    expect(toScreenY(c, 6)).toBeCloseTo(500, 9)
    expect((toScreenX(c, -5) + toScreenX(c, 5)) / 2).toBeCloseTo(500, 9)
    fitCamera(c, b, 1000, 500, 0.1)
    expect(toScreenY(c, -1)).toBeCloseTo(50, 9)
    expect(c.userMoved).toBe(false)
    // a 300 px panel on the right: the bounds are centred in the 700 px left of it
    fitCamera(c, { minX: -1, minY: -1, maxX: 1, maxY: 1 }, 1000, 500, 0, 300)
    expect(c.scale).toBeCloseTo(250, 12)
    expect((toScreenX(c, -1) + toScreenX(c, 1)) / 2).toBeCloseTo(350, 9)
  })

  it('zoom keeps the world point under the cursor fixed, and is clamped', () => {
    const c = createCamera(800, 600, 50)
    const wx = toWorldX(c, 123),
      wy = toWorldY(c, 456)
    zoomCameraAt(c, 3, 123, 456)
    expect(c.scale).toBe(150)
    expect(toWorldX(c, 123)).toBeCloseTo(wx, 12)
    expect(toWorldY(c, 456)).toBeCloseTo(wy, 12)
    expect(c.userMoved).toBe(true)
    zoomCameraAt(c, 1e9, 0, 0)
    expect(c.scale).toBe(MAX_SCALE)
    zoomCameraAt(c, Number.NaN, 0, 0)
    expect(c.scale).toBe(MAX_SCALE)
  })

  it('pan moves the view by screen pixels; resize keeps the view centre', () => {
    const c = createCamera(800, 600, 50)
    panCamera(c, 10, -20)
    expect(toScreenX(c, 0)).toBe(410)
    expect(toScreenY(c, 0)).toBe(280)
    const cx = toWorldX(c, 400),
      cy = toWorldY(c, 300)
    resizeCamera(c, 1000, 400)
    expect(toWorldX(c, 500)).toBeCloseTo(cx, 12)
    expect(toWorldY(c, 200)).toBeCloseTo(cy, 12)
  })

  it('wheel: scrolling down zooms out, up zooms in, line mode is scaled', () => {
    expect(wheelZoomFactor(100, 0)).toBeLessThan(1)
    expect(wheelZoomFactor(-100, 0)).toBeGreaterThan(1)
    expect(wheelZoomFactor(3, 1)).toBeCloseTo(wheelZoomFactor(99, 0), 12)
    expect(wheelZoomFactor(100, 0) * wheelZoomFactor(-100, 0)).toBeCloseTo(1, 12)
  })
})
