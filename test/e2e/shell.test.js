/**
 * The gallery shell under load and over time: the frame budget (heavy bouncing balls stay
 * responsive), memory across resets, scene switches and editor rebuilds (heap after GC through
 * the DevTools protocol), the camera refit after a parameter change, and the layout at desktop and
 * phone sizes (positions read from the DOM).
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest'
import { PHONE, launchBrowser, openScene, waitForScene, waitFrames } from './harness.js'

/** @type {import('playwright-core').Browser} */
let browser
const baseUrl = inject('baseUrl')
/** the memory tests' window */
const SMALL = { width: 480, height: 360 }

beforeAll(async () => {
  browser = await launchBrowser()
})
afterAll(async () => {
  await browser?.close()
})

/**
 * Type a value into the panel's field labelled `label` and commit it (Enter).
 * @param {import('playwright-core').Page} page @param {string} label @param {string} value
 */
async function setParam(page, label, value) {
  const field = page.locator('.tp-lblv', { hasText: label }).first().locator('input')
  await field.fill(value)
  await field.press('Enter')
}

/**
 * JS heap in use after a full garbage collection, MB.
 * @param {import('playwright-core').CDPSession} cdp
 */
async function heapMB(cdp) {
  for (let i = 0; i < 3; i++) await cdp.send('HeapProfiler.collectGarbage')
  const { usedSize } = await cdp.send('Runtime.getHeapUsage')
  return usedSize / 2 ** 20
}

/**
 * Run `fn` in the page `n` times, an animation frame after each (the render systems build
 * their display objects in a frame).
 * @param {import('playwright-core').Page} page @param {number} n @param {string} what
 */
function repeatInPage(page, n, what) {
  return page.evaluate(
    async ([count, body]) => {
      const fn = new Function(body)
      const frame = () => new Promise((r) => requestAnimationFrame(() => r(undefined)))
      for (let i = 0; i < count; i++) {
        await fn()
        await frame()
      }
    },
    /** @type {[number, string]} */ ([n, what]),
  )
}

describe('frame budget: the heavy bouncing balls keep the page responsive', () => {
  // Headless Chromium draws WebGL in software (SwiftShader): on a loaded 2-core machine a frame's
  // drawing alone takes 100-300 ms, whatever the loop does. The test measures the loop, not the
  // software rasterizer: after the scene is up, the WebGL draw call is stubbed out (the render
  // systems, the HUD and the DOM still run every frame).
  it('150 balls, gravity, restitution 0.5, 25 ms a step: frames keep coming, a Pause click registers within 500 ms, the HUD says the speed', async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'circles')
    try {
      await setParam(page, 'gravity', '10')
      await setParam(page, 'restitution', '0.5')
      await setParam(page, 'balls', '150')
      await page.waitForFunction(() => /** @type {any} */ (window).__bitphys.world?.params.count === 150)
      await page.evaluate(() => {
        const b = /** @type {any} */ (window).__bitphys
        b.app.renderer.render = () => {}
        // the heap of balls costs 1-40 ms per step depending on how it has settled and on the
        // machine's load: a fixed 25 ms more per step makes "the physics costs more than a frame"
        // hold on any machine (the first task of the step busy-waits)
        const task = b.world.pipeline.schedule[0].tasks[0]
        const run = task.fn
        task.fn = (/** @type {any} */ w, /** @type {number} */ h) => {
          const end = performance.now() + 25
          while (performance.now() < end) {}
          run(w, h)
        }
      })
      await page.waitForTimeout(1500)
      const f0 = await page.evaluate(() => /** @type {any} */ (window).__bitphys.frames)
      const t0 = Date.now()
      await page.waitForTimeout(1500)
      const f1 = await page.evaluate(() => /** @type {any} */ (window).__bitphys.frames)
      const fps = (f1 - f0) / ((Date.now() - t0) / 1000)
      const hud = await page.locator('#hud').textContent()
      const c0 = Date.now()
      await page.locator('#tb-pause').click({ timeout: 30000 })
      await page.waitForFunction(() => /** @type {any} */ (window).__bitphys.loop.paused === true, null, {
        polling: 20,
        timeout: 30000,
      })
      const pauseMs = Date.now() - c0
      console.log(`heavy circles: ${fps.toFixed(1)} fps, Pause registered in ${pauseMs} ms; HUD:\n${hud}`)
      expect(pauseMs, 'Pause click to loop.paused, ms').toBeLessThan(500)
      // at least one step a frame: a 25 ms step allows at most 40 fps
      expect(fps, 'frames per second while the physics is over budget').toBeGreaterThan(8)
      // slower than real time, and the HUD says so
      expect(hud).toMatch(/speed +× 0\.\d+ real time/)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })
})

describe('memory: teardown releases what setup made', () => {
  it('maze: heap after 60 resets within 2 MB of the heap after 10; editor rebuilds do not grow it either', async () => {
    // a small window: SwiftShader's drawing cost grows with the pixels (see the frame budget test)
    const { page, errors } = await openScene(browser, baseUrl, 'maze', SMALL)
    const cdp = await page.context().newCDPSession(page)
    try {
      const reset =
        "window.dispatchEvent(new KeyboardEvent('keydown', { code: 'KeyR', key: 'r' })); window.dispatchEvent(new KeyboardEvent('keyup', { code: 'KeyR', key: 'r' }))"
      await repeatInPage(page, 10, reset)
      const h10 = await heapMB(cdp)
      await repeatInPage(page, 50, reset)
      const h60 = await heapMB(cdp)
      // the scene editor rebuilds its world through the same load / unload path: Play, Stop, ...
      await page.locator('#tb-edit').click()
      await page.waitForFunction(() => /** @type {any} */ (window).__bitphys.editor.state.active === true)
      const toggle = 'const e = window.__bitphys.editor; e.state.playing ? e.stop() : e.play()'
      await repeatInPage(page, 10, toggle)
      const e10 = await heapMB(cdp)
      await repeatInPage(page, 50, toggle)
      const e60 = await heapMB(cdp)
      console.log(
        `maze heap: ${h10.toFixed(2)} MB after 10 resets, ${h60.toFixed(2)} MB after 60; editor ${e10.toFixed(2)} MB after 10 rebuilds, ${e60.toFixed(2)} MB after 60`,
      )
      expect(h60 - h10, 'MB grown from 10 to 60 resets').toBeLessThan(2)
      expect(e60 - e10, 'MB grown from 10 to 60 editor rebuilds').toBeLessThan(2)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })

  it('switching between two scenes 40 times grows the heap by less than 1 MB after the first 10', async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'pendulum', SMALL)
    const cdp = await page.context().newCDPSession(page)
    try {
      const ids = ['pyramid', 'pendulum']
      const switches = async (/** @type {number} */ n) => {
        for (let i = 0; i < n; i++) {
          const id = ids[i % 2]
          await page.evaluate((h) => {
            location.hash = h
          }, `#/${id}`)
          await waitForScene(page, id)
          await waitFrames(page, 2)
        }
      }
      await switches(10)
      const s10 = await heapMB(cdp)
      await switches(30)
      const s40 = await heapMB(cdp)
      console.log(`switches heap: ${s10.toFixed(2)} MB after 10, ${s40.toFixed(2)} MB after 40`)
      expect(s40 - s10, 'MB grown from 10 to 40 scene switches').toBeLessThan(1)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })
})

/**
 * The camera state.
 * @param {import('playwright-core').Page} page
 */
const cam = (page) =>
  page.evaluate(() => {
    const c = /** @type {any} */ (window).__bitphys.camera
    return { scale: c.scale, x: c.x, y: c.y }
  })

/**
 * Press F (fit the view) and return the camera after it.
 * @param {import('playwright-core').Page} page
 */
async function fitted(page) {
  await page.evaluate(() => window.dispatchEvent(new KeyboardEvent('keydown', { code: 'KeyF', key: 'f' })))
  await waitFrames(page, 1)
  return cam(page)
}

/** @param {{ scale: number, x: number, y: number }} a @param {{ scale: number, x: number, y: number }} b */
const offBy = (a, b) =>
  Math.max(Math.abs(a.x - b.x), Math.abs(a.y - b.y), 100 * Math.abs(a.scale / b.scale - 1))

describe('camera: a parameter change refits; the first frame is the fit', () => {
  it('pyramid: a bottom row of 60 refits to the fit of the new pyramid; not after the user zoomed', async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'pyramid')
    try {
      const before = await cam(page)
      await setParam(page, 'bottom row', '60')
      await page.waitForFunction(() => /** @type {any} */ (window).__bitphys.world?.params.base === 60)
      await waitFrames(page, 2)
      const after = await cam(page)
      const fit = await fitted(page)
      console.log(
        `pyramid camera scale: ${before.scale.toFixed(2)} px/m at load, ${after.scale.toFixed(2)} after bottom row 60, fit ${fit.scale.toFixed(2)}`,
      )
      expect(offBy(after, fit), 'camera after the change vs fit (px, or % of scale)').toBeLessThan(1)
      // zoomed by the user: a change keeps the view
      const box = await page.locator('#canvas-host canvas').boundingBox()
      await page.mouse.move((box?.x ?? 0) + 300, (box?.y ?? 0) + 300)
      await page.mouse.wheel(0, -300)
      await waitFrames(page, 2)
      const zoomed = await cam(page)
      await setParam(page, 'bottom row', '20')
      await page.waitForFunction(() => /** @type {any} */ (window).__bitphys.world?.params.base === 20)
      await waitFrames(page, 2)
      expect(await cam(page)).toEqual(zoomed)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })

  it('phone: the first frame is framed as a refit (F) frames it', async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'pendulum', PHONE)
    try {
      const first = await cam(page)
      const fit = await fitted(page)
      console.log(`phone first frame vs refit: off by ${offBy(first, fit).toFixed(1)} px`)
      expect(offBy(first, fit)).toBeLessThan(1)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })
})

/** @param {import('playwright-core').Page} page @param {string} sel */
const box = (page, sel) =>
  page.evaluate((s) => {
    const r = /** @type {HTMLElement} */ (document.querySelector(s)).getBoundingClientRect()
    return { left: r.left, top: r.top, right: r.right, bottom: r.bottom }
  }, sel)

/** @param {{ left: number, top: number, right: number, bottom: number }} a @param {{ left: number, top: number, right: number, bottom: number }} b */
const overlap = (a, b) => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom

describe('layout at 1280 × 800 and on a phone', () => {
  it("desktop: the pendulum's metrics and first plot show without scrolling the sidebar; a narrow window collapses the panel", async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'pendulum')
    try {
      await page.waitForSelector('#plots .plot canvas')
      await page.waitForSelector('#metrics td')
      const plot = await box(page, '#plots .plot')
      const row = await box(page, '#metrics tr')
      console.log(
        `desktop sidebar: first plot ${plot.top.toFixed(0)}-${plot.bottom.toFixed(0)} px, first metric row at ${row.top.toFixed(0)} px`,
      )
      expect(plot.bottom, 'first plot bottom, px').toBeLessThanOrEqual(800)
      expect(row.bottom, 'first metric row bottom, px').toBeLessThanOrEqual(800)
      // the window shrinks to 500 × 400: the panel collapses, the HUD is whole and clear of it
      await page.setViewportSize({ width: 500, height: 400 })
      await waitFrames(page, 5)
      const panel = await box(page, '#panel')
      const hud = await box(page, '#hud')
      const stage = await box(page, '#stage')
      console.log(`500 × 400: panel ${JSON.stringify(panel)}, HUD ${JSON.stringify(hud)}`)
      expect(panel.bottom - panel.top, 'panel height (collapsed: its title bar)').toBeLessThan(60)
      expect(overlap(panel, hud), 'panel over the HUD').toBe(false)
      expect(hud.bottom).toBeLessThanOrEqual(stage.bottom)
      expect(hud.right).toBeLessThanOrEqual(stage.right)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })

  it('rope: a particle mass of 0.001 kg reads 0.001 in the panel, not 0.00', async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'rope')
    try {
      await setParam(page, 'particle mass', '0.001')
      await page.waitForFunction(() => /** @type {any} */ (window).__bitphys.world?.params.mass === 0.001)
      const field = page.locator('.tp-lblv', { hasText: 'particle mass' }).first().locator('input')
      await waitFrames(page, 2)
      expect(await field.inputValue()).toBe('0.001')
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })

  it("phone: the platformer's touch buttons and the toolbar leave the scale bar clear", async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'platformer', PHONE)
    try {
      await waitFrames(page, 3)
      const bar = await page.evaluate(() => {
        const b = /** @type {any} */ (window).__bitphys
        const R = b.world.resources.renderGrid
        const c = b.app.canvas.getBoundingClientRect()
        const l = R.label.getBounds()
        const g = R.bar.getBounds()
        return {
          left: c.left + Math.min(l.minX, g.minX),
          top: c.top + Math.min(l.minY, g.minY),
          right: c.left + Math.max(l.maxX, g.maxX),
          bottom: c.top + Math.max(l.maxY, g.maxY),
        }
      })
      const buttons = await page.evaluate(() =>
        [...document.querySelectorAll('#touch-pad button, #toolbar button')].map((el) => {
          const r = el.getBoundingClientRect()
          return { left: r.left, top: r.top, right: r.right, bottom: r.bottom, text: el.textContent }
        }),
      )
      expect(buttons.length).toBeGreaterThan(5)
      for (const b of buttons)
        expect(overlap(bar, b), `scale bar ${JSON.stringify(bar)} under '${b.text}'`).toBe(false)
      expect(bar.top).toBeGreaterThan(0)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })
})
