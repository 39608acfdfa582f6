// A compound body's parts as a game reads them: what a part added with addShape takes from its
// body when it leaves a field out (PartOptions: the density the parts share, the surface, the
// filter), and a part's Position and Angle after every step (its body's pose ∘ the part's
// placement, not the pose detection saw at the start of the step).
import { describe, expect, it } from 'vitest'
import { addShape, MATERIALS, moveKinematic, shapesOf, spawnBox, spawnCompound, step } from '../src/index.js'
import { rigidWorld } from './helpers/rigid.js'

/** @typedef {import('../src/index.js').PhysicsWorld} PhysicsWorld */

describe('addShape: a part that gives no density weighs what the body’s parts weigh', () => {
  it('a body of density 3 gains 3·πr² for a disc given no density (was 1·πr²)', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 } })
    const e = spawnCompound(world, { density: 3, shapes: [{ type: 'box', width: 2, height: 1 }] })
    const M = world.components.Mass
    expect(M.mass[e]).toBeCloseTo(3 * 2, 12)
    const disc = addShape(world, e, { type: 'circle', x: 2, radius: 0.5 })
    expect(world.components.Material.density[disc]).toBe(3)
    expect(M.mass[e]).toBeCloseTo(3 * (2 + Math.PI * 0.25), 12)
  })

  it('a body spawned with a total mass: the new part has the parts’ scaled density', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 } })
    // 10 kg over a 2 m² box: 5 kg/m²
    const e = spawnCompound(world, { mass: 10, shapes: [{ type: 'box', width: 2, height: 1 }] })
    addShape(world, e, { type: 'box', x: 2, width: 1, height: 1 })
    expect(world.components.Mass.mass[e]).toBeCloseTo(10 + 5 * 1, 12)
  })

  it('parts of different densities: the new part takes the body’s mean density, mass over area', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 } })
    // 2 kg/m² over 2 m² and 8 kg/m² over 1 m²: 12 kg over 3 m², 4 kg/m²
    const e = spawnCompound(world, {
      shapes: [
        { type: 'box', width: 2, height: 1, density: 2 },
        { type: 'box', x: 2, width: 1, height: 1, density: 8 },
      ],
    })
    const part = addShape(world, e, { type: 'box', x: -2, width: 1, height: 1 })
    expect(world.components.Material.density[part]).toBeCloseTo(4, 12)
    expect(world.components.Mass.mass[e]).toBeCloseTo(12 + 4, 12)
  })

  it('a sensor part does not count among the parts that share a density, and weighs nothing itself', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 } })
    const e = spawnCompound(world, {
      density: 5,
      shapes: [
        { type: 'box', width: 1, height: 1 },
        { type: 'box', y: 1, width: 1, height: 0.2, sensor: true },
      ],
    })
    const probe = addShape(world, e, { type: 'circle', y: -1, radius: 0.2, sensor: true })
    const disc = addShape(world, e, { type: 'circle', x: 1, radius: 0.5 })
    const D = world.components.Material.density
    expect(D[probe]).toBe(0)
    expect(D[disc]).toBe(5)
    expect(world.components.Mass.mass[e]).toBeCloseTo(5 * (1 + Math.PI * 0.25), 12)
  })

  it('a density or a material given on the part wins; what the material leaves out comes from the body', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 } })
    const e = spawnCompound(world, {
      density: 3,
      friction: 0.2,
      restitution: 0.4,
      shapes: [{ type: 'box', width: 1, height: 1 }],
    })
    const c = world.components
    const plain = addShape(world, e, { type: 'circle', y: -1, radius: 0.3 })
    expect(c.Material.friction[plain]).toBe(0.2)
    expect(c.Material.restitution[plain]).toBe(0.4)
    const slick = addShape(world, e, { type: 'circle', y: 1, radius: 0.3, material: { friction: 0.01 } })
    expect(c.Material.friction[slick]).toBe(0.01)
    expect(c.Material.density[slick]).toBe(3)
    expect(c.Material.restitution[slick]).toBe(0.4)
    const given = addShape(world, e, { type: 'circle', x: 1, radius: 0.3, density: 0.5 })
    expect(c.Material.density[given]).toBe(0.5)
    const metal = addShape(world, e, { type: 'circle', x: -1, radius: 0.3, material: 'metal' })
    expect(c.Material.density[metal]).toBe(MATERIALS.metal.density)
    expect(c.Material.friction[metal]).toBe(MATERIALS.metal.friction)
    expect(c.Material.restitution[metal]).toBe(MATERIALS.metal.restitution)
  })

  it('the part takes the body’s layer and mask, as spawnCompound’s parts do', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 } })
    const e = spawnCompound(world, { layer: 4, mask: 1 | 4, shapes: [{ type: 'box', width: 1, height: 1 }] })
    const F = world.components.CollisionFilter
    const first = shapesOf(world, e)[0]
    const added = addShape(world, e, { type: 'circle', x: 1, radius: 0.3 })
    expect([F.layer[added], F.mask[added]]).toEqual([4, 5])
    expect([F.layer[added], F.mask[added]]).toEqual([F.layer[first], F.mask[first]])
    const own = addShape(world, e, { type: 'circle', x: -1, radius: 0.3, layer: 2, mask: 2 })
    expect([F.layer[own], F.mask[own]]).toEqual([2, 2])
  })
})

/**
 * Largest distance (m) between each part's Position and where its body puts it, Position[e] +
 * R(Angle[e])·(placement − centre of mass), the centre of mass computed here from the parts'
 * areas (density 1 throughout), and each part's |Angle − body angle|.
 * @param {PhysicsWorld} world @param {number} e
 * @param {{ x: number, y: number, area: number }[]} parts placements from the origin, areas
 */
function partError(world, e, parts) {
  const { Position, Angle } = world.components
  let A = 0,
    cx = 0,
    cy = 0
  for (const q of parts) {
    A += q.area
    cx += q.area * q.x
    cy += q.area * q.y
  }
  cx /= A
  cy /= A
  const a = Angle.value[e]
  const cs = Math.cos(a),
    sn = Math.sin(a)
  let worst = 0
  shapesOf(world, e).forEach((p, i) => {
    const ox = parts[i].x - cx,
      oy = parts[i].y - cy
    const wx = Position.x[e] + cs * ox - sn * oy,
      wy = Position.y[e] + sn * ox + cs * oy
    worst = Math.max(worst, Math.hypot(Position.x[p] - wx, Position.y[p] - wy), Math.abs(Angle.value[p] - a))
  })
  return worst
}

describe('a part’s Position and Angle are current after every step', () => {
  const placements = [
    { x: 0, y: 0, area: 1 * 0.5 },
    { x: 1, y: 0.25, area: Math.PI * 0.3 * 0.3 },
  ]
  const shapes = /** @type {import('../src/index.js').PartOptions[]} */ ([
    { type: 'box', width: 1, height: 0.5 },
    { type: 'circle', x: 1, y: 0.25, radius: 0.3 },
  ])

  it('a compound flying at 6 m/s and spinning at 3 rad/s: every part where its body is, to 1e-12 m (it lagged 10 cm a step)', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 } })
    const e = spawnCompound(world, { x: 0, y: 0, vx: 6, omega: 3, shapes })
    let worst = 0
    for (let i = 0; i < 120; i++) {
      step(world)
      worst = Math.max(worst, partError(world, e, placements))
    }
    expect(worst).toBeLessThan(1e-12)
    // and the body did move: 120 steps at 6 m/s is 12 m
    expect(world.components.Position.x[e]).toBeGreaterThan(10)
  })

  it('under gravity, landing, and falling asleep on a floor: current at every step, at rest once asleep', () => {
    const world = rigidWorld()
    spawnBox(world, { x: 0, y: 5.5, width: 20, height: 1, type: 'static' })
    const e = spawnCompound(world, { x: 0, y: 2, vx: 2, omega: 2, shapes })
    const { Velocity, AngularVelocity } = world.components
    let worst = 0
    let asleep = -1
    for (let i = 0; i < 900 && asleep < 0; i++) {
      step(world)
      worst = Math.max(worst, partError(world, e, placements))
      if (world.q.sleeping.has(e)) asleep = i
    }
    expect(asleep).toBeGreaterThan(0)
    expect(worst).toBeLessThan(1e-12)
    for (const p of shapesOf(world, e)) {
      expect([Velocity.x[p], Velocity.y[p], AngularVelocity.value[p]]).toEqual([0, 0, 0])
    }
  })

  it('a kinematic compound driven by moveKinematic: its parts follow it at every step', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 } })
    const e = spawnCompound(world, { type: 'kinematic', x: 0, y: 0, shapes })
    let worst = 0
    for (let i = 0; i < 60; i++) {
      moveKinematic(world, e, 0.1 * (i + 1), 0, 0.05 * (i + 1))
      step(world)
      worst = Math.max(worst, partError(world, e, placements))
    }
    expect(worst).toBeLessThan(1e-12)
    expect(world.components.Position.x[e]).toBeGreaterThan(5)
  })
})
