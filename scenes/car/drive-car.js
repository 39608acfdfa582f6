/**
 * The car's input (Phase.Input, after updateActions): → and ← (or D and A) drive both wheel
 * motors at ±topSpeed/r with the motor torque the scene's slider sets; with no key the motors
 * only resist a little (engine braking, a tenth of the torque at speed 0); Space brakes (speed 0,
 * the full torque); R puts the car back on its wheels where it is.
 */
import {
  defineSystem,
  isActionDown,
  Phase,
  setAngularVelocity,
  setVelocity,
  setWheelJoint,
  teleport,
  wasActionPressed,
} from 'bitphys'
import { sceneResources } from '../resources.js'
import { WHEEL_OFFSETS } from './build-car.js'
import { groundY } from './terrain.js'

export const driveCar = defineSystem({
  name: 'driveCar',
  phase: Phase.Input,
  requires: ['actions'],
  run(world) {
    const S = sceneResources(world).car
    const { car } = S
    if (wasActionPressed(world, 'reset')) {
      putBack(world)
      S.resets++
    }
    const throttle = (isActionDown(world, 'right') ? 1 : 0) - (isActionDown(world, 'left') ? 1 : 0)
    const brake = isActionDown(world, 'brake')
    const motorSpeed = brake ? 0 : (throttle * S.topSpeed) / car.radius
    const maxMotorTorque = brake || throttle !== 0 ? S.torque : 0.1 * S.torque
    if (motorSpeed !== S.motorSpeed || maxMotorTorque !== S.motorTorque) {
      S.motorSpeed = motorSpeed
      S.motorTorque = maxMotorTorque
      for (const j of car.joints) setWheelJoint(world, j, { motorSpeed, maxMotorTorque })
    }
  },
})

/**
 * The car upright, at rest, its wheels 0.3 m over the ground where its chassis is now.
 * @param {import('bitphys').PhysicsWorld} world
 */
function putBack(world) {
  const S = sceneResources(world).car
  const { chassis, wheels } = S.car
  const x = Math.min(Math.max(world.components.Position.x[chassis], -33), 33)
  let top = Number.POSITIVE_INFINITY
  for (const [dx] of WHEEL_OFFSETS) top = Math.min(top, groundY(x + dx, S.hills))
  const y = top - 0.3 - WHEEL_OFFSETS[0][1] - S.car.radius
  teleport(world, chassis, { x, y, angle: 0 })
  setVelocity(world, chassis, 0, 0)
  setAngularVelocity(world, chassis, 0)
  wheels.forEach((wheel, i) => {
    teleport(world, wheel, { x: x + WHEEL_OFFSETS[i][0], y: y + WHEEL_OFFSETS[i][1], angle: 0 })
    setVelocity(world, wheel, 0, 0)
    setAngularVelocity(world, wheel, 0)
  })
}
