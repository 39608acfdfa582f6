import { warnOnce } from '../../src/world.js'
import { defineSystem, Phase } from '../../src/pipeline.js'
import { decodeValue, encodeValue, fullRecord, str } from '../../src/snapshot-codec.js'
import { sceneResources } from '../resources.js'

/**
 * Estimates the largest stable step for the world's force springs and warns (once, through
 * warnOnce) when the substep the particle integrator takes, h = dt / substeps, exceeds it.
 *
 * Highest mode: for the mass-normalised stiffness matrix, Gershgorin's theorem bounds the largest
 * eigenvalue by ω_max² ≤ max_i Σ_springs at i k·(1/m_i + 1/sqrt(m_i·m_j)) (a fixed or kinematic
 * neighbour j has 1/m_j = 0). For a uniform chain this is 4k/m, i.e. ω_max → 2·sqrt(k/m)
 * (docs/physics.md). On x'' = −ω²x one step is bounded iff ω·h < 2 for semi-implicit Euler and
 * Verlet, and ω·h < 2·sqrt(2) for RK4, so the limit is h < 2/ω_max (≈ sqrt(m/k) for a chain), or
 * 2·sqrt(2)/ω_max for RK4. Explicit Euler grows at every step size (|λ| = sqrt(1 + ω²h²)); it
 * gets its own warning. Spring damping is ignored (it only narrows the limit by O(p·h/m)).
 *
 * The estimate is refreshed when springs, dt, substeps or the integrator change, and is kept in
 * sceneResources(world).springStability = { limit, step, ratio, omegaMax } for HUDs and tests.
 * Reads Spring, Mass, settings; writes sceneResources(world).springStability, world.warnings.
 */
export const warnUnstableSprings = defineSystem({
  name: 'warnUnstableSprings',
  phase: Phase.Input,
  // snapshot state: the estimate and the key it was made for (sum is scratch)
  state: {
    save(world) {
      const { limit, step, ratio, omegaMax, key } = sceneResources(world).springStability
      return encodeValue('springStability', { limit, step, ratio, omegaMax, key })
    },
    load(world, data, { where }) {
      const o = fullRecord(where, decodeValue(where, data), ['limit', 'step', 'ratio', 'omegaMax', 'key'])
      const R = sceneResources(world).springStability
      for (const k of ['limit', 'step', 'ratio', 'omegaMax'])
        if (typeof o[k] !== 'number') throw new Error(`${where}.${k} must be a number, got ${String(o[k])}`)
      const num = /** @type {Record<string, number>} */ (o)
      R.limit = num.limit
      R.step = num.step
      R.ratio = num.ratio
      R.omegaMax = num.omegaMax
      R.key = str(`${where}.key`, o.key)
    },
  },
  setup(world) {
    sceneResources(world).springStability = {
      limit: Infinity,
      step: 0,
      ratio: 0,
      omegaMax: 0,
      key: '',
      sum: new Float64Array(world.settings.capacity),
    }
  },
  run(world) {
    const R = sceneResources(world).springStability
    const S = world.settings
    const springs = world.q.springs.dense
    const key = `${springs.length}|${S.dt}|${S.substeps}|${S.integrator}`
    if (key === R.key) return
    R.key = key
    R.omegaMax = highestModeBound(world, R.sum)
    const h = S.dt / S.substeps
    const reach = S.integrator === 'rk4' ? 2 * Math.SQRT2 : 2
    R.limit = R.omegaMax > 0 ? reach / R.omegaMax : Infinity
    R.step = h
    R.ratio = h / R.limit
    if (R.omegaMax > 0 && S.integrator === 'euler') {
      warnOnce(
        world,
        'springs-euler',
        'explicit Euler gains energy on springs at every step size (|λ| = sqrt(1 + ω²h²)); use semi-implicit, verlet or rk4',
      )
    }
    if (h > R.limit) {
      warnOnce(
        world,
        'springs-unstable',
        `springs are unstable at this step: substep h = ${fmt(h)} s exceeds the stable limit ${fmt(R.limit)} s ` +
          `(highest mode ω ≈ ${fmt(R.omegaMax)} rad/s, ${S.integrator}: h < ${S.integrator === 'rk4' ? '2√2' : '2'}/ω ≈ sqrt(m/k)); ` +
          'lower the stiffness k, raise the mass m, or use more substeps / a smaller dt',
      )
    }
  },
})

/** @param {number} v */
function fmt(v) {
  return Number(v.toPrecision(3)).toString()
}

/**
 * Gershgorin bound on the highest angular frequency of the spring network, rad/s.
 * @param {import('../../src/world.js').PhysicsWorld} world
 * @param {Float64Array} sum per-body scratch
 * @returns {number}
 */
function highestModeBound(world, sum) {
  const { Spring, Mass } = world.components
  const im = Mass.invMass
  const springs = world.q.springs.dense
  for (let i = 0; i < springs.length; i++) {
    sum[Spring.a[springs[i]]] = 0
    sum[Spring.b[springs[i]]] = 0
  }
  let worst = 0
  for (let i = 0; i < springs.length; i++) {
    const s = springs[i]
    const a = Spring.a[s],
      b = Spring.b[s],
      k = Spring.k[s]
    const cross = Math.sqrt(im[a] * im[b])
    sum[a] += k * (im[a] + cross)
    sum[b] += k * (im[b] + cross)
    if (sum[a] > worst) worst = sum[a]
    if (sum[b] > worst) worst = sum[b]
  }
  return Math.sqrt(worst)
}
