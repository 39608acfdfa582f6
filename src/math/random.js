/**
 * Seeded pseudo-random numbers. The engine never calls Math.random: every scene and test that
 * needs randomness draws from one of these, so the same seed gives bit-identical runs.
 *
 * mulberry32 (Tommy Ettinger's 32-bit generator): period 2^32, passes gjrand/PractRand at this
 * size, and costs a handful of integer ops, which is all a physics scene needs.
 */

/**
 * @typedef {object} Rng
 * @property {() => number} next      uniform in [0, 1)
 * @property {(min: number, max: number) => number} range  uniform in [min, max)
 * @property {(n: number) => number} int  integer in [0, n)
 */

/**
 * @param {number} seed any integer; the same seed gives the same sequence
 * @returns {Rng}
 */
export function createRng(seed) {
  if (typeof seed !== 'number' || !Number.isFinite(seed))
    throw new Error(
      `createRng: seed must be a finite number, got ${typeof seed === 'bigint' ? `${seed}n` : String(seed)}`,
    )
  let a = seed >>> 0
  const next = () => {
    a = (a + 0x6d2b79f5) >>> 0
    let t = a
    t = Math.imul(t ^ (t >>> 15), t | 1)
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61)
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296
  }
  return {
    next,
    range: (min, max) => min + (max - min) * next(),
    int: (n) => Math.floor(next() * n),
  }
}
