import { spawnDistanceJoint } from '../src/joints.js'
import { defineScene } from '../src/scene.js'
import { resourceState } from '../src/snapshot-codec.js'
import { spawnCircle } from '../src/body.js'
import { impactSystems } from '../systems/index.js'
import { sceneResources } from './resources.js'

/**
 * Newton's cradle: five equal balls on rigid rods (distance joints to fixed pivots), elastic
 * (e = 1), frictionless, restitution threshold 0; the first ball is released from `angle`.
 * Metrics: total momentum and kinetic + potential energy (should stay nearly constant).
 */
export default defineScene({
  id: 'newtons-cradle',
  // what setup() builds besides the bodies, kept by snapshots (restore puts it back)
  state: resourceState('cradle'),
  title: "Newton's cradle",
  description: 'Five elastic balls on rods: momentum and energy pass down the line.',
  hint: 'Drag a ball sideways and let go.',
  // Exact, time-ordered impacts (systems/resolve-impacts.js): the balls hang touching, as in a
  // real cradle, and the blow passes down the line as a chain of two-ball impacts at one
  // instant, so the far ball leaves with the first ball's speed and the middle ones stay put.
  // (The soft contact solve sees the touching line as one simultaneous contact and spreads the
  // blow over all five balls.) The rods are joints, solved by the soft step.
  systems: impactSystems,
  settings: { restitutionThreshold: 0, enableSleep: false },
  params: {
    balls: { value: 5, min: 2, max: 9, step: 1, integer: true },
    angle: { value: 45, min: 0, max: 80, step: 1, label: 'release angle (°)' },
  },
  bounds: { minX: -4, minY: -1, maxX: 4, maxY: 4 },
  view: (p) => {
    const half = ((p.balls - 1) / 2) * 0.54 + 0.25 + 2.5 * Math.sin((Math.max(p.angle, 20) * Math.PI) / 180)
    return { minX: -half - 0.6, minY: -0.6, maxX: half + 0.6, maxY: 3.4 }
  },
  metricsSpec: {
    momentumX: { label: 'momentum x', unit: 'kg·m/s', group: 'Conserved' },
    energy: { label: 'energy (kinetic + potential)', unit: 'J', group: 'Conserved' },
  },
  plots: [
    { title: 'Energy', unit: 'J', series: ['energy'] },
    { title: 'Momentum x', unit: 'kg·m/s', series: ['momentumX'] },
  ],
  setup(world, p) {
    const r = 0.25,
      L = 2.5
    const gap = 0
    const balls = []
    for (let i = 0; i < p.balls; i++) {
      const px = (i - (p.balls - 1) / 2) * (2 * r + gap)
      let x = px,
        y = L
      if (i === 0) {
        const th = (p.angle * Math.PI) / 180
        x = px - L * Math.sin(th)
        y = L * Math.cos(th)
      }
      const e = spawnCircle(world, { x, y, radius: r, restitution: 1, friction: 0, color: 0xb0bec5 })
      spawnDistanceJoint(world, { a: 0, b: e, anchorA: { x: px, y: 0 }, length: L })
      balls.push(e)
    }
    sceneResources(world).cradle = { balls, r, L, gap }
  },
  // the frame the rods hang from: a top beam on two posts, and a base
  drawUnder(world, d) {
    const { balls, L } = sceneResources(world).cradle
    const half = ((balls.length - 1) / 2) * 0.54 + 0.9
    const beam = -0.12
    d.line(-half, beam, half, beam, 0x78909c, 6)
    d.line(-half, beam, -half, L + 0.55, 0x607d8b, 5)
    d.line(half, beam, half, L + 0.55, 0x607d8b, 5)
    d.line(-half - 0.4, L + 0.6, half + 0.4, L + 0.6, 0x546e7a, 8)
  },
  metrics(world) {
    const { balls } = sceneResources(world).cradle
    const V = world.components.Velocity,
      P = world.components.Position,
      M = world.components.Mass
    let px = 0
    let energy = 0
    for (const e of balls) {
      px += M.mass[e] * V.x[e]
      energy += 0.5 * M.mass[e] * (V.x[e] ** 2 + V.y[e] ** 2) - M.mass[e] * world.gravity.y * P.y[e]
    }
    return { momentumX: px, energy }
  },
})
