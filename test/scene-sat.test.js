import { describe, expect, it } from 'vitest'
import { loadScene, step } from '../src/index.js'
import { pairKey } from '../src/collision/contact-store.js'
import sat, { convexParts, satQuery, worldVertices } from '../scenes/sat.js'
import { sceneResources } from '../scenes/resources.js'

/**
 * Brute force: penetration depth of two convex polygons = least projection overlap over all edge normals.
 * @param {ArrayLike<number>} a flat [x0, y0, ...]
 * @param {ArrayLike<number>} b flat [x0, y0, ...]
 */
function depth(a, b) {
  let best = Infinity
  for (const p of [a, b]) {
    const n = p.length / 2
    for (let i = 0; i < n; i++) {
      const j = (i + 1) % n
      const ex = p[2 * j] - p[2 * i],
        ey = p[2 * j + 1] - p[2 * i + 1]
      const len = Math.hypot(ex, ey)
      const nx = ey / len,
        ny = -ex / len
      let a0 = Infinity,
        a1 = -Infinity,
        b0 = Infinity,
        b1 = -Infinity
      for (let k = 0; k < a.length; k += 2) {
        const d = a[k] * nx + a[k + 1] * ny
        a0 = Math.min(a0, d)
        a1 = Math.max(a1, d)
      }
      for (let k = 0; k < b.length; k += 2) {
        const d = b[k] * nx + b[k + 1] * ny
        b0 = Math.min(b0, d)
        b1 = Math.max(b1, d)
      }
      best = Math.min(best, Math.min(a1, b1) - Math.max(a0, b0))
    }
  }
  return best
}

/**
 * Shoelace area of a flat polygon (absolute).
 * @param {ArrayLike<number>} p flat [x0, y0, ...]
 */
function area(p) {
  let s = 0
  for (let i = 0; i < p.length; i += 2) {
    const j = (i + 2) % p.length
    s += p[i] * p[j + 1] - p[j] * p[i + 1]
  }
  return Math.abs(s) / 2
}

describe('sat scene', () => {
  it('concave outlines decompose into convex parts that tile the outline', () => {
    const L = [-0.6, -0.6, 0.9, -0.6, 0.9, -0.1, -0.1, -0.1, -0.1, 0.9, -0.6, 0.9]
    const parts = convexParts(L)
    expect(parts.length).toBeGreaterThanOrEqual(2)
    let sum = 0
    for (const part of parts) {
      sum += area(part)
      // convex: every turn has the same sign
      const n = part.length / 2
      const signs = new Set()
      for (let i = 0; i < n; i++) {
        const a = i,
          b = (i + 1) % n,
          c = (i + 2) % n
        const cross =
          (part[2 * b] - part[2 * a]) * (part[2 * c + 1] - part[2 * a + 1]) -
          (part[2 * b + 1] - part[2 * a + 1]) * (part[2 * c] - part[2 * a])
        signs.add(Math.sign(cross))
      }
      expect(signs.size).toBe(1)
    }
    expect(sum).toBeCloseTo(area(L), 12)
  })

  it('satQuery finds the least-overlap axis and an MTV that separates the pair', () => {
    const a = [0, 0, 2, 0, 2, 1, 0, 1]
    const b = [1.7, 0.2, 3, 0.2, 3, 0.8, 1.7, 0.8] // overlaps a by 0.3 along x
    const q = satQuery(a, b)
    expect(q.depth).toBeCloseTo(0.3, 12)
    expect(q.nx).toBeCloseTo(1, 12)
    expect(q.ny).toBeCloseTo(0, 12)
    const moved = b.map((v, i) => (i % 2 === 0 ? v + q.nx * q.depth : v + q.ny * q.depth))
    expect(depth(a, moved)).toBeCloseTo(0, 12)
  })

  it('every overlapping pair (brute force, > linear slop) has a contact; no contact is beyond its speculative margin (seeded 10 s)', () => {
    // a crowded box (the most shapes the scene offers), so that the run has real overlaps to
    // check: with welds that no longer shake the concave shapes, the default scene settles
    // with few overlaps deeper than the slop
    const world = loadScene(sat, { params: { count: 80 } })
    const S = world.settings
    const c = world.components
    // shapes: polygon bodies and the polygon parts of the concave compound bodies
    const polys = world.q.colliders.dense.filter((/** @type {number} */ e) => c.Shape.type[e] === 2)
    const owner = c.Shape.body
    expect(polys.some((/** @type {number} */ e) => owner[e] !== e)).toBe(true)
    const statics = new Set(
      polys.filter(
        (/** @type {number} */ e) => !world.q.dynamic.has(owner[e]) && !world.q.kinematic.has(owner[e]),
      ),
    )
    /** velocity of shape e's centre: its body's v + ω × r (r: the part's offset, turned) */
    const speedOf = (/** @type {number} */ e) => {
      const b = owner[e]
      const cs = Math.cos(c.Angle.value[b]),
        sn = Math.sin(c.Angle.value[b])
      const rx = cs * c.Shape.offsetX[e] - sn * c.Shape.offsetY[e],
        ry = sn * c.Shape.offsetX[e] + cs * c.Shape.offsetY[e]
      const w = c.AngularVelocity.value[b]
      return Math.hypot(c.Velocity.x[b] - w * ry, c.Velocity.y[b] + w * rx)
    }
    const cap = S.capacity
    let checkedPairs = 0,
      overlapping = 0,
      missed = [],
      beyond = []
    for (let stepNo = 0; stepNo < 600; stepNo++) {
      // state at the start of the step: what detectContacts sees
      const verts = new Map(polys.map((/** @type {number} */ e) => [e, worldVertices(world, e)]))
      const ext = new Map(
        polys.map((/** @type {number} */ e) => [
          e,
          statics.has(e)
            ? 0
            : (speedOf(e) + Math.abs(c.AngularVelocity.value[owner[e]]) * c.Shape.boundRadius[e]) * S.dt,
        ]),
      )
      const must = []
      for (let i = 0; i < polys.length; i++) {
        for (let j = i + 1; j < polys.length; j++) {
          const a = polys[i],
            b = polys[j]
          if (statics.has(a) && statics.has(b)) continue
          if (owner[a] === owner[b]) continue // parts of one body never collide
          const ga = c.CollisionFilter.group[a]
          if (ga < 0 && ga === c.CollisionFilter.group[b]) continue
          if (world.noCollide.has(pairKey(owner[a], owner[b], cap))) continue
          checkedPairs++
          if (
            depth(/** @type {number[]} */ (verts.get(a)), /** @type {number[]} */ (verts.get(b))) >
            S.linearSlop
          )
            must.push([a, b])
        }
      }
      step(world)
      const C = /** @type {NonNullable<typeof world.contacts>} */ (world.contacts)
      const have = new Set()
      for (let i = 0; i < C.count; i++) {
        const a = C.shapeA[i],
          b = C.shapeB[i]
        have.add(pairKey(Math.min(a, b), Math.max(a, b), cap))
        const margin = S.speculativeDistance + (ext.get(a) ?? 0) + (ext.get(b) ?? 0)
        for (let k = 0; k < C.pointCount[i]; k++) {
          if (C.separation[2 * i + k] > margin + 1e-12)
            beyond.push(`step ${stepNo}: ${a}-${b} s = ${C.separation[2 * i + k]} > ${margin}`)
        }
      }
      for (const [a, b] of must) {
        overlapping++
        if (!have.has(pairKey(Math.min(a, b), Math.max(a, b), cap))) missed.push(`step ${stepNo}: ${a}-${b}`)
      }
    }
    expect(checkedPairs).toBeGreaterThan(10000)
    expect(overlapping, 'the run has real overlaps to check').toBeGreaterThan(20)
    expect(missed.slice(0, 5)).toEqual([])
    expect(beyond.slice(0, 5)).toEqual([])
    expect(sat.metrics?.(world).escaped).toBe(0)
  })

  it('the concave outlines are one rigid compound body each and come to rest like the convex ones (10 s, 4 substeps)', () => {
    const world = loadScene(sat, { settings: { enableSleep: false } })
    const c = world.components
    const { compounds, bodies } = sceneResources(world).sat
    expect(compounds.length).toBe(3)
    for (const e of compounds) {
      expect(world.q.compounds.has(e)).toBe(true)
      expect(c.Compound.count[e]).toBeGreaterThan(1)
    }
    expect(world.q.joints.dense.length).toBe(0) // no welds
    for (let i = 0; i < 600; i++) step(world)
    const speed = (/** @type {number} */ e) => Math.hypot(c.Velocity.x[e], c.Velocity.y[e])
    const convex = bodies.filter((/** @type {number} */ e) => !compounds.includes(e))
    const fastestConvex = Math.max(...convex.map(speed))
    const fastestConcave = Math.max(...compounds.map(speed))
    expect(fastestConvex).toBeLessThan(0.1)
    expect(fastestConcave).toBeLessThan(0.1)
    for (const e of compounds) expect(Math.abs(c.AngularVelocity.value[e])).toBeLessThan(0.1)
    expect(sat.metrics?.(world).escaped).toBe(0)
  })

  it('the pointer drags a polygon (pointer joint via dragPointer)', () => {
    const world = loadScene(sat, { params: { gravity: 0 } })
    const e = sceneResources(world).sat.bodies[0]
    const P = world.components.Position
    world.input.dragTarget = e
    world.input.pointerX = 8
    world.input.pointerY = 5
    for (let i = 0; i < 180; i++) step(world)
    expect(Math.hypot(P.x[e] - 8, P.y[e] - 5)).toBeLessThan(0.6)
  })
})
