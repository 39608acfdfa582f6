import { defineScene } from '../src/scene.js'
import { spawnPendulum } from '../src/spawn.js'
import { pendulumPeriod, pendulumTheta } from '../src/math/elliptic.js'
import { pendulumMotion } from '../systems/pendulum-motion.js'
import { measuredPeriod, trackPendulumPeriod } from '../systems/track-pendulum-period.js'

const DEG = Math.PI / 180

/**
 * The seed's simple pendulum in angle space, θ'' = −(g/L)·sin θ, released from rest at θ0.
 * Its metrics compare it with the exact solution (period 4·sqrt(L/g)·K(sin(θ0/2)), angle by
 * Jacobi sn), so the HUD, the tests and the benchmarks all read the same error figures.
 */
export default defineScene({
  id: 'pendulum',
  title: 'Simple pendulum',
  description: "θ'' = −(g/L)·sin θ integrated in angle space; compared with the exact elliptic solution.",
  hint: 'Change the length, release angle and integrator in the panel.',
  systems: [pendulumMotion, trackPendulumPeriod],
  settings: { dt: 1 / 60, substeps: 1, integrator: 'verlet', gravity: { x: 0, y: 9.81 } },
  params: {
    length: { value: 2, min: 0.2, max: 5, step: 0.1, label: 'rod length (m)' },
    theta0: { value: 60, min: 1, max: 179, step: 1, label: 'release angle (°)' },
  },
  bounds: { minX: -5.5, minY: -1, maxX: 5.5, maxY: 6 },
  setup(world, p) {
    const e = spawnPendulum(world, {
      pivotX: 0,
      pivotY: 0,
      length: p.length,
      theta: p.theta0 * DEG,
      radius: 0.15,
    })
    world.resources.pendulum = { bob: e, L: p.length, theta0: p.theta0 * DEG, g: world.gravity.y }
  },
  metrics(world) {
    const { bob, L, theta0, g } = world.resources.pendulum
    const P = world.components.Pendulum
    const th = P.theta[bob],
      om = P.omega[bob]
    // energy per unit mass measured from the lowest point: ½L²ω² + gL(1 − cos θ)
    const kinetic = 0.5 * L * L * om * om
    const potential = g * L * (1 - Math.cos(th))
    const e0 = g * L * (1 - Math.cos(theta0))
    const exactT = pendulumPeriod(L, g, theta0)
    const T = measuredPeriod(world, bob)
    return {
      theta: th,
      exactTheta: pendulumTheta(L, g, theta0, world.time),
      kinetic,
      potential,
      energy: kinetic + potential,
      energyError: (kinetic + potential - e0) / e0,
      period: T,
      exactPeriod: exactT,
      periodError: (T - exactT) / exactT,
    }
  },
})
