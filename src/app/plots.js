/**
 * Live plots of a scene's metrics against simulated time, drawn with uPlot (a small, well-kept
 * time-series chart library; a gallery dependency only: the library never imports this file).
 *
 * A scene lists its plots as `plots: [{ title, unit, series: [metric names] }]` (src/scene.js
 * PlotSpec); the legend's names, the unit and the scale (a percent metric is plotted ×100) come
 * from its metricsSpec (src/app/plot-format.js seriesInfo, plotUnit), and the value axis's ticks
 * and unit are chosen from the visible range each time it is drawn (formatTicks: an SI prefix,
 * a power of ten or an offset, so a tiny change still reads). The axis's labels are also written
 * to the plot's figure (data-axis, data-ticks) for assistive tools and the browser tests.
 * Samples are taken at most every SAMPLE_S of simulated time and the last WINDOW_S seconds are
 * kept in preallocated ring buffers, so a long run costs the same as a short one. A reset (the
 * clock going back) clears the plots.
 */
import uPlot from 'uplot'
import 'uplot/dist/uPlot.min.css'
import { TICKS, formatTicks, niceTicks, plotRange, plotUnit, seriesInfo } from './plot-format.js'

/** s of simulated time between samples, and the window shown */
const SAMPLE_S = 1 / 20
const WINDOW_S = 20
const CAPACITY = Math.ceil(WINDOW_S / SAMPLE_S) + 2
const COLORS = ['#4fc3f7', '#ffb74d', '#81c784', '#e57373', '#ba68c8']

/**
 * @typedef {object} LivePlots
 * @property {(world: import('../world.js').PhysicsWorld, metrics: Record<string, any> | undefined) => void} sample
 * @property {boolean} active  the scene has plots
 * @property {() => number} drawn  samples shown in the first plot (tests read it)
 * @property {() => void} resize
 * @property {() => void} dispose
 */

/**
 * @param {HTMLElement} container
 * @param {import('../scene.js').Scene} scene
 * @returns {LivePlots}
 */
export function createPlots(container, scene) {
  container.textContent = ''
  const specs = scene.plots ?? []
  container.hidden = specs.length === 0
  // the sidebar heading above the plots goes with them
  const heading = container.previousElementSibling
  if (heading instanceof HTMLElement && heading.tagName === 'H2') heading.hidden = specs.length === 0
  const labels = scene.metricsSpec ?? {}
  /** @type {{ u: uPlot, series: readonly string[], scale: number[], t: Float64Array, y: Float64Array[], n: number }[]} */
  const charts = []
  const width = () => Math.max(160, container.clientWidth || 200)
  for (const spec of specs) {
    const box = document.createElement('figure')
    box.className = 'plot'
    container.appendChild(box)
    const info = seriesInfo(spec.series, labels)
    const unit = unitOf(spec, labels)
    const u = new uPlot(
      {
        title: unit ? `${spec.title} (${unit})` : spec.title,
        width: width(),
        height: 120,
        pxAlign: false,
        cursor: { show: false },
        legend: { show: true, live: false },
        scales: { x: { time: false }, y: { range: (_u, min, max) => plotRange(min, max) } },
        axes: [
          { stroke: '#9aa3ad', grid: { stroke: '#2a3038' }, ticks: { stroke: '#2a3038' }, size: 28 },
          valueAxis(box, unit),
        ],
        series: [
          { label: 't (s)' },
          ...info.map((s, i) => ({ label: s.label, stroke: COLORS[i % COLORS.length], width: 1.5 })),
        ],
      },
      [[], ...spec.series.map(() => [])],
      box,
    )
    charts.push({
      u,
      series: spec.series,
      scale: info.map((s) => s.scale),
      t: new Float64Array(CAPACITY),
      y: spec.series.map(() => new Float64Array(CAPACITY)),
      n: 0,
    })
  }
  let lastT = Number.NEGATIVE_INFINITY

  return {
    active: charts.length > 0,
    sample(world, metrics) {
      if (charts.length === 0 || !metrics) return
      const t = world.time
      if (t < lastT) {
        for (const c of charts) c.n = 0 // the scene was reset
        lastT = Number.NEGATIVE_INFINITY
      }
      if (t - lastT < SAMPLE_S) return
      lastT = t
      for (const c of charts) {
        // drop the oldest sample when the window is full (copyWithin: no allocation)
        if (c.n === CAPACITY) {
          c.t.copyWithin(0, 1)
          for (const y of c.y) y.copyWithin(0, 1)
          c.n--
        }
        c.t[c.n] = t
        for (let k = 0; k < c.series.length; k++) {
          const v = Number(metrics[c.series[k]])
          c.y[k][c.n] = Number.isFinite(v) ? v * c.scale[k] : Number.NaN
        }
        c.n++
        // uPlot takes typed-array views; a NaN is drawn as a gap
        c.u.setData(/** @type {any} */ ([c.t.subarray(0, c.n), ...c.y.map((y) => y.subarray(0, c.n))]))
      }
    },
    drawn: () => charts[0]?.n ?? 0,
    resize() {
      for (const c of charts) c.u.setSize({ width: width(), height: 120 })
    },
    dispose() {
      for (const c of charts) c.u.destroy()
      container.textContent = ''
    },
  }
}

/**
 * The plot's unit from its metrics; a plot whose declared unit disagrees is drawn with its own
 * (and the disagreement reported), rather than failing the scene.
 * @param {import('../scene.js').PlotSpec} spec
 * @param {Record<string, import('../scene.js').MetricSpec>} labels
 * @returns {string}
 */
function unitOf(spec, labels) {
  try {
    return plotUnit(spec, labels)
  } catch (err) {
    console.warn(err)
    return spec.unit ?? ''
  }
}

const AXIS_FONT = '11px system-ui, sans-serif'

/**
 * The value axis: ticks from niceTicks over the visible range, labelled by formatTicks, with the
 * unit (prefix, power of ten or offset) as the axis label, and wide enough for its labels.
 * @param {HTMLElement} box the plot's figure: data-axis and data-ticks mirror what is drawn
 * @param {string} unit
 * @returns {uPlot.Axis}
 */
export function valueAxis(box, unit) {
  let axis = unit
  return {
    stroke: '#9aa3ad',
    grid: { stroke: '#2a3038' },
    ticks: { stroke: '#2a3038' },
    font: AXIS_FONT,
    labelFont: AXIS_FONT,
    labelSize: 14,
    labelGap: 0,
    splits: (_u, _i, min, max) => niceTicks(min, max, TICKS),
    values: (_u, splits) => {
      const f = formatTicks(splits, unit)
      axis = f.axis
      const ticks = f.labels.join(' | ')
      if (box.dataset.ticks !== ticks) box.dataset.ticks = ticks
      if (box.dataset.axis !== axis) box.dataset.axis = axis
      return f.labels
    },
    label: () => axis,
    // about 7 px a character at 11 px (digits are 6.1), the tick and a gap
    size: (_u, values) => 18 + 7 * Math.max(3, ...(values ?? []).map((v) => String(v).length)),
  }
}
