import { describe, expect, it } from 'vitest'
import { collideCircles } from '../src/collide/circles.js'
import {
  createManifold,
  M_COUNT,
  M_NX,
  M_NY,
  MANIFOLD_SIZE,
  P_AAX,
  P_AAY,
  P_ABX,
  P_ABY,
  P_ID,
  P_SEP,
} from '../src/collide/manifold.js'

const P0 = 3 // base of point 0 (M_POINTS)

describe('manifold layout', () => {
  it('createManifold is a zeroed Float64Array of MANIFOLD_SIZE = 15', () => {
    const m = createManifold()
    expect(m).toBeInstanceOf(Float64Array)
    expect(m.length).toBe(15)
    expect(MANIFOLD_SIZE).toBe(15)
    expect([P_AAX, P_AAY, P_ABX, P_ABY, P_SEP, P_ID]).toEqual([0, 1, 2, 3, 4, 5])
  })
})

describe('collideCircles', () => {
  const out = createManifold()

  it('separated beyond the margin: no point', () => {
    // centres 3 apart, radii 1 + 1: gap 1
    expect(collideCircles(0, 0, 1, 3, 0, 1, 0.5, out)).toBe(0)
    expect(out[M_COUNT]).toBe(0)
  })

  it('within the margin: one speculative point with the positive gap', () => {
    expect(collideCircles(0, 0, 1, 3, 0, 1, 1.5, out)).toBe(1)
    expect(out[M_NX]).toBe(1)
    expect(out[M_NY]).toBe(0)
    expect(out[P0 + P_SEP]).toBeCloseTo(1, 14)
    // surface points (1, 0) and (2, 0): midpoint (1.5, 0)
    expect(out[P0 + P_AAX]).toBeCloseTo(1.5, 14)
    expect(out[P0 + P_AAY]).toBeCloseTo(0, 14)
    expect(out[P0 + P_ABX]).toBeCloseTo(-1.5, 14)
    expect(out[P0 + P_ID]).toBe(0)
  })

  it('touching: excluded at margin 0 (strict <), reported with separation 0 for any positive margin', () => {
    expect(collideCircles(0, 0, 1, 2, 0, 1, 0, out)).toBe(0)
    expect(collideCircles(0, 0, 1, 2, 0, 1, 1e-6, out)).toBe(1)
    expect(out[P0 + P_SEP]).toBeCloseTo(0, 14)
  })

  it('overlapping: negative separation, midpoint between the surfaces', () => {
    expect(collideCircles(0, 0, 1, 1.5, 0, 1, 0, out)).toBe(1)
    expect(out[P0 + P_SEP]).toBeCloseTo(-0.5, 14)
    // surfaces at x = 1 (A) and x = 0.5 (B)
    expect(out[P0 + P_AAX]).toBeCloseTo(0.75, 14)
    expect(out[P0 + P_ABX]).toBeCloseTo(0.75 - 1.5, 14)
  })

  it('diagonal 3-4-5 case, different radii, off the origin', () => {
    // A (1, 2) r 0.5, B (4, 6) r 1: distance 5, n = (0.6, 0.8), separation 3.5
    expect(collideCircles(1, 2, 0.5, 4, 6, 1, 4, out)).toBe(1)
    expect(out[M_NX]).toBeCloseTo(0.6, 14)
    expect(out[M_NY]).toBeCloseTo(0.8, 14)
    expect(out[P0 + P_SEP]).toBeCloseTo(3.5, 14)
    // surface points (1.3, 2.4) and (3.4, 5.2): midpoint (2.35, 3.8)
    expect(out[P0 + P_AAX]).toBeCloseTo(1.35, 14)
    expect(out[P0 + P_AAY]).toBeCloseTo(1.8, 14)
    expect(out[P0 + P_ABX]).toBeCloseTo(-1.65, 14)
    expect(out[P0 + P_ABY]).toBeCloseTo(-2.2, 14)
  })

  it('y-down: B below A (larger y) gives normal (0, +1)', () => {
    collideCircles(0, 0, 1, 0, 1.9, 1, 0, out)
    expect(out[M_NX]).toBe(0)
    expect(out[M_NY]).toBe(1)
  })

  it('concentric: fixed normal (0, 1), separation −(ra + rb), no NaN', () => {
    expect(collideCircles(2, 3, 1, 2, 3, 0.5, 0, out)).toBe(1)
    expect(out[M_NX]).toBe(0)
    expect(out[M_NY]).toBe(1)
    expect(out[P0 + P_SEP]).toBe(-1.5)
    for (let i = 0; i < 3 + 6; i++) expect(Number.isFinite(out[i])).toBe(true)
    // surfaces at y = 4 (A) and y = 2.5 (B): midpoint y = 3.25
    expect(out[P0 + P_AAY]).toBeCloseTo(0.25, 14)
  })

  it('swapping A and B flips the normal, keeps the separation and the world contact point', () => {
    collideCircles(1, 2, 0.5, 1.8, 2.6, 0.7, 0, out)
    const n = [out[M_NX], out[M_NY]]
    const sep = out[P0 + P_SEP]
    const point = [1 + out[P0 + P_AAX], 2 + out[P0 + P_AAY]]
    collideCircles(1.8, 2.6, 0.7, 1, 2, 0.5, 0, out)
    expect(out[M_NX]).toBeCloseTo(-n[0], 14)
    expect(out[M_NY]).toBeCloseTo(-n[1], 14)
    expect(out[P0 + P_SEP]).toBeCloseTo(sep, 14)
    expect(1.8 + out[P0 + P_AAX]).toBeCloseTo(point[0], 14)
    expect(2.6 + out[P0 + P_AAY]).toBeCloseTo(point[1], 14)
  })
})
