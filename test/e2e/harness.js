/**
 * Shared helpers for the browser tests: launching the system Chromium through playwright-core
 * (flags from test/e2e/README.md), opening a gallery page that records console errors
 * and page errors, and reading canvas screenshots.
 */
import { mkdirSync, writeFileSync } from 'node:fs'
import { resolve } from 'node:path'
import { chromium } from 'playwright-core'
import { inject } from 'vitest'
import { PNG } from 'pngjs'
import { SCENES } from '../../scenes/index.js'

export const SHOTS_DIR = resolve(import.meta.dirname, '../../test-results/screenshots')

/** The two sizes every scene is checked at. */
export const DESKTOP = { name: 'desktop', width: 1280, height: 800, mobile: false }
export const PHONE = { name: 'phone', width: 390, height: 844, mobile: true }

/** The gallery's canvas background (src/app/main.js BACKGROUND). */
export const BACKGROUND = [0x15, 0x18, 0x1d]

/** @returns {string} */
export function chromiumPath() {
  return process.env.CHROMIUM_PATH ?? '/usr/bin/chromium'
}

/** How the suite's Chromium is started (one server for the whole run: test/e2e/global-setup.js). */
export const LAUNCH_OPTIONS = {
  headless: true,
  args: [
    '--headless',
    '--no-sandbox',
    '--disable-gpu',
    '--disable-quic',
    '--no-first-run',
    '--disable-background-networking',
    '--disable-component-update',
    '--disable-sync',
  ],
}

/**
 * The headless Chromium of this run: a connection to the one the global setup started (each file
 * works in its own contexts, and its close() ends only its connection and contexts), or, run
 * outside the suite's setup, a Chromium of its own. One browser for all files: starting Chromium
 * and its software GPU process again for each of 13 files cost about 2 s each.
 */
export async function launchBrowser() {
  const ws = inject('browserWs')
  if (ws) return chromium.connect(ws)
  return chromium.launch({ executablePath: chromiumPath(), ...LAUNCH_OPTIONS })
}

/**
 * Open the gallery at #/<id> and wait until that scene renders frames. `errors` collects
 * console errors and uncaught page errors for the whole life of the page.
 * @param {import('playwright-core').Browser} browser
 * @param {string} baseUrl
 * @param {string} id
 * @param {{ width: number, height: number, mobile?: boolean }} [size] default 1280 × 800 desktop;
 *   mobile: touch events and a mobile viewport (a phone)
 */
export async function openScene(browser, baseUrl, id, size = DESKTOP) {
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
  page.on('requestfailed', (req) => errors.push(`request failed: ${req.url()} ${req.failure()?.errorText}`))
  await page.goto(`${baseUrl}#/${id}`)
  // an id the registry does not have falls back to the first scene (the routes test checks it)
  if (SCENES.some((s) => s.id === id)) await waitForScene(page, id)
  return { page, errors }
}

/**
 * @param {import('playwright-core').Page} page
 * @param {string} id
 */
export async function waitForScene(page, id) {
  await page.waitForFunction(
    (sid) => {
      const b = /** @type {any} */ (window).__bitphys
      return b?.ready === true && b.sceneId === sid && b.world !== null && b.frames > 0
    },
    id,
    { timeout: 20000 },
  )
}

/**
 * Wait until `n` more frames have been rendered.
 * @param {import('playwright-core').Page} page
 * @param {number} n
 */
export async function waitFrames(page, n) {
  const f0 = await page.evaluate(() => /** @type {any} */ (window).__bitphys.frames)
  await page.waitForFunction((f) => /** @type {any} */ (window).__bitphys.frames >= f, f0 + n, {
    timeout: 20000,
  })
}

/**
 * Screenshot only what the canvas draws: the HUD, panel and notices are hidden for the shot.
 * @param {import('playwright-core').Page} page
 * @returns {Promise<{ png: PNG, buffer: Buffer }>}
 */
export async function canvasShot(page) {
  await page.evaluate(() => {
    for (const id of ['hud', 'panel', 'notice']) {
      const el = document.getElementById(id)
      if (el) el.style.visibility = 'hidden'
    }
  })
  await waitFrames(page, 2)
  const buffer = await page.locator('#canvas-host canvas').screenshot()
  await page.evaluate(() => {
    for (const id of ['hud', 'panel', 'notice']) {
      const el = document.getElementById(id)
      if (el) el.style.visibility = ''
    }
  })
  return { png: PNG.sync.read(buffer), buffer }
}

/**
 * Does the pixel at (x, y) differ from the background by more than `tol` (sum of |ΔRGB|)?
 * @param {PNG} png @param {number} x @param {number} y @param {number} [tol]
 * @returns {boolean}
 */
export function differsFromBackground(png, x, y, tol = 40) {
  if (x < 0 || y < 0 || x >= png.width || y >= png.height) return false
  const i = 4 * (png.width * y + x)
  const d = png.data
  return (
    Math.abs(d[i] - BACKGROUND[0]) + Math.abs(d[i + 1] - BACKGROUND[1]) + Math.abs(d[i + 2] - BACKGROUND[2]) >
    tol
  )
}

/**
 * Any pixel within `r` px of (x, y) that is not background?
 * @param {PNG} png @param {number} x @param {number} y @param {number} r
 * @returns {boolean}
 */
export function drawnNear(png, x, y, r) {
  const cx = Math.round(x),
    cy = Math.round(y)
  for (let dy = -r; dy <= r; dy++)
    for (let dx = -r; dx <= r; dx++) if (differsFromBackground(png, cx + dx, cy + dy)) return true
  return false
}

/** @param {PNG} png @returns {number} */
export function countDrawn(png) {
  let n = 0
  for (let y = 0; y < png.height; y++)
    for (let x = 0; x < png.width; x++) if (differsFromBackground(png, x, y)) n++
  return n
}

/**
 * @param {string} name file name without extension
 * @param {Buffer} buffer PNG bytes
 * @returns {string} path written
 */
export function saveShot(name, buffer) {
  mkdirSync(SHOTS_DIR, { recursive: true })
  const path = resolve(SHOTS_DIR, `${name}.png`)
  writeFileSync(path, buffer)
  return path
}
