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

  // Gauss–Seidel soft welds sagged 138 mm here (the static deflection of springs k = I·ω² under the
  // bending moment); welds forming a tree are solved exactly (docs/physics.md "Weld trees").
  it('a welded beam of 10 boxes on two end supports bends < 1 mm under gravity', () => {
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
    // and it stays in one piece at rest: every weld point of a box meets its neighbour's
    for (let i = 1; i < 10; i++) expect(Math.abs(P.x[boxes[i]] - P.x[boxes[i - 1]] - 1)).toBeLessThan(1e-3)
  })

  it('a cantilever of 5 light boxes welded to a wall holds a 1000× heavier box at its tip (< 1 mm)', () => {
    const world = rigidWorld({ enableSleep: false })
    const wall = spawnBox(world, { x: -0.5, y: 0, width: 1, height: 4, type: 'static' })
    const boxes = []
    for (let i = 0; i < 6; i++)
      boxes.push(
        spawnBox(world, { x: i + 0.5, y: 0, width: 1, height: 0.2, density: i === 5 ? 1000 : 1, group: -1 }),
      )
    spawnWeldJoint(world, { a: wall, b: boxes[0], x: 0, y: 0 })
    for (let i = 1; i < 6; i++) spawnWeldJoint(world, { a: boxes[i - 1], b: boxes[i], x: i, y: 0 })
    const P = world.components.Position,
      V = world.components.Velocity
    let fastest = 0
    for (let s = 1; s <= 1800; s++) {
      step(world)
      for (const e of boxes) fastest = Math.max(fastest, Math.hypot(V.x[e], V.y[e]))
    }
    // the tip box's centre stays on the beam's line (a rigid cantilever does not bend)
    expect(Math.abs(P.y[boxes[5]])).toBeLessThan(0.001)
    expect(fastest).toBeLessThan(0.05)
  })

  it('a closed loop of welds (Gauss–Seidel path) and a twice-fixed beam stay bounded and together', () => {
    const world = rigidWorld({ enableSleep: false })
    const left = spawnBox(world, { x: -0.5, y: 0, width: 1, height: 1, type: 'static' })
    const right = spawnBox(world, { x: 5.5, y: 0, width: 1, height: 1, type: 'static' })
    const boxes = []
    for (let i = 0; i < 5; i++)
      boxes.push(spawnBox(world, { x: i + 0.5, y: 0, width: 1, height: 0.2, group: -1 }))
    spawnWeldJoint(world, { a: left, b: boxes[0], x: 0, y: 0 })
    for (let i = 1; i < 5; i++) spawnWeldJoint(world, { a: boxes[i - 1], b: boxes[i], x: i, y: 0 })
    spawnWeldJoint(world, { a: boxes[4], b: right, x: 5, y: 0 })
    // a square of four boxes welded corner to corner (a loop)
    const sq = [
      [8, 0],
      [9, 0],
      [9, 1],
      [8, 1],
    ].map(([x, y]) => spawnBox(world, { x, y: y - 5, width: 0.5, height: 0.5, group: -1 }))
    for (let i = 0; i < 4; i++) {
      const A = sq[i],
        B = sq[(i + 1) % 4]
      const P = world.components.Position
      spawnWeldJoint(world, { a: A, b: B, x: (P.x[A] + P.x[B]) / 2, y: (P.y[A] + P.y[B]) / 2 })
    }
    spawnBox(world, { x: 8.5, y: 2, width: 10, height: 1, type: 'static' })
    const P = world.components.Position,
      V = world.components.Velocity
    for (let s = 1; s <= 1800; s++) step(world)
    for (const e of [...boxes, ...sq]) expect(Math.hypot(V.x[e], V.y[e])).toBeLessThan(0.05)
    for (const e of boxes) expect(Math.abs(P.y[e])).toBeLessThan(0.01)
    expect(Math.abs(P.x[sq[1]] - P.x[sq[0]] - 1)).toBeLessThan(0.01)
  })
})
