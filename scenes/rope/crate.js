import { defineScene } from '../../src/scene.js'
import { resourceState } from '../../src/snapshot-codec.js'
import { spawnBox, spawnCircle } from '../../src/body.js'
import { jointForce } from '../../src/joints.js'
import { spawnRope } from '../../src/rope.js'
import { rigidBodySystems } from '../../systems/index.js'
import { sceneResources } from '../resources.js'

/**
 * The rigid rope (src/rope.js) beside the spring rope: a crate hanging from a beam on a rope of
 * capsule links, and a rope bridge a ball is dropped on. The rope's links are rigid bodies, so
 * they collide with the crate and the ball and carry their weight to the anchors. The HUD
 * compares the force the top anchor carries (its pin and tethers, jointForce) with the weight
 * below it, (M + m_rope)·g, and shows the rope's stretch. Drag the crate to swing it.
 */
export default defineScene({
  id: 'rope-crate',
  // what setup() builds besides the bodies, kept by snapshots (restore puts it back)
  state: resourceState('crateRope'),
  title: 'Rope and crate',
  description:
    'A crate hangs from a rope of rigid links pinned end to end; a ball lands on a rope bridge. The ropes collide with bodies and carry their weight.',
  hint: 'Drag the crate to swing it or the ball to bounce it on the bridge. The panel compares the anchor force with the weight.',
  systems: rigidBodySystems,
  settings: { dt: 1 / 60, substeps: 4 },
  params: {
    segments: { value: 20, min: 2, max: 80, step: 1, integer: true, label: 'links' },
    length: { value: 3, min: 0.5, max: 6, step: 0.1, label: 'rope length (m)' },
    crateMass: { value: 5, min: 0.1, max: 100, step: 0.1, label: 'crate mass M (kg)' },
    ballDensity: { value: 10, min: 0.5, max: 50, step: 0.5, label: 'ball density (kg/m²)' },
  },
  bounds: { minX: -30, minY: -30, maxX: 30, maxY: 10 },
  view: (p) => ({ minX: -4.5, minY: -0.8, maxX: 5, maxY: p.length + 1.2 }),
  metricsSpec: {
    anchorForce: { label: 'top anchor force', unit: 'N', group: 'Crate rope' },
    weight: { label: 'weight below it (M + m_rope)·g', unit: 'N', group: 'Crate rope' },
    stretch: { label: 'stretch', percent: true, digits: 3, group: 'Crate rope' },
    bridgeSag: { label: 'bridge sag', unit: 'm', digits: 3, group: 'Bridge' },
    kinetic: { label: 'kinetic', unit: 'J', group: 'Energy' },
  },
  plots: [{ title: 'Anchor force and weight', unit: 'N', series: ['anchorForce', 'weight'] }],
  setup(world, p) {
    // the beam the crate hangs from (10 cm above the rope's top pin, so the first link does not
    // rest against it and the pin carries the whole load), and the floor
    spawnBox(world, { x: -2, y: -0.25, width: 2, height: 0.3, type: 'static' })
    spawnBox(world, { x: 0, y: p.length + 1.5, width: 40, height: 1, type: 'static' })
    const crate = spawnBox(world, {
      x: -2,
      y: p.length + 0.3,
      width: 0.6,
      height: 0.6,
      mass: p.crateMass,
      color: 0xc49a6c,
    })
    const crateRope = spawnRope(world, {
      from: { x: -2, y: 0 },
      to: { body: crate, anchor: { x: -2, y: p.length } },
      segments: p.segments,
    })
    // a rope bridge between two posts, slack by 10%, and a ball above it
    spawnBox(world, { x: 0.8, y: 0.6, width: 0.2, height: 1.2, type: 'static' })
    spawnBox(world, { x: 4.2, y: 0.6, width: 0.2, height: 1.2, type: 'static' })
    const bridge = spawnRope(world, {
      from: { x: 0.9, y: 0.05 },
      to: { x: 4.1, y: 0.05 },
      length: 3.2 * 1.1,
      segments: 24,
      color: 0xa1887f,
    })
    spawnCircle(world, { x: 2.6, y: -0.6, radius: 0.2, density: p.ballDensity, color: 0xef5350 })
    let ropeMass = 0
    for (const l of crateRope.links) ropeMass += world.components.Mass.mass[l]
    sceneResources(world).crateRope = {
      crate,
      rope: crateRope,
      bridge,
      ropeMass,
      length: p.length,
      force: { x: 0, y: 0, torque: 0 },
    }
  },
  metrics(world) {
    const R = sceneResources(world).crateRope
    const { Position: P, Angle: A, Velocity: V, AngularVelocity: W, Mass: M } = world.components
    // the pin and the tethers at the top all act on the rope from the world point (-2, 0)
    let fy = 0
    for (const j of [R.rope.joints[0], ...R.rope.tethers]) fy += jointForce(world, j, R.force).y
    const c = R.crate
    // the crate's attachment point (its top centre) and its distance from the anchor
    const ax = P.x[c] + 0.3 * Math.sin(A.value[c]) + 2,
      ay = P.y[c] - 0.3 * Math.cos(A.value[c])
    let kinetic = 0
    for (const e of world.q.dynamic.dense)
      kinetic += 0.5 * M.mass[e] * (V.x[e] ** 2 + V.y[e] ** 2) + 0.5 * M.inertia[e] * W.value[e] ** 2
    let sag = 0
    for (const l of R.bridge.links) sag = Math.max(sag, P.y[l] - 0.05)
    return {
      anchorForce: -fy, // +y is down: the world pulls the rope up
      weight: (M.mass[c] + R.ropeMass) * Math.hypot(world.gravity.x, world.gravity.y),
      stretch: Math.hypot(ax, ay) / R.length - 1,
      bridgeSag: sag,
      kinetic,
    }
  },
  drawUnder(world, d) {
    // the hook from the beam to the top pin, and the rope as one cord over its links
    d.line(-2, -0.1, -2, 0, 0x8a8f98, 3)
    const P = world.components.Position
    const R = sceneResources(world).crateRope
    for (const rope of [R.rope, R.bridge]) {
      for (let i = 1; i < rope.links.length; i++) {
        const a = rope.links[i - 1],
          b = rope.links[i]
        d.line(P.x[a], P.y[a], P.x[b], P.y[b], 0xd7b98e, 4, 0.35)
      }
    }
  },
})
