import { spawnScreenBounds } from '../src/bounds.js'
import { createRng } from '../src/math/random.js'
import { defineScene } from '../src/scene.js'
import { resourceState } from '../src/snapshot-codec.js'
import { spawnCircle } from '../src/body.js'
import { rigidBodySystems } from '../systems/index.js'
import { sceneResources } from './resources.js'

const WIDTH = 40
const PALETTE = [0x4fc3f7, 0x81c784, 0xffb74d, 0xe57373, 0xba68c8]

/**
 * Falling-circle "rain": `count` circles of radius 0.2–0.4 m (seeded) dropped into a 40 m wide
 * open box. Metrics: kinetic energy and how many circles escaped the box (must be 0).
 */
export default defineScene({
  id: 'rain',
  // what setup() builds besides the bodies, kept by snapshots (restore puts it back)
  state: resourceState('rain'),
  title: 'Circle rain',
  description: 'Throughput test: many circles falling into a box and piling up.',
  hint: 'Drag circles; change the count in the panel.',
  systems: rigidBodySystems,
  settings: { dt: 1 / 60, substeps: 4 },
  params: {
    count: { value: 1000, min: 1, max: 8000, step: 1, integer: true, label: 'circles' },
    seed: { value: 1, min: 0, max: 1e9, step: 1, integer: true },
    restitution: { value: 0.1, min: 0, max: 1, step: 0.05 },
  },
  bounds: { minX: -2, minY: -42, maxX: WIDTH + 2, maxY: 2 },
  // the lower part of the tall box, where the circles fall and pile up
  view: (p) => ({ minX: -2.2, minY: -Math.max(12, 3 + (0.9 * p.count) / 44), maxX: WIDTH + 2.2, maxY: 2.2 }),
  metricsSpec: {
    bodies: { label: 'circles', integer: true, group: 'Circles' },
    escaped: { label: 'escaped the box', integer: true, group: 'Circles' },
    kineticEnergy: { label: 'kinetic energy', unit: 'J', group: 'Energy' },
    contacts: { label: 'contact pairs', integer: true, group: 'Solver' },
    sleeping: { label: 'asleep', integer: true, group: 'Solver' },
  },
  plots: [{ title: 'Kinetic energy', unit: 'J', series: ['kineticEnergy'] }],
  setup(world, p) {
    const height = 40
    const rng = createRng(p.seed)
    // a tall box open only in the sense that it is tall: the top wall keeps everything inside
    spawnScreenBounds(world, {
      x: 0,
      y: -height * 4,
      width: WIDTH,
      height: height * 4,
      thickness: 2,
      friction: 0.6,
    })
    const cols = Math.floor(WIDTH / 0.9)
    const circles = []
    for (let i = 0; i < p.count; i++) {
      const r = rng.range(0.2, 0.4)
      const x = 0.45 + (i % cols) * 0.9 + rng.range(-0.04, 0.04)
      const y = -2 - Math.floor(i / cols) * 0.9
      circles.push(
        spawnCircle(world, {
          x,
          y,
          radius: r,
          restitution: p.restitution,
          friction: 0.4,
          color: PALETTE[i % PALETTE.length],
        }),
      )
    }
    sceneResources(world).rain = { circles, width: WIDTH, top: -height * 4 }
  },
  metrics(world) {
    const { circles, width, top } = sceneResources(world).rain
    const P = world.components.Position,
      V = world.components.Velocity,
      M = world.components.Mass
    let ke = 0
    let escaped = 0
    for (const e of circles) {
      ke += 0.5 * M.mass[e] * (V.x[e] ** 2 + V.y[e] ** 2)
      if (P.x[e] < 0 || P.x[e] > width || P.y[e] > 0 || P.y[e] < top) escaped++
    }
    return {
      bodies: circles.length,
      kineticEnergy: ke,
      escaped,
      contacts: world.contacts?.count ?? 0,
      sleeping: world.q.sleeping.dense.length,
    }
  },
})
