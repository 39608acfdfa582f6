import { defineSystem, Phase } from '../../src/pipeline.js'
import { sceneResources } from '../resources.js'

/**
 * Measures a rigid-body pendulum (a dynamic bob on a distance joint to a fixed pivot) the way
 * trackPendulumPeriod measures the angle-space one: the times at which x − pivotX crosses zero
 * going positive, each linearly interpolated inside its step (the period is their mean spacing),
 * plus the worst rod-length error |bob − pivot| − L and the worst relative energy error, energy
 * per unit mass ½|v|² + g·(L − (y − pivotY)) against its start g·L·(1 − cos θ0).
 *
 * A scene sets sceneResources(world).rigidPendulum = createRigidPendulumTracker(...) in setup.
 * Reads Position, Velocity; writes sceneResources(world).rigidPendulum.
 */
export const trackRigidPendulum = defineSystem({
  name: 'trackRigidPendulum',
  phase: Phase.PostSolve,
  run(world, dt) {
    const R = sceneResources(world).rigidPendulum
    if (!R) return
    const P = world.components.Position,
      V = world.components.Velocity
    const e = R.bob
    const dx = P.x[e] - R.pivotX,
      dy = P.y[e] - R.pivotY
    const t1 = world.time + dt // PostSolve runs before the clock advances
    const a = R.prevDx
    if (a < 0 && dx >= 0) {
      const tc = t1 - dt + (dt * -a) / (dx - a)
      if (R.crossings === 0) R.first = tc
      R.last = tc
      R.crossings++
    }
    R.prevDx = dx
    const rod = Math.sqrt(dx * dx + dy * dy) - R.L
    if (Math.abs(rod) > Math.abs(R.maxRodError)) R.maxRodError = rod
    const E = 0.5 * (V.x[e] ** 2 + V.y[e] ** 2) + R.g * (R.L - dy)
    const err = (E - R.e0) / R.e0
    R.energyError = err
    if (Math.abs(err) > Math.abs(R.maxEnergyError)) R.maxEnergyError = err
  },
})

/**
 * @param {{ bob: number, pivotX: number, pivotY: number, L: number, g: number, theta0: number }} o
 */
export function createRigidPendulumTracker(o) {
  return {
    ...o,
    e0: o.g * o.L * (1 - Math.cos(o.theta0)),
    prevDx: Number.NaN,
    crossings: 0,
    first: Number.NaN,
    last: Number.NaN,
    maxRodError: 0,
    energyError: 0,
    maxEnergyError: 0,
  }
}

/**
 * Mean measured period, or NaN before two crossings.
 * @param {ReturnType<typeof createRigidPendulumTracker>} R
 * @returns {number}
 */
export function rigidPeriod(R) {
  return R.crossings >= 2 ? (R.last - R.first) / (R.crossings - 1) : Number.NaN
}
