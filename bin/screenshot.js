#!/usr/bin/env node
/**
 * npm run screenshot [-- --out docs/gallery.png] [--width 1280 --height 800] [--scale 0.75]
 *
 * Regenerates the README's picture of the gallery: builds the gallery with Vite into
 * test-results/screenshot-dist, serves it with `vite preview` on 127.0.0.1, opens the landing
 * page in the system Chromium through the browser tests' harness (test/e2e/harness.js: never
 * downloads a browser; CHROMIUM_PATH picks another), waits until the cards on screen have drawn
 * their thumbnails and nothing more is fetched, and writes a PNG of the page. The page is laid
 * out at --width × --height CSS px and shot at --scale device pixels per CSS px (1280 × 800 at
 * 0.75 is a 960 × 600 picture), which keeps the committed file small.
 */
import { writeFileSync } from 'node:fs'
import { resolve } from 'node:path'
import { parseArgs } from 'node:util'
import { build, preview } from 'vite'
import { launchBrowser } from '../test/e2e/harness.js'

const ROOT = resolve(import.meta.dirname, '..')

const { values } = parseArgs({
  options: {
    out: { type: 'string', default: 'docs/gallery.png' },
    width: { type: 'string', default: '1280' },
    height: { type: 'string', default: '800' },
    scale: { type: 'string', default: '0.75' },
  },
  strict: true,
})

/**
 * @param {string} name @param {string | undefined} text @param {number} min @param {number} max
 * @returns {number}
 */
function number(name, text, min, max) {
  const v = Number(text)
  if (!Number.isFinite(v) || v < min || v > max)
    throw new Error(`screenshot: --${name} must be a number in [${min}, ${max}], got '${text}'`)
  return v
}

const width = Math.round(number('width', values.width, 320, 3840))
const height = Math.round(number('height', values.height, 320, 2160))
const scale = number('scale', values.scale, 0.25, 2)
const out = resolve(ROOT, String(values.out))
const outDir = resolve(ROOT, 'test-results/screenshot-dist')

await build({
  root: ROOT,
  configFile: resolve(ROOT, 'vite.config.js'),
  logLevel: 'warn',
  build: { outDir, emptyOutDir: true },
})
const server = await preview({
  root: ROOT,
  configFile: resolve(ROOT, 'vite.config.js'),
  logLevel: 'warn',
  build: { outDir },
  preview: { host: '127.0.0.1', port: 4180, strictPort: false, open: false },
})
const url = server.resolvedUrls?.local[0]
if (!url) throw new Error('screenshot: vite preview did not report a local URL')
const browser = await launchBrowser()
try {
  const page = await browser.newPage({ viewport: { width, height }, deviceScaleFactor: scale })
  await page.goto(url, { waitUntil: 'networkidle' })
  // the cards on screen draw their thumbnails one per idle slot; wait until they stop
  let drawn = -1
  for (let i = 0; i < 40; i++) {
    await page.waitForTimeout(250)
    const n = await page.evaluate(() => /** @type {any} */ (window).__bitphys?.thumbnails ?? 0)
    if (n > 0 && n === drawn) break
    drawn = n
  }
  await page.waitForLoadState('networkidle')
  const png = await page.screenshot({ type: 'png' })
  writeFileSync(out, png)
  console.log(
    `screenshot: ${out} (${Math.round(width * scale)} × ${Math.round(height * scale)} px, ${(png.length / 1024).toFixed(0)} KiB, ${drawn} thumbnails)`,
  )
} finally {
  await browser.close()
  await server.close()
}
