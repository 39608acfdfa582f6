/**
 * Supported mass: how much mass rests on each body, for the contact solver's mass scaling
 * (systems/solve-contacts.js, "Stacks and heavy-on-light").
 *
 * From this step's contacts: a manifold whose normal is within 60° of gravity is a support
 * link from its upper body (the one the normal leaves, along −g) to its lower body, with a
 * weight (supportWeight) that is 1 within 45° of gravity and falls linearly to 0 at 60°. Bodies
 * are ranked from the top down by their height along gravity, and each body passes its own mass
 * plus everything it carries to the dynamic bodies below it, to each link its weight's share
 * (a static support takes its share out of the system); links that weigh less than 1 in all pass
 * only that fraction. Geometric, so it needs no history: a freshly built pyramid knows its loads
 * on the first step, and loads cannot feed back through the solver's impulses.
 *
 * Why a weight and not the 60° cut alone: the loads must not jump when a contact's normal
 * crosses the cut. Discs dropped in columns pack with their diagonal contacts at 60° to gravity,
 * right on it, and a cut flipped them in and out of the support graph from step to step; a body
 * whose load dropped that way was kicked by the warm start, whose impulses balanced its scaled
 * mass (systems/solve-contacts.js, "Stacks and heavy-on-light"): a disc of a 45-layer pile reached
 * 5.75 m/s (test/solver-stacks.test.js). Contacts within 45° of gravity (a box on a box, a disc
 * on discs packed in rows) weigh 1, as they did under the cut.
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
    supports: new Float64Array(capacity),
    stamp: new Uint32Array(capacity),
    member: new Uint32Array(capacity),
    placed: new Uint32Array(capacity),
    jf: new Int32Array(capacity),
    jfStamp: new Uint32Array(capacity),
    uf: new Int32Array(capacity),
    ufStamp: new Uint32Array(capacity),
    grounded: new Uint32Array(capacity),
    gen: 0,
    dir: new Float64Array(5).fill(Number.NaN),
    bodies: new Int32Array(capacity),
    order: new Int32Array(capacity),
    orderCount: 0,
    scratch: new Int32Array(capacity),
    start: new Int32Array(capacity + 1),
    linkOrder: new Int32Array(1024),
    upper: new Int32Array(1024),
    lower: new Int32Array(1024),
    weight: new Float64Array(1024),
  }
}

/**
 * @typedef {object} SupportScratch
 * @property {Float64Array} supported  kg resting on body e (valid for the bodies of this step's contacts)
 * @property {Float64Array} height     position along gravity, m (larger = lower)
 * @property {Int32Array} rank         order from the top
 * @property {Float64Array} supports   the summed weight of the support links that hold e up
 * @property {Uint32Array} stamp       e was seen in generation `gen`
 * @property {Uint32Array} member      e is a dynamic body of this step's contacts (generation `gen`)
 * @property {Uint32Array} placed      e is in this step's order (generation `gen`)
 * @property {Int32Array} jf           union-find parent of e over the joints between dynamic bodies
 *                                     (valid where jfStamp[e] is `gen`)
 * @property {Uint32Array} jfStamp
 * @property {Int32Array} uf           union-find parent of e over this step's contacts (valid where
 *                                     ufStamp[e] is `gen`)
 * @property {Uint32Array} ufStamp
 * @property {Uint32Array} grounded    a union-find root whose bodies touch a static or kinematic body,
 *                                     through contacts (generation `gen`)
 * @property {number} gen
 * @property {Float64Array} dir        the gravity g the direction was found for (x, y), |g|, and g/|g| (x, y)
 * @property {Int32Array} bodies       the dynamic bodies of this step's contacts
 * @property {Int32Array} order        [0, orderCount): bodies by height along gravity, ties by id
 *                                     (kept from the previous step and repaired)
 * @property {number} orderCount
 * @property {Int32Array} scratch      merge sort buffer
 * @property {Int32Array} start        counting sort: first slot of each rank's links
 * @property {Int32Array} linkOrder    support links in order of their upper body's rank
 * @property {Int32Array} upper        support links
 * @property {Int32Array} lower
 * @property {Float64Array} weight     each link's weight (supportWeight)
 */

/**
 * Fill scratch.supported for every body in the contact store.
 * @param {SupportScratch} S
 * @param {import('../collision/contact-store.js').ContactStore} C
 * @param {number} count the manifolds [0, count) of C to read (the awake ones)
 * @param {Float64Array} px @param {Float64Array} py positions
 * @param {Float64Array} mass kg (0 or unused for static bodies)
 * @param {Float64Array} invMass 0 for static and kinematic bodies
 * @param {{ x: number, y: number }} g gravity (its direction is "down")
 * @param {Int32Array} [ja] @param {Int32Array} [jb] the joints' bodies (Joint.a, Joint.b)
 * @param {ArrayLike<number>} [jointIds] the joints (none: no body is joined to another)
 * @returns {Float64Array | null} S.supported, or null when g is zero (no direction to carry loads along)
 */
export function computeSupport(S, C, count, px, py, mass, invMass, g, ja, jb, jointIds) {
  const gen = (S.gen = (S.gen + 1) >>> 0 || 1)
  // each loop alone in its function, which computes g's direction itself: computed here, in code
  // run once a step, the interpreter would box it (docs/architecture.md, "Hot loops")
  const nb = collectBodies(
    S.stamp,
    S.supported,
    S.supports,
    S.height,
    S.member,
    S.bodies,
    S.dir,
    C.bodyA,
    C.bodyB,
    count,
    px,
    py,
    invMass,
    g,
    gen,
  )
  if (nb < 0) return null
  if (nb === 0) {
    S.orderCount = 0
    return S.supported
  }
  // last step's order without the bodies that left, then the newcomers
  const kept = keepOrder(S.order, S.orderCount, S.member, S.placed, gen)
  const n = appendNewcomers(S.order, kept, S.bodies, nb, S.placed, gen)
  S.orderCount = n
  if (!insertionSort(S.order, n, S.height, 8 * n + 64)) mergeSort(S.order, S.scratch, n, S.height)
  rankOrder(S.order, S.rank, n)
  if (S.upper.length < count) {
    S.linkOrder = new Int32Array(2 * C.capacity)
    S.upper = new Int32Array(2 * C.capacity)
    S.lower = new Int32Array(2 * C.capacity)
    S.weight = new Float64Array(2 * C.capacity)
  }
  S.start.fill(0, 0, n + 1)
  // links between two bodies of one joint group resting on nothing fixed carry no load (see
  // joinedApart); a scene without joints pays nothing for it
  const joined = jointIds !== undefined && jointIds.length > 0 && ja !== undefined && jb !== undefined
  if (joined) {
    groundContacts(S.uf, S.ufStamp, S.grounded, gen, C.bodyA, C.bodyB, count, invMass)
    joinGroups(S.jf, S.jfStamp, gen, ja, jb, jointIds, invMass)
  }
  const nl = findLinks(
    S,
    joined,
    gen,
    S.rank,
    S.supports,
    S.upper,
    S.lower,
    S.weight,
    S.start,
    S.dir,
    C.bodyA,
    C.bodyB,
    C.normalX,
    C.normalY,
    count,
    invMass,
  )
  // links in order of their upper body's rank, and of discovery within a rank: a body's load is
  // complete before it is passed on
  prefixSum(S.start, n)
  bucketLinks(S.linkOrder, S.start, S.rank, S.upper, nl)
  passLoads(S.linkOrder, S.upper, S.lower, S.weight, S.supported, S.supports, mass, nl)
  return S.supported
}

/**
 * The dynamic bodies of manifolds [0, count), once each (into bodies; returns how many), with
 * their support fields reset and their heights along gravity; −1 (before writing anything) when
 * g is zero. The arrays are SupportScratch's, handed in (read from S in the loop, V8 would load
 * each again at every body: the call to findDirection may change S).
 * @param {Uint32Array} stamp @param {Float64Array} supported @param {Float64Array} supports
 * @param {Float64Array} height @param {Uint32Array} member @param {Int32Array} bodies @param {Float64Array} dir
 * @param {Int32Array} bodyA @param {Int32Array} bodyB @param {number} count
 * @param {Float64Array} px @param {Float64Array} py @param {Float64Array} invMass
 * @param {{ x: number, y: number }} g @param {number} gen
 */
function collectBodies(
  stamp,
  supported,
  supports,
  height,
  member,
  bodies,
  dir,
  bodyA,
  bodyB,
  count,
  px,
  py,
  invMass,
  g,
  gen,
) {
  let nb = 0
  for (let i = 0; i < count; i++) {
    // recomputed when g changes, and tested at every manifold: see findDirection
    if (g.x !== dir[0] || g.y !== dir[1]) findDirection(g, dir)
    if (!(dir[2] > 0)) return -1
    for (let side = 0; side < 2; side++) {
      const e = side === 0 ? bodyA[i] : bodyB[i]
      if (stamp[e] === gen) continue
      stamp[e] = gen
      supported[e] = 0
      supports[e] = 0
      if (invMass[e] === 0) continue
      height[e] = px[e] * dir[3] + py[e] * dir[4]
      member[e] = gen
      bodies[nb++] = e
    }
  }
  return nb
}

/**
 * Gravity's length and direction into dir (SupportScratch.dir), for g. Called from inside the loops
 * when g has changed since (docs/architecture.md, "Hot loops": computed in code run once a step,
 * the interpreter would box them; a branch taken at the start of every call would have no type
 * feedback when V8 compiles the loop during its first call; this one is taken again only when g
 * changes).
 * @param {{ x: number, y: number }} g @param {Float64Array} dir
 */
function findDirection(g, dir) {
  const gLen = Math.sqrt(g.x * g.x + g.y * g.y)
  dir[0] = g.x
  dir[1] = g.y
  dir[2] = gLen
  dir[3] = g.x / gLen
  dir[4] = g.y / gLen
}

/**
 * Last step's order [0, n) kept in place without the bodies that left; returns its length.
 * @param {Int32Array} order @param {number} n @param {Uint32Array} member @param {Uint32Array} placed
 * @param {number} gen
 */
function keepOrder(order, n, member, placed, gen) {
  let m = 0
  for (let r = 0; r < n; r++) {
    const e = order[r]
    if (member[e] !== gen || placed[e] === gen) continue
    placed[e] = gen
    order[m++] = e
  }
  return m
}

/**
 * The bodies not yet placed appended to order[0, n); returns the new length.
 * @param {Int32Array} order @param {number} n @param {Int32Array} bodies @param {number} nb
 * @param {Uint32Array} placed @param {number} gen
 */
function appendNewcomers(order, n, bodies, nb, placed, gen) {
  let m = n
  for (let k = 0; k < nb; k++) {
    const e = bodies[k]
    if (placed[e] === gen) continue
    placed[e] = gen
    order[m++] = e
  }
  return m
}

/** @param {Int32Array} order @param {Int32Array} rank @param {number} n */
function rankOrder(order, rank, n) {
  for (let r = 0; r < n; r++) rank[order[r]] = r
}

/**
 * A contact's weight as a support link, from cg = cos of its normal's angle to gravity: 1 within
 * 45° (|cg| ≥ cos 45°), falling linearly in |cg| to 0 at 60° (|cg| = ½), 0 beyond. Continuous, so
 * a load never jumps when a normal crosses an angle (see the header). The contact solver scales
 * a support contact's masses by the same weight (writeRows).
 * @param {number} cg
 */
export function supportWeight(cg) {
  const c = cg < 0 ? -cg : cg
  return c >= SUPPORT_FULL ? 1 : c > 0.5 ? (c - 0.5) / (SUPPORT_FULL - 0.5) : 0
}

/** cos 45°: a contact within 45° of gravity is a whole support link */
const SUPPORT_FULL = Math.SQRT1_2

/**
 * The support links of manifolds [0, count) (into upper, lower, weight; counted per upper body's
 * rank in start, shifted by one); returns how many. dir: SupportScratch.dir, found by collectBodies.
 * Links that joinedApart rules out are left out (only when `joined`: the step has joints).
 * @param {SupportScratch} S @param {boolean} joined @param {number} gen
 * @param {Int32Array} rank @param {Float64Array} supports @param {Int32Array} upper @param {Int32Array} lower
 * @param {Float64Array} weight @param {Int32Array} start @param {Float64Array} dir @param {Int32Array} bodyA
 * @param {Int32Array} bodyB @param {Float64Array} nx @param {Float64Array} ny @param {number} count
 * @param {Float64Array} invMass
 */
function findLinks(
  S,
  joined,
  gen,
  rank,
  supports,
  upper,
  lower,
  weight,
  start,
  dir,
  bodyA,
  bodyB,
  nx,
  ny,
  count,
  invMass,
) {
  let nl = 0
  for (let i = 0; i < count; i++) {
    const cg = nx[i] * dir[3] + ny[i] * dir[4]
    const wl = supportWeight(cg)
    if (wl === 0) continue
    // the normal points from A to B: along gravity means B is below A
    const up = cg > 0 ? bodyA[i] : bodyB[i]
    const lo = cg > 0 ? bodyB[i] : bodyA[i]
    if (invMass[up] === 0) continue
    if (invMass[lo] !== 0 && rank[lo] <= rank[up]) continue // not below it after all
    if (joined && invMass[lo] !== 0 && joinedApart(S, gen, up, lo)) continue
    supports[up] += wl
    if (invMass[lo] === 0) continue
    upper[nl] = up
    lower[nl] = lo
    weight[nl] = wl
    start[rank[up] + 1]++
    nl++
  }
  return nl
}

/** @param {Int32Array} start @param {number} n */
function prefixSum(start, n) {
  for (let r = 0; r < n; r++) start[r + 1] += start[r]
}

/**
 * @param {Int32Array} linkOrder @param {Int32Array} start @param {Int32Array} rank
 * @param {Int32Array} upper @param {number} nl
 */
function bucketLinks(linkOrder, start, rank, upper, nl) {
  for (let l = 0; l < nl; l++) linkOrder[start[rank[upper[l]]]++] = l
}

/**
 * Each upper body passes its mass and load to the bodies below, to each link its weight over the
 * body's summed weight, or over 1 when that is less (then only that fraction is passed: a body
 * on links near 60° leans on its side contacts too, and the load fades out continuously).
 * @param {Int32Array} linkOrder @param {Int32Array} upper @param {Int32Array} lower
 * @param {Float64Array} weight @param {Float64Array} supported @param {Float64Array} supports
 * @param {Float64Array} mass @param {number} nl
 */
function passLoads(linkOrder, upper, lower, weight, supported, supports, mass, nl) {
  for (let k = 0; k < nl; k++) {
    const l = linkOrder[k]
    const up = upper[l]
    const total = supports[up]
    supported[lower[l]] += ((mass[up] + supported[up]) * weight[l]) / (total > 1 ? total : 1)
  }
}

/**
 * Union-find root of body e (entries stamped by gen), with path halving.
 * @param {Int32Array} uf @param {Uint32Array} stamp @param {number} gen @param {number} e
 */
function findRoot(uf, stamp, gen, e) {
  if (stamp[e] !== gen) {
    stamp[e] = gen
    uf[e] = e
    return e
  }
  while (uf[e] !== e) {
    const up = uf[uf[e]]
    uf[e] = up
    e = up
  }
  return e
}

/**
 * Groups the dynamic bodies of manifolds [0, count) that touch each other (through any chain of
 * contacts, at any angle, speculative ones included) and marks the groups that touch a static or
 * kinematic body: those are grounded (see joinedApart).
 * @param {Int32Array} uf @param {Uint32Array} stamp @param {Uint32Array} grounded @param {number} gen
 * @param {Int32Array} bodyA @param {Int32Array} bodyB @param {number} count @param {Float64Array} invMass
 */
function groundContacts(uf, stamp, grounded, gen, bodyA, bodyB, count, invMass) {
  for (let i = 0; i < count; i++) {
    const a = bodyA[i],
      b = bodyB[i]
    const fa = invMass[a] === 0,
      fb = invMass[b] === 0
    if (fa && fb) continue
    if (fa || fb) {
      grounded[findRoot(uf, stamp, gen, fa ? b : a)] = gen
      continue
    }
    const ra = findRoot(uf, stamp, gen, a),
      rb = findRoot(uf, stamp, gen, b)
    if (ra === rb) continue
    uf[rb] = ra
    if (grounded[rb] === gen) grounded[ra] = gen
  }
}

/**
 * Union along the joints between two dynamic bodies (a joint to the world or to a static or
 * kinematic body joins nothing: two ropes hanging from one beam are two groups).
 * @param {Int32Array} uf @param {Uint32Array} stamp @param {number} gen @param {Int32Array} ja
 * @param {Int32Array} jb @param {ArrayLike<number>} ids @param {Float64Array} invMass
 */
function joinGroups(uf, stamp, gen, ja, jb, ids, invMass) {
  for (let i = 0; i < ids.length; i++) {
    const a = ja[ids[i]],
      b = jb[ids[i]]
    if (invMass[a] === 0 || invMass[b] === 0) continue
    const ra = findRoot(uf, stamp, gen, a),
      rb = findRoot(uf, stamp, gen, b)
    if (ra !== rb) uf[rb] = ra
  }
}

/**
 * Whether the support link from `up` down to the dynamic body `lo` must carry no load: the two are
 * joined (through any chain of joints) and `lo` rests on nothing fixed. Mass scaling is shock
 * propagation: `lo` solved as its mass plus the load pushes what rests on it as if heavier, and
 * the ground takes the momentum its real mass would have. When `lo` is a link of the rope or
 * chain `up` hangs from, nothing fixed is under it; only its pins and tethers hold it, and they
 * pull `up` back onto it: the contact pushed a swinging crate off its rope with momentum nothing
 * paid for, and the pins returned it (a 50 kg crate on a 30-link rope released sideways gained
 * 119% of m·g·L; test/rope-swing-energy.test.js). A rope lying on the ground, or a crate resting
 * on a rope it is not tied to (a hammock), keeps the scaling: without it a 50 kg crate sank
 * through a rope on the floor, and a 10 kg crate through a rope bridge.
 * @param {SupportScratch} S @param {number} gen @param {number} up @param {number} lo
 */
function joinedApart(S, gen, up, lo) {
  if (findRoot(S.jf, S.jfStamp, gen, up) !== findRoot(S.jf, S.jfStamp, gen, lo)) return false
  return S.grounded[findRoot(S.uf, S.ufStamp, gen, lo)] !== gen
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
