// Manifold reuse (settings.manifoldReuse, docs/architecture.md "Manifold reuse"): a pair of
// non-disc shapes whose relative pose moved less than the tolerance since its kernel ran rebuilds
// its manifold from the kept kernel output. These tests check that it happens where it should
// (settled piles) and not where it must not (sliding, spinning, teleported bodies), and that the
// physics is the same as colliding every step, to within the tolerance.
import { describe, expect, it } from 'vitest'
import {
  removeBody,
  restore,
  snapshot,
  spawnBox,
  spawnCapsule,
  spawnCircle,
  step,
  teleport,
} from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'
import { rigidWorld } from './helpers/rigid.js'

const G = 9.81

/** Manifolds rebuilt from kept kernel output in the world's last step. */
const reusedOf = (/** @type {import('../src/world.js').PhysicsWorld} */ w) =>
  /** @type {{ reused: number }} */ (w.broadphase).reused

/** A pyramid of `base` unit boxes on a static ground; returns the boxes. */
/** A unit box settled on a static ground for 121 steps, sleeping off (its manifold is then kept). */
function settledBox() {
  const world = rigidWorld({ enableSleep: false })
  spawnBox(world, { x: 0, y: 1, width: 40, height: 2, type: 'static' })
  const b = spawnBox(world, { x: 0, y: -0.5, width: 1, height: 1 })
  for (let s = 0; s < 121; s++) step(world)
  return { world, b }
}

function pyramid(/** @type {any} */ world, /** @type {number} */ base) {
  spawnBox(world, { x: 0, y: 1, width: 4 * base, height: 2, type: 'static' })
  const boxes = []
  for (let row = 0; row < base; row++)
    for (let i = 0; i < base - row; i++)
      boxes.push(
        spawnBox(world, { x: (i - (base - row - 1) / 2) * 1.05, y: -0.5 - row, width: 1, height: 1 }),
      )
  return boxes
}

describe('manifold reuse', () => {
  it('a settled pyramid rebuilds (almost) every manifold instead of colliding it', () => {
    const world = rigidWorld({ enableSleep: false })
    pyramid(world, 10)
    for (let s = 0; s < 300; s++) step(world)
    let reused = 0,
      total = 0
    for (let s = 0; s < 60; s++) {
      step(world)
      reused += reusedOf(world)
      total += world.contacts.count
    }
    expect(total).toBeGreaterThanOrEqual(60 * 100) // 100 manifolds: 45 box–box, 10 on the ground, 45 side by side
    expect(reused / total).toBeGreaterThan(0.95)
  })

  it('is off with manifoldReuse 0, and never reuses a pair with a disc', () => {
    const off = rigidWorld({ enableSleep: false, manifoldReuse: 0 })
    pyramid(off, 5)
    const w = rigidWorld({ enableSleep: false })
    spawnBox(w, { x: 0, y: 1, width: 20, height: 2, type: 'static' })
    for (let i = 0; i < 10; i++) spawnCircle(w, { x: i - 5, y: -0.3, radius: 0.3 })
    for (let s = 0; s < 200; s++) {
      step(off)
      step(w)
      expect(reusedOf(off)).toBe(0)
      expect(reusedOf(w)).toBe(0)
    }
  })

  it('a sliding box stops where v²/2μg says, as without reuse (it slows through the tolerance)', () => {
    const run = (/** @type {number} */ reuse) => {
      const world = rigidWorld({ enableSleep: false, manifoldReuse: reuse })
      spawnBox(world, { x: 0, y: 1, width: 40, height: 2, type: 'static', friction: 0.5 })
      const b = spawnBox(world, { x: 0, y: -0.25, width: 1, height: 0.5, friction: 0.5 })
      for (let s = 0; s < 30; s++) step(world) // settle onto the ground
      const x0 = world.components.Position.x[b]
      world.components.Velocity.x[b] = 0.6
      let reused = 0
      for (let s = 0; s < 120; s++) {
        step(world)
        reused += reusedOf(world)
      }
      return { d: world.components.Position.x[b] - x0, reused }
    }
    const on = run(0.00002)
    const off = run(0)
    const exact = (0.6 * 0.6) / (2 * 0.5 * G)
    // the soft step's own error against the closed form is the same with and without reuse
    expect(Math.abs(off.d - exact)).toBeLessThan(0.002)
    expect(Math.abs(on.d - off.d)).toBeLessThan(0.0005)
    expect(on.reused).toBeGreaterThan(0) // once stopped, the pair is reused
  })

  it('a capsule rolling and a box spinning on the ground are collided afresh every step', () => {
    const world = rigidWorld({ enableSleep: false })
    spawnBox(world, { x: 0, y: 1, width: 200, height: 2, type: 'static', friction: 1 })
    const c = spawnCapsule(world, { x1: -0.5, y1: -0.2, x2: 0.5, y2: -0.2, radius: 0.2 })
    const b = spawnBox(world, { x: 20, y: -0.5, width: 1, height: 1 })
    for (let s = 0; s < 30; s++) step(world)
    world.components.Velocity.x[c] = 3 // slides and tips over: it moves mm per step
    world.components.AngularVelocity.value[b] = 20 // spins, hops, lands: rotates every step
    world.components.Velocity.y[b] = -3
    // the first step after the kick still collides the poses it starts from, which have not moved:
    // its manifolds may be rebuilt
    step(world)
    let reused = 0
    // 10 steps: the capsule slows at about μg, so it still moves centimetres per step
    for (let s = 0; s < 10; s++) {
      step(world)
      reused += reusedOf(world)
    }
    expect(reused).toBe(0)
  })

  it('a box resting on a tilted plank holds still, as without reuse', () => {
    const run = (/** @type {number} */ reuse) => {
      const world = rigidWorld({ enableSleep: false, manifoldReuse: reuse })
      const th = 0.3 // rad: tan 0.3 = 0.31 < μ = 0.8, so the box sticks
      spawnBox(world, { x: 0, y: 0, width: 20, height: 0.5, angle: th, type: 'static', friction: 0.8 })
      const b = spawnBox(world, {
        x: -Math.sin(th) * 0.75,
        y: -Math.cos(th) * 0.75 + 0.01,
        width: 1,
        height: 1,
        angle: th,
        friction: 0.8,
      })
      for (let s = 0; s < 60; s++) step(world)
      const P = world.components.Position
      const x0 = P.x[b],
        y0 = P.y[b]
      let reused = 0
      for (let s = 0; s < 1800; s++) {
        step(world)
        reused += reusedOf(world)
      }
      return { slip: Math.hypot(P.x[b] - x0, P.y[b] - y0), y: P.y[b], reused }
    }
    const on = run(0.00002)
    const off = run(0)
    // 30 s: no creep down the slope, with or without reuse
    expect(off.slip).toBeLessThan(0.001)
    expect(on.slip).toBeLessThan(0.001)
    expect(Math.abs(on.y - off.y)).toBeLessThan(0.0005)
    expect(on.reused).toBeGreaterThan(1700)
  })

  it('a body teleported by more than the tolerance is collided at its new pose', () => {
    const { world, b } = settledBox()
    expect(reusedOf(world)).toBe(1)
    // half a box into the ground: a kept manifold must not be rebuilt from there
    teleport(world, b, { x: 0.3, y: 0 })
    step(world)
    expect(reusedOf(world)).toBe(0)
    // it is pushed out (at most maxPushout), not left inside
    for (let s = 0; s < 120; s++) step(world)
    expect(world.components.Position.y[b]).toBeLessThan(-0.49)
  })

  it('a settled pile of boxes restored from a snapshot replays bit for bit (kept kernel output is state)', () => {
    const world = rigidWorld({ enableSleep: false })
    pyramid(world, 6)
    for (let s = 0; s < 200; s++) step(world)
    const snap = snapshot(world)
    for (let s = 0; s < 100; s++) step(world)
    const P = world.components.Position
    const a = Array.from(P.x.subarray(0, 40)).concat(Array.from(P.y.subarray(0, 40)))
    const copy = restore(JSON.parse(JSON.stringify(snap)), { systems: rigidBodySystems })
    for (let s = 0; s < 100; s++) step(copy)
    const Q = copy.components.Position
    const b = Array.from(Q.x.subarray(0, 40)).concat(Array.from(Q.y.subarray(0, 40)))
    expect(b).toEqual(a)
  })

  it('skipping the copy of a kept output the spare buffer already holds (reuseStamp) changes nothing: churn, sleep, reuse toggled', () => {
    // Twin worlds, the same script; the second's spare buffer has its keys wiped after every step,
    // so its narrow phase never finds a slot it may skip and copies every kept output afresh.
    // Both must stay bit for bit the same while bodies are removed and respawned on recycled ids,
    // a pile falls asleep and wakes, and manifold reuse is switched off and on again.
    /** @param {boolean} poison */
    const run = (poison) => {
      const world = rigidWorld({ enableSleep: true })
      const boxes = pyramid(world, 6)
      /** @type {number[]} */
      const trace = []
      const P = world.components.Position
      for (let s = 0; s < 900; s++) {
        if (s === 200) world.settings.manifoldReuse = 0
        if (s === 230) world.settings.manifoldReuse = 0.005
        if (s === 300 || s === 500) {
          // the top box removed, and a new one (on its recycled id) dropped in its place
          const top = boxes.pop()
          if (top !== undefined) removeBody(world, top)
          boxes.push(spawnBox(world, { x: 0.02, y: -7, width: 1, height: 1 }))
        }
        if (s === 700) spawnBox(world, { x: -6, y: -3, width: 0.5, height: 0.5, vx: 12 }) // wakes the pile
        step(world)
        if (poison) world.contactsPrev.key.fill(-1)
        for (const e of boxes) trace.push(P.x[e], P.y[e])
      }
      return trace
    }
    const a = run(false),
      b = run(true)
    expect(a.length).toBe(b.length)
    let firstDiff = -1
    for (let i = 0; i < a.length && firstDiff < 0; i++) if (!Object.is(a[i], b[i])) firstDiff = i
    expect(firstDiff).toBe(-1)
  })

  it('a snapshot without reuseStamp (taken before it existed) restores and replays bit for bit', () => {
    const world = rigidWorld({ enableSleep: false })
    pyramid(world, 6)
    for (let s = 0; s < 200; s++) step(world)
    const snap = JSON.parse(JSON.stringify(snapshot(world)))
    for (let s = 0; s < 100; s++) step(world)
    const P = world.components.Position
    const a = Array.from(P.x.subarray(0, 40)).concat(Array.from(P.y.subarray(0, 40)))
    const manifolds = snap.worlds?.[0]?.contacts?.manifolds ?? snap.contacts?.manifolds
    expect(manifolds.reuseStamp).toBeDefined()
    delete manifolds.reuseStamp
    const copy = restore(snap, { systems: rigidBodySystems })
    for (let s = 0; s < 100; s++) step(copy)
    const Q = copy.components.Position
    const b = Array.from(Q.x.subarray(0, 40)).concat(Array.from(Q.y.subarray(0, 40)))
    expect(b).toEqual(a)
  })

  it('a box removed and a taller one spawned on its recycled id, same place, is collided as itself', () => {
    const { world, b } = settledBox()
    expect(reusedOf(world)).toBe(1)
    removeBody(world, b)
    // the same centre, twice as tall: its bottom is 0.5 m inside the ground
    const t = spawnBox(world, { x: 0, y: -0.5, width: 1, height: 2 })
    expect(t).toBe(b)
    step(world)
    expect(reusedOf(world)).toBe(0)
    for (let s = 0; s < 120; s++) step(world)
    // pushed out to rest on its own bottom face (centre 1 m above the ground), not the old box's
    expect(world.components.Position.y[t]).toBeCloseTo(-1, 2)
  })

  it('a sleeping pile woken by a thrown box goes on rebuilding its kept manifolds and does not jump', () => {
    const world = rigidWorld()
    const boxes = pyramid(world, 6)
    for (let s = 0; s < 600; s++) step(world)
    expect(world.q.sleeping.dense.length).toBe(boxes.length)
    const P = world.components.Position
    const y0 = boxes.map((e) => P.y[e])
    // a light box dropped gently on the top: the pile wakes, carries it, and stays put
    const top = spawnBox(world, { x: 0, y: -7, width: 0.5, height: 0.5, density: 0.2 })
    let reused = 0
    for (let s = 0; s < 120; s++) {
      step(world)
      reused += reusedOf(world)
    }
    expect(reused).toBeGreaterThan(0)
    for (let i = 0; i < boxes.length; i++) expect(Math.abs(P.y[boxes[i]] - y0[i])).toBeLessThan(0.01)
    expect(P.y[top]).toBeLessThan(-6)
  })

  it('rejects a negative tolerance, naming the setting', () => {
    expect(() => rigidWorld({ manifoldReuse: -1 })).toThrow(/manifoldReuse must be >= 0, got -1/)
  })
})
