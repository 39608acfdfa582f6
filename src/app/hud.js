/**
 * The HUD: fps, physics ms per step, body and contact counts and simulated time in a small box
 * over the canvas, and the scene's own metrics(world) in the sidebar (a scene may report a dozen
 * numbers; over the canvas they would hide the scene). Refreshed about four times a second.
 * Step time is averaged over the refresh interval, not the last frame.
 */

/** ms between refreshes */
export const HUD_INTERVAL = 250

/**
 * Format a metric for the HUD: 4 significant digits, exponent notation for tiny/huge values.
 * @param {number | string | boolean} v
 * @returns {string}
 */
export function formatMetric(v) {
  if (typeof v !== 'number') return String(v)
  if (Number.isNaN(v)) return '—'
  if (!Number.isFinite(v)) return v > 0 ? '∞' : '−∞'
  if (v === 0) return '0'
  const a = Math.abs(v)
  if (a >= 1e5 || a < 1e-3) return v.toExponential(3)
  return Number(v.toPrecision(4)).toString()
}

/**
 * Format a parameter's value for the panel: the decimals its step implies, and more for a value
 * below 1 so that it keeps 3 significant digits (0.001 with a step of 0.01 reads '0.001', not
 * '0.00'); integers (step ≥ 1) without decimals.
 * @param {number} v @param {number} [step]
 * @returns {string}
 */
export function formatParam(v, step) {
  if (!Number.isFinite(v)) return formatMetric(v)
  const stepDecimals = step && step > 0 ? Math.max(0, -Math.floor(Math.log10(step) + 1e-9)) : 2
  const a = Math.abs(v)
  const sigDecimals = a > 0 && a < 1 ? 2 - Math.floor(Math.log10(a)) : 0
  const d = Math.min(Math.max(stepDecimals, sigDecimals), 12)
  let text = v.toFixed(d)
  // the extra decimals only where they carry digits: trailing zeros beyond the step's go
  if (d > stepDecimals && text.includes('.')) {
    const keep = text.indexOf('.') + stepDecimals
    let end = text.length
    while (end - 1 > keep && text[end - 1] === '0') end--
    if (end - 1 === keep && stepDecimals === 0) end--
    text = text.slice(0, end)
  }
  return text
}

/**
 * Metric lines, names padded to a column.
 * @param {Record<string, number | string | boolean>} metrics
 * @returns {string}
 */
export function formatMetrics(metrics) {
  const keys = Object.keys(metrics)
  const w = keys.reduce((m, k) => Math.max(m, k.length), 0)
  return keys.map((k) => `${k.padEnd(w)}  ${formatMetric(metrics[k])}`).join('\n')
}

/**
 * Words from an identifier, for metrics a scene does not describe ('maxDrift' → 'max drift').
 * @param {string} name
 * @returns {string}
 */
export function labelFromName(name) {
  return name
    .replace(/([a-z0-9])([A-Z])/g, '$1 $2')
    .replace(/_/g, ' ')
    .toLowerCase()
}

/**
 * A metric as the gallery shows it, with its spec: counts without decimals, ratios as percent,
 * `digits` significant digits (4 by default), booleans as yes/no, NaN as '—' ("not measured yet").
 * @param {number | string | boolean} v
 * @param {import('../scene.js').MetricSpec} [spec]
 * @returns {string} value and unit
 */
export function formatValue(v, spec) {
  if (typeof v === 'boolean') return v ? 'yes' : 'no'
  if (typeof v !== 'number') return String(v)
  if (Number.isNaN(v)) return '—'
  const unit = spec?.unit ? ` ${spec.unit}` : ''
  if (spec?.integer) return `${Math.round(v)}${unit}`
  const digits = spec?.digits ?? 4
  const x = spec?.percent ? 100 * v : v
  let text
  if (!Number.isFinite(x)) text = x > 0 ? '∞' : '−∞'
  else if (x === 0) text = '0'
  else if (Math.abs(x) >= 1e5 || Math.abs(x) < 1e-3) text = x.toExponential(Math.max(digits - 1, 0))
  else text = Number(x.toPrecision(digits)).toString()
  return spec?.percent ? `${text} %` : `${text}${unit}`
}

/**
 * The metrics table's rows, grouped in the order the spec lists them; metrics without a spec
 * come last under 'Other', labelled from their names; hidden ones are left out.
 * @param {Record<string, number | string | boolean>} metrics
 * @param {Record<string, import('../scene.js').MetricSpec>} [specs]
 * @returns {{ group: string, rows: { name: string, label: string, value: string }[] }[]}
 */
export function metricRows(metrics, specs = {}) {
  /** @type {Map<string, { name: string, label: string, value: string }[]>} */
  const groups = new Map()
  const add = (/** @type {string} */ group, /** @type {string} */ name) => {
    const spec = specs[name]
    if (spec?.hidden) return
    let list = groups.get(group)
    if (!list) groups.set(group, (list = []))
    list.push({ name, label: spec?.label ?? labelFromName(name), value: formatValue(metrics[name], spec) })
  }
  for (const [name, spec] of Object.entries(specs)) if (name in metrics) add(spec.group ?? 'Metrics', name)
  for (const name of Object.keys(metrics)) if (!(name in specs)) add('Other', name)
  return [...groups].map(([group, rows]) => ({ group, rows }))
}

/**
 * How fast the simulation runs against the wall clock, for the HUD ('× 0.31 real time').
 * @param {number} ratio simulated seconds per wall second
 * @returns {string}
 */
export function realTimeText(ratio) {
  const r = ratio >= 0.1 ? ratio.toFixed(2) : ratio.toPrecision(2)
  return `× ${r} real time`
}

/**
 * @param {HTMLElement} el        statistics over the canvas
 * @param {HTMLElement} metricsEl the scene's metrics (sidebar)
 */
export function createHud(el, metricsEl) {
  const hud = {
    status: '',
    /**
     * No world to show (a scene failed to load): the HUD says so instead of freezing.
     * @param {string} text
     */
    message(text) {
      el.textContent = text
      metricsEl.textContent = ''
      hud.last = 0
    },
    frames: 0,
    steps: 0,
    stepMs: 0,
    /** simulated s the loop dropped during the interval (over its frame budget) */
    dropped: 0,
    last: 0,
    /**
     * Refresh the text now (a scene just started), restarting the interval.
     * @param {number} now @param {import('../world.js').PhysicsWorld} world @param {any} loop
     * @param {string} [status]
     */
    refresh(now, world, loop, status = '') {
      hud.last = 0
      hud.frames = 0
      hud.steps = 0
      hud.stepMs = 0
      hud.dropped = 0
      return hud.frame(now, world, loop, status)
    },
    /**
     * Count one rendered frame; refresh the text when the interval has passed.
     * @param {number} now performance.now()
     * @param {import('../world.js').PhysicsWorld} world
     * @param {any} loop
     * @param {string} [status] extra line (paused, error)
     * @returns {Record<string, number | string | boolean> | undefined} the metrics, when refreshed
     */
    frame(now, world, loop, status = '') {
      hud.status = status
      hud.frames++
      hud.steps += loop.lastSteps
      hud.stepMs += loop.lastSteps > 0 ? loop.lastStepMs : 0
      hud.dropped += loop.lastDropped ?? 0
      // the first frame refreshes at once (no empty HUD for a quarter second), then every interval
      const first = hud.last === 0
      if (first) hud.last = now - HUD_INTERVAL
      if (now - hud.last < HUD_INTERVAL) return undefined
      const fps = first ? Number.NaN : (1000 * hud.frames) / (now - hud.last)
      const msPerStep = hud.steps > 0 ? hud.stepMs / hud.steps : Number.NaN
      const moving = world.q.dynamic.dense.length + world.q.kinematic.dense.length
      const all = world.q.bodies.dense.length
      const lines = [
        `fps        ${Number.isNaN(fps) ? '—' : fps.toFixed(0)}`,
        `ms/step    ${Number.isNaN(msPerStep) ? '—' : msPerStep.toFixed(3)}`,
        // moving and fixed bodies apart, so the count agrees with the scene's own metrics
        `bodies     ${moving} moving${all > moving ? ` + ${all - moving} fixed` : ''}`,
        `contacts   ${world.contacts?.count ?? 0}`,
        `t          ${world.time.toFixed(2)} s${loop.paused ? '  (paused)' : ''}`,
      ]
      // the time scale; over its frame budget the loop drops time: then how fast it really runs.
      // Always a line (the HUD keeps its height: the camera fit leaves the HUD out on phones)
      const ratio = (hud.steps * world.settings.dt * 1000) / (now - hud.last)
      const speed = loop.paused
        ? 'paused'
        : realTimeText(!first && hud.dropped > 0 ? ratio : (loop.timeScale ?? 1))
      lines.push(`speed      ${speed}`)
      if (status) lines.push(status)
      el.textContent = lines.join('\n')
      const metrics = world.scene?.metrics?.(world)
      renderMetrics(metricsEl, metrics, world.scene?.metricsSpec)
      hud.frames = 0
      hud.steps = 0
      hud.stepMs = 0
      hud.dropped = 0
      hud.last = now
      return metrics
    },
  }
  return hud
}

/**
 * Fill the metrics element with a grouped table (label, value with unit), reusing the table's
 * cells between refreshes when the rows are the same.
 * @param {HTMLElement} el
 * @param {Record<string, number | string | boolean> | undefined} metrics
 * @param {Record<string, import('../scene.js').MetricSpec>} [specs]
 */
export function renderMetrics(el, metrics, specs) {
  if (!metrics) {
    el.textContent = '(this scene reports no metrics)'
    el.dataset.key = ''
    return
  }
  const groups = metricRows(metrics, specs)
  const key = groups.map((g) => `${g.group}:${g.rows.map((r) => r.name).join(',')}`).join('|')
  if (el.dataset.key !== key) {
    el.textContent = ''
    el.dataset.key = key
    for (const g of groups) {
      const table = document.createElement('table')
      const cap = document.createElement('caption')
      cap.textContent = g.group
      table.appendChild(cap)
      for (const r of g.rows) {
        const tr = document.createElement('tr')
        const th = document.createElement('th')
        th.scope = 'row'
        th.textContent = r.label
        const td = document.createElement('td')
        td.dataset.metric = r.name
        tr.append(th, td)
        table.appendChild(tr)
      }
      el.appendChild(table)
    }
  }
  for (const g of groups) {
    for (const r of g.rows) {
      const td = el.querySelector(`td[data-metric="${r.name}"]`)
      if (td && td.textContent !== r.value) td.textContent = r.value
    }
  }
}
