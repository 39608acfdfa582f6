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
  for (let i = 0; i < 2; i++) await cdp.send('HeapProfiler.collectGarbage')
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
  it('150 balls, gravity, restitution 0.5, 100 ms a step: frames keep coming, a Pause click registers within 500 ms, the HUD says the speed', async () => {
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
        // machine's load: a fixed 100 ms more per step makes "the physics costs more than a frame"
        // hold on any machine (the first task of the step busy-waits)
        const task = b.world.pipeline.schedule[0].tasks[0]
        const run = task.fn
        task.fn = (/** @type {any} */ w, /** @type {number} */ h) => {
          const end = performance.now() + 100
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
      // from the click being sent (a pointer press and release at the Pause button, no waiting
      // for the page to settle first) to the first frame that runs paused, on the wall clock
      await page.evaluate(() => {
        const b = /** @type {any} */ (window).__bitphys
        const probe = { paused: 0 }
        Object.assign(window, { __pauseProbe: probe })
        const check = () => {
          if (b.loop.paused) probe.paused = Date.now()
          else requestAnimationFrame(check)
        }
        requestAnimationFrame(check)
      })
      const btn = await box(page, '#tb-pause')
      const c0 = Date.now()
      await page.mouse.click((btn.left + btn.right) / 2, (btn.top + btn.bottom) / 2)
      await page.waitForFunction(() => /** @type {any} */ (window).__pauseProbe.paused > 0, null, {
        polling: 50,
        timeout: 30000,
      })
      const pauseMs = (await page.evaluate(() => /** @type {any} */ (window).__pauseProbe.paused)) - c0
      console.log(
        `heavy circles: ${fps.toFixed(1)} fps, Pause registered in ${pauseMs.toFixed(0)} ms; HUD:\n${hud}`,
      )
      expect(pauseMs, 'Pause click to loop.paused, ms').toBeLessThan(500)
      // one step a frame: a 100 ms step allows at most 10 fps (without the budget: about 1.5)
      expect(fps, 'frames per second while the physics is over budget').toBeGreaterThan(4)
      // slower than real time, and the HUD says so
      expect(hud).toMatch(/speed +× 0\.\d+ real time/)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })
})

describe('memory: teardown releases what setup made', () => {
  it('maze: heap after 35 resets within 2 MB of the heap after 5; 20 editor rebuilds and 20 scene switches grow it by less than 1 MB', async () => {
    // a small window: SwiftShader's drawing cost grows with the pixels (see the frame budget test)
    const { page, errors } = await openScene(browser, baseUrl, 'maze', SMALL)
    const cdp = await page.context().newCDPSession(page)
    try {
      const reset =
        "window.dispatchEvent(new KeyboardEvent('keydown', { code: 'KeyR', key: 'r' })); window.dispatchEvent(new KeyboardEvent('keyup', { code: 'KeyR', key: 'r' }))"
      await repeatInPage(page, 5, reset)
      const h5 = await heapMB(cdp)
      await repeatInPage(page, 30, reset)
      const h35 = await heapMB(cdp)
      // the scene editor rebuilds its world through the same load / unload path: Play, Stop, ...
      await page.locator('#tb-edit').click()
      await page.waitForFunction(() => /** @type {any} */ (window).__bitphys.editor.state.active === true)
      const toggle = 'const e = window.__bitphys.editor; e.state.playing ? e.stop() : e.play()'
      await repeatInPage(page, 5, toggle)
      const e5 = await heapMB(cdp)
      await repeatInPage(page, 20, toggle)
      const e25 = await heapMB(cdp)
      // scene switches (hash navigation), each until the new scene has drawn
      const sw = `const id = location.hash === '#/pyramid' ? 'pendulum' : 'pyramid'; location.hash = '#/' + id;
        return new Promise((done) => { const t = () => { const b = window.__bitphys; b.sceneId === id && b.ready && b.world ? done() : requestAnimationFrame(t) }; t() })`
      await repeatInPage(page, 4, sw)
      const s4 = await heapMB(cdp)
      await repeatInPage(page, 20, sw)
      const s24 = await heapMB(cdp)
      console.log(
        `heap: maze ${h5.toFixed(2)} MB after 5 resets, ${h35.toFixed(2)} MB after 35; editor ${e5.toFixed(2)} MB after 5 rebuilds, ${e25.toFixed(2)} MB after 25; switches ${s4.toFixed(2)} MB after 4, ${s24.toFixed(2)} MB after 24`,
      )
      expect(h35 - h5, 'MB grown from 5 to 35 resets').toBeLessThan(2)
      expect(e25 - e5, 'MB grown from 5 to 25 editor rebuilds').toBeLessThan(1)
      expect(s24 - s4, 'MB grown from 4 to 24 scene switches').toBeLessThan(1)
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

/** @param {import('playwright-core').Page} page @param {string} sel */
const box = (page, sel) =>
  page.evaluate((s) => {
    const r = /** @type {HTMLElement} */ (document.querySelector(s)).getBoundingClientRect()
    return { left: r.left, top: r.top, right: r.right, bottom: r.bottom }
  }, sel)

/** @param {{ left: number, top: number, right: number, bottom: number }} a @param {{ left: number, top: number, right: number, bottom: number }} b */
const overlap = (a, b) => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom

/**
 * Open another scene in the same page (hash navigation) and wait until it draws.
 * @param {import('playwright-core').Page} page @param {string} id
 */
async function go(page, id) {
  await page.evaluate((h) => {
    location.hash = h
  }, `#/${id}`)
  await waitForScene(page, id)
  await waitFrames(page, 2)
}

describe('desktop 1280 × 800: camera refit, sidebar, panel values, a window made narrow', () => {
  it('pyramid refits after a parameter change (not after a zoom); rope mass 0.001 reads; pendulum plots and metrics show; 500 × 400 collapses the panel', async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'pyramid')
    try {
      // a parameter change refits the camera, unless the user has zoomed
      const before = await cam(page)
      await setParam(page, 'bottom row', '40')
      await page.waitForFunction(() => /** @type {any} */ (window).__bitphys.world?.params.base === 40)
      await waitFrames(page, 2)
      const after = await cam(page)
      const fit = await fitted(page)
      console.log(
        `pyramid camera scale: ${before.scale.toFixed(2)} px/m at load, ${after.scale.toFixed(2)} after bottom row 40, fit ${fit.scale.toFixed(2)}`,
      )
      expect(offBy(after, fit), 'camera after the change vs fit (px, or % of scale)').toBeLessThan(1)
      await page.evaluate(() => {
        const c = /** @type {any} */ (window).__bitphys.app.canvas
        c.dispatchEvent(
          new WheelEvent('wheel', {
            deltaY: -300,
            clientX: 600,
            clientY: 300,
            bubbles: true,
            cancelable: true,
          }),
        )
      })
      await waitFrames(page, 2)
      const zoomed = await cam(page)
      expect(zoomed.scale).not.toBe(fit.scale)
      await setParam(page, 'bottom row', '30')
      await page.waitForFunction(() => /** @type {any} */ (window).__bitphys.world?.params.base === 30)
      await waitFrames(page, 2)
      expect(await cam(page), 'zoomed by the user: the view stays').toEqual(zoomed)

      // a small parameter value reads in the panel (the shared formatter)
      await go(page, 'rope')
      await setParam(page, 'particle mass', '0.001')
      await page.waitForFunction(() => /** @type {any} */ (window).__bitphys.world?.params.mass === 0.001)
      await waitFrames(page, 2)
      const field = page.locator('.tp-lblv', { hasText: 'particle mass' }).first().locator('input')
      expect(await field.inputValue()).toBe('0.001')

      // the scene's plots and metrics without scrolling the sidebar
      await go(page, 'pendulum')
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
      // tweakpane folds the panel with a CSS transition: measure once it has ended (its -cpl class)
      await page
        .waitForFunction(
          () => document.querySelector('#panel .tp-rotv')?.classList.contains('tp-rotv-cpl'),
          null,
          {
            timeout: 3000,
          },
        )
        .catch(() => {})
      const panel = await box(page, '#panel')
      const hud = await box(page, '#hud')
      const stage = await box(page, '#stage')
      expect(panel.bottom - panel.top, 'panel height (collapsed: its title bar)').toBeLessThan(60)
      expect(overlap(panel, hud), 'panel over the HUD').toBe(false)
      expect(hud.bottom).toBeLessThanOrEqual(stage.bottom)
      expect(hud.right).toBeLessThanOrEqual(stage.right)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })
})

describe('phone 390 × 844: the first frame is the fit; the scale bar clear of the buttons', () => {
  it('pendulum: first frame equals a refit (F); platformer: the touch buttons and the toolbar leave the scale bar clear', async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'pendulum', PHONE)
    try {
      const first = await cam(page)
      const fit = await fitted(page)
      console.log(`phone first frame vs refit: off by ${offBy(first, fit).toFixed(1)} px`)
      expect(offBy(first, fit), 'first frame vs fit (px, or % of scale)').toBeLessThan(1)

      await go(page, 'platformer')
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
