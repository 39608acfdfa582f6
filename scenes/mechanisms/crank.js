/**
 * A crank and piston (a slider-crank): a wheel driven by a revolute motor about a fixed axle, a
 * rod pinned to the wheel's rim and to a piston that slides on a prismatic joint along the line
 * through the axle. With the crank radius r, the rod length L and the wheel's angle θ the piston
 * sits at x = r·cos θ + √(L² − r²·sin² θ) from the axle (the slider-crank's closed form), which
 * the scene compares with where it is.
 */
import { spawnBox, spawnCapsule, spawnCircle, spawnPrismaticJoint, spawnRevoluteJoint } from 'bitphys'

/**
 * @typedef {{ wheel: number, rod: number, piston: number, motor: number, slide: number,
 *   axle: { x: number, y: number }, r: number, L: number }} Crank
 */

/**
 * @param {import('bitphys').PhysicsWorld} world
 * @param {{ x: number, y: number, speed: number, torque: number }} o the axle; the motor's speed (rad/s) and torque (N·m)
 * @returns {Crank}
 */
export function spawnCrank(world, o) {
  const r = 0.7,
    L = 2.2
  const wheel = spawnCircle(world, { x: o.x, y: o.y, radius: 0.9, density: 20, color: 0x90a4ae, group: -100 })
  const motor = spawnRevoluteJoint(world, {
    a: 0,
    b: wheel,
    x: o.x,
    y: o.y,
    enableMotor: true,
    motorSpeed: o.speed,
    maxMotorTorque: o.torque,
  })
  // the rod from the rim point at θ = 0 to the piston's pin, along +x
  const rod = spawnCapsule(world, {
    x: o.x + r + L / 2,
    y: o.y,
    x1: -L / 2,
    y1: 0,
    x2: L / 2,
    y2: 0,
    radius: 0.08,
    density: 20,
    color: 0xffcc80,
    group: -100,
  })
  const piston = spawnBox(world, {
    x: o.x + r + L,
    y: o.y,
    width: 0.8,
    height: 0.6,
    density: 20,
    color: 0x8d6e63,
    group: -100,
  })
  spawnRevoluteJoint(world, { a: wheel, b: rod, x: o.x + r, y: o.y })
  spawnRevoluteJoint(world, { a: rod, b: piston, x: o.x + r + L, y: o.y })
  const slide = spawnPrismaticJoint(world, { a: 0, b: piston, x: o.x + r + L, y: o.y, axis: { x: 1, y: 0 } })
  return { wheel, rod, piston, motor, slide, axle: { x: o.x, y: o.y }, r, L }
}

/**
 * The piston's distance from the axle by the closed form, and as simulated (m).
 * @param {import('bitphys').PhysicsWorld} world @param {Crank} k
 */
export function pistonPosition(world, k) {
  const th = world.components.Angle.value[k.wheel]
  const s = k.r * Math.sin(th)
  return {
    expected: k.r * Math.cos(th) + Math.sqrt(k.L * k.L - s * s),
    actual: world.components.Position.x[k.piston] - k.axle.x,
  }
}
