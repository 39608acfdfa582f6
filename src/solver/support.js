/**
 * Supported mass: how much mass rests on each body, for the contact solver's mass scaling
 * (systems/solve-contacts.js, "Stacks and heavy-on-light").
 *
 * From this step's contacts: a manifold whose normal is within 60° of gravity is a support
 * link from its upper body (the one the normal leaves, along −g) to its lower body. Bodies are
 * ranked from the top down by their height along gravity, and each body passes its own mass
 * plus everything it carries, split equally between its supports, to the dynamic bodies below
 * it (a static support takes its share out of the system). Geometric, so it needs no history:
 * a freshly built pyramid knows its loads on the first step, and loads cannot feed back
 * through the solver's impulses.
 *
 * Cost O(c + b) per step for c manifolds over b bodies once the order has formed: the height
 * order persists from step to step and is repaired by insertion sort (the bodies of a pile move
 * little relative to each other in one step; the broad phase keeps its sweep order the same way),
 * and the links are bucketed by their upper body's rank (a counting sort) instead of sorted.
 * A reshuffled order (the first step, gravity turned round) falls back to a merge sort, O(b log b).
 * Every array is preallocated (createSupport): nothing is allocated per step.
 */

/**
 * @param {number} capacity entity ids
 * @returns {SupportScratch}
 */
export function createSupport(capacity) {
  return {
    supported: new Float64Array(capacity),
    height: new Float64Array(capacity),
    rank: new Int32Array(capacity),
    supports: new Int32Array(capacity),
    stamp: new Uint32Array(capacity),
    member: new Uint32Array(capacity),
    placed: new Uint32Array(capacity),
    gen: 0,
    bodies: new Int32Array(capacity),
    order: new Int32Array(capacity),
    orderCount: 0,
    scratch: new Int32Array(capacity),
    start: new Int32Array(capacity + 1),
    linkOrder: new Int32Array(1024),
    upper: new Int32Array(1024),
    lower: new Int32Array(1024),
  }
}

/**
 * @typedef {object} SupportScratch
 * @property {Float64Array} supported  kg resting on body e (valid for the bodies of this step's contacts)
 * @property {Float64Array} height     position along gravity, m (larger = lower)
 * @property {Int32Array} rank         order from the top
 * @property {Int32Array} supports     how many support links hold e up
 * @property {Uint32Array} stamp       e was seen in generation `gen`
 * @property {Uint32Array} member      e is a dynamic body of this step's contacts (generation `gen`)
 * @property {Uint32Array} placed      e is in this step's order (generation `gen`)
 * @property {number} gen
 * @property {Int32Array} bodies       the dynamic bodies of this step's contacts
 * @property {Int32Array} order        [0, orderCount): bodies by height along gravity, ties by id
 *                                     (kept from the previous step and repaired)
 * @property {number} orderCount
 * @property {Int32Array} scratch      merge sort buffer
 * @property {Int32Array} start        counting sort: first slot of each rank's links
 * @property {Int32Array} linkOrder    support links in order of their upper body's rank
 * @property {Int32Array} upper        support links
 * @property {Int32Array} lower
 */

/**
 * Fill scratch.supported for every body in the contact store.
 * @param {SupportScratch} S
 * @param {import('../collision/contact-store.js').ContactStore} C
 * @param {number} count the manifolds [0, count) of C to read (the awake ones)
 * @param {Float64Array} px @param {Float64Array} py positions
 * @param {Float64Array} mass kg (0 or unused for static bodies)
 * @param {Float64Array} invMass 0 for static and kinematic bodies
 * @param {number} ux @param {number} uy unit gravity direction
 * @returns {SupportScratch} S, with the link arrays grown if needed
 */
export function computeSupport(S, C, count, px, py, mass, invMass, ux, uy) {
  const gen = (S.gen = (S.gen + 1) >>> 0 || 1)
  const { supported, height, supports, stamp, member, placed, bodies, rank, order } = S
  const bodyA = C.bodyA,
    bodyB = C.bodyB
  let nb = 0
  for (let i = 0; i < count; i++) {
    for (let side = 0; side < 2; side++) {
      const e = side === 0 ? bodyA[i] : bodyB[i]
      if (stamp[e] === gen) continue
      stamp[e] = gen
      supported[e] = 0
      supports[e] = 0
      if (invMass[e] === 0) continue
      height[e] = px[e] * ux + py[e] * uy
      member[e] = gen
      bodies[nb++] = e
    }
  }
  if (nb === 0) {
    S.orderCount = 0
    return S
  }
  // last step's order without the bodies that left, then the newcomers
  let n = 0
  for (let r = 0; r < S.orderCount; r++) {
    const e = order[r]
    if (member[e] !== gen || placed[e] === gen) continue
    placed[e] = gen
    order[n++] = e
  }
  for (let k = 0; k < nb; k++) {
    const e = bodies[k]
    if (placed[e] === gen) continue
    placed[e] = gen
    order[n++] = e
  }
  S.orderCount = n
  if (!insertionSort(order, n, height, 8 * n + 64)) mergeSort(order, S.scratch, n, height)
  for (let r = 0; r < n; r++) rank[order[r]] = r
  if (S.upper.length < count) {
    S.linkOrder = new Int32Array(2 * C.capacity)
    S.upper = new Int32Array(2 * C.capacity)
    S.lower = new Int32Array(2 * C.capacity)
  }
  const { linkOrder, upper, lower, start } = S
  const nx = C.normalX,
    ny = C.normalY
  for (let r = 0; r <= n; r++) start[r] = 0
  let nl = 0
  for (let i = 0; i < count; i++) {
    const cg = nx[i] * ux + ny[i] * uy
    if (cg > -0.5 && cg < 0.5) continue
    // the normal points from A to B: along gravity means B is below A
    const up = cg > 0 ? bodyA[i] : bodyB[i]
    const lo = cg > 0 ? bodyB[i] : bodyA[i]
    if (invMass[up] === 0) continue
    if (invMass[lo] !== 0 && rank[lo] <= rank[up]) continue // not below it after all
    supports[up]++
    if (invMass[lo] === 0) continue
    upper[nl] = up
    lower[nl] = lo
    start[rank[up] + 1]++
    nl++
  }
  // links in order of their upper body's rank, and of discovery within a rank: a body's load is
  // complete before it is passed on
  for (let r = 0; r < n; r++) start[r + 1] += start[r]
  for (let l = 0; l < nl; l++) linkOrder[start[rank[upper[l]]]++] = l
  for (let k = 0; k < nl; k++) {
    const l = linkOrder[k]
    const up = upper[l]
    supported[lower[l]] += (mass[up] + supported[up]) / supports[up]
  }
  return S
}

/**
 * Sort a[0, n) by (key, id) ascending in place, giving up after `budget` moves (the order was
 * far from sorted). Ids are unique, so the result is one total order whatever the input order.
 * @param {Int32Array} a @param {number} n @param {Float64Array} key @param {number} budget
 * @returns {boolean} sorted
 */
function insertionSort(a, n, key, budget) {
  let moves = 0
  for (let i = 1; i < n; i++) {
    const e = a[i]
    const k = key[e]
    let j = i - 1
    while (j >= 0) {
      const f = a[j]
      const kf = key[f]
      if (kf < k || (kf === k && f < e)) break
      a[j + 1] = f
      j--
    }
    a[j + 1] = e
    moves += i - 1 - j
    if (moves > budget) return false
  }
  return true
}

/**
 * Bottom-up merge sort of a[0, n) by (key, id) ascending, with buffer b (no allocation).
 * @param {Int32Array} a @param {Int32Array} b @param {number} n @param {Float64Array} key
 */
function mergeSort(a, b, n, key) {
  let src = a,
    dst = b
  for (let width = 1; width < n; width *= 2) {
    for (let lo = 0; lo < n; lo += 2 * width) {
      const mid = Math.min(lo + width, n),
        hi = Math.min(lo + 2 * width, n)
      let i = lo,
        j = mid,
        o = lo
      while (i < mid && j < hi) {
        const p = src[i],
          q = src[j]
        const kp = key[p],
          kq = key[q]
        if (kp < kq || (kp === kq && p < q)) {
          dst[o++] = p
          i++
        } else {
          dst[o++] = q
          j++
        }
      }
      while (i < mid) dst[o++] = src[i++]
      while (j < hi) dst[o++] = src[j++]
    }
    const t = src
    src = dst
    dst = t
  }
  if (src !== a) for (let i = 0; i < n; i++) a[i] = src[i]
}
