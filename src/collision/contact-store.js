/**
 * Contact manifolds in typed arrays (structure of arrays), double-buffered so that each step's
 * new manifolds can pick up last step's impulses (warm starting) by body pair + feature id.
 *
 * Manifold i: shapes shapeA[i], shapeB[i] (the kernel's A and B: a body's own shape is the body
 * id, a compound's part its own entity), their bodies bodyA[i], bodyB[i]; unit normal (normalX, normalY) from A to B; up to two
 * points. Point j of manifold i lives at k = 2·i + j. Anchors are world-frame offsets of the
 * contact point from each body's centre of mass (not the part's centre) at the time of
 * detection. Manifolds are keyed by shape pair; the solver, sleep and events use the bodies.
 *
 * Who writes what: detectContacts fills bodies, normal, points, separation, ids, key and copies
 * matched impulses (and marks the matched manifolds of last step's store) and the kept kernel
 * output (reuse*); solveContacts keeps its masses and softness in its own rows
 * (systems/solve-contacts.js) and writes back the accumulated normalImpulse / tangentImpulse,
 * which the next step warm-starts from; emitContactEvents (src/collision/events.js) decides
 * `touching`.
 */

/**
 * @param {number} capacity manifolds
 */
export function createContactStore(capacity) {
  const m = capacity,
    p = 2 * capacity
  return {
    capacity: m,
    count: 0,
    /**
     * Manifolds [0, awakeCount) have an awake body and are solved; [awakeCount, count) are kept
     * between bodies that are all asleep or static (sleeping contacts: carried unchanged from
     * step to step, so falling asleep ends no contact and waking begins none).
     */
    awakeCount: 0,
    key: new Float64Array(m),
    bodyA: new Int32Array(m),
    bodyB: new Int32Array(m),
    shapeA: new Int32Array(m),
    shapeB: new Int32Array(m),
    normalX: new Float64Array(m),
    normalY: new Float64Array(m),
    pointCount: new Uint8Array(m),
    /** 1: A is a circle, 2: B is a circle (a disc's surface point along n does not turn with it) */
    round: new Uint8Array(m),
    /** 1 when the surfaces touch: after the solve, some point took a normal impulse or overlaps */
    touching: new Uint8Array(m),
    /** touching at the end of the previous step (for begin/end events) */
    wasTouching: new Uint8Array(m),
    /** on last step's store: 1 when this step's detection found the pair again */
    matched: new Uint8Array(m),
    /** 1 when either body is Sticky (welded on first touch) */
    flags: new Uint8Array(m),
    /**
     * 1 + the step at which this manifold joined the sleeping ones (kept unchanged from step to
     * step, detectContacts' carrySleepingContacts); 0 for a manifold detected this step. With the
     * pair key it names one sleeping manifold, whose content does not change until it wakes: a
     * slot of the spare buffer holding the same key and stamp already holds it, and is not copied
     * again
     */
    asleepSince: new Float64Array(m),
    /**
     * The contact's id: a serial number (1, 2, …; never reused in a world) given when the pair's
     * manifold first appears and carried with it while detection finds it again step after step,
     * asleep or awake, until it is lost (its end event carries it too). Events name a contact by
     * it; it does not change when the store is swapped, compacted or restored.
     */
    cid: new Float64Array(m),
    friction: new Float64Array(m),
    restitution: new Float64Array(m),
    /** approach speed below which the pair does not bounce, m/s: the smaller of the two bodies' */
    restitutionThreshold: new Float64Array(m),
    /**
     * surface speed, m/s: the tangential velocity of A's surface relative to B's along
     * t = (n_y, −n_x) that friction drives toward, (v_A − v_B)·t → tangentSpeed at each point
     * (the sum of the two shapes' Material.tangentSpeed, or what a preSolve hook set:
     * setContactTangentSpeed, src/contacts.js); 0: friction drives the sliding to rest
     */
    tangentSpeed: new Float64Array(m),
    // Manifold reuse (detectContacts; docs/architecture.md "Manifold reuse"): the kernel's output
    // in the frames of the two shapes, with B's pose in A's frame when the kernel ran. While that
    // relative pose stays within settings.manifoldReuse, the next steps rebuild the manifold from
    // these instead of running the kernel. reuseCount 0: nothing kept (a pair with a disc, or
    // manifold reuse off).
    /** kernel point count (0: no reusable kernel output) */
    reuseCount: new Uint8Array(m),
    /** B's centre in A's frame when the kernel ran, m */
    reuseTx: new Float64Array(m),
    reuseTy: new Float64Array(m),
    /** cos and sin of B's angle relative to A's when the kernel ran */
    reuseC: new Float64Array(m),
    reuseS: new Float64Array(m),
    /** the contact margin the kernel ran with, m */
    reuseMargin: new Float64Array(m),
    /** the normal in A's frame */
    reuseNx: new Float64Array(m),
    reuseNy: new Float64Array(m),
    /**
     * 1 + the step number the kept output was computed at (0: restored from a snapshot that did
     * not record it; −1: nothing kept).
     * With the pair key it names one kernel run, whose output is only ever copied verbatim: a slot
     * of the other buffer holding the same key and stamp already holds the same kept output, and
     * the narrow phase does not copy it again (docs/architecture.md "Manifold reuse")
     */
    reuseStamp: new Float64Array(m),
    // points
    id: new Int32Array(p),
    anchorAx: new Float64Array(p),
    anchorAy: new Float64Array(p),
    anchorBx: new Float64Array(p),
    anchorBy: new Float64Array(p),
    separation: new Float64Array(p),
    normalImpulse: new Float64Array(p),
    tangentImpulse: new Float64Array(p),
    /** largest normal impulse applied in any substep (restitution applies only if > 0) */
    maxNormalImpulse: new Float64Array(p),
    /**
     * normal impulse applied at the point over the whole step, N·s: the sum over the substeps of
     * each substep's impulse (its accumulated normalImpulse after the relax pass: the warm start
     * re-applies the previous substep's, the solve and relax adjust it) plus the restitution
     * pass's; begin events report it (an impact's whole momentum change, bounce included)
     */
    stepImpulse: new Float64Array(p),
    /** relative normal velocity at the start of the step (negative = approaching) */
    relativeVelocity: new Float64Array(p),
    /** the kernel's contact point in A's frame (from A's centre) and in B's frame (from B's), m */
    reuseAx: new Float64Array(p),
    reuseAy: new Float64Array(p),
    reuseBx: new Float64Array(p),
    reuseBy: new Float64Array(p),
    /** the kernel's separation, m */
    reuseSep: new Float64Array(p),
  }
}

/** @typedef {ReturnType<typeof createContactStore>} ContactStore */

/**
 * A store twice as large holding the first `count` manifolds of `s` (growth happens in the
 * detect phase, amortised: capacity doubles).
 * @param {ContactStore} s
 * @param {number} capacity
 * @returns {ContactStore}
 */
export function growContactStore(s, capacity) {
  const t = createContactStore(capacity)
  for (const [k, v] of Object.entries(s)) {
    if (ArrayBuffer.isView(v)) /** @type {any} */ (t)[k].set(/** @type {any} */ (v))
  }
  t.count = s.count
  t.awakeCount = s.awakeCount
  return t
}

/** Per-manifold arrays of a store (index i), by name (copyManifold lists the same fields). */
export const MANIFOLD_FIELDS = Object.freeze(
  /** @type {const} */ ([
    'key',
    'bodyA',
    'bodyB',
    'shapeA',
    'shapeB',
    'normalX',
    'normalY',
    'pointCount',
    'round',
    'touching',
    'wasTouching',
    'matched',
    'flags',
    'asleepSince',
    'cid',
    'friction',
    'restitution',
    'restitutionThreshold',
    'tangentSpeed',
    'reuseCount',
    'reuseTx',
    'reuseTy',
    'reuseC',
    'reuseS',
    'reuseMargin',
    'reuseNx',
    'reuseNy',
    'reuseStamp',
  ]),
)

/** Per-point arrays of a store (index 2·i + j), by name. */
export const POINT_FIELDS = Object.freeze(
  /** @type {const} */ ([
    'id',
    'anchorAx',
    'anchorAy',
    'anchorBx',
    'anchorBy',
    'separation',
    'normalImpulse',
    'tangentImpulse',
    'maxNormalImpulse',
    'stepImpulse',
    'relativeVelocity',
    'reuseAx',
    'reuseAy',
    'reuseBx',
    'reuseBy',
    'reuseSep',
  ]),
)

/**
 * Copy manifold i of `src` (both point slots) to slot j of `dst` (dst may be src).
 * @param {ContactStore} src @param {number} i @param {ContactStore} dst @param {number} j
 */
export function copyManifold(src, i, dst, j) {
  // field by field: a loop over the names (dst[name][j]) is a megamorphic lookup per field and
  // made keeping a sleeping pyramid's 590 manifolds cost ~1 ms a step (measured)
  dst.key[j] = src.key[i]
  dst.bodyA[j] = src.bodyA[i]
  dst.bodyB[j] = src.bodyB[i]
  dst.shapeA[j] = src.shapeA[i]
  dst.shapeB[j] = src.shapeB[i]
  dst.normalX[j] = src.normalX[i]
  dst.normalY[j] = src.normalY[i]
  dst.pointCount[j] = src.pointCount[i]
  dst.round[j] = src.round[i]
  dst.touching[j] = src.touching[i]
  dst.wasTouching[j] = src.wasTouching[i]
  dst.matched[j] = src.matched[i]
  dst.flags[j] = src.flags[i]
  dst.asleepSince[j] = src.asleepSince[i]
  dst.cid[j] = src.cid[i]
  dst.friction[j] = src.friction[i]
  dst.restitution[j] = src.restitution[i]
  dst.restitutionThreshold[j] = src.restitutionThreshold[i]
  dst.tangentSpeed[j] = src.tangentSpeed[i]
  const p = 2 * i,
    q = 2 * j
  dst.id[q] = src.id[p]
  dst.id[q + 1] = src.id[p + 1]
  dst.anchorAx[q] = src.anchorAx[p]
  dst.anchorAx[q + 1] = src.anchorAx[p + 1]
  dst.anchorAy[q] = src.anchorAy[p]
  dst.anchorAy[q + 1] = src.anchorAy[p + 1]
  dst.anchorBx[q] = src.anchorBx[p]
  dst.anchorBx[q + 1] = src.anchorBx[p + 1]
  dst.anchorBy[q] = src.anchorBy[p]
  dst.anchorBy[q + 1] = src.anchorBy[p + 1]
  dst.separation[q] = src.separation[p]
  dst.separation[q + 1] = src.separation[p + 1]
  dst.normalImpulse[q] = src.normalImpulse[p]
  dst.normalImpulse[q + 1] = src.normalImpulse[p + 1]
  dst.tangentImpulse[q] = src.tangentImpulse[p]
  dst.tangentImpulse[q + 1] = src.tangentImpulse[p + 1]
  dst.maxNormalImpulse[q] = src.maxNormalImpulse[p]
  dst.maxNormalImpulse[q + 1] = src.maxNormalImpulse[p + 1]
  dst.stepImpulse[q] = src.stepImpulse[p]
  dst.stepImpulse[q + 1] = src.stepImpulse[p + 1]
  dst.relativeVelocity[q] = src.relativeVelocity[p]
  dst.relativeVelocity[q + 1] = src.relativeVelocity[p + 1]
  copyKept(src, i, dst, j)
}

/**
 * Copy manifold i's kept kernel output (the reuse* fields: manifold reuse, detectContacts) to
 * manifold j of `dst`.
 * @param {ContactStore} src @param {number} i @param {ContactStore} dst @param {number} j
 */
export function copyKept(src, i, dst, j) {
  dst.reuseCount[j] = src.reuseCount[i]
  dst.reuseTx[j] = src.reuseTx[i]
  dst.reuseTy[j] = src.reuseTy[i]
  dst.reuseC[j] = src.reuseC[i]
  dst.reuseS[j] = src.reuseS[i]
  dst.reuseMargin[j] = src.reuseMargin[i]
  dst.reuseNx[j] = src.reuseNx[i]
  dst.reuseNy[j] = src.reuseNy[i]
  dst.reuseStamp[j] = src.reuseStamp[i]
  const p = 2 * i,
    q = 2 * j
  dst.reuseAx[q] = src.reuseAx[p]
  dst.reuseAx[q + 1] = src.reuseAx[p + 1]
  dst.reuseAy[q] = src.reuseAy[p]
  dst.reuseAy[q + 1] = src.reuseAy[p + 1]
  dst.reuseBx[q] = src.reuseBx[p]
  dst.reuseBx[q + 1] = src.reuseBx[p + 1]
  dst.reuseBy[q] = src.reuseBy[p]
  dst.reuseBy[q + 1] = src.reuseBy[p + 1]
  dst.reuseSep[q] = src.reuseSep[p]
  dst.reuseSep[q + 1] = src.reuseSep[p + 1]
}

/**
 * Drop every manifold of body e, keeping the others in order (the store is compacted in place).
 * Calls onTouching(a, b, shapeA, shapeB, contact id) for each dropped manifold that was touching
 * (its end event).
 * @param {ContactStore} s @param {number} e
 * @param {((a: number, b: number, sa: number, sb: number, cid: number) => void) | null} onTouching
 * @returns {number} manifolds dropped
 */
export function removeManifoldsOf(s, e, onTouching) {
  let w = 0
  let awake = s.awakeCount
  const n = s.count
  for (let i = 0; i < n; i++) {
    if (s.bodyA[i] === e || s.bodyB[i] === e) {
      if (onTouching && s.touching[i]) onTouching(s.bodyA[i], s.bodyB[i], s.shapeA[i], s.shapeB[i], s.cid[i])
      if (i < s.awakeCount) awake--
      continue
    }
    if (w !== i) copyManifold(s, i, s, w)
    w++
  }
  s.count = w
  s.awakeCount = awake
  return n - w
}

/**
 * Drop every manifold of shape e (a compound's part being removed), as removeManifoldsOf does for
 * a body.
 * @param {ContactStore} s @param {number} e
 * @param {((a: number, b: number, sa: number, sb: number, cid: number) => void) | null} onTouching
 * @returns {number} manifolds dropped
 */
export function removeManifoldsOfShape(s, e, onTouching) {
  let w = 0
  let awake = s.awakeCount
  const n = s.count
  for (let i = 0; i < n; i++) {
    if (s.shapeA[i] === e || s.shapeB[i] === e) {
      if (onTouching && s.touching[i]) onTouching(s.bodyA[i], s.bodyB[i], s.shapeA[i], s.shapeB[i], s.cid[i])
      if (i < s.awakeCount) awake--
      continue
    }
    if (w !== i) copyManifold(s, i, s, w)
    w++
  }
  s.count = w
  s.awakeCount = awake
  return n - w
}

/**
 * Pair key for shapes (or bodies) a, b (order matters: a is the kernel's shape A): a·capacity + b. Below
 * capacity 46341 it fits a small integer, which a Map stores without allocating; above, it is
 * still exact in a double.
 * @param {number} a
 * @param {number} b
 * @param {number} capacity the world's entity capacity
 * @returns {number}
 */
export function pairKey(a, b, capacity) {
  return a * capacity + b
}
