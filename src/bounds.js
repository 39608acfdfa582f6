/**
 * The screen-edge collision: four static walls around a rectangle, built from the view
 * size. Walls are boxes `thickness` thick placed outside the rectangle, so the inside is exactly
 * [x, x + width] × [y, y + height].
 */
import { spawnBox } from './body.js'

/**
 * @param {import('./world.js').PhysicsWorld} world
 * @param {{ width: number, height: number, x?: number, y?: number, thickness?: number, restitution?: number, friction?: number, color?: number }} o
 * @returns {{ left: number, right: number, top: number, bottom: number }} entity ids
 */
export function spawnScreenBounds(world, o) {
  const where = 'spawnScreenBounds'
  for (const k of ['width', 'height']) {
    const v = /** @type {any} */ (o)[k]
    if (typeof v !== 'number' || !(v > 0) || !Number.isFinite(v))
      throw new Error(`${where}: ${k} must be > 0, got ${String(v)}`)
  }
  const x = o.x ?? 0,
    y = o.y ?? 0,
    t = o.thickness ?? 1
  const { width: w, height: h } = o
  const common = {
    type: /** @type {const} */ ('static'),
    restitution: o.restitution ?? 0,
    friction: o.friction ?? 0.6,
    color: o.color ?? 0x5c6370,
  }
  return {
    top: spawnBox(world, { ...common, x: x + w / 2, y: y - t / 2, width: w + 2 * t, height: t }),
    bottom: spawnBox(world, { ...common, x: x + w / 2, y: y + h + t / 2, width: w + 2 * t, height: t }),
    left: spawnBox(world, { ...common, x: x - t / 2, y: y + h / 2, width: t, height: h }),
    right: spawnBox(world, { ...common, x: x + w + t / 2, y: y + h / 2, width: t, height: h }),
  }
}
