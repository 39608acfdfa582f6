import { pendulumPeriod, pendulumTheta } from '../src/math/elliptic.js'
import { defineScene } from '../src/scene.js'
import { resourceState } from '../src/snapshot-codec.js'
import { spawnPendulum } from '../src/body.js'
import { pendulumMotion } from '../systems/pendulum-motion.js'
import { measuredPeriod, trackPendulumPeriod } from '../systems/track-pendulum-period.js'
import { sceneResources } from './resources.js'

const DEG = Math.PI / 180
const GHOST = 0xb0bec5

/**
 * Spawn the angle-space pendulum (pivot at the origin) and its bookkeeping.
 * @param {import('../src/world.js').PhysicsWorld} world
 * @param {{ length: number, theta0: number }} p params: length (m), theta0 (°)
 */
export function setupPendulum(world, p) {
  const e = spawnPendulum(world, {
    pivotX: 0,
    pivotY: 0,
    length: p.length,
    theta: p.theta0 * DEG,
    radius: 0.15,
  })
  sceneResources(world).pendulum = {
    bob: e,
    L: p.length,
    theta0: p.theta0 * DEG,
    g: Math.hypot(world.gravity.x, world.gravity.y),
  }
}

/**
 * The angle-space pendulum against the exact solution: measured and exact period, angle, and the
 * energy split (potential is largest at the extreme positions, kinetic at the mean position).
 * Energies are per unit mass, measured from the lowest point.
 * @param {import('../src/world.js').PhysicsWorld} world
 * @returns {Record<string, number>}
 */
export function pendulumMetrics(world) {
  const { bob, L, theta0, g } = sceneResources(world).pendulum
  const P = world.components.Pendulum
  const th = P.theta[bob],
    om = P.omega[bob]
  // ½L²ω² + gL(1 − cos θ)
  const kinetic = 0.5 * L * L * om * om
  const potential = g * L * (1 - Math.cos(th))
  const e0 = g * L * (1 - Math.cos(theta0))
  const exactT = pendulumPeriod(L, g, theta0)
  const T = measuredPeriod(world, bob)
  const exactTheta = pendulumTheta(L, g, theta0, world.time)
  return {
    theta: th,
    exactTheta,
    thetaError: th - exactTheta,
    kinetic,
    potential,
    energy: kinetic + potential,
    exactEnergy: e0,
    energyError: (kinetic + potential - e0) / e0,
    period: T,
    exactPeriod: exactT,
    periodError: (T - exactT) / exactT,
  }
}

/**
 * Browser overlay: the exact solution as a ghost bob on its own rod, and the mean position.
 * @param {import('../src/world.js').PhysicsWorld} world
 * @param {import('../src/scene.js').DrawApi} d
 */
export function drawPendulumGhost(world, d) {
  const { L, theta0, g } = sceneResources(world).pendulum
  const th = pendulumTheta(L, g, theta0, world.time)
  const x = L * Math.sin(th),
    y = L * Math.cos(th)
  d.line(0, 0, 0, L + 0.3, 0x5c6370, 1, 0.5)
  d.line(0, 0, x, y, GHOST, 1, 0.6)
  d.ring(x, y, 0.17, GHOST, 2, 0.8)
  d.text(x + 0.25, y, 'exact', GHOST)
}

/**
 * How the gallery lists the pendulum's metrics (shared with 'pendulum-rigid').
 * @type {Record<string, import('../src/scene.js').MetricSpec>}
 */
export const PENDULUM_METRICS = {
  theta: { label: 'angle θ', unit: 'rad', group: 'Angle' },
  exactTheta: { label: 'exact angle', unit: 'rad', group: 'Angle' },
  thetaError: { label: 'angle error', unit: 'rad', digits: 3, group: 'Angle' },
  kinetic: { label: 'kinetic', unit: 'J/kg', group: 'Energy per kg' },
  potential: { label: 'potential', unit: 'J/kg', group: 'Energy per kg' },
  energy: { label: 'total', unit: 'J/kg', group: 'Energy per kg' },
  exactEnergy: { label: 'exact total', unit: 'J/kg', group: 'Energy per kg' },
  energyError: { label: 'energy error', percent: true, digits: 3, group: 'Energy per kg' },
  period: { label: 'measured period', unit: 's', group: 'Period' },
  exactPeriod: { label: 'exact period', unit: 's', group: 'Period' },
  periodError: { label: 'period error', percent: true, digits: 3, group: 'Period' },
}

/**
 * The region the pendulum sweeps: the pivot at the origin, the bob on a circle of radius L
 * between ±θ0 (above the pivot when θ0 > 90°), plus room for the bob and the ghost's label.
 * @param {{ length: number, theta0: number }} p
 * @returns {import('../src/scene.js').Region}
 */
export function pendulumView(p) {
  const L = p.length,
    th = p.theta0 * DEG
  const reachX = th >= Math.PI / 2 ? L : L * Math.sin(th)
  const pad = 0.3 + 0.08 * L
  return { minX: -reachX - pad, minY: Math.min(L * Math.cos(th), 0) - pad, maxX: reachX + pad, maxY: L + pad }
}

/**
 * The simple pendulum in angle space, θ'' = −(g/L)·sin θ, released from rest at θ0.
 * Beside it (drawn as a ghost) the exact solution θ(t) = 2·asin(k·sn(K − t·sqrt(g/L), k)); the
 * metrics compare the two, so the HUD, the tests and the benchmarks read the same error figures.
 * The same pendulum next to a rigid body on a distance joint is the 'pendulum-rigid' scene (its
 * own chunk: this one ships no solver code).
 */
export default defineScene({
  id: 'pendulum',
  // what setup() builds besides the bodies, kept by snapshots (restore puts it back)
  state: resourceState('pendulum'),
  title: 'Simple pendulum',
  description:
    "θ'' = −(g/L)·sin θ integrated in angle space; the ghost is the exact elliptic solution (Jacobi sn).",
  hint: 'Change the length, release angle and integrator in the panel; watch the ghost drift away with Euler.',
  systems: [pendulumMotion, trackPendulumPeriod],
  settings: { dt: 1 / 60, substeps: 1, integrator: 'verlet', gravity: { x: 0, y: 9.81 } },
  params: {
    length: { value: 2, min: 0.2, max: 5, step: 0.1, label: 'rod length (m)' },
    theta0: { value: 60, min: 1, max: 179, step: 1, label: 'release angle (°)' },
  },
  bounds: { minX: -5.5, minY: -5.5, maxX: 5.5, maxY: 6 },
  view: pendulumView,
  metricsSpec: PENDULUM_METRICS,
  plots: [
    { title: 'Energy per kg', unit: 'J/kg', series: ['kinetic', 'potential', 'energy'] },
    { title: 'Angle error', unit: 'rad', series: ['thetaError'] },
  ],
  setup: setupPendulum,
  metrics: pendulumMetrics,
  draw: drawPendulumGhost,
})
