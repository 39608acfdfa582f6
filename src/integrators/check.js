/**
 * The steppers' argument check (they are public): O(1) per call, so once per step per system
 * that steps, never per body.
 */
import { show } from '../validate.js'

/** The arrays createIntegratorScratch makes (src/integrators/index.js). */
const SCRATCH = ['a', 'xt', 'vt', 'k1v', 'k2x', 'k2v', 'k3x', 'k3v', 'k4v']

/**
 * @param {string} where @param {unknown} n @param {unknown} x @param {unknown} v @param {unknown} h
 * @param {unknown} accel @param {unknown} scratch
 */
export function checkStep(where, n, x, v, h, accel, scratch) {
  if (typeof n !== 'number' || !Number.isInteger(n) || n < 0)
    throw new Error(`${where}: n must be an integer >= 0, got ${show(n)}`)
  if (!(x instanceof Float64Array) || x.length < n)
    throw new Error(`${where}: x must be a Float64Array of at least n = ${n} numbers, got ${show(x)}`)
  if (!(v instanceof Float64Array) || v.length < n)
    throw new Error(`${where}: v must be a Float64Array of at least n = ${n} numbers, got ${show(v)}`)
  if (typeof h !== 'number' || !Number.isFinite(h))
    throw new Error(`${where}: h must be a finite number, got ${show(h)}`)
  if (typeof accel !== 'function') throw new Error(`${where}: accel must be a function, got ${show(accel)}`)
  const s = /** @type {any} */ (scratch)
  if (
    s === null ||
    typeof s !== 'object' ||
    !(s.n >= n) ||
    !SCRATCH.every((k) => s[k] instanceof Float64Array && s[k].length >= n)
  )
    throw new Error(
      `${where}: scratch must come from createIntegratorScratch(>= n = ${n}), got ${show(scratch)}`,
    )
}
