import { defineSystem, Phase } from '../src/pipeline.js'
import { pack, record, unpackInto } from '../src/snapshot-codec.js'

/**
 * Measures pendulum periods the way an experimenter would: the times at which θ crosses zero
 * going positive, each linearly interpolated inside its step; the period is the mean spacing of
 * those crossings. Tracks every pendulum (per-entity crossing log) and energy extremes.
 * Reads Pendulum; writes world.resources.periods.
 */
export const trackPendulumPeriod = defineSystem({
  name: 'trackPendulumPeriod',
  phase: Phase.PostSolve,
  requires: ['pendulumMotion'],
  state: { save: savePeriods, load: loadPeriods },
  setup(world) {
    const n = world.settings.capacity
    world.resources.periods = {
      prevTheta: new Float64Array(n).fill(Number.NaN),
      first: new Float64Array(n).fill(Number.NaN),
      last: new Float64Array(n).fill(Number.NaN),
      crossings: new Uint32Array(n),
    }
  },
  run(world, dt) {
    const R = world.resources.periods
    const th = world.components.Pendulum.theta
    const ids = world.q.pendulums.dense
    const t1 = world.time + dt // world.time advances after PostSolve; this is the end of the step
    for (let i = 0; i < ids.length; i++) {
      const e = ids[i]
      const a = R.prevTheta[e],
        b = th[e]
      if (a < 0 && b >= 0) {
        // linear interpolation of the crossing inside the step [t1 − dt, t1]
        const tc = t1 - dt + (dt * -a) / (b - a)
        if (R.crossings[e] === 0) R.first[e] = tc
        R.last[e] = tc
        R.crossings[e]++
      }
      R.prevTheta[e] = b
    }
  },
})

/**
 * Mean measured period of pendulum e, or NaN before two crossings.
 * @param {import('../src/world.js').PhysicsWorld} world
 * @param {number} e
 * @returns {number}
 */
export function measuredPeriod(world, e) {
  const R = world.resources.periods
  const n = R.crossings[e]
  return n >= 2 ? (R.last[e] - R.first[e]) / (n - 1) : Number.NaN
}

// ---- snapshot state (src/pipeline.js SystemState): the crossing log, per entity ----------------
const PERIOD_FIELDS = /** @type {const} */ (['prevTheta', 'first', 'last', 'crossings'])

/**
 * @param {import('../src/world.js').PhysicsWorld} world
 * @param {import('../src/snapshot-codec.js').SaveContext} ctx
 */
function savePeriods(world, { n }) {
  const R = world.resources.periods
  /** @type {Record<string, unknown>} */
  const out = {}
  for (const f of PERIOD_FIELDS) out[f] = pack(R[f], n)
  return out
}

/**
 * @param {import('../src/world.js').PhysicsWorld} world @param {unknown} data
 * @param {import('../src/snapshot-codec.js').RestoreContext} ctx
 */
function loadPeriods(world, data, { where, n }) {
  const R = world.resources.periods
  const o = record(where, data, PERIOD_FIELDS)
  for (const f of PERIOD_FIELDS) unpackInto(`${where}.${f}`, o[f], R[f], n)
}
