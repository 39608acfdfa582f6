// Issue 11 item 12: energy of a rigid-body pendulum (a circle on a rigid distance joint, L = 2 m,
// θ0 = 60°, dt 1/60 s, 4 substeps, 60 s; bench/lib/rigid-pendulum.js). Target: |ΔE| < 0.285 %
// (Box2D v3 on the same scene: +0.285 %). docs/physics.md "Rigid pendulum energy".
import { describe, expect, it } from 'vitest'
import { pendulumPeriod, spawnCircle, spawnDistanceJoint, step } from '../src/index.js'
import { rigidWorld } from './helpers/rigid.js'

const G = 9.81
const L = 2
const TH0 = Math.PI / 3

/**
 * Runs the pendulum for 60 s. Energies per unit mass, ½v² − g·y at each step's end, relative to the
 * swing energy g·L·(1 − cos θ0): at 60 s and the worst over the run. Also the worst radial
 * velocity |v·u| (u the unit vector from the pivot to the bob) and the period from the
 * same-direction zero crossings of θ (linearly interpolated within the step).
 * @param {Partial<import('../src/settings.js').WorldSettings>} [settings]
 */
function pendulumRun(settings = {}) {
  const world = rigidWorld({
    enableSleep: false,
    dt: 1 / 60,
    substeps: 4,
    gravity: { x: 0, y: G },
    ...settings,
  })
  const x0 = L * Math.sin(TH0),
    y0 = L * Math.cos(TH0)
  const bob = spawnCircle(world, {
    x: x0,
    y: y0,
    radius: 0.1,
    density: 1,
    friction: 0,
    restitution: 0,
    group: -1,
  })
  spawnDistanceJoint(world, { a: 0, b: bob, anchorA: { x: 0, y: 0 }, anchorB: { x: x0, y: y0 }, length: L })
  const dt = world.settings.dt
  const P = world.components.Position,
    V = world.components.Velocity
  const swing = G * L * (1 - Math.cos(TH0))
  const e0 = -G * y0
  let worst = 0
  let raw = 0
  let radial = 0
  let prevTh = TH0
  /** @type {number[]} */
  const crossings = []
  for (let s = 1; s <= 3600; s++) {
    step(world)
    const x = P.x[bob],
      y = P.y[bob]
    const e = 0.5 * (V.x[bob] ** 2 + V.y[bob] ** 2) - G * y
    raw = (e - e0) / swing
    worst = Math.max(worst, Math.abs(raw))
    const len = Math.hypot(x, y)
    radial = Math.max(radial, Math.abs((V.x[bob] * x + V.y[bob] * y) / len))
    const th = Math.atan2(x, y)
    if (prevTh > 0 && th <= 0) crossings.push(s * dt - dt + (dt * prevTh) / (prevTh - th))
    prevTh = th
  }
  const period = (crossings[crossings.length - 1] - crossings[0]) / (crossings.length - 1)
  const T = pendulumPeriod(L, G, TH0)
  return { raw, worst, radial, periodError: Math.abs(period - T) / T, swings: crossings.length }
}

describe('rigid pendulum energy (distance joint, 60 s)', () => {
  // Before the gravity kick was split (symplectic Euler, velocity half a substep ahead of the
  // position) the end-of-step energy swung between −0.49 % and +0.42 % in every swing and was
  // −0.330 % at 60 s. Measured with velocity Verlet: −0.073 % at 60 s, worst −0.077 %; the rest
  // is the rigid joint's soft position correction (docs/physics.md).
  it('|ΔE| < 0.285 % of the swing energy at t = 60 s, and < 0.1 % at every step of the 60 s', () => {
    const r = pendulumRun()
    expect(Math.abs(r.raw)).toBeLessThan(0.00285)
    expect(r.worst).toBeLessThan(0.001)
  })

  // the relax pass projects the second half kick onto the joint: the bob's velocity stays tangent
  it('the bob ends every step with no radial velocity (|v·u| < 1e-9 m/s)', () => {
    expect(pendulumRun().radial).toBeLessThan(1e-9)
  })

  // exact period: 4·√(L/g)·K(sin(θ0/2)); measured 0.0053 % (0.0062 % before the split)
  it('the period over the 60 s is within 0.01 % of the exact (elliptic) period', () => {
    const r = pendulumRun()
    expect(r.swings).toBeGreaterThan(15)
    expect(r.periodError).toBeLessThan(1e-4)
  })
})
