/**
 * The front page as a visitor meets it: it loads light (the JS it fetches at 1280 × 800 until the
 * page is idle, summed over the .js responses, stays under half of what it fetched when the
 * thumbnails imported every scene and the page started PixiJS: 1049–1154 KiB then), the scenes sit
 * in headed category groups, the search box filters the cards and the sidebar list as you type,
 * is reached with "/" and leads to a card with Tab and Enter, and fits a phone.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest'
import { CATEGORIES, SCENES } from '../../scenes/index.js'
import { DESKTOP, PHONE, launchBrowser, waitForScene } from './harness.js'

/**
 * Half of what the landing page fetched before it loaded light (this measure on f4087d9: 1049 KiB
 * at the first idle point, 1154 KiB once every thumbnail had drawn); 296 KiB since (games first).
 */
const MAX_JS_KIB = 512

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
 * A fresh page on the landing page, recording errors and the bytes of every .js response.
 * @param {{ width: number, height: number, mobile?: boolean }} size
 */
async function openLanding(size) {
  const page = await browser.newPage({
    viewport: { width: size.width, height: size.height },
    deviceScaleFactor: 1,
    isMobile: size.mobile === true,
    hasTouch: size.mobile === true,
  })
  /** @type {string[]} */
  const errors = []
  page.on('console', (msg) => {
    if (msg.type() === 'error') errors.push(`console.error: ${msg.text()}`)
  })
  page.on('pageerror', (err) => errors.push(`page error: ${err.message}`))
  /** @type {Promise<number>[]} */
  const js = []
  /** @type {string[]} */
  const files = []
  page.on('response', (res) => {
    const path = new URL(res.url()).pathname
    if (!path.endsWith('.js')) return
    files.push(path.replace(/^.*\//, ''))
    js.push(
      res.body().then(
        (b) => b.length,
        () => 0,
      ),
    )
  })
  await page.goto(baseUrl, { waitUntil: 'networkidle' })
  // the cards on screen draw their thumbnails; then nothing more is fetched
  await page.waitForFunction(() => /** @type {any} */ (window).__bitphys?.thumbnails >= 2, null, {
    timeout: 20000,
  })
  await page.waitForLoadState('networkidle')
  await page.waitForTimeout(300)
  const jsBytes = async () => (await Promise.all(js)).reduce((a, b) => a + b, 0)
  return { page, errors, jsBytes, files }
}

/**
 * Ids of the cards and the sidebar links that are shown, and the headings of shown groups.
 * @param {import('playwright-core').Page} page
 */
const shown = (page) =>
  page.evaluate(() => {
    /** @param {string} sel */
    const visible = (sel) =>
      [...document.querySelectorAll(sel)].filter((e) => /** @type {HTMLElement} */ (e).offsetParent !== null)
    return {
      cards: visible('#cards a[data-id]').map((a) => /** @type {HTMLElement} */ (a).dataset.id),
      list: visible('#scene-list a[data-id]').map((a) => /** @type {HTMLElement} */ (a).dataset.id),
      groups: visible('#cards li.group > h3').map((h) => h.textContent),
      status: document.getElementById('search-status')?.textContent ?? '',
    }
  })

describe('landing page', () => {
  /** @type {Awaited<ReturnType<typeof openLanding>>} */
  let desktop
  beforeAll(async () => {
    desktop = await openLanding(DESKTOP)
  })
  afterAll(async () => {
    await desktop?.page.close()
  })

  it(`loads light: under ${MAX_JS_KIB} KiB of JS at 1280 × 800, no PixiJS until a scene opens`, async () => {
    const { page, errors, jsBytes, files } = desktop
    {
      const kib = (await jsBytes()) / 1024
      console.log(`landing page JS: ${kib.toFixed(1)} KiB in ${files.length} files`)
      expect(files.length, 'positive control: JS was counted').toBeGreaterThan(0)
      expect(kib).toBeLessThan(MAX_JS_KIB)
      // the build's chunk map (global setup) says which fetched files hold PixiJS: none
      const chunks = inject('chunks')
      const fetched = Object.keys(chunks).filter((c) => files.some((f) => c.endsWith(f)))
      expect(fetched.length, 'positive control: fetched files are in the chunk map').toBe(new Set(files).size)
      const pixi = fetched.filter((c) => chunks[c].some((m) => m.includes('node_modules/pixi.js')))
      expect(pixi).toEqual([])
      // a card further down draws its thumbnail once it is scrolled into view
      // (every card is drawn in test/e2e/gallery.test.js)
      const before = await page.evaluate(() => /** @type {any} */ (window).__bitphys.thumbnails)
      expect(before, 'only the cards on screen are drawn at first').toBeLessThan(SCENES.length)
      // the last card of the last group: below the fold at 1280 × 800
      await page.locator('#cards a').last().scrollIntoViewIfNeeded()
      await page.waitForFunction((n) => /** @type {any} */ (window).__bitphys.thumbnails > n, before)
      expect(errors).toEqual([])
    }
  })

  it('groups the scenes under category headings; the search box filters cards and list as you type', async () => {
    const { page, errors } = desktop
    {
      const all = await shown(page)
      expect(all.cards.length).toBe(SCENES.length)
      expect(all.list.length).toBe(SCENES.length)
      expect(all.groups).toEqual(CATEGORIES.map((c) => c.title))
      // every card sits in its scene's category group
      const inGroup = await page.evaluate(() =>
        [...document.querySelectorAll('#cards li.group')].flatMap((g) =>
          [...g.querySelectorAll('a[data-id]')].map(
            (a) =>
              `${/** @type {HTMLElement} */ (a).dataset.id}:${/** @type {HTMLElement} */ (g).dataset.category}`,
          ),
        ),
      )
      expect(inGroup.sort()).toEqual(SCENES.map((s) => `${s.id}:${s.category}`).sort())

      // "/" reaches the box from anywhere on the page
      await page.locator('#landing h2').click()
      await page.keyboard.press('/')
      expect(await page.evaluate(() => document.activeElement?.id)).toBe('scene-search')
      // typed one key at a time: the list narrows as the word grows
      await page.keyboard.type('slin', { delay: 30 })
      let s = await shown(page)
      expect(s.cards).toEqual(['slingshot'])
      expect(s.list).toEqual(['slingshot'])
      expect(s.groups).toEqual(['Games'])
      expect(s.status).toBe(`1 of ${SCENES.length} scenes`)
      // a category name matches its scenes; a word of a description matches too
      await page.fill('#scene-search', 'stacking')
      s = await shown(page)
      expect(s.cards.sort()).toEqual(
        SCENES.filter((x) => x.category === 'stacking')
          .map((x) => x.id)
          .sort(),
      )
      await page.fill('#scene-search', 'wheel motors')
      expect((await shown(page)).cards).toEqual(['car'])
      await page.fill('#scene-search', 'qwxz')
      s = await shown(page)
      expect(s.cards).toEqual([])
      expect(s.status).toMatch(/No scene matches/)
      // Escape clears; then Tab from the box reaches the first card and Enter opens it
      await page.focus('#scene-search')
      await page.keyboard.press('Escape')
      expect((await shown(page)).cards.length).toBe(SCENES.length)
      await page.keyboard.type('ragdoll')
      await page.keyboard.press('Tab')
      expect(await page.evaluate(() => /** @type {HTMLElement} */ (document.activeElement)?.dataset.id)).toBe(
        'ragdolls',
      )
      await page.keyboard.press('Enter')
      await waitForScene(page, 'ragdolls')
      // in a scene the sidebar's own box filters the grouped list
      await page.fill('#nav-search', 'slingshot')
      expect((await shown(page)).list).toEqual(['slingshot'])
      // back returns to the cards, still all there
      await page.goBack()
      await page.waitForFunction(() => /** @type {any} */ (window).__bitphys.landing === true)
      expect(await page.locator('#cards a').count()).toBe(SCENES.length)
      expect(errors).toEqual([])
    }
  })

  it('fits a phone: the search box and the cards stay inside 390 px, and search works by touch', async () => {
    const { page, errors } = await openLanding(PHONE)
    try {
      const box = await page.locator('#scene-search').boundingBox()
      expect(box).not.toBeNull()
      const b = /** @type {{ x: number, y: number, width: number, height: number }} */ (box)
      expect(b.x).toBeGreaterThanOrEqual(0)
      expect(b.x + b.width).toBeLessThanOrEqual(PHONE.width)
      expect(b.y + b.height, 'the box is on the first screen').toBeLessThan(PHONE.height / 2)
      expect(b.height, 'a finger-sized box').toBeGreaterThanOrEqual(36)
      const overflow = await page.evaluate(
        () =>
          [...document.querySelectorAll('#cards a')].filter(
            (a) => a.getBoundingClientRect().right > innerWidth + 0.5,
          ).length,
      )
      expect(overflow).toBe(0)
      await page.locator('#scene-search').tap()
      await page.keyboard.type('game')
      const s = await shown(page)
      expect(s.cards.sort()).toEqual(
        SCENES.filter((x) => x.category === 'games')
          .map((x) => x.id)
          .sort(),
      )
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })
})
