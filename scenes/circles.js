import { spawnScreenBounds } from '../src/bounds.js'
import { createRng } from '../src/math/random.js'
import { warnOnce } from '../src/world.js'
import { defineScene } from '../src/scene.js'
import { resourceState } from '../src/snapshot-codec.js'
import { spawnCircle } from '../src/body.js'
import { impactSystems } from '../systems/index.js'
import { sceneResources } from './resources.js'

const PALETTE = [0x4fc3f7, 0x81c784, 0xffb74d, 0xe57373, 0xba68c8, 0xfff176]

/**
 * The bouncing balls: `count` discs (radii drawn between minRadius and maxRadius, seeded)
 * with random velocities inside the screen rectangle (spawnScreenBounds). Mass is proportional to
 * area (density 1 kg/m²: m = π·r²). With e = 1, no friction and restitution threshold 0 every
 * collision, ball–ball and ball–wall, is elastic, so the kinetic energy stays where it started
 * (gravity 0) or the total energy does (gravity on).
 */
export default defineScene({
  id: 'circles',
  // what setup() builds besides the bodies, kept by snapshots (restore puts it back)
  state: resourceState('circles', 'sceneBounds'),
  title: 'Bouncing balls',
  description: 'Circle–circle elastic collisions inside the screen edges; mass proportional to area.',
  hint: 'Drag a ball to throw it; change the count, sizes and restitution in the panel.',
  // Exact, time-ordered impacts (systems/resolve-impacts.js) instead of the soft contact solve:
  // every ball–ball and ball–wall collision is an exact two-body impact at its own instant, so
  // the box keeps its energy at the library's default step (60 Hz, 4 substeps).
  systems: impactSystems,
  settings: {
    restitutionThreshold: 0,
    enableSleep: false,
    gravity: { x: 0, y: 0 },
  },
  params: {
    count: { value: 40, min: 1, max: 400, step: 1, integer: true, label: 'balls' },
    minRadius: { value: 0.2, min: 0.05, max: 1, step: 0.05, label: 'smallest radius (m)' },
    maxRadius: { value: 0.6, min: 0.05, max: 1.5, step: 0.05, label: 'largest radius (m)' },
    speed: { value: 4, min: 0, max: 20, step: 0.5, label: 'initial speed (m/s)' },
    restitution: { value: 1, min: 0, max: 1, step: 0.05 },
    friction: { value: 0, min: 0, max: 1, step: 0.05 },
    gravity: { value: 0, min: 0, max: 20, step: 0.1, label: 'gravity (m/s²)' },
    width: { value: 16, min: 4, max: 60, step: 1, label: 'screen width (m)' },
    height: { value: 10, min: 4, max: 40, step: 1, label: 'screen height (m)' },
    seed: { value: 7, min: 0, max: 1e9, step: 1, integer: true },
  },
  bounds: { minX: -0.5, minY: -0.5, maxX: 16.5, maxY: 10.5 },
  view: (p) => ({ minX: -0.3, minY: -0.3, maxX: p.width + 0.3, maxY: p.height + 0.3 }),
  metricsSpec: {
    bodies: { label: 'balls placed', integer: true, group: 'Balls' },
    requested: { label: 'balls asked for', integer: true, group: 'Balls' },
    outside: { label: 'outside the walls', integer: true, group: 'Balls' },
    kineticEnergy: { label: 'kinetic energy', unit: 'J', group: 'Energy' },
    energy: { label: 'total energy', unit: 'J', group: 'Energy' },
    momentumX: { label: 'momentum x', unit: 'kg·m/s', group: 'Momentum' },
    momentumY: { label: 'momentum y', unit: 'kg·m/s', group: 'Momentum' },
  },
  plots: [
    { title: 'Energy', unit: 'J', series: ['kineticEnergy', 'energy'] },
    { title: 'Momentum', unit: 'kg·m/s', series: ['momentumX', 'momentumY'] },
  ],
  setup(world, p) {
    // the two radius sliders may cross: the smaller value is the lower end of the range
    const rMin = Math.min(p.minRadius, p.maxRadius),
      rMax = Math.max(p.minRadius, p.maxRadius)
    world.gravity.y = p.gravity
    const W = p.width,
      H = p.height
    spawnScreenBounds(world, { width: W, height: H, restitution: p.restitution, friction: p.friction })
    const rng = createRng(p.seed)
    // place on a grid of cells as large as the biggest ball, in a seeded order, so none overlap
    const cell = 2 * rMax + 0.05
    const cols = Math.floor(W / cell),
      rows = Math.floor(H / cell)
    // more balls than cells: place what fits and say so (the metric 'bodies' counts them)
    const placed = Math.min(p.count, cols * rows)
    if (placed < p.count) {
      warnOnce(
        world,
        'circles-fit',
        `only ${placed} of ${p.count} balls of radius up to ${rMax} m fit a ${W} × ${H} m screen`,
      )
    }
    const cells = Array.from({ length: cols * rows }, (_, i) => i)
    for (let i = cells.length - 1; i > 0; i--) {
      const j = rng.int(i + 1)
      const t = cells[i]
      cells[i] = cells[j]
      cells[j] = t
    }
    const x0 = (W - cols * cell) / 2,
      y0 = (H - rows * cell) / 2
    const balls = []
    for (let i = 0; i < placed; i++) {
      const c = cells[i]
      const r = rng.range(rMin, rMax)
      const a = rng.range(0, 2 * Math.PI)
      balls.push(
        spawnCircle(world, {
          x: x0 + ((c % cols) + 0.5) * cell,
          y: y0 + (Math.floor(c / cols) + 0.5) * cell,
          radius: r,
          density: 1,
          vx: p.speed * Math.cos(a),
          vy: p.speed * Math.sin(a),
          restitution: p.restitution,
          friction: p.friction,
          color: PALETTE[i % PALETTE.length],
        }),
      )
    }
    sceneResources(world).circles = { balls, width: W, height: H, requested: p.count }
    sceneResources(world).sceneBounds = { minX: 0, minY: 0, maxX: W, maxY: H }
  },
  metrics(world) {
    const { balls, width, height, requested } = sceneResources(world).circles
    const P = world.components.Position,
      V = world.components.Velocity,
      M = world.components.Mass,
      R = world.components.Circle.radius
    let ke = 0,
      pe = 0,
      px = 0,
      py = 0,
      outside = 0
    for (const e of balls) {
      ke += 0.5 * M.mass[e] * (V.x[e] ** 2 + V.y[e] ** 2)
      pe -= M.mass[e] * world.gravity.y * P.y[e]
      px += M.mass[e] * V.x[e]
      py += M.mass[e] * V.y[e]
      if (P.x[e] < 0 || P.x[e] > width || P.y[e] < 0 || P.y[e] > height || !(R[e] > 0)) outside++
    }
    return {
      bodies: balls.length,
      requested,
      kineticEnergy: ke,
      energy: ke + pe,
      momentumX: px,
      momentumY: py,
      outside,
    }
  },
})
