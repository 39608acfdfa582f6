/**
 * The slingshot game played in the gallery: the mouse presses on the ball in the sling, drags it
 * back and lets go; the score is read back from the HUD's metrics table (input in, score out).
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest'
import { SLING } from '../../scenes/slingshot/level.js'
import { launchBrowser, openScene, saveShot, waitFrames } from './harness.js'

/** @type {import('playwright-core').Browser} */
let browser
const baseUrl = inject('baseUrl')

beforeAll(async () => {
  browser = await launchBrowser()
})
afterAll(async () => {
  await browser?.close()
})

/**
 * A world point → page coordinates for page.mouse (through the gallery's camera).
 * @param {import('playwright-core').Page} page @param {number} x @param {number} y
 */
const pagePoint = (page, x, y) =>
  page.evaluate(
    ([wx, wy]) => {
      const b = /** @type {any} */ (window).__bitphys
      const r = b.app.canvas.getBoundingClientRect()
      const [sx, sy] = b.toScreen(wx, wy)
      return { x: r.left + sx, y: r.top + sy }
    },
    [x, y],
  )

/** @param {import('playwright-core').Page} page @param {string} name */
const hudMetric = (page, name) => page.locator(`#metrics td[data-metric="${name}"]`).textContent()

describe('slingshot in the gallery', () => {
  it('drag the ball back with the mouse, release: it flies, hits the tower and the HUD score goes up', async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'slingshot')
    try {
      await waitFrames(page, 30)
      expect(await page.evaluate(() => /** @type {any} */ (window).__bitphys.scenePointer)).toBe(true)
      expect(await hudMetric(page, 'score')).toBe('0')
      expect(await hudMetric(page, 'shots')).toBe('3')
      // the shot the headless test knows knocks the tower: 2 m back, 6.5° below the horizontal
      const a = (6.5 * Math.PI) / 180
      const from = await pagePoint(page, SLING.x, SLING.y)
      const to = await pagePoint(page, SLING.x - 2 * Math.cos(a), SLING.y + 2 * Math.sin(a))
      await page.mouse.move(from.x, from.y)
      await page.mouse.down()
      await page.mouse.move(to.x, to.y, { steps: 12 })
      await waitFrames(page, 5)
      const aiming = await page.evaluate(() => {
        const w = /** @type {any} */ (window).__bitphys.world
        return w.scene.metrics(w)
      })
      expect(aiming.phase).toBe('aiming')
      expect(Number(aiming.pull)).toBeGreaterThan(1.9)
      await page.mouse.up()
      // the HUD refreshes a few times a second; the hit lands within a second of the launch
      await page.waitForFunction(
        () => Number(document.querySelector('#metrics td[data-metric="score"]')?.textContent) > 0,
        undefined,
        { timeout: 20000 },
      )
      expect(await hudMetric(page, 'score')).toBe('100')
      expect(await hudMetric(page, 'shots')).toBe('2')
      saveShot('slingshot-after-shot', await page.locator('#canvas-host canvas').screenshot())
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })
})
