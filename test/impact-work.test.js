import { describe, expect, it, vi } from 'vitest'
import { runScene } from '../src/index.js'
import circles from '../scenes/circles.js'

/**
 * Issue 29 item 7: the exact-impact pass in a resting pile must cost in proportion to its
 * contacts. Work is counted, not timed: every time-of-impact evaluation the resolver asks of the
 * kernels (counted here by wrapping them), and the resolver's own count of pair visits (times of
 * impact plus resting-solve updates, world.resources.impactResolver.visits).
 */
const calls = { n: 0 }
vi.mock('../src/collide/impact-time.js', async (importOriginal) => {
  const real = /** @type {Record<string, any>} */ (await importOriginal())
  /** @param {(...args: any[]) => any} f */
  const counted =
    (f) =>
    /** @param {any[]} args */
    (...args) => {
      calls.n++
      return f(...args)
    }
  return {
    ...real,
    impactTimeDiscs: counted(real.impactTimeDiscs),
    impactTimeDiscPolygonBlock: counted(real.impactTimeDiscPolygonBlock),
    impactTimeDiscCapsuleBlock: counted(real.impactTimeDiscCapsuleBlock),
  }
})

/**
 * The circles scene as the issue ran it (gravity 9.8, e = 0.5, a 30 m wide box): `count` balls
 * fall into a pile; from 4 s to 5 s, when it has landed, the work per step and per contact manifold.
 * @param {number} count
 */
function pile(count) {
  const from = 240,
    to = 300
  let kernel0 = 0,
    visits0 = 0,
    manifolds = 0,
    kernel = 0,
    visits = 0
  const { world } = runScene(circles, {
    steps: to,
    params: { count, width: 30, height: 10, gravity: 9.8, restitution: 0.5 },
    onStep(w, i) {
      const R = /** @type {{ visits?: number }} */ (w.resources.impactResolver)
      if (i === from - 1) {
        kernel0 = calls.n
        visits0 = R.visits ?? Number.NaN
      }
      if (i >= from) manifolds += w.contacts.awakeCount
      if (i === to - 1) {
        kernel = calls.n - kernel0
        visits = (R.visits ?? Number.NaN) - visits0
      }
    },
  })
  // the pile holds: every ball inside the box, no two discs overlapping by more than the slop
  const width = 30,
    height = 10
  const P = world.components.Position,
    r = world.components.Circle.radius,
    im = world.components.Mass.invMass
  /** @type {number[]} */
  const balls = []
  for (let e = 0; e < r.length; e++) if (r[e] > 0 && im[e] > 0) balls.push(e)
  expect(balls.length).toBe(count)
  let deepest = 0
  for (const a of balls) {
    expect(P.x[a] > 0 && P.x[a] < width && P.y[a] > 0 && P.y[a] < height).toBe(true)
    for (const b of balls)
      if (a < b) deepest = Math.max(deepest, r[a] + r[b] - Math.hypot(P.x[b] - P.x[a], P.y[b] - P.y[a]))
  }
  return { kernel: kernel / manifolds, visits: visits / manifolds, deepest, slop: world.settings.linearSlop }
}

describe('exact impacts in a resting pile', () => {
  it('the work per contact of a 192-ball pile is that of a 48-ball one (times of impact and pair visits per manifold)', {
    timeout: 300_000,
  }, () => {
    // 48 balls lie two deep across the 30 m box, 192 eight deep: four times the contacts
    const small = pile(48)
    const big = pile(192)
    expect(small.deepest).toBeLessThan(2 * small.slop)
    expect(big.deepest).toBeLessThan(2 * big.slop)
    // linear in the contacts: the work per manifold may differ by a margin, not grow with the pile
    expect(big.kernel).toBeLessThan(1.5 * small.kernel)
    expect(big.visits).toBeLessThan(1.5 * small.visits)
    // and it is bounded outright: a few sweeps' worth of visits per manifold and substep
    expect(big.visits).toBeLessThan(40 * 4)
  })
})
