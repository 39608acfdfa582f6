/**
 * The two games played at phone size in the gallery: the HUD is drawn on the canvas (the
 * scene's text objects, inside the canvas), the platformer's camera follows the player (at least
 * 30 px tall), the slingshot frames the sling while aiming and the tower large, with the aim
 * preview drawn on the predicted arc; win or lose, then Play again by a tap on the button and by
 * Enter. Saves games-platformer-phone-play.png and games-slingshot-phone-aim.png.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest'
import { SLING } from '../../scenes/slingshot/level.js'
import { PHONE, drawnNear, launchBrowser, openScene, saveShot, waitFrames } from './harness.js'

/** @type {import('playwright-core').Browser} */
let browser
const baseUrl = inject('baseUrl')

beforeAll(async () => {
  browser = await launchBrowser()
})
afterAll(async () => {
  await phone?.page.close()
  await browser?.close()
})

/**
 * The scene's visible on-canvas texts and their boxes, CSS px of the canvas.
 * @param {import('playwright-core').Page} page
 * @returns {Promise<{ text: string, left: number, right: number, top: number, bottom: number }[]>}
 */
const canvasTexts = (page) =>
  page.evaluate(() => {
    const R = /** @type {any} */ (window).__bitphys.world.resources.render
    return R.texts
      .filter((/** @type {any} */ t) => t.visible)
      .map((/** @type {any} */ t) => {
        const b = t.getBounds()
        return { text: t.text, left: b.x, right: b.x + b.width, top: b.y, bottom: b.y + b.height }
      })
  })

/**
 * Wait for a condition on the world (a function body with `w` the world and `R` its resources).
 * @param {import('playwright-core').Page} page @param {string} cond
 */
const until = (page, cond) =>
  page.waitForFunction(
    (c) => {
      const w = /** @type {any} */ (window).__bitphys.world
      return new Function('w', 'R', `return ${c}`)(w, w.resources)
    },
    cond,
    { timeout: 15000 },
  )

/** canvas px → page px @param {import('playwright-core').Page} page @param {number} x @param {number} y */
const pageAt = (page, x, y) =>
  page.evaluate(
    ([sx, sy]) => {
      const r = /** @type {any} */ (window).__bitphys.app.canvas.getBoundingClientRect()
      return { x: r.left + sx, y: r.top + sy }
    },
    [x, y],
  )

/** Tap the end screen's Play again button. @param {import('playwright-core').Page} page */
async function tapPlayAgain(page) {
  const b = await page.evaluate(() => /** @type {any} */ (window).__bitphys.world.resources.endButton)
  const p = await pageAt(page, b.x + b.width / 2, b.y + b.height / 2)
  await page.touchscreen.tap(p.x, p.y)
}

/** @param {{ text: string, left: number, right: number }[]} texts @param {string} text @param {number} width */
function expectInside(texts, text, width) {
  const t = texts.find((x) => x.text === text)
  expect(t, `'${text}' is drawn on the canvas`).toBeDefined()
  expect(t?.left, text).toBeGreaterThanOrEqual(8)
  expect(t?.right, text).toBeLessThanOrEqual(width - 8)
}

/**
 * Open a scene in an already open gallery page (by its hash; faster than a new page).
 * @param {import('playwright-core').Page} page @param {string} id
 */
async function navigate(page, id) {
  await page.evaluate((sid) => {
    location.hash = `#/${sid}`
  }, id)
  await page.waitForFunction(
    (sid) => {
      const b = /** @type {any} */ (window).__bitphys
      return b.ready && b.sceneId === sid && b.world?.scene?.id === sid
    },
    id,
    { timeout: 20000 },
  )
  await waitFrames(page, 3)
}

/** @type {Awaited<ReturnType<typeof openScene>> | null} */
let phone = null

describe('games at phone size', () => {
  it('platformer: HUD on the canvas, the camera follows the player, win → tap Play again, lose → Enter', async () => {
    phone = await openScene(browser, baseUrl, 'platformer', PHONE)
    const { page, errors } = phone
    {
      await waitFrames(page, 5)
      const texts = await canvasTexts(page)
      expectInside(texts, 'Score 0   Lives 3   Coins 0/6', PHONE.width)
      const view = () =>
        page.evaluate(() => {
          const b = /** @type {any} */ (window).__bitphys
          const w = b.world
          const p = w.resources.platformer.player
          const [x, y] = b.toScreen(w.components.Position.x[p], w.components.Position.y[p])
          return { x, y, tall: b.camera.scale * 1.4, width: b.camera.width }
        })
      const v0 = await view()
      expect(v0.tall, 'the player on screen, px tall').toBeGreaterThanOrEqual(30)
      // walk right along the level: the player stays on screen as the camera follows
      await page.keyboard.down('ArrowRight')
      await until(page, 'w.components.Position.x[R.platformer.player] > 9')
      await page.keyboard.up('ArrowRight')
      const v1 = await view()
      expect(v1.x).toBeGreaterThan(0)
      expect(v1.x).toBeLessThan(v1.width)
      // today's camera shows the level whole: the start (x = −2) would still be in view at 7 px per player
      expect(v1.tall).toBeGreaterThanOrEqual(30)
      await page.evaluate(() => {
        const w = /** @type {any} */ (window).__bitphys.world
        const p = w.resources.platformer.player
        const P = w.components.Position,
          Q = w.components.PrevPosition
        P.x[p] = Q.x[p] = 29
        P.y[p] = Q.y[p] = -0.75
      })
      await waitFrames(page, 30)
      saveShot('games-platformer-phone-play', await page.screenshot())
      await page.keyboard.down('ArrowRight')
      await until(page, 'R.platformer.won === true')
      await page.keyboard.up('ArrowRight')
      await waitFrames(page, 3)
      const won = await canvasTexts(page)
      expectInside(won, 'YOU WIN', PHONE.width)
      expectInside(won, 'Play again', PHONE.width)
      await tapPlayAgain(page)
      await until(page, 'R.platformer.won === false && R.platformer.restarts === 1')
      // out of lives: the game-over screen, then Enter
      await page.evaluate(() => {
        const w = /** @type {any} */ (window).__bitphys.world
        const L = w.resources.platformer
        L.lives = 1
        const P = w.components.Position,
          Q = w.components.PrevPosition
        P.x[L.player] = Q.x[L.player] = 15
        P.y[L.player] = Q.y[L.player] = 4
      })
      await until(page, 'R.platformer.over === true')
      await waitFrames(page, 3)
      expectInside(await canvasTexts(page), 'GAME OVER', PHONE.width)
      await page.keyboard.press('Enter')
      await until(page, 'R.platformer.over === false')
      expect(errors).toEqual([])
    }
  })

  it('slingshot: the sling while aiming with the predicted arc, a full pull inside; cleared: the tower large, Play again', async () => {
    if (!phone) throw new Error('the platformer test opens the phone page')
    const { page, errors } = phone
    try {
      await navigate(page, 'slingshot')
      await waitFrames(page, 3)
      expectInside(await canvasTexts(page), 'Score 0   Shots 3   Targets 2', PHONE.width)
      // the whole level first (3 s), then the sling: pull fully back and hold
      await until(page, 'w.time > 3.5')
      const at = (/** @type {number} */ x, /** @type {number} */ y) =>
        page.evaluate(
          ([wx, wy]) => {
            const b = /** @type {any} */ (window).__bitphys
            const r = b.app.canvas.getBoundingClientRect()
            const [sx, sy] = b.toScreen(wx, wy)
            return { x: r.left + sx, y: r.top + sy, sx, sy }
          },
          [x, y],
        )
      const ball = await at(SLING.x, SLING.y)
      await page.mouse.move(ball.x, ball.y)
      await page.mouse.down()
      const back = await at(SLING.x - 2.4, SLING.y + 0.6) // beyond the 2 m cap
      await page.mouse.move(back.x, back.y, { steps: 6 })
      await until(
        page,
        "R.slingshot.phase === 'aiming' && Math.hypot(R.slingshot.pullX, R.slingshot.pullY) > 1.99",
      )
      await waitFrames(page, 5)
      // the held ball, 2 m back, stays well inside the screen
      const held = await page.evaluate(() => {
        const b = /** @type {any} */ (window).__bitphys
        const w = b.world
        const e = w.resources.slingshot.projectile
        return b.toScreen(w.components.Position.x[e], w.components.Position.y[e])[0]
      })
      expect(held, 'the held ball, px from the left edge (11 before)').toBeGreaterThan(40)
      // the preview dots sit on the arc of the launch the release would give
      const arcDot = () =>
        page.evaluate(() => {
          const b = /** @type {any} */ (window).__bitphys
          const G = b.world.resources.slingshot
          const t = 3 / 30 // the third dot
          const vx = G.rules.launchGain * G.pullX,
            vy = G.rules.launchGain * G.pullY
          return b.toScreen(-9 + vx * t, -2.4 + vy * t + 0.5 * 9.81 * t * t)
        })
      const shot = await page.screenshot()
      saveShot('games-slingshot-phone-aim', shot)
      const { PNG } = await import('pngjs')
      // the game camera may still be easing towards its framing: judge a canvas shot taken while
      // the arc's screen position held still (the same before and after the shot)
      let onArc = false
      for (let k = 0; k < 20 && !onArc; k++) {
        const before = await arcDot()
        const png = PNG.sync.read(await page.locator('#canvas-host canvas').screenshot())
        const dot = await arcDot()
        if (Math.hypot(dot[0] - before[0], dot[1] - before[1]) > 0.5) continue
        onArc = drawnNear(png, dot[0], dot[1], 2)
        if (!onArc) break
      }
      expect(onArc, 'a preview dot on the arc').toBe(true)
      await page.mouse.up()
      await until(page, "R.slingshot.phase === 'flying'")
      // the level cleared by hand (scoring is slingshot.test.js's), then play again
      await page.evaluate(() => {
        const G = /** @type {any} */ (window).__bitphys.world.resources.slingshot
        G.targetsLeft = 0
      })
      await until(page, "R.slingshot.phase === 'won'")
      // the end screen frames the tower: its 2.9 m of crates and targets (56 px tall before)
      await page.waitForFunction(() => /** @type {any} */ (window).__bitphys.camera.scale * 2.9 > 150, null, {
        timeout: 10000,
      })
      const won = await canvasTexts(page)
      expectInside(won, 'LEVEL CLEARED', PHONE.width)
      expectInside(won, 'Play again', PHONE.width)
      await tapPlayAgain(page)
      await until(
        page,
        "R.slingshot.phase === 'ready' && R.slingshot.targetsLeft === 2 && R.slingshot.score === 0",
      )
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })
})
