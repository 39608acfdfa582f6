// The game camera (src/render/follow-camera.js), headless with fixed fake frame times: the dead
// zone, the look-ahead, the clamp to the level, framing a region, frame-rate independence, and
// the user's pan holding it off until they leave the view alone.
import { describe, expect, it } from 'vitest'
import { createCamera, panCamera, toScreenX, toWorldX, toWorldY } from '../src/render/camera.js'
import { clampViewCenter, createFollowCamera, updateFollowCamera } from '../src/render/follow-camera.js'

/** the world x at the centre of the canvas @param {import('../src/render/camera.js').Camera} cam */
const centreX = (cam) => toWorldX(cam, cam.width / 2)
/** @param {import('../src/render/camera.js').Camera} cam */
const centreY = (cam) => toWorldY(cam, cam.height / 2)

const LEVEL = { minX: -5, minY: -8, maxX: 35, maxY: 2 }

describe('follow camera', () => {
  it('snaps to the first shot, then a target moving inside the dead zone does not move the view', () => {
    const cam = createCamera(800, 500)
    const fc = createFollowCamera({ deadZoneX: 1.5, deadZoneY: 1, lookAhead: 0 })
    updateFollowCamera(fc, cam, { x: 10, y: -1, width: 16, height: 10 }, 1 / 60)
    expect(centreX(cam)).toBeCloseTo(10, 9)
    expect(centreY(cam)).toBeCloseTo(-1, 9)
    expect(cam.scale).toBeCloseTo(50, 9) // min(800/16, 500/10)
    const x0 = cam.x,
      y0 = cam.y
    for (let i = 0; i < 120; i++) {
      const t = i / 60
      updateFollowCamera(fc, cam, { x: 10 + 1.4 * Math.sin(3 * t), y: -1 + 0.9 * Math.sin(5 * t) }, 1 / 60)
    }
    expect(cam.x).toBe(x0)
    expect(cam.y).toBe(y0)
  })

  it('a target leaving the dead zone drags it: the view settles with the target at its edge', () => {
    const cam = createCamera(800, 500)
    const fc = createFollowCamera({ deadZoneX: 1.5, lookAhead: 0, smoothing: 0.2 })
    updateFollowCamera(fc, cam, { x: 0, y: 0 }, 1 / 60)
    for (let i = 0; i < 600; i++) updateFollowCamera(fc, cam, { x: 5, y: 0 }, 1 / 60)
    expect(centreX(cam)).toBeCloseTo(5 - 1.5, 6)
    for (let i = 0; i < 600; i++) updateFollowCamera(fc, cam, { x: -5, y: 0 }, 1 / 60)
    expect(centreX(cam)).toBeCloseTo(-5 + 1.5, 6)
  })

  it('looks ahead along the velocity, capped at maxLookAhead, and eases (no jump on the first moving frame)', () => {
    const cam = createCamera(800, 500)
    const fc = createFollowCamera({ deadZoneX: 1, lookAhead: 0.5, maxLookAhead: 2, smoothing: 0.2 })
    updateFollowCamera(fc, cam, { x: 0, y: 0, vx: 0 }, 1 / 60)
    // walking right at 3 m/s for 5 s: the view leads by min(0.5 · 3, 2) = 1.5 m, less the dead zone
    let x = 0
    let firstStep = 0
    for (let i = 0; i < 300; i++) {
      x += 3 / 60
      const before = centreX(cam)
      updateFollowCamera(fc, cam, { x, y: 0, vx: 3 }, 1 / 60)
      if (i === 0) firstStep = centreX(cam) - before
    }
    expect(Math.abs(firstStep)).toBeLessThan(0.05)
    // the view's centre runs ahead of the player: x + 1.5 − 1 (the dead zone's trailing edge),
    // less the lag of the easing behind a target moving at 3 m/s (τ · v = 0.6 m)
    expect(centreX(cam) - x).toBeCloseTo(1.5 - 1 - 0.2 * 3, 1)
    // running at 10 m/s the lead is capped at 2 m
    for (let i = 0; i < 300; i++) {
      x += 10 / 60
      updateFollowCamera(fc, cam, { x, y: 0, vx: 10 }, 1 / 60)
    }
    expect(fc.leadX).toBeCloseTo(2, 3)
    // standing still the lead eases back to 0
    for (let i = 0; i < 600; i++) updateFollowCamera(fc, cam, { x, y: 0, vx: 0 }, 1 / 60)
    expect(Math.abs(fc.leadX)).toBeLessThan(1e-6)
  })

  it('never shows beyond the level: clamped at both ends, centred on a level smaller than the view', () => {
    const cam = createCamera(800, 500)
    const fc = createFollowCamera()
    const shot = { x: -4.5, y: -1, width: 16, height: 10, bounds: LEVEL }
    for (let i = 0; i < 120; i++) updateFollowCamera(fc, cam, shot, 1 / 60)
    // 50 px/m: the view is 16 m × 10 m, its left edge on the level's
    expect(toWorldX(cam, 0)).toBeCloseTo(LEVEL.minX, 9)
    expect(toWorldY(cam, cam.height)).toBeCloseTo(LEVEL.maxY, 9)
    shot.x = 34.5
    for (let i = 0; i < 600; i++) updateFollowCamera(fc, cam, shot, 1 / 60)
    expect(toWorldX(cam, cam.width)).toBeCloseTo(LEVEL.maxX, 6)
    expect(clampViewCenter(3, 10, 0, 4)).toBe(2)
  })

  it('frames a region whole (with the canvas the overlays leave free)', () => {
    const cam = createCamera(390, 700)
    const fc = createFollowCamera()
    const frame = { minX: 5, minY: -4, maxX: 11, maxY: 0 }
    updateFollowCamera(fc, cam, { frame }, 1 / 60, { top: 60 })
    expect(cam.scale).toBeCloseTo((390 * 0.92) / 6, 9)
    expect(toScreenX(cam, 8)).toBeCloseTo(195, 9)
    expect(centreY(cam)).toBeCloseTo(-2 - 30 / cam.scale, 9) // centred in the 640 px below the inset
  })

  it('is frame-rate independent: the same second at 60, 30, 144 fps and an uneven mix ends in the same view', () => {
    const runs = [
      Array(60).fill(1 / 60),
      Array(30).fill(1 / 30),
      Array(144).fill(1 / 144),
      Array(15)
        .fill([1 / 30, 1 / 60, 1 / 120, 1 / 120])
        .flat(),
    ]
    const sums = runs.map((r) => r.reduce((a, b) => a + b, 0))
    for (const s of sums) expect(s).toBeCloseTo(1, 9)
    // a jump to a still target (a respawn), then frames
    const still = runs.map((dts) => {
      const cam = createCamera(800, 500)
      const fc = createFollowCamera({ smoothing: 0.3, deadZoneX: 1 })
      updateFollowCamera(fc, cam, { x: 0, y: 0, width: 16, height: 10 }, 1 / 60)
      for (const dt of dts) updateFollowCamera(fc, cam, { x: 12, y: -3, width: 8, height: 5 }, dt)
      return [centreX(cam), centreY(cam), cam.scale]
    })
    for (const v of still) {
      expect(v[0]).toBeCloseTo(still[0][0], 9)
      expect(v[1]).toBeCloseTo(still[0][1], 9)
      expect(v[2]).toBeCloseTo(still[0][2], 9)
    }
    // and it moved most of the way: 1 − e^(−1/0.3) = 96 % of the 11 m past the dead zone
    expect(still[0][0]).toBeCloseTo(11 * (1 - Math.exp(-1 / 0.3)), 6)
    // a target moving at 6 m/s with look-ahead: the frame rates agree within what sampling the
    // target once a frame costs any easing (the lag behind a ramp is v·τ − v·dt/2: half a frame's
    // travel, 8 cm between 30 and 144 fps); a fixed fraction per frame would differ by metres
    const moving = runs.map((dts) => {
      const cam = createCamera(800, 500)
      const fc = createFollowCamera({ smoothing: 0.25, lookAhead: 0.4 })
      updateFollowCamera(fc, cam, { x: 0, y: 0, vx: 6 }, 1 / 60)
      let t = 0
      for (const dt of dts) {
        t += dt
        updateFollowCamera(fc, cam, { x: 6 * t, y: 0, vx: 6 }, dt)
      }
      return centreX(cam)
    })
    for (const x of moving) expect(Math.abs(x - moving[0])).toBeLessThan(0.5 * 6 * (1 / 30 - 1 / 144))
  })

  it("the user's pan wins until they leave it alone for resumeAfter s; then the game camera eases back", () => {
    const cam = createCamera(800, 500)
    const fc = createFollowCamera({ resumeAfter: 2, smoothing: 0.2 })
    const shot = { x: 3, y: 0 }
    updateFollowCamera(fc, cam, shot, 1 / 60)
    panCamera(cam, 200, 0) // 4 m
    const panned = cam.x
    for (let i = 0; i < 60; i++) expect(updateFollowCamera(fc, cam, shot, 1 / 60)).toBe(false)
    panCamera(cam, 50, 0) // another pan restarts the wait
    for (let i = 0; i < 100; i++) updateFollowCamera(fc, cam, shot, 1 / 60)
    expect(cam.x).toBe(panned + 50)
    let back = false
    for (let i = 0; i < 60 && !back; i++) back = updateFollowCamera(fc, cam, shot, 1 / 60)
    expect(back).toBe(true)
    expect(cam.userMoved).toBe(false)
    // eased from the user's view, not jumped
    expect(Math.abs(centreX(cam) - (3 - 5))).toBeLessThan(0.5)
    for (let i = 0; i < 300; i++) updateFollowCamera(fc, cam, shot, 1 / 60)
    expect(centreX(cam)).toBeCloseTo(3, 6)
  })

  it('names a bad option', () => {
    expect(() => createFollowCamera({ smoothing: -1 })).toThrow(/createFollowCamera: smoothing .* got -1/)
    expect(() => createFollowCamera(/** @type {any} */ ({ deadzone: 1 }))).toThrow(
      /unknown option 'deadzone'/,
    )
  })
})
