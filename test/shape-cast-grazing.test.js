import { describe, expect, it } from 'vitest'
import { createPhysicsWorld, shapeCast, spawnBox, spawnCapsule } from '../src/index.js'

/**
 * Issue 29 item 5: a shape cast at a grazing angle onto a long floor finds the first touch at any
 * length. The floor's top is the line y = 0 (the floor lies below it, +y); the shape starts with
 * its lowest point at height 0.5·L·sin θ above it and is swept a length L at θ below the
 * horizontal, so it touches at exactly half the sweep (the closed form): fraction 1/2. The cast
 * must stop at or before that, with the gap left, (1/2 − fraction)·L·sin θ, under the stopping
 * gap (a quarter of the linear slop) and never negative.
 */
const ANGLES = [0.1, 0.3, 0.9, 3, 10]
const LENGTHS = [1, 10, 100, 300, 1000]
/** query shapes and their turn, each with the depth of its lowest point below the pose */
const SHAPES = [
  { shape: { type: /** @type {const} */ ('circle'), radius: 0.25 }, angle: 0, below: 0.25 },
  { shape: { type: /** @type {const} */ ('box'), width: 0.8, height: 0.4 }, angle: 0, below: 0.2 },
  // a corner first: the lowest vertex of a box turned by 30°
  {
    shape: { type: /** @type {const} */ ('box'), width: 0.8, height: 0.4 },
    angle: Math.PI / 6,
    below: 0.4 * Math.sin(Math.PI / 6) + 0.2 * Math.cos(Math.PI / 6),
  },
  {
    shape: { type: /** @type {const} */ ('capsule'), x1: -0.3, y1: 0, x2: 0.3, y2: 0, radius: 0.15 },
    angle: 0,
    below: 0.15,
  },
]

/**
 * A world with one long static floor whose top is y = 0 from x = −20 to x = L + 20.
 * @param {'polygon' | 'capsule'} kind @param {number} L
 */
function floor(kind, L) {
  const world = createPhysicsWorld({ capacity: 16 })
  const e =
    kind === 'polygon'
      ? spawnBox(world, { x: L / 2, y: 0.5, width: L + 40, height: 1, type: 'static' })
      : spawnCapsule(world, { x1: -20, y1: 0.5, x2: L + 20, y2: 0.5, radius: 0.5, type: 'static' })
  return { world, e }
}

describe('shapeCast at grazing angles finds the first touch at any length', () => {
  for (const kind of /** @type {const} */ (['polygon', 'capsule'])) {
    for (const { shape, angle, below } of SHAPES) {
      it(`a ${shape.type}${angle ? ' turned 30°' : ''} onto a ${kind} floor: ${ANGLES.join(', ')}° × ${LENGTHS.join(', ')} m`, () => {
        /** @type {string[]} */
        const wrong = []
        for (const L of LENGTHS) {
          const { world, e } = floor(kind, L)
          const tol = 0.25 * world.settings.linearSlop
          for (const deg of ANGLES) {
            const th = (deg * Math.PI) / 180
            const h = 0.5 * L * Math.sin(th)
            const dx = L * Math.cos(th),
              dy = L * Math.sin(th)
            const hit = shapeCast(world, shape, { x: 0, y: -h - below, angle }, { x: dx, y: dy })
            const gap = hit ? (0.5 - hit.fraction) * L * Math.sin(th) : Number.NaN
            const ok =
              hit !== null &&
              hit.entity === e &&
              gap >= -1e-9 &&
              gap < tol &&
              Math.abs(hit.nx) < 1e-9 &&
              Math.abs(hit.ny + 1) < 1e-9 &&
              Math.abs(hit.y) < tol
            if (!ok)
              wrong.push(
                `${deg}° ${L} m: ${hit ? `fraction ${hit.fraction} (gap ${gap}), normal (${hit.nx}, ${hit.ny}), y ${hit.y}` : 'no hit'}`,
              )
          }
        }
        expect(wrong).toEqual([])
      })
    }
  }

  it('a sweep that passes just above the floor, parallel or rising, misses it', () => {
    for (const L of LENGTHS) {
      const { world } = floor('polygon', L)
      // 2 mm above the floor (over the stopping gap), level and rising at 0.1°
      expect(
        shapeCast(world, { type: 'circle', radius: 0.25 }, { x: 0, y: -0.252 }, { x: L, y: 0 }),
      ).toBeNull()
      const th = (0.1 * Math.PI) / 180
      expect(
        shapeCast(
          world,
          { type: 'box', width: 0.8, height: 0.4 },
          { x: 0, y: -0.202 },
          { x: L * Math.cos(th), y: -L * Math.sin(th) },
        ),
      ).toBeNull()
    }
  })
})
