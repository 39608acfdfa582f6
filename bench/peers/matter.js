/**
 * matter-js adapter. matter-js has no fixed units; here 1 unit = 1 m and 1 kg per unit of mass.
 * Time: Engine.update(engine, deltaMs) takes milliseconds, and gravity is applied as the force
 * m·g·scale with positions advanced by (F/m)·Δ² (Δ in ms), so the acceleration in m/ms² is
 * gravity.y·scale: gravity.y = 9.81 with scale = 1e-6 gives 9.81 m/s² at any Δ (checked by a free
 * fall in test/bench-smoke.test.js). Air friction (frictionAir, default 0.01 per 1/60 s) is set to
 * 0 so nothing is damped that the other engines do not damp. Velocities are read with
 * Body.getVelocity (units per Body._baseDelta = 1000/60 ms) and converted to m/s.
 * Solver: matter's defaults (6 position, 4 velocity, 2 constraint iterations, one update per step);
 * its tolerances are in its own units (slop 0.05 = 5 cm here). Friction mixing min, restitution max.
 * Revolute joints are zero-length constraints (stiffness 1) between the two anchor points.
 */
import Matter from 'matter-js'
import pkg from '../../package.json' with { type: 'json' }
import { fmtDt } from './bitphys.js'

const { Engine, Bodies, Body, Composite, Constraint } = Matter

/** @type {import('./bitphys.js').EngineAdapter} */
export const matter = {
  name: 'matter-js',
  version: pkg.devDependencies['matter-js'],
  describe: (o) =>
    `dt ${fmtDt(o.dt)}, one Engine.update per step, defaults: 6 position / 4 velocity / 2 constraint iterations, frictionAir 0, sleeping ${o.sleep ? 'on' : 'off'}`,
  async init() {},
  build(desc, o = {}) {
    const dtMs = 1000 * (o.dt ?? 1 / 60)
    const engine = Engine.create({
      gravity: { x: desc.gravity.x, y: desc.gravity.y, scale: 1e-6 },
      enableSleeping: o.sleep ?? false,
    })
    const bodies = desc.bodies.map((b) => {
      const opts = {
        isStatic: !!b.isStatic,
        angle: b.angle ?? 0,
        density: b.density,
        friction: b.friction,
        restitution: b.restitution,
        frictionAir: 0,
      }
      if (b.noCollide) Object.assign(opts, { collisionFilter: { group: -1, category: 1, mask: 0xffffffff } })
      return b.shape === 'box'
        ? Bodies.rectangle(b.x, b.y, b.w ?? 1, b.h ?? 1, opts)
        : Bodies.circle(b.x, b.y, b.r ?? 0.5, opts)
    })
    Composite.add(engine.world, bodies)
    const constraints = desc.joints.map((j) => {
      if (j.type === 'revolute') {
        const A = desc.bodies[j.a],
          B = desc.bodies[j.b]
        return Constraint.create({
          bodyA: j.a < 0 ? undefined : bodies[j.a],
          bodyB: bodies[j.b],
          pointA: j.a < 0 ? { x: j.x, y: j.y } : { x: j.x - A.x, y: j.y - A.y },
          pointB: { x: j.x - B.x, y: j.y - B.y },
          length: 0,
          stiffness: 1,
          damping: 0,
        })
      }
      const B = desc.bodies[j.b]
      const A = j.a < 0 ? undefined : desc.bodies[j.a]
      return Constraint.create({
        bodyA: j.a < 0 ? undefined : bodies[j.a],
        bodyB: bodies[j.b],
        pointA: A ? { x: j.ax - A.x, y: j.ay - A.y } : { x: j.ax, y: j.ay },
        pointB: { x: j.bx - B.x, y: j.by - B.y },
        length: j.length,
        stiffness: 1,
        damping: 0,
      })
    })
    if (constraints.length) Composite.add(engine.world, constraints)
    const toMps = 1000 / /** @type {any} */ (Body)._baseDelta
    return {
      world: engine,
      step: () => Engine.update(engine, dtMs),
      read(out) {
        for (let i = 0; i < bodies.length; i++) {
          const b = bodies[i]
          const v = Body.getVelocity(b)
          out[6 * i] = b.position.x
          out[6 * i + 1] = b.position.y
          out[6 * i + 2] = b.angle
          out[6 * i + 3] = v.x * toMps
          out[6 * i + 4] = v.y * toMps
          out[6 * i + 5] = Body.getAngularVelocity(b) * toMps
        }
      },
      dispose() {
        Composite.clear(engine.world, false, true)
        Engine.clear(engine)
      },
    }
  },
}
