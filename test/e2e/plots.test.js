/**
 * The live plots and the profiler, read from the DOM at 1280 × 800: every plot's value axis names
 * its unit and its ticks resolve the data (distinct labels, no "−0": the figure's data-axis and
 * data-ticks mirror what the canvas draws), its legend names every series; the panel's profiler
 * checkbox turns settings.profile on for the running world and shows the stacked plot of the
 * step's stages and the table of their times and the world's counters, and off again.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest'
import { launchBrowser, openScene, saveShot, waitForScene, waitFrames } from './harness.js'

/** @type {import('playwright-core').Browser} */
let browser
const baseUrl = inject('baseUrl')
/** one page for the file, navigated by hash (a scene load is the slow part) */
/** @type {import('playwright-core').Page} */
let page
/** @type {string[]} */
let errors

beforeAll(async () => {
  browser = await launchBrowser()
  ;({ page, errors } = await openScene(browser, baseUrl, 'pendulum-rigid'))
})
afterAll(async () => {
  await browser?.close()
})

/**
 * Every plot in `root`: its title, value-axis label, tick labels and legend names.
 * @param {import('playwright-core').Page} page @param {string} root
 */
const readPlots = (page, root) =>
  page.evaluate(
    (sel) =>
      [...document.querySelectorAll(`${sel} figure.plot`)].map((f) => ({
        title: f.querySelector('.u-title')?.textContent ?? '',
        axis: f.getAttribute('data-axis') ?? '',
        ticks: (f.getAttribute('data-ticks') ?? '').split(' | ').filter((s) => s !== ''),
        // the series' names; the time axis's 't (s)' is not one of them
        legend: [...f.querySelectorAll('.u-legend .u-series .u-label')]
          .map((l) => l.textContent ?? '')
          .filter((l) => l !== 't (s)'),
      })),
    root,
  )

/**
 * @param {Awaited<ReturnType<typeof readPlots>>[number]} p @param {string} unit
 */
function expectReadable(p, unit) {
  const where = `${p.title}: axis '${p.axis}', ticks ${p.ticks.join(' / ')}`
  expect(p.axis, where).toContain(unit)
  expect(p.ticks.length, where).toBeGreaterThanOrEqual(2)
  expect(new Set(p.ticks).size, where).toBe(p.ticks.length)
  for (const t of p.ticks) expect(t, where).not.toMatch(/^[−-]0(\.0*)?$/)
  expect(p.legend.length, where).toBeGreaterThan(0)
  expect(new Set(p.legend).size, where).toBe(p.legend.length)
}

/** @param {import('playwright-core').Page} page @param {string} id */
async function go(page, id) {
  await page.evaluate((h) => {
    location.hash = h
  }, `#/${id}`)
  await waitForScene(page, id)
  // half a second of plot samples (one per 1/20 s of simulated time)
  await page.waitForFunction(() => /** @type {any} */ (window).__bitphys.plots?.drawn() >= 10, null, {
    timeout: 15000,
  })
  await waitFrames(page, 2)
}

describe('live plots: units, ticks and legends', () => {
  it('energy error in %, the angle error in rad, the cradle offset, the tracks named, the bridge load', async () => {
    await go(page, 'pendulum-rigid')
    let plots = await readPlots(page, '#plots')
    expect(plots.map((p) => p.title)).toEqual(['Energy error (%)', 'Angle error (angle space) (rad)'])
    expectReadable(plots[0], '%')
    expectReadable(plots[1], 'rad')

    await go(page, 'newtons-cradle')
    plots = await readPlots(page, '#plots')
    expectReadable(plots[0], 'J')
    expectReadable(plots[1], 'kg·m/s')
    // short labels: the axis carries the offset, not each tick
    for (const t of plots[0].ticks) expect(t.length, plots[0].ticks.join(' / ')).toBeLessThanOrEqual(7)

    await go(page, 'collisions')
    plots = await readPlots(page, '#plots')
    expectReadable(plots[0], 'J')
    expect(plots[0].legend).toEqual(['Elastic track', 'Inelastic track', 'Sticky track'])
    saveShot('plots-collisions-desktop', await page.locator('#plots').screenshot())

    // the scene the profiler test goes on with: loads in N, two series
    await go(page, 'mechanisms')
    plots = await readPlots(page, '#plots')
    expectReadable(plots[0], 'N')
    expect(plots[0].legend.length).toBe(2)
    expect(errors).toEqual([])
  })
})

describe('profiler', () => {
  it('the panel checkbox profiles the running world: stacked stages, a table, the counters; off again', async () => {
    await go(page, 'mechanisms')
    const profiling = () => page.evaluate(() => /** @type {any} */ (window).__bitphys.world.settings.profile)
    expect(await profiling()).toBe(false)
    expect(await page.locator('#profiler').isVisible()).toBe(false)
    const box = page.locator('.tp-lblv', { hasText: 'profiler' }).locator('.tp-ckbv_w')
    await box.click()
    expect(await profiling()).toBe(true)
    await expect.poll(() => page.locator('#profiler').isVisible()).toBe(true)
    // samples, and the table filled (it refreshes every 250 ms)
    await waitFrames(page, 6)
    await page.waitForFunction(
      () => document.querySelector('#profiler .prof-stages tbody td')?.textContent !== '—',
      null,
      { timeout: 10000 },
    )
    const step0 = await page.evaluate(() => /** @type {any} */ (window).__bitphys.world.stepProfile.step)
    expect(step0).toBeGreaterThan(0)
    saveShot('profiler-desktop', await page.screenshot())
    const [plot] = await readPlots(page, '#profiler')
    expectReadable(plot, 's')
    for (const s of ['detect (collide)', 'prepare', 'solve', 'relax', 'sleep islands'])
      expect(plot.legend).toContain(s)
    /** the table: stage → [now, mean, max] */
    const table = await page.evaluate(() =>
      Object.fromEntries(
        [...document.querySelectorAll('#profiler .prof-stages tbody tr')].map((r) => [
          /** @type {HTMLElement} */ (r).dataset.stage,
          [...r.querySelectorAll('td')].map((td) => Number(td.textContent)),
        ]),
      ),
    )
    expect(Object.keys(table)).toEqual(expect.arrayContaining(['detect', 'solve', 'relax', 'sleep', 'step']))
    for (const [stage, [now, mean, max]] of Object.entries(table)) {
      expect(now, stage).toBeGreaterThanOrEqual(0)
      expect(mean, stage).toBeGreaterThanOrEqual(0)
      expect(max, stage).toBeGreaterThanOrEqual(mean)
    }
    expect(table.step[2]).toBeGreaterThan(0)
    const counts = await page.evaluate(() =>
      Object.fromEntries(
        [...document.querySelectorAll('#profiler .prof-counts tbody tr')].map((r) => [
          /** @type {HTMLElement} */ (r).dataset.count,
          [...r.querySelectorAll('td')].map((td) => td.textContent),
        ]),
      ),
    )
    const world = await page.evaluate(() => {
      const w = /** @type {any} */ (window).__bitphys.world
      return { awake: w.q.awake.dense.length, asleep: w.q.sleeping.dense.length }
    })
    // the bodies, awake or asleep, all counted
    expect(Number(counts.bodies[0]) + Number(counts.bodies[1])).toBe(world.awake + world.asleep)
    expect(Number(counts.contacts[0])).toBeGreaterThan(0)
    expect(counts.islands[0]).toMatch(/^\d+$/)

    await box.click()
    expect(await profiling()).toBe(false)
    expect(await page.locator('#profiler').isVisible()).toBe(false)
    const step1 = await page.evaluate(() => /** @type {any} */ (window).__bitphys.world.stepProfile.step)
    await waitFrames(page, 10)
    expect(await page.evaluate(() => /** @type {any} */ (window).__bitphys.world.stepProfile.step)).toBe(
      step1,
    )
    expect(errors).toEqual([])
  })
})
