/**
 * An open-addressing hash table from pair keys (non-negative integers below 2^53) to int32
 * values, for matching this step's contact pairs with last step's. It replaces a Map, which
 * allocated on every clear-and-refill (measurable GC at thousands of pairs per step): storage
 * is preallocated and "clearing" bumps a generation stamp, O(1).
 * Pure data structure; no ECS imports.
 */

/**
 * @param {number} capacity expected number of entries
 */
export function createPairTable(capacity) {
  let size = 16
  while (size < 2 * capacity) size *= 2
  return {
    keys: new Float64Array(size),
    vals: new Int32Array(size),
    stamp: new Uint32Array(size),
    gen: 1,
    mask: size - 1,
  }
}

/** @typedef {ReturnType<typeof createPairTable>} PairTable */

/**
 * Empty the table, making room for `count` entries (grows only when needed).
 * @param {PairTable} t
 * @param {number} count
 * @returns {PairTable} the same table, or a larger one
 */
export function resetPairTable(t, count) {
  if (2 * count > t.mask + 1) return createPairTable(count)
  t.gen++
  if (t.gen === 0xffffffff) {
    t.stamp.fill(0)
    t.gen = 1
  }
  return t
}

/** @param {number} key @returns {number} */
function hash(key) {
  // fold the high bits in, then a multiplicative (Fibonacci) hash
  return Math.imul((key | 0) ^ ((key / 4294967296) | 0), 0x9e3779b1) >>> 0
}

/**
 * @param {PairTable} t
 * @param {number} key
 * @param {number} value
 */
export function pairTableSet(t, key, value) {
  const { keys, stamp, mask, gen } = t
  let h = hash(key) & mask
  while (stamp[h] === gen && keys[h] !== key) h = (h + 1) & mask
  stamp[h] = gen
  keys[h] = key
  t.vals[h] = value
}

/**
 * @param {PairTable} t
 * @param {number} key
 * @returns {number} the value, or −1 when absent
 */
export function pairTableGet(t, key) {
  const { keys, stamp, mask, gen } = t
  let h = hash(key) & mask
  while (stamp[h] === gen) {
    if (keys[h] === key) return t.vals[h]
    h = (h + 1) & mask
  }
  return -1
}
