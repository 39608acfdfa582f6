// A pile of every collider kind for the narrow-phase tests (issue 14): every kernel pair (box,
// regular polygons of 3-7 sides, circle, capsule, static segments and a static capsule ramp),
// compounds of a box, a disc and a capsule, a static sensor box and fast bullets, 160 bodies
// dropped on a 40 m floor between two walls.
import {
  spawnBox,
  spawnCapsule,
  spawnCircle,
  spawnCompound,
  spawnPolygon,
  spawnSegment,
} from '../../src/index.js'
import { makeRegularPolygon } from '../../src/math/polygon.js'
import { createRng } from '../../src/math/random.js'
import { rigidWorld } from './rigid.js'

/**
 * @param {boolean} sleep enableSleep
 * @returns {import('../../src/world.js').PhysicsWorld}
 */
export function mixedPile(sleep) {
  const world = rigidWorld({ enableSleep: sleep })
  const rng = createRng(7)
  spawnBox(world, { x: 0, y: 1, width: 40, height: 2, type: 'static' })
  spawnSegment(world, { x1: -20, y1: 0, x2: -20, y2: -30, type: 'static' })
  spawnSegment(world, { x1: 20, y1: 0, x2: 20, y2: -30, type: 'static' })
  spawnCapsule(world, { x1: -12, y1: -6, x2: -4, y2: -3, radius: 0.3, type: 'static' })
  spawnBox(world, { x: 8, y: -4, width: 3, height: 3, type: 'static', sensor: true })
  for (let i = 0; i < 160; i++) {
    const x = -15 + (i % 16) * 2 + rng.range(-0.2, 0.2)
    const y = -4 - Math.floor(i / 16) * 2
    const angle = rng.range(0, 3)
    const k = i % 6
    if (k === 0) spawnBox(world, { x, y, angle, width: rng.range(0.4, 1.2), height: rng.range(0.4, 1.2) })
    else if (k === 1) spawnCircle(world, { x, y, radius: rng.range(0.2, 0.6) })
    else if (k === 2)
      spawnCapsule(world, { x1: x - 0.5, y1: y, x2: x + 0.5, y2: y + 0.2, radius: rng.range(0.15, 0.4) })
    else if (k === 3)
      spawnPolygon(world, { x, y, angle, vertices: makeRegularPolygon(3 + (i % 5), rng.range(0.3, 0.7)) })
    else if (k === 4)
      spawnCompound(world, {
        x,
        y,
        angle,
        shapes: [
          { type: 'box', x: 0, y: 0, width: 1, height: 0.3 },
          { type: 'circle', x: 0.6, y: 0, radius: 0.25 },
          { type: 'capsule', x1: -0.2, y1: 0.3, x2: -0.2, y2: 0.8, radius: 0.15 },
        ],
      })
    else spawnCircle(world, { x, y, radius: 0.2, bullet: true, vx: rng.range(-10, 10), vy: 20 })
  }
  return world
}
