/**
 * A one-way door: a flap hanging from a hinge, closed by its weight, with a limit that lets it
 * swing only one way. Pushed from the left its bottom swings right and up (the hinge's angle
 * goes negative, to the lower limit at −100°); pushed from the right it stays at the upper
 * limit (0: hanging straight down) and blocks the way.
 */
import { spawnBox, spawnRevoluteJoint } from 'bitphys'

const DEG = Math.PI / 180

/**
 * @param {import('bitphys').PhysicsWorld} world
 * @param {{ x: number, y: number, length: number }} o the hinge (x, y) and the flap's length, m
 * @returns {{ flap: number, hinge: number }}
 */
export function spawnFlap(world, o) {
  const flap = spawnBox(world, {
    x: o.x,
    y: o.y + o.length / 2,
    width: 0.12,
    height: o.length,
    density: 2,
    friction: 0.1,
    color: 0x4db6ac,
  })
  const hinge = spawnRevoluteJoint(world, {
    a: 0,
    b: flap,
    x: o.x,
    y: o.y,
    enableLimit: true,
    lowerAngle: -100 * DEG,
    upperAngle: 0,
    // a little hinge friction, so it settles instead of swinging on
    enableMotor: true,
    motorSpeed: 0,
    maxMotorTorque: 0.5,
  })
  return { flap, hinge }
}
