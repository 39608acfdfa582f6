// Ropes that act on rigid bodies (src/rope.js): capsule links on revolute pins, tethered to the
// pinned end by one-sided rope joints. Checked against statics (the anchor carries the whole
// weight below it), inextensibility, contact with other bodies, a 30 s rest window, and the
// lifecycle of its bodies and joints.
import { describe, expect, it } from 'vitest'
import {
  attachPipeline,
  createPhysicsWorld,
  jointForce,
  moveKinematic,
  removeBody,
  removeRope,
  restore,
  snapshot,
  spawnBox,
  spawnCircle,
  spawnRope,
  spawnRopeJoint,
  step,
  stepN,
} from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'

const G = 9.81

/** @param {Partial<import('../src/settings.js').WorldSettings>} [s] */
function world(s = {}) {
  const w = createPhysicsWorld({ dt: 1 / 60, substeps: 4, ...s })
  attachPipeline(w, rigidBodySystems)
  return w
}

/**
 * A crate of mass m hanging on a rope of `segments` links from the world point (0, 0).
 * @param {any} w @param {{ m?: number, segments?: number, L?: number, tethers?: boolean }} [o]
 */
function hangCrate(w, { m = 1, segments = 20, L = 2, tethers = true } = {}) {
  const crate = spawnBox(w, { x: 0, y: L + 0.25, width: 0.5, height: 0.5, mass: m })
  const rope = spawnRope(w, {
    from: { x: 0, y: 0 },
    to: { body: crate, anchor: { x: 0, y: L } },
    segments,
    tethers,
  })
  let ropeMass = 0
  for (const l of rope.links) ropeMass += w.components.Mass.mass[l]
  return { crate, rope, ropeMass, L }
}

/** Sum of the forces every joint at the rope's top (the pin and the tethers) exerts, N. @param {any} w @param {any} rope */
function topForce(w, rope) {
  let fx = 0,
    fy = 0
  for (const j of [rope.joints[0], ...rope.tethers]) {
    const f = jointForce(w, j)
    fx += f.x
    fy += f.y
  }
  return { fx, fy }
}

/** @param {any} w */
function kineticEnergy(w) {
  const { Velocity: V, AngularVelocity: W, Mass: M } = w.components
  let ke = 0
  for (const e of w.q.dynamic.dense)
    ke += 0.5 * M.mass[e] * (V.x[e] ** 2 + V.y[e] ** 2) + 0.5 * M.inertia[e] * W.value[e] ** 2
  return ke
}

/**
 * Kinetic plus gravitational energy of every dynamic body (J; y down, gravity g along +y).
 * @param {import('../src/world.js').PhysicsWorld} w
 */
function totalEnergy(w) {
  const { Position: P, Mass: M } = w.components
  let e = kineticEnergy(w)
  for (const b of w.q.dynamic.dense) e -= M.mass[b] * w.gravity.y * P.y[b]
  return e
}

describe('a crate hanging from a rope', () => {
  for (const m of [1, 10]) {
    it(`the top anchor carries m·g + the rope's weight (m = ${m} kg, 20 links), the stretch stays under 1%`, () => {
      const w = world({ enableSleep: false })
      const { crate, rope, ropeMass, L } = hangCrate(w, { m })
      const y = w.components.Position.y
      let maxStretch = 0
      for (let s = 0; s < 600; s++) {
        step(w)
        if (s >= 120) maxStretch = Math.max(maxStretch, Math.abs(y[crate] - 0.25 - L) / L)
      }
      // statics: the world holds up everything below the top pin; +y is down, so the force on
      // link 0 from the world points up (negative)
      const { fx, fy } = topForce(w, rope)
      expect(Math.abs(fx)).toBeLessThan(1e-6)
      expect(fy / (-(m + ropeMass) * G)).toBeCloseTo(1, 3)
      expect(maxStretch).toBeLessThan(0.01)
    })
  }

  it('without tethers the pins alone stretch under the load (why spawnRope tethers its links)', () => {
    const w = world({ enableSleep: false })
    const { crate, L } = hangCrate(w, { m: 1, tethers: false })
    stepN(w, 600)
    expect((w.components.Position.y[crate] - 0.25 - L) / L).toBeGreaterThan(0.01)
  })

  it('30 s on a 20-link rope (sleep off): no energy gain, KE < 1e-3 J and no drift > 1 cm between 10 s and 30 s', () => {
    const w = world({ enableSleep: false })
    const { crate } = hangCrate(w, { m: 2 })
    const P = w.components.Position
    stepN(w, 600)
    const x10 = P.x[crate],
      y10 = P.y[crate]
    let maxKE = 0,
      maxDrift = 0
    for (let s = 600; s < 1800; s++) {
      step(w)
      maxKE = Math.max(maxKE, kineticEnergy(w))
      maxDrift = Math.max(maxDrift, Math.hypot(P.x[crate] - x10, P.y[crate] - y10))
    }
    expect(maxKE).toBeLessThan(1e-3)
    expect(maxDrift).toBeLessThan(0.01)
    for (const e of w.q.dynamic.dense) expect(Number.isFinite(P.x[e] + P.y[e])).toBe(true)
  })

  // The crate and its rope share a negative collision group (they never collide): a crate that
  // rebounds into its own links is the known failure below, which depends on the exact start.
  it('a crate dropped on a slack rope is caught at the rope length and swings on without gaining energy', () => {
    const w = world()
    const crate = spawnBox(w, { x: 1.5, y: 0.5, width: 0.5, height: 0.5, mass: 3, group: -1 })
    // 3 m of rope from (0, 0) to the crate's top, 1.52 m away: it starts slack, laid out in a V
    spawnRope(w, {
      from: { x: 0, y: 0 },
      to: { body: crate, anchor: { x: 1.5, y: 0.25 } },
      length: 3,
      segments: 20,
      group: -1,
    })
    const P = w.components.Position,
      A = w.components.Angle
    let peak = 0,
      swing = 0,
      early = 0,
      late = 0
    for (let s = 0; s < 1800; s++) {
      step(w)
      // the attachment point (the crate's top centre) in the world
      const d = Math.hypot(
        P.x[crate] + 0.25 * Math.sin(A.value[crate]),
        P.y[crate] - 0.25 * Math.cos(A.value[crate]),
      )
      peak = Math.max(peak, d)
      // in the first seconds the crate rebounds towards the anchor and is caught again, several
      // times (distance 3 m → 0.7 m → 3 m): each catch is a jerk, bounded by `peak`; the swing
      // bound is for the rope once it stays taut (from 10 s)
      if (s >= 600) swing = Math.max(swing, d)
      if (s >= 300 && s < 600) early = Math.max(early, kineticEnergy(w))
      if (s >= 1500) late = Math.max(late, kineticEnergy(w))
    }
    expect(peak).toBeGreaterThan(2.9) // it did fall the whole slack
    // measured: 2.0% at the jerk of the catch, 1.2% at the bottom of the swings after (the joints
    // are soft at jointHertz, and the swing's tension is a few m·g); at rest it is 0.004% (above)
    expect(peak).toBeLessThan(3 * 1.03)
    expect(swing).toBeLessThan(3 * 1.015)
    expect(late).toBeLessThanOrEqual(early * 1.001)
  })

  // The same drop with the links colliding with the crate, from 24 starts 0.7 mm apart (crate
  // x = 1.5 m ± 8.4 mm). The crate falls into its rope; while it touched the link before the one
  // pinned to it, the pins pulled the two together and the contact pushed them apart, both
  // impulses grew, and the warm start released them when the pair parted: after 10 s the total
  // energy had risen by more than 1 J in 8 of the 24 starts (up to +7,052 J). spawnRope now makes
  // an end body and the second link from that end a no-collide pair (src/rope.js); the rest of the
  // rope still collides with the crate and with itself.
  it('a crate that collides with its own rope never gains energy after the catch (24 starts)', () => {
    let worst = 0
    for (let i = 0; i < 24; i++) {
      const dx = (i - 12) * 0.0007
      const w = world()
      const crate = spawnBox(w, { x: 1.5 + dx, y: 0.5, width: 0.5, height: 0.5, mass: 3 })
      spawnRope(w, {
        from: { x: 0, y: 0 },
        to: { body: crate, anchor: { x: 1.5 + dx, y: 0.25 } },
        length: 3,
        segments: 20,
      })
      // energy after the catches (from 10 s) against its value at 10 s
      let e10 = 0
      for (let s = 0; s < 1800; s++) {
        step(w)
        if (s === 599) e10 = totalEnergy(w)
        if (s >= 600) worst = Math.max(worst, totalEnergy(w) - e10)
      }
    }
    expect(worst).toBeLessThan(1) // J
  }, 120_000)
})

describe('a rope acting on other bodies', () => {
  it('pulled sideways, it drags a box along the ground against friction (pull = μ·(m·g + its downward part))', () => {
    const w = world()
    const mu = 0.6
    spawnBox(w, { x: 0, y: 0.5, width: 40, height: 1, type: 'static', friction: mu })
    const box = spawnBox(w, { x: 0, y: -0.5, width: 1, height: 1, mass: 2, friction: mu })
    const hand = spawnBox(w, { x: 3.5, y: -0.5, width: 0.2, height: 0.2, type: 'kinematic' })
    const rope = spawnRope(w, {
      from: { body: hand },
      to: { body: box, anchor: { x: 0.5, y: -0.5 } },
      segments: 12,
    })
    stepN(w, 300) // the rope sags onto the ground, slack; box and rope fall asleep
    expect(w.q.sleeping.dense).toContain(box)
    const P = w.components.Position
    const x0 = P.x[box]
    // the hand walks away at v = 2 m/s for 3 s: the rope goes taut and drags the box behind it
    const v = 2
    for (let i = 1; i <= 180; i++) {
      moveKinematic(w, hand, 3.5 + (v * i) / 60, -0.5)
      step(w)
    }
    expect(P.x[box] - x0).toBeGreaterThan(5.5)
    expect(w.components.Velocity.x[box]).toBeCloseTo(v, 1)
    // and the rope is what pulls it: the box stays the rope's length (plus its half width) behind
    expect(P.x[hand] - P.x[box]).toBeLessThan(3.5 + 0.01)
    // towing at constant speed, the rope's pull on the box balances sliding friction μ·m·g (the
    // last pin and the tether to the box are the joints acting on it; the box is their body b)
    const pin = rope.joints[rope.joints.length - 1],
      tether = rope.tethers[rope.tethers.length - 1]
    const fx = jointForce(w, pin).x + jointForce(w, tether).x
    // the rope leaves the box's side and runs down to the ground: its pull also presses the box
    // down (+y), which adds to the normal force: fx = μ·(m·g + fy)
    const fy = jointForce(w, pin).y + jointForce(w, tether).y
    expect(fy).toBeGreaterThan(0)
    expect(fx / (mu * (2 * G + fy))).toBeCloseTo(1, 2)
  })

  it('a body pinned to a moving kinematic body moves with it (the displacement the solver reads is reset every step)', () => {
    const w = world({ gravity: { x: 0, y: 0 } })
    const box = spawnBox(w, { x: 0, y: 0, width: 1, height: 1, mass: 2 })
    const hand = spawnBox(w, { x: 2, y: 0, width: 0.2, height: 0.2, type: 'kinematic' })
    spawnRopeJoint(w, { a: hand, b: box, length: 2 })
    const P = w.components.Position
    for (let i = 1; i <= 60; i++) {
      moveKinematic(w, hand, 2 + i / 60, 0)
      step(w)
    }
    // a rigid tow at 1 m/s: the distance stays 2 m (it drifted by a whole step's travel each step)
    expect(P.x[hand] - P.x[box]).toBeCloseTo(2, 2)
  })

  it('a ball dropped on a rope bridge does not pass through; the rope sags under it', () => {
    const w = world()
    const rope = spawnRope(w, { from: { x: -2, y: 0 }, to: { x: 2, y: 0 }, length: 5, segments: 24 })
    stepN(w, 240) // the bridge hangs in its catenary
    const P = w.components.Position
    const mid = rope.links[12]
    const sag0 = P.y[mid]
    const ball = spawnCircle(w, { x: 0.05, y: -2, radius: 0.25, density: 20 })
    let passed = false
    for (let s = 0; s < 300; s++) {
      step(w)
      // below the bridge's links near the ball means it went through
      let under = true
      for (const l of rope.links) if (Math.abs(P.x[l] - P.x[ball]) < 0.3 && P.y[l] > P.y[ball]) under = false
      if (under && Math.abs(P.x[ball]) < 1.5) passed = true
    }
    expect(passed).toBe(false)
    expect(P.y[ball]).toBeLessThan(P.y[mid]) // resting on top of the rope
    expect(P.y[mid] - sag0).toBeGreaterThan(0.05) // the rope sags under the ball's weight
  })

  it('lifts a crate: a kinematic hook rising 2 m carries the crate up with it', () => {
    const w = world()
    spawnBox(w, { x: 0, y: 0.5, width: 20, height: 1, type: 'static' })
    const crate = spawnBox(w, { x: 0, y: -0.25, width: 0.5, height: 0.5, mass: 5 })
    const hook = spawnBox(w, { x: 0, y: -2.5, width: 0.2, height: 0.2, type: 'kinematic' })
    spawnRope(w, { from: { body: hook }, to: { body: crate, anchor: { x: 0, y: -0.5 } }, segments: 10 })
    stepN(w, 30)
    const y0 = w.components.Position.y[crate]
    for (let i = 1; i <= 120; i++) moveKinematic(w, hook, 0, -2.5 - i / 60), step(w)
    stepN(w, 60)
    expect(y0 - w.components.Position.y[crate]).toBeGreaterThan(1.9)
  })
})

describe('rope lifecycle', () => {
  it('removing the crate mid-run drops the joints that held it; removing the rope drops the rest', () => {
    const w = world()
    const { crate, rope } = hangCrate(w, { segments: 8 })
    stepN(w, 60)
    const J = w.components.Joint
    removeBody(w, crate)
    for (const j of w.q.joints.dense) expect(J.a[j] !== crate && J.b[j] !== crate).toBe(true)
    stepN(w, 120) // the rope swings free and hangs
    for (const l of rope.links) expect(Number.isFinite(w.components.Position.y[l])).toBe(true)
    // the removed link takes its two pins with it, and the tethers across them (to links 3 … 6;
    // the crate's went with the crate): what hung below the cut falls (test/rope-cut.test.js)
    const before = w.q.joints.dense.length
    removeBody(w, rope.links[3])
    expect(w.q.joints.dense.length).toBe(before - 6)
    stepN(w, 60)
    removeRope(w, rope) // links already gone are skipped
    expect(w.q.joints.dense.length).toBe(0)
    expect(w.q.dynamic.dense.length).toBe(0)
    expect(w.noCollide.size).toBe(0)
  })

  it('churn: 2000 ropes spawned and removed (with steps between) leak no ids, joints or no-collide pairs', () => {
    const w = world({ capacity: 256 })
    spawnBox(w, { x: 0, y: 3, width: 10, height: 1, type: 'static' })
    for (let i = 0; i < 2000; i++) {
      const crate = spawnBox(w, { x: (i % 7) * 0.1, y: 1.5, width: 0.3, height: 0.3 })
      const rope = spawnRope(w, { from: { x: 0, y: 0 }, to: { body: crate }, segments: 5, length: 2 })
      step(w)
      if (i % 2) removeBody(w, crate)
      removeRope(w, rope)
      if (!(i % 2)) removeBody(w, crate)
    }
    expect(w.q.joints.dense.length).toBe(0)
    expect(w.q.dynamic.dense.length).toBe(0)
    expect(w.noCollide.size).toBe(0)
    // 2000 × 22 entities went through a 256-id world: ids were recycled, none leaked
    step(w)
    expect(w.failedEntity ?? 0).toBe(0)
  })

  it('a hanging rope survives snapshot → JSON → restore bit for bit', () => {
    const w = world({ enableSleep: false })
    hangCrate(w, { segments: 6 })
    spawnBox(w, { x: 0, y: 3.5, width: 4, height: 0.5, type: 'static' })
    stepN(w, 30)
    const w2 = restore(JSON.parse(JSON.stringify(snapshot(w))), { systems: rigidBodySystems })
    stepN(w, 60)
    stepN(w2, 60)
    expect(Array.from(w2.components.Position.y)).toEqual(Array.from(w.components.Position.y))
    expect(Array.from(w2.components.Joint.impulseAxial)).toEqual(Array.from(w.components.Joint.impulseAxial))
  })
})

describe('rope validation: clear errors, world unchanged', () => {
  /** @type {[string, (w: any, b: number) => any, RegExp][]} */
  const cases = [
    [
      'no from',
      (w) => spawnRope(w, /** @type {any} */ ({ to: { x: 1, y: 0 } })),
      /spawnRope: from is required/,
    ],
    [
      'bad end',
      (w) => spawnRope(w, /** @type {any} */ ({ from: 3, to: { x: 1, y: 0 } })),
      /spawnRope: from must be/,
    ],
    [
      'NaN end',
      (w) => spawnRope(w, { from: { x: Number.NaN, y: 0 }, to: { x: 1, y: 0 } }),
      /spawnRope: from\.x must be a finite number, got NaN/,
    ],
    [
      'dead body',
      (w) => spawnRope(w, { from: { x: 0, y: 0 }, to: { body: 99 } }),
      /spawnRope: to\.body must be the entity id of a live body, got 99/,
    ],
    [
      'unknown end key',
      (w, b) =>
        spawnRope(w, /** @type {any} */ ({ from: { x: 0, y: 0 }, to: { body: b, ancor: { x: 0, y: 0 } } })),
      /unknown option 'ancor'/,
    ],
    [
      'segments',
      (w) => spawnRope(w, { from: { x: 0, y: 0 }, to: { x: 1, y: 0 }, segments: 2.5 }),
      /spawnRope: segments must be an integer in 1\.\.4096, got 2\.5/,
    ],
    [
      'too short',
      (w) => spawnRope(w, { from: { x: 0, y: 0 }, to: { x: 3, y: 4 }, length: 4 }),
      /spawnRope: length must be at least the distance between from and to \(5 m\), got 4/,
    ],
    [
      'radius',
      (w) => spawnRope(w, { from: { x: 0, y: 0 }, to: { x: 1, y: 0 }, segments: 10, radius: 0.06 }),
      /spawnRope: radius must be > 0 and less than half a link .* got 0\.06/,
    ],
    [
      'density',
      (w) => spawnRope(w, { from: { x: 0, y: 0 }, to: { x: 1, y: 0 }, density: -1 }),
      /spawnRope: density must be > 0, got -1/,
    ],
    [
      'friction',
      (w) => spawnRope(w, { from: { x: 0, y: 0 }, to: { x: 1, y: 0 }, friction: -1 }),
      /friction must be >= 0, got -1/,
    ],
    [
      'both free',
      (w) => spawnRope(w, { from: { x: 0, y: 0, free: true }, to: { x: 1, y: 0, free: true } }),
      /both free/,
    ],
    [
      'tethers',
      (w) => spawnRope(w, /** @type {any} */ ({ from: { x: 0, y: 0 }, to: { x: 1, y: 0 }, tethers: 1 })),
      /spawnRope: tethers must be true or false, got 1/,
    ],
    [
      'typo',
      (w) => spawnRope(w, /** @type {any} */ ({ from: { x: 0, y: 0 }, to: { x: 1, y: 0 }, segmnts: 3 })),
      /spawnRope: unknown option 'segmnts'/,
    ],
    [
      'capacity',
      (w) => spawnRope(w, { from: { x: 0, y: 0 }, to: { x: 100, y: 0 }, segments: 200 }),
      /spawnRope: capacity exceeded: 200 links and their pins need 601 entity ids/,
    ],
    [
      'rope joint length',
      (w, b) => spawnRopeJoint(w, { a: 0, b, length: 0 }),
      /spawnRopeJoint: length must be > 0, got 0/,
    ],
    [
      'jointForce of a body',
      (w, b) => jointForce(w, b),
      /jointForce: e must be a joint entity, got \d+ \(not a joint\)/,
    ],
    [
      'removeRope',
      (w) => removeRope(w, /** @type {any} */ ({ links: [0] })),
      /removeRope: rope\.links must hold entity ids, got 0/,
    ],
  ]
  for (const [name, call, msg] of cases) {
    it(name, () => {
      const w = world({ capacity: 128 })
      const b = spawnBox(w, { x: 0, y: 0, width: 1, height: 1 })
      const snap = JSON.stringify(snapshot(w))
      expect(() => call(w, b)).toThrow(msg)
      expect(JSON.stringify(snapshot(w))).toBe(snap)
    })
  }
})
