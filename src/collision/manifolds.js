/**
 * The narrow phase over the broad phase's candidate pairs (docs/architecture.md, "The step",
 * "Manifold reuse"): last step's manifolds indexed, each pair's filters, its kernel run (or its
 * kept output rebuilt), this step's manifolds written with last step's impulses carried by
 * feature id, sensor overlaps, the wake of sleeping bodies an awake one may reach, and the
 * sleeping contacts carried along. The kernels' dispatch is src/collision/narrowphase.js.
 */
import { SHAPE_CIRCLE } from '../../components/shape.js'
import { wakeBody } from '../body.js'
import { copyKept, copyManifold, createContactStore, growContactStore, pairKey } from './contact-store.js'
import { clearEvents, flushPendingEvents, sensorOverlap } from './events.js'
import { circleCircle, collidePair, collideShapes } from './narrowphase.js'
import { pairTableGet, pairTableSet, resetPairTable } from './pair-table.js'
import {
  K_FAR,
  K_MARGIN,
  M_COUNT,
  M_NX,
  M_NY,
  M_POINT_STRIDE,
  M_POINTS,
  P_AAX,
  P_AAY,
  P_ABX,
  P_ABY,
  P_ID,
  P_SEP,
} from '../collide/manifold.js'
import { AWAKE, F_BULLET, F_SENSOR, F_STICKY, SLEEPING, STATIC } from './broadphase.js'
import { MEET_TOLERANCE, speculativeContact } from './speculative.js'
import {
  clearContactEdit,
  EDIT_ACTIVE,
  EDIT_FRICTION,
  EDIT_FRICTION_VALUE,
  EDIT_MASK,
  EDIT_RESTITUTION,
  EDIT_RESTITUTION_VALUE,
  EDIT_TANGENT_SPEED,
  EDIT_TANGENT_SPEED_VALUE,
} from './contact-edit.js'

/** @typedef {import('./broadphase.js').BroadPhase} BroadPhase */

/**
 * 4. Take the spare contact buffer for this step; clear the event lists. Last step's manifolds
 * are found by pair key (prevIndex; their `matched` flags are set by the narrow phase).
 * @param {import('../world.js').PhysicsWorld} world @param {BroadPhase} bp
 * @returns {import('./contact-store.js').ContactStore}
 */
export function matchPrevious(world, bp) {
  const prev = /** @type {import('./contact-store.js').ContactStore} */ (world.contacts)
  let cur = /** @type {import('./contact-store.js').ContactStore} */ (world.contactsPrev)
  if (cur.capacity < prev.capacity) cur = createContactStore(prev.capacity)
  bp.tableFilled = false // filled on the narrow phase's first miss (prevIndex)
  prev.matched.fill(0, 0, prev.count)
  const ev = /** @type {import('./events.js').Events} */ (world.events)
  clearEvents(ev)
  flushPendingEvents(ev, world.pendingEvents) // ends of pairs whose body was removed
  return cur
}

/**
 * Index last step's manifolds by pair key (bp.table), on the narrow phase's first miss of a step
 * (a settled scene, whose manifolds come in last step's order, never needs it).
 * @param {BroadPhase} bp
 * @param {import('./contact-store.js').ContactStore} prev
 */
function fillPrevTable(bp, prev) {
  const table = (bp.table = resetPairTable(bp.table, prev.count))
  indexKeys(table, prev.key, prev.count)
  bp.tableFilled = true
}

/**
 * fillPrevTable's loop, alone in its function (docs/architecture.md, "Hot loops").
 * @param {import('./pair-table.js').PairTable} table @param {Float64Array} keys @param {number} n
 */
function indexKeys(table, keys, n) {
  for (let i = 0; i < n; i++) pairTableSet(table, keys[i], i)
}

/**
 * 5. Narrow phase over the candidate pairs: filters, kernels, manifolds with warm-start
 * impulses, sensor overlaps, waking.
 * @param {import('../world.js').PhysicsWorld} world @param {BroadPhase} bp
 * @param {import('./contact-store.js').ContactStore} cur
 * @returns {import('./contact-store.js').ContactStore} the filled store (a larger one
 *   when this step has more manifolds than the buffer held)
 */
export function narrowPhase(world, bp, cur) {
  const c = world.components
  const S = world.settings
  const cap = S.capacity
  const px = c.Position.x,
    py = c.Position.y
  const vx = c.Velocity.x,
    vy = c.Velocity.y,
    w = c.AngularVelocity.value
  const type = c.Shape.type,
    bound = c.Shape.boundRadius
  const owner = c.Shape.body
  const layer = c.CollisionFilter.layer,
    mask = c.CollisionFilter.mask,
    group = c.CollisionFilter.group
  const fr = c.Material.friction,
    rest = c.Material.restitution,
    rthr = c.Material.restitutionThreshold,
    tsp = c.Material.tangentSpeed
  // what this step's preSolve hooks changed of the contact (setContactFriction, …; src/contacts.js)
  const edit = world.contactEdit
  const { cls, flags, ext } = bp
  const narrow = bp.narrow
  // the vertex pool may have been replaced by a larger one at spawn time
  narrow.verts = world.shapes.verts
  narrow.norms = world.shapes.norms
  const prev = /** @type {import('./contact-store.js').ContactStore} */ (world.contacts)
  const ev = /** @type {import('./events.js').Events} */ (world.events)
  const noCollide = world.noCollide
  const hasNoCollide = noCollide.size > 0
  const frMix = S.frictionMixing,
    reMix = S.restitutionMixing
  const out = bp.manifold
  const pairs = bp.pairs
  const np = bp.pairCount
  const stepNo = world.stepCount
  const preSolve = world.pipeline ? world.pipeline.hooks.preSolve : NO_HOOKS
  const cosA = bp.cos,
    sinA = bp.sin
  const T = bp.reusePose
  const slots = bp.pairSlot,
    memo = bp.allMemo
  // a "no manifold" memo from last step holds while the store is the one it was written for
  const memoOk = bp.memoStore === prev && bp.memoCount === prev.count
  const serial = bp.contactSerial
  bp.woke = 0
  // a preSolve hook may wake bodies too (a teleport, an impulse): counted by the sleeping set's size
  bp.sleepingAtStart = world.q.sleeping.dense.length
  bp.reused = 0
  let count = 0
  let guess = 0
  for (let p = 0; p < np; p++) {
    // settings that are doubles are read in the loop: read before it, in code that runs once a
    // step (and, when no pair is left, never reaches the loop that gets it compiled), the
    // interpreter boxes them (docs/architecture.md, "Hot loops")
    const spec = S.speculativeDistance,
      reuse = S.manifoldReuse
    const meetTol = MEET_TOLERANCE * S.linearSlop
    let a = pairs[2 * p],
      b = pairs[2 * p + 1]
    // this pair's memo (allMemo): read, then restarted for this step (no manifold until one is made)
    const slot = slots[p]
    let memoIndex = -1,
      memoNone = false
    if (slot >= 0) {
      memoIndex = memo[2 * slot]
      memoNone = memoOk && memoIndex < 0 && memo[2 * slot + 1] === stepNo - 1
      memo[2 * slot] = -1
      memo[2 * slot + 1] = stepNo
    }
    // shapes of one body never collide (a compound's parts; a and b are shapes, ba and bb bodies)
    let ba = owner[a],
      bb = owner[b]
    if (ba === bb) continue
    // filters: layers/masks, then groups (shared positive group always collides, negative never)
    const ga = group[a]
    if (ga !== 0 && ga === group[b]) {
      if (ga < 0) continue
    } else if ((layer[a] & mask[b]) === 0 || (layer[b] & mask[a]) === 0) continue
    // canonical order: the kernel's shape A has the higher type (capsule > polygon > circle),
    // ties by id, so a pair keeps its key and its normal direction from step to step
    if (type[a] < type[b] || (type[a] === type[b] && a > b)) {
      const t = a
      a = b
      b = t
      const tb = ba
      ba = bb
      bb = tb
    }
    // manifolds are keyed by shape pair; joints' no-collide pairs name bodies
    const key = pairKey(a, b, cap)
    if (hasNoCollide && noCollide.has(ba === a && bb === b ? key : pairKey(ba, bb, cap))) continue
    const ca = cls[a],
      cb = cls[b]
    const fa = flags[a],
      fb = flags[b]
    // sensors sweep the whole motion too: a sensor pair makes no contact, so it costs no ghosts
    const fullSweep = ca < AWAKE || cb < AWAKE || ((fa | fb) & (F_BULLET | F_SENSOR)) !== 0 || bp.sweepAll
    let motion = ext[a] + ext[b]
    if (!fullSweep) motion = Math.min(motion, 0.5 * Math.min(bound[a], bound[b]))
    else if (bp.wallSweep > 0 && (ca < AWAKE || cb < AWAKE)) motion = Math.max(motion, bp.wallSweep)
    const margin = spec + motion
    narrow.block[K_MARGIN] = margin // the kernels (and sweptOverlap) read it there
    narrow.block[K_FAR] = spec // a chain segment's far gap (src/collide/chain.js)
    // last step's manifold of this pair: the memo's, if it is this pair's; none if the memo says
    // so; else (the broad phase keeps its list, so the pairs come in last step's order) the one
    // after the last found, and only then the key table
    let pi = memoIndex >= 0 && memoIndex < prev.count ? memoIndex : guess
    if (memoNone) pi = -1
    else if (!(pi < prev.count && prev.shapeA[pi] === a && prev.shapeB[pi] === b)) {
      if (!bp.tableFilled) fillPrevTable(bp, prev)
      pi = pairTableGet(bp.table, key)
    }
    if (pi >= 0) guess = pi + 1
    // Manifold reuse (docs/architecture.md): a pair without a disc keeps its kernel output in
    // the shapes' frames; while B's pose in A's frame stays within `reuse` of the pose the kernel
    // ran at, the manifold is rebuilt from it (the separations corrected for the small motion)
    const cacheable = reuse > 0 && type[b] !== SHAPE_CIRCLE
    let pc = -1
    if (cacheable) pc = rebuildKept(prev, pi, a, b, S, narrow.block, px, py, cosA, sinA, bound, T, out)
    const rebuilt = pc >= 0
    if (rebuilt) bp.reused++
    else {
      pc =
        type[a] === SHAPE_CIRCLE
          ? circleCircle(narrow, a, b, out)
          : collideShapes(narrow, a, b, type[a], type[b], out)
    }
    if (((fa | fb) & F_SENSOR) !== 0) {
      if (pc > 0 && sweptOverlap(world, bp, a, b, pc)) {
        const aIsSensor = (fa & F_SENSOR) !== 0
        sensorOverlap(bp.sensors, ev, key, aIsSensor ? a : b, aIsSensor ? b : a, stepNo, owner)
      }
      continue
    }
    if (pc === 0) continue
    // a speculative contact (every point apart by more than the sweep's tolerance) only where the
    // shapes meet within the step, found where they meet (src/collision/speculative.js)
    let swept = false
    // (exact-impact scenes keep every manifold: their resolver times the impacts)
    if (
      !bp.sweepAll &&
      out[M_POINTS + P_SEP] > meetTol &&
      (pc === 1 || out[M_POINTS + M_POINT_STRIDE + P_SEP] > meetTol)
    ) {
      pc = speculativeContact(world, bp, a, b, pc)
      if (pc === 0) continue
      swept = bp.swept
    }
    // the game's pre-solve filters (one-way platforms): a disabled contact does not exist this step
    if (preSolve.length > 0 && !allowContact(world, preSolve, ba, bb, a, b, out, pc)) continue
    if (count === cur.capacity) cur = growContactStore(cur, 2 * cur.capacity)
    const i = count++
    if (slot >= 0) memo[2 * slot] = i
    const nx = out[M_NX],
      ny = out[M_NY]
    cur.bodyA[i] = ba
    cur.bodyB[i] = bb
    cur.shapeA[i] = a
    cur.shapeB[i] = b
    cur.normalX[i] = nx
    cur.normalY[i] = ny
    cur.pointCount[i] = pc
    if (!cacheable || swept) {
      cur.reuseCount[i] = 0
      cur.reuseStamp[i] = -1 // nothing kept (defensive: no kept output carries a negative stamp)
    } else if (rebuilt) {
      // kept as the kernel gave it, at its pose; a settled pile's slot in this buffer (written two
      // steps ago for the same pair) usually holds that very output already (reuseStamp)
      if (!(cur.reuseStamp[i] === prev.reuseStamp[pi] && cur.key[i] === key)) copyKept(prev, pi, cur, i)
    } else keepKernelOutput(cur, i, pc, T, out, stepNo + 1)
    cur.key[i] = key
    // the contact keeps its id while its pair is found again; a new one takes the next serial
    cur.cid[i] = pi >= 0 ? prev.cid[pi] : ++serial[0]
    // a disc's surface point does not turn with it only when the disc is centred on its body
    cur.round[i] =
      (type[a] === SHAPE_CIRCLE && ba === a ? 1 : 0) | (type[b] === SHAPE_CIRCLE && bb === b ? 2 : 0)
    writeMixed(cur, i, frMix, reMix, fr, rest, a, b)
    // the more bouncy-prone body decides: a bouncy ground (threshold 0) bounces slow balls
    cur.restitutionThreshold[i] = rthr[a] < rthr[b] ? rthr[a] : rthr[b]
    // conveyor surfaces: each shape's surface speed (clockwise on screen) adds (src/contacts.js)
    cur.tangentSpeed[i] = tsp[a] + tsp[b]
    // a hook's changes hold for this step only: every step writes the materials' values first
    if (edit[EDIT_MASK] !== 0) applyContactEdit(cur, i, edit)
    writePoints(cur, i, pc, out, a, b, ba, bb, px, py, vx, vy, w)
    // read back from the store, not returned: a double returned (or passed) by a call V8 does not
    // inline is boxed, 16 B a manifold (docs/architecture.md, "Hot loops")
    const s0 = cur.separation[2 * i]
    const minSep = pc === 2 && cur.separation[2 * i + 1] < s0 ? cur.separation[2 * i + 1] : s0
    let wasTouching = 0
    if (pi >= 0) {
      prev.matched[pi] = 1
      wasTouching = prev.touching[pi]
      // warm start: carry impulses of points with the same feature id (the same slot first: a
      // persisting manifold nearly always keeps its points' order)
      const ppc = prev.pointCount[pi]
      for (let j = 0; j < pc; j++) {
        const k = 2 * i + j
        const id = cur.id[k]
        let kp = 2 * pi + j
        if (!(j < ppc && prev.id[kp] === id)) {
          kp = -1
          for (let q = 0; q < ppc; q++) {
            if (prev.id[2 * pi + q] === id) {
              kp = 2 * pi + q
              break
            }
          }
        }
        if (kp >= 0) {
          cur.normalImpulse[k] = prev.normalImpulse[kp]
          cur.tangentImpulse[k] = prev.tangentImpulse[kp]
        }
      }
    }
    // touching is decided after the solve (emitContactEvents: an impulse was needed, or the
    // shapes overlap); until then it holds this step's overlap test
    cur.wasTouching[i] = wasTouching
    cur.touching[i] = minSep < 0 ? 1 : 0
    cur.flags[i] = ((fa | fb) & F_STICKY) !== 0 ? 1 : 0
    cur.asleepSince[i] = 0
    if (ca === SLEEPING || cb === SLEEPING) wakeReached(world, bp, cur, i, a, b, ba, bb)
  }
  cur.count = count
  return carrySleepingContacts(world, bp, prev, cur)
}

/**
 * An awake or kinematic body that may reach a sleeping one this step wakes it (and its
 * island) now, before the solver is prepared: the pair's margin already covers this
 * step's motion, so a fast body hitting a sleeping stack meets dynamic boxes, not a wall.
 * (Waking only below the speculative distance let the ball of the README bounce off a
 * stack of sleeping crates, which were solved as immovable for the step of the impact.)
 * A neighbour at rest does not reach it: it must move this step by more than the gap (else
 * a settled pile whose islands fell asleep one after the other woke each other for ever,
 * and rain 1000 never slept).
 * @param {import('../world.js').PhysicsWorld} world @param {BroadPhase} bp
 * @param {import('./contact-store.js').ContactStore} cur @param {number} i the manifold
 * @param {number} a @param {number} b its shapes @param {number} ba @param {number} bb their bodies
 */
function wakeReached(world, bp, cur, i, a, b, ba, bb) {
  const awake = world.q.awake
  const ca = bp.cls[a],
    cb = bp.cls[b]
  const extA = bp.ext[a],
    extB = bp.ext[b]
  const s0 = cur.separation[2 * i]
  const minSep = cur.pointCount[i] === 2 && cur.separation[2 * i + 1] < s0 ? cur.separation[2 * i + 1] : s0
  if (ca === SLEEPING && cb !== STATIC && !awake.has(ba) && minSep < extB) {
    wakeBody(world, ba)
    bp.woke++
  } else if (cb === SLEEPING && ca !== STATIC && !awake.has(bb) && minSep < extA) {
    wakeBody(world, bb)
    bp.woke++
  }
}

/**
 * This step's points of manifold i from the kernel output `out`: anchors from each body's centre
 * of mass (a part's shifted by its offset s), separation, feature id, impulses zeroed (warm
 * starting fills them), and the relative normal velocity at the start of the step.
 * @param {import('./contact-store.js').ContactStore} cur @param {number} i @param {number} pc
 * @param {Float64Array} out (its normal is already in cur.normalX/Y[i])
 * @param {number} a @param {number} b the kernel's shapes (their slots hold their centres' velocity)
 * @param {number} ba @param {number} bb their bodies @param {Float64Array} px @param {Float64Array} py
 * @param {Float64Array} vx @param {Float64Array} vy @param {Float64Array} w
 */
function writePoints(cur, i, pc, out, a, b, ba, bb, px, py, vx, vy, w) {
  const nx = cur.normalX[i],
    ny = cur.normalY[i]
  // a part's anchors are shifted from its centre to its body's centre of mass (0 for own shapes)
  const sax = ba === a ? 0 : px[a] - px[ba],
    say = ba === a ? 0 : py[a] - py[ba]
  const sbx = bb === b ? 0 : px[b] - px[bb],
    sby = bb === b ? 0 : py[b] - py[bb]
  const shifted = ba !== a || bb !== b
  for (let j = 0; j < pc; j++) {
    const base = M_POINTS + M_POINT_STRIDE * j
    const k = 2 * i + j
    const s = out[base + P_SEP]
    // Anchors: the kernels give the midpoint between the surfaces. For a speculative point
    // (a gap, s > 0) each body gets its own surface point instead, so the velocity constraint
    // acts where the surfaces will meet: a midpoint metres away from a small fast body would
    // let spin, not stopping, satisfy the constraint (a bullet grazing a wall would tunnel).
    const hs = s > 0 ? 0.5 * s : 0
    const rax = out[base + P_AAX] - hs * nx
    const ray = out[base + P_AAY] - hs * ny
    const rbx = out[base + P_ABX] + hs * nx
    const rby = out[base + P_ABY] + hs * ny
    if (shifted) {
      cur.anchorAx[k] = rax + sax
      cur.anchorAy[k] = ray + say
      cur.anchorBx[k] = rbx + sbx
      cur.anchorBy[k] = rby + sby
    } else {
      cur.anchorAx[k] = rax
      cur.anchorAy[k] = ray
      cur.anchorBx[k] = rbx
      cur.anchorBy[k] = rby
    }
    cur.separation[k] = s
    cur.id[k] = out[base + P_ID]
    cur.normalImpulse[k] = 0
    cur.tangentImpulse[k] = 0
    cur.stepImpulse[k] = 0
    // relative normal velocity at the start of the step (restitution uses it); a part's slots
    // hold the velocity of its centre, which the unshifted anchors are measured from
    const dvx = vx[b] - w[b] * rby - vx[a] + w[a] * ray
    const dvy = vy[b] + w[b] * rbx - vy[a] - w[a] * rax
    cur.relativeVelocity[k] = dvx * nx + dvy * ny
  }
  if (pc === 1) {
    // the unused slot holds no stale point (the store's content is then a function of the
    // state alone, as a restored snapshot's is)
    const k = 2 * i + 1
    cur.anchorAx[k] = cur.anchorAy[k] = cur.anchorBx[k] = cur.anchorBy[k] = 0
    cur.separation[k] = cur.normalImpulse[k] = cur.tangentImpulse[k] = cur.stepImpulse[k] = 0
    cur.relativeVelocity[k] = 0
    cur.id[k] = 0
  }
}

/**
 * Manifold reuse (docs/architecture.md): B's pose in A's frame now (into T, with the margin, for
 * keepKernelOutput), and last step's manifold pi rebuilt from its kept kernel output when B's
 * points have moved less than `reuse` in A's frame since the kernel ran (rebuildManifold).
 * @param {import('./contact-store.js').ContactStore} prev @param {number} pi −1: none
 * @param {number} a @param {number} b the kernel's shapes
 * @param {import('../settings.js').WorldSettings} S (manifoldReuse) @param {Float64Array} block the
 *   pair block (its K_MARGIN: this pair's margin; doubles are not passed, see writePoints' caller)
 * @param {Float64Array} px @param {Float64Array} py @param {Float64Array} cosA @param {Float64Array} sinA
 * @param {Float64Array} bound @param {Float64Array} T @param {Float64Array} out
 * @returns {number} point count of the rebuilt manifold, or −1 (run the kernel)
 */
function rebuildKept(prev, pi, a, b, S, block, px, py, cosA, sinA, bound, T, out) {
  const margin = block[K_MARGIN],
    reuse = S.manifoldReuse
  const ca_ = cosA[a],
    sa_ = sinA[a],
    cb_ = cosA[b],
    sb_ = sinA[b]
  const dx = px[b] - px[a],
    dy = py[b] - py[a]
  // B's centre in A's frame, and B's rotation relative to A
  const tx = ca_ * dx + sa_ * dy,
    ty = ca_ * dy - sa_ * dx
  const rc = ca_ * cb_ + sa_ * sb_,
    rs = ca_ * sb_ - sa_ * cb_
  T[0] = ca_
  T[1] = sa_
  T[2] = cb_
  T[3] = sb_
  T[4] = tx
  T[5] = ty
  T[6] = rc
  T[7] = rs
  T[8] = margin
  const kept = pi >= 0 ? prev.reuseCount[pi] : 0
  if (kept > 0) {
    // how far B's points moved in A's frame since the kernel ran: translation + rotation ×
    // B's size (the cosine test rejects a half turn, whose sine is small too)
    const c0 = prev.reuseC[pi],
      s0 = prev.reuseS[pi]
    const dtx = tx - prev.reuseTx[pi],
      dty = ty - prev.reuseTy[pi]
    const moved = Math.abs(dtx) + Math.abs(dty) + Math.abs(rs * c0 - rc * s0) * bound[b]
    // a point the kernel left out (beyond its margin) can enter only if the kept manifold has
    // room for it and the margin grew past the kernel's by more than the motion allows
    if (rc * c0 + rs * s0 > 0 && moved <= reuse && (kept === 2 || margin + moved <= prev.reuseMargin[pi]))
      return rebuildManifold(prev, pi, kept, T, out)
  }
  return -1
}

/**
 * Manifold reuse: rebuild kept manifold pi of `prev` into the kernel output `out` at the current
 * pose. The kept normal and contact points turn with their shapes; each separation is corrected by
 * how far B's point moved along the normal in A's frame since the kernel ran,
 * s = s₀ + n_A·(Δt + (R − R₀)·l_B), exact to first order in the motion (the solver measures its
 * substeps' separations the same way). −1 when a point has left the margin (collide again).
 * @param {import('./contact-store.js').ContactStore} prev
 * @param {number} pi @param {number} kept point count
 * @param {Float64Array} T cos/sin of A and B, B's pose in A's frame, margin (BroadPhase.reusePose)
 * @param {Float64Array} out
 * @returns {number} point count, or −1
 */
function rebuildManifold(prev, pi, kept, T, out) {
  const cA = T[0],
    sA = T[1],
    cB = T[2],
    sB = T[3],
    margin = T[8]
  const dtx = T[4] - prev.reuseTx[pi],
    dty = T[5] - prev.reuseTy[pi],
    dc = T[6] - prev.reuseC[pi],
    ds = T[7] - prev.reuseS[pi]
  const nx = prev.reuseNx[pi],
    ny = prev.reuseNy[pi]
  for (let j = 0; j < kept; j++) {
    const k = 2 * pi + j
    const lBx = prev.reuseBx[k],
      lBy = prev.reuseBy[k]
    const mx = dtx + dc * lBx - ds * lBy,
      my = dty + ds * lBx + dc * lBy
    const sep = prev.reuseSep[k] + nx * mx + ny * my
    if (!(sep < margin)) return -1
    const lAx = prev.reuseAx[k],
      lAy = prev.reuseAy[k]
    const base = M_POINTS + M_POINT_STRIDE * j
    out[base + P_AAX] = cA * lAx - sA * lAy
    out[base + P_AAY] = sA * lAx + cA * lAy
    out[base + P_ABX] = cB * lBx - sB * lBy
    out[base + P_ABY] = sB * lBx + cB * lBy
    out[base + P_SEP] = sep
    out[base + P_ID] = prev.id[k]
  }
  out[M_NX] = cA * nx - sA * ny
  out[M_NY] = sA * nx + cA * ny
  out[M_COUNT] = kept
  return kept
}

/**
 * Manifold reuse: keep the kernel output `out` (pc points) in manifold i, in the shapes' frames,
 * with the pose and margin it was found at (T, as rebuildManifold reads it), stamped with the step
 * (ContactStore.reuseStamp).
 * @param {import('./contact-store.js').ContactStore} cur
 * @param {number} i @param {number} pc @param {Float64Array} T @param {Float64Array} out
 * @param {number} stamp 1 + the step number
 */
function keepKernelOutput(cur, i, pc, T, out, stamp) {
  const cA = T[0],
    sA = T[1],
    cB = T[2],
    sB = T[3]
  cur.reuseCount[i] = pc
  cur.reuseStamp[i] = stamp
  cur.reuseTx[i] = T[4]
  cur.reuseTy[i] = T[5]
  cur.reuseC[i] = T[6]
  cur.reuseS[i] = T[7]
  cur.reuseMargin[i] = T[8]
  const nx = out[M_NX],
    ny = out[M_NY]
  cur.reuseNx[i] = cA * nx + sA * ny
  cur.reuseNy[i] = cA * ny - sA * nx
  for (let j = 0; j < 2; j++) {
    const k = 2 * i + j
    if (j >= pc) {
      // no stale point in the unused slot (a restored snapshot holds zeros there)
      cur.reuseAx[k] = cur.reuseAy[k] = cur.reuseBx[k] = cur.reuseBy[k] = cur.reuseSep[k] = 0
      continue
    }
    const base = M_POINTS + M_POINT_STRIDE * j
    const ax = out[base + P_AAX],
      ay = out[base + P_AAY],
      bx = out[base + P_ABX],
      by = out[base + P_ABY]
    cur.reuseAx[k] = cA * ax + sA * ay
    cur.reuseAy[k] = cA * ay - sA * ax
    cur.reuseBx[k] = cB * bx + sB * by
    cur.reuseBy[k] = cB * by - sB * bx
    cur.reuseSep[k] = out[base + P_SEP]
  }
}

/**
 * Keep last step's manifolds between bodies that were all asleep or static at classification
 * (the broad phase does not test those pairs): a sleeping body has not moved, so its manifolds,
 * impulses and touching state still hold (Box2D v3 likewise keeps a sleeping island's contacts
 * in its sleeping set). So sleep changes nothing about what touches what: falling asleep raises
 * no end event, waking no begin, and removing the ground under a sleeping pile finds the pile
 * through these contacts and wakes it. Kept manifolds whose island woke this step (a body of
 * theirs is awake now) are solved; the others go after them, at [awakeCount, count), and are
 * not solved. A kept manifold linking an awake body to a still-sleeping one wakes the latter.
 * @param {import('../world.js').PhysicsWorld} world @param {BroadPhase} bp
 * @param {import('./contact-store.js').ContactStore} prev
 * @param {import('./contact-store.js').ContactStore} cur
 * @returns {import('./contact-store.js').ContactStore} cur, or a larger copy
 */
function carrySleepingContacts(world, bp, prev, cur) {
  const cls = bp.cls
  const awake = world.q.awake
  let n = 0
  for (let i = 0; i < prev.count; i++) {
    if (prev.matched[i]) continue
    const ka = cls[prev.bodyA[i]],
      kb = cls[prev.bodyB[i]]
    if ((ka !== SLEEPING && ka !== STATIC) || (kb !== SLEEPING && kb !== STATIC)) continue
    if (n === bp.carry.length) {
      const bigger = new Int32Array(2 * n)
      bigger.set(bp.carry)
      bp.carry = bigger
    }
    bp.carry[n++] = i
    prev.matched[i] = 1
  }
  if (n === 0) {
    cur.awakeCount = cur.count
    return cur
  }
  const carry = bp.carry
  let count = cur.count
  if (count + n > cur.capacity) cur = growContactStore(cur, Math.max(2 * cur.capacity, count + n))
  const stamp = world.stepCount + 1
  if (bp.woke === 0 && world.q.sleeping.dense.length === bp.sleepingAtStart) {
    // nothing woke this step (the common case): every kept manifold stays asleep, unsolved
    cur.awakeCount = count
    for (let t = 0; t < n; t++) keepAsleep(prev, carry[t], cur, count++, stamp)
    cur.count = count
    return cur
  }
  // wake across kept links until no kept manifold joins an awake body to a sleeping one
  // (islands wake whole, so this settles in one or two passes)
  for (let changed = true; changed; ) {
    changed = false
    for (let t = 0; t < n; t++) {
      const a = prev.bodyA[carry[t]],
        b = prev.bodyB[carry[t]]
      const aw = awake.has(a),
        bw = awake.has(b)
      if (aw && !bw && cls[b] === SLEEPING) {
        wakeBody(world, b)
        changed = true
      } else if (bw && !aw && cls[a] === SLEEPING) {
        wakeBody(world, a)
        changed = true
      }
    }
  }
  for (let pass = 0; pass < 2; pass++) {
    if (pass === 1) cur.awakeCount = count
    for (let t = 0; t < n; t++) {
      const i = carry[t]
      const live = awake.has(prev.bodyA[i]) || awake.has(prev.bodyB[i])
      if (live !== (pass === 0)) continue
      if (live) {
        keepManifold(prev, i, cur, count)
        cur.asleepSince[count++] = 0 // solved from now on
      } else keepAsleep(prev, i, cur, count++, stamp)
    }
  }
  cur.count = count
  return cur
}

/**
 * Copy kept manifold i of last step to slot k of this step's store.
 * @param {import('./contact-store.js').ContactStore} prev @param {number} i
 * @param {import('./contact-store.js').ContactStore} cur @param {number} k
 */
function keepManifold(prev, i, cur, k) {
  copyManifold(prev, i, cur, k)
  // the pair was at rest: no approach speed, no restitution; touching stays as decided
  cur.wasTouching[k] = prev.touching[i]
  cur.matched[k] = 0
  cur.relativeVelocity[2 * k] = cur.relativeVelocity[2 * k + 1] = 0
  cur.maxNormalImpulse[2 * k] = cur.maxNormalImpulse[2 * k + 1] = 0
  cur.stepImpulse[2 * k] = cur.stepImpulse[2 * k + 1] = 0
}

/**
 * Keep last step's sleeping manifold i at slot k of this step's store, stamped with the step it
 * joined the sleeping ones (ContactStore.asleepSince; `stamp` when it joins now). A sleeping
 * manifold does not change while it sleeps, so when slot k of this buffer (written two steps ago)
 * already holds it, with the same key and stamp, it is not copied again: a partly sleeping world
 * whose awake part keeps its manifold count copies none of its sleeping ones.
 * @param {import('./contact-store.js').ContactStore} prev @param {number} i
 * @param {import('./contact-store.js').ContactStore} cur @param {number} k
 * @param {number} stamp 1 + this step's number
 */
function keepAsleep(prev, i, cur, k, stamp) {
  const since = prev.asleepSince[i]
  if (since > 0 && cur.asleepSince[k] === since && cur.key[k] === prev.key[i]) {
    cur.matched[k] = 0 // the one field the slot changed since (matched, when it was last step's)
    return
  }
  keepManifold(prev, i, cur, k)
  cur.asleepSince[k] = since > 0 ? since : stamp
}

/** @type {readonly NonNullable<import('../pipeline.js').Hooks['preSolve']>[]} */
const NO_HOOKS = Object.freeze([])

/**
 * Ask every preSolve hook (src/pipeline.js Hooks) whether the contact between bodies a and b
 * (shapes sa and sb) in `out` is kept.
 * @param {import('../world.js').PhysicsWorld} world
 * @param {readonly NonNullable<import('../pipeline.js').Hooks['preSolve']>[]} hooks
 * @param {number} a @param {number} b @param {number} sa @param {number} sb @param {Float64Array} out @param {number} pc
 */
function allowContact(world, hooks, a, b, sa, sb, out, pc) {
  const s = minSeparation(out, pc)
  const edit = world.contactEdit
  // setContactFriction and the others may be called now (a hook that throws leaves this set:
  // step() clears the edit as the error leaves it, src/loop.js)
  edit[EDIT_ACTIVE] = 1
  for (let h = 0; h < hooks.length; h++) {
    const keep = hooks[h](world, a, b, out[M_NX], out[M_NY], s, sa, sb)
    if (keep === false) {
      clearContactEdit(edit)
      return false
    }
    if (keep !== true) {
      clearContactEdit(edit)
      throw new Error(
        `detectContacts: a preSolve hook must return true (keep the contact) or false (disable it), got ${String(keep)} for bodies ${a} and ${b}`,
      )
    }
  }
  edit[EDIT_ACTIVE] = 0
  return true
}

/**
 * Manifold i takes the friction, restitution and tangent speed its preSolve hooks set (the
 * fields of `edit` whose bit is set in its mask, src/contacts.js), and the edit is cleared.
 * @param {import('./contact-store.js').ContactStore} cur @param {number} i @param {Float64Array} edit
 */
function applyContactEdit(cur, i, edit) {
  const m = edit[EDIT_MASK]
  if ((m & EDIT_FRICTION) !== 0) cur.friction[i] = edit[EDIT_FRICTION_VALUE]
  if ((m & EDIT_RESTITUTION) !== 0) cur.restitution[i] = edit[EDIT_RESTITUTION_VALUE]
  if ((m & EDIT_TANGENT_SPEED) !== 0) cur.tangentSpeed[i] = edit[EDIT_TANGENT_SPEED_VALUE]
  clearContactEdit(edit)
}

/** Sensor sweep: at most this many Newton steps per pair and step. */
const SWEEP_ITERATIONS = 32

/**
 * Does body b (or a) overlap the other at some time of this step? Overlap now (s0 < 0), or
 * else a sweep along the relative translation d = (v_b − v_a)·dt, the same motion the swept
 * boxes and contact margins use, by Newton steps on the gap along the kernel's normal (the gap
 * is convex in t, so a step never passes a touch; translation only: rotation during the step is
 * not swept). A gap below a quarter
 * of the linear slop counts as touching. Without this a body faster than the sensor's width per
 * step passed through it between two detections and raised no event. The kernels read the
 * positions from Position, so b's position is moved for each probe and restored bit for bit.
 * @param {import('../world.js').PhysicsWorld} world @param {BroadPhase} bp
 * @param {number} a @param {number} b @param {number} pc the pair's point count in bp.manifold
 */
function sweptOverlap(world, bp, a, b, pc) {
  // the pair's margin is in the kernel block, its separations in the manifold (only integers and
  // references are passed: see writeMixed)
  const out = bp.manifold
  const margin = bp.narrow.block[K_MARGIN]
  const dt = world.settings.dt
  const s0 = minSeparation(out, pc)
  if (s0 < 0) return true
  const V = world.components.Velocity
  const dx = (V.x[b] - V.x[a]) * dt,
    dy = (V.y[b] - V.y[a]) * dt
  const len = Math.sqrt(dx * dx + dy * dy)
  if (!(len > 0)) return false
  const tol = 0.25 * world.settings.linearSlop
  const P = world.components.Position
  const type = world.components.Shape.type
  const x0 = P.x[b],
    y0 = P.y[b]
  let t = 0
  let s = s0
  let hit = false
  for (let it = 0; it < SWEEP_ITERATIONS; it++) {
    // Newton's step on the gap along the kernel's normal n (A to B): the gap closes at −n·d per
    // unit of step time, and as a function of t it is convex for convex shapes, so the tangent's
    // root never passes the first touch. (Advancing by s/|d|, the bound for any direction, stalled
    // at a grazing approach: at 0.9° each step closed 1.6% of the gap.) Not closing: never meets.
    const closing = -(out[M_NX] * dx + out[M_NY] * dy)
    if (!(closing > 0)) break
    t += s / closing
    if (t > 1) break
    P.x[b] = x0 + t * dx
    P.y[b] = y0 + t * dy
    const pc = collidePair(bp.narrow, a, b, type[a], type[b], margin, out)
    if (pc === 0) break // farther than the whole remaining motion
    s = minSeparation(out, pc)
    if (s < tol) {
      hit = true
      break
    }
  }
  P.x[b] = x0
  P.y[b] = y0
  return hit
}

/** @param {Float64Array} out @param {number} pc */
function minSeparation(out, pc) {
  const s0 = out[M_POINTS + P_SEP]
  return pc === 2 ? Math.min(s0, out[M_POINTS + M_POINT_STRIDE + P_SEP]) : s0
}

/**
 * Manifold i's friction and restitution from its two shapes' materials, by the world's mixing
 * rules (friction: sqrt(a·b) by default; restitution: the larger). Written into the store here,
 * not returned: a double crossing a call V8 does not inline is boxed, and in a large narrow phase
 * the inlining budget can run out (half the processes allocated 6.5 KB a step on a 300-contact
 * pile that way).
 * @param {import('./contact-store.js').ContactStore} cur @param {number} i
 * @param {string} frRule @param {string} reRule
 * @param {Float64Array} fr Material.friction @param {Float64Array} rest Material.restitution
 * @param {number} a @param {number} b shapes
 */
function writeMixed(cur, i, frRule, reRule, fr, rest, a, b) {
  const fa = fr[a],
    fb = fr[b]
  cur.friction[i] =
    frRule === 'sqrt'
      ? Math.sqrt(fa * fb)
      : frRule === 'min'
        ? Math.min(fa, fb)
        : frRule === 'max'
          ? Math.max(fa, fb)
          : 0.5 * (fa + fb)
  const ra = rest[a],
    rb = rest[b]
  cur.restitution[i] =
    reRule === 'max' ? Math.max(ra, rb) : reRule === 'min' ? Math.min(ra, rb) : 0.5 * (ra + rb)
}
