/**
 * Worker mode in the gallery (src/app/worker-mode.js): rain steps in a Web Worker and the page
 * draws bodies that move, with cross-origin isolation (the preview's COOP/COEP headers: poses on
 * a SharedArrayBuffer) and without (the same build served with no headers: a copy per step); the
 * main thread's time per frame for rain 4000 in-thread and in Worker mode; the platformer in
 * Worker mode walks on a held key.
 */
import { readFile } from 'node:fs/promises'
import { createServer } from 'node:http'
import { extname, join, normalize } from 'node:path'
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest'
import { canvasShot, countDrawn, launchBrowser, openScene, waitFrames, waitForScene } from './harness.js'

/** @type {import('playwright-core').Browser} */
let browser
const baseUrl = inject('baseUrl')
const outDir = inject('outDir')
/** @type {import('node:http').Server} */
let plain
let plainUrl = ''

const TYPES = /** @type {Record<string, string>} */ ({
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.png': 'image/png',
  '.json': 'application/json',
  '.svg': 'image/svg+xml',
})

beforeAll(async () => {
  browser = await launchBrowser()
  // the same build, served with no isolation headers
  plain = createServer(async (req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname)).replace(
      /^(\.\.[/\\])+/,
      '',
    )
    const file = join(outDir, path.endsWith('/') ? `${path}index.html` : path)
    try {
      const body = await readFile(file)
      res.writeHead(200, { 'Content-Type': TYPES[extname(file)] ?? 'application/octet-stream' })
      res.end(body)
    } catch {
      res.writeHead(404)
      res.end()
    }
  })
  await new Promise((r) => plain.listen(0, '127.0.0.1', () => r(null)))
  const addr = /** @type {import('node:net').AddressInfo} */ (plain.address())
  plainUrl = `http://127.0.0.1:${addr.port}/`
})
afterAll(async () => {
  await browser?.close()
  await new Promise((r) => plain?.close(() => r(null)))
})

/** @param {import('playwright-core').Page} page */
async function workerReady(page) {
  await page.waitForFunction(() => /** @type {any} */ (window).__bitphys.worker?.on === true, null, {
    timeout: 20000,
  })
}

/**
 * The lowest falling circle's height and the worker's step count, read from the mirror.
 * @param {import('playwright-core').Page} page
 */
const rainState = (page) =>
  page.evaluate(() => {
    const b = /** @type {any} */ (window).__bitphys
    const w = b.world
    const { circles } = w.resources.rain
    const objs = w.resources.render.objs
    return {
      shown: circles.filter((/** @type {number} */ e) => objs[e]?.visible === true).length,
      drawnY: objs[circles[circles.length - 1]]?.position.y,
      y: w.components.Position.y[circles[circles.length - 1]],
      steps: b.loop.ww.stepCount,
      isolated: globalThis.crossOriginIsolated,
      shared: b.worker.shared,
    }
  })

describe('rain in Worker mode', () => {
  it('without cross-origin isolation (a copy per step): bodies drawn and moving, no errors', async () => {
    const { page, errors } = await openScene(browser, plainUrl, 'rain?worker=1&count=300')
    try {
      await waitForScene(page, 'rain')
      await workerReady(page)
      const s0 = await rainState(page)
      expect(s0.isolated).toBe(false)
      expect(s0.shared).toBe(false)
      await waitFrames(page, 10)
      const s1 = await rainState(page)
      expect(s1.steps).toBeGreaterThan(s0.steps)
      expect(s1.y, 'the top circle falls (+y is down)').toBeGreaterThan(s0.y + 0.05)
      expect(countDrawn((await canvasShot(page)).png)).toBeGreaterThan(2000)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })

  it('with it (shared memory), rain 4000: the main thread costs well under in-thread a frame', async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'rain?count=4000')
    try {
      await waitForScene(page, 'rain')
      expect(await page.evaluate(() => /** @type {any} */ (window).__bitphys.world.params.count)).toBe(4000)
      /**
       * Median ms of the frame callback over `n` frames, measured in the page (src/app/main.js):
       * the median, not the mean, so a frame the OS took the core from (2 cores, the worker and
       * the compositor on them too) does not decide it
       */
      const measure = async (/** @type {number} */ n) => {
        await waitFrames(page, 3)
        await page.evaluate(() => {
          const b = /** @type {any} */ (window).__bitphys
          b.frameMs.length = 0
        })
        await waitFrames(page, n)
        return page.evaluate(() => {
          const t = [.../** @type {number[]} */ (/** @type {any} */ (window).__bitphys.frameMs)].sort(
            (a, b) => a - b,
          )
          return t[t.length >> 1]
        })
      }
      const inThread = await measure(12)
      // the panel's toggle: the same parameters, now stepped in a worker
      await page.locator('.tp-lblv', { hasText: 'physics in a worker' }).locator('.tp-ckbv_w').click()
      await workerReady(page)
      expect(await page.evaluate(() => /** @type {any} */ (window).__bitphys.world.params.count)).toBe(4000)
      const s0 = await rainState(page)
      expect(s0.isolated).toBe(true)
      expect(s0.shared).toBe(true)
      const inWorker = await measure(12)
      console.log(
        `rain 4000, main-thread ms per frame: in-thread ${inThread.toFixed(2)}, Worker mode ${inWorker.toFixed(2)}`,
      )
      expect(inWorker).toBeLessThan(0.5 * inThread)
      const s1 = await rainState(page)
      expect(s1.steps).toBeGreaterThan(s0.steps)
      expect(s1.y, 'the top circle falls (+y is down)').toBeGreaterThan(s0.y + 0.05)
      // drawn: every circle has its display object, shown, and the top one's moved with it
      // (read from the render's objects: a canvas shot of 4000 discs costs seconds here)
      expect(s1.shown).toBe(4000)
      expect(s1.drawnY).not.toBe(s0.drawnY)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })
})

describe('a game in Worker mode', () => {
  it('the platformer walks on a held key', async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'platformer?worker=1')
    try {
      await waitForScene(page, 'platformer')
      await workerReady(page)
      const x = () =>
        page.evaluate(() => {
          const w = /** @type {any} */ (window).__bitphys.world
          return w.components.Position.x[w.resources.platformer.player]
        })
      const x0 = await x()
      await page.keyboard.down('ArrowRight')
      await page.waitForFunction(
        (start) => {
          const w = /** @type {any} */ (window).__bitphys.world
          return w.components.Position.x[w.resources.platformer.player] > start + 1
        },
        x0,
        { timeout: 10000 },
      )
      await page.keyboard.up('ArrowRight')
      expect(await x()).toBeGreaterThan(x0 + 1)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })
})
