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
    /** contact stiffness used this step, Hz (contactHertz, doubled against static bodies) */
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
  return t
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
