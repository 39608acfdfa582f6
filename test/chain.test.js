import { describe, expect, it } from 'vitest'
import * as api from '../src/index.js'
import { makeRegularPolygon } from '../src/math/polygon.js'
import { createRng } from '../src/math/random.js'
import { rigidBodySystems } from '../systems/index.js'

// Issue 30, build item 5: chains, smooth one-sided static terrain (src/chain.js,
// src/collide/chain.js). Default step: dt 1/60 s, 4 substeps; +y is down, g = 10 m/s².

// by name from the namespace, so that on a build without spawnChain each test fails on its own
const {
  attachPipeline,
  contactsOf,
  createPhysicsWorld,
  overlapShape,
  queryAABB,
  raycast,
  removeBody,
  restore,
  setVelocity,
  shapeCast,
  shapesOf,
  snapshot,
  spawnBox,
  spawnCapsule,
  spawnCircle,
  spawnCompound,
  spawnPolygon,
  step,
} = api
const spawnChain = /** @type {any} */ (api).spawnChain

const G = 10

/** @param {Record<string, unknown>} [settings] */
function world0(settings = {}) {
  const world = createPhysicsWorld({ gravity: { x: 0, y: G }, capacity: 4096, ...settings })
  attachPipeline(world, rigidBodySystems)
  return world
}

/** 101 points 1 m apart along y = 0 from x = −10: a 100-segment collinear floor. */
function flatPoints() {
  const pts = []
  for (let i = 0; i <= 100; i++) pts.push({ x: -10 + i, y: 0 })
  return pts
}

/**
 * A 0.5 m box (1 kg/m²) resting on a floor made as `kind`, then pushed to 10 m/s along +x; it
 * runs up to 240 steps (4 s) or until it is slower than 0.5 m/s.
 * @param {'chain' | 'boxes' | 'capsules'} kind @param {number} mu
 */
function slide(kind, mu) {
  const world = world0()
  const pts = flatPoints()
  if (kind === 'chain') spawnChain(world, { points: pts, friction: mu })
  else if (kind === 'capsules')
    spawnCompound(world, {
      type: 'static',
      friction: mu,
      shapes: pts
        .slice(0, -1)
        .map((p, i) => ({ type: 'capsule', x1: p.x, y1: 0, x2: pts[i + 1].x, y2: 0, radius: 0 })),
    })
  else
    for (let i = 0; i < 100; i++)
      spawnBox(world, { type: 'static', x: -9.5 + i, y: 0.5, width: 1, height: 1, friction: mu })
  const b = spawnBox(world, { x: -9, y: -0.25, width: 0.5, height: 0.5, friction: mu })
  for (let i = 0; i < 10; i++) step(world)
  setVelocity(world, b, 10, 0)
  const c = world.components
  const x0 = c.Position.x[b]
  let maxVy = 0,
    minVx = Infinity
  let steps = 0
  for (; steps < 240; steps++) {
    step(world)
    maxVy = Math.max(maxVy, Math.abs(c.Velocity.y[b]))
    minVx = Math.min(minVx, c.Velocity.x[b])
    if (c.Velocity.x[b] < 0.5) break
  }
  return { d: c.Position.x[b] - x0, v: c.Velocity.x[b], maxVy, minVx, steps }
}

describe('chain: sliding across inner vertices', () => {
  it('a box at 10 m/s on a 100-segment collinear chain keeps |v_y| < 1e-3 m/s and its speed (μ = 0); separate boxes and segments catch it', () => {
    const r = slide('chain', 0)
    expect(r.steps).toBe(240) // 40 m, across 40 inner vertices
    expect(r.maxVy).toBeLessThan(1e-3)
    expect(Math.abs(r.v - 10) / 10).toBeLessThan(1e-3)
    expect(Math.abs(r.minVx - 10) / 10).toBeLessThan(1e-3)
    // the defect chains fix: the same floor as 100 static boxes edge to edge, or as one static
    // compound of 100 two-sided segments, trips the box at the joins
    for (const kind of /** @type {const} */ (['boxes', 'capsules'])) {
      const bad = slide(kind, 0)
      expect(bad.maxVy, kind).toBeGreaterThan(0.1)
      expect(bad.d, kind).toBeLessThan(20)
    }
  })

  it('with friction μ = 0.1 the box slows only by friction: v² = v0² − 2μgd within 1 %', () => {
    const r = slide('chain', 0.1)
    expect(r.maxVy).toBeLessThan(1e-3)
    const want = 100 - 2 * 0.1 * G * r.d
    expect(r.d).toBeGreaterThan(25)
    expect(Math.abs(r.v * r.v - want) / want).toBeLessThan(0.01)
  })
})

describe('chain: rolling over a curve', () => {
  it('a disc rolls down a 200-segment circular hill at v = ω·r (1 %) with ½mv²(1 + I/mr²) + mgh kept within 1 % of the drop', () => {
    const world = world0()
    const R = 20,
      r = 0.5,
      N = 200,
      A = Math.PI / 4
    const pts = []
    for (let i = 0; i <= N; i++) {
      const f = -A + (2 * A * i) / N
      pts.push({ x: R * Math.sin(f), y: R - R * Math.cos(f) })
    }
    spawnChain(world, { points: pts, friction: 0.8 })
    const f0 = 0.02
    const b = spawnCircle(world, {
      x: (R + r) * Math.sin(f0),
      y: R - (R + r) * Math.cos(f0),
      radius: r,
      friction: 0.8,
    })
    const c = world.components
    const m = c.Mass.mass[b],
      I = c.Mass.inertia[b]
    expect(I / (m * r * r)).toBeCloseTo(0.5, 12)
    const energy = () =>
      0.5 * m * (c.Velocity.x[b] ** 2 + c.Velocity.y[b] ** 2) +
      0.5 * I * c.AngularVelocity.value[b] ** 2 -
      m * G * c.Position.y[b]
    const E0 = energy(),
      y0 = c.Position.y[b]
    let maxSlip = 0,
      maxDE = 0,
      angle = 0
    // down to 0.5 rad from the top (no slip there: rolling needs μ ≥ sin θ / (7 cos θ − 4) = 0.22)
    for (let i = 0; i < 600 && angle < 0.5; i++) {
      step(world)
      angle = Math.atan2(c.Position.x[b], R - c.Position.y[b])
      const v = Math.hypot(c.Velocity.x[b], c.Velocity.y[b])
      if (v > 0.5) maxSlip = Math.max(maxSlip, Math.abs(v - c.AngularVelocity.value[b] * r) / v)
      maxDE = Math.max(maxDE, Math.abs(energy() - E0))
    }
    expect(angle).toBeGreaterThanOrEqual(0.5)
    const drop = m * G * (c.Position.y[b] - y0)
    expect(drop).toBeGreaterThan(15)
    expect(maxSlip).toBeLessThan(0.01)
    expect(maxDE / drop).toBeLessThan(0.01)
    // on the surface all the way: the centre R + r from the hill's centre (within the slop)
    expect(Math.abs(Math.hypot(c.Position.x[b], c.Position.y[b] - R) - (R + r))).toBeLessThan(0.005)
  })
})

describe('chain: one-sided', () => {
  it('from the back side a chain does not collide: a body coming from below passes, a ray from below passes', () => {
    const world = world0({ gravity: { x: 0, y: 0 } })
    const chain = spawnChain(world, { points: flatPoints() })
    const box = spawnBox(world, { x: 0, y: 2, width: 0.5, height: 0.5, vy: -5 })
    const disc = spawnCircle(world, { x: 3, y: 2, radius: 0.3, vy: -5 })
    const cap = spawnCapsule(world, { x1: 5, y1: 2, x2: 6, y2: 2, radius: 0.2, vy: -5 })
    for (let i = 0; i < 60; i++) step(world)
    const c = world.components
    for (const e of [box, disc, cap]) {
      expect(c.Position.y[e]).toBeCloseTo(-3, 6) // 2 − 5 m/s · 1 s: through, untouched
      expect(c.Velocity.y[e]).toBe(-5)
    }
    // from above they land on it
    for (const e of [box, disc, cap]) setVelocity(world, e, 0, 5)
    for (let i = 0; i < 120; i++) step(world)
    for (const e of [box, disc, cap]) {
      expect(c.Position.y[e]).toBeLessThan(0)
      expect(c.Position.y[e]).toBeGreaterThan(-0.6)
      expect(Math.abs(c.Velocity.y[e])).toBeLessThan(1e-3)
    }
    expect(raycast(world, { x: -2, y: 1, dx: 0, dy: -3 })).toBeNull()
    const hit = raycast(world, { x: -2, y: -1, dx: 0, dy: 3 })
    expect(hit?.entity).toBe(chain)
    expect(hit?.ny).toBeCloseTo(-1, 12)
    expect(hit?.fraction).toBeCloseTo(1 / 3, 12)
    expect(shapesOf(world, chain)).toContain(hit?.shape)
    // shape casts likewise: from above it hits the top, from below it passes
    const down = shapeCast(world, { type: 'circle', radius: 0.2 }, { x: -3, y: -2 }, { x: 0, y: 4 })
    expect(down?.entity).toBe(chain)
    expect(down?.ny).toBeCloseTo(-1, 9)
    expect(
      shapeCast(world, { type: 'box', width: 0.4, height: 0.4 }, { x: -3, y: 2 }, { x: 0, y: -4 }),
    ).toBeNull()
    expect(
      shapeCast(
        world,
        { type: 'capsule', x1: -0.3, y1: 0, x2: 0.3, y2: 0, radius: 0.1 },
        { x: -3, y: 2 },
        { x: 0, y: -4 },
      ),
    ).toBeNull()
    // overlap: a box poking into the top overlaps; one whose centre is behind does not
    expect(overlapShape(world, { type: 'box', width: 1, height: 1 }, { x: -3, y: -0.4 })).toContain(chain)
    expect(overlapShape(world, { type: 'box', width: 1, height: 1 }, { x: -3, y: 0.4 })).not.toContain(chain)
    // the box query finds it by its segments' boxes
    expect(queryAABB(world, -3.2, -0.1, -2.8, 0.1)).toContain(chain)
    expect(queryAABB(world, -3.2, -2, -2.8, -1)).not.toContain(chain)
  })

  it('a loop holds bodies inside when wound counter-clockwise on screen, outside when wound like a polygon', () => {
    const world = world0()
    const n = 64,
      R = 5
    const ring = (/** @type {number} */ cx, /** @type {number} */ sign) => {
      const pts = []
      for (let i = 0; i < n; i++) {
        const t = (sign * 2 * Math.PI * i) / n
        pts.push({ x: cx + R * Math.cos(t), y: R * Math.sin(t) })
      }
      return spawnChain(world, { points: pts, loop: true, friction: 0.3, restitution: 0.5 })
    }
    ring(0, -1) // counter-clockwise on screen (+y down): normals inwards, a container
    ring(20, 1) // positive shoelace area, as a polygon: normals outwards, solid
    const rng = createRng(3)
    const inside = []
    for (let i = 0; i < 20; i++) {
      const x = rng.range(-3, 3),
        y = rng.range(-3, 3)
      const vx = rng.range(-20, 20),
        vy = rng.range(-20, 20)
      inside.push(
        i % 2
          ? spawnCircle(world, { x, y, radius: 0.3, vx, vy })
          : spawnBox(world, { x, y, width: 0.5, height: 0.4, vx, vy }),
      )
    }
    const onTop = spawnBox(world, { x: 20.3, y: -6, width: 0.6, height: 0.6 })
    const fallsOut = spawnCircle(world, { x: 20, y: 0, radius: 0.3 })
    const c = world.components
    let far = 0
    for (let s = 0; s < 300; s++) {
      step(world)
      for (const e of inside) far = Math.max(far, Math.hypot(c.Position.x[e], c.Position.y[e]))
    }
    expect(far).toBeLessThan(R)
    // the box rests on the top of the solid ring, centre 0.3 m above it (within the slop)
    expect(Math.hypot(c.Position.x[onTop] - 20, c.Position.y[onTop])).toBeGreaterThan(R)
    expect(c.Position.y[onTop]).toBeLessThan(-R)
    // the disc started inside the solid ring falls out through its bottom (from the back side)
    expect(c.Position.y[fallsOut]).toBeGreaterThan(R + 10)
  })
})

describe('chain: continuous collision', () => {
  it('fast bodies do not tunnel through a chain: 60 discs, thin boxes and capsules at 50–400 m/s, head on and slanting', () => {
    const world = world0({ gravity: { x: 0, y: 0 } })
    /** @type {{ x: number, y: number }[]} */
    const pts = []
    for (let i = 0; i <= 200; i++) pts.push({ x: -50 + 0.5 * i, y: 0.3 * Math.sin(0.7 * i) })
    spawnChain(world, { points: pts })
    const rng = createRng(11)
    const bodies = []
    for (let i = 0; i < 60; i++) {
      const speed = rng.range(50, 400)
      const a = rng.range(-1.2, 1.2) // from straight down, either way
      const vx = speed * Math.sin(a),
        vy = speed * Math.cos(a)
      const x = rng.range(-30, 30),
        y = rng.range(-8, -2)
      const k = i % 3
      if (k === 0) bodies.push(spawnCircle(world, { x, y, radius: 0.05, vx, vy }))
      else if (k === 1)
        bodies.push(spawnBox(world, { x, y, angle: rng.range(0, 3), width: 0.6, height: 0.04, vx, vy }))
      else bodies.push(spawnCapsule(world, { x1: x, y1: y, x2: x + 0.3, y2: y, radius: 0.03, vx, vy }))
    }
    const c = world.components
    // the chain's height at x (y down: a centre above it has y < surface(x))
    const surface = (/** @type {number} */ x) => {
      const i = Math.min(199, Math.max(0, Math.floor((x + 50) / 0.5)))
      const f = (x + 50) / 0.5 - i
      return (1 - f) * pts[i].y + f * pts[i + 1].y
    }
    let worst = -Infinity
    for (let s = 0; s < 40; s++) {
      step(world)
      // (over the chain: a body that slid off its end flies on)
      for (const e of bodies)
        if (Math.abs(c.Position.x[e]) < 49.5)
          worst = Math.max(worst, c.Position.y[e] - surface(c.Position.x[e]))
    }
    expect(worst).toBeLessThan(0)
  })
})

describe('chain: a settling pile', () => {
  it('100 mixed bodies on a hilly 402-segment chain settle and sleep; none passes through in 30 s', () => {
    const world = world0()
    const h = (/** @type {number} */ x) =>
      1.5 * Math.sin(0.35 * x) + 0.6 * Math.sin(1.1 * x + 0.5) + 0.004 * x * x
    const pts = []
    // walls at both ends: the chain comes down at x = −20 and goes up at x = 20 (free side inwards)
    pts.push({ x: -20, y: h(-20) - 10 })
    for (let i = 0; i <= 400; i++) pts.push({ x: -20 + i * 0.1, y: h(-20 + i * 0.1) })
    pts.push({ x: 20, y: h(20) - 10 })
    spawnChain(world, { points: pts })
    const rng = createRng(7)
    const bodies = []
    for (let i = 0; i < 100; i++) {
      const x = -15 + (i % 15) * 2 + rng.range(-0.2, 0.2)
      const y = -4 - Math.floor(i / 15) * 2
      const angle = rng.range(0, 3)
      const k = i % 5
      if (k === 0)
        bodies.push(spawnBox(world, { x, y, angle, width: rng.range(0.4, 1.2), height: rng.range(0.4, 1.2) }))
      else if (k === 1) bodies.push(spawnCircle(world, { x, y, radius: rng.range(0.2, 0.6) }))
      else if (k === 2)
        bodies.push(
          spawnCapsule(world, { x1: x - 0.5, y1: y, x2: x + 0.5, y2: y + 0.2, radius: rng.range(0.15, 0.4) }),
        )
      else if (k === 3)
        bodies.push(
          spawnPolygon(world, {
            x,
            y,
            angle,
            vertices: makeRegularPolygon(3 + (i % 5), rng.range(0.3, 0.7)),
          }),
        )
      else
        bodies.push(
          spawnCompound(world, {
            x,
            y,
            angle,
            shapes: [
              { type: 'box', x: 0, y: 0, width: 1, height: 0.3 },
              { type: 'circle', x: 0.6, y: 0, radius: 0.25 },
              { type: 'capsule', x1: -0.2, y1: 0.3, x2: -0.2, y2: 0.8, radius: 0.15 },
            ],
          }),
        )
    }
    const c = world.components
    let worst = -Infinity,
      sleptAt = -1
    for (let s = 0; s < 1800; s++) {
      step(world)
      // every centre stays above the surface under it (y down: y < h(x)) and on the terrain
      for (const e of bodies) {
        const x = c.Position.x[e]
        expect(Math.abs(x)).toBeLessThan(20)
        worst = Math.max(worst, c.Position.y[e] - h(x))
      }
      if (sleptAt < 0 && world.q.awake.dense.length === 0) sleptAt = s
    }
    expect(worst).toBeLessThan(0)
    expect(sleptAt).toBeGreaterThan(0)
    expect(world.q.awake.dense.length).toBe(0)
  })
})

describe('chain: the world knows chains', () => {
  it('contact events name the chain body and its segment; removing the chain lets the body fall', () => {
    const world = world0()
    const chain = spawnChain(world, { points: flatPoints() })
    const box = spawnBox(world, { x: 0.5, y: -1, width: 0.5, height: 0.5 }) // over one segment
    /** @type {any[]} */
    let begins = []
    for (let i = 0; i < 60 && begins.length === 0; i++) {
      step(world)
      begins = contactsOf(world, box, 'begin')
    }
    expect(begins.length).toBe(1)
    expect(begins[0].other).toBe(chain)
    expect(shapesOf(world, chain)).toContain(begins[0].otherShape)
    expect(begins[0].ny).toBeCloseTo(1, 6) // from the box towards the chain (down)
    for (let i = 0; i < 30; i++) step(world)
    expect(world.components.Position.y[box]).toBeCloseTo(-0.25, 2)
    removeBody(world, chain)
    step(world)
    expect(contactsOf(world, box, 'end').map((e) => e.other)).toEqual([chain])
    for (let i = 0; i < 30; i++) step(world)
    expect(world.components.Position.y[box]).toBeGreaterThan(1)
  })

  it('snapshots hold chains: a restored world steps bit for bit with the original', () => {
    const world = world0()
    const pts = []
    for (let i = 0; i <= 60; i++) pts.push({ x: -6 + 0.2 * i, y: 0.5 * Math.sin(0.5 * i) })
    spawnChain(world, { points: pts, friction: 0.4 })
    spawnChain(world, {
      points: [
        { x: -8, y: -6 },
        { x: -8, y: 2 },
        { x: 8, y: 2 },
        { x: 8, y: -6 },
      ],
      loop: true,
    })
    for (let i = 0; i < 12; i++)
      if (i % 2) spawnCircle(world, { x: -5 + i, y: -3, radius: 0.3 })
      else spawnBox(world, { x: -5 + i, y: -3, width: 0.5, height: 0.4, angle: 0.3 * i })
    for (let i = 0; i < 40; i++) step(world)
    const snap = JSON.parse(JSON.stringify(snapshot(world)))
    const copy = restore(snap, { systems: rigidBodySystems })
    for (let i = 0; i < 120; i++) {
      step(world)
      step(copy)
    }
    const a = world.components,
      b = copy.components
    for (const e of world.q.dynamic.dense) {
      expect(b.Position.x[e]).toBe(a.Position.x[e])
      expect(b.Position.y[e]).toBe(a.Position.y[e])
      expect(b.Angle.value[e]).toBe(a.Angle.value[e])
    }
    // a tampered chain segment (its ghost vertex on its own endpoint) is refused
    const bad = JSON.parse(JSON.stringify(snapshot(world)))
    const seg = shapesOf(world, world.q.compounds.dense[0])[3]
    const f = bad.components.ChainSegment.fields
    for (const [k, v] of /** @type {const} */ ([
      ['g1x', a.Capsule.p1x[seg]],
      ['g1y', a.Capsule.p1y[seg]],
    ])) {
      const arr = new Float64Array(Uint8Array.from(Buffer.from(f[k].data, 'base64')).buffer)
      arr[seg] = v
      f[k].data = Buffer.from(arr.buffer).toString('base64')
    }
    expect(() => restore(bad, { systems: rigidBodySystems })).toThrow(
      new RegExp(
        `restore: components.Capsule and ChainSegment of chain segment ${seg}: .*ghost vertices apart`,
      ),
    )
  })

  it('each segment is its own broad-phase proxy: a box on a 1000-segment chain is paired with the segments near it only', () => {
    const world = world0()
    const pts = []
    for (let i = 0; i <= 1000; i++) pts.push({ x: -50 + 0.1 * i, y: 0.2 * Math.sin(0.05 * i) })
    const chain = spawnChain(world, { points: pts })
    expect(shapesOf(world, chain).length).toBe(1000)
    const box = spawnBox(world, { x: 0, y: -1, width: 0.5, height: 0.5 })
    let most = 0
    for (let i = 0; i < 90; i++) {
      step(world)
      most = Math.max(most, /** @type {any} */ (world).broadphase.pairCount)
    }
    // the box spans ~6 segments of 0.1 m (plus the margins)
    expect(most).toBeLessThan(20)
    expect(world.components.Position.y[box]).toBeLessThan(0)
  })
})

describe('spawnChain: validation', () => {
  it('rejects bad points with errors that name the function, the field and the value', () => {
    const world = world0()
    const ok = [
      { x: 0, y: 0 },
      { x: 1, y: 0 },
    ]
    expect(() => spawnChain(world, { points: [{ x: 0, y: 0 }] })).toThrow(
      /spawnChain: points must be an array of at least 2/,
    )
    expect(() => spawnChain(world, { points: ok, loop: true })).toThrow(
      /spawnChain: points must be an array of at least 3 .* for a loop, got 2/,
    )
    expect(() => spawnChain(world, { points: 'x' })).toThrow(/spawnChain: points must be an array/)
    expect(() =>
      spawnChain(world, {
        points: [
          { x: 0, y: 0 },
          { x: Number.NaN, y: 0 },
        ],
      }),
    ).toThrow(/spawnChain: points\[1\]\.x must be a finite number, got NaN/)
    expect(() => spawnChain(world, { points: [{ x: 0, y: 0 }, 3] })).toThrow(
      /spawnChain: points\[1\] must be an \{x, y\} object, got 3/,
    )
    expect(() =>
      spawnChain(world, {
        points: [
          { x: 0, y: 0 },
          { x: 1, y: 0 },
          { x: 1, y: 0 },
        ],
      }),
    ).toThrow(
      /spawnChain: points\[1\] and points\[2\] are 0 m apart: a segment must be at least linearSlop = 0.005 m long/,
    )
    expect(() =>
      spawnChain(world, {
        points: [
          { x: 0, y: 0 },
          { x: 0.001, y: 0 },
        ],
      }),
    ).toThrow(/spawnChain: points\[0\] and points\[1\] are 0.001 m apart/)
    expect(() =>
      spawnChain(world, {
        points: [
          { x: 0, y: 0 },
          { x: 1, y: 0 },
          { x: 1, y: 1 },
          { x: 0, y: 0 },
        ],
        loop: true,
      }),
    ).toThrow(/do not repeat the first point/)
    expect(() => spawnChain(world, { points: ok, loop: 1 })).toThrow(
      /spawnChain: loop must be true or false, got 1/,
    )
    expect(() => spawnChain(world, { points: ok, vx: 1 })).toThrow(/spawnChain: unknown option 'vx'/)
    expect(() => spawnChain(world, { points: ok, friction: -1 })).toThrow(
      /spawnChain: .*friction must be >= 0, got -1/,
    )
    expect(() => spawnChain({}, { points: ok })).toThrow(/spawnChain: world/)
    expect(world.q.colliders.dense.length).toBe(0)
  })
})
