/**
 * Uniform-grid broad phase, the alternative to sort-and-sweep (src/collision/broadphase-sap.js) that
 * detectContacts can use (`settings.broadphase: 'grid'`). Bodies whose box covers at most 2×2
 * cells are binned into the cells they touch; each cell's bodies are tested pairwise, and a pair
 * is reported only from the lowest cell both boxes share, so no pair is reported twice. Bodies
 * larger than that (floors, walls) are tested against everything directly.
 *
 * Bins are built every step by a stable counting sort of the cells' hash buckets, so the pair
 * order is deterministic (it depends only on positions and ids, never on hash-table history).
 * Pure: arrays in, pairs out; no ECS imports.
 */
import { pairCanMove, sharesNegativeGroup } from './broadphase-sap.js'

/** @param {number} n bodies the scratch must hold */
export function createGridScratch(n) {
  const m = 4 * n
  return {
    n,
    key: new Uint32Array(m),
    key2: new Uint32Array(m),
    body: new Int32Array(m),
    body2: new Int32Array(m),
    cx: new Int32Array(m),
    cx2: new Int32Array(m),
    cy: new Int32Array(m),
    cy2: new Int32Array(m),
    count: new Uint32Array(65536),
    large: new Int32Array(n),
    isLarge: new Uint8Array(n),
    minCx: new Int32Array(n),
    minCy: new Int32Array(n),
    /** large bodies listed by the last binning */
    nl: 0,
    /** the span of the cells the last binning used (bucketSort numbers them within it) */
    cx0: 0,
    cy0: 0,
    cx1: 0,
    cy1: 0,
  }
}

/** @typedef {ReturnType<typeof createGridScratch>} GridScratch */

/**
 * @param {number} cx @param {number} cy
 * @returns {number} 32-bit cell hash
 */
function cellHash(cx, cy) {
  return (Math.imul(cx, 0x9e3779b1) ^ Math.imul(cy, 0x85ebca77)) >>> 0
}

/**
 * All overlapping pairs allowed by `cls` (same rule as sweepPairs), into out; −1 if out is full.
 * With `every`, all overlapping pairs whatever their classes (the persistent list of the sort and
 * sweep, rebuilt on a grid when the sweep would visit too many pairs; see src/collision/broadphase.js).
 * `ids` are the body ids indexing `aabb` (4 per body) and the per-body arrays of the scratch,
 * which must be sized for max id + 1.
 * @param {ArrayLike<number>} ids
 * @param {Float64Array} aabb
 * @param {Uint8Array} cls
 * @param {number} cellSize m
 * @param {GridScratch} g
 * @param {Int32Array} out
 * @param {boolean} [every]
 * @param {Int32Array | null} [group] collision groups: a pair of shapes sharing a negative group
 *   never collides and is left out, as sweepAllPairs leaves it out
 * @returns {number}
 */
export function gridPairs(ids, aabb, cls, cellSize, g, out, every = false, group = null) {
  // one loop a function: V8 compiles a long loop on its own (on-stack replacement) while the
  // code after it has not run yet, and that code then throws the compiled loop away again
  const m = binCells(ids, aabb, 1 / cellSize, g)
  bucketSort(g, m)
  let count = cellPairs(g, m, aabb, cls, out, every, group)
  if (count >= 0 && g.nl > 0) count = largePairs(g, ids, aabb, cls, out, count, every, group)
  const { large, isLarge } = g
  for (let q = 0; q < g.nl; q++) isLarge[large[q]] = 0
  return count
}

/**
 * Bin each body whose box covers at most 2 × 2 cells into the cells it touches (body and cell per
 * entry; the span of the cells used in g.cx0..g.cy1); list the larger ones in g.large (g.nl of
 * them, flagged in g.isLarge).
 * @param {ArrayLike<number>} ids @param {Float64Array} aabb @param {number} inv 1 / cell size
 * @param {GridScratch} g
 * @returns {number} entries binned
 */
function binCells(ids, aabb, inv, g) {
  let m = 0
  let nl = 0
  let cx0 = 0x7fffffff,
    cy0 = 0x7fffffff,
    cx1 = -0x7fffffff,
    cy1 = -0x7fffffff
  const { body, cx: ecx, cy: ecy, minCx, minCy, large, isLarge } = g
  for (let i = 0; i < ids.length; i++) {
    const e = ids[i]
    const o = 4 * e
    const x0 = Math.floor(aabb[o] * inv),
      y0 = Math.floor(aabb[o + 1] * inv)
    const x1 = Math.floor(aabb[o + 2] * inv),
      y1 = Math.floor(aabb[o + 3] * inv)
    minCx[e] = x0
    minCy[e] = y0
    if (x1 - x0 > 1 || y1 - y0 > 1) {
      large[nl++] = e
      isLarge[e] = 1
      continue
    }
    if (x0 < cx0) cx0 = x0
    if (y0 < cy0) cy0 = y0
    if (x1 > cx1) cx1 = x1
    if (y1 > cy1) cy1 = y1
    for (let cy = y0; cy <= y1; cy++) {
      for (let cx = x0; cx <= x1; cx++) {
        body[m] = e
        ecx[m] = cx
        ecy[m] = cy
        m++
      }
    }
  }
  g.nl = nl
  g.cx0 = cx0
  g.cy0 = cy0
  g.cx1 = cx1
  g.cy1 = cy1
  return m
}

/**
 * Group the first m entries by bucket (a stable counting sort, one pass), carrying body, cx, cy;
 * key[i] is then entry i's bucket and the grouped entries are the scratch's primary arrays (the
 * two sets are swapped). When the cells in use span few enough (at most four per entry and 2^16),
 * a bucket is a cell, numbered row by row, so no two cells share one and the entries stay in
 * spatial order; otherwise it is the top bits of the cell's hash, with at least twice as many
 * buckets as entries (cellPairs tells apart the cells that share one).
 * @param {GridScratch} g @param {number} m
 */
function bucketSort(g, m) {
  const w = g.cx1 - g.cx0 + 1,
    h = g.cy1 - g.cy0 + 1
  const direct = m > 0 && w * h <= 65536 && w * h <= 4 * m
  let n
  const k = g.key,
    b = g.body,
    x = g.cx,
    y = g.cy
  if (direct) {
    n = w * h
    const cx0 = g.cx0,
      cy0 = g.cy0
    for (let i = 0; i < m; i++) k[i] = (y[i] - cy0) * w + (x[i] - cx0)
  } else {
    let bits = 8
    while (bits < 16 && 1 << bits < 2 * m) bits++
    n = 1 << bits
    const shift = 32 - bits
    for (let i = 0; i < m; i++) k[i] = cellHash(x[i], y[i]) >>> shift
  }
  const count = g.count
  const k2 = g.key2,
    b2 = g.body2,
    x2 = g.cx2,
    y2 = g.cy2
  count.fill(0, 0, n)
  for (let i = 0; i < m; i++) count[k[i]]++
  let sum = 0
  for (let d = 0; d < n; d++) {
    const c = count[d]
    count[d] = sum
    sum += c
  }
  for (let i = 0; i < m; i++) {
    const p = count[k[i]]++
    k2[p] = k[i]
    b2[p] = b[i]
    x2[p] = x[i]
    y2[p] = y[i]
  }
  g.key = k2
  g.key2 = k
  g.body = b2
  g.body2 = b
  g.cx = x2
  g.cx2 = x
  g.cy = y2
  g.cy2 = y
}

/**
 * Pairs within a cell (entries grouped by hash bucket), each reported from the lowest cell both boxes
 * share; −1 if out is full.
 * @param {GridScratch} g @param {number} m @param {Float64Array} aabb @param {Uint8Array} cls
 * @param {Int32Array} out @param {boolean} every @param {Int32Array | null} group
 * @returns {number}
 */
function cellPairs(g, m, aabb, cls, out, every, group) {
  const cap = out.length >> 1
  const { key, body, cx: ecx, cy: ecy, minCx, minCy } = g
  let count = 0
  for (let s = 0; s < m; ) {
    let t = s + 1
    while (t < m && key[t] === key[s]) t++
    for (let i = s; i < t; i++) {
      const a = body[i]
      const ca = cls[a]
      const oa = 4 * a
      // a's group, when negative: a cell of a net whose parts share one has no pair to test
      const ga = group !== null && group[a] < 0 ? group[a] : 0
      for (let j = i + 1; j < t; j++) {
        if (ecx[j] !== ecx[i] || ecy[j] !== ecy[i]) continue // a hash collision, not the same cell
        const b = body[j]
        if (ga !== 0 && group !== null && ga === group[b]) continue
        const cb = cls[b]
        if (!every && !pairCanMove(ca, cb)) continue
        const ob = 4 * b
        if (
          aabb[ob] > aabb[oa + 2] ||
          aabb[ob + 2] < aabb[oa] ||
          aabb[ob + 1] > aabb[oa + 3] ||
          aabb[ob + 3] < aabb[oa + 1]
        )
          continue
        const rx = minCx[a] > minCx[b] ? minCx[a] : minCx[b]
        const ry = minCy[a] > minCy[b] ? minCy[a] : minCy[b]
        if (rx !== ecx[i] || ry !== ecy[i]) continue
        if (count === cap) return -1
        out[2 * count] = a
        out[2 * count + 1] = b
        count++
      }
    }
    s = t
  }
  return count
}

/**
 * The large bodies (g.large) against everything, each large–large pair once, appended to the
 * `count` pairs of out; −1 if out is full.
 * @param {GridScratch} g @param {ArrayLike<number>} ids @param {Float64Array} aabb @param {Uint8Array} cls
 * @param {Int32Array} out @param {number} count @param {boolean} every @param {Int32Array | null} group
 * @returns {number}
 */
function largePairs(g, ids, aabb, cls, out, count, every, group) {
  const cap = out.length >> 1
  const { large, isLarge } = g
  for (let q = 0; q < g.nl; q++) {
    const a = large[q]
    const ca = cls[a]
    const oa = 4 * a
    for (let i = 0; i < ids.length; i++) {
      const b = ids[i]
      if (b === a) continue
      if (isLarge[b] === 1 && b < a) continue
      const cb = cls[b]
      if (!every && !pairCanMove(ca, cb)) continue
      const ob = 4 * b
      if (
        aabb[ob] > aabb[oa + 2] ||
        aabb[ob + 2] < aabb[oa] ||
        aabb[ob + 1] > aabb[oa + 3] ||
        aabb[ob + 3] < aabb[oa + 1]
      )
        continue
      if (sharesNegativeGroup(group, a, b)) continue
      if (count === cap) return -1
      out[2 * count] = a
      out[2 * count + 1] = b
      count++
    }
  }
  return count
}
