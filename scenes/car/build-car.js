/**
 * A car: a chassis box on two wheel joints (a spring along the suspension axis, the chassis's
 * vertical, and a motor on each wheel's rotation). What a car needs from the user is only this:
 * a body, two discs with friction, and two wheel joints with a spring (hertz, dampingRatio), a
 * motor (maxMotorTorque) and, per step, a motor speed (drive-car.js).
 */
import { spawnBox, spawnCircle, spawnWheelJoint } from 'bitphys'

/**
 * @typedef {{ chassis: number, wheels: [number, number], joints: [number, number], radius: number }} Car
 */

/** wheel centres from the chassis centre, m (+y down: below it) */
export const WHEEL_OFFSETS = /** @type {const} */ ([
  [-0.85, 0.45],
  [0.85, 0.45],
])
export const WHEEL_RADIUS = 0.4

/**
 * @param {import('bitphys').PhysicsWorld} world
 * @param {{ x: number, y: number, hertz: number, dampingRatio: number, torque: number, friction: number }} o
 *   (x, y): the chassis centre; torque: each wheel motor's largest torque, N·m
 * @returns {Car}
 */
export function spawnCar(world, o) {
  const chassis = spawnBox(world, {
    x: o.x,
    y: o.y,
    width: 2.4,
    height: 0.5,
    density: 50,
    friction: 0.4,
    color: 0xef5350,
  })
  const wheels = /** @type {[number, number]} */ (
    WHEEL_OFFSETS.map(([dx, dy]) =>
      spawnCircle(world, {
        x: o.x + dx,
        y: o.y + dy,
        radius: WHEEL_RADIUS,
        density: 30,
        friction: o.friction,
        color: 0x37474f,
      }),
    )
  )
  const joints = /** @type {[number, number]} */ (
    wheels.map((wheel, i) =>
      spawnWheelJoint(world, {
        a: chassis,
        b: wheel,
        x: o.x + WHEEL_OFFSETS[i][0],
        y: o.y + WHEEL_OFFSETS[i][1],
        axis: { x: 0, y: 1 },
        enableSpring: true,
        hertz: o.hertz,
        dampingRatio: o.dampingRatio,
        enableLimit: true,
        lowerTranslation: -0.25,
        upperTranslation: 0.25,
        enableMotor: true,
        motorSpeed: 0,
        maxMotorTorque: o.torque,
      }),
    )
  )
  return { chassis, wheels, joints, radius: WHEEL_RADIUS }
}
