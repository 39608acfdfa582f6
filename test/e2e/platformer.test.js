/**
 * The platformer played in the gallery (input in, score out): the sprites loaded before the first
 * frame; holding → walks the player through the first coin and the HUD's score reads 1; Space
 * jumps instead of pausing and R restarts the level instead of the gallery's reset (the scene
 * claims both keys); next to the goal, → wins and the HUD says so; on a phone the on-screen
 * buttons walk the player.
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
const game = (page) =>
  page.evaluate(() => {
    const b = /** @type {any} */ (window).__bitphys
    const w = b.world
    const L = w.resources.platformer
    const m = w.scene.metrics(w)
    const hud = (/** @type {string} */ k) =>
      document.querySelector(`#metrics td[data-metric="${k}"]`)?.textContent ?? null
    return {
      ...m,
      x: w.components.Position.x[L.player],
      jumps: w.components.Character.jumps[L.player],
      paused: b.loop.paused,
      hudScore: hud('score'),
      hudWon: hud('won'),
      image: w.resources.render.image[L.player],
      warnings: /** @type {string[]} */ ([...w.warnings]),
      marker: w.__e2eMarker ?? null,
    }
  })

describe('platformer in the gallery', () => {
  it('keys in, score and win out; Space and R belong to the game', async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'platformer')
    try {
      await waitFrames(page, 10)
      const g0 = await game(page)
      expect(g0.score).toBe(0)
      expect(g0.image, 'the player is drawn from its sprite').toBe(1)
      expect(g0.warnings.filter((/** @type {string} */ s) => s.includes('sprite'))).toEqual([])
      // walk right through the first coin (x = 3)
      await page.keyboard.down('ArrowRight')
      await page.waitForFunction(
        () => {
          const w = /** @type {any} */ (window).__bitphys.world
          return w.scene.metrics(w).score >= 1
        },
        null,
        { timeout: 15000 },
      )
      await page.keyboard.up('ArrowRight')
      await waitFrames(page, 15) // the HUD refreshes a few times a second
      const g1 = await game(page)
      expect(g1.x).toBeGreaterThan(2.2) // touching the coin: 0.3 m radius + 0.4 m half width before x = 3
      expect(g1.hudScore).toBe('1')
      // Space: a jump, not a pause
      await page.evaluate(() => {
        const b = /** @type {any} */ (window).__bitphys
        b.world.__e2eMarker = 'same world'
      })
      await page.keyboard.press('Space')
      await waitFrames(page, 10)
      const g2 = await game(page)
      expect(g2.paused).toBe(false)
      expect(g2.jumps).toBe(1)
      // R: the level restarts in the same world (the gallery did not reload the scene)
      await page.keyboard.press('KeyR')
      await waitFrames(page, 10)
      const g3 = await game(page)
      expect(g3.marker).toBe('same world')
      expect(g3.restarts).toBe(1)
      expect(g3.score).toBe(0)
      expect(g3.x).toBeLessThan(0)
      // next to the goal (x = 32), walk into it
      await page.evaluate(() => {
        const w = /** @type {any} */ (window).__bitphys.world
        const p = w.resources.platformer.player
        const P = w.components.Position,
          Q = w.components.PrevPosition
        P.x[p] = Q.x[p] = 29
        P.y[p] = Q.y[p] = -0.75
      })
      await page.keyboard.down('ArrowRight')
      await page.waitForFunction(
        () => {
          const w = /** @type {any} */ (window).__bitphys.world
          return w.scene.metrics(w).won === true
        },
        null,
        { timeout: 15000 },
      )
      await page.keyboard.up('ArrowRight')
      await waitFrames(page, 15)
      const g4 = await game(page)
      expect(g4.won).toBe(true)
      expect(g4.hudWon).toMatch(/yes|true/)
      // an image that was never loaded: the coin is drawn as its shape, with a warning naming it
      const fallback = await page.evaluate(async () => {
        const b = /** @type {any} */ (window).__bitphys
        const w = b.world
        const coin = w.resources.platformer.coins[5]
        w.resources.appearance.sprites.push('sprites/missing.png')
        w.components.Renderable.sprite[coin] = w.resources.appearance.sprites.length
        const f = b.frames
        while (b.frames < f + 3) await new Promise((r) => requestAnimationFrame(r))
        const R = w.resources.render
        return { drawn: R.objs[coin] !== null, image: R.image[coin], warnings: [...w.warnings] }
      })
      expect(fallback.drawn).toBe(true)
      expect(fallback.image).toBe(0)
      expect(fallback.warnings.join('\n')).toMatch(/sprite 'sprites\/missing.png' is not loaded/)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })

  it('on a phone the on-screen buttons walk the player', async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'platformer', PHONE)
    try {
      await waitFrames(page, 10)
      const pad = page.locator('#touch-pad')
      expect(await pad.isVisible()).toBe(true)
      expect(await pad.locator('button').count()).toBe(3)
      const x0 = (await game(page)).x
      const right = pad.locator('button[data-key="ArrowRight"]')
      await right.dispatchEvent('pointerdown', { pointerId: 7, pointerType: 'touch', isPrimary: true })
      await waitFrames(page, 40)
      await right.dispatchEvent('pointerup', { pointerId: 7, pointerType: 'touch', isPrimary: true })
      await waitFrames(page, 5)
      const g = await game(page)
      expect(g.x - x0).toBeGreaterThan(1)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })
})
