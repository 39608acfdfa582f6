import { describe, expect, it } from 'vitest'
import { runScene, spawnBox, stepN } from '../src/index.js'
import pyramid from '../scenes/pyramid.js'
import { rigidWorld } from './helpers/rigid.js'

const g = 9.81

/**
 * A 0.5 m box resting on a static slope of angle θ (slope surface through the origin, tilted
 * about z; +y down, so a positive angle lowers the +x side). Returns displacement along the
 * slope after `seconds`, and the time series for the acceleration fit.
 * @param {number} theta
 * @param {number} mu
 * @param {number} seconds
 */
function boxOnSlope(theta, mu, seconds) {
  const world = rigidWorld({ enableSleep: false })
  const c = Math.cos(theta),
    s = Math.sin(theta)
  // slope: a long thin static box whose top face passes through the origin
  spawnBox(world, {
    x: -0.5 * s,
    y: 0.5 * c,
    width: 40,
    height: 1,
    angle: theta,
    type: 'static',
    friction: mu,
  })
  const h = 0.25
  const box = spawnBox(world, { x: -h * s, y: -h * c, width: 0.5, height: 0.5, angle: theta, friction: mu })
  const P = world.components.Position
  const x0 = P.x[box],
    y0 = P.y[box]
  const samples = []
  const steps = Math.round(seconds * 60)
  for (let i = 0; i < steps; i++) {
    stepN(world, 1)
    samples.push([world.time, (P.x[box] - x0) * c + (P.y[box] - y0) * s])
  }
  return { along: samples[samples.length - 1][1], samples }
}

describe('Coulomb friction on a slope', () => {
  it('stays put when μ > tan θ (drift < 1 mm in 5 s)', () => {
    const theta = (20 * Math.PI) / 180 // tan θ = 0.364
    const { along } = boxOnSlope(theta, 0.6, 5)
    expect(Math.abs(along)).toBeLessThan(1e-3)
  })

  it('slides with a = g(sin θ − μ cos θ) within 2% when μ < tan θ', () => {
    const theta = (30 * Math.PI) / 180
    const mu = 0.2
    const { samples } = boxOnSlope(theta, mu, 2)
    // fit s = s0 + v0 t + ½ a t² by least squares over the last 1.5 s (after contact settles)
    const pts = samples.filter(([t]) => t > 0.5)
    const S = [0, 0, 0, 0, 0]
    const T = [0, 0, 0]
    for (const [t, x] of pts) {
      const f = [1, t, t * t]
      for (let i = 0; i < 5; i++) S[i] += t ** i
      for (let i = 0; i < 3; i++) T[i] += f[i] * x
    }
    // normal equations for [s0, v0, a/2]
    const A = [
      [S[0], S[1], S[2]],
      [S[1], S[2], S[3]],
      [S[2], S[3], S[4]],
    ]
    const sol = solve3(A, T)
    const a = 2 * sol[2]
    const expected = g * (Math.sin(theta) - mu * Math.cos(theta))
    expect(Math.abs(a - expected) / expected).toBeLessThan(0.02)
  })
})

/**
 * Gaussian elimination for a 3×3 system.
 * @param {number[][]} A
 * @param {number[]} b
 */
function solve3(A, b) {
  const M = A.map((r, i) => [...r, b[i]])
  for (let i = 0; i < 3; i++) {
    for (let j = i + 1; j < 3; j++) {
      const f = M[j][i] / M[i][i]
      for (let k = i; k < 4; k++) M[j][k] -= f * M[i][k]
    }
  }
  const x = [0, 0, 0]
  for (let i = 2; i >= 0; i--) {
    let s = M[i][3]
    for (let k = i + 1; k < 3; k++) s -= M[i][k] * x[k]
    x[i] = s / M[i][i]
  }
  return x
}

describe('stacking', () => {
  it('pyramid base 20 (boxes exactly touching, 60 Hz, 4 substeps, no sleep): every box within 4 cm after 10 s', () => {
    const { metrics } = runScene(pyramid, {
      seconds: 10,
      params: { base: 20 },
      settings: { enableSleep: false },
    })
    expect(metrics.fallen).toBe(0)
    expect(metrics.maxDrift).toBeLessThan(0.04)
  })

  // Pyramid base 60 (no box more than 0.5 m from its start after 10 s, none fallen) is checked, more
  // strictly, by test/solver-stacks.test.js on the same scene and settings: drift ≤ 0.27 m at 10 s,
  // < 1 cm more by 30 s, none fallen (1,830 boxes for 600 steps twice was 15 s of the suite).

  it('a 100 kg box on a 1 kg box on the ground stays put (drift < 2 cm in 10 s)', () => {
    const world = rigidWorld({ enableSleep: false })
    spawnBox(world, { x: 0, y: 1, width: 20, height: 2, type: 'static' })
    const light = spawnBox(world, { x: 0, y: -0.5, width: 1, height: 1, mass: 1 })
    const heavy = spawnBox(world, { x: 0, y: -1.5, width: 1, height: 1, mass: 100 })
    stepN(world, 600)
    const P = world.components.Position
    expect(Math.hypot(P.x[light], P.y[light] + 0.5)).toBeLessThan(0.02)
    expect(Math.hypot(P.x[heavy], P.y[heavy] + 1.5)).toBeLessThan(0.02)
  })

  it('a 10-box vertical stack stands for 10 s (every box within 2 cm)', () => {
    const world = rigidWorld({ enableSleep: false })
    spawnBox(world, { x: 0, y: 1, width: 20, height: 2, type: 'static' })
    const boxes = []
    for (let i = 0; i < 10; i++) boxes.push(spawnBox(world, { x: 0, y: -0.5 - i, width: 1, height: 1 }))
    stepN(world, 600)
    const P = world.components.Position
    boxes.forEach((e, i) => {
      expect(Math.hypot(P.x[e], P.y[e] + 0.5 + i)).toBeLessThan(0.02)
    })
  })
})
