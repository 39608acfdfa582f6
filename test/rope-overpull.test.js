// A rope pulled past its length (issue 29, item 3): a 3 m rope of 20 links from a world anchor to
// a kinematic hand, which moves 2 m further away in 1 s and holds still. No pin can move the hand
// and none can move the anchor, so the pins and tethers cannot all hold: the rope must give way
// somewhere. Before, each pin asked for its whole error at once (biasRate·C, about 200 m/s for a
// 2 m gap) and the links were thrown about at up to 30 m/s for as long as the hand stayed, the
// end link 0.4 m off the hand. Now a tethered rope's pin to a fixed body corrects its error at
// most 3 m/s (systems/solve-joints.js, FIXED_PIN_PUSH) and the rope gives way as the README
// states: at the hand. Its pin stays stretched between the hand and the end link, and the rope hangs on at its
// length from its tethers.
import { describe, expect, it } from 'vitest'
import {
  attachPipeline,
  createPhysicsWorld,
  moveKinematic,
  spawnBox,
  spawnRope,
  step,
  stepN,
} from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'

const L = 3 // m of rope
const N = 20 // links
const OVER = 2 // m past its length, pulled in 1 s

/** @param {boolean} [gravity] */
function overPull(gravity = true) {
  const w = createPhysicsWorld({
    dt: 1 / 60,
    substeps: 4,
    enableSleep: false,
    gravity: { x: 0, y: gravity ? 9.81 : 0 },
  })
  attachPipeline(w, rigidBodySystems)
  const hand = spawnBox(w, { x: L, y: 0, width: 0.1, height: 0.1, type: 'kinematic' })
  const rope = spawnRope(w, { from: { x: 0, y: 0 }, to: { body: hand }, segments: N })
  stepN(w, 60)
  for (let i = 1; i <= 60; i++) {
    moveKinematic(w, hand, L + (OVER * i) / 60, 0)
    step(w)
  }
  moveKinematic(w, hand, L + OVER, 0) // stays there: velocity 0 from now on
  return { w, hand, rope }
}

/** The fastest link's speed, m/s. @param {any} w @param {number[]} links */
function fastest(w, links) {
  const V = w.components.Velocity
  let v = 0
  for (const l of links) v = Math.max(v, Math.hypot(V.x[l], V.y[l]))
  return v
}

/**
 * The world point of joint j's anchor on its body a (side 0) or b (side 1).
 * @param {any} w @param {number} j @param {0 | 1} side @returns {[number, number]}
 */
function anchor(w, j, side) {
  const J = w.components.Joint
  const e = side ? J.b[j] : J.a[j]
  const lx = side ? J.localBx[j] : J.localAx[j],
    ly = side ? J.localBy[j] : J.localAy[j]
  const c = Math.cos(w.components.Angle.value[e]),
    s = Math.sin(w.components.Angle.value[e])
  const P = w.components.Position
  return [P.x[e] + c * lx - s * ly, P.y[e] + s * lx + c * ly]
}

describe('a rope pulled 2 m past its length by a kinematic hand', () => {
  it('does not thrash: no link faster than the hand pulled (2 m/s) once it stops, every one under 0.1 m/s from 3 s on', () => {
    const { w, rope } = overPull()
    let first = 0,
      late = 0
    for (let s = 0; s < 300; s++) {
      step(w)
      if (s < 180) first = Math.max(first, fastest(w, rope.links))
      else late = Math.max(late, fastest(w, rope.links))
    }
    // what is left after the stop is the swing of a sagging rope that was yanked along
    expect(first).toBeLessThan(OVER)
    expect(late).toBeLessThan(0.1)
  })

  it('gives way at the hand: the rope hangs at its length from its tethers, the pin to the hand takes the 2 m', () => {
    const { w, hand, rope } = overPull()
    stepN(w, 180)
    const J = w.components.Joint
    // every link's far end within its tether's length (+2%, against the 67% it is pulled past) of
    // the anchor: the rope is not stretched (the last tether, to the hand, joins two fixed bodies
    // and does nothing; the one before it holds the end link's pull, about 3 cm)
    for (let i = 0; i < N - 1; i++) {
      const t = rope.tethers[i]
      const [x, y] = anchor(w, t, 1)
      expect(Math.hypot(x, y)).toBeLessThan(1.02 * J.length[t])
    }
    // the end link's pin to the hand holds nearly all of the over-pull
    const [ax, ay] = anchor(w, rope.joints[N], 0)
    const P = w.components.Position
    expect(Math.hypot(ax - P.x[hand], ay - P.y[hand])).toBeGreaterThan(0.9 * OVER)
  })

  it('without gravity it comes to rest (under 1 mm/s) within 1 s of the hand stopping', () => {
    const { w, rope } = overPull(false)
    stepN(w, 60)
    expect(fastest(w, rope.links)).toBeLessThan(1e-3)
  })
})
