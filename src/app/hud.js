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
 * @param {HTMLElement} el        statistics over the canvas
 * @param {HTMLElement} metricsEl the scene's metrics (sidebar)
 */
export function createHud(el, metricsEl) {
  const hud = {
    frames: 0,
    steps: 0,
    stepMs: 0,
    last: 0,
    /**
     * Count one rendered frame; refresh the text when the interval has passed.
     * @param {number} now performance.now()
     * @param {import('../world.js').PhysicsWorld} world
     * @param {any} loop
     * @param {string} [status] extra line (paused, error)
     */
    frame(now, world, loop, status = '') {
      hud.frames++
      hud.steps += loop.lastSteps
      hud.stepMs += loop.lastSteps > 0 ? loop.lastStepMs : 0
      // the first frame refreshes at once (no empty HUD for a quarter second), then every interval
      const first = hud.last === 0
      if (first) hud.last = now - HUD_INTERVAL
      if (now - hud.last < HUD_INTERVAL) return
      const fps = first ? Number.NaN : (1000 * hud.frames) / (now - hud.last)
      const msPerStep = hud.steps > 0 ? hud.stepMs / hud.steps : Number.NaN
      const lines = [
        `fps        ${Number.isNaN(fps) ? '—' : fps.toFixed(0)}`,
        `ms/step    ${Number.isNaN(msPerStep) ? '—' : msPerStep.toFixed(3)}`,
        `bodies     ${world.q.bodies.dense.length}`,
        `contacts   ${world.contacts?.count ?? 0}`,
        `t          ${world.time.toFixed(2)} s${loop.paused ? '  (paused)' : ''}`,
      ]
      if (status) lines.push(status)
      el.textContent = lines.join('\n')
      const metrics = world.scene?.metrics?.(world)
      metricsEl.textContent = metrics ? formatMetrics(metrics) : '(this scene reports no metrics)'
      hud.frames = 0
      hud.steps = 0
      hud.stepMs = 0
      hud.last = now
    },
  }
  return hud
}
