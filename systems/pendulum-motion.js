import { defineSystem, Phase, Stage } from '../src/pipeline.js'
import { fullRecord, int } from '../src/snapshot-codec.js'
import { createIntegratorScratch, getIntegrator } from '../src/integrators/index.js'

/**
 * The pendulum in angle space: θ'' = −(g/L)·sin θ, with g = |world gravity| (gravity
 * assumed along +y, i.e. down), integrated by the scene's `integrator`. All pendulums are advanced
 * together as one state vector (so 1000 pendulums cost one integrator call). The bob's Position
 * and Velocity are written from θ, ω: x = pivot + L·(sin θ, cos θ), v = L·ω·(cos θ, −sin θ).
 * Reads Pendulum; writes Pendulum.theta/omega, Position, Velocity.
 */
export const pendulumMotion = defineSystem({
  name: 'pendulumMotion',
  phase: Phase.Substep,
  stage: Stage.IntegratePositions,
  // snapshot state: the integrator's evaluation count (everything else is refilled each run)
  state: {
    save: (world) => ({ evaluations: world.resources.pendulums.evaluations }),
    load(world, data, { where }) {
      const o = fullRecord(where, data, ['evaluations'])
      world.resources.pendulums.evaluations = int(
        `${where}.evaluations`,
        o.evaluations,
        0,
        Number.MAX_SAFE_INTEGER,
      )
    },
  },
  setup(world) {
    const n = world.settings.capacity
    world.resources.pendulums = {
      stepper: getIntegrator(world.settings.integrator),
      integrator: world.settings.integrator,
      x: new Float64Array(n),
      v: new Float64Array(n),
      ctx: { n: 0, gOverL: new Float64Array(n) },
      scratch: createIntegratorScratch(n),
      evaluations: 0,
    }
  },
  run(world, h) {
    const R = world.resources.pendulums
    if (R.integrator !== world.settings.integrator) {
      R.stepper = getIntegrator(world.settings.integrator)
      R.integrator = world.settings.integrator
    }
    const { Pendulum, Position, Velocity } = world.components
    const th = Pendulum.theta,
      om = Pendulum.omega,
      L = Pendulum.length
    const ids = world.q.pendulums.dense
    const n = ids.length
    if (n === 0) return
    const g = Math.hypot(world.gravity.x, world.gravity.y)
    const { x, v, ctx } = R
    for (let i = 0; i < n; i++) {
      const e = ids[i]
      x[i] = th[e]
      v[i] = om[e]
      ctx.gOverL[i] = g / L[e]
    }
    ctx.n = n
    R.evaluations += R.stepper(n, x, v, h, pendulumAccel, ctx, R.scratch)
    const px = Position.x,
      py = Position.y,
      vx = Velocity.x,
      vy = Velocity.y
    const cx = Pendulum.pivotX,
      cy = Pendulum.pivotY
    for (let i = 0; i < n; i++) {
      const e = ids[i]
      const t = x[i],
        w = v[i],
        l = L[e]
      th[e] = t
      om[e] = w
      const s = Math.sin(t),
        c = Math.cos(t)
      px[e] = cx[e] + l * s
      py[e] = cy[e] + l * c
      vx[e] = l * w * c
      vy[e] = -l * w * s
    }
  },
})

/**
 * θ'' = −(g/L)·sin θ for every pendulum.
 * @param {{n: number, gOverL: Float64Array}} ctx
 * @param {Float64Array} x θ
 * @param {Float64Array} _v ω (unused: undamped)
 * @param {Float64Array} out
 */
function pendulumAccel(ctx, x, _v, out) {
  const k = ctx.gOverL
  for (let i = 0; i < ctx.n; i++) out[i] = -k[i] * Math.sin(x[i])
}
