// A square net of discs joined by revolute joints to their neighbours, every tenth column's top
// disc pinned (static): the joint-heavy world of the allocation tests.
import { spawnCircle, spawnRevoluteJoint } from '../../src/index.js'

/**
 * @param {import('../../src/world.js').PhysicsWorld} world @param {number} n discs a side
 * @returns {number[]} the discs, column by column
 */
export function spawnJointNet(world, n) {
  /** @type {number[]} */
  const ids = []
  for (let k = 0; k < n; k++) {
    for (let i = 0; i < n; i++) {
      const pinned = i === 0 && k % 10 === 0
      const e = spawnCircle(world, {
        x: k,
        y: i,
        radius: 0.4,
        type: pinned ? 'static' : 'dynamic',
        group: -1,
      })
      if (i > 0) spawnRevoluteJoint(world, { a: ids[ids.length - 1], b: e, x: k, y: i - 0.5 })
      if (k > 0) spawnRevoluteJoint(world, { a: ids[ids.length - n], b: e, x: k - 0.5, y: i })
      ids.push(e)
    }
  }
  return ids
}
