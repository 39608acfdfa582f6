/**
 * Contact and sensor events: the one module that writes world.events.
 *
 * Four lists, rewritten every step (read them after step() returns; no callbacks run inside
 * the solver):
 * Every event carries `contact`, the contact's id (ContactStore.cid: the same in a touch's begin
 * and end, never reused; 0 for sensor events).
 *   begin       a pair started touching: a, b (the manifold's bodies), its unit normal nx, ny
 *               (from a to b, as detected this step), manifold index into world.contacts (−1
 *               once a removal dropped that manifold; a removal that compacts the store
 *               moves the indices of this step's events with it), impulse (N·s, summed over the points: the normal
 *               impulse applied over the whole step, every substep's and the restitution
 *               pass's, i.e. the impact's momentum change: m·(1 + e)·v for a ball of mass m
 *               hitting a wall at v with restitution e) and speed (approach speed at the start
 *               of the step, m/s)
 *   end         a pair stopped touching (or one of its bodies was removed: then it is raised in
 *               the first step after removeBody, naming the removed id)
 *   sensorBegin a body started overlapping a sensor: a = the sensor's body, b = the other body
 *   sensorEnd   it stopped overlapping (or either was removed, as for end)
 * Every event also names the two shapes, shapeA and shapeB (of a and b): for a body with its own
 * shape the body id itself, for a compound body (src/compound.js) the part that touched; a and b
 * are always bodies. Two parts of one compound touching one body raise one event each.
 * Sensor events are pushed by detection (sensorOverlap / sensorEnds, called by detectContacts);
 * contact events by emitContactEvents after the solve, because "touching" is decided there (a
 * speculative contact that took an impulse touched this step).
 */
/** @typedef {'begin' | 'end' | 'sensorBegin' | 'sensorEnd'} EventKind */

/**
 * An empty event list of capacity n.
 * @param {number} n
 */
export function eventList(n) {
  return {
    count: 0,
    a: new Int32Array(n),
    b: new Int32Array(n),
    manifold: new Int32Array(n),
    contact: new Float64Array(n),
    nx: new Float64Array(n),
    ny: new Float64Array(n),
    impulse: new Float64Array(n),
    speed: new Float64Array(n),
    shapeA: new Int32Array(n),
    shapeB: new Int32Array(n),
  }
}

/** @typedef {ReturnType<typeof eventList>} EventList */

/**
 * @param {number} n initial capacity of each list (lists double when a step has more events)
 * @returns {Events}
 */
export function createEvents(n) {
  return {
    begin: eventList(n),
    end: eventList(n),
    sensorBegin: eventList(n),
    sensorEnd: eventList(n),
    jointBreak: jointBreakList(n),
  }
}

/**
 * @typedef {{ begin: EventList, end: EventList, sensorBegin: EventList, sensorEnd: EventList,
 *   jointBreak: JointBreakList }} Events
 */

/**
 * The joints that broke in the last step (src/solver/joint-break.js writes it after the
 * substeps; the same list is rewritten every step the joint solver runs): joint (its id, already
 * removed when step() returns), a, b (its bodies, 0 for the world), force (N) and torque (N·m),
 * the magnitudes of the reaction (jointForce) that passed its breakForce or breakTorque.
 * @param {number} n capacity
 */
export function jointBreakList(n) {
  return {
    count: 0,
    joint: new Int32Array(n),
    a: new Int32Array(n),
    b: new Int32Array(n),
    force: new Float64Array(n),
    torque: new Float64Array(n),
  }
}

/** @typedef {ReturnType<typeof jointBreakList>} JointBreakList */

/** The jointBreak list's arrays (snapshots). */
export const JOINT_BREAK_FIELDS = /** @type {const} */ (['joint', 'a', 'b', 'force', 'torque'])

/**
 * Append a jointBreak event, doubling the list when full.
 * @param {Events} ev @param {number} joint @param {number} a @param {number} b
 * @param {number} force N @param {number} torque N·m
 */
export function pushJointBreak(ev, joint, a, b, force, torque) {
  let l = ev.jointBreak
  if (l.count === l.joint.length) {
    const bigger = jointBreakList(2 * l.joint.length)
    for (const f of JOINT_BREAK_FIELDS) /** @type {any} */ (bigger[f]).set(l[f])
    bigger.count = l.count
    l = ev.jointBreak = bigger
  }
  const k = l.count++
  l.joint[k] = joint
  l.a[k] = a
  l.b[k] = b
  l.force[k] = force
  l.torque[k] = torque
}

/**
 * Sensor overlap bookkeeping kept between steps: pair key → last step seen overlapping, and
 * pair key → [sensor, other].
 * @returns {SensorState}
 */
export function createSensorState() {
  return { touching: new Map(), pairs: new Map() }
}

/** @typedef {{ touching: Map<number, number>, pairs: Map<number, [number, number]> }} SensorState */

/** Empty every list (start of detection). @param {Events} ev */
export function clearEvents(ev) {
  ev.begin.count = 0
  ev.end.count = 0
  ev.sensorBegin.count = 0
  ev.sensorEnd.count = 0
}

/**
 * Append an event, doubling the list when full (rare: only when more events happen in one step
 * than ever before).
 * @param {Events} ev @param {EventKind} kind
 * @param {number} a @param {number} b @param {number} i manifold index (−1 if none)
 * @param {number} [sa] shape of a (default a: a body with its own shape) @param {number} [sb]
 * @param {number} [cid] the contact's id (ContactStore.cid; 0 for sensor events)
 * @returns {number} the event's index in its list
 */
export function pushEvent(ev, kind, a, b, i, sa = a, sb = b, cid = 0) {
  let l = ev[kind]
  if (l.count === l.a.length) {
    const bigger = eventList(l.a.length * 2)
    for (const f of EVENT_FIELDS) /** @type {any} */ (bigger[f]).set(l[f])
    bigger.count = l.count
    l = ev[kind] = bigger
  }
  const k = l.count++
  l.a[k] = a
  l.b[k] = b
  l.manifold[k] = i
  l.contact[k] = cid
  l.nx[k] = 0
  l.ny[k] = 0
  l.impulse[k] = 0
  l.speed[k] = 0
  l.shapeA[k] = sa
  l.shapeB[k] = sb
  return k
}

/**
 * A removal is about to drop the manifolds of entity e (a body, or with `byShape` a shape) from
 * store C, compacting it in order (removeManifoldsOf): move this step's begin events' manifold
 * indices with it, −1 for the dropped ones, so an event never names another pair's manifold.
 * Begin events are raised in store order (emitChanges walks it upwards), so their indices rise
 * through the list (−1s aside) and one merge walk over the store and the list does it.
 * @param {Events} ev @param {import('./contact-store.js').ContactStore} C @param {number} e
 * @param {boolean} byShape
 */
export function remapBeginManifolds(ev, C, e, byShape) {
  const l = ev.begin
  const n = l.count
  if (n === 0) return
  const A = byShape ? C.shapeA : C.bodyA,
    B = byShape ? C.shapeB : C.bodyB
  const m = l.manifold
  let k = 0,
    dropped = 0
  for (let i = 0; i < C.count && k < n; i++) {
    while (k < n && m[k] < i) k++
    const gone = A[i] === e || B[i] === e
    while (k < n && m[k] === i) {
      m[k] = gone ? -1 : i - dropped
      k++
    }
    if (gone) dropped++
  }
}

/** Every per-event array of an EventList (snapshots and the lists' own compaction walk them). */
export const EVENT_FIELDS = /** @type {const} */ ([
  'a',
  'b',
  'manifold',
  'contact',
  'nx',
  'ny',
  'impulse',
  'speed',
  'shapeA',
  'shapeB',
])

/**
 * Drop the `kind` events that name body e from list l (in order), appending each dropped event's
 * shape pair to `pairs` (src/structure.js: a body removed at the end of its step leaves no trace
 * in that step's events).
 * @param {EventList} l @param {number} e @param {number[]} pairs flat [shapeA, shapeB, ...]
 */
function dropNaming(l, e, pairs) {
  let w = 0
  for (let k = 0; k < l.count; k++) {
    if (l.a[k] === e || l.b[k] === e) {
      pairs.push(l.shapeA[k], l.shapeB[k])
      continue
    }
    if (w !== k) for (const f of EVENT_FIELDS) l[f][w] = l[f][k]
    w++
  }
  l.count = w
}

/**
 * Body e is removed at the end of the step its removal was asked in: drop this step's begin and
 * sensorBegin events that name it. Returns the dropped pairs (flat shape pairs, begin pairs
 * then, after a −1, sensorBegin pairs) for cancelPendingEnds.
 * @param {Events} ev @param {number} e
 * @returns {number[]}
 */
export function dropStepEventsOf(ev, e) {
  /** @type {number[]} */
  const pairs = []
  dropNaming(ev.begin, e, pairs)
  pairs.push(-1)
  dropNaming(ev.sensorBegin, e, pairs)
  return pairs
}

/**
 * Cancel the pending end / sensorEnd events of the pairs whose begin was dropped by
 * dropStepEventsOf: a touch that began and ended by removal within one step is not reported.
 * @param {Events} pending @param {number[]} pairs
 */
export function cancelPendingEnds(pending, pairs) {
  const split = pairs.indexOf(-1)
  cancelPairs(pending.end, pairs, 0, split)
  cancelPairs(pending.sensorEnd, pairs, split + 1, pairs.length)
}

/**
 * @param {EventList} l @param {number[]} pairs @param {number} from @param {number} to
 */
function cancelPairs(l, pairs, from, to) {
  if (from >= to) return
  let w = 0
  for (let k = 0; k < l.count; k++) {
    const sa = l.shapeA[k],
      sb = l.shapeB[k]
    let began = false
    for (let p = from; p < to && !began; p += 2)
      began = (pairs[p] === sa && pairs[p + 1] === sb) || (pairs[p] === sb && pairs[p + 1] === sa)
    if (began) continue
    if (w !== k) for (const f of EVENT_FIELDS) l[f][w] = l[f][k]
    w++
  }
  l.count = w
}

const REMOVAL_KINDS = /** @type {const} */ (['end', 'sensorEnd'])

/**
 * Move the end / sensorEnd events recorded when bodies were removed (world.pendingEvents) into
 * this step's lists (detection calls it right after clearing them).
 * @param {Events} ev @param {Events} pending
 */
export function flushPendingEvents(ev, pending) {
  if (pending.end.count === 0 && pending.sensorEnd.count === 0) return
  for (const kind of REMOVAL_KINDS) {
    const l = pending[kind]
    for (let k = 0; k < l.count; k++)
      pushEvent(ev, kind, l.a[k], l.b[k], -1, l.shapeA[k], l.shapeB[k], l.contact[k])
    l.count = 0
  }
}

/**
 * Forget every sensor overlap of body e (it is being removed): each live one ends, recorded in
 * `pending` (raised with the next step's events, naming e). Pairs hold shapes; `owner` maps a
 * shape to its body (Shape.body), so a compound's parts go with it.
 * @param {SensorState} st @param {Events} pending @param {number} e @param {Int32Array} owner
 */
export function dropSensorPairs(st, pending, e, owner) {
  if (st.pairs.size === 0) return
  for (const [key, pair] of st.pairs) {
    const a = owner[pair[0]],
      b = owner[pair[1]]
    if (a !== e && b !== e) continue
    st.pairs.delete(key)
    st.touching.delete(key)
    pushEvent(pending, 'sensorEnd', a, b, -1, pair[0], pair[1])
  }
}

/**
 * Forget every sensor overlap of shape e (a compound's part being removed): each ends, recorded
 * in `pending` as dropSensorPairs does for a body.
 * @param {SensorState} st @param {Events} pending @param {number} e @param {Int32Array} owner
 */
export function dropSensorPairsOfShape(st, pending, e, owner) {
  if (st.pairs.size === 0) return
  for (const [key, pair] of st.pairs) {
    if (pair[0] !== e && pair[1] !== e) continue
    st.pairs.delete(key)
    st.touching.delete(key)
    pushEvent(pending, 'sensorEnd', owner[pair[0]], owner[pair[1]], -1, pair[0], pair[1])
  }
}

/**
 * A sensor pair overlaps this step: sensorBegin if it did not before.
 * @param {SensorState} st @param {Events} ev @param {number} key @param {number} sensor the
 * sensor shape @param {number} other the other shape @param {number} stepNo
 * @param {Int32Array} owner shape → body (Shape.body)
 */
export function sensorOverlap(st, ev, key, sensor, other, stepNo, owner) {
  if (!st.touching.has(key)) {
    pushEvent(ev, 'sensorBegin', owner[sensor], owner[other], -1, sensor, other)
    st.pairs.set(key, [sensor, other])
  }
  st.touching.set(key, stepNo)
}

/**
 * Sensor pairs not seen overlapping this step end, except pairs whose bodies are all asleep or
 * static (motion class 0 or 3 in `cls`, detectContacts' classes): the broad phase does not test
 * those, and a body that falls asleep inside a sensor is still inside it.
 * @param {SensorState} st @param {Events} ev @param {number} stepNo @param {Uint8Array} cls
 * @param {Int32Array} owner shape → body (Shape.body)
 */
export function sensorEnds(st, ev, stepNo, cls, owner) {
  if (st.touching.size === 0) return
  for (const [key, last] of st.touching) {
    if (last === stepNo) continue
    const pair = /** @type {[number, number]} */ (st.pairs.get(key))
    const c0 = cls[pair[0]],
      c1 = cls[pair[1]]
    if ((c0 === 0 || c0 === 3) && (c1 === 0 || c1 === 3)) {
      st.touching.set(key, stepNo)
      continue
    }
    st.touching.delete(key)
    st.pairs.delete(key)
    pushEvent(ev, 'sensorEnd', owner[pair[0]], owner[pair[1]], -1, pair[0], pair[1])
  }
}

/**
 * After the solve: pairs that touched last step and were not detected again end; every current
 * manifold touches if a point took a normal impulse or the shapes overlapped at detection, and
 * a change from last step raises begin (with impulse and approach speed) or end. A Sticky pair's
 * first touch calls the pipeline's stickyTouch hooks.
 * @param {import('../world.js').PhysicsWorld} world
 */
export function emitContactEvents(world) {
  const C = world.contacts
  const P = world.contactsPrev
  const ev = world.events
  if (!C || !P || !ev) return
  // each loop alone in its function (docs/architecture.md, "Hot loops")
  emitEnded(P, ev, P.count)
  // the awake manifolds only: a sleeping one is carried unchanged (touching as it was, no impulse
  // this step), so it can raise no event, and a fully asleep world walks none of them
  emitChanges(world, C, ev, world.pipeline ? world.pipeline.hooks.stickyTouch : [], C.awakeCount)
}

/**
 * End events of last step's touching manifolds that were not detected again.
 * @param {import('./contact-store.js').ContactStore} P @param {Events} ev @param {number} n
 */
function emitEnded(P, ev, n) {
  for (let i = 0; i < n; i++) {
    if (!P.matched[i] && P.touching[i])
      pushEvent(ev, 'end', P.bodyA[i], P.bodyB[i], -1, P.shapeA[i], P.shapeB[i], P.cid[i])
  }
}

/**
 * A touch began between a sleeping body and an awake or kinematic one: the sleeper was struck
 * (the solve pushed it, or they overlap), so its island wakes now, with the velocity the solve
 * gave it. Detection wakes what an awake body can reach before the solve; this catches the rest
 * (a speculative contact that acted on a body detection judged out of reach), so no sleeping
 * body is left moving or touching an awake one. Only begin events come here.
 * @param {import('../world.js').PhysicsWorld} world @param {number} a @param {number} b
 */
function wakeStruck(world, a, b) {
  const q = world.q
  const sa = q.sleeping.has(a),
    sb = q.sleeping.has(b)
  if (sa === sb) return
  const sleeper = sa ? a : b,
    other = sa ? b : a
  if (!q.awake.has(other) && !q.kinematic.has(other)) return
  const wake = world.pipeline ? world.pipeline.hooks.wake : []
  for (let h = 0; h < wake.length; h++) wake[h](world, sleeper)
}

/**
 * This step's touching state of manifolds [0, n), with begin and end events where it changed.
 * @param {import('../world.js').PhysicsWorld} world @param {import('./contact-store.js').ContactStore} C
 * @param {Events} ev @param {ReadonlyArray<(world: import('../world.js').PhysicsWorld, a: number, b: number, i: number) => void>} sticky
 * @param {number} n
 */
function emitChanges(world, C, ev, sticky, n) {
  for (let i = 0; i < n; i++) {
    const pc = C.pointCount[i]
    // an impulse was needed at some substep (impulses are ≥ 0), or the shapes overlap
    const pushed = C.maxNormalImpulse[2 * i] > 0 || (pc === 2 && C.maxNormalImpulse[2 * i + 1] > 0)
    const touching = pushed || C.touching[i] === 1 ? 1 : 0
    C.touching[i] = touching
    const was = C.wasTouching[i]
    if (touching && !was) {
      // the whole step's impulse, not the largest substep's (that reported 20 N·s for a 30 N·s
      // momentum change at e = 0.5: the bounce, and an approach stopped over two substeps, were
      // missing); read only for a begin event
      let imp = 0
      let speed = 0
      for (let j = 0; j < pc; j++) {
        imp += C.stepImpulse[2 * i + j]
        speed = Math.max(speed, -C.relativeVelocity[2 * i + j])
      }
      const k = pushEvent(ev, 'begin', C.bodyA[i], C.bodyB[i], i, C.shapeA[i], C.shapeB[i], C.cid[i])
      const bl = ev.begin
      bl.impulse[k] = imp
      bl.speed[k] = speed
      // the event keeps its own copy of the normal: it stays what the step made whatever is
      // removed (and the store compacted) while a game reads the events
      bl.nx[k] = C.normalX[i]
      bl.ny[k] = C.normalY[i]
      if (C.flags[i] === 1)
        for (let h = 0; h < sticky.length; h++) sticky[h](world, C.bodyA[i], C.bodyB[i], i)
      wakeStruck(world, C.bodyA[i], C.bodyB[i])
    } else if (!touching && was) {
      pushEvent(ev, 'end', C.bodyA[i], C.bodyB[i], -1, C.shapeA[i], C.shapeB[i], C.cid[i])
    }
  }
}
