/**
 * The three joint scenes played in the gallery: the car drives on the arrow keys (and on a phone
 * on its buttons) and R puts it back on its wheels; the ragdolls tumble with no joint past its
 * limit by 2°, and the panel shows it; on the mechanisms board B drops weights until the bridge
 * breaks, and the panel names the joint that broke.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest'
import { launchBrowser, openScene, PHONE, waitFrames } from './harness.js'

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
const metrics = (page) =>
  page.evaluate(() => {
    const w = /** @type {any} */ (window).__bitphys.world
    return /** @type {Record<string, any>} */ (w.scene.metrics(w))
  })

/** @param {import('playwright-core').Page} page @param {string} key */
const hud = (page, key) =>
  page.evaluate((k) => document.querySelector(`#metrics td[data-metric="${k}"]`)?.textContent ?? null, key)

describe('joint scenes in the gallery', () => {
  it('car: → drives it along the course, R puts it back on its wheels', async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'car')
    try {
      await waitFrames(page, 20)
      const d0 = (await metrics(page)).distance
      await page.keyboard.down('ArrowRight')
      await page.waitForFunction(
        (d) => {
          const w = /** @type {any} */ (window).__bitphys.world
          return w.scene.metrics(w).distance > d + 4
        },
        d0,
        { timeout: 20000 },
      )
      await page.keyboard.up('ArrowRight')
      const m = await metrics(page)
      expect(m.rearTorque, 'the motors pushed').not.toBe(0)
      await page.keyboard.press('KeyR')
      await waitFrames(page, 10)
      expect((await metrics(page)).resets).toBe(1)
      expect(await hud(page, 'distance')).not.toBeNull()
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })

  it('car on a phone: the ▶ button drives it', async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'car', PHONE)
    try {
      await waitFrames(page, 20)
      const d0 = (await metrics(page)).distance
      const right = page.locator('#touch-pad button[data-key="ArrowRight"]')
      await right.dispatchEvent('pointerdown', { pointerId: 7, pointerType: 'touch', isPrimary: true })
      await page.waitForFunction(
        (d) => {
          const w = /** @type {any} */ (window).__bitphys.world
          return w.scene.metrics(w).distance > d + 2
        },
        d0,
        { timeout: 20000 },
      )
      await right.dispatchEvent('pointerup', { pointerId: 7, pointerType: 'touch', isPrimary: true })
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })

  it('ragdolls: they tumble, and the panel shows the worst joint under 2° past its limit', async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'ragdolls')
    try {
      await page.waitForFunction(
        () => {
          const w = /** @type {any} */ (window).__bitphys.world
          return w.time > 4
        },
        null,
        { timeout: 30000 },
      )
      const m = await metrics(page)
      expect(m.worst).toBeLessThan(2)
      expect(m.lowest).toBeGreaterThan(0) // off the landing, down the stairs
      await waitFrames(page, 15)
      expect(Number.parseFloat(String(await hud(page, 'worst')))).toBeLessThan(2)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })

  it('mechanisms: B drops weights until the bridge breaks; the panel names the joint', async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'mechanisms')
    try {
      await waitFrames(page, 10)
      for (let i = 0; i < 6 && (await metrics(page)).broken === 'none'; i++) {
        await page.keyboard.press('KeyB')
        await waitFrames(page, 60)
      }
      await page.waitForFunction(
        () => {
          const w = /** @type {any} */ (window).__bitphys.world
          return w.scene.metrics(w).broken !== 'none'
        },
        null,
        { timeout: 20000 },
      )
      const m = await metrics(page)
      expect(m.brokenForce).toBeGreaterThan(m.breakForce)
      await waitFrames(page, 15)
      expect(await hud(page, 'broken')).toMatch(/^joint \d+ of \d+$/)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })
})
