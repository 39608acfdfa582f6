import { describe, expect, it } from 'vitest'
import { TICKS, formatTicks, niceTicks, plotRange, plotUnit, seriesInfo } from '../src/app/plot-format.js'
import { createRng } from '../src/math/random.js'
import { SCENES } from '../scenes/index.js'

/**
 * The axis a plot of data from `lo` to `hi` shows, as plots.js builds it.
 * @param {number} lo @param {number} hi @param {string} unit
 */
function axisFor(lo, hi, unit) {
  const [min, max] = plotRange(lo, hi)
  const ticks = niceTicks(min, max, TICKS)
  return { ticks, ...formatTicks(ticks, unit) }
}

/** @param {string} s typeset label back to a number */
const parse = (s) => Number(s.replace('−', '-'))

/**
 * What an axis label says: the power of ten its ticks are in and the offset added to them
 * ("µJ + 22.667 J" → e = −6, offset 22.667).
 * @param {string} axis @param {string} unit
 */
function readAxis(axis, unit) {
  const m = /^(.*?) ([+−]) (\S+)/.exec(axis)
  const head = m ? m[1] : axis
  const offset = m ? (m[2] === '−' ? -1 : 1) * parse(m[3]) : 0
  const sup = '⁰¹²³⁴⁵⁶⁷⁸⁹'
  /** @type {Record<string, number>} */
  const prefixes = { '': 0, f: -15, p: -12, n: -9, µ: -6, m: -3, k: 3, M: 6, G: 9, T: 12 }
  let e = 0
  if (head.startsWith('×10'))
    e = Number(
      [...head.slice(3).split(' ')[0]].map((c) => (c === '⁻' ? '-' : String(sup.indexOf(c)))).join(''),
    )
  else if (head !== '×1') {
    expect(head.endsWith(unit), axis).toBe(true)
    e = prefixes[head.slice(0, head.length - unit.length)]
  }
  expect(Number.isFinite(e), axis).toBe(true)
  return { e, offset }
}

/** Labels a reader can trust: distinct, no signed zero, at least two to read a scale from. */
function expectReadable(/** @type {string[]} */ labels) {
  expect(labels.length).toBeGreaterThanOrEqual(2)
  expect(new Set(labels).size).toBe(labels.length)
  for (const l of labels) expect(l).not.toMatch(/^[−-]0(\.0*)?$/)
}

describe('plot axis format: the cases the gallery showed wrong', () => {
  it('an energy error of a few 1e-9 % reads in powers of ten of %, not 0 / −0 / −0', () => {
    const a = axisFor(-3e-9, 2e-9, '%')
    expectReadable(a.labels)
    expect(a.axis).toBe('×10⁻⁹ %')
    // each label, scaled back, is its tick
    for (let i = 0; i < a.ticks.length; i++) expect(parse(a.labels[i]) * 1e-9).toBeCloseTo(a.ticks[i], 15)
  })

  it('an angle error of tens of microradians reads in µrad, not 0, 0', () => {
    const a = axisFor(0, 4e-5, 'rad')
    expectReadable(a.labels)
    expect(a.axis).toBe('µrad')
    expect(a.labels).toContain('20')
  })

  it("the cradle's 22.6675 J ± 0.4 mJ reads as an offset with short labels, not 22.667 / 22.668", () => {
    const a = axisFor(22.6671, 22.6679, 'J')
    expectReadable(a.labels)
    expect(a.axis).toBe('µJ + 22.667 J')
    for (const l of a.labels) expect(l.length).toBeLessThanOrEqual(4)
    for (let i = 0; i < a.ticks.length; i++)
      expect(22.667 + parse(a.labels[i]) * 1e-6).toBeCloseTo(a.ticks[i], 9)
  })

  it('ordinary ranges stay plain: metres, newtons, degrees', () => {
    const m = axisFor(0, 2.5, 'm')
    expect(m.axis).toBe('m')
    expect(m.labels.map(parse)).toEqual(m.ticks)
    expect(axisFor(-400, 1200, 'N').axis).toBe('N')
    expect(axisFor(0, 30, '°').axis).toBe('°')
  })

  it('a constant series or no data still gets readable ticks', () => {
    expectReadable(axisFor(0, 0, 'J').labels)
    expectReadable(axisFor(981, 981, 'N').labels)
    expect(plotRange(Number.NaN, Number.NaN)).toEqual([0, 1])
  })

  it('random ranges, large and tiny: labels short and distinct, never −0, each within a hundredth of a step of its tick', () => {
    const rng = createRng(32).next
    for (let n = 0; n < 400; n++) {
      const centre = (rng() - 0.5) * 10 ** Math.floor(rng() * 16 - 8)
      const span = 10 ** (rng() * 14 - 12) * (1 + Math.abs(centre))
      const unit = ['J', '%', '', 'kg·m/s'][n % 4]
      const a = axisFor(centre - span / 2, centre + span / 2, unit)
      expectReadable(a.labels)
      // short enough for the axis: at most 4 significant digits, a sign and a point
      for (const l of a.labels) expect(l.length, `${a.axis} ${a.labels}`).toBeLessThanOrEqual(7)
      const step = a.ticks[1] - a.ticks[0]
      // the value each label stands for, read from the axis label's scale and offset
      const { e, offset } = readAxis(a.axis, unit)
      for (let i = 0; i < a.ticks.length; i++)
        expect(
          Math.abs(parse(a.labels[i]) * 10 ** e + offset - a.ticks[i]),
          `${a.axis} ${a.labels} ${a.ticks}`,
        ).toBeLessThan(step / 100)
    }
  })
})

describe('plot legends and units from the metrics', () => {
  it("the collision tracks' series are named by their tracks, not 'kinetic energy now' three times", async () => {
    const scene = (await import('../scenes/collisions/index.js')).default
    const names = seriesInfo(scene.plots?.[0].series ?? [], scene.metricsSpec ?? {}).map((s) => s.label)
    expect(names).toEqual(['Elastic track', 'Inelastic track', 'Sticky track'])
  })

  it('a percent metric is plotted ×100 in %', async () => {
    const scene = (await import('../scenes/pendulum-rigid/index.js')).default
    const plot = /** @type {import('../src/scene.js').PlotSpec} */ (scene.plots?.[0])
    expect(plotUnit(plot, scene.metricsSpec ?? {})).toBe('%')
    expect(seriesInfo(plot.series, scene.metricsSpec ?? {})[0]).toMatchObject({ scale: 100, unit: '%' })
  })

  it('every plot of every scene has a unit its metrics agree with and a distinct name per series', async () => {
    for (const entry of SCENES) {
      const scene = (await entry.load()).default
      for (const plot of scene.plots ?? []) {
        const where = `${entry.id}: ${plot.title}`
        expect(plotUnit(plot, scene.metricsSpec ?? {}), where).not.toBe('')
        const names = seriesInfo(plot.series, scene.metricsSpec ?? {}).map((s) => s.label)
        expect(new Set(names).size, where).toBe(names.length)
      }
    }
  })

  it('a plot whose declared unit disagrees with its metrics is an error naming both', () => {
    const specs = { e: { label: 'energy', unit: 'J' } }
    expect(() => plotUnit({ title: 'E', unit: 'N', series: ['e'] }, specs)).toThrow(/'N'.*'J'/)
  })
})
