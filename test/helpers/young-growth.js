// What the allocation children (test/helpers/*-alloc-child.js) read: the young generation's size
// around a call, in a plain Node process.
import v8 from 'node:v8'

/** Bytes in use in the young generation. */
export function newSpaceUsed() {
  for (const s of v8.getHeapSpaceStatistics()) if (s.space_name === 'new_space') return s.space_used_size
  throw new Error('no new_space in v8.getHeapSpaceStatistics()')
}

/**
 * Young-generation growth across `f`, per call, over `n` calls (a collection during a call, seen
 * as negative growth, drops that call), sorted.
 * @param {() => void} f @param {number} n
 */
export function growth(f, n) {
  /** @type {number[]} */
  const out = []
  for (let i = 0; i < n; i++) {
    const a = newSpaceUsed()
    f()
    const d = newSpaceUsed() - a
    if (d >= 0) out.push(d)
  }
  return out.sort((x, y) => x - y)
}
