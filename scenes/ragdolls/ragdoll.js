/**
 * A ragdoll of nine capsules and a head, pinned by nine revolute joints with limits (the range a
 * person's joints have, roughly) and a little joint friction (a motor at speed 0 with a small
 * torque, the way Box2D's sample ragdoll is made stiff without springs).
 *
 * Made standing and facing +x with its hips at (x, y); +y is down, and a joint's angle is
 * θ_lower − θ_upper (the limb further from the torso minus the nearer one), positive clockwise
 * on screen: a positive knee angle swings the shin back (−x), a negative elbow angle swings the
 * forearm forward. Every part shares the negative collision group `group`, so a ragdoll's own
 * limbs never collide (they overlap at the joints) while two ragdolls do.
 */
import { spawnCapsule, spawnCircle, spawnRevoluteJoint } from 'bitphys'

const DEG = Math.PI / 180

/**
 * Limbs: [name, parent, top, bottom, radius, joint point, lower°, upper°]; points are (dx, dy)
 * from the hips in metres at scale 1 (a person 1.8 m tall).
 * @type {readonly [string, string, [number, number], [number, number], number, [number, number], number, number][]}
 */
const LIMBS = [
  ['head', 'torso', [0, -0.86], [0, -0.86], 0.12, [0, -0.72], -40, 40],
  ['upperArmL', 'torso', [0, -0.56], [0, -0.28], 0.055, [0, -0.58], -160, 60],
  ['lowerArmL', 'upperArmL', [0, -0.28], [0, -0.02], 0.05, [0, -0.28], -150, 0],
  ['upperArmR', 'torso', [0, -0.56], [0, -0.28], 0.055, [0, -0.58], -160, 60],
  ['lowerArmR', 'upperArmR', [0, -0.28], [0, -0.02], 0.05, [0, -0.28], -150, 0],
  ['thighL', 'torso', [0, 0.02], [0, 0.42], 0.08, [0, 0.0], -110, 25],
  ['shinL', 'thighL', [0, 0.44], [0, 0.82], 0.065, [0, 0.43], 0, 150],
  ['thighR', 'torso', [0, 0.02], [0, 0.42], 0.08, [0, 0.0], -110, 25],
  ['shinR', 'thighR', [0, 0.44], [0, 0.82], 0.065, [0, 0.43], 0, 150],
]

/**
 * @typedef {{ parts: number[], joints: number[], lower: number[], upper: number[] }} Ragdoll
 */

/**
 * @param {import('bitphys').PhysicsWorld} world
 * @param {{ x: number, y: number, group: number, scale?: number, color?: number, friction?: number, jointFriction?: number }} o
 *   jointFriction: the largest torque (N·m) each joint's friction applies at scale 1
 * @returns {Ragdoll}
 */
export function spawnRagdoll(world, o) {
  const s = o.scale ?? 1
  const color = o.color ?? 0xffb74d
  const common = { group: o.group, friction: o.friction ?? 0.6, density: 100 }
  /** @type {Record<string, number>} */
  const body = {}
  // the torso: one capsule from the neck to the hips, its origin at its middle
  body.torso = spawnCapsule(world, {
    ...common,
    x: o.x,
    y: o.y - 0.3 * s,
    x1: 0,
    y1: -0.26 * s,
    x2: 0,
    y2: 0.26 * s,
    radius: 0.14 * s,
    color,
  })
  const parts = [body.torso]
  const joints = []
  const lower = []
  const upper = []
  // torque ∝ s⁴ keeps the friction's share of gravity's torque (m·g·L ∝ s³·s) the same at any size
  const friction = (o.jointFriction ?? 2) * s ** 4
  for (const [name, parent, top, bottom, r, pin, lo, hi] of LIMBS) {
    const mx = (top[0] + bottom[0]) / 2,
      my = (top[1] + bottom[1]) / 2
    const at = { ...common, x: o.x + mx * s, y: o.y + my * s }
    body[name] =
      name === 'head'
        ? spawnCircle(world, { ...at, radius: r * s, color: 0xffe0b2 })
        : spawnCapsule(world, {
            ...at,
            x1: (top[0] - mx) * s,
            y1: (top[1] - my) * s,
            x2: (bottom[0] - mx) * s,
            y2: (bottom[1] - my) * s,
            radius: r * s,
            color: name.endsWith('R') ? color : shade(color),
          })
    parts.push(body[name])
    joints.push(
      spawnRevoluteJoint(world, {
        a: body[parent],
        b: body[name],
        x: o.x + pin[0] * s,
        y: o.y + pin[1] * s,
        enableLimit: true,
        lowerAngle: lo * DEG,
        upperAngle: hi * DEG,
        enableMotor: friction > 0,
        motorSpeed: 0,
        maxMotorTorque: friction,
      }),
    )
    lower.push(lo * DEG)
    upper.push(hi * DEG)
  }
  return { parts, joints, lower, upper }
}

/** the left limbs a shade darker, so the two sides read apart @param {number} c */
function shade(c) {
  const r = (c >> 16) & 255,
    g = (c >> 8) & 255,
    b = c & 255
  return (((r * 0.75) | 0) << 16) | (((g * 0.75) | 0) << 8) | ((b * 0.75) | 0)
}
