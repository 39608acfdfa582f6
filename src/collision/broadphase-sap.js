/**
 * Sort-and-sweep broad phase (a.k.a. sweep and prune) along one axis, x or y, whichever the
 * bodies spread over most (the caller picks it from the variance of the box centres; a tall
 * pile of 4000 circles swept along x visits 40× more candidate pairs than along y).
 *
 * The body order sorted by AABB min-x is kept from step to step and re-sorted by insertion
 * sort, which is O(n) when bodies move little between steps (temporal coherence), and the sweep
 * visits only pairs whose x-intervals overlap. It was chosen over a uniform grid because it needs
 * no cell size (the bundled scenes mix 0.05 m bullets with 40 m floors) and its pair order is
 * deterministic: the sweep order, which depends only on the positions.
 *
 * Persistent pairs (Box2D's fattened proxies, kept with sort and sweep): each collider's
 * swept box is enclosed in a fat box (grown by a margin) that is only refitted when the swept box
 * leaves it. While no fat box changes, the set of fat-overlapping pairs cannot change either, so
 * the caller keeps last step's full list (sweepAllPairs) and only re-filters it by motion class
 * (filterPairs), skipping the sort and the sweep: a settled pile costs one pass over its pairs.
 *
 * Pure: arrays in, pairs out; no ECS imports.
 */

import { pairTableGet, pairTableSet } from './pair-table.js'

/**
 * Insertion sort of `order[0..n)` by the box minimum along `axis` (stable, so ties keep their
 * previous order and the result is deterministic).
 * @param {Int32Array} order
 * @param {number} n
 * @param {Float64Array} aabb  minX, minY, maxX, maxY of body e at 4·e
 * @param {number} axis 0 = x, 1 = y
 */
export function sortByMin(order, n, aabb, axis) {
  for (let i = 1; i < n; i++) {
    const e = order[i]
    const k = aabb[4 * e + axis]
    let j = i - 1
    while (j >= 0 && aabb[4 * order[j] + axis] > k) {
      order[j + 1] = order[j]
      j--
    }
    order[j + 1] = e
  }
}

/**
 * Whether a pair of motion classes (0 static, 1 kinematic, 2 awake dynamic, 3 sleeping dynamic)
 * can produce motion: at least one awake dynamic body, or a kinematic body against a sleeping one
 * (so it can wake it). The rule of sweepPairs, filterPairs and the grid (broadphase-grid.js).
 * @param {number} ca @param {number} cb
 */
export function pairCanMove(ca, cb) {
  return ca === 2 || cb === 2 || (ca === 1 && cb === 3) || (ca === 3 && cb === 1)
}

/**
 * Sweep: call for every pair (a, b) of bodies whose AABBs overlap, a before b in sweep order,
 * when `cls` allows it (see below). Writes pairs into out (2 ints each) and returns the count;
 * stops at out.length / 2 and returns −1 if out is too small (the caller grows it and retries).
 *
 * cls[e]: 0 static, 1 kinematic, 2 awake dynamic, 3 sleeping dynamic. A pair is tested only if
 * it can produce motion: at least one awake dynamic body, or a kinematic body against a sleeping
 * one (so it can wake it). Static–static, static–kinematic and sleeping–sleeping pairs are never
 * tested.
 * @param {Int32Array} order
 * @param {number} n
 * @param {Float64Array} aabb   minX, minY, maxX, maxY of body e at 4·e
 * @param {Uint8Array} cls
 * @param {Int32Array} out
 * @param {number} axis sweep axis, 0 = x, 1 = y (order must be sorted along it)
 * @returns {number}
 */
export function sweepPairs(order, n, aabb, cls, out, axis) {
  const cap = out.length >> 1
  const u = axis,
    v = 1 - axis // sweep along u, test overlap along v
  let count = 0
  for (let i = 0; i < n; i++) {
    const a = order[i]
    const ca = cls[a]
    const aMaxU = aabb[4 * a + 2 + u],
      aMinV = aabb[4 * a + v],
      aMaxV = aabb[4 * a + 2 + v]
    for (let j = i + 1; j < n; j++) {
      const b = order[j]
      if (aabb[4 * b + u] > aMaxU) break
      const cb = cls[b]
      if (!pairCanMove(ca, cb)) continue
      if (aabb[4 * b + v] > aMaxV || aabb[4 * b + 2 + v] < aMinV) continue
      if (count === cap) return -1
      out[2 * count] = a
      out[2 * count + 1] = b
      count++
    }
  }
  return count
}

/**
 * Whether shapes a and b share a negative collision group: they never collide, so every builder
 * of the pair list (sweep, grid, repair) leaves their pair out, as Box2D's broad phase applies its
 * filter (the narrow phase keeps its full layer, mask and group test).
 * @param {Int32Array | null} group CollisionFilter.group, or null when no shape has a group
 * @param {number} a @param {number} b
 */
export function sharesNegativeGroup(group, a, b) {
  return group !== null && group[a] < 0 && group[a] === group[b]
}

/**
 * The key of the pair {a, b} whatever their order, lo · keyBase + hi (the repair's scratch table).
 * @param {number} a @param {number} b @param {number} keyBase more than any collider id
 */
function unorderedPairKey(a, b, keyBase) {
  return a < b ? a * keyBase + b : b * keyBase + a
}

/**
 * Every pair whose boxes overlap, whatever the bodies' motion classes (the persistent list that
 * filterPairs narrows each step). Same order and overflow contract as sweepPairs.
 *
 * The boxes are first copied into `sorted` in sweep order (min and max along the sweep axis u,
 * then along v, 4 doubles per body), so the inner loop streams one array instead of gathering
 * each candidate's box by id (Terdiman's box pruning). That matters where many boxes share an
 * interval along u: in a 100 × 100 net every body's column has a hundred such neighbours, and
 * gathering their boxes from a 10,000-body array by id missed the cache on nearly every visit.
 * @param {Int32Array} order @param {number} n @param {Float64Array} aabb @param {Int32Array} out
 * @param {number} axis
 * @param {Float64Array} sorted scratch, length ≥ 4·n
 * @param {Int32Array | null} [group] collision groups (CollisionFilter.group): two shapes that share
 *   a negative group never collide, so their pair is left out (sharesNegativeGroup)
 * @returns {number}
 */
export function sweepAllPairs(order, n, aabb, out, axis, sorted, group = null) {
  copySweepBoxes(order, n, aabb, axis, sorted)
  return sweepSortedBoxes(order, n, out, sorted, group)
}

/**
 * sweepAllPairs's two loops, each alone in its function (docs/architecture.md, "Hot loops"):
 * the boxes in sweep order, then the sweep over them.
 * @param {Int32Array} order @param {number} n @param {Float64Array} aabb @param {number} axis
 * @param {Float64Array} sorted
 */
function copySweepBoxes(order, n, aabb, axis, sorted) {
  for (let i = 0; i < n; i++) {
    const o = 4 * order[i]
    sorted[4 * i] = aabb[o + axis]
    sorted[4 * i + 1] = aabb[o + 2 + axis]
    sorted[4 * i + 2] = aabb[o + 1 - axis]
    sorted[4 * i + 3] = aabb[o + 3 - axis]
  }
}

/**
 * @param {Int32Array} order @param {number} n @param {Int32Array} out @param {Float64Array} sorted
 * @param {Int32Array | null} group
 */
function sweepSortedBoxes(order, n, out, sorted, group) {
  let count = 0
  for (let i = 0; i < n; i++) {
    const aMaxU = sorted[4 * i + 1],
      aMinV = sorted[4 * i + 2],
      aMaxV = sorted[4 * i + 3]
    for (let j = i + 1; j < n; j++) {
      if (sorted[4 * j] > aMaxU) break
      if (sorted[4 * j + 2] > aMaxV || sorted[4 * j + 3] < aMinV) continue
      if (sharesNegativeGroup(group, order[i], order[j])) continue
      if (count === out.length >> 1) return -1
      out[2 * count] = order[i]
      out[2 * count + 1] = order[j]
      count++
    }
  }
  return count
}

/**
 * Mean number of candidates a full sweep visits per collider (pairs whose intervals overlap along
 * the sweep axis), estimated from every `stride`-th collider of the sorted order. Where many boxes
 * share an interval along both axes (a square net of bodies: a column along x is a row along y),
 * each visits its whole column and finds a handful of overlaps; the caller then builds the pair
 * list on a grid instead. Depends only on the order and the boxes, so a restored world decides alike.
 * @param {Int32Array} order @param {number} n @param {Float64Array} aabb @param {number} axis
 * @param {number} stride
 * @returns {number}
 */
export function sweepVisits(order, n, aabb, axis, stride) {
  let visits = 0,
    sampled = 0
  for (let i = 0; i < n; i += stride) {
    const maxU = aabb[4 * order[i] + 2 + axis]
    let j = i + 1
    while (j < n && aabb[4 * order[j] + axis] <= maxU) j++
    visits += j - i - 1
    sampled++
  }
  return sampled > 0 ? visits / sampled : 0
}

/**
 * Put `count` pairs found in any order (a grid's) into the order sweepAllPairs gives the same
 * set: each pair as (earlier, later) in the sweep order, pairs sorted by the earlier one's place
 * and then the later one's. The list is then the sweep's exactly, so which method built it never
 * changes a result. `pos[e]` is e's index in the sweep order; a counting sort by the first place
 * (starts: n + 1 ints) and an insertion sort of each first body's few pairs by the second.
 * @param {Int32Array} pairs 2 ints a pair, reordered in place
 * @param {number} count
 * @param {Int32Array} order @param {Int32Array} pos @param {number} n
 * @param {Int32Array} starts scratch, length ≥ n + 1
 * @param {Int32Array} tmp scratch, length ≥ 2·count
 */
export function toSweepOrder(pairs, count, order, pos, n, starts, tmp) {
  starts.fill(0, 0, n + 1)
  for (let p = 0; p < count; p++) {
    const i = pos[pairs[2 * p]],
      j = pos[pairs[2 * p + 1]]
    starts[(i < j ? i : j) + 1]++
  }
  for (let i = 0; i < n; i++) starts[i + 1] += starts[i]
  // tmp holds the pairs as places (first, second), bucketed by first
  for (let p = 0; p < count; p++) {
    const i = pos[pairs[2 * p]],
      j = pos[pairs[2 * p + 1]]
    const lo = i < j ? i : j,
      hi = i < j ? j : i
    const q = starts[lo]++
    tmp[2 * q] = lo
    tmp[2 * q + 1] = hi
  }
  // starts[i] now ends bucket i; bucket i begins where bucket i − 1 ended
  let begin = 0
  for (let i = 0; i < n; i++) {
    const end = starts[i]
    for (let q = begin + 1; q < end; q++) {
      const hi = tmp[2 * q + 1]
      let r = q - 1
      while (r >= begin && tmp[2 * r + 1] > hi) {
        tmp[2 * r + 3] = tmp[2 * r + 1]
        r--
      }
      tmp[2 * r + 3] = hi
    }
    begin = end
  }
  for (let q = 0; q < count; q++) {
    pairs[2 * q] = order[tmp[2 * q]]
    pairs[2 * q + 1] = order[tmp[2 * q + 1]]
  }
}

/**
 * The pairs of `all` (count n) that can produce motion (pairCanMove) and whose swept boxes
 * (`aabb`) overlap, in their order, into out; slots[k] gets the index in `all` of out's k-th pair.
 * Returns the count, or −1 if out is too small.
 *
 * The fat boxes `all` was swept on are grown by up to 10 cm, so a settled pile's list holds many
 * neighbours that cannot touch (rain 1000: 1,316 of 3,602 pairs; a joint net, its every jointed
 * neighbour). The swept boxes are grown by half the speculative distance plus each body's motion
 * this step, which together cover the narrow phase's margin (speculative distance plus at most
 * the two motions), so boxes apart cannot make a manifold: such a pair is left out, its memo
 * written as the narrow phase would ("no manifold", this step). The test allows a slack of twice
 * the manifold-reuse tolerance (a kept manifold's separations are exact only to that) plus 1 µm
 * per length unit for rounding, and leaves the decision near the margin to the kernels.
 * @param {Int32Array} all @param {number} n @param {Uint8Array} cls @param {Float64Array} aabb
 * @param {import('../settings.js').WorldSettings} S @param {Int32Array} memo two ints per pair of
 *   `all` (the broad phase's allMemo) @param {number} step this step's number
 * @param {Int32Array} out @param {Int32Array} slots length ≥ out.length / 2
 * @returns {number}
 */
export function filterPairs(all, n, cls, aabb, S, memo, step, out, slots) {
  // nothing before the loop (docs/architecture.md, "Hot loops")
  let count = 0
  for (let p = 0; p < n; p++) {
    const a = all[2 * p],
      b = all[2 * p + 1]
    const ca = cls[a],
      cb = cls[b]
    if (!pairCanMove(ca, cb)) continue
    const slack = 2 * S.manifoldReuse + 1e-6 * S.lengthUnit
    const oa = 4 * a,
      ob = 4 * b
    if (
      aabb[oa] > aabb[ob + 2] + slack ||
      aabb[ob] > aabb[oa + 2] + slack ||
      aabb[oa + 1] > aabb[ob + 3] + slack ||
      aabb[ob + 1] > aabb[oa + 3] + slack
    ) {
      memo[2 * p] = -1
      memo[2 * p + 1] = step
      continue
    }
    if (count === out.length >> 1) return -1
    out[2 * count] = a
    out[2 * count + 1] = b
    slots[count] = p
    count++
  }
  return count
}

/**
 * Incremental update of the persistent pair list when only a few fat boxes were refitted
 * (moved[e] = 1): the pairs of moved colliders are dropped from `all`, then each moved collider
 * is tested again against the others: along the sorted axis forward while the others' minima are
 * below its maximum, backward while they are within `reach` (the largest fat extent along the
 * axis of any non-static collider) of its minimum, and against every static collider in
 * `statics` (static boxes can be long: a 40 m floor would make the backward reach everything).
 * A pair of two moved colliders is added once, by the one with the smaller id. `pos[e]` is e's
 * index in `order`. `memo` holds two ints per pair of `all` (the caller's: its last manifold and
 * the step it was collided at, see src/collision/manifolds.js); a kept pair's move with it. A pair added
 * back, one that was in the list before its collider moved, gets its memo back (the dropped pairs
 * are keyed in `dropped`, their memos kept in `droppedMemo`); a pair new to the list gets "no
 * manifold, step − 1": the collider set is last step's (a changed set re-sorts and rebuilds), so
 * a pair that was not in last step's list was no candidate then and has no manifold from it.
 * Before, every pair added back had no memo and sent the narrow phase to its key table, which it
 * then filled with every manifold, each step: settled rain 4000 refits a few dozen boxes a step
 * and filled it with 8,500 keys for 156 lookups. Returns the new count, or −1 if `all` is too
 * small (the caller grows it and sweeps from scratch).
 * @param {Int32Array} all @param {number} nAll
 * @param {Int32Array} order @param {Int32Array} pos @param {number} n
 * @param {Float64Array} aabb @param {Uint8Array} moved @param {Int32Array} movedList @param {number} nMoved
 * @param {Uint8Array} cls 0 = static
 * @param {Int32Array} statics @param {number} nStatics
 * @param {number} reach @param {number} axis
 * @param {Int32Array} memo length ≥ all.length
 * @param {import('./pair-table.js').PairTable} dropped empty, with room for nAll keys
 * @param {Int32Array} droppedMemo scratch, length ≥ 2·nAll
 * @param {number} keyBase more than any collider id (pair keys: lo · keyBase + hi)
 * @param {number} step this step's number
 * @param {Int32Array | null} group collision groups: a pair of shapes sharing a negative group is
 *   never added (sweepAllPairs)
 * @returns {number}
 */
export function updatePairs(
  all,
  nAll,
  order,
  pos,
  n,
  aabb,
  moved,
  movedList,
  nMoved,
  cls,
  statics,
  nStatics,
  reach,
  axis,
  memo,
  dropped,
  droppedMemo,
  keyBase,
  step,
  group,
) {
  const kept = keepUnmovedPairs(all, nAll, moved, memo, dropped, droppedMemo, keyBase)
  const count = addMovedPairs(
    all,
    kept,
    order,
    pos,
    n,
    aabb,
    moved,
    movedList,
    nMoved,
    cls,
    statics,
    nStatics,
    reach,
    axis,
    group,
  )
  if (count >= 0) restoreMemos(all, kept, count, memo, dropped, droppedMemo, keyBase, step)
  return count
}

// updatePairs's two loops, each alone in its function (docs/architecture.md, "Hot loops")

/**
 * Drop the pairs of moved colliders from `all`, in place, their memo with them; returns the kept
 * count. Each dropped pair's memo goes to droppedMemo, its key to `dropped`.
 * @param {Int32Array} all @param {number} nAll @param {Uint8Array} moved @param {Int32Array} memo
 * @param {import('./pair-table.js').PairTable} dropped @param {Int32Array} droppedMemo
 * @param {number} keyBase
 */
function keepUnmovedPairs(all, nAll, moved, memo, dropped, droppedMemo, keyBase) {
  let count = 0,
    nd = 0
  for (let p = 0; p < nAll; p++) {
    const a = all[2 * p],
      b = all[2 * p + 1]
    if (moved[a] === 1 || moved[b] === 1) {
      droppedMemo[2 * nd] = memo[2 * p]
      droppedMemo[2 * nd + 1] = memo[2 * p + 1]
      pairTableSet(dropped, unorderedPairKey(a, b, keyBase), nd)
      nd++
      continue
    }
    all[2 * count] = a
    all[2 * count + 1] = b
    memo[2 * count] = memo[2 * p]
    memo[2 * count + 1] = memo[2 * p + 1]
    count++
  }
  return count
}

/**
 * Append each moved collider's pairs to `all` after its first `kept`; returns the count, or −1.
 * @param {Int32Array} all @param {number} kept
 * @param {Int32Array} order @param {Int32Array} pos @param {number} n
 * @param {Float64Array} aabb @param {Uint8Array} moved @param {Int32Array} movedList @param {number} nMoved
 * @param {Uint8Array} cls @param {Int32Array} statics @param {number} nStatics
 * @param {number} reach @param {number} axis @param {Int32Array | null} group
 */
function addMovedPairs(
  all,
  kept,
  order,
  pos,
  n,
  aabb,
  moved,
  movedList,
  nMoved,
  cls,
  statics,
  nStatics,
  reach,
  axis,
  group,
) {
  let count = kept
  for (let m = 0; m < nMoved; m++) {
    const cap = all.length >> 1
    const u = axis,
      v = 1 - axis
    const a = movedList[m]
    const aMinU = aabb[4 * a + u],
      aMaxU = aabb[4 * a + 2 + u],
      aMinV = aabb[4 * a + v],
      aMaxV = aabb[4 * a + 2 + v]
    const i = pos[a]
    for (let dir = -1; dir <= 1; dir += 2) {
      for (let j = i + dir; j >= 0 && j < n; j += dir) {
        const b = order[j]
        const bMinU = aabb[4 * b + u]
        if (dir > 0 ? bMinU > aMaxU : bMinU < aMinU - reach) break
        if (cls[b] === 0) continue // statics are tested below
        if (moved[b] === 1 && b < a) continue // that pair is added by b
        if (aabb[4 * b + 2 + u] < aMinU || bMinU > aMaxU) continue
        if (aabb[4 * b + v] > aMaxV || aabb[4 * b + 2 + v] < aMinV) continue
        if (sharesNegativeGroup(group, a, b)) continue
        if (count === cap) return -1
        all[2 * count] = a
        all[2 * count + 1] = b
        count++
      }
    }
    if (cls[a] === 0) continue
    for (let s = 0; s < nStatics; s++) {
      const b = statics[s]
      if (aabb[4 * b + u] > aMaxU || aabb[4 * b + 2 + u] < aMinU) continue
      if (aabb[4 * b + v] > aMaxV || aabb[4 * b + 2 + v] < aMinV) continue
      if (sharesNegativeGroup(group, a, b)) continue
      if (count === cap) return -1
      all[2 * count] = a
      all[2 * count + 1] = b
      count++
    }
  }
  return count
}

/**
 * The memos of the pairs updatePairs added, [kept, count): a dropped pair's own, or "no manifold,
 * step − 1" for a pair new to the list.
 * @param {Int32Array} all @param {number} kept @param {number} count @param {Int32Array} memo
 * @param {import('./pair-table.js').PairTable} dropped @param {Int32Array} droppedMemo
 * @param {number} keyBase @param {number} step
 */
function restoreMemos(all, kept, count, memo, dropped, droppedMemo, keyBase, step) {
  for (let q = kept; q < count; q++) {
    const a = all[2 * q],
      b = all[2 * q + 1]
    const d = pairTableGet(dropped, unorderedPairKey(a, b, keyBase))
    memo[2 * q] = d >= 0 ? droppedMemo[2 * d] : -1
    memo[2 * q + 1] = d >= 0 ? droppedMemo[2 * d + 1] : step - 1
  }
}
