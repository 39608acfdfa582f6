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
 * Cost O(c + b log b) for c manifolds over b bodies; every array is preallocated (createSupport).
 */

/**
 * @param {number} capacity entity ids
 * @returns {SupportScratch}
 */
export function createSupport(capacity) {
  const height = new Float64Array(capacity)
  return {
    supported: new Float64Array(capacity),
    height,
    rank: new Int32Array(capacity),
    supports: new Int32Array(capacity),
    stamp: new Uint32Array(capacity),
    gen: 0,
    bodies: new Int32Array(capacity),
    links: new Float64Array(1024),
    upper: new Int32Array(1024),
    lower: new Int32Array(1024),
    /** sort by height along gravity, ties by id (deterministic) */
    byHeight: (/** @type {number} */ p, /** @type {number} */ q) => height[p] - height[q] || p - q,
  }
}

/**
 * @typedef {object} SupportScratch
 * @property {Float64Array} supported  kg resting on body e (valid for the bodies of this step's contacts)
 * @property {Float64Array} height     position along gravity, m (larger = lower)
 * @property {Int32Array} rank         order from the top
 * @property {Int32Array} supports     how many support links hold e up
 * @property {Uint32Array} stamp       e was seen in generation `gen`
 * @property {number} gen
 * @property {Int32Array} bodies       the bodies of this step's contacts
 * @property {Float64Array} links      sort keys: rank of the upper body · 2^24 + link index
 * @property {Int32Array} upper        support links
 * @property {Int32Array} lower
 * @property {(p: number, q: number) => number} byHeight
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
 * @returns {SupportScratch} S, with links grown if needed
 */
export function computeSupport(S, C, count, px, py, mass, invMass, ux, uy) {
  const gen = (S.gen = (S.gen + 1) >>> 0 || 1)
  const { supported, height, supports, stamp, bodies, rank } = S
  let nb = 0
  for (let i = 0; i < count; i++) {
    for (let side = 0; side < 2; side++) {
      const e = side === 0 ? C.bodyA[i] : C.bodyB[i]
      if (stamp[e] === gen) continue
      stamp[e] = gen
      supported[e] = 0
      supports[e] = 0
      if (invMass[e] === 0) continue
      height[e] = px[e] * ux + py[e] * uy
      bodies[nb++] = e
    }
  }
  if (nb === 0) return S
  const order = bodies.subarray(0, nb).sort(S.byHeight)
  for (let r = 0; r < nb; r++) rank[order[r]] = r
  if (S.links.length < count) {
    S.links = new Float64Array(2 * C.capacity)
    S.upper = new Int32Array(2 * C.capacity)
    S.lower = new Int32Array(2 * C.capacity)
  }
  const { links, upper, lower } = S
  let nl = 0
  for (let i = 0; i < count; i++) {
    const cg = C.normalX[i] * ux + C.normalY[i] * uy
    if (cg > -0.5 && cg < 0.5) continue
    // the normal points from A to B: along gravity means B is below A
    const up = cg > 0 ? C.bodyA[i] : C.bodyB[i]
    const lo = cg > 0 ? C.bodyB[i] : C.bodyA[i]
    if (invMass[up] === 0) continue
    if (invMass[lo] !== 0 && rank[lo] <= rank[up]) continue // not below it after all
    supports[up]++
    if (invMass[lo] === 0) continue
    upper[nl] = up
    lower[nl] = lo
    links[nl] = rank[up] * 16777216 + nl
    nl++
  }
  // links in order of their upper body's rank: a body's load is complete before it is passed on
  const sorted = links.subarray(0, nl).sort()
  for (let k = 0; k < nl; k++) {
    const l = sorted[k] % 16777216
    const up = upper[l]
    supported[lower[l]] += (mass[up] + supported[up]) / supports[up]
  }
  return S
}
