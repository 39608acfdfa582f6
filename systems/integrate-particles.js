import { defineSystem, Phase, Stage } from '../src/pipeline.js'
import { fullRecord, int } from '../src/snapshot-codec.js'
import { createIntegratorScratch, getIntegrator } from '../src/integrators/index.js'

/**
 * Force-based particle dynamics with the integrator chosen by the scene setting
 * `integrator` ('euler' | 'semi-implicit' | 'verlet' | 'rk4'): the spring–mass rope.
 *
 * Every body is a particle (position and velocity, no rotation). The acceleration of particle a:
 *   a = g·scale + (F_user − c_air·v + Σ F_spring)/m
 * with the Hooke spring force of src components/joint.js. Static and kinematic bodies take part
 * with zero acceleration (a kinematic end moves at its set velocity), so springs can hang from
 * them. Forces are re-evaluated inside the integrator (RK4 needs 4 evaluations a step), so this
 * system replaces integrateVelocities + integratePositions + applySpringForces in a scene.
 * Reads Position, Velocity, Mass, Force, Drag, GravityScale, Spring; writes Position, Velocity.
 */
export const integrateParticles = defineSystem({
  name: 'integrateParticles',
  phase: Phase.Substep,
  stage: Stage.IntegratePositions,
  provides: ['velocityIntegration', 'positionIntegration'],
  // snapshot state: the integrator's evaluation count (everything else is refilled each run)
  state: {
    save: (world) => ({ evaluations: world.resources.particles.evaluations }),
    load(world, data, { where }) {
      const o = fullRecord(where, data, ['evaluations'])
      world.resources.particles.evaluations = int(
        `${where}.evaluations`,
        o.evaluations,
        0,
        Number.MAX_SAFE_INTEGER,
      )
    },
  },
  setup(world) {
    const n = world.settings.capacity
    world.resources.particles = {
      stepper: getIntegrator(world.settings.integrator),
      integrator: world.settings.integrator,
      slot: new Int32Array(n).fill(-1),
      x: new Float64Array(2 * n),
      v: new Float64Array(2 * n),
      scratch: createIntegratorScratch(2 * n),
      ctx: createCtx(n),
      evaluations: 0,
    }
  },
  run(world, h) {
    const P = world.resources.particles
    if (P.integrator !== world.settings.integrator) {
      P.stepper = getIntegrator(world.settings.integrator)
      P.integrator = world.settings.integrator
    }
    const { Position, Velocity, Mass, Force, Drag, GravityScale, Spring } = world.components
    const px = Position.x,
      py = Position.y,
      vx = Velocity.x,
      vy = Velocity.y
    const im = Mass.invMass,
      fx = Force.x,
      fy = Force.y,
      dl = Drag.linear,
      gs = GravityScale.value
    const ids = world.q.bodies.dense
    const count = ids.length
    if (count === 0) return
    const { slot, x, v, ctx } = P
    const dynMask = world.q.dynamic
    const gx = world.gravity.x,
      gy = world.gravity.y
    for (let i = 0; i < count; i++) {
      const e = ids[i]
      slot[e] = i
      x[2 * i] = px[e]
      x[2 * i + 1] = py[e]
      v[2 * i] = vx[e]
      v[2 * i + 1] = vy[e]
      const dyn = dynMask.has(e) ? 1 : 0
      ctx.im[i] = im[e]
      ctx.gx[i] = gx * gs[e] * dyn
      ctx.gy[i] = gy * gs[e] * dyn
      ctx.fx[i] = fx[e]
      ctx.fy[i] = fy[e]
      ctx.drag[i] = dl[e]
    }
    const springs = world.q.springs.dense
    ctx.nSprings = springs.length
    for (let j = 0; j < springs.length; j++) {
      const s = springs[j]
      ctx.ia[j] = slot[Spring.a[s]]
      ctx.ib[j] = slot[Spring.b[s]]
      ctx.k[j] = Spring.k[s]
      ctx.rest[j] = Spring.restLength[s]
      ctx.damp[j] = Spring.damping[s]
    }
    ctx.count = count
    P.evaluations += P.stepper(2 * count, x, v, h, particleAccel, ctx, P.scratch)
    for (let i = 0; i < count; i++) {
      const e = ids[i]
      px[e] = x[2 * i]
      py[e] = x[2 * i + 1]
      vx[e] = v[2 * i]
      vy[e] = v[2 * i + 1]
    }
  },
})

/** @param {number} n */
function createCtx(n) {
  return {
    count: 0,
    nSprings: 0,
    im: new Float64Array(n),
    gx: new Float64Array(n),
    gy: new Float64Array(n),
    fx: new Float64Array(n),
    fy: new Float64Array(n),
    drag: new Float64Array(n),
    ia: new Int32Array(n),
    ib: new Int32Array(n),
    k: new Float64Array(n),
    rest: new Float64Array(n),
    damp: new Float64Array(n),
  }
}

/**
 * Accelerations of all particles at state (x, v); interleaved x/y per particle.
 * @param {import('../src/resources.js').ParticleIntegration['ctx']} c
 * @param {Float64Array} x
 * @param {Float64Array} v
 * @param {Float64Array} out
 */
export function particleAccel(c, x, v, out) {
  const im = c.im
  for (let i = 0; i < c.count; i++) {
    const m1 = im[i],
      d = c.drag[i]
    out[2 * i] = c.gx[i] + (c.fx[i] - d * v[2 * i]) * m1
    out[2 * i + 1] = c.gy[i] + (c.fy[i] - d * v[2 * i + 1]) * m1
  }
  const ia = c.ia,
    ib = c.ib
  for (let j = 0; j < c.nSprings; j++) {
    const a = ia[j],
      b = ib[j]
    const dx = x[2 * a] - x[2 * b],
      dy = x[2 * a + 1] - x[2 * b + 1]
    const len = Math.sqrt(dx * dx + dy * dy)
    if (len < 1e-12) continue
    const nx = dx / len,
      ny = dy / len
    const vrel = (v[2 * a] - v[2 * b]) * nx + (v[2 * a + 1] - v[2 * b + 1]) * ny
    const f = -c.k[j] * (len - c.rest[j]) - c.damp[j] * vrel
    out[2 * a] += f * nx * im[a]
    out[2 * a + 1] += f * ny * im[a]
    out[2 * b] -= f * nx * im[b]
    out[2 * b + 1] -= f * ny * im[b]
  }
}
