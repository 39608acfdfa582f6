import { describe, expect, it } from 'vitest'
import { aabbOverlap, capsuleAABB, circleAABB, polygonAABB } from '../src/collide/aabb.js'
import { makeBox } from '../src/math/polygon.js'

describe('AABBs', () => {
  it('circle', () => {
    const out = new Float64Array(8)
    circleAABB(1, 2, 0.5, out, 4)
    expect(Array.from(out.slice(4))).toEqual([0.5, 1.5, 1.5, 2.5])
  })

  it('box rotated 45°: half-diagonal extent', () => {
    const verts = new Float64Array([9, 9, ...makeBox(1, 1)])
    const out = new Float64Array(4)
    polygonAABB(10, 0, Math.SQRT1_2, Math.SQRT1_2, verts, 1, 4, out, 0)
    expect(out[0]).toBeCloseTo(10 - Math.SQRT2, 14)
    expect(out[1]).toBeCloseTo(-Math.SQRT2, 14)
    expect(out[2]).toBeCloseTo(10 + Math.SQRT2, 14)
    expect(out[3]).toBeCloseTo(Math.SQRT2, 14)
  })

  it('capsule rotated 90°: endpoints (−1,0),(1,0) → vertical, grown by the radius', () => {
    const out = new Float64Array(4)
    capsuleAABB(5, 5, 0, 1, -1, 0, 1, 0, 0.25, out, 0)
    expect(out[0]).toBeCloseTo(4.75, 14)
    expect(out[1]).toBeCloseTo(3.75, 14)
    expect(out[2]).toBeCloseTo(5.25, 14)
    expect(out[3]).toBeCloseTo(6.25, 14)
  })

  it('overlap is closed: touching counts, a gap does not, on either axis', () => {
    const a = [0, 0, 1, 1]
    expect(aabbOverlap(a, 0, [1, 0, 2, 1], 0)).toBe(true)
    expect(aabbOverlap(a, 0, [1.001, 0, 2, 1], 0)).toBe(false)
    expect(aabbOverlap(a, 0, [0, 1.001, 1, 2], 0)).toBe(false)
    expect(aabbOverlap(a, 0, [-5, -5, 5, 5], 0)).toBe(true)
    expect(aabbOverlap([9, 0.2, 0.2, 0.8, 0.8], 1, a, 0)).toBe(true)
  })
})
