// A crate swinging on a chain of pinned links that it can touch (issue 29, item 2): a spawnRope
// rope or a chain of revolute joints built by hand, released sideways or from above the anchor
// (the chain starts slack and the crate falls into it), for 60 s. Gravity is conservative and
// every constraint is passive, so the energy (kinetic plus gravitational, of every dynamic body)
// may only fall: it must never rise by more than 0.5% of m·g·L over its start.
//
// Before the fix a link the crate rested on was solved in that contact as if it weighed the
// crate (mass scaling, src/solver/support.js) while only its pins and tethers held it: the
// contact pushed the crate off with momentum nothing paid for (a 50 kg crate on a 30-link rope
// released sideways: +119% of m·g·L at 19 s; 15 of these 54 starts above +0.5%, up to +12,000%).
import { describe, expect, it } from 'vitest'
import {
  attachPipeline,
  createPhysicsWorld,
  spawnBox,
  spawnCapsule,
  spawnRevoluteJoint,
  spawnRope,
  step,
} from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'

const L = 6 // m, from the anchor (0, 0) to the crate's attachment
const SIZE = 0.5 // m, the crate's side

/**
 * The worst rise of the energy over 60 s, as a fraction of m·g·L.
 * @param {'rope' | 'chain'} kind @param {number} n links @param {number} m crate kg
 * @param {number} deg release angle from straight down
 */
function worstRise(kind, n, m, deg) {
  const w = createPhysicsWorld({ dt: 1 / 60, substeps: 4, enableSleep: false })
  attachPipeline(w, rigidBodySystems)
  const th = (deg * Math.PI) / 180
  const ux = Math.sin(th),
    uy = Math.cos(th)
  const crate = spawnBox(w, {
    x: (L + SIZE / 2) * ux,
    y: (L + SIZE / 2) * uy,
    width: SIZE,
    height: SIZE,
    angle: -th,
    mass: m,
  })
  if (kind === 'rope') {
    spawnRope(w, { from: { x: 0, y: 0 }, to: { body: crate, anchor: { x: L * ux, y: L * uy } }, segments: n })
  } else {
    // capsules pinned end to end; only directly pinned bodies are kept apart
    const seg = L / n
    let prev = 0
    for (let i = 0; i < n; i++) {
      const link = spawnCapsule(w, {
        x1: i * seg * ux,
        y1: i * seg * uy,
        x2: (i + 1) * seg * ux,
        y2: (i + 1) * seg * uy,
        radius: Math.min(0.05, seg / 4),
      })
      spawnRevoluteJoint(w, { a: prev, b: link, x: i * seg * ux, y: i * seg * uy })
      prev = link
    }
    spawnRevoluteJoint(w, { a: prev, b: crate, x: L * ux, y: L * uy })
  }
  const { Position: P, Velocity: V, AngularVelocity: W, Mass: M } = w.components
  const g = w.gravity.y
  const energy = () => {
    let e = 0
    for (const b of w.q.dynamic.dense)
      e +=
        0.5 * M.mass[b] * (V.x[b] ** 2 + V.y[b] ** 2) +
        0.5 * M.inertia[b] * W.value[b] ** 2 -
        M.mass[b] * g * P.y[b]
    return e
  }
  const e0 = energy()
  let worst = Number.NEGATIVE_INFINITY
  for (let s = 0; s < 3600; s++) {
    step(w)
    worst = Math.max(worst, energy() - e0)
  }
  for (const b of w.q.dynamic.dense) expect(Number.isFinite(P.x[b] + P.y[b])).toBe(true)
  return worst / (m * g * L)
}

describe('a crate on a chain it can touch never gains energy (60 s, 54 starts)', () => {
  for (const kind of /** @type {const} */ (['rope', 'chain']))
    for (const n of [10, 20, 30]) {
      it(`${kind} of ${n} links: crates of 1, 5 and 50 kg released at 90°, 120° and 150°`, () => {
        /** @type {string[]} */
        const over = []
        for (const m of [1, 5, 50])
          for (const deg of [90, 120, 150]) {
            const r = worstRise(kind, n, m, deg)
            if (r > 0.005) over.push(`${m} kg at ${deg}°: +${(100 * r).toFixed(2)}%`)
          }
        expect(over).toEqual([])
      }, 120_000)
    }
})
