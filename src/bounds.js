/**
 * The screen-edge collision: four static walls around a rectangle, built from the view
 * size. Walls are boxes `thickness` thick placed outside the rectangle, so the inside is exactly
 * [x, x + width] × [y, y + height].
 */
import { $internal } from 'bitecs'
import { boxBody, resolveBody } from './body.js'
import { checkOptions, checkWorld, color, coord, nonNegative, size } from './validate.js'

const KEYS = ['width', 'height', 'x', 'y', 'thickness', 'restitution', 'friction', 'color']

/**
 * Every option is checked, and room for the four walls, before the first wall is made: a bad
 * call leaves the world as it was.
 * @param {import('./world.js').PhysicsWorld} world
 * @param {{ width: number, height: number, x?: number, y?: number, thickness?: number, restitution?: number, friction?: number, color?: number }} o
 * @returns {{ left: number, right: number, top: number, bottom: number }} entity ids
 */
export function spawnScreenBounds(world, o) {
  const where = 'spawnScreenBounds'
  checkWorld(where, world)
  checkOptions(where, o, KEYS)
  const w = size(where, 'width', o.width)
  const h = size(where, 'height', o.height)
  const x = coord(where, 'x', o.x ?? 0),
    y = coord(where, 'y', o.y ?? 0)
  const t = size(where, 'thickness', o.thickness ?? 1)
  const common = {
    type: /** @type {const} */ ('static'),
    restitution: nonNegative(where, 'restitution', o.restitution ?? 0, 1),
    friction: nonNegative(where, 'friction', o.friction ?? 0.6),
    color: color(where, 'color', o.color ?? 0x5c6370),
  }
  const walls = {
    top: { ...common, x: x + w / 2, y: y - t / 2, width: w + 2 * t, height: t },
    bottom: { ...common, x: x + w / 2, y: y + h + t / 2, width: w + 2 * t, height: t },
    left: { ...common, x: x - t / 2, y: y + h / 2, width: t, height: h },
    right: { ...common, x: x + w + t / 2, y: y + h / 2, width: t, height: h },
  }
  for (const [side, wall] of Object.entries(walls)) {
    coord(where, `the ${side} wall's x`, wall.x)
    coord(where, `the ${side} wall's y`, wall.y)
    size(where, `the ${side} wall's width`, wall.width)
    resolveBody(where, wall, wall.width * wall.height, 0)
  }
  const idx = /** @type {any} */ (world)[$internal].entityIndex
  const free = world.settings.capacity - (idx.maxId + 1) + (idx.dense.length - idx.aliveCount)
  if (free < 4)
    throw new Error(
      `${where}: capacity exceeded: the four walls need 4 entity ids, ${free} are free; ` +
        'create the world with a larger capacity (createPhysicsWorld({ capacity }))',
    )
  return {
    top: boxBody(world, where, walls.top),
    bottom: boxBody(world, where, walls.bottom),
    left: boxBody(world, where, walls.left),
    right: boxBody(world, where, walls.right),
  }
}
