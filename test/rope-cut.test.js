// Cutting a rope (issue 29, item 4): spawnRope ties every link to the rope's pinned end with a
// tether (src/rope.js), so removing a link or a pin used to leave the tethers that span the cut in
// place, and they held everything below it: a crate on a 20-link rope whose middle link was
// removed did not move. A cut anywhere (removeBody of any link, removeJoint of any pin, between
// steps or from inside a step's hook, before or after a snapshot → JSON → restore) must free what
// hangs below it: the crate then falls freely, ½·g·t² = 4.905 m in 1 s. The bodies below the cut
// stay pinned to each other, so they integrate gravity by velocity Verlet (exact ½·g·t² at each
// step's end, docs/physics.md "Rigid pendulum energy"); a crate cut loose alone takes symplectic
// Euler, which falls ½·g·t·(t + h) = 4.925 m (h = 1/240 s): the bound, 4.905 m ± 1%, holds both
// and nothing that still hangs (a held crate moves by millimetres).
import { describe, expect, it } from 'vitest'
import {
  attachPipeline,
  createPhysicsWorld,
  removeBody,
  removeJoint,
  restore,
  snapshot,
  spawnBox,
  spawnRope,
  step,
  stepN,
} from '../src/index.js'
import { defineSystem, Phase } from '../src/pipeline.js'
import { rigidBodySystems } from '../systems/index.js'

const FALL = 0.5 * 9.81 // m in 1 s

/** @param {readonly any[]} [systems] @param {boolean} [sleep] */
function world(systems = rigidBodySystems, sleep = true) {
  const w = createPhysicsWorld({ dt: 1 / 60, substeps: 4, enableSleep: sleep })
  attachPipeline(w, systems)
  return w
}

/**
 * A 1 kg crate on a 20-link, 2 m rope, hanging 2 s. `up`: the rope runs from the crate up to
 * the anchor (its tethers then run from the crate, the pinned end it starts at).
 * @param {any} w @param {boolean} [up]
 */
function hang(w, up = false) {
  const crate = spawnBox(w, { x: 0, y: 2.25, width: 0.5, height: 0.5, mass: 1 })
  const top = { x: 0, y: 0 },
    end = { body: crate, anchor: { x: 0, y: 2 } }
  const rope = spawnRope(w, { from: up ? end : top, to: up ? top : end, segments: 20 })
  stepN(w, 120)
  return { crate, rope }
}

/** How far (m, down) the crate moves in the next second. @param {any} w @param {number} crate */
function fallIn1s(w, crate) {
  const y0 = w.components.Position.y[crate]
  stepN(w, 60)
  return w.components.Position.y[crate] - y0
}

describe('cutting a rope frees what hangs below the cut', () => {
  for (const up of [false, true]) {
    it(`removing any one of the 20 links drops the crate 4.9 m in 1 s (rope ${up ? 'from the crate up' : 'from the anchor down'})`, () => {
      /** @type {string[]} */
      const held = []
      for (let i = 0; i < 20; i++) {
        const w = world()
        const { crate, rope } = hang(w, up)
        removeBody(w, rope.links[i])
        const d = fallIn1s(w, crate)
        if (Math.abs(d - FALL) > 0.01 * FALL) held.push(`link ${i}: ${d.toFixed(3)} m`)
      }
      expect(held).toEqual([])
    })

    it(`removing any one of its 21 pins drops the crate 4.9 m in 1 s (rope ${up ? 'from the crate up' : 'from the anchor down'})`, () => {
      /** @type {string[]} */
      const held = []
      for (let j = 0; j < 21; j++) {
        const w = world()
        const { crate, rope } = hang(w, up)
        removeJoint(w, rope.joints[j])
        const d = fallIn1s(w, crate)
        if (Math.abs(d - FALL) > 0.01 * FALL) held.push(`pin ${j}: ${d.toFixed(3)} m`)
      }
      expect(held).toEqual([])
    })
  }

  it('what is above the cut still hangs on its tethers: they stay, the ones across the cut go', () => {
    const w = world()
    const { crate, rope } = hang(w)
    const J = w.components.Joint
    const P = w.components.Position
    const y5 = P.y[rope.links[5]]
    removeBody(w, rope.links[10])
    // tethers to links 0 … 9 stay; those to links 10 … 18 and the crate go
    expect(rope.tethers.filter((t) => w.q.joints.has(t))).toEqual(rope.tethers.slice(0, 10))
    expect(fallIn1s(w, crate)).toBeCloseTo(FALL, 1)
    stepN(w, 60)
    // the upper half still hangs from the anchor, at its length (within 1 cm)
    expect(Math.abs(P.y[rope.links[5]] - y5)).toBeLessThan(0.01)
    for (const t of rope.tethers.slice(0, 10)) expect(J.type[t]).toBe(5)
  })

  it('removing a tether alone cuts nothing: the crate stays on its pins', () => {
    const w = world()
    const { crate, rope } = hang(w)
    const before = w.q.joints.dense.length
    removeJoint(w, rope.tethers[19]) // the crate's own tether
    expect(w.q.joints.dense.length).toBe(before - 1)
    // the crate now hangs on its last two pins alone, which give a few centimetres under its
    // weight (test/rope.test.js, "without tethers"): nowhere near a fall
    expect(Math.abs(fallIn1s(w, crate))).toBeLessThan(0.2)
  })

  it('a cut made inside a step (a preSolve hook removing a link, another removing a pin) frees the crate', () => {
    for (const what of ['link', 'pin']) {
      /** @type {{ link: number, pin: number, armed: boolean }} */
      const cut = { link: 0, pin: 0, armed: false }
      const cutter = defineSystem({
        name: 'cutter',
        phase: Phase.Detect,
        run() {},
        hooks: {
          preSolve(world) {
            if (!cut.armed) return true
            cut.armed = false
            if (what === 'link') removeBody(world, cut.link)
            else removeJoint(world, cut.pin)
            return true
          },
        },
      })
      // a box resting on a static beam beside the anchor (awake: sleeping off) keeps a contact in
      // the world, so the hook runs every step
      const w = world([...rigidBodySystems, cutter], false)
      spawnBox(w, { x: 0, y: -0.2, width: 2, height: 0.2, type: 'static' })
      spawnBox(w, { x: 0.6, y: -0.4, width: 0.2, height: 0.2 })
      const { crate, rope } = hang(w)
      cut.link = rope.links[12]
      cut.pin = rope.joints[7]
      cut.armed = true
      step(w)
      expect(cut.armed).toBe(false)
      expect(fallIn1s(w, crate)).toBeGreaterThan(0.99 * FALL)
    }
  })

  it('a cut rope survives snapshot → JSON → restore bit for bit, and a rope restored before its cut is cut the same', () => {
    // cut, then snapshot: the restored world falls exactly as the original
    const a = world()
    const A = hang(a)
    removeBody(a, A.rope.links[10])
    stepN(a, 10)
    const a2 = restore(JSON.parse(JSON.stringify(snapshot(a))), { systems: rigidBodySystems })
    stepN(a, 50)
    stepN(a2, 50)
    expect(Array.from(a2.components.Position.y)).toEqual(Array.from(a.components.Position.y))
    // snapshot, then cut in both: the restored rope knows its tethers
    const b = world()
    const B = hang(b)
    const b2 = restore(JSON.parse(JSON.stringify(snapshot(b))), { systems: rigidBodySystems })
    removeJoint(b, B.rope.joints[4])
    removeJoint(b2, B.rope.joints[4])
    expect(fallIn1s(b2, B.crate)).toBeCloseTo(FALL, 1)
    stepN(b, 60)
    expect(Array.from(b2.components.Position.y)).toEqual(Array.from(b.components.Position.y))
  })
})
