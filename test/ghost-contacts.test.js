// Ghost contacts (issue 29, item 1): a body that passes near a shape without touching it must not
// be deflected at all. On edc9daa a ball (r 0.08 m) passing 7 cm beside the end of a static wall
// was turned aside by 8–28 m/s at 15–40 m/s: the pair's contact margin is widened by the step's
// motion and the start-of-step normal of the closest features then stood across the ball's path.
import { describe, expect, it } from 'vitest'
import { spawnBox, spawnCapsule, spawnCircle, spawnSegment, step } from '../src/index.js'
import { rigidWorld } from './helpers/rigid.js'

const R_BALL = 0.08
const SPEEDS = [1, 2.5, 5, 8, 12, 15, 20, 27, 40, 55, 70, 85, 100]
const WALLS = /** @type {const} */ (['capsule', 'segment', 'box'])

/**
 * A static wall along the negative x axis whose end is at x = 0: a capsule (radius 0.1), a
 * 0-radius segment or a 0.2 m thick box. Returns its outline's vertices (world) and rounding.
 * @param {import('../src/world.js').PhysicsWorld} world @param {typeof WALLS[number]} kind
 */
function wall(world, kind) {
  if (kind === 'capsule') {
    spawnCapsule(world, { x1: -2, y1: 0, x2: 0, y2: 0, radius: 0.1, type: 'static' })
    return {
      verts: [
        [-2, 0],
        [0, 0],
      ],
      round: 0.1,
    }
  }
  if (kind === 'segment') {
    spawnSegment(world, { x1: -2, y1: 0, x2: 0, y2: 0 })
    return {
      verts: [
        [-2, 0],
        [0, 0],
      ],
      round: 0,
    }
  }
  spawnBox(world, { x: -1, y: 0, width: 2, height: 0.2, type: 'static' })
  return {
    verts: [
      [-2, -0.1],
      [0, -0.1],
      [0, 0.1],
      [-2, 0.1],
    ],
    round: 0,
  }
}

/**
 * A ball (a disc, or an axis-aligned square of half-size R_BALL) sent along direction
 * (sin θ, cos θ) at `speed` so that its path passes the wall's end with the gap `gap` between the
 * surfaces at the closest approach (exact: the distance from the wall to the strip the ball's
 * outline sweeps, attained along the path's normal). Returns the largest |v − v₀| over the run.
 * @param {typeof WALLS[number]} kind @param {'disc' | 'square'} ball
 * @param {number} speed @param {number} gap @param {number} theta
 */
function pass(kind, ball, speed, gap, theta) {
  const world = rigidWorld({ gravity: { x: 0, y: 0 }, enableSleep: false })
  const { verts, round } = wall(world, kind)
  const ux = Math.sin(theta),
    uy = Math.cos(theta)
  const nx = Math.cos(theta),
    ny = -Math.sin(theta) // the path's normal, on the far side from the wall
  const wallReach = Math.max(...verts.map(([x, y]) => x * nx + y * ny)) + round
  const ballReach = ball === 'disc' ? R_BALL : R_BALL * (Math.abs(nx) + Math.abs(ny))
  const d = gap + wallReach + ballReach
  // start 3 m before the closest approach, run until 3 m past it
  const x0 = d * nx - 3 * ux,
    y0 = d * ny - 3 * uy
  const o = { x: x0, y: y0, vx: speed * ux, vy: speed * uy, restitution: 0, friction: 0.5 }
  const e =
    ball === 'disc'
      ? spawnCircle(world, { ...o, radius: R_BALL })
      : spawnBox(world, { ...o, width: 2 * R_BALL, height: 2 * R_BALL })
  const V = world.components.Velocity
  const steps = Math.ceil(6 / speed / world.settings.dt) + 2
  let dv = 0
  for (let s = 0; s < steps; s++) {
    step(world)
    dv = Math.max(dv, Math.hypot(V.x[e] - speed * ux, V.y[e] - speed * uy))
  }
  return dv
}

describe('a body passing near a static shape is not deflected (ghost contacts)', () => {
  const slop = rigidWorld().settings.linearSlop
  const GAPS = [1.2 * slop, 0.01, 0.03, 0.07, 0.15]
  it.each(WALLS)(
    'a disc passing the end of a %s wall: |Δv| ≤ 1e-9 m/s at 1–100 m/s, gaps from 1.2 slop to 15 cm, three angles',
    (kind) => {
      const bad = []
      for (const theta of [0, Math.PI / 6, -Math.PI / 6])
        for (const gap of GAPS)
          for (const v of SPEEDS) {
            const dv = pass(kind, 'disc', v, gap, theta)
            if (!(dv <= 1e-9))
              bad.push(`θ ${theta.toFixed(2)}, gap ${gap} m, ${v} m/s: |Δv| ${dv.toPrecision(3)}`)
          }
      expect(bad.slice(0, 8)).toEqual([])
    },
  )

  it.each(WALLS)('a square ball passing the end of a %s wall: |Δv| ≤ 1e-9 m/s at 1–100 m/s', (kind) => {
    const bad = []
    for (const gap of GAPS)
      for (const v of SPEEDS) {
        const dv = pass(kind, 'square', v, gap, 0)
        if (!(dv <= 1e-9)) bad.push(`gap ${gap} m, ${v} m/s: |Δv| ${dv.toPrecision(3)}`)
      }
    expect(bad.slice(0, 8)).toEqual([])
  })

  it('under gravity, a disc thrown past the top of a post is not deflected (only gravity changes its velocity)', () => {
    const bad = []
    for (const v of [5, 15, 40, 100])
      for (const gap of [0.01, 0.07]) {
        const world = rigidWorld({ enableSleep: false })
        const g = world.gravity.y
        const { dt, substeps } = world.settings
        // a vertical post whose top end (a capsule cap of radius 0.1, centre at the origin) the
        // disc's path clears by `gap`, its apex above the cap
        spawnCapsule(world, { x1: 0, y1: 0, x2: 0, y2: 3, radius: 0.1, type: 'static' })
        const T = 3 / v // time to reach the post
        const steps = Math.ceil((2 * T) / dt)
        const R = 0.1 + R_BALL
        // the path as the engine integrates a free body (symplectic Euler per substep), lifted
        // until it clears the cap by `gap` (its closest approach, over the substeps' segments)
        let y0 = -(R + gap) + 0.5 * g * T * T
        for (let k = 0; k < 3; k++)
          y0 += clearance(-3, y0, v, -g * T, g, dt / substeps, steps * substeps) - R - gap
        const e = spawnCircle(world, { x: -3, y: y0, vx: v, vy: -g * T, radius: R_BALL })
        const V = world.components.Velocity
        let vy = -g * T
        let dv = 0
        for (let s = 0; s < steps; s++) {
          step(world)
          for (let k = 0; k < substeps; k++) vy += (g * dt) / substeps
          dv = Math.max(dv, Math.hypot(V.x[e] - v, V.y[e] - vy))
        }
        if (!(dv <= 1e-9)) bad.push(`gap ${gap} m, ${v} m/s: |Δv| ${dv.toPrecision(3)}`)
      }
    expect(bad).toEqual([])
  })
})

/**
 * The closest approach to the origin of a free body's path under gravity g (along y), integrated
 * by symplectic Euler in steps of h: the smallest distance to the segments between its positions.
 * @param {number} x @param {number} y @param {number} vx @param {number} vy
 * @param {number} g @param {number} h @param {number} n steps
 */
function clearance(x, y, vx, vy, g, h, n) {
  let best = Infinity
  for (let i = 0; i < n; i++) {
    vy += g * h
    const x1 = x + vx * h,
      y1 = y + vy * h
    const dx = x1 - x,
      dy = y1 - y
    const u = Math.max(0, Math.min(1, -(x * dx + y * dy) / (dx * dx + dy * dy)))
    best = Math.min(best, Math.hypot(x + u * dx, y + u * dy))
    x = x1
    y = y1
  }
  return best
}

describe('a body passing near a dynamic body', () => {
  // between two dynamic bodies a contact within the speculative distance (2 cm) is kept as it is
  // (src/collision/speculative.js: what keeps a deep pile still); beyond it the margin the step's
  // motion adds makes no contact where the bodies do not meet (a bullet's margin covers its whole
  // motion; an ordinary pair's is capped at half the smaller body, and did not deflect here)
  it('a bullet disc passing a free box at rest by 3–15 cm moves neither', () => {
    const bad = []
    for (const gap of [0.03, 0.07, 0.15])
      for (const v of [2.5, 8, 20, 40, 100]) {
        const world = rigidWorld({ gravity: { x: 0, y: 0 }, enableSleep: false })
        // a 1 m box centred at (−0.5, 0): its right face at x = 0; the disc passes beside it
        const box = spawnBox(world, { x: -0.5, y: 0, width: 1, height: 1 })
        const e = spawnCircle(world, { x: R_BALL + gap, y: -3, vy: v, radius: R_BALL, bullet: true })
        const V = world.components.Velocity
        let dv = 0
        for (let s = 0; s < Math.ceil(6 / v / world.settings.dt) + 2; s++) {
          step(world)
          dv = Math.max(dv, Math.hypot(V.x[e], V.y[e] - v), Math.hypot(V.x[box], V.y[box]))
        }
        if (!(dv <= 1e-9)) bad.push(`gap ${gap} m, ${v} m/s: |Δv| ${dv.toPrecision(3)}`)
      }
    expect(bad).toEqual([])
  })
})

// guards: what the fix must keep (these hold on edc9daa too)
describe('contacts that do happen', () => {
  it.each(WALLS)('a disc sent at the middle of a %s wall at 5–500 m/s never passes it', (kind) => {
    for (const v of [...SPEEDS, 200, 500]) {
      const world = rigidWorld({ gravity: { x: 0, y: 0 }, enableSleep: false })
      const { round } = wall(world, kind)
      const near = -(kind === 'box' ? 0.1 : round) - R_BALL // the ball's centre when it touches
      const e = spawnCircle(world, { x: -1, y: -3, vy: v, radius: R_BALL, restitution: 0 })
      const P = world.components.Position
      let maxY = -Infinity
      for (let s = 0; s < 120; s++) {
        step(world)
        maxY = Math.max(maxY, P.y[e])
      }
      expect(maxY, `${v} m/s`).toBeLessThan(near + world.settings.linearSlop)
    }
  })

  it('a disc grazing a wall cap is deflected as a rigid graze is (v·√(1 − (b/R)²), frictionless, e = 0), not stopped', () => {
    // the contact normal where the surfaces meet, not the start-of-step one (which stopped the
    // ball dead: 99 m/s of 100 for a 2 mm graze on edc9daa)
    const R = 0.1 + R_BALL
    for (const overlap of [0.002, 0.01, 0.05, 0.1])
      for (const v of [10, 40, 100]) {
        const world = rigidWorld({ gravity: { x: 0, y: 0 }, enableSleep: false })
        spawnCapsule(world, { x1: -2, y1: 0, x2: 0, y2: 0, radius: 0.1, type: 'static' })
        const b = R - overlap
        const e = spawnCircle(world, { x: b, y: -3, vy: v, radius: R_BALL, restitution: 0, friction: 0 })
        for (let s = 0; s < Math.ceil(6 / v / world.settings.dt); s++) step(world)
        const V = world.components.Velocity
        const dv = Math.hypot(V.x[e], V.y[e] - v)
        // a rigid graze of the cap; the sweep finds the surfaces met within a quarter slop of
        // touching, so at most the graze of a cap a quarter slop larger
        const rigid = v * Math.sqrt(1 - (b / R) ** 2)
        const early = v * Math.sqrt(1 - (b / (R + world.settings.linearSlop / 4)) ** 2)
        expect(dv, `overlap ${overlap} m at ${v} m/s`).toBeGreaterThan(0.98 * rigid)
        expect(dv, `overlap ${overlap} m at ${v} m/s`).toBeLessThan(1.02 * early)
      }
  })
})
