/**
 * The rigid-body pendulum probe of bench/work-precision.js, in a module of its own so a child
 * process (bench/lib/child.js) can run it for one peer without importing bitphys: it needs only
 * the exact elliptic solution (pure functions on numbers) and the scene description.
 */
import { pendulumPeriod, pendulumTheta } from '../../src/math/elliptic.js'
import { pendulums } from './scenes.js'

const DEG = Math.PI / 180
const G = 9.81

/**
 * Error figures of one rigid-body pendulum (circle on a rigid distance joint) on an engine:
 * max angle error vs the exact solution, relative energy change at the end, period error.
 * @param {import('../peers/bitphys.js').EngineAdapter} eng
 * @param {import('../peers/bitphys.js').BuildOptions} build
 * @param {number} seconds
 */
export function rigidPendulumErrors(eng, build, seconds) {
  const L = 2,
    th0 = 60 * DEG
  const desc = pendulums(1, { L, theta0Deg: 60 })
  const b = eng.build(desc, build)
  const dt = build.dt ?? 1 / 60
  const s = new Float64Array(6)
  const steps = Math.round(seconds / dt)
  let maxErr = 0
  let prevTh = th0
  /** @type {number[]} */
  const crossings = []
  for (let i = 1; i <= steps; i++) {
    b.step()
    b.read(s)
    const th = Math.atan2(s[0], s[1])
    const t = i * dt
    const err = Math.abs(th - pendulumTheta(L, G, th0, t))
    maxErr = Number.isFinite(err) ? Math.max(maxErr, err) : Number.POSITIVE_INFINITY
    // same-direction zero crossings (θ from + to −), linearly interpolated inside the step
    if (prevTh > 0 && th <= 0) crossings.push(t - dt + (dt * prevTh) / (prevTh - th))
    prevTh = th
  }
  b.read(s)
  const q = desc.quality(s, desc)
  b.dispose()
  const T = pendulumPeriod(L, G, th0)
  const period =
    crossings.length >= 2
      ? (crossings[crossings.length - 1] - crossings[0]) / (crossings.length - 1)
      : Number.NaN
  return {
    maxAngleError: maxErr,
    energyChange: q.meanEnergyChange,
    period,
    periodError: (period - T) / T,
    exactPeriod: T,
  }
}
