import { spawnDistanceJoint } from '../../src/joints.js'
import { defineScene } from '../../src/scene.js'
import { resourceState } from '../../src/snapshot-codec.js'
import { spawnCircle } from '../../src/body.js'
import { integratePositions } from '../../systems/integrate-positions.js'
import { integrateVelocities } from '../../systems/integrate-velocities.js'
import { pendulumMotion } from '../../systems/pendulum-motion.js'
import { solveJoints } from '../../systems/solve-joints.js'
import { trackPendulumPeriod } from '../../systems/track-pendulum-period.js'
import { createRigidPendulumTracker, rigidPeriod, trackRigidPendulum } from './track-rigid-pendulum.js'
import {
  drawPendulumGhost,
  PENDULUM_METRICS,
  pendulumMetrics,
  pendulumView,
  setupPendulum,
} from '../pendulum.js'
import { sceneResources } from '../resources.js'

/**
 * Where the rigid pendulum's pivot sits: beside the angle-space one, far enough that the two
 * swings (radius L each) never overlap on screen.
 * @param {number} L
 * @returns {number} m
 */
export function rigidPivotX(L) {
  return 2 * L + 0.8
}

/**
 * Both approaches to one pendulum, side by side: the angle-space pendulum (orange),
 * the exact solution (ghost ring), and a rigid-body bob (blue) on a rigid distance joint solved by
 * the soft-step solver in Cartesian coordinates (Box2D v3 style). The HUD shows each one's period
 * and energy error against the exact figures, and the rod-length error the joint allows.
 *
 * integratePositions is listed before pendulumMotion: both run in the positions stage, and
 * pendulumMotion must have the last word on its kinematic bob.
 */
export default defineScene({
  id: 'pendulum-rigid',
  // what setup() builds besides the bodies, kept by snapshots (restore puts it back)
  state: resourceState('pendulum', 'rigidPendulum'),
  title: 'Pendulum: angle space vs rigid body',
  description:
    'The angle-space pendulum, the exact solution (ghost) and a rigid body on a distance joint, side by side with their errors.',
  hint: 'Compare the periods and energy errors in the metrics; change the substeps and integrator in the panel.',
  systems: [
    integrateVelocities,
    solveJoints,
    integratePositions,
    pendulumMotion,
    trackPendulumPeriod,
    trackRigidPendulum,
  ],
  settings: { dt: 1 / 60, substeps: 4, integrator: 'verlet', gravity: { x: 0, y: 9.81 }, enableSleep: false },
  params: {
    length: { value: 2, min: 0.2, max: 5, step: 0.1, label: 'rod length (m)' },
    theta0: { value: 60, min: 1, max: 179, step: 1, label: 'release angle (°)' },
  },
  bounds: { minX: -5.5, minY: -5.5, maxX: 16.5, maxY: 6 },
  view(p) {
    const v = pendulumView(p)
    return { ...v, maxX: v.maxX + rigidPivotX(p.length) }
  },
  metricsSpec: {
    ...PENDULUM_METRICS,
    rigidPeriod: { label: 'rigid: period', unit: 's', group: 'Rigid body on a joint' },
    rigidPeriodError: {
      label: 'rigid: period error',
      percent: true,
      digits: 3,
      group: 'Rigid body on a joint',
    },
    rigidEnergyError: {
      label: 'rigid: energy error',
      percent: true,
      digits: 3,
      group: 'Rigid body on a joint',
    },
    rigidMaxEnergyError: {
      label: 'rigid: worst energy error',
      percent: true,
      digits: 3,
      group: 'Rigid body on a joint',
    },
    rigidRodError: { label: 'rigid: worst rod error', unit: 'm', digits: 3, group: 'Rigid body on a joint' },
  },
  plots: [
    { title: 'Energy error', series: ['energyError', 'rigidEnergyError'] },
    { title: 'Angle error (angle space)', unit: 'rad', series: ['thetaError'] },
  ],
  setup(world, p) {
    setupPendulum(world, p)
    const { L, theta0, g } = sceneResources(world).pendulum
    const pivotX = rigidPivotX(L)
    const bob = spawnCircle(world, {
      x: pivotX + L * Math.sin(theta0),
      y: L * Math.cos(theta0),
      radius: 0.12,
      mass: 1,
      color: 0x4fc3f7,
    })
    spawnDistanceJoint(world, { a: 0, b: bob, anchorA: { x: pivotX, y: 0 }, length: L })
    sceneResources(world).rigidPendulum = createRigidPendulumTracker({ bob, pivotX, pivotY: 0, L, g, theta0 })
  },
  metrics(world) {
    const m = pendulumMetrics(world)
    const R = sceneResources(world).rigidPendulum
    const T = rigidPeriod(R)
    return {
      ...m,
      rigidPeriod: T,
      rigidPeriodError: (T - m.exactPeriod) / m.exactPeriod,
      rigidEnergyError: R.energyError,
      rigidMaxEnergyError: R.maxEnergyError,
      rigidRodError: R.maxRodError,
    }
  },
  draw(world, d) {
    drawPendulumGhost(world, d)
    const R = sceneResources(world).rigidPendulum
    const L = sceneResources(world).pendulum.L
    d.line(R.pivotX, 0, R.pivotX, L + 0.3, 0x5c6370, 1, 0.5)
    d.text(-0.6, -0.55 - 0.05 * L, 'angle space', 0xffb74d)
    d.text(R.pivotX - 0.55, -0.55 - 0.05 * L, 'rigid body', 0x4fc3f7)
  },
})
