import { emitContactEvents } from '../src/collision/events.js'
import { defineSystem, Phase } from '../src/pipeline.js'
import { softness, writeSoftness } from '../src/solver/softness.js'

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
 * loaded contacts are stiffened further (see prepareContacts: load-aware stiffness).
 * Current separation is measured from the displacement and rotation since the step began
 * (world.solverBodies), s = n·(Δp_B − Δp_A + q_B·r_B − q_A·r_A) + (s0 − n·(r_B − r_A)), so the
 * contacts stay correct through the substeps without re-running collision.
 * A speculative point (s > 0) lets the bodies approach by at most s during the substep.
 * Coulomb friction: |λ_t| ≤ μ·λ_n per point, tangent t = (n_y, −n_x).
 *
 * Reads world.contacts (the awake manifolds, [0, awakeCount)), Mass; writes Velocity, AngularVelocity, contact impulses,
 * world.events (begin/end, through src/collision/events.js).
 */
export const solveContacts = defineSystem({
  name: 'solveContacts',
  phase: Phase.Substep,
  requires: ['contacts'],
  stages: {
    prepare: prepareContacts,
    warmStart: warmStartContacts,
    solve(world, h) {
      solve(world, h, true)
    },
    relax(world, h) {
      solve(world, h, false)
    },
    restitution: applyRestitution,
    storeImpulses: emitContactEvents,
  },
})

/** Target resting deflection of a loaded contact, as a fraction of the linear slop. */
const LOAD_DEFLECTION = 0.25
/**
 * A contact may soften by at most 5% a step (it stiffens at once). Softening at once made the
 * stiffness follow every flicker of the load, and the chatter kept the top of a 20-box pyramid
 * moving above the sleep speed forever; ramping the stiffening instead let a 100 kg box rock on
 * a 1 kg one (both measured).
 */
const SOFTEN_PER_STEP = 0.95

/** @param {import('../src/world.js').PhysicsWorld} world @param {number} h */
function prepareContacts(world, h) {
  const C = world.contacts
  const S = world.settings
  const { invMass, invInertia } = world.components.Mass
  const hz = Math.min(S.contactHertz, 0.25 / h)
  const [br, ms, is] = softness(hz, S.contactDampingRatio, h)
  const maxHz = 0.25 / h
  const [sbr, sms, sis] = softness(Math.min(2 * hz, maxHz), S.contactDampingRatio, h)
  const soft = new Float64Array(3) // one scratch per step for the stiffened contacts
  const warm = S.warmStarting
  for (let i = 0; i < C.awakeCount; i++) {
    const a = C.bodyA[i],
      b = C.bodyB[i]
    // [0, awakeCount): every dynamic body here is awake (detection wakes a sleeping body before
    // the solve when an awake one may reach it); sleeping contacts lie beyond and are not solved
    const mA = invMass[a],
      iA = invInertia[a]
    const mB = invMass[b],
      iB = invInertia[b]
    C.invMassA[i] = mA
    C.invIA[i] = iA
    C.invMassB[i] = mB
    C.invIB[i] = iB
    const rigid = mA === 0 || mB === 0
    // Load-aware stiffness (a bitphys decision, beyond Box2D v3). A soft contact is a spring
    // k = m_eff·ω² whose resting deflection is a/ω², where a = λ/(h·m_eff) is the acceleration
    // its load would give the pair (λ: last step's normal impulse per substep, m_eff = 1/(m_A⁻¹ +
    // m_B⁻¹)). At a fixed 30 Hz a 10-box stack sinks 3 cm and a 100 kg box on a 1 kg box 4 cm.
    // So ω is raised until the deflection is ≤ ¼ linear slop, never above ¼ of the substep rate
    // (the soft step's stability rule). Unloaded and lightly loaded contacts keep contactHertz;
    // like a Hertzian contact, it stiffens with load.
    let load = 0
    for (let j = 0; j < C.pointCount[i]; j++) load += C.normalImpulse[2 * i + j]
    const base = rigid ? Math.min(2 * hz, maxHz) : hz
    const needed = Math.sqrt((load * (mA + mB)) / h / (LOAD_DEFLECTION * S.linearSlop)) / (2 * Math.PI)
    const target = warm ? Math.min(Math.max(needed, base), maxHz) : base
    const prevHz = C.hertz[i]
    const f = prevHz > 0 ? Math.max(base, target, prevHz * SOFTEN_PER_STEP) : base
    C.hertz[i] = f
    if (f === base) {
      C.biasRate[i] = rigid ? sbr : br
      C.massScale[i] = rigid ? sms : ms
      C.impulseScale[i] = rigid ? sis : is
    } else {
      writeSoftness(soft, 0, f, S.contactDampingRatio, h)
      C.biasRate[i] = soft[0]
      C.massScale[i] = soft[1]
      C.impulseScale[i] = soft[2]
    }
    const nx = C.normalX[i],
      ny = C.normalY[i]
    const tx = ny,
      ty = -nx
    for (let j = 0; j < C.pointCount[i]; j++) {
      const k = 2 * i + j
      const rAx = C.anchorAx[k],
        rAy = C.anchorAy[k],
        rBx = C.anchorBx[k],
        rBy = C.anchorBy[k]
      C.adjustedSeparation[k] = C.separation[k] - ((rBx - rAx) * nx + (rBy - rAy) * ny)
      const rnA = rAx * ny - rAy * nx,
        rnB = rBx * ny - rBy * nx
      const kN = mA + mB + iA * rnA * rnA + iB * rnB * rnB
      C.normalMass[k] = kN > 0 ? 1 / kN : 0
      const rtA = rAx * ty - rAy * tx,
        rtB = rBx * ty - rBy * tx
      const kT = mA + mB + iA * rtA * rtA + iB * rtB * rtB
      C.tangentMass[k] = kT > 0 ? 1 / kT : 0
      C.maxNormalImpulse[k] = 0
      if (!warm) {
        C.normalImpulse[k] = 0
        C.tangentImpulse[k] = 0
      }
    }
  }
}

/** @param {import('../src/world.js').PhysicsWorld} world */
function warmStartContacts(world) {
  const C = world.contacts
  const c = world.components
  const vx = c.Velocity.x,
    vy = c.Velocity.y,
    w = c.AngularVelocity.value
  const bodyA = C.bodyA,
    bodyB = C.bodyB,
    pcs = C.pointCount
  const nxs = C.normalX,
    nys = C.normalY
  const aax = C.anchorAx,
    aay = C.anchorAy,
    abx = C.anchorBx,
    aby = C.anchorBy
  const ni = C.normalImpulse,
    ti = C.tangentImpulse
  const imA = C.invMassA,
    imB = C.invMassB,
    iiA = C.invIA,
    iiB = C.invIB
  for (let i = 0; i < C.awakeCount; i++) {
    const a = bodyA[i],
      b = bodyB[i]
    const mA = imA[i],
      mB = imB[i],
      iA = iiA[i],
      iB = iiB[i]
    const nx = nxs[i],
      ny = nys[i]
    let vAx = vx[a],
      vAy = vy[a],
      wA = w[a],
      vBx = vx[b],
      vBy = vy[b],
      wB = w[b]
    for (let j = 0; j < pcs[i]; j++) {
      const k = 2 * i + j
      // P = λn·n + λt·t with t = (n_y, −n_x)
      const Px = ni[k] * nx + ti[k] * ny
      const Py = ni[k] * ny - ti[k] * nx
      wA -= iA * (aax[k] * Py - aay[k] * Px)
      vAx -= mA * Px
      vAy -= mA * Py
      wB += iB * (abx[k] * Py - aby[k] * Px)
      vBx += mB * Px
      vBy += mB * Py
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
 * One Gauss–Seidel sweep over all contact points: normal constraints, then friction.
 * @param {import('../src/world.js').PhysicsWorld} world @param {number} h @param {boolean} useBias
 */
function solve(world, h, useBias) {
  const C = world.contacts
  const S = world.settings
  const c = world.components
  const vx = c.Velocity.x,
    vy = c.Velocity.y,
    w = c.AngularVelocity.value
  const { dpx, dpy, dqc, dqs } = world.solverBodies
  const bodyA = C.bodyA,
    bodyB = C.bodyB,
    pcs = C.pointCount
  const nxs = C.normalX,
    nys = C.normalY,
    fric = C.friction
  const aax = C.anchorAx,
    aay = C.anchorAy,
    abx = C.anchorBx,
    aby = C.anchorBy
  const adj = C.adjustedSeparation,
    nm = C.normalMass,
    tm = C.tangentMass
  const ni = C.normalImpulse,
    ti = C.tangentImpulse,
    mni = C.maxNormalImpulse
  const imA = C.invMassA,
    imB = C.invMassB,
    iiA = C.invIA,
    iiB = C.invIB
  const brs = C.biasRate,
    mss = C.massScale,
    iss = C.impulseScale
  const rounds = C.round
  const invH = 1 / h
  const maxPush = S.maxPushout
  for (let i = 0; i < C.awakeCount; i++) {
    const a = bodyA[i],
      b = bodyB[i]
    const mA = imA[i],
      mB = imB[i],
      iA = iiA[i],
      iB = iiB[i]
    const nx = nxs[i],
      ny = nys[i]
    let vAx = vx[a],
      vAy = vy[a],
      wA = w[a],
      vBx = vx[b],
      vBy = vy[b],
      wB = w[b]
    // A disc's support point along the normal does not turn with the disc, so its anchor is not
    // rotated when measuring the current separation (a fast-spinning ball would otherwise look
    // farther from a wall than it is and sink into it).
    const round = rounds[i]
    const qAc = round & 1 ? 1 : dqc[a],
      qAs = round & 1 ? 0 : dqs[a],
      qBc = round & 2 ? 1 : dqc[b],
      qBs = round & 2 ? 0 : dqs[b]
    const ddx = dpx[b] - dpx[a],
      ddy = dpy[b] - dpy[a]
    const biasRate = brs[i],
      softMass = mss[i],
      softImpulse = iss[i]
    const pc = pcs[i]
    for (let j = 0; j < pc; j++) {
      const k = 2 * i + j
      const rAx = aax[k],
        rAy = aay[k],
        rBx = abx[k],
        rBy = aby[k]
      // current separation from the motion since the step began
      const prAx = qAc * rAx - qAs * rAy,
        prAy = qAs * rAx + qAc * rAy
      const prBx = qBc * rBx - qBs * rBy,
        prBy = qBs * rBx + qBc * rBy
      const s = (ddx + prBx - prAx) * nx + (ddy + prBy - prAy) * ny + adj[k]
      let bias = 0
      let massScale = 1
      let impulseScale = 0
      if (s > 0) {
        bias = s * invH // speculative: close at most the gap
      } else if (useBias) {
        bias = Math.max(biasRate * s, -maxPush)
        massScale = softMass
        impulseScale = softImpulse
      }
      const dvx = vBx - wB * rBy - vAx + wA * rAy
      const dvy = vBy + wB * rBx - vAy - wA * rAx
      const vn = dvx * nx + dvy * ny
      const old = ni[k]
      let lambda = -nm[k] * massScale * (vn + bias) - impulseScale * old
      const acc = old + lambda > 0 ? old + lambda : 0
      lambda = acc - old
      ni[k] = acc
      if (lambda > mni[k]) mni[k] = lambda
      const Px = lambda * nx,
        Py = lambda * ny
      vAx -= mA * Px
      vAy -= mA * Py
      wA -= iA * (rAx * Py - rAy * Px)
      vBx += mB * Px
      vBy += mB * Py
      wB += iB * (rBx * Py - rBy * Px)
    }
    const mu = fric[i]
    const tx = ny,
      ty = -nx
    for (let j = 0; j < pc; j++) {
      const k = 2 * i + j
      const rAx = aax[k],
        rAy = aay[k],
        rBx = abx[k],
        rBy = aby[k]
      const dvx = vBx - wB * rBy - vAx + wA * rAy
      const dvy = vBy + wB * rBx - vAy - wA * rAx
      const vt = dvx * tx + dvy * ty
      const maxF = mu * ni[k]
      const old = ti[k]
      let acc = old - tm[k] * vt
      if (acc > maxF) acc = maxF
      else if (acc < -maxF) acc = -maxF
      const lambda = acc - old
      ti[k] = acc
      const Px = lambda * tx,
        Py = lambda * ty
      vAx -= mA * Px
      vAy -= mA * Py
      wA -= iA * (rAx * Py - rAy * Px)
      vBx += mB * Px
      vBy += mB * Py
      wB += iB * (rBx * Py - rBy * Px)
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
  const threshold = world.settings.restitutionThreshold
  const c = world.components
  const vx = c.Velocity.x,
    vy = c.Velocity.y,
    w = c.AngularVelocity.value
  const ni = C.normalImpulse,
    nm = C.normalMass,
    rv = C.relativeVelocity,
    mni = C.maxNormalImpulse
  for (let i = 0; i < C.awakeCount; i++) {
    const e = C.restitution[i]
    if (e === 0) continue
    const a = C.bodyA[i],
      b = C.bodyB[i]
    const mA = C.invMassA[i],
      mB = C.invMassB[i],
      iA = C.invIA[i],
      iB = C.invIB[i]
    const nx = C.normalX[i],
      ny = C.normalY[i]
    let vAx = vx[a],
      vAy = vy[a],
      wA = w[a],
      vBx = vx[b],
      vBy = vy[b],
      wB = w[b]
    for (let j = 0; j < C.pointCount[i]; j++) {
      const k = 2 * i + j
      if (rv[k] > -threshold || mni[k] === 0) continue
      const rAx = C.anchorAx[k],
        rAy = C.anchorAy[k],
        rBx = C.anchorBx[k],
        rBy = C.anchorBy[k]
      const dvx = vBx - wB * rBy - vAx + wA * rAy
      const dvy = vBy + wB * rBx - vAy - wA * rAx
      const vn = dvx * nx + dvy * ny
      const old = ni[k]
      let lambda = -nm[k] * (vn + e * rv[k])
      const acc = old + lambda > 0 ? old + lambda : 0
      lambda = acc - old
      ni[k] = acc
      if (lambda > mni[k]) mni[k] = lambda
      const Px = lambda * nx,
        Py = lambda * ny
      vAx -= mA * Px
      vAy -= mA * Py
      wA -= iA * (rAx * Py - rAy * Px)
      vBx += mB * Px
      vBy += mB * Py
      wB += iB * (rBx * Py - rBy * Px)
    }
    vx[a] = vAx
    vy[a] = vAy
    w[a] = wA
    vx[b] = vBx
    vy[b] = vBy
    w[b] = wB
  }
}
