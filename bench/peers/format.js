/**
 * Shared by the adapters, and deliberately free of engine code: a child process that times one
 * peer imports only that peer's adapter and this file, never bitphys (V8 shares hidden classes
 * across a process, so bitphys objects created first can slow the peer that follows).
 */

/**
 * @param {number | undefined} dt
 * @returns {string}
 */
export function fmtDt(dt) {
  const d = dt ?? 1 / 60
  const inv = 1 / d
  return Math.abs(inv - Math.round(inv)) < 1e-9 ? `1/${Math.round(inv)} s` : `${d} s`
}

/**
 * "k × step(dt/k)" in words, for the describe() of an adapter stepped `split` times per step.
 * @param {number | undefined} split
 * @returns {string}
 */
export function fmtSplit(split) {
  return (split ?? 1) > 1 ? `${split} × step(dt/${split}) per step` : 'one step per dt'
}
