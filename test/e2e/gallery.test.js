/**
 * The gallery as a visitor sees it, at 1280 × 800 (desktop) and 390 × 844 (a phone, touch):
 * every scene frames its declared view region inside the canvas, the canvas is what the phone
 * user sees (≥ 60 % of the screen with the panel collapsed), the live plots draw, nothing logs an
 * error; a screenshot per scene and size goes to test-results/screenshots/<id>-<size>.png.
 * Then, once each: shortcuts after using the panel, fit-view after a pan, touch pinch and drag,
 * a slider value that does not fit, and the landing page of scene cards.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest'
import { SCENES, getScene } from '../../scenes/index.js'
import { DESKTOP, PHONE, launchBrowser, openScene, saveShot, waitForScene, waitFrames } from './harness.js'

/** @type {import('playwright-core').Browser} */
let browser
const baseUrl = inject('baseUrl')

beforeAll(async () => {
  browser = await launchBrowser()
})
afterAll(async () => {
  await browser?.close()
})

/** @param {import('playwright-core').Page} page */
const camera = (page) => page.evaluate(() => ({ .../** @type {any} */ (window).__bitphys.camera }))

/**
 * Where the scene's view region lands on the canvas, and how much of the screen the canvas
 * shows once the panel, the HUD and the toolbar are taken off.
 * @param {import('playwright-core').Page} page
 */
const layout = (page) =>
  page.evaluate(() => {
    const b = /** @type {any} */ (window).__bitphys
    const c = b.app.canvas.getBoundingClientRect()
    /** @param {string} id */
    const area = (id) => {
      const r = /** @type {HTMLElement} */ (document.getElementById(id)).getBoundingClientRect()
      const w = Math.max(0, Math.min(r.right, c.right) - Math.max(r.left, c.left))
      const h = Math.max(0, Math.min(r.bottom, c.bottom) - Math.max(r.top, c.top))
      return w * h
    }
    const covered = area('panel') + area('hud') + area('toolbar')
    return {
      canvas: { left: c.left, top: c.top, width: c.width, height: c.height },
      visibleFraction: (c.width * c.height - covered) / (window.innerWidth * window.innerHeight),
      panelHeight: /** @type {HTMLElement} */ (document.getElementById('panel')).getBoundingClientRect()
        .height,
    }
  })

for (const size of [DESKTOP, PHONE]) {
  describe(`every scene at ${size.width} × ${size.height} (${size.name})`, () => {
    // one page per size, navigating by hash like a visitor (a fresh page per scene costs seconds)
    /** @type {{ page: import('playwright-core').Page, errors: string[] }} */
    let tab
    beforeAll(async () => {
      tab = await openScene(browser, baseUrl, SCENES[0].id, size)
    })
    afterAll(async () => {
      await tab?.page.close()
    })
    for (const entry of SCENES) {
      it(`${entry.id}: framed, canvas visible, plots draw, no errors`, async () => {
        const scene = await getScene(entry.id)
        const { page, errors } = tab
        const seen = errors.length
        await page.evaluate((id) => {
          location.hash = `#/${id}`
        }, entry.id)
        await waitForScene(page, entry.id)
        {
          await waitFrames(page, 10)
          const L = await layout(page)
          if (size.mobile) {
            expect(L.panelHeight, 'the panel starts collapsed on a phone').toBeLessThan(60)
            expect(L.visibleFraction, 'share of the screen the canvas shows').toBeGreaterThanOrEqual(0.6)
          }
          // the declared region is inside the canvas, and fills it along one axis
          const corners = await page.evaluate(async () => {
            const b = /** @type {any} */ (window).__bitphys
            const w = b.world
            const v =
              typeof w.scene.view === 'function' ? w.scene.view(w.params) : (w.scene.view ?? w.scene.bounds)
            const [x0, y0] = b.toScreen(v.minX, v.minY)
            const [x1, y1] = b.toScreen(v.maxX, v.maxY)
            return { x0, y0, x1, y1, W: b.app.canvas.clientWidth, H: b.app.canvas.clientHeight }
          })
          expect(corners.x0).toBeGreaterThanOrEqual(-1)
          expect(corners.y0).toBeGreaterThanOrEqual(-1)
          expect(corners.x1).toBeLessThanOrEqual(corners.W + 1)
          expect(corners.y1).toBeLessThanOrEqual(corners.H + 1)
          const fill = Math.max((corners.x1 - corners.x0) / corners.W, (corners.y1 - corners.y0) / corners.H)
          expect(fill, 'the region fills the view along one axis').toBeGreaterThan(0.55)
          if ((scene.plots ?? []).length > 0) {
            await page.waitForFunction(() => /** @type {any} */ (window).__bitphys.plots.drawn() > 5, null, {
              timeout: 15000,
            })
            // uPlot drew its canvases (one per plot) with pixels in them
            const painted = await page.evaluate(() => {
              const cs = [...document.querySelectorAll('#plots canvas')]
              return cs.map((c) => {
                const cv = /** @type {HTMLCanvasElement} */ (c)
                const d = /** @type {CanvasRenderingContext2D} */ (cv.getContext('2d')).getImageData(
                  0,
                  0,
                  cv.width,
                  cv.height,
                ).data
                let n = 0
                for (let i = 3; i < d.length; i += 4) if (d[i] > 0) n++
                return n
              })
            })
            expect(painted.length).toBe((scene.plots ?? []).length)
            for (const n of painted) expect(n, 'plot pixels').toBeGreaterThan(100)
          }
          saveShot(`${entry.id}-${size.name}`, await page.screenshot())
          expect(errors.slice(seen)).toEqual([])
        }
      })
    }
  })
}

describe('keyboard after using the panel', () => {
  it('after clicking the panel Reset button, Space pauses; after typing a value + Enter, R and Space work', async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'pendulum')
    try {
      await page.locator('.tp-btnv_b', { hasText: 'Reset' }).click()
      await waitFrames(page, 3)
      const paused0 = await page.evaluate(() => /** @type {any} */ (window).__bitphys.loop.paused)
      await page.keyboard.press('Space')
      expect(await page.evaluate(() => /** @type {any} */ (window).__bitphys.loop.paused)).toBe(!paused0)
      await page.keyboard.press('Space')
      const field = page.locator('.tp-lblv', { hasText: 'release angle' }).locator('input')
      await field.fill('45')
      // while typing, the keys go to the field
      await field.press('KeyR')
      await field.fill('45')
      await field.press('Enter')
      await page.waitForFunction(() => /** @type {any} */ (window).__bitphys.world.params.theta0 === 45)
      await page.keyboard.press('Space')
      expect(await page.evaluate(() => /** @type {any} */ (window).__bitphys.loop.paused)).toBe(true)
      await page.keyboard.press('.')
      expect(
        await page.evaluate(() => /** @type {any} */ (window).__bitphys.world.stepCount),
      ).toBeGreaterThan(0)
      await page.keyboard.press('KeyR')
      expect(await page.evaluate(() => /** @type {any} */ (window).__bitphys.world.stepCount)).toBe(0)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })
})

describe('fit view', () => {
  it('a pan and a zoom move the camera; F, the Fit button and R bring the framed view back', async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'circles')
    try {
      await waitFrames(page, 5)
      const fitted = await camera(page)
      const box = /** @type {{ x: number, y: number, width: number, height: number }} */ (
        await page.locator('#canvas-host canvas').boundingBox()
      )
      // empty space: the canvas corner outside the walls
      await page.mouse.move(box.x + 8, box.y + box.height - 60)
      await page.mouse.down()
      await page.mouse.move(box.x + 120, box.y + box.height - 160, { steps: 5 })
      await page.mouse.up()
      await page.mouse.wheel(0, 300)
      const moved = await camera(page)
      expect(moved.userMoved).toBe(true)
      expect(Math.abs(moved.x - fitted.x) + Math.abs(moved.scale - fitted.scale)).toBeGreaterThan(5)
      await page.keyboard.press('KeyF')
      const back = await camera(page)
      expect(back.scale).toBeCloseTo(fitted.scale, 6)
      expect(back.x).toBeCloseTo(fitted.x, 6)
      expect(back.y).toBeCloseTo(fitted.y, 6)
      await page.mouse.wheel(0, 300)
      await page.locator('#tb-fit').click()
      expect((await camera(page)).scale).toBeCloseTo(fitted.scale, 6)
      await page.mouse.wheel(0, 300)
      await page.keyboard.press('KeyR')
      expect((await camera(page)).scale).toBeCloseTo(fitted.scale, 6)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })
})

describe('phone: touch', () => {
  it('two fingers pinch-zoom, one finger drags a ball, the toolbar pauses, steps and fits', async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'circles', PHONE)
    try {
      await waitFrames(page, 5)
      const cdp = await page.context().newCDPSession(page)
      const c0 = await camera(page)
      const box = /** @type {{ x: number, y: number, width: number, height: number }} */ (
        await page.locator('#canvas-host canvas').boundingBox()
      )
      const cx = box.x + box.width / 2,
        cy = box.y + box.height * 0.8
      /** @param {'touchStart' | 'touchMove' | 'touchEnd'} type @param {number} d */
      const pinch = (type, d) =>
        cdp.send('Input.dispatchTouchEvent', {
          type,
          touchPoints:
            type === 'touchEnd'
              ? []
              : [
                  { x: cx - d, y: cy, id: 1 },
                  { x: cx + d, y: cy, id: 2 },
                ],
        })
      await pinch('touchStart', 20)
      for (let d = 30; d <= 80; d += 10) await pinch('touchMove', d)
      await pinch('touchEnd', 0)
      const c1 = await camera(page)
      expect(c1.scale / c0.scale, 'pinch apart zooms in').toBeGreaterThan(2)
      await page.locator('#tb-fit').tap()
      expect((await camera(page)).scale).toBeCloseTo(c0.scale, 6)
      // pause from the toolbar, then drag a ball with one finger
      await page.locator('#tb-pause').tap()
      expect(await page.evaluate(() => /** @type {any} */ (window).__bitphys.loop.paused)).toBe(true)
      await page.locator('#tb-step').tap()
      expect(await page.evaluate(() => /** @type {any} */ (window).__bitphys.loop.paused)).toBe(true)
      await page.locator('#tb-pause').tap()
      const t = await page.evaluate(() => {
        const b = /** @type {any} */ (window).__bitphys
        const w = b.world
        const e = w.resources.circles.balls[0]
        const r = b.app.canvas.getBoundingClientRect()
        const [x, y] = b.toScreen(w.components.Position.x[e], w.components.Position.y[e])
        return { e, x: r.left + x, y: r.top + y }
      })
      await cdp.send('Input.dispatchTouchEvent', {
        type: 'touchStart',
        touchPoints: [{ x: t.x, y: t.y, id: 3 }],
      })
      expect(await page.evaluate(() => /** @type {any} */ (window).__bitphys.world.input.dragTarget)).toBe(
        t.e,
      )
      for (let k = 1; k <= 5; k++)
        await cdp.send('Input.dispatchTouchEvent', {
          type: 'touchMove',
          touchPoints: [{ x: t.x + 8 * k, y: t.y, id: 3 }],
        })
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] })
      expect(await page.evaluate(() => /** @type {any} */ (window).__bitphys.world.input.dragTarget)).toBe(0)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })
})

describe('a slider value that does not fit', () => {
  it('circles with 200 balls places what fits, says so once, keeps running; R recovers', async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'circles')
    try {
      const field = page.locator('.tp-lblv', { hasText: 'balls' }).first().locator('input')
      await field.fill('200')
      await field.press('Enter')
      await page.waitForFunction(() => /** @type {any} */ (window).__bitphys.world?.params.count === 200)
      const n = await page.locator('#notice').textContent()
      expect(n).toMatch(/only \d+ of 200 balls/)
      expect(n).not.toMatch(/scene 'circles': .*scene 'circles'/)
      const f0 = await page.evaluate(() => /** @type {any} */ (window).__bitphys.world.time)
      await waitFrames(page, 10)
      expect(await page.evaluate(() => /** @type {any} */ (window).__bitphys.world.time)).toBeGreaterThan(f0)
      await page.keyboard.press('KeyR')
      await waitFrames(page, 5)
      expect(await page.evaluate(() => /** @type {any} */ (window).__bitphys.error)).toBe(null)
      expect(await page.locator('#hud').textContent()).toMatch(/fps/)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })
})

describe('landing page', () => {
  it('#/ shows one card per scene with a thumbnail drawn from the scene; a card opens it', async () => {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 })
    /** @type {string[]} */
    const errors = []
    page.on('console', (msg) => {
      if (msg.type() === 'error') errors.push(msg.text())
    })
    page.on('pageerror', (err) => errors.push(err.message))
    try {
      await page.goto(baseUrl)
      // a card's thumbnail is drawn when the card scrolls into view (src/app/landing.js)
      await page.waitForFunction(() => document.querySelectorAll('#cards a').length > 0)
      for (const card of await page.locator('#cards a').all()) await card.scrollIntoViewIfNeeded()
      await page.waitForFunction(
        (n) => /** @type {any} */ (window).__bitphys?.thumbnails === n,
        SCENES.length,
        { timeout: 60000 },
      )
      expect(new URL(page.url()).hash).toBe('#/')
      expect(await page.locator('#cards a').count()).toBe(SCENES.length)
      const painted = await page.evaluate(() =>
        [...document.querySelectorAll('#cards canvas')].map((c) => {
          const cv = /** @type {HTMLCanvasElement} */ (c)
          const d = /** @type {CanvasRenderingContext2D} */ (cv.getContext('2d')).getImageData(
            0,
            0,
            cv.width,
            cv.height,
          ).data
          let n = 0
          // pixels that differ from the card background #15181d
          for (let i = 0; i < d.length; i += 4)
            if (Math.abs(d[i] - 0x15) + Math.abs(d[i + 1] - 0x18) + Math.abs(d[i + 2] - 0x1d) > 40) n++
          return n
        }),
      )
      for (const n of painted) expect(n, 'thumbnail pixels').toBeGreaterThan(200)
      await page.locator('#landing').evaluate((e) => e.scrollTo(0, 0))
      saveShot('landing-desktop', await page.screenshot())
      await page.locator(`#cards a[data-id="${SCENES[1].id}"]`).click()
      await page.waitForFunction(
        (id) =>
          /** @type {any} */ (window).__bitphys.sceneId === id && /** @type {any} */ (window).__bitphys.ready,
        SCENES[1].id,
      )
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })
})
