import { spawnDistanceJoint } from '../../src/joints.js'
import { defineScene } from '../../src/scene.js'
import { resourceState } from '../../src/snapshot-codec.js'
import { spawnBox, spawnCapsule, spawnCircle } from '../../src/body.js'
import { rigidBodySystems } from '../../systems/index.js'
import { createImpactLog, recordFirstImpacts } from './record-first-impacts.js'
import { createRiseTracker, trackMaxRise } from './track-max-rise.js'
import { sceneResources } from '../resources.js'

/**
 * Labels and units for the metrics: one group per track, one for the ballistic pendulum.
 * @returns {Record<string, import('../../src/scene.js').MetricSpec>}
 */
function collisionMetricsSpec() {
  /** @type {Record<string, import('../../src/scene.js').MetricSpec>} */
  const spec = {}
  for (const k of ['elastic', 'inelastic', 'sticky']) {
    const group = `${k[0].toUpperCase()}${k.slice(1)} track`
    spec[`${k}Momentum`] = { label: 'momentum now', unit: 'kg·m/s', group, hidden: true }
    spec[`${k}Kinetic`] = { label: 'kinetic energy now', unit: 'J', group, hidden: true }
    spec[`${k}Collided`] = { label: 'collided', group }
    spec[`${k}MomentumBefore`] = { label: 'momentum before', unit: 'kg·m/s', group }
    spec[`${k}MomentumAfter`] = { label: 'momentum after', unit: 'kg·m/s', group }
    spec[`${k}KineticBefore`] = { label: 'kinetic energy before', unit: 'J', group }
    spec[`${k}KineticAfter`] = { label: 'kinetic energy after', unit: 'J', group }
  }
  spec.ballisticRise = { label: 'highest rise', unit: 'm', digits: 3, group: 'Ballistic pendulum' }
  spec.ballisticRiseExact = {
    label: 'exact rise (m·v/(m+M))²/2g',
    unit: 'm',
    digits: 3,
    group: 'Ballistic pendulum',
  }
  return spec
}

/** track y positions (m, +y down) and their half length */
const TRACK_Y = [0, 1.5, 3]
const TRACK_HALF = 8
const KINDS = /** @type {const} */ (['elastic', 'inelastic', 'sticky'])
const COLORS = [0x4fc3f7, 0xffb74d, 0xe57373]

/**
 * Collision types side by side (the study's 1D collisions): on three frictionless tracks two
 * pucks meet head on with restitution e = 1 (elastic), 0 < e < 1 (inelastic) and as a sticky pair
 * (perfectly inelastic: the `sticky` option welds them on first touch). The pucks feel no gravity
 * (gravityScale 0) and no friction, so along the track the closed forms hold exactly:
 *   v1' = (m1v1 + m2v2 + m2·e·(v2 − v1))/(m1 + m2),  v2' = (m1v1 + m2v2 + m1·e·(v1 − v2))/(m1 + m2).
 * The HUD shows momentum and kinetic energy before and after each first collision.
 *
 * Below them, a ballistic pendulum: a bullet (mass m, speed v) embeds in a block M hanging on a
 * pair of
 * parallel rods; bullet and block swing up together to h = (m·v/(m + M))²/(2g).
 */
export default defineScene({
  id: 'collisions',
  // what setup() builds besides the bodies, kept by snapshots (restore puts it back)
  state: resourceState('impacts', 'rise', 'collisions'),
  title: 'Collision types',
  description:
    'Elastic, inelastic and sticky collisions on frictionless tracks, with momentum and energy before/after; a ballistic pendulum below.',
  hint: 'Watch the metrics: momentum is the same before and after on every track, kinetic energy is not.',
  systems: [...rigidBodySystems, recordFirstImpacts, trackMaxRise],
  // restitution applies at any approach speed, so e = 1 is exactly elastic
  settings: { dt: 1 / 60, substeps: 4, restitutionThreshold: 0, enableSleep: false },
  params: {
    m1: { value: 1, min: 0.1, max: 10, step: 0.1, label: 'left puck mass (kg)' },
    m2: { value: 3, min: 0.1, max: 10, step: 0.1, label: 'right puck mass (kg)' },
    v1: { value: 3, min: -6, max: 6, step: 0.1, label: 'left puck speed (m/s)' },
    v2: { value: -0.5, min: -6, max: 6, step: 0.1, label: 'right puck speed (m/s)' },
    restitution: { value: 0.5, min: 0, max: 1, step: 0.05, label: 'e of the inelastic track' },
    bulletMass: { value: 0.1, min: 0.01, max: 1, step: 0.01, label: 'bullet mass (kg)' },
    bulletSpeed: { value: 40, min: 1, max: 80, step: 1, label: 'bullet speed (m/s)' },
    blockMass: { value: 1.9, min: 0.1, max: 10, step: 0.1, label: 'block mass (kg)' },
  },
  bounds: { minX: -9, minY: -1.5, maxX: 9, maxY: 8 },
  view: { minX: -8.6, minY: -1.4, maxX: 8.6, maxY: 6.9 },
  metricsSpec: collisionMetricsSpec(),
  plots: [
    {
      title: 'Kinetic energy per track',
      unit: 'J',
      series: ['elasticKinetic', 'inelasticKinetic', 'stickyKinetic'],
    },
    {
      title: 'Momentum per track',
      unit: 'kg·m/s',
      series: ['elasticMomentum', 'inelasticMomentum', 'stickyMomentum'],
    },
  ],
  setup(world, p) {
    const pairs = /** @type {[number, number][]} */ ([])
    const before = []
    for (let t = 0; t < 3; t++) {
      const y = TRACK_Y[t]
      const e = KINDS[t] === 'elastic' ? 1 : KINDS[t] === 'inelastic' ? p.restitution : 0
      const common = {
        y,
        friction: 0,
        restitution: e,
        gravityScale: 0,
        sticky: KINDS[t] === 'sticky',
        color: COLORS[t],
      }
      // radius grows with mass (equal density discs); the mass itself is set exactly
      const a = spawnCircle(world, { ...common, x: -3, radius: 0.25 * Math.sqrt(p.m1), mass: p.m1, vx: p.v1 })
      const b = spawnCircle(world, {
        ...common,
        x: 1.5,
        radius: 0.25 * Math.sqrt(p.m2),
        mass: p.m2,
        vx: p.v2,
      })
      pairs.push([a, b])
      before.push(p.m1 * p.v1 + p.m2 * p.v2, 0.5 * p.m1 * p.v1 ** 2 + 0.5 * p.m2 * p.v2 ** 2)
      // elastic end stops keep the pucks on the track after the first collision
      for (const x of [-TRACK_HALF, TRACK_HALF]) {
        spawnCapsule(world, {
          type: 'static',
          x1: x,
          y1: y - 0.6,
          x2: x,
          y2: y + 0.6,
          radius: 0.1,
          restitution: e,
          friction: 0,
        })
      }
    }
    // ballistic pendulum: a block M on two parallel rods of length L (a parallelogram, as in the
    // lab apparatus), so it swings without turning and block + bullet move as one translating
    // mass; the bullet m is fired horizontally at the block centre from close by
    const L = 1.5
    const pivot = { x: 3, y: 4.5 }
    const half = 0.2
    const block = spawnBox(world, {
      x: pivot.x,
      y: pivot.y + L + half,
      width: 2 * half,
      height: 2 * half,
      mass: p.blockMass,
      friction: 0,
      color: 0xa1887f,
    })
    for (const dx of [-half, half]) {
      spawnDistanceJoint(world, {
        a: 0,
        b: block,
        anchorA: { x: pivot.x + dx, y: pivot.y },
        anchorB: { x: pivot.x + dx, y: pivot.y + L },
        length: L,
      })
    }
    const bullet = spawnCircle(world, {
      x: pivot.x - 1,
      y: pivot.y + L + half,
      radius: 0.04,
      mass: p.bulletMass,
      vx: p.bulletSpeed,
      friction: 0,
      bullet: true,
      sticky: true,
      color: 0xfff176,
    })
    sceneResources(world).impacts = createImpactLog(pairs)
    sceneResources(world).rise = createRiseTracker(world, [block, bullet])
    sceneResources(world).collisions = {
      pairs,
      before,
      block,
      bullet,
      L,
      half,
      pivot,
      bulletMass: p.bulletMass,
      blockMass: p.blockMass,
      bulletSpeed: p.bulletSpeed,
    }
  },
  metrics(world) {
    const R = sceneResources(world).collisions
    const log = sceneResources(world).impacts
    const M = world.components.Mass.mass
    /** @type {Record<string, number | boolean>} */
    const out = {}
    const Vel = world.components.Velocity
    for (let t = 0; t < 3; t++) {
      const [a, b] = R.pairs[t]
      const k = KINDS[t]
      // the pair's momentum and kinetic energy now (the live plots)
      out[`${k}Momentum`] = M[a] * Vel.x[a] + M[b] * Vel.x[b]
      out[`${k}Kinetic`] =
        0.5 * M[a] * (Vel.x[a] ** 2 + Vel.y[a] ** 2) + 0.5 * M[b] * (Vel.x[b] ** 2 + Vel.y[b] ** 2)
      out[`${k}MomentumBefore`] = R.before[2 * t]
      out[`${k}KineticBefore`] = R.before[2 * t + 1]
      const done = log.done[t] === 1
      out[`${k}Collided`] = done
      out[`${k}MomentumAfter`] = done ? M[a] * log.vax[t] + M[b] * log.vbx[t] : Number.NaN
      out[`${k}KineticAfter`] = done
        ? 0.5 * M[a] * (log.vax[t] ** 2 + log.vay[t] ** 2) + 0.5 * M[b] * (log.vbx[t] ** 2 + log.vby[t] ** 2)
        : Number.NaN
    }
    const m = R.bulletMass,
      Mb = R.blockMass,
      g = Math.hypot(world.gravity.x, world.gravity.y)
    const V = (m * R.bulletSpeed) / (m + Mb)
    out.ballisticRise = sceneResources(world).rise.maxRise
    out.ballisticRiseExact = (V * V) / (2 * g)
    return out
  },
  draw(world, d) {
    // the frictionless tracks (the pucks float on them: no contact, no gravity)
    for (let t = 0; t < 3; t++) {
      const y = TRACK_Y[t] + 0.6
      d.line(-TRACK_HALF, y, TRACK_HALF, y, 0x5c6370, 2)
      d.text(-TRACK_HALF + 0.3, TRACK_Y[t] - 0.9, KINDS[t], COLORS[t])
    }
    const R = sceneResources(world).collisions
    // the height the ballistic pendulum should reach
    const V = (R.bulletMass * R.bulletSpeed) / (R.bulletMass + R.blockMass)
    const h = (V * V) / (2 * Math.hypot(world.gravity.x, world.gravity.y))
    const yTop = R.pivot.y + R.L + R.half - h
    d.line(R.pivot.x - 1.2, yTop, R.pivot.x + 1.2, yTop, 0x81c784, 1, 0.8)
    d.text(R.pivot.x + 1.3, yTop, 'h = V²/2g', 0x81c784)
  },
})
