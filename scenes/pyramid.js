import { defineScene } from '../src/scene.js'
import { resourceState } from '../src/snapshot-codec.js'
import { spawnBox } from '../src/body.js'
import { rigidBodySystems } from '../systems/index.js'
import { sceneResources } from './resources.js'

/**
 * Box pyramid stress test: `base` 1 m boxes in the bottom row, each row half a box in, boxes
 * placed exactly touching. Metrics: the largest drift of any box from where it started (the
 * standard stacking-quality figure: Box2D v3 and Rapier ≈ 3 cm at base 20 after 10 s).
 */
export default defineScene({
  id: 'pyramid',
  // what setup() builds besides the bodies, kept by snapshots (restore puts it back)
  state: resourceState('pyramid', 'sceneBounds'),
  title: 'Box pyramid',
  description: 'Stacking stress test: a pyramid of boxes resting exactly on each other.',
  hint: 'Drag boxes with the pointer. Turn on “tint sleeping” under Debug draw to see settled boxes fall asleep.',
  systems: rigidBodySystems,
  settings: { dt: 1 / 60, substeps: 4 },
  params: {
    base: { value: 20, min: 1, max: 100, step: 1, integer: true, label: 'boxes in the bottom row' },
    friction: { value: 0.6, min: 0, max: 2, step: 0.05 },
  },
  bounds: { minX: -22, minY: -22, maxX: 22, maxY: 2 },
  // the pyramid and a little floor on each side
  view: (p) => ({ minX: -p.base / 2 - 1.5, minY: -p.base - 1, maxX: p.base / 2 + 1.5, maxY: 2 }),
  metricsSpec: {
    bodies: { label: 'boxes', integer: true, group: 'Stack' },
    fallen: { label: 'fallen off', integer: true, group: 'Stack' },
    maxDrift: { label: 'largest drift', unit: 'm', digits: 3, group: 'Stack' },
    sleeping: { label: 'asleep', integer: true, group: 'Solver' },
    contacts: { label: 'contact pairs', integer: true, group: 'Solver' },
  },
  plots: [{ title: 'Largest drift', unit: 'm', series: ['maxDrift'] }],
  setup(world, p) {
    spawnBox(world, {
      x: 0,
      y: 1,
      width: Math.max(200, 2 * p.base + 20),
      height: 2,
      type: 'static',
      friction: p.friction,
    })
    const boxes = []
    for (let row = 0; row < p.base; row++) {
      for (let i = 0; i < p.base - row; i++) {
        const x = i - (p.base - row - 1) / 2
        const y = -0.5 - row
        boxes.push(
          spawnBox(world, {
            x,
            y,
            width: 1,
            height: 1,
            friction: p.friction,
            color: row % 2 ? 0x4fc3f7 : 0x81d4fa,
          }),
        )
      }
    }
    const P = world.components.Position
    sceneResources(world).pyramid = { boxes, x0: boxes.map((e) => P.x[e]), y0: boxes.map((e) => P.y[e]) }
    sceneResources(world).sceneBounds = {
      minX: -p.base - 60,
      minY: -p.base - 60,
      maxX: p.base + 60,
      maxY: 2.5,
    }
  },
  metrics(world) {
    const { boxes, x0, y0 } = sceneResources(world).pyramid
    const P = world.components.Position
    let drift = 0
    let fallen = 0
    boxes.forEach((/** @type {number} */ e, /** @type {number} */ i) => {
      drift = Math.max(drift, Math.hypot(P.x[e] - x0[i], P.y[e] - y0[i]))
      if (P.y[e] > 0) fallen++
    })
    return {
      bodies: boxes.length,
      maxDrift: drift,
      sleeping: world.q.sleeping.dense.length,
      contacts: world.contacts?.count ?? 0,
      fallen,
    }
  },
})
