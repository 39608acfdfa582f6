/**
 * A bridge of planks on breakable revolute joints between two posts. Each joint breaks when the
 * force it carries passes `breakForce` (the joints' breakForce option: the engine removes the
 * joint at the end of the step and reports it), so a heavy enough load makes it give way at its
 * most-loaded joint.
 */
import { spawnBox, spawnRevoluteJoint } from 'bitphys'

/**
 * @typedef {{ planks: number[], joints: number[], breakForce: number }} Bridge
 */

/**
 * @param {import('bitphys').PhysicsWorld} world
 * @param {{ x0: number, x1: number, y: number, floorY: number, planks: number, breakForce: number }} o the span
 *   from x0 to x1 at height y (the joints' line) over a floor at floorY, m; breakForce, N
 * @returns {Bridge}
 */
export function spawnBridge(world, o) {
  // posts from the joints' line down to the floor's top at floorY
  const h = o.floorY - o.y
  const post = { type: /** @type {const} */ ('static'), width: 0.4, height: h, color: 0x6d4c41 }
  spawnBox(world, { ...post, x: o.x0 - 0.2, y: o.y + h / 2 })
  spawnBox(world, { ...post, x: o.x1 + 0.2, y: o.y + h / 2 })
  const w = (o.x1 - o.x0) / o.planks
  const planks = []
  for (let i = 0; i < o.planks; i++)
    planks.push(
      spawnBox(world, {
        x: o.x0 + (i + 0.5) * w,
        y: o.y,
        width: w * 0.98,
        height: 0.16,
        density: 30,
        friction: 0.8,
        color: i % 2 ? 0xbcaaa4 : 0xa1887f,
      }),
    )
  const joints = []
  for (let i = 0; i <= o.planks; i++)
    joints.push(
      spawnRevoluteJoint(world, {
        a: i === 0 ? 0 : planks[i - 1],
        b: i === o.planks ? 0 : planks[i],
        x: o.x0 + i * w,
        y: o.y,
        breakForce: o.breakForce,
      }),
    )
  return { planks, joints, breakForce: o.breakForce }
}
