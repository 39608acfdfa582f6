/**
 * Contact manifolds in typed arrays (structure of arrays), double-buffered so that each step's
 * new manifolds can pick up last step's impulses (warm starting) by body pair + feature id.
 *
 * Manifold i: bodies bodyA[i], bodyB[i]; unit normal (normalX, normalY) from A to B; up to two
 * points. Point j of manifold i lives at k = 2·i + j. Anchors are world-frame offsets of the
 * contact point from each body's centre of mass at the time of detection.
 *
 * Who writes what: detectContacts fills bodies, normal, points, separation, ids, key and copies
 * matched impulses (and marks the matched manifolds of last step's store); solveContacts fills
 * the solver fields (masses, softness) and accumulates normalImpulse / tangentImpulse, which the
 * next step warm-starts from; emitContactEvents (src/collision/events.js) decides `touching`.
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
    friction: new Float64Array(m),
    restitution: new Float64Array(m),
    /** contact stiffness used last step, Hz (load-aware; 0 = new contact) */
    hertz: new Float64Array(m),
    /** soft-constraint coefficients for this manifold (static pairs are twice as stiff) */
    biasRate: new Float64Array(m),
    massScale: new Float64Array(m),
    impulseScale: new Float64Array(m),
    invMassA: new Float64Array(m),
    invMassB: new Float64Array(m),
    invIA: new Float64Array(m),
    invIB: new Float64Array(m),
    // points
    id: new Int32Array(p),
    anchorAx: new Float64Array(p),
    anchorAy: new Float64Array(p),
    anchorBx: new Float64Array(p),
    anchorBy: new Float64Array(p),
    separation: new Float64Array(p),
    adjustedSeparation: new Float64Array(p),
    normalMass: new Float64Array(p),
    tangentMass: new Float64Array(p),
    normalImpulse: new Float64Array(p),
    tangentImpulse: new Float64Array(p),
    /** largest normal impulse applied in any substep (restitution applies only if > 0) */
    maxNormalImpulse: new Float64Array(p),
    /** relative normal velocity at the start of the step (negative = approaching) */
    relativeVelocity: new Float64Array(p),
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

/** Per-manifold arrays of a store (index i), by name. */
export const MANIFOLD_FIELDS = Object.freeze(
  /** @type {const} */ ([
    'key',
    'bodyA',
    'bodyB',
    'normalX',
    'normalY',
    'pointCount',
    'round',
    'touching',
    'wasTouching',
    'matched',
    'flags',
    'friction',
    'restitution',
    'hertz',
    'biasRate',
    'massScale',
    'impulseScale',
    'invMassA',
    'invMassB',
    'invIA',
    'invIB',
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
    'adjustedSeparation',
    'normalMass',
    'tangentMass',
    'normalImpulse',
    'tangentImpulse',
    'maxNormalImpulse',
    'relativeVelocity',
  ]),
)

/**
 * Copy manifold i of `src` (both point slots) to slot j of `dst` (dst may be src).
 * @param {ContactStore} src @param {number} i @param {ContactStore} dst @param {number} j
 */
export function copyManifold(src, i, dst, j) {
  for (let f = 0; f < MANIFOLD_FIELDS.length; f++) {
    const k = MANIFOLD_FIELDS[f]
    dst[k][j] = src[k][i]
  }
  for (let f = 0; f < POINT_FIELDS.length; f++) {
    const k = POINT_FIELDS[f]
    dst[k][2 * j] = src[k][2 * i]
    dst[k][2 * j + 1] = src[k][2 * i + 1]
  }
}

/**
 * Drop every manifold of body e, keeping the others in order (the store is compacted in place).
 * Calls onTouching(a, b) for each dropped manifold that was touching (its end event).
 * @param {ContactStore} s @param {number} e
 * @param {((a: number, b: number) => void) | null} onTouching
 * @returns {number} manifolds dropped
 */
export function removeManifoldsOf(s, e, onTouching) {
  let w = 0
  let awake = s.awakeCount
  const n = s.count
  for (let i = 0; i < n; i++) {
    if (s.bodyA[i] === e || s.bodyB[i] === e) {
      if (onTouching && s.touching[i]) onTouching(s.bodyA[i], s.bodyB[i])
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
 * Pair key for bodies a, b (order matters: a is the kernel's shape A): a·capacity + b. Below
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
