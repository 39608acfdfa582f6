/**
 * Ragdolls tumbling down a flight of stairs: each is ten bodies on nine revolute joints with
 * limits (scenes/ragdolls/ragdoll.js), pushed off the top landing. The panel shows how far any
 * joint has gone past its limit (trackLimits): the limits are solved as rigidly as the pins, so
 * it stays under 2° however they land (test/scene-ragdolls.test.js).
 */
import { defineScene, resourceState, setVelocity, spawnBox } from 'bitphys'
import { rigidBodySystems } from 'bitphys/systems'
import { sceneResources } from '../resources.js'
import { spawnRagdoll } from './ragdoll.js'
import { trackLimits } from './track-limits.js'

const COLORS = [0xffb74d, 0x4fc3f7, 0xaed581, 0xf06292, 0xba68c8, 0xfff176, 0x4db6ac, 0xff8a65]
/** the stairs: STEPS steps of TREAD metres, going down to the right from the landing at x < 0 */
const STEPS = 10
const TREAD = 1.2

export default defineScene({
  id: 'ragdolls',
  state: resourceState('ragdolls'),
  title: 'Ragdolls on stairs',
  description:
    'Ragdolls of capsules on revolute joints with limits and joint friction, pushed down a flight of stairs. No joint bends past its limit.',
  hint: 'Drag a ragdoll by any limb. Reset (R) pushes them off again; the sliders set how many, how hard and how steep.',
  systems: [...rigidBodySystems, trackLimits],
  settings: { dt: 1 / 60, substeps: 4 },
  params: {
    count: { value: 4, min: 1, max: 8, step: 1, integer: true, label: 'ragdolls' },
    push: { value: 4, min: 0, max: 12, step: 0.5, label: 'push speed (m/s)' },
    rise: { value: 0.5, min: 0.1, max: 1, step: 0.05, label: 'step height (m)' },
    jointFriction: { value: 2, min: 0, max: 20, step: 0.5, label: 'joint friction (N·m)' },
  },
  view: (p) => ({ minX: -7, minY: -5, maxX: STEPS * TREAD + 6, maxY: (STEPS + 1) * p.rise + 1 }),
  bounds: { minX: -40, minY: -60, maxX: 80, maxY: 40 },
  metricsSpec: {
    overshoot: { label: 'worst joint past its limit now', unit: '°', digits: 2, group: 'Limits' },
    worst: { label: 'worst since start', unit: '°', digits: 2, group: 'Limits' },
    lowest: { label: 'furthest ragdoll down the stairs', unit: 'm', digits: 2, group: 'Ragdolls' },
    speed: { label: 'fastest limb', unit: 'm/s', digits: 2, group: 'Ragdolls' },
    sleeping: { label: 'bodies asleep', integer: true, group: 'Solver' },
  },
  plots: [{ title: 'Joint past its limit', unit: '°', series: ['overshoot', 'worst'] }],
  setup(world, p) {
    const ground = { type: /** @type {const} */ ('static'), color: 0x78909c, friction: 0.6 }
    // the landing, then each step one tread right and one rise down, then the floor
    spawnBox(world, { ...ground, x: -3, y: 0.5, width: 6, height: 1 })
    for (let i = 0; i < STEPS; i++) {
      const top = (i + 1) * p.rise
      spawnBox(world, { ...ground, x: (i + 0.5) * TREAD, y: top + 0.5, width: TREAD, height: 1 })
    }
    spawnBox(world, {
      ...ground,
      x: STEPS * TREAD + 10,
      y: (STEPS + 1) * p.rise + 0.5,
      width: 20,
      height: 1,
    })
    // walls at both ends, so a ragdoll pushed hard stays on the floor
    spawnBox(world, { ...ground, x: -6.5, y: -4, width: 1, height: 10 })
    spawnBox(world, {
      ...ground,
      x: STEPS * TREAD + 20.5,
      y: STEPS * p.rise - 4,
      width: 1,
      height: 10 + 2 * p.rise,
    })
    const dolls = []
    for (let i = 0; i < p.count; i++) {
      // side by side on the landing, the later ones higher, so they set off one after another
      const doll = spawnRagdoll(world, {
        x: -0.6 - 0.5 * i,
        y: -0.82 - 1.9 * i,
        group: -(i + 1),
        color: COLORS[i % COLORS.length],
        jointFriction: p.jointFriction,
      })
      for (const e of doll.parts) setVelocity(world, e, p.push, 0)
      dolls.push(doll)
    }
    sceneResources(world).ragdolls = { dolls, overshoot: 0, worst: 0, time: 0 }
  },
  metrics(world) {
    const R = sceneResources(world).ragdolls
    const P = world.components.Position
    const V = world.components.Velocity
    let lowest = -Infinity,
      speed = 0
    for (const d of R.dolls)
      for (const e of d.parts) {
        lowest = Math.max(lowest, P.x[e])
        speed = Math.max(speed, Math.hypot(V.x[e], V.y[e]))
      }
    return {
      overshoot: R.overshoot,
      worst: R.worst,
      lowest,
      speed,
      sleeping: world.q.sleeping.dense.length,
    }
  },
})
