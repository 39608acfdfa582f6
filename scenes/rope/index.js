import { defineScene } from '../../src/scene.js'
import { resourceState } from '../../src/snapshot-codec.js'
import { spawnParticle, spawnSpring } from '../../src/body.js'
import { groundPlane } from './ground-plane.js'
import { holdRopeEnd } from './hold-rope-end.js'
import { integrateParticles } from '../../systems/integrate-particles.js'
import { warnUnstableSprings } from './warn-unstable-springs.js'
import { sceneResources } from '../resources.js'

const DEG = Math.PI / 180
/** fraction of the stability limit the gallery's automatic substeps aim for */
const SAFETY = 0.5
/** the gallery never runs more substeps than this per step */
const MAX_SUBSTEPS = 4096

/**
 * Fewest substeps with which the rope's integrator stays bounded at these parameters. A
 * semi-implicit Euler step of x'' = −ω²x − γx' is bounded iff h²ω² + 2hγ < 4 (Jury's test on its
 * 2×2 step matrix: det = 1 − hγ, trace = 2 − hγ − h²ω²); for the chain ω² ≤ 4k/m (Gershgorin,
 * scenes/rope/warn-unstable-springs.js) and, by the same bound, γ ≤ (a + 4p)/m. The substep is
 * then h = dt / n with h ≤ SAFETY · h_max. Verlet and RK4 reach at least as far.
 * @param {{ k: number, mass: number, airFriction: number, innerFriction: number }} p resolved rope parameters
 * @param {{ dt: number }} settings
 * @returns {number}
 */
export function ropeMinSubsteps(p, settings) {
  const w2 = (4 * p.k) / p.mass
  const gamma = (p.airFriction + 4 * p.innerFriction) / p.mass
  // positive root of ω²h² + 2γh − 4 = 0
  const hMax = w2 > 0 ? (-gamma + Math.sqrt(gamma * gamma + 4 * w2)) / w2 : gamma > 0 ? 2 / gamma : Infinity
  return Math.min(MAX_SUBSTEPS, Math.max(1, Math.ceil(settings.dt / (SAFETY * hMax))))
}

/**
 * The spring–mass rope: `count` particles of mass m joined by Hooke springs −k(x − d) with
 * inner friction −p·v_rel along each spring, under gravity m·g with air friction −a·v, over a
 * ground plane with friction and absorption. The first particle is the end the pointer holds
 * (kinematic: it stays where it was left). Integrated with the scene's integrator
 * (integrateParticles evaluates the forces inside the stepper, so RK4 really is RK4).
 *
 * Stability: the highest mode of a uniform chain is ω_max → 2·sqrt(k/m), so an explicit or
 * symplectic step is stable only for h < 2/ω_max ≈ sqrt(m/k) (RK4: 2·sqrt(2)/ω_max); the HUD shows
 * the limit against the substep, and warnUnstableSprings warns once when it is exceeded.
 */
export default defineScene({
  id: 'rope',
  // what setup() builds besides the bodies, kept by snapshots (restore puts it back)
  state: resourceState('rope', 'ground', 'ropeHold', 'sceneBounds'),
  title: 'Spring rope',
  description:
    'Particles on springs with inner and air friction, gravity and a ground plane; the pointer holds one end.',
  hint: 'Press on the rope and drag: the first particle follows the pointer. Try a stiffer k or RK4 in the panel.',
  systems: [warnUnstableSprings, holdRopeEnd, integrateParticles, groundPlane],
  settings: { dt: 1 / 60, substeps: 4, integrator: 'semi-implicit', gravity: { x: 0, y: 9.81 } },
  params: {
    count: { value: 20, min: 2, max: 400, step: 1, integer: true, label: 'particles' },
    segment: { value: 0.25, min: 0.02, max: 2, step: 0.01, label: 'rest length d (m)' },
    mass: { value: 0.1, min: 0.001, max: 10, step: 0.01, label: 'particle mass m (kg)' },
    k: { value: 500, min: 1, max: 1e7, step: 10, label: 'stiffness k (N/m)' },
    innerFriction: { value: 0.5, min: 0, max: 100, step: 0.1, label: 'inner friction p (N·s/m)' },
    airFriction: { value: 0.1, min: 0, max: 10, step: 0.01, label: 'air friction a (N·s/m)' },
    groundY: { value: 5, min: 0.5, max: 200, step: 0.5, label: 'ground height (m below the end)' },
    groundFriction: { value: 0.5, min: 0, max: 2, step: 0.05, label: 'ground friction μ' },
    absorption: { value: 0.6, min: 0, max: 1, step: 0.05, label: 'ground absorption' },
    startAngle: { value: 90, min: 0, max: 180, step: 1, label: 'start angle from vertical (°)' },
  },
  bounds: { minX: -6, minY: -1, maxX: 6, maxY: 5.5 },
  // the circle the free end can sweep around the held end, cut off by the ground
  view: (p) => {
    const len = Math.max((p.count - 1) * p.segment, 1)
    const half = Math.min(len, 2 * Math.max(p.groundY, 3)) + 0.4
    return {
      minX: -half,
      minY: -Math.min(len, 1) - 0.3,
      maxX: half,
      maxY: Math.min(p.groundY, len + 1) + 0.4,
    }
  },
  minSubsteps: ropeMinSubsteps,
  metricsSpec: {
    particles: { label: 'particles', integer: true, group: 'Rope' },
    maxStretch: { label: 'largest stretch', percent: true, digits: 3, group: 'Rope' },
    holding: { label: 'end held', group: 'Rope' },
    kinetic: { label: 'kinetic', unit: 'J', group: 'Energy' },
    potential: { label: 'potential (gravity + springs)', unit: 'J', group: 'Energy' },
    energy: { label: 'total', unit: 'J', group: 'Energy' },
    substep: { label: 'substep h', unit: 's', digits: 3, group: 'Stability' },
    stableStep: { label: 'stable limit', unit: 's', digits: 3, group: 'Stability' },
    sqrtMOverK: { label: '√(m/k)', unit: 's', digits: 3, group: 'Stability' },
    stepRatio: { label: 'h / limit (< 1 is stable)', digits: 3, group: 'Stability' },
  },
  plots: [{ title: 'Energy', unit: 'J', series: ['kinetic', 'potential', 'energy'] }],
  setup(world, p) {
    const n = p.count
    const ids = []
    const sx = Math.sin(p.startAngle * DEG),
      sy = Math.cos(p.startAngle * DEG)
    for (let i = 0; i < n; i++) {
      ids.push(
        spawnParticle(world, {
          x: i * p.segment * sx,
          y: i * p.segment * sy,
          radius: 0.06,
          mass: p.mass,
          type: i === 0 ? 'kinematic' : 'dynamic',
          linearDrag: p.airFriction,
          color: i === 0 ? 0xffb74d : 0x4fc3f7,
        }),
      )
    }
    const springs = []
    for (let i = 1; i < n; i++) {
      springs.push(
        spawnSpring(world, {
          a: ids[i - 1],
          b: ids[i],
          k: p.k,
          restLength: p.segment,
          damping: p.innerFriction,
        }),
      )
    }
    const members = new Uint8Array(world.settings.capacity)
    for (const e of ids) members[e] = 1
    sceneResources(world).rope = { ids, springs, m: p.mass, k: p.k, d: p.segment }
    sceneResources(world).ground = { y: p.groundY, friction: p.groundFriction, absorption: p.absorption }
    sceneResources(world).ropeHold = {
      end: ids[0],
      members,
      grabRadius: 0.4,
      maxSpeed: 40,
      holding: false,
      wasDown: false,
    }
    sceneResources(world).sceneBounds = { minX: -1e3, minY: -1e3, maxX: 1e3, maxY: p.groundY }
  },
  metrics(world) {
    const { ids, springs, k, d } = sceneResources(world).rope
    const { Position: P, Velocity: V, Mass: M, Spring: S } = world.components
    const g = world.gravity.y
    let kinetic = 0,
      gravity = 0,
      elastic = 0,
      maxStretch = 0
    for (const e of ids) {
      if (M.invMass[e] === 0) continue
      kinetic += 0.5 * M.mass[e] * (V.x[e] ** 2 + V.y[e] ** 2)
      gravity -= M.mass[e] * g * P.y[e]
    }
    for (const s of springs) {
      const a = S.a[s],
        b = S.b[s]
      const x = Math.hypot(P.x[a] - P.x[b], P.y[a] - P.y[b]) - S.restLength[s]
      elastic += 0.5 * S.k[s] * x * x
      maxStretch = Math.max(maxStretch, x / d)
    }
    const st = sceneResources(world).springStability
    return {
      particles: ids.length,
      kinetic,
      potential: gravity + elastic,
      energy: kinetic + gravity + elastic,
      maxStretch,
      stableStep: st.limit,
      sqrtMOverK: Math.sqrt(sceneResources(world).rope.m / k),
      substep: world.settings.dt / world.settings.substeps,
      stepRatio: st.ratio,
      holding: sceneResources(world).ropeHold.holding,
    }
  },
  drawUnder(world, d) {
    // the ground, and a soft band along the rope so it reads as one cord, not loose beads
    const G = sceneResources(world).ground
    d.polygon([-1e3, G.y, 1e3, G.y, 1e3, G.y + 1e3, -1e3, G.y + 1e3], 0x2b2f36, 1)
    const { ids } = sceneResources(world).rope
    const P = world.components.Position
    for (let i = 1; i < ids.length; i++) {
      d.line(P.x[ids[i - 1]], P.y[ids[i - 1]], P.x[ids[i]], P.y[ids[i]], 0x4fc3f7, 7, 0.18)
    }
  },
  draw(world, d) {
    const G = sceneResources(world).ground
    d.line(-1e3, G.y, 1e3, G.y, 0x8a8f98, 3)
    const H = sceneResources(world).ropeHold
    if (H.holding) {
      const P = world.components.Position
      d.ring(P.x[H.end], P.y[H.end], 0.15, 0xffb74d, 2, 0.8)
    }
  },
})
