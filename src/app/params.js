/**
 * Parameter values coming back from the panel. Tweakpane quantises a number to its step as
 * round(v / step) · step, which is not exact in binary (35 · 0.1 = 3.5000000000000004); the scene
 * should get the decimal the panel shows, so values are rounded to the step's decimals and kept
 * inside [min, max].
 */

/**
 * Decimal places of a step (0.1 → 1, 0.25 → 2, 5 → 0, 1e-3 → 3).
 * @param {number} step
 * @returns {number}
 */
export function stepDecimals(step) {
  if (!(step > 0) || !Number.isFinite(step)) return 0
  const s = String(step)
  const exp = s.match(/e-(\d+)$/)
  if (exp) return Number(exp[1]) + (s.split('e')[0].split('.')[1]?.length ?? 0)
  return s.split('.')[1]?.length ?? 0
}

/**
 * The value the scene should see for a panel value.
 * @param {unknown} value
 * @param {import('../scene.js').ParamSpec | undefined} spec
 * @returns {unknown}
 */
export function cleanParam(value, spec) {
  if (typeof value !== 'number' || !spec || !Number.isFinite(value)) return value
  let v = value
  if (spec.integer) v = Math.round(v)
  else if (spec.step !== undefined) v = Number(v.toFixed(Math.min(stepDecimals(spec.step), 15)))
  if (spec.min !== undefined && v < spec.min) v = spec.min
  if (spec.max !== undefined && v > spec.max) v = spec.max
  return v
}

/**
 * Parameters named in the location's query after the scene (`#/rain?count=4000`): the scene's
 * own parameter names only, numbers as numbers (the scene's loader checks the values).
 * @param {string} hash
 * @param {Record<string, import('../scene.js').ParamSpec> | undefined} specs
 * @returns {Record<string, unknown>}
 */
export function paramsFromHash(hash, specs) {
  /** @type {Record<string, unknown>} */
  const out = {}
  const q = new URLSearchParams(hash.split('?')[1] ?? '')
  for (const [k, v] of q) {
    const spec = specs?.[k]
    if (!spec || !Object.hasOwn(specs, k)) continue
    out[k] = typeof spec.value === 'number' && v.trim() !== '' && Number.isFinite(Number(v)) ? Number(v) : v
  }
  return out
}
