/**
 * A car on hilly terrain: a chassis on two wheel joints (suspension springs along the chassis's
 * vertical, a motor on each wheel) driving over a chain (smooth one-sided ground, no catching at
 * its 160 vertices). It can roll over; R puts it back on its wheels. The panel shows the motor
 * torque the wheels use, each suspension's travel (the spring's compression) and the speed.
 */
import {
  defineActions,
  defineScene,
  jointMotorTorque,
  jointTranslation,
  resourceState,
  spawnChain,
} from 'bitphys'
import { rigidBodySystems, updateActions } from 'bitphys/systems'
import { sceneResources } from '../resources.js'
import { spawnCar } from './build-car.js'
import { driveCar } from './drive-car.js'
import { coursePoints, groundY } from './terrain.js'

const START_X = -30

export default defineScene({
  id: 'car',
  state: resourceState('car'),
  title: 'Car on hills',
  description:
    'A car on two wheel joints (suspension springs and wheel motors) over smooth chain terrain. Drive it over the bumps and the hill; if it rolls over, put it back.',
  hint: '→ / D drive, ← / A reverse, Space brakes, R puts the car back on its wheels. On a phone: the on-screen buttons.',
  systems: [updateActions, driveCar, ...rigidBodySystems],
  settings: { dt: 1 / 60, substeps: 4 },
  claimKeys: ['Space', 'KeyR'],
  touchControls: [
    { key: 'ArrowLeft', label: '◀' },
    { key: 'ArrowRight', label: '▶' },
    { key: 'Space', label: '■' },
    { key: 'KeyR', label: '↻' },
  ],
  params: {
    torque: { value: 120, min: 10, max: 400, step: 10, label: 'motor torque per wheel (N·m)' },
    topSpeed: { value: 10, min: 2, max: 25, step: 1, label: 'top speed (m/s)' },
    hertz: { value: 4, min: 1, max: 10, step: 0.5, label: 'suspension frequency (Hz)' },
    dampingRatio: { value: 0.7, min: 0, max: 2, step: 0.05, label: 'suspension damping ratio' },
    friction: { value: 0.9, min: 0.1, max: 2, step: 0.05, label: 'tyre friction' },
    hills: { value: 1, min: 0, max: 1.6, step: 0.1, label: 'hill height (× the course)' },
  },
  view: { minX: -41, minY: -7, maxX: 41, maxY: 3 },
  bounds: { minX: -60, minY: -60, maxX: 60, maxY: 20 },
  metricsSpec: {
    speed: { label: 'speed', unit: 'm/s', digits: 2, group: 'Car' },
    distance: { label: 'distance from the start', unit: 'm', digits: 1, group: 'Car' },
    rearTorque: { label: 'rear motor torque', unit: 'N·m', digits: 1, group: 'Motors' },
    frontTorque: { label: 'front motor torque', unit: 'N·m', digits: 1, group: 'Motors' },
    rearTravel: { label: 'rear suspension travel', unit: 'm', digits: 3, group: 'Suspension' },
    frontTravel: { label: 'front suspension travel', unit: 'm', digits: 3, group: 'Suspension' },
    upsideDown: { label: 'rolled over', group: 'Car' },
    resets: { label: 'put back', integer: true, group: 'Car' },
  },
  plots: [
    { title: 'Suspension travel', unit: 'm', series: ['rearTravel', 'frontTravel'] },
    { title: 'Motor torque', unit: 'N·m', series: ['rearTorque', 'frontTorque'] },
  ],
  setup(world, p) {
    defineActions(world, {
      left: ['ArrowLeft', 'KeyA'],
      right: ['ArrowRight', 'KeyD'],
      brake: ['Space'],
      reset: ['KeyR'],
    })
    spawnChain(world, { points: coursePoints(p.hills), friction: 0.9, color: 0x6d8b5a })
    const y = groundY(START_X, p.hills) - 0.3 - 0.45 - 0.4
    const car = spawnCar(world, {
      x: START_X,
      y,
      hertz: p.hertz,
      dampingRatio: p.dampingRatio,
      torque: p.torque,
      friction: p.friction,
    })
    sceneResources(world).car = {
      car,
      hills: p.hills,
      torque: p.torque,
      topSpeed: p.topSpeed,
      motorSpeed: 0,
      motorTorque: -1, // driveCar writes the motors on the first step
      resets: 0,
    }
  },
  metrics(world) {
    const { car, resets } = sceneResources(world).car
    const P = world.components.Position
    const V = world.components.Velocity
    const angle = world.components.Angle.value[car.chassis]
    return {
      speed: Math.hypot(V.x[car.chassis], V.y[car.chassis]),
      distance: P.x[car.chassis] - START_X,
      rearTorque: jointMotorTorque(world, car.joints[0]),
      frontTorque: jointMotorTorque(world, car.joints[1]),
      rearTravel: jointTranslation(world, car.joints[0]),
      frontTravel: jointTranslation(world, car.joints[1]),
      upsideDown: Math.cos(angle) < 0,
      resets,
    }
  },
})
