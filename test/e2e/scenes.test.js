/**
 * Every scene in the registry, in headless Chromium: the page loads, the renderer is WebGL,
 * frames advance and the simulation clock runs, the canvas shows non-background pixels where
 * the bodies are, and nothing is logged as an error. One screenshot per scene is saved under
 * test-results/screenshots/ (the whole page, as a person sees it).
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest'
import { SCENES } from '../../scenes/index.js'
import {
  canvasShot,
  countDrawn,
  drawnNear,
  launchBrowser,
  openScene,
  saveShot,
  waitForScene,
  waitFrames,
} from './harness.js'

/** @type {import('playwright-core').Browser} */
let browser
const baseUrl = inject('baseUrl')

beforeAll(async () => {
  browser = await launchBrowser()
})
afterAll(async () => {
  await browser?.close()
})

describe('every registered scene renders in Chromium', () => {
  it('the registry is not empty', () => {
    expect(SCENES.length).toBeGreaterThan(0)
  })

  // one page for the whole registry, navigating by hash like a visitor (a fresh page per scene
  // costs seconds of the CI budget); errors are checked per scene from where the scene began
  /** @type {{ page: import('playwright-core').Page, errors: string[] }} */
  let tab
  beforeAll(async () => {
    tab = await openScene(browser, baseUrl, SCENES[0].id)
  })
  afterAll(async () => {
    await tab?.page.close()
  })

  for (const entry of SCENES) {
    it(`${entry.id}: WebGL, frames advance, bodies drawn, no errors`, async () => {
      const { page, errors } = tab
      const seen = errors.length
      await page.evaluate((id) => {
        location.hash = `#/${id}`
      }, entry.id)
      await waitForScene(page, entry.id)
      // start running whatever state the previous scene left the loop in
      if (await page.evaluate(() => /** @type {any} */ (window).__bitphys.loop.paused))
        await page.keyboard.press('Space')
      {
        const renderer = await page.evaluate(() => /** @type {any} */ (window).__bitphys.app.renderer.name)
        expect(renderer).toBe('webgl')

        const t0 = await page.evaluate(() => /** @type {any} */ (window).__bitphys.world.time)
        await waitFrames(page, 15)
        const t1 = await page.evaluate(() => /** @type {any} */ (window).__bitphys.world.time)
        expect(t1, 'the simulation clock advances while frames render').toBeGreaterThan(t0)

        // freeze the state so the screenshot and the body positions agree (the toolbar's pause:
        // a game scene may claim Space for itself)
        await page.click('#tb-pause')
        await page.waitForFunction(() => /** @type {any} */ (window).__bitphys.loop.paused === true)
        await waitFrames(page, 3)
        const { bodies, width, height } = await page.evaluate(() => {
          const b = /** @type {any} */ (window).__bitphys
          const w = b.world
          const c = w.components
          const W = b.app.canvas.clientWidth,
            H = b.app.canvas.clientHeight
          const list = []
          for (const e of w.q.bodies.dense) {
            if (!c.Renderable.visible[e] || c.Renderable.alpha[e] < 0.2) continue
            // a compound body's centre of mass may lie outside its outline (an L): check each
            // part's centre, turned with the body, instead
            const compound = w.q.compounds.has(e)
            const cs = Math.cos(c.Angle.value[e]),
              sn = Math.sin(c.Angle.value[e])
            for (let p = compound ? c.Compound.first[e] : e; p !== 0; p = compound ? c.Shape.next[p] : 0) {
              const ox = compound ? c.Shape.offsetX[p] : 0,
                oy = compound ? c.Shape.offsetY[p] : 0
              const [x, y] = b.toScreen(
                c.Position.x[e] + cs * ox - sn * oy,
                c.Position.y[e] + sn * ox + cs * oy,
              )
              if (x < 3 || y < 3 || x > W - 3 || y > H - 3) continue
              list.push({ e: p, x, y })
            }
          }
          return { bodies: list, width: W, height: H }
        })
        expect(bodies.length, 'at least one body is on screen').toBeGreaterThan(0)

        const { png } = await canvasShot(page)
        expect(png.width).toBe(width)
        expect(png.height).toBe(height)
        // sample at most 60 bodies spread over the list
        const stride = Math.max(1, Math.floor(bodies.length / 60))
        const missing = []
        let sampled = 0
        for (let i = 0; i < bodies.length; i += stride) {
          sampled++
          const { e, x, y } = bodies[i]
          if (!drawnNear(png, x, y, 2)) missing.push(`entity ${e} at (${x.toFixed(0)}, ${y.toFixed(0)}) px`)
        }
        expect(missing, `bodies drawn where they are (${sampled} sampled)`).toEqual([])
        expect(countDrawn(png), 'non-background pixels on the canvas').toBeGreaterThan(200)

        // every debug overlay draws (or does nothing when its resource is absent) without errors
        await page.evaluate(() =>
          Object.assign(/** @type {any} */ (window).__bitphys.flags, {
            aabbs: true,
            contacts: true,
            velocities: true,
            sleeping: true,
          }),
        )
        await page.keyboard.press('Space')
        await waitFrames(page, 4)
        await page.evaluate(() =>
          Object.assign(/** @type {any} */ (window).__bitphys.flags, {
            aabbs: false,
            contacts: false,
            velocities: false,
            sleeping: false,
          }),
        )
        // keep the page-level screenshot for people to look at
        await waitFrames(page, 5)
        saveShot(entry.id, await page.screenshot())
        expect(errors.slice(seen)).toEqual([])
      }
    })
  }
})
