/**
 * SVG charts with Observable Plot, rendered in Node on linkedom's DOM (no browser): log–log
 * work-precision lines and grouped bars. Each chart is a standalone .svg (series are labelled at
 * their line ends instead of an HTML legend, so the file is pure SVG).
 */
import { writeFileSync } from 'node:fs'
import * as Plot from '@observablehq/plot'
import { parseHTML } from 'linkedom'

/**
 * @param {any} node Plot's output element
 * @returns {string} standalone SVG text
 */
function toSvg(node) {
  let svg = node.outerHTML
  if (!svg.includes('xmlns=')) svg = svg.replace('<svg', '<svg xmlns="http://www.w3.org/2000/svg"')
  return `${svg}\n`
}

/** A fresh document for one chart. */
function doc() {
  return parseHTML('<!doctype html><html><head></head><body></body></html>').document
}

/**
 * @typedef {object} LineDatum
 * @property {string} series     one line per series (integrator, engine...)
 * @property {number} x
 * @property {number} y
 * @property {string} [label]    point label (dt, substeps)
 */

/**
 * Log–log line chart (work-precision diagram). Non-finite or non-positive points are dropped
 * (a diverged run has no error to draw; the JSON keeps it).
 * @param {string} path output .svg
 * @param {LineDatum[]} data
 * @param {{ title: string, x: string, y: string, subtitle?: string, logX?: boolean }} o
 */
export function lineChart(path, data, o) {
  const ok = data.filter((d) => Number.isFinite(d.x) && Number.isFinite(d.y) && d.x > 0 && d.y > 0)
  const node = Plot.plot({
    document: doc(),
    width: 720,
    height: 440,
    marginRight: 120,
    style: { background: 'white', fontSize: '11px' },
    title: o.title,
    subtitle: o.subtitle,
    grid: true,
    x: o.logX === false ? { label: o.x } : { type: 'log', label: o.x, ...decades(ok.map((d) => d.x)) },
    y: { type: 'log', label: o.y, ...decades(ok.map((d) => d.y)) },
    color: { type: 'categorical', scheme: 'tableau10' },
    marks: [
      // z named explicitly: a short run has one or two points per series, and Plot warns about
      // an implicit z of high cardinality (it guesses a quantitative colour); one line per series is meant
      Plot.line(ok, { x: 'x', y: 'y', z: 'series', stroke: 'series', strokeWidth: 1.5 }),
      Plot.dot(ok, { x: 'x', y: 'y', stroke: 'series', fill: 'white', r: 3 }),
      Plot.text(ok, { x: 'x', y: 'y', text: 'label', dy: -8, fontSize: 8, fill: 'series', fillOpacity: 0.7 }),
      Plot.text(
        ok,
        Plot.selectLast({
          x: 'x',
          y: 'y',
          z: 'series',
          text: 'series',
          fill: 'series',
          dx: 6,
          textAnchor: 'start',
          fontWeight: 'bold',
        }),
      ),
    ],
  })
  // Plot wraps a titled chart in <figure>; keep the whole figure's SVG children in one <svg>
  writeFileSync(path, figureToSvg(node, o))
}

/**
 * Ticks at whole powers of ten (labelled 1e−3 …), thinned to at most 8, for a log axis.
 * @param {number[]} values
 * @returns {{ ticks?: number[], tickFormat?: (d: number) => string }}
 */
function decades(values) {
  if (values.length === 0) return {}
  const lo = Math.floor(Math.log10(Math.min(...values)))
  const hi = Math.ceil(Math.log10(Math.max(...values)))
  const every = Math.max(1, Math.ceil((hi - lo + 1) / 8))
  const ticks = []
  for (let p = lo; p <= hi; p += every) ticks.push(10 ** p)
  return {
    ticks,
    tickFormat: (d) =>
      d >= 0.01 && d <= 1000 ? String(Number(d.toPrecision(1))) : `1e${Math.round(Math.log10(d))}`,
  }
}

/**
 * Grouped horizontal bar chart (ms/step per engine per scene), log x.
 * @param {string} path
 * @param {{ group: string, bar: string, value: number, note?: string }[]} data
 * @param {{ title: string, x: string, subtitle?: string }} o
 */
export function barChart(path, data, o) {
  const ok = data
    .filter((d) => Number.isFinite(d.value) && d.value > 0)
    .map((d) => ({ ...d, row: `${d.group} · ${d.bar}` }))
  const floor = 10 ** Math.floor(Math.log10(Math.min(...ok.map((d) => d.value))))
  const node = Plot.plot({
    document: doc(),
    width: 760,
    height: 60 + ok.length * 16,
    marginLeft: 230,
    marginRight: 170,
    style: { background: 'white', fontSize: '11px' },
    title: o.title,
    subtitle: o.subtitle,
    x: {
      type: 'log',
      label: o.x,
      grid: true,
      domain: [floor, 2 * Math.max(...ok.map((d) => d.value))],
      ...decades([floor, ...ok.map((d) => d.value)]),
    },
    y: { label: null, domain: ok.map((d) => d.row) },
    color: { type: 'categorical', scheme: 'tableau10' },
    marks: [
      Plot.barX(ok, { x1: floor, x2: 'value', y: 'row', fill: 'bar' }),
      Plot.text(ok, {
        x: 'value',
        y: 'row',
        text: (d) => `${d.value.toPrecision(3)}${d.note ? ` · ${d.note}` : ''}`,
        dx: 4,
        textAnchor: 'start',
        fontSize: 9,
      }),
    ],
  })
  writeFileSync(path, figureToSvg(node, o))
}

/**
 * Plot returns an <svg> for a bare chart and a <figure> (title, subtitle, svg) when titled: turn
 * the figure into one SVG with the title drawn as text above the chart.
 * @param {any} node @param {{ title: string, subtitle?: string }} o
 * @returns {string}
 */
function figureToSvg(node, o) {
  if (node.tagName?.toLowerCase() === 'svg') return toSvg(node)
  const svg = node.querySelector('svg')
  const w = Number(svg.getAttribute('width'))
  const h = Number(svg.getAttribute('height'))
  const top = o.subtitle ? 44 : 28
  const esc = (/** @type {string} */ s) => s.replace(/&/g, '&amp;').replace(/</g, '&lt;')
  const inner = toSvg(svg).replace(/^<svg/, `<svg y="${top}"`)
  return (
    `<svg xmlns="http://www.w3.org/2000/svg" width="${w}" height="${h + top}" viewBox="0 0 ${w} ${h + top}" font-family="system-ui, sans-serif">\n` +
    `<rect width="100%" height="100%" fill="white"/>\n` +
    `<text x="10" y="20" font-size="15" font-weight="bold">${esc(o.title)}</text>\n` +
    (o.subtitle ? `<text x="10" y="37" font-size="11" fill="#555">${esc(o.subtitle)}</text>\n` : '') +
    `${inner}</svg>\n`
  )
}
