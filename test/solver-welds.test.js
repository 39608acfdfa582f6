// Welds must not inject energy (issue: a five-pointed star welded from 4 convex parts, dropped
// on a floor, reached 16 → 47 m/s within 10 s at 4 substeps). Target: at rest (< 0.1 m/s) at
// 10 s at the library defaults; and a welded beam of 10 boxes bends < 1 mm under gravity.
import { describe, expect, it } from 'vitest'
import { spawnBox, spawnPolygon, spawnWeldJoint, step } from '../src/index.js'
import { convexParts } from '../scenes/sat.js'
import { rigidWorld } from './helpers/rigid.js'

/** A five-pointed star (outer radius 1.1 m, inner 0.45 m) centred at (0, y). */
function starOutline(/** @type {number} */ y) {
  const pts = []
  for (let k = 0; k < 10; k++) {
    const r = k % 2 ? 0.45 : 1.1
    const a = -Math.PI / 2 + (k * Math.PI) / 5
    pts.push(r * Math.cos(a), y + r * Math.sin(a))
  }
  return pts
}

describe('weld joints', () => {
  it('a star welded from its convex parts, dropped on a floor, is at rest after 10 s (4 substeps)', () => {
    const world = rigidWorld({ enableSleep: false })
    spawnBox(world, { x: 0, y: 1, width: 40, height: 2, type: 'static' })
    const parts = convexParts(starOutline(-3)).map((vertices) => spawnPolygon(world, { vertices, group: -1 }))
    expect(parts.length).toBeGreaterThan(2)
    for (let i = 1; i < parts.length; i++) spawnWeldJoint(world, { a: parts[0], b: parts[i] })
    const V = world.components.Velocity,
      W = world.components.AngularVelocity,
      P = world.components.Position
    let fastest = 0
    for (let s = 1; s <= 600; s++) {
      step(world)
      if (s > 540) for (const e of parts) fastest = Math.max(fastest, Math.hypot(V.x[e], V.y[e]))
    }
    expect(fastest).toBeLessThan(0.1)
    for (const e of parts) expect(Math.abs(W.value[e])).toBeLessThan(0.1)
    // it landed where it was dropped, on the floor (not thrown about)
    for (const e of parts) expect(Math.abs(P.x[e])).toBeLessThan(2)
  })

  // Known failure: the welds are soft constraints at jointHertz (60 Hz), so a welded beam is a
  // chain of angular springs k = I·ω² that sag under the beam's own bending moment: measured
  // 138 mm at midspan for ten 1 m × 0.2 m boxes on two end supports.
  it.fails('a welded beam of 10 boxes on two end supports bends < 1 mm under gravity', () => {
    const world = rigidWorld({ enableSleep: false })
    spawnBox(world, { x: 0.25, y: 0.6, width: 0.5, height: 1, type: 'static' })
    spawnBox(world, { x: 9.75, y: 0.6, width: 0.5, height: 1, type: 'static' })
    const boxes = []
    for (let i = 0; i < 10; i++) boxes.push(spawnBox(world, { x: i + 0.5, y: 0, width: 1, height: 0.2 }))
    for (let i = 1; i < 10; i++) spawnWeldJoint(world, { a: boxes[i - 1], b: boxes[i], x: i, y: 0 })
    for (let s = 0; s < 600; s++) step(world)
    const P = world.components.Position
    const ys = boxes.map((e) => P.y[e])
    const sag = Math.max(...ys) - (ys[0] + ys[9]) / 2
    expect(sag).toBeLessThan(0.001)
  })
})
