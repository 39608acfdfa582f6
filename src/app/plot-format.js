/**
 * Axis ticks and labels for the live plots (src/app/plots.js, src/app/profiler.js): pure
 * functions of the visible range, so they are tested case by case without a browser.
 *
 * A plot shows what a metric does, which is often a tiny change on a large value (the cradle's
 * energy, 22.6675 J ± 0.1 mJ) or a tiny value about zero (an energy error of 1e−9 %). Printing
 * the ticks with a fixed number of decimals gave "0 / −0 / −0" and "22.667 / 22.668". Here the
 * format is chosen from the range itself:
 * - ticks step by 1, 2 or 5 × 10^k inside the range (niceTicks);
 * - a value whose ticks need more than MAX_DIGITS significant digits is shown as an offset
 *   (the axis reads "µJ + 22.667 J" and the ticks 200, 400, …);
 * - a range far from 1 takes an SI prefix when its unit has one (mrad, µJ, kN), else a power of
 *   ten on the axis ("×10⁻⁹ %");
 * - labels carry just enough decimals to differ (never two equal labels), and zero is "0", never
 *   "−0".
 */

/** most ticks on a value axis (a plot is about 80 px tall: one label per 16 px or more) */
export const TICKS = 5

/** significant digits a tick label may need before the axis switches to an offset */
const MAX_DIGITS = 4

/** units an SI prefix may stand in front of (a prefixed "kg·m/s" or "°" would misread) */
const PREFIXABLE = new Set([
  'J',
  'J/kg',
  'N',
  'N·m',
  'm',
  'm/s',
  'm/s²',
  's',
  'rad',
  'rad/s',
  'W',
  'Hz',
  'Pa',
])

/** SI prefixes by power of ten (multiples of 3) */
const PREFIX = /** @type {Record<number, string>} */ ({
  [-15]: 'f',
  [-12]: 'p',
  [-9]: 'n',
  [-6]: 'µ',
  [-3]: 'm',
  0: '',
  3: 'k',
  6: 'M',
  9: 'G',
  12: 'T',
})

const SUPERSCRIPT = /** @type {Record<string, string>} */ ({
  '-': '⁻',
  0: '⁰',
  1: '¹',
  2: '²',
  3: '³',
  4: '⁴',
  5: '⁵',
  6: '⁶',
  7: '⁷',
  8: '⁸',
  9: '⁹',
})

/** U+2212, the minus sign of typeset numbers */
const MINUS = '−'

/**
 * The visible range for data from `min` to `max`: 5 % of the span added on each side; a constant
 * series gets ±1 % of its value (±1 when it is 0), no data [0, 1].
 * @param {number} min @param {number} max
 * @returns {[number, number]}
 */
export function plotRange(min, max) {
  if (!Number.isFinite(min) || !Number.isFinite(max)) return [0, 1]
  if (min > max) [min, max] = [max, min]
  const span = max - min
  if (span <= Math.abs(max) * 1e-14 || span === 0) {
    const pad = max === 0 ? 1 : Math.abs(max) * 0.01
    return [min - pad, max + pad]
  }
  return [min - 0.05 * span, max + 0.05 * span]
}

/**
 * Tick values from `min` to `max` at a step of 1, 2 or 5 × 10^k: the finest such step that gives
 * at most `count` ticks (so at least 2: the next finer step, at most 2.5 times smaller, gave more
 * than `count`).
 * @param {number} min @param {number} max @param {number} count most ticks wanted (≥ 2)
 * @returns {number[]}
 */
export function niceTicks(min, max, count) {
  if (!(Number.isFinite(min) && Number.isFinite(max) && max > min)) return Number.isFinite(min) ? [min] : []
  const most = Math.max(2, count)
  // from a step a tenth of the even split, where the count is surely too high, up the 1-2-5 ladder
  const base = 10 ** Math.floor(Math.log10((max - min) / most)) / 10
  let step = base
  for (let k = 0; k < 12; k++) {
    step = [1, 2, 5][k % 3] * 10 ** Math.floor(k / 3) * base
    if (Math.floor(max / step + 1e-9) - Math.ceil(min / step - 1e-9) + 1 <= most) break
  }
  const i0 = Math.ceil(min / step - 1e-9),
    i1 = Math.floor(max / step + 1e-9)
  /** @type {number[]} */
  const out = []
  // i × step, not a running sum: no drift; a tick at zero is exactly 0
  for (let i = i0; i <= i1; i++) out.push(i === 0 ? 0 : i * step)
  return out
}

/**
 * @param {number} e a power of ten
 * @returns {string} "×10⁻⁹"
 */
function powerOfTen(e) {
  let s = '×10'
  for (const ch of String(e)) s += SUPERSCRIPT[ch]
  return s
}

/**
 * How to print values of magnitude `mag` in `unit`: the scale they are divided by and the unit
 * the axis then names ("mrad", "×10⁻⁹ %", "J").
 * @param {number} mag largest |value| printed @param {string} unit
 * @returns {{ scale: number, unit: string }}
 */
function scaleFor(mag, unit) {
  const prefixed = PREFIXABLE.has(unit)
  // below 0.1 a prefix reads better (10 ms, 50 mm); a bare power of ten only below 0.01
  if (!(mag > 0) || (mag >= (prefixed ? 0.1 : 1e-2) && mag < 1e4)) return { scale: 1, unit }
  const e3 = Math.floor(Math.log10(mag) / 3) * 3
  if (prefixed && PREFIX[e3] !== undefined) return { scale: 10 ** e3, unit: `${PREFIX[e3]}${unit}` }
  return { scale: 10 ** e3, unit: unit === '' ? powerOfTen(e3) : `${powerOfTen(e3)} ${unit}` }
}

/**
 * @param {number} v @param {number} decimals
 * @returns {string} fixed decimals, a typeset minus, zero unsigned
 */
function fixed(v, decimals) {
  const s = v.toFixed(decimals)
  if (Number(s) === 0) return s.replace('-', '')
  return s.startsWith('-') ? MINUS + s.slice(1) : s
}

/**
 * Decimals that print `step` exactly (a 1, 2 or 5 × 10^k step needs max(0, −k)).
 * @param {number} step
 * @returns {number}
 */
function decimalsFor(step) {
  if (!(step > 0)) return 0
  return Math.max(0, Math.min(15, -Math.floor(Math.log10(step) + 1e-9)))
}

/**
 * The labels for `ticks` (ascending, as niceTicks gives them) of a quantity in `unit`, and the
 * axis label: the unit as the ticks are printed, with its prefix or power of ten, and the offset
 * when there is one ("µJ + 22.667 J": a tick 200 reads 22.6672 J).
 * @param {readonly number[]} ticks
 * @param {string} unit  '' for a pure number
 * @returns {{ labels: string[], axis: string }}
 */
export function formatTicks(ticks, unit) {
  if (ticks.length === 0) return { labels: [], axis: unit }
  const first = ticks[0],
    last = ticks[ticks.length - 1]
  const step = ticks.length > 1 ? (last - first) / (ticks.length - 1) : Math.abs(first) || 1
  let mag = Math.max(Math.abs(first), Math.abs(last))
  let offset = 0
  let offsetText = ''
  // digits a label needs: from the largest value's leading digit down to the step's
  const digits = mag > 0 ? Math.floor(Math.log10(mag)) - Math.floor(Math.log10(step) + 1e-9) + 1 : 1
  if (digits > MAX_DIGITS && ticks.length > 1) {
    // a large value, a tiny range: print the distance from a round value below the first tick
    const k = 10 ** Math.ceil(Math.log10(last - first))
    offset = Math.floor(first / k) * k
    offsetText = fixed(offset, decimalsFor(k))
    mag = Math.max(Math.abs(first - offset), Math.abs(last - offset))
  }
  const s = scaleFor(mag, unit)
  let decimals = decimalsFor(step / s.scale)
  /** @type {string[]} */
  let labels = []
  // more decimals until no two labels read the same (a step the format rounded away)
  for (; decimals <= 15; decimals++) {
    labels = ticks.map((v) => fixed((v - offset) / s.scale, decimals))
    if (new Set(labels).size === labels.length) break
  }
  const sign = offsetText.startsWith(MINUS) ? MINUS : '+'
  const shift = `${sign} ${sign === MINUS ? offsetText.slice(1) : offsetText}${unit === '' ? '' : ` ${unit}`}`
  const axis = offsetText === '' ? s.unit : `${s.unit || '×1'} ${shift}`
  return { labels, axis }
}

/**
 * @typedef {object} SeriesInfo  how a plot names and scales one metric
 * @property {string} label   legend text
 * @property {number} scale   factor the metric is multiplied by before it is plotted (100 for a percent)
 * @property {string} unit    unit of the plotted value
 */

/**
 * Legend names, units and scales of a plot's series from the scene's metricsSpec. Each series
 * gets its own name: series that share a label are named by their groups instead ("Elastic track",
 * "Sticky track" under "Kinetic energy per track"), or by the metric's own name when the groups
 * are the same too. A percent metric
 * is plotted ×100 in %.
 * @param {readonly string[]} series metric names
 * @param {Record<string, import('../scene.js').MetricSpec>} specs the scene's metricsSpec
 * @returns {SeriesInfo[]}
 */
export function seriesInfo(series, specs) {
  const base = series.map((name) => specs[name]?.label ?? name)
  return series.map((name, i) => {
    const m = specs[name]
    let label = base[i]
    const twins = series.filter((_, j) => base[j] === label)
    if (twins.length > 1) {
      const groups = twins.map((n) => specs[n]?.group ?? '')
      const distinct = new Set(groups).size === groups.length && groups.every((g) => g !== '')
      label = distinct ? /** @type {string} */ (m?.group) : `${label} (${name})`
    }
    return m?.percent ? { label, scale: 100, unit: '%' } : { label, scale: 1, unit: m?.unit ?? '' }
  })
}

/**
 * The unit a plot's axis shows: the one its metrics declare (% for percent metrics), which the
 * plot's own `unit`, when given, must agree with; '' for pure numbers.
 * @param {import('../scene.js').PlotSpec} plot
 * @param {Record<string, import('../scene.js').MetricSpec>} specs
 * @returns {string}
 */
export function plotUnit(plot, specs) {
  const units = new Set(seriesInfo(plot.series, specs).map((s) => s.unit))
  const declared = [...units].filter((u) => u !== '')
  if (declared.length > 1)
    throw new Error(
      `plotUnit: plot '${plot.title}' mixes units ${declared.map((u) => `'${u}'`).join(', ')}; one plot, one unit`,
    )
  const unit = declared[0] ?? plot.unit ?? ''
  if (plot.unit !== undefined && plot.unit !== unit)
    throw new Error(
      `plotUnit: plot '${plot.title}' says unit '${plot.unit}' but its metrics are in '${unit}'`,
    )
  return unit
}
