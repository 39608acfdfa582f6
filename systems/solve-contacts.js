import { emitContactEvents } from '../src/collision/events.js'
import { defineSystem, Phase } from '../src/pipeline.js'
import { warnLongSubstep, writeSoftness } from '../src/solver/softness.js'
import {
  arrayMakers,
  createRowTeam,
  JOB_RELAX,
  JOB_SOLVE,
  JOB_WARM_START,
  runSweep,
  sharesMemory,
  stopTeam,
} from '../src/solver/parallel.js'
import { computeSupport, createSupport, supportWeight } from '../src/solver/support.js'

/**
 * The soft-step contact solver (Box2D v3 / Solver2D "soft step"; Catto, "Solver2D", 2024).
 *
 * Once per step (prepare stage): effective masses and softness from the detected manifolds.
 * Per substep h: warm start (re-apply last impulses) → solve with bias (soft constraints push
 * overlap out at most maxPushout) → [positions integrated] → relax (solve again without bias, so
 * the push-out leaves no velocity behind). After the last substep: the restitution pass, which
 * sets the normal velocity of each approaching point to −e·(its approach speed at the start of
 * the step), exactly, whenever that speed exceeds restitutionThreshold; then the impulses stay
 * in the store for next step's warm start and contact begin/end events are raised.
 *
 * Soft contact (src/solver/softness.js, Catto's mass-independent form): ω = 2π·f, ζ = contactDampingRatio,
 *   a1 = 2ζ + hω, a2 = hω·a1, a3 = 1/(1 + a2); bias = ω/a1 · C, mass scale a2·a3, impulse scale a3.
 * f = min(contactHertz, ¼ substep rate); contacts against infinite mass use 2f (stiffer), and
 * bodies that carry weight are solved with their supported mass added (settings.massScaling;
 * see prepareContacts).
 * Current separation is measured from the displacement and rotation since the step began
 * (world.solverBodies), s = n·(Δp_B − Δp_A + q_B·r_B − q_A·r_A) + (s0 − n·(r_B − r_A)), so the
 * contacts stay correct through the substeps without re-running collision.
 * A speculative point (s > 0) lets the bodies approach by at most s during the substep.
 * Coulomb friction: |λ_t| ≤ μ·λ_n per point, tangent t = (n_y, −n_x); a manifold with a tangent
 * speed s (a conveyor: ContactStore.tangentSpeed) drives (v_A − v_B)·t toward s instead of 0.
 *
 * Reads world.contacts (the awake manifolds, [0, awakeCount)), Mass; writes Velocity, AngularVelocity, contact impulses,
 * world.events (begin/end, through src/collision/events.js).
 */
export const solveContacts = defineSystem({
  name: 'solveContacts',
  phase: Phase.Substep,
  requires: ['contacts'],
  setup(world) {
    warnLongSubstep(world)
    const c = world.components
    const sb = world.solverBodies
    // settings.workers > 1: the buffers the sweeps touch live on SharedArrayBuffers, which a
    // team of helper threads shares (src/solver/parallel.js; the world allocated the velocities
    // and solver bodies there)
    const shared = sharesMemory(world.settings)
    const alloc = arrayMakers(shared)
    const { f64, i32 } = alloc
    /** @type {import('../src/resources.js').ContactSolverState} */
    const R = {
      support: createSupport(world.settings.capacity),
      deep: new Int32Array(world.settings.capacity),
      pushScale: new Float64Array(1024),
      /** this step's softness: [0, 3) between dynamic bodies, [3, 6) against infinite mass; [6] 1/h, [7] maxPushout */
      soft: f64(8),
      /** the inputs \`soft\` was computed for: contact hertz, damping ratio, substep, maxPushout (NaN: none yet) */
      softIn: new Float64Array(4).fill(Number.NaN),
      /** MROW doubles per awake manifold (ROW fields below), in solve order */
      rows: f64(MROW * 64),
      /** bodies a, b, point count and round flags per row */
      ints: i32(4 * 64),
      /** per row: its manifold's tangent speed (a conveyor; read for rows flagged TANGENT_SPEED) */
      tsp: f64(64),
      /** per body: the colours its rows took this step, one bit each (orderRows) */
      colorMask: new Uint32Array(world.settings.capacity),
      /** per manifold: its colour; then its row (orderRows) */
      rowOf: new Int32Array(64),
      /** per row: its manifold */
      manifoldOf: new Int32Array(64),
      /** orderRows's scratch: manifolds per body id (a counting sort), the manifolds in id order */
      idCount: new Int32Array(world.settings.workers > 1 ? world.settings.capacity + 1 : 1),
      byId: new Int32Array(64),
      /** per colour: its end row (orderRows; the last colour is the overflow) */
      colorStart: i32(COLORS + 1),
      alloc,
      /** what the sweeps read and write, one object the helper threads are sent (src/solver/parallel.js) */
      B: {
        rows: new Float64Array(0),
        ints: new Int32Array(0),
        soft: new Float64Array(0),
        tsp: new Float64Array(0),
        colourEnd: new Int32Array(0),
        vx: c.Velocity.x,
        vy: c.Velocity.y,
        w: c.AngularVelocity.value,
        dpx: sb.dpx,
        dpy: sb.dpy,
        dqc: sb.dqc,
        dqs: sb.dqs,
      },
      /** graph-colour row order (settings.workers > 1, whether or not helper threads run) */
      coloured: world.settings.workers > 1,
      team: shared ? createRowTeam(world.settings.workers) : null,
    }
    R.B.rows = R.rows
    R.B.ints = R.ints
    R.B.soft = R.soft
    R.B.tsp = R.tsp
    R.B.colourEnd = R.colorStart
    if (!R.coloured) identityOrder(R.rowOf, R.manifoldOf)
    world.resources.contactSolver = R
  },
  teardown(world) {
    const team = world.resources.contactSolver?.team
    if (team) stopTeam(team, 'the scene was unloaded')
  },
  stages: {
    prepare: prepareContacts,
    warmStart: warmStartContacts,
    solve: solveSoft,
    relax: solveRigid,
    restitution: applyRestitution,
    storeImpulses: emitContactEvents,
  },
})

// Solver rows (Box2D v3's contact constraints): per awake manifold, MROW doubles in solve order,
// written once per step by prepareContacts; the substeps read and write nothing else of the
// store (impulses go back to it after the substeps, storeRows). Manifold fields (K11, K22, K12:
// the two-point block's normal mass matrix, fixed for the step as the anchors are), then two points.
// The rows are read by every pass (three sweeps a substep), so they hold nothing that another
// field or the row's softness class gives: on a 60-base pyramid they are 1.5 MB a sweep. The
// softness (bias rate, mass and impulse scale) is one of two triples (R.soft), chosen by bit
// SOFT_RIGID of the row's flags (ints).
const NX = 0,
  NY = 1,
  MA = 2,
  MB = 3,
  IA = 4,
  IB = 5,
  MU = 6,
  PUSH = 7,
  K11 = 8,
  K22 = 9,
  K12 = 10,
  // the inverse of K (K⁻¹ = [[k22, −k12], [−k12, k11]] / det, its entries over det), W11 = 0 when
  // K is too ill-conditioned for the block solve: fixed for the step as K is
  W11 = 11,
  W22 = 12,
  W12 = 13
const P0 = 14,
  PSTRIDE = 11
// per point: the anchors' projections on the normal (n·r), the separation at the start of the step,
// masses, impulses, and the anchors' cross products with the normal (r × n: the lever arms of the
// point's normal impulse, fixed for the step as the anchors are), so a row's relative velocity
// along n is (v_B − v_A)·n + ω_B·(r_B × n) − ω_A·(r_A × n) and its impulse turns each body by
// ±I⁻¹·λ·(r × n). With the tangent t = (n_y, −n_x), r × t = −(n·r): the friction's lever arm is
// the negated projection. The current separation after the bodies moved by Δp and
// turned by (cos Δθ, sin Δθ) since the step began is
//   s = s₀ + n·(Δp_B − Δp_A) + (cos Δθ_B − 1)·(n·r_B) + sin Δθ_B·(r_B × n) − (same for A),
// as n·(R r) = cos Δθ·(n·r) + sin Δθ·(r × n): five products a point instead of two rotations.
const NRA = 0,
  NRB = 1,
  SEP = 2,
  NM = 3,
  TM = 4,
  NI = 5,
  TI = 6,
  MNI = 7,
  SI = 8,
  RNA = 9,
  RNB = 10
const MROW = P0 + 2 * PSTRIDE
// row flags (ints[4·r + 3]): bits 0 and 1 the round flags of the store, bit 2 a row against
// infinite mass (the stiffer softness triple, R.soft[3..5])
const SOFT_RIGID = 4
// bit 3: a row whose friction drives a tangent speed (a conveyor; ContactStore.tangentSpeed ≠ 0)
const TANGENT_SPEED = 8
// row colours (orderRows): 32, one bit each in a body's mask, and an overflow colour after them
const COLORS = 33

/**
 * Stacks and heavy-on-light: mass scaling by supported mass (a bitphys decision, beyond
 * Box2D v3). A soft contact is a spring k = m_eff·ω² whose resting deflection is W/(m_eff·ω²)
 * for a load W: under a 100 kg box a 1 kg box (m_eff ≈ 1 kg) sinks 100 times deeper than under
 * its twin, and Gauss–Seidel needs about as many iterations as the mass ratio to carry the load
 * down (a 1000:1 stack passes through the ground). So in the support contacts (normal within
 * 60° of gravity) of a body that carries weight, that body is solved as if it weighed its own
 * mass plus the mass resting on it, times the contact's support weight (1 within 45° of
 * gravity, falling to 0 at 60°: src/solver/support.js, supportWeight, which says why the masses
 * must not jump when a normal crosses an angle)
 * (src/solver/support.js: geometric, from this step's contacts). The lower bodies of a stack then
 * act as heavy spacers: every contact in the column sees an effective mass of the order of the
 * load it carries, so each deflects like a contact of equal boxes (≈ g/ω², sub-millimetre) and
 * the load reaches the ground in one sweep. It is shock propagation made soft: only the contact
 * solve sees the scaled masses (integration, gravity and joints use the real ones). The price:
 * inside a resting stack momentum exchange is not exact (a heavy box pressing a light one into
 * the ground moves the light one as if heavier) — which is what the ground does anyway. Bodies
 * carrying nothing (collisions in flight, pendulums, sliding blocks) keep their real masses, so
 * the closed-form collision tests are untouched. Measured (60 Hz, 4 substeps, 10 s): 10-box
 * stack 1.4 → 0.9 cm, 100:1 pair 1.75 → 0.12 cm, 1000:1 five-stack through the ground → 0.6 cm,
 * pyramid 20 drift 1.85 → 0.7 cm; and the load-aware stiffening it replaces made big pyramids
 * creep (base 40: 49 cm at 10 s, 139 cm at 30 s).
 */

/** @param {import('../src/world.js').PhysicsWorld} world @param {number} h */
function prepareContacts(world, h) {
  const C = world.contacts
  // no awake manifold: nothing to prepare
  if (C.awakeCount === 0) return
  const S = world.settings
  const { invMass, invInertia, mass } = world.components.Mass
  const R = world.resources.contactSolver
  const P = world.components.Position
  const n = C.awakeCount
  // This once-a-step function loads and computes no double (the softness, |g|, the limits are
  // computed in the loops below): until V8 compiles it, the interpreter would box each one
  // (docs/architecture.md, "Hot loops").
  // null without gravity: mass scaling needs a direction
  const J = world.components.Joint
  const sup = S.massScaling
    ? computeSupport(R.support, C, n, P.x, P.y, mass, invMass, world.gravity, J.a, J.b, world.q.joints.dense)
    : null
  // Push-out shared among deep overlaps: a body pushed out of n deep overlaps at once (bodies
  // spawned on top of each other) gets maxPushout / n from each, so it leaves at about
  // maxPushout in total instead of n times it (1000 coincident circles reached 265 m/s).
  if (R.pushScale.length < C.capacity) R.pushScale = new Float64Array(C.capacity)
  clearDeep(C.bodyA, C.bodyB, R.deep, n)
  markDeep(C, R.deep, R.pushScale, S, n)
  shareDeep(C.bodyA, C.bodyB, R.deep, R.pushScale, invMass, n)
  if (R.ints.length < 4 * n) {
    let m = R.ints.length / 4
    while (m < n) m *= 2
    R.rows = R.B.rows = R.alloc.f64(MROW * m)
    R.ints = R.B.ints = R.alloc.i32(4 * m)
    R.tsp = R.B.tsp = R.alloc.f64(m)
    R.rowOf = new Int32Array(m)
    R.manifoldOf = new Int32Array(m)
    if (!R.coloured) identityOrder(R.rowOf, R.manifoldOf)
    R.byId = new Int32Array(m)
  }
  if (R.coloured) {
    orderRows(
      C.bodyA,
      C.bodyB,
      invMass,
      R.colorMask,
      R.rowOf,
      R.manifoldOf,
      R.colorStart,
      R.idCount,
      R.byId,
      n,
    )
  } else if (R.colorStart[0] !== n) R.colorStart.fill(n) // the one-thread order: one colour, all rows
  writeRows(
    C,
    R.rowOf,
    R.rows,
    R.ints,
    R.tsp,
    R.pushScale,
    R.soft,
    R.softIn,
    S,
    invMass,
    invInertia,
    sup,
    world.gravity,
    R.support.dir,
    h,
    n,
  )
}

// prepareContacts's loops, each alone in its function (docs/architecture.md, "Hot loops")

/**
 * The rows' solve order: manifolds coloured so that no two rows of one colour share a dynamic
 * body (Box2D v3's constraint graph colours, found greedily in manifold order: each takes the
 * lowest colour neither of its dynamic bodies has yet), the colours one after the other, each in
 * manifold order. Consecutive rows of a colour touch different bodies, so one row's velocity
 * updates are not what the next row waits for: the processor overlaps their arithmetic (about 13
 * dependent products a point otherwise run one row after the other). Static and kinematic bodies
 * (inverse mass 0) take no colour: no row changes their velocity. A manifold whose bodies have
 * all 32 colours goes to the overflow colour, solved last in manifold order. Deterministic: the
 * order is a function of the store's order and the bodies' masses.
 * @param {Int32Array} A @param {Int32Array} B the manifolds' bodies @param {Float64Array} invMass
 * @param {Uint32Array} mask per body @param {Int32Array} rowOf per manifold: its row (out)
 * @param {Int32Array} manifoldOf per row: its manifold (out) @param {Int32Array} start COLORS + 1
 * @param {Int32Array} idCount capacity + 1 @param {Int32Array} byId n
 * @param {number} n
 */
function orderRows(A, B, invMass, mask, rowOf, manifoldOf, start, idCount, byId, n) {
  for (let i = 0; i < n; i++) {
    mask[A[i]] = 0
    mask[B[i]] = 0
  }
  start.fill(0)
  idCount.fill(0)
  for (let i = 0; i < n; i++) {
    const a = A[i],
      b = B[i]
    const dynA = invMass[a] > 0,
      dynB = invMass[b] > 0
    const used = (dynA ? mask[a] : 0) | (dynB ? mask[b] : 0)
    // the lowest clear bit of `used` (0 when all 32 are set)
    const bit = ~used & (used + 1)
    const color = bit === 0 ? COLORS - 1 : 31 - Math.clz32(bit)
    if (dynA) mask[a] |= bit
    if (dynB) mask[b] |= bit
    rowOf[i] = color
    start[color + 1]++
    // the row's place in its colour: by its lower dynamic body id (manifoldOf holds it until the end)
    const key = dynA && (!dynB || a < b) ? a : b
    manifoldOf[i] = key
    idCount[key + 1]++
  }
  // the manifolds by key (a counting sort, stable), then each colour's rows in that order: a
  // colour's sweep walks the bodies in id order, and the threads' equal ranges of it touch
  // separate id ranges. Rows of one colour are independent, so their order within it changes no
  // bit of the result. Measured against manifold order within the colours, alternating the two
  // every step in one process (the machine's drift cancels): the sweeps 2–4 % faster on pyramid
  // 60 and 4–9 % on the 4000-disc pile, in one thread and in two.
  for (let k = 1; k < idCount.length; k++) idCount[k] += idCount[k - 1]
  for (let i = 0; i < n; i++) byId[idCount[manifoldOf[i]]++] = i
  for (let c = 1; c <= COLORS; c++) start[c] += start[c - 1]
  for (let t = 0; t < n; t++) {
    const i = byId[t]
    const r = start[rowOf[i]]++
    rowOf[i] = r
    manifoldOf[r] = i
  }
}

/**
 * The one-thread row order (settings.workers 1): manifold order, all in colour 0, which keeps the
 * sweep close to the broad phase's spatial order (graph-colour order measured 1.0–1.3× slower in
 * one thread on pyramid 60, alternating processes; docs/architecture.md, "Parallel solve").
 * Written once per allocation: nothing else writes these arrays when the rows are not coloured.
 * @param {Int32Array} rowOf @param {Int32Array} manifoldOf
 */
function identityOrder(rowOf, manifoldOf) {
  for (let i = 0; i < rowOf.length; i++) {
    rowOf[i] = i
    manifoldOf[i] = i
  }
}

/** @param {Int32Array} A @param {Int32Array} B @param {Int32Array} deep @param {number} n */
function clearDeep(A, B, deep, n) {
  for (let i = 0; i < n; i++) {
    deep[A[i]] = 0
    deep[B[i]] = 0
  }
}

/**
 * Pass 1 of the push-out sharing: marks each deep manifold (pushScale 0), counts them per body.
 * @param {import('../src/collision/contact-store.js').ContactStore} C @param {Int32Array} deep
 * @param {Float64Array} pushScale @param {import('../src/settings.js').WorldSettings} S @param {number} n
 */
function markDeep(C, deep, pushScale, S, n) {
  for (let i = 0; i < n; i++) {
    // loop-invariant expressions stay in the loop (V8 computes them once, in the loop's peeled
    // first iteration): computed before it, in code run once a step, the interpreter boxes them
    const deepLimit = -2 * S.linearSlop
    const sep =
      C.pointCount[i] === 2 ? Math.min(C.separation[2 * i], C.separation[2 * i + 1]) : C.separation[2 * i]
    const isDeep = sep < deepLimit
    pushScale[i] = isDeep ? 0 : 1
    if (isDeep) {
      deep[C.bodyA[i]]++
      deep[C.bodyB[i]]++
    }
  }
}

/**
 * Pass 2: a deep manifold's share of the push-out, 1 / (the most deep overlaps of its bodies).
 * @param {Int32Array} A @param {Int32Array} B @param {Int32Array} deep @param {Float64Array} pushScale
 * @param {Float64Array} invMass @param {number} n
 */
function shareDeep(A, B, deep, pushScale, invMass, n) {
  for (let i = 0; i < n; i++) {
    if (pushScale[i] !== 0) continue
    const a = A[i],
      b = B[i]
    pushScale[i] = 1 / Math.max(invMass[a] > 0 ? deep[a] : 1, invMass[b] > 0 ? deep[b] : 1)
  }
}

/**
 * The solver rows of manifolds [0, n) (the ROW fields above), manifold i in row rowOf[i], and this
 * step's softness.
 * @param {import('../src/collision/contact-store.js').ContactStore} C @param {Int32Array} rowOf
 * @param {Float64Array} rows
 * @param {Int32Array} ints @param {Float64Array} tsp each row's tangent speed @param {Float64Array} pushScale @param {Float64Array} soft @param {Float64Array} softIn
 * @param {import('../src/settings.js').WorldSettings} S
 * @param {Float64Array} invMass @param {Float64Array} invInertia @param {Float64Array | null} sup
 * @param {{ x: number, y: number }} g @param {Float64Array} gDir g, |g| and its direction (SupportScratch.dir)
 * @param {number} h @param {number} n
 */
function writeRows(
  C,
  rowOf,
  rows,
  ints,
  tsp,
  pushScale,
  soft,
  softIn,
  S,
  invMass,
  invInertia,
  sup,
  g,
  gDir,
  h,
  n,
) {
  for (let i = 0; i < n; i++) {
    // The softness triples (and 1/h), recomputed only when their inputs change (a settings
    // change). Tested at every manifold: a branch taken at the first one of every call would have
    // no type feedback when V8 compiles this loop during its first call, and the next call would
    // leave that code; this one is taken again only when a setting changes.
    if (
      softIn[0] !== S.contactHertz ||
      softIn[1] !== S.contactDampingRatio ||
      softIn[2] !== h ||
      softIn[3] !== S.maxPushout
    ) {
      softIn[0] = S.contactHertz
      softIn[1] = S.contactDampingRatio
      softIn[2] = h
      softIn[3] = S.maxPushout
      soft[7] = S.maxPushout
      const hz = Math.min(S.contactHertz, 0.25 / h)
      writeSoftness(soft, 0, hz, S.contactDampingRatio, h)
      writeSoftness(soft, 3, Math.min(2 * hz, 0.25 / h), S.contactDampingRatio, h)
      soft[6] = 1 / h
    }
    const warm = S.warmStarting
    const a = C.bodyA[i],
      b = C.bodyB[i]
    // [0, awakeCount): every dynamic body here is awake (detection wakes a sleeping body before
    // the solve when an awake one may reach it); sleeping contacts lie beyond and are not solved
    let mA = invMass[a],
      iA = invInertia[a]
    let mB = invMass[b],
      iB = invInertia[b]
    // only support contacts (normal within 60° of gravity): a ball thrown at the side of a stack
    // meets the crates' real masses and knocks them over
    // |g| as computeSupport found it (sup is null without gravity)
    const cg = sup !== null ? (C.normalX[i] * g.x + C.normalY[i] * g.y) / gDir[2] : 0
    // the contact's weight as a support link (1 within 45° of gravity, 0 from 60°: the masses do
    // not jump when a normal crosses an angle; src/solver/support.js)
    const sw = supportWeight(cg) // 0 without gravity (cg is 0 then)
    if (sw > 0 && sup !== null) {
      // solved as mass m + w·M (M: the mass resting on the body): 1/m → 1/(m + w·M), inertia alike
      if (mA > 0 && sup[a] > 0) {
        const f = 1 / (1 + sw * sup[a] * mA)
        mA *= f
        iA *= f
      }
      if (mB > 0 && sup[b] > 0) {
        const f = 1 / (1 + sw * sup[b] * mB)
        mB *= f
        iB *= f
      }
    }
    // contacts against infinite mass are twice as stiff (Box2D v3's static softness)
    const rigid = mA === 0 || mB === 0
    const nx = C.normalX[i],
      ny = C.normalY[i]
    const r = rowOf[i]
    const o = MROW * r
    const pc = C.pointCount[i]
    ints[4 * r] = a
    ints[4 * r + 1] = b
    ints[4 * r + 2] = pc
    const ts = C.tangentSpeed[i]
    ints[4 * r + 3] = C.round[i] | (rigid ? SOFT_RIGID : 0) | (ts !== 0 ? TANGENT_SPEED : 0)
    tsp[r] = ts
    rows[o + NX] = nx
    rows[o + NY] = ny
    rows[o + MA] = mA
    rows[o + MB] = mB
    rows[o + IA] = iA
    rows[o + IB] = iB
    rows[o + MU] = C.friction[i]
    rows[o + PUSH] = soft[7] * pushScale[i]
    const tx = ny,
      ty = -nx
    for (let j = 0; j < C.pointCount[i]; j++) {
      const k = 2 * i + j
      const rAx = C.anchorAx[k],
        rAy = C.anchorAy[k],
        rBx = C.anchorBx[k],
        rBy = C.anchorBy[k]
      const rnA = rAx * ny - rAy * nx,
        rnB = rBx * ny - rBy * nx
      const kN = mA + mB + iA * rnA * rnA + iB * rnB * rnB
      rows[o + K11 + j] = kN
      const rtA = rAx * ty - rAy * tx,
        rtB = rBx * ty - rBy * tx
      const kT = mA + mB + iA * rtA * rtA + iB * rtB * rtB
      if (!warm) {
        C.normalImpulse[k] = 0
        C.tangentImpulse[k] = 0
      }
      const q = o + P0 + PSTRIDE * j
      rows[q + NRA] = rAx * nx + rAy * ny
      rows[q + NRB] = rBx * nx + rBy * ny
      rows[q + SEP] = C.separation[k]
      rows[q + NM] = kN > 0 ? 1 / kN : 0
      rows[q + TM] = kT > 0 ? 1 / kT : 0
      rows[q + NI] = C.normalImpulse[k]
      rows[q + TI] = C.tangentImpulse[k]
      rows[q + MNI] = 0
      rows[q + SI] = C.stepImpulse[k]
      rows[q + RNA] = rnA
      rows[q + RNB] = rnB
    }
    if (pc === 1) {
      // the unused second slot holds zeros, as a restored snapshot's does (snapshots keep only the
      // live points): otherwise a one-point manifold carries a stale impulse and separation
      // from when it had two, and a restored world differs from the original in bytes no step
      // reads (test/snapshot.test.js compares them)
      C.normalImpulse[2 * i + 1] = 0
      C.tangentImpulse[2 * i + 1] = 0
      C.separation[2 * i + 1] = 0
    } else if (pc === 2) {
      const q0 = o + P0,
        q1 = q0 + PSTRIDE
      const k11 = rows[o + K11],
        k22 = rows[o + K22]
      const k12 = mA + mB + iA * rows[q0 + RNA] * rows[q1 + RNA] + iB * rows[q0 + RNB] * rows[q1 + RNB]
      rows[o + K12] = k12
      const det = k11 * k22 - k12 * k12
      // block-solved only when K is well conditioned (the two points are not nearly the same
      // constraint); the test is scale-free, so it holds for the soft K/s_m as for K
      const ok = k11 * k11 < 1000 * det
      rows[o + W11] = ok ? k22 / det : 0
      rows[o + W22] = ok ? k11 / det : 0
      rows[o + W12] = ok ? k12 / det : 0
    }
  }
}

/**
 * After the substeps: the rows' accumulated impulses back to the contact store (the restitution
 * pass, the events and next step's warm start read them there).
 * @param {import('../src/world.js').PhysicsWorld} world
 */
function storeRows(world) {
  const C = world.contacts
  const R = world.resources.contactSolver
  storeRowImpulses(
    R.rows,
    R.ints,
    R.manifoldOf,
    C.normalImpulse,
    C.tangentImpulse,
    C.maxNormalImpulse,
    C.stepImpulse,
    C.awakeCount,
  )
}

/**
 * storeRows's loop, alone in its function (docs/architecture.md, "Hot loops").
 * @param {Float64Array} rows @param {Int32Array} ints @param {Int32Array} manifoldOf
 * @param {Float64Array} ni @param {Float64Array} ti @param {Float64Array} mni @param {Float64Array} si
 * @param {number} n
 */
function storeRowImpulses(rows, ints, manifoldOf, ni, ti, mni, si, n) {
  for (let i = 0; i < n; i++) {
    const pc = ints[4 * i + 2]
    const m = manifoldOf[i]
    for (let j = 0; j < pc; j++) {
      const k = 2 * m + j,
        q = MROW * i + P0 + PSTRIDE * j
      ni[k] = rows[q + NI]
      ti[k] = rows[q + TI]
      mni[k] = rows[q + MNI]
      si[k] = rows[q + SI]
    }
  }
}

/**
 * Whether the manifold row at o (pc points) holds no normal and no friction impulse.
 * @param {Float64Array} rows @param {number} o @param {number} pc
 */
function holdsNoImpulse(rows, o, pc) {
  const q0 = o + P0,
    q1 = q0 + PSTRIDE
  return (
    rows[q0 + NI] === 0 && rows[q0 + TI] === 0 && (pc === 1 || (rows[q1 + NI] === 0 && rows[q1 + TI] === 0))
  )
}

/** @param {import('../src/world.js').PhysicsWorld} world */
function warmStartContacts(world) {
  const R = world.resources.contactSolver
  if (world.contacts.awakeCount > 0) runSweep(R.team, R.B, JOB_WARM_START, COLORS, runRows)
}

/**
 * Rows [from, to) of one sweep (a job of src/solver/parallel.js): what the stepping thread runs,
 * and what each helper thread runs over its share of a colour.
 * @param {import('../src/solver/parallel.js').RowBuffers} B @param {number} job
 * @param {number} from @param {number} to
 */
export function runRows(B, job, from, to) {
  if (job === JOB_SOLVE) {
    sweepSoft(B.rows, B.ints, B.soft, B.vx, B.vy, B.w, B.dpx, B.dpy, B.dqc, B.dqs, B.tsp, from, to)
  } else if (job === JOB_RELAX) {
    sweepRigid(B.rows, B.ints, B.soft, B.vx, B.vy, B.w, B.dpx, B.dpy, B.dqc, B.dqs, B.tsp, from, to)
  } else if (job === JOB_WARM_START) {
    warmStartManifolds(B.rows, B.ints, B.vx, B.vy, B.w, from, to)
  }
}

/**
 * warmStartContacts's loop, alone in its function (docs/architecture.md, "Hot loops").
 * @param {Float64Array} rows @param {Int32Array} ints @param {Float64Array} vx @param {Float64Array} vy
 * @param {Float64Array} w @param {number} from @param {number} to the rows, [from, to)
 */
export function warmStartManifolds(rows, ints, vx, vy, w, from, to) {
  for (let i = from; i < to; i++) {
    const o = MROW * i
    const a = ints[4 * i],
      b = ints[4 * i + 1],
      pc = ints[4 * i + 2]
    // a manifold holding no impulse (a speculative one between neighbours) applies nothing
    if (holdsNoImpulse(rows, o, pc)) continue
    const mA = rows[o + MA],
      mB = rows[o + MB],
      iA = rows[o + IA],
      iB = rows[o + IB]
    const nx = rows[o + NX],
      ny = rows[o + NY]
    let vAx = vx[a],
      vAy = vy[a],
      wA = w[a],
      vBx = vx[b],
      vBy = vy[b],
      wB = w[b]
    // point 0, then point 1 of a two-point row, written out: as a loop over the points this took
    // about 20% longer (rain 1000's warm start, 7.1% → 5.9% of the step in the same profile)
    const q0 = o + P0
    const n0 = rows[q0 + NI],
      t0 = rows[q0 + TI]
    // P = λn·n + λt·t with t = (n_y, −n_x); r × P = λn·(r × n) + λt·(r × t)
    const Px = n0 * nx + t0 * ny
    const Py = n0 * ny - t0 * nx
    wA -= iA * (n0 * rows[q0 + RNA] - t0 * rows[q0 + NRA])
    vAx -= mA * Px
    vAy -= mA * Py
    wB += iB * (n0 * rows[q0 + RNB] - t0 * rows[q0 + NRB])
    vBx += mB * Px
    vBy += mB * Py
    if (pc === 2) {
      const q1 = q0 + PSTRIDE
      const n1 = rows[q1 + NI],
        t1 = rows[q1 + TI]
      const Qx = n1 * nx + t1 * ny
      const Qy = n1 * ny - t1 * nx
      wA -= iA * (n1 * rows[q1 + RNA] - t1 * rows[q1 + NRA])
      vAx -= mA * Qx
      vAy -= mA * Qy
      wB += iB * (n1 * rows[q1 + RNB] - t1 * rows[q1 + NRB])
      vBx += mB * Qx
      vBy += mB * Qy
    }
    vx[a] = vAx
    vy[a] = vAy
    w[a] = wA
    vx[b] = vBx
    vy[b] = vBy
    w[b] = wB
  }
}

/**
 * The biased pass of a substep: one Gauss–Seidel sweep over all contact points, soft points
 * pushed out at most maxPushout, speculative points closing at most their gap.
 * @param {import('../src/world.js').PhysicsWorld} world
 */
function solveSoft(world) {
  const R = world.resources.contactSolver
  if (world.contacts.awakeCount > 0) runSweep(R.team, R.B, JOB_SOLVE, COLORS, runRows)
}

/**
 * The relax pass of a substep: the same sweep with every point rigid (no bias, no softness), so
 * the push-out leaves no velocity behind; it records the substep's impulses (events).
 * @param {import('../src/world.js').PhysicsWorld} world
 */
function solveRigid(world) {
  const R = world.resources.contactSolver
  if (world.contacts.awakeCount > 0) runSweep(R.team, R.B, JOB_RELAX, COLORS, runRows)
}

// The two passes are two loops, not one loop told which pass it is in: a flag tested in the loop
// kept both passes' code live in one compiled function, and V8 compiled each pass's loop about 10%
// faster on its own (its branches on the flag folded away; pyramid 20 and 60 about 5% faster a
// step, rain 1000 and 4000, whose one-point rows have fewer such branches, about 1%; alternating
// processes, bit-identical). What the two share and can return as one value (a point's current
// separation, the row's rest test) is a small function V8 inlines into both; the rest is written
// out in each, the friction identically.

/**
 * A point's current separation from the motion since the step began (the ROW comment):
 * s = s₀ + n·(Δp_B − Δp_A) + (cos Δθ_B − 1)·(n·r_B) + sin Δθ_B·(r_B × n) − (the same for A).
 * @param {Float64Array} rows @param {number} q the point's first slot @param {number} dn n·(Δp_B − Δp_A)
 * @param {number} cA cos Δθ_A − 1 @param {number} qAs sin Δθ_A @param {number} cB @param {number} qBs
 */
function separationNow(rows, q, dn, cA, qAs, cB, qBs) {
  return (
    dn + cB * rows[q + NRB] + qBs * rows[q + RNB] - cA * rows[q + NRA] - qAs * rows[q + RNA] + rows[q + SEP]
  )
}

/**
 * Whether a row gets no impulse from this pass: all its points have a gap (speculative), hold no
 * impulse, and close their gaps no faster than within this substep, so each point's λ is clamped
 * to 0 and its friction bound μ·λ is 0 then (the velocities are unchanged either way). A settled
 * pile's neighbours side by side are such rows: about a third of a resting pyramid's.
 * @param {Float64Array} rows @param {number} o @param {number} pc @param {number} s0 @param {number} s1
 * @param {number} nx @param {number} ny @param {number} vAx @param {number} vAy @param {number} wA
 * @param {number} vBx @param {number} vBy @param {number} wB @param {number} invH
 */
function restsApart(rows, o, pc, s0, s1, nx, ny, vAx, vAy, wA, vBx, vBy, wB, invH) {
  if (!(s0 > 0 && (pc === 1 || s1 > 0) && holdsNoImpulse(rows, o, pc))) return false
  const q0 = o + P0,
    q1 = q0 + PSTRIDE
  const dvn = (vBx - vAx) * nx + (vBy - vAy) * ny
  return (
    dvn + wB * rows[q0 + RNB] - wA * rows[q0 + RNA] + s0 * invH >= 0 &&
    (pc === 1 || dvn + wB * rows[q1 + RNB] - wA * rows[q1 + RNA] + s1 * invH >= 0)
  )
}

/**
 * solveSoft's loop over rows [0, n), alone in its function (docs/architecture.md, "Hot loops").
 * @param {Float64Array} rows @param {Int32Array} ints @param {Float64Array} soft
 * @param {Float64Array} vx @param {Float64Array} vy @param {Float64Array} w @param {Float64Array} dpx
 * @param {Float64Array} dpy @param {Float64Array} dqc @param {Float64Array} dqs
 * @param {Float64Array} tsp each row's tangent speed (read only for rows flagged TANGENT_SPEED)
 * @param {number} from @param {number} to the rows swept, [from, to)
 */
export function sweepSoft(rows, ints, soft, vx, vy, w, dpx, dpy, dqc, dqs, tsp, from, to) {
  for (let i = from; i < to; i++) {
    // 1/h and maxPushout were copied with the softness (a setting read here, a double field, is
    // two dependent loads at every row)
    const invH = soft[6],
      maxPush = soft[7]
    const o = MROW * i
    const a = ints[4 * i],
      b = ints[4 * i + 1],
      pc = ints[4 * i + 2],
      round = ints[4 * i + 3]
    const mA = rows[o + MA],
      mB = rows[o + MB],
      iA = rows[o + IA],
      iB = rows[o + IB]
    const nx = rows[o + NX],
      ny = rows[o + NY]
    // the normal weighted by each body's inverse mass, off the chain of dependent operations
    // that runs through the velocities (every impulse below is λ times a row constant)
    const mAnx = mA * nx,
      mAny = mA * ny,
      mBnx = mB * nx,
      mBny = mB * ny
    let vAx = vx[a],
      vAy = vy[a],
      wA = w[a],
      vBx = vx[b],
      vBy = vy[b],
      wB = w[b]
    // A disc's support point along the normal does not turn with the disc, so its anchor is not
    // rotated when measuring the current separation (a fast-spinning ball would otherwise look
    // farther from a wall than it is and sink into it).
    const cA = round & 1 ? 0 : dqc[a] - 1,
      qAs = round & 1 ? 0 : dqs[a],
      cB = round & 2 ? 0 : dqc[b] - 1,
      qBs = round & 2 ? 0 : dqs[b]
    const ddx = dpx[b] - dpx[a],
      ddy = dpy[b] - dpy[a]
    const so = round & SOFT_RIGID ? 3 : 0
    const biasRate = soft[so],
      softMass = soft[so + 1],
      softImpulse = soft[so + 2]
    const maxPushI = rows[o + PUSH]
    // the points' current separations, measured once for the rest test and the sweep
    const dn = ddx * nx + ddy * ny
    const q0 = o + P0,
      q1 = q0 + PSTRIDE
    const s0 = separationNow(rows, q0, dn, cA, qAs, cB, qBs)
    const s1 = pc === 2 ? separationNow(rows, q1, dn, cA, qAs, cB, qBs) : 0
    if (restsApart(rows, o, pc, s0, s1, nx, ny, vAx, vAy, wA, vBx, vBy, wB, invH)) continue
    // Two points that are both rigid in this pass (speculative) are solved together (Box2D v2's
    // block solver: the 2×2 LCP by enumeration). One after the other, the first point's impulse
    // spins a flat box that hits at speed and the second cannot undo it in one sweep: a box
    // falling flat at 1,000 m/s left spinning at 79 rad/s, at 10,000 m/s it bounced back at
    // 644 m/s with e = 0.
    let blocked = false
    if (pc === 2) {
      // per point: speculative (close at most the gap, rigid) or soft
      const soft0 = s0 <= 0,
        soft1 = s1 <= 0
      if (soft0 === soft1) {
        const dvn = (vBx - vAx) * nx + (vBy - vAy) * ny
        const vn0 = dvn + wB * rows[q0 + RNB] - wA * rows[q0 + RNA]
        // Soft points are solved together only when both separate faster than any push-out can
        // make them (the warm start re-applied an impact's impulse); at rest the sequential sweep
        // settles piles better (pyramid 20: 1.9 cm sequential, 3.0 cm as blocks). Tested before
        // K is built, and the second point's speed only when the first's passes: a resting
        // pile's biased pass never needs either.
        const vn1 = !soft0 || vn0 > maxPush ? dvn + wB * rows[q1 + RNB] - wA * rows[q1 + RNA] : 0
        if (!soft0 || (vn0 > maxPush && vn1 > maxPush)) {
          const msc = soft0 ? softMass : 1,
            isc = soft0 ? softImpulse : 0
          const bias0 = s0 > 0 ? s0 * invH : soft0 ? Math.max(biasRate * s0, -maxPushI) : 0
          const bias1 = s1 > 0 ? s1 * invH : soft1 ? Math.max(biasRate * s1, -maxPushI) : 0
          // K/massScale: the soft constraint is the rigid one with a scaled mass matrix
          // (Δλ = −s_m·K⁻¹(v_n + bias) − s_i·λ  ⇔  (K/s_m)·λ_new = (K/s_m)·λ − (v_n + bias) − (s_i/s_m)·K·λ),
          // so (K/s_m)⁻¹ = s_m·K⁻¹; K⁻¹ and its conditioning were computed once for the step
          if (rows[o + W11] > 0) {
            blocked = true
            const ims = soft0 ? 1 / softMass : 1
            const k11 = rows[o + K11] * ims,
              k22 = rows[o + K22] * ims,
              k12 = rows[o + K12] * ims
            const a0 = rows[q0 + NI],
              a1 = rows[q1 + NI]
            // b = v_n + bias − (1 − s_i)·(K/s_m)·a: the velocities with the old impulses taken out
            const keep = 1 - isc
            const b0 = vn0 + bias0 - keep * (k11 * a0 + k12 * a1)
            const b1 = vn1 + bias1 - keep * (k12 * a0 + k22 * a1)
            // both points push: x = −(K/s_m)⁻¹·b
            let x0 = -msc * (rows[o + W11] * b0 - rows[o + W12] * b1)
            let x1 = -msc * (rows[o + W22] * b1 - rows[o + W12] * b0)
            if (!(x0 >= 0 && x1 >= 0)) {
              // only the first pushes; the second separates (1/k11 of K/s_m is s_m·NM)
              x0 = -msc * rows[q0 + NM] * b0
              x1 = 0
              if (!(x0 >= 0 && k12 * x0 + b1 >= 0)) {
                // only the second pushes
                x0 = 0
                x1 = -msc * rows[q1 + NM] * b1
                if (!(x1 >= 0 && k12 * x1 + b0 >= 0)) {
                  // neither pushes (both separate), else no solution: keep the old impulses
                  if (b0 >= 0 && b1 >= 0) x0 = x1 = 0
                  else {
                    x0 = a0
                    x1 = a1
                  }
                }
              }
            }
            const d0 = x0 - a0,
              d1 = x1 - a1
            rows[q0 + NI] = x0
            rows[q1 + NI] = x1
            if (d0 > rows[q0 + MNI]) rows[q0 + MNI] = d0
            if (d1 > rows[q1 + MNI]) rows[q1 + MNI] = d1
            const d = d0 + d1
            vAx -= d * mAnx
            vAy -= d * mAny
            wA -= iA * (d0 * rows[q0 + RNA] + d1 * rows[q1 + RNA])
            vBx += d * mBnx
            vBy += d * mBny
            wB += iB * (d0 * rows[q0 + RNB] + d1 * rows[q1 + RNB])
          }
        }
      }
    }
    // The points one after the other (not blocked): normal impulses, then friction. Written out
    // point by point, not looped over the points: the loop form took about 15% longer on rain
    // 1000's one-point rows and 8% on pyramid 20's two-point ones (the sweep against detection
    // and prepare in the same profile; bit-identical results).
    if (!blocked) {
      // point 0
      {
        let bias = 0
        let massScale = 1
        let impulseScale = 0
        if (s0 > 0) {
          bias = s0 * invH // speculative: close at most the gap
        } else {
          bias = Math.max(biasRate * s0, -maxPushI)
          massScale = softMass
          impulseScale = softImpulse
        }
        const rnA = rows[q0 + RNA],
          rnB = rows[q0 + RNB]
        const iArnA = iA * rnA,
          iBrnB = iB * rnB
        const vn = (vBx - vAx) * nx + (vBy - vAy) * ny + (wB * rnB - wA * rnA)
        const old = rows[q0 + NI]
        let lambda = -rows[q0 + NM] * massScale * (vn + bias) - impulseScale * old
        const acc = old + lambda > 0 ? old + lambda : 0
        lambda = acc - old
        rows[q0 + NI] = acc
        if (lambda > rows[q0 + MNI]) rows[q0 + MNI] = lambda
        vAx -= lambda * mAnx
        vAy -= lambda * mAny
        wA -= lambda * iArnA
        vBx += lambda * mBnx
        vBy += lambda * mBny
        wB += lambda * iBrnB
      }
      // point 1
      if (pc === 2) {
        let bias = 0
        let massScale = 1
        let impulseScale = 0
        if (s1 > 0) {
          bias = s1 * invH
        } else {
          bias = Math.max(biasRate * s1, -maxPushI)
          massScale = softMass
          impulseScale = softImpulse
        }
        const rnA = rows[q1 + RNA],
          rnB = rows[q1 + RNB]
        const iArnA = iA * rnA,
          iBrnB = iB * rnB
        const vn = (vBx - vAx) * nx + (vBy - vAy) * ny + (wB * rnB - wA * rnA)
        const old = rows[q1 + NI]
        let lambda = -rows[q1 + NM] * massScale * (vn + bias) - impulseScale * old
        const acc = old + lambda > 0 ? old + lambda : 0
        lambda = acc - old
        rows[q1 + NI] = acc
        if (lambda > rows[q1 + MNI]) rows[q1 + MNI] = lambda
        vAx -= lambda * mAnx
        vAy -= lambda * mAny
        wA -= lambda * iArnA
        vBx += lambda * mBnx
        vBy += lambda * mBny
        wB += lambda * iBrnB
      }
    }
    const mu = rows[o + MU]
    // a conveyor's friction drives (v_B − v_A)·t toward −tangentSpeed (ContactStore.tangentSpeed);
    // other rows subtract +0, which leaves every bit of vt as it was
    const drive = round & TANGENT_SPEED ? -tsp[i] : 0
    const tx = ny,
      ty = -nx
    // friction, point 0, then point 1
    {
      const rtA = -rows[q0 + NRA],
        rtB = -rows[q0 + NRB]
      const iArtA = iA * rtA,
        iBrtB = iB * rtB
      const vt = (vBx - vAx) * tx + (vBy - vAy) * ty + (wB * rtB - wA * rtA)
      const maxF = mu * rows[q0 + NI]
      const old = rows[q0 + TI]
      let acc = old - rows[q0 + TM] * (vt - drive)
      if (acc > maxF) acc = maxF
      else if (acc < -maxF) acc = -maxF
      const lambda = acc - old
      rows[q0 + TI] = acc
      vAx -= lambda * mAny
      vAy += lambda * mAnx
      wA -= lambda * iArtA
      vBx += lambda * mBny
      vBy -= lambda * mBnx
      wB += lambda * iBrtB
    }
    if (pc === 2) {
      const rtA = -rows[q1 + NRA],
        rtB = -rows[q1 + NRB]
      const iArtA = iA * rtA,
        iBrtB = iB * rtB
      const vt = (vBx - vAx) * tx + (vBy - vAy) * ty + (wB * rtB - wA * rtA)
      const maxF = mu * rows[q1 + NI]
      const old = rows[q1 + TI]
      let acc = old - rows[q1 + TM] * (vt - drive)
      if (acc > maxF) acc = maxF
      else if (acc < -maxF) acc = -maxF
      const lambda = acc - old
      rows[q1 + TI] = acc
      vAx -= lambda * mAny
      vAy += lambda * mAnx
      wA -= lambda * iArtA
      vBx += lambda * mBny
      vBy -= lambda * mBnx
      wB += lambda * iBrtB
    }
    vx[a] = vAx
    vy[a] = vAy
    w[a] = wA
    vx[b] = vBx
    vy[b] = vBy
    w[b] = wB
  }
}

/**
 * solveRigid's loop over rows [0, n), alone in its function (docs/architecture.md, "Hot loops").
 * Every point is rigid: a speculative one closes at most its gap, a touching one takes no bias,
 * and a two-point row is solved as a block whenever its K is well conditioned.
 * @param {Float64Array} rows @param {Int32Array} ints @param {Float64Array} soft
 * @param {Float64Array} vx @param {Float64Array} vy @param {Float64Array} w @param {Float64Array} dpx
 * @param {Float64Array} dpy @param {Float64Array} dqc @param {Float64Array} dqs
 * @param {Float64Array} tsp each row's tangent speed (read only for rows flagged TANGENT_SPEED)
 * @param {number} from @param {number} to the rows swept, [from, to)
 */
export function sweepRigid(rows, ints, soft, vx, vy, w, dpx, dpy, dqc, dqs, tsp, from, to) {
  for (let i = from; i < to; i++) {
    const invH = soft[6]
    const o = MROW * i
    const a = ints[4 * i],
      b = ints[4 * i + 1],
      pc = ints[4 * i + 2],
      round = ints[4 * i + 3]
    const mA = rows[o + MA],
      mB = rows[o + MB],
      iA = rows[o + IA],
      iB = rows[o + IB]
    const nx = rows[o + NX],
      ny = rows[o + NY]
    const mAnx = mA * nx,
      mAny = mA * ny,
      mBnx = mB * nx,
      mBny = mB * ny
    let vAx = vx[a],
      vAy = vy[a],
      wA = w[a],
      vBx = vx[b],
      vBy = vy[b],
      wB = w[b]
    const cA = round & 1 ? 0 : dqc[a] - 1,
      qAs = round & 1 ? 0 : dqs[a],
      cB = round & 2 ? 0 : dqc[b] - 1,
      qBs = round & 2 ? 0 : dqs[b]
    const ddx = dpx[b] - dpx[a],
      ddy = dpy[b] - dpy[a]
    const dn = ddx * nx + ddy * ny
    const q0 = o + P0,
      q1 = q0 + PSTRIDE
    const s0 = separationNow(rows, q0, dn, cA, qAs, cB, qBs)
    const s1 = pc === 2 ? separationNow(rows, q1, dn, cA, qAs, cB, qBs) : 0
    if (restsApart(rows, o, pc, s0, s1, nx, ny, vAx, vAy, wA, vBx, vBy, wB, invH)) continue
    let blocked = false
    // the 2×2 LCP by enumeration (sweepSoft), with K itself: no softness scales it here
    if (pc === 2 && rows[o + W11] > 0) {
      blocked = true
      const dvn = (vBx - vAx) * nx + (vBy - vAy) * ny
      const vn0 = dvn + wB * rows[q0 + RNB] - wA * rows[q0 + RNA]
      const vn1 = dvn + wB * rows[q1 + RNB] - wA * rows[q1 + RNA]
      const bias0 = s0 > 0 ? s0 * invH : 0
      const bias1 = s1 > 0 ? s1 * invH : 0
      const k11 = rows[o + K11],
        k22 = rows[o + K22],
        k12 = rows[o + K12]
      const a0 = rows[q0 + NI],
        a1 = rows[q1 + NI]
      const b0 = vn0 + bias0 - (k11 * a0 + k12 * a1)
      const b1 = vn1 + bias1 - (k12 * a0 + k22 * a1)
      let x0 = -(rows[o + W11] * b0 - rows[o + W12] * b1)
      let x1 = -(rows[o + W22] * b1 - rows[o + W12] * b0)
      if (!(x0 >= 0 && x1 >= 0)) {
        x0 = -rows[q0 + NM] * b0
        x1 = 0
        if (!(x0 >= 0 && k12 * x0 + b1 >= 0)) {
          x0 = 0
          x1 = -rows[q1 + NM] * b1
          if (!(x1 >= 0 && k12 * x1 + b0 >= 0)) {
            if (b0 >= 0 && b1 >= 0) x0 = x1 = 0
            else {
              x0 = a0
              x1 = a1
            }
          }
        }
      }
      const d0 = x0 - a0,
        d1 = x1 - a1
      rows[q0 + NI] = x0
      rows[q1 + NI] = x1
      // after the relax pass, the step impulse holds what the substeps applied (events)
      rows[q0 + SI] += x0
      rows[q1 + SI] += x1
      if (d0 > rows[q0 + MNI]) rows[q0 + MNI] = d0
      if (d1 > rows[q1 + MNI]) rows[q1 + MNI] = d1
      const d = d0 + d1
      vAx -= d * mAnx
      vAy -= d * mAny
      wA -= iA * (d0 * rows[q0 + RNA] + d1 * rows[q1 + RNA])
      vBx += d * mBnx
      vBy += d * mBny
      wB += iB * (d0 * rows[q0 + RNB] + d1 * rows[q1 + RNB])
    }
    if (!blocked) {
      // point 0
      {
        const bias = s0 > 0 ? s0 * invH : 0
        const rnA = rows[q0 + RNA],
          rnB = rows[q0 + RNB]
        const iArnA = iA * rnA,
          iBrnB = iB * rnB
        const vn = (vBx - vAx) * nx + (vBy - vAy) * ny + (wB * rnB - wA * rnA)
        const old = rows[q0 + NI]
        let lambda = -rows[q0 + NM] * (vn + bias)
        const acc = old + lambda > 0 ? old + lambda : 0
        lambda = acc - old
        rows[q0 + NI] = acc
        rows[q0 + SI] += acc
        if (lambda > rows[q0 + MNI]) rows[q0 + MNI] = lambda
        vAx -= lambda * mAnx
        vAy -= lambda * mAny
        wA -= lambda * iArnA
        vBx += lambda * mBnx
        vBy += lambda * mBny
        wB += lambda * iBrnB
      }
      // point 1
      if (pc === 2) {
        const bias = s1 > 0 ? s1 * invH : 0
        const rnA = rows[q1 + RNA],
          rnB = rows[q1 + RNB]
        const iArnA = iA * rnA,
          iBrnB = iB * rnB
        const vn = (vBx - vAx) * nx + (vBy - vAy) * ny + (wB * rnB - wA * rnA)
        const old = rows[q1 + NI]
        let lambda = -rows[q1 + NM] * (vn + bias)
        const acc = old + lambda > 0 ? old + lambda : 0
        lambda = acc - old
        rows[q1 + NI] = acc
        rows[q1 + SI] += acc
        if (lambda > rows[q1 + MNI]) rows[q1 + MNI] = lambda
        vAx -= lambda * mAnx
        vAy -= lambda * mAny
        wA -= lambda * iArnA
        vBx += lambda * mBnx
        vBy += lambda * mBny
        wB += lambda * iBrnB
      }
    }
    const mu = rows[o + MU]
    // a conveyor's friction drives (v_B − v_A)·t toward −tangentSpeed (ContactStore.tangentSpeed);
    // other rows subtract +0, which leaves every bit of vt as it was
    const drive = round & TANGENT_SPEED ? -tsp[i] : 0
    const tx = ny,
      ty = -nx
    // friction, point 0, then point 1 (as in sweepSoft)
    {
      const rtA = -rows[q0 + NRA],
        rtB = -rows[q0 + NRB]
      const iArtA = iA * rtA,
        iBrtB = iB * rtB
      const vt = (vBx - vAx) * tx + (vBy - vAy) * ty + (wB * rtB - wA * rtA)
      const maxF = mu * rows[q0 + NI]
      const old = rows[q0 + TI]
      let acc = old - rows[q0 + TM] * (vt - drive)
      if (acc > maxF) acc = maxF
      else if (acc < -maxF) acc = -maxF
      const lambda = acc - old
      rows[q0 + TI] = acc
      vAx -= lambda * mAny
      vAy += lambda * mAnx
      wA -= lambda * iArtA
      vBx += lambda * mBny
      vBy -= lambda * mBnx
      wB += lambda * iBrtB
    }
    if (pc === 2) {
      const rtA = -rows[q1 + NRA],
        rtB = -rows[q1 + NRB]
      const iArtA = iA * rtA,
        iBrtB = iB * rtB
      const vt = (vBx - vAx) * tx + (vBy - vAy) * ty + (wB * rtB - wA * rtA)
      const maxF = mu * rows[q1 + NI]
      const old = rows[q1 + TI]
      let acc = old - rows[q1 + TM] * (vt - drive)
      if (acc > maxF) acc = maxF
      else if (acc < -maxF) acc = -maxF
      const lambda = acc - old
      rows[q1 + TI] = acc
      vAx -= lambda * mAny
      vAy += lambda * mAnx
      wA -= lambda * iArtA
      vBx += lambda * mBny
      vBy -= lambda * mBnx
      wB += lambda * iBrtB
    }
    vx[a] = vAx
    vy[a] = vAy
    w[a] = wA
    vx[b] = vBx
    vy[b] = vBy
    w[b] = wB
  }
}

/**
 * Restitution pass (Box2D v3): for points that approached faster than the threshold and took an
 * impulse, drive the normal velocity to −e·v_approach, keeping the accumulated impulse ≥ 0.
 * @param {import('../src/world.js').PhysicsWorld} world
 */
function applyRestitution(world) {
  const C = world.contacts
  const c = world.components
  const R = world.resources.contactSolver
  // the threshold is per manifold: the min of the two bodies' (materials)
  bounceRows(
    R.rows,
    R.ints,
    R.manifoldOf,
    C.restitution,
    C.restitutionThreshold,
    C.relativeVelocity,
    c.Velocity.x,
    c.Velocity.y,
    c.AngularVelocity.value,
    C.awakeCount,
  )
  storeRows(world)
}

/**
 * applyRestitution's loop, alone in its function (docs/architecture.md, "Hot loops").
 * @param {Float64Array} rows @param {Int32Array} ints @param {Int32Array} manifoldOf each row's manifold
 * @param {Float64Array} restitution
 * @param {Float64Array} threshold @param {Float64Array} rv @param {Float64Array} vx @param {Float64Array} vy
 * @param {Float64Array} w @param {number} n
 */
function bounceRows(rows, ints, manifoldOf, restitution, threshold, rv, vx, vy, w, n) {
  for (let i = 0; i < n; i++) {
    const m = manifoldOf[i]
    const e = restitution[m]
    if (e === 0) continue
    const vmin = threshold[m]
    const o = MROW * i
    const a = ints[4 * i],
      b = ints[4 * i + 1],
      pc = ints[4 * i + 2]
    const mA = rows[o + MA],
      mB = rows[o + MB],
      iA = rows[o + IA],
      iB = rows[o + IB]
    const nx = rows[o + NX],
      ny = rows[o + NY]
    let vAx = vx[a],
      vAy = vy[a],
      wA = w[a],
      vBx = vx[b],
      vBy = vy[b],
      wB = w[b]
    for (let j = 0; j < pc; j++) {
      const k = 2 * m + j,
        q = o + P0 + PSTRIDE * j
      if (rv[k] > -vmin || rows[q + MNI] === 0) continue
      const rnA = rows[q + RNA],
        rnB = rows[q + RNB]
      const vn = (vBx - vAx) * nx + (vBy - vAy) * ny + wB * rnB - wA * rnA
      const old = rows[q + NI]
      let lambda = -rows[q + NM] * (vn + e * rv[k])
      const acc = old + lambda > 0 ? old + lambda : 0
      lambda = acc - old
      rows[q + NI] = acc
      rows[q + SI] += lambda // the bounce's share of the step's impulse (begin events report it)
      if (lambda > rows[q + MNI]) rows[q + MNI] = lambda
      vAx -= mA * lambda * nx
      vAy -= mA * lambda * ny
      wA -= iA * lambda * rnA
      vBx += mB * lambda * nx
      vBy += mB * lambda * ny
      wB += iB * lambda * rnB
    }
    vx[a] = vAx
    vy[a] = vAy
    w[a] = wA
    vx[b] = vBx
    vy[b] = vBy
    w[b] = wB
  }
}
