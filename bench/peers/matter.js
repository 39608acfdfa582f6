/**
 * matter-js adapter, at the scale matter-js is tuned for: pixels. Its tolerances are absolute, in
 * its own units (contact slop 0.05, the resting thresholds, the position-correction factors), and
 * its examples use bodies tens of units across, so 1 unit = 1 m puts a 1 m box at 1/50 of the size
 * those tolerances were chosen for (pyramid 20 drifted 133 cm that way, 32 cm at 50 px/m). Here
 * 1 m = PX_PER_M = 50 units: every position, size, joint anchor and length is multiplied by 50 on
 * the way in and divided on the way out (read() returns metres and m/s, like every adapter), and
 * density is divided by 50² so a body's mass stays in kg (matter's mass = density × area in px²).
 * Time: Engine.update(engine, deltaMs) takes milliseconds, and gravity is applied as the force
 * m·g·scale with positions advanced by (F/m)·Δ² (Δ in ms), so the acceleration in units/ms² is
 * gravity.y·scale: gravity.y = 9.81·50 with scale = 1e-6 gives 9.81 m/s² (= 490.5 px/s²) at any Δ
 * (checked by a free fall in test/bench-smoke.test.js). Air friction (frictionAir, default 0.01
 * per 1/60 s) is set to 0 so nothing is damped that the other engines do not damp. Velocities are
 * read with Body.getVelocity (px per Body._baseDelta = 1000/60 ms) and converted to m/s.
 * Solver: matter's defaults (6 position, 4 velocity, 2 constraint iterations, one update per step,
 * or `split` updates of dt/split). Friction mixing min, restitution max.
 * Revolute joints are zero-length constraints (stiffness 1) between the two anchor points.
 */
import Matter from 'matter-js'
import pkg from '../package.json' with { type: 'json' }
import { fmtDt, fmtSplit } from './format.js'

const { Engine, Bodies, Body, Composite, Constraint } = Matter

/** matter-js units per metre (pixels, the scale its tolerances and examples assume). */
export const PX_PER_M = 50

/** @type {import('./bitphys.js').EngineAdapter} */
export const matter = {
  name: 'matter-js',
  version: pkg.dependencies['matter-js'],
  describe: (o) =>
    `dt ${fmtDt(o.dt)}, ${fmtSplit(o.split)} (Engine.update), ${PX_PER_M} units per metre (pixels; gravity 9.81 m/s² = ${9.81 * PX_PER_M} px/s², density ÷ ${PX_PER_M}² so masses stay in kg), defaults: 6 position / 4 velocity / 2 constraint iterations, frictionAir 0, sleeping ${o.sleep ? 'on' : 'off'}`,
  async init() {},
  build(desc, o = {}) {
    const S = PX_PER_M
    const split = o.split ?? 1
    const dtMs = (1000 * (o.dt ?? 1 / 60)) / split
    const engine = Engine.create({
      gravity: { x: desc.gravity.x * S, y: desc.gravity.y * S, scale: 1e-6 },
      enableSleeping: o.sleep ?? false,
    })
    const bodies = desc.bodies.map((b) => {
      const opts = {
        isStatic: !!b.isStatic,
        angle: b.angle ?? 0,
        density: b.density / (S * S),
        friction: b.friction,
        restitution: b.restitution,
        frictionAir: 0,
      }
      if (b.noCollide) Object.assign(opts, { collisionFilter: { group: -1, category: 1, mask: 0xffffffff } })
      return b.shape === 'box'
        ? Bodies.rectangle(b.x * S, b.y * S, (b.w ?? 1) * S, (b.h ?? 1) * S, opts)
        : Bodies.circle(b.x * S, b.y * S, (b.r ?? 0.5) * S, opts)
    })
    Composite.add(engine.world, bodies)
    const constraints = desc.joints.map((j) => {
      if (j.type === 'revolute') {
        const A = desc.bodies[j.a],
          B = desc.bodies[j.b]
        return Constraint.create({
          bodyA: j.a < 0 ? undefined : bodies[j.a],
          bodyB: bodies[j.b],
          pointA: j.a < 0 ? { x: j.x * S, y: j.y * S } : { x: (j.x - A.x) * S, y: (j.y - A.y) * S },
          pointB: { x: (j.x - B.x) * S, y: (j.y - B.y) * S },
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
        pointA: A ? { x: (j.ax - A.x) * S, y: (j.ay - A.y) * S } : { x: j.ax * S, y: j.ay * S },
        pointB: { x: (j.bx - B.x) * S, y: (j.by - B.y) * S },
        length: j.length * S,
        stiffness: 1,
        damping: 0,
      })
    })
    if (constraints.length) Composite.add(engine.world, constraints)
    const toMps = 1000 / /** @type {any} */ (Body)._baseDelta / S
    return {
      world: engine,
      step: () => {
        for (let k = 0; k < split; k++) Engine.update(engine, dtMs)
      },
      read(out) {
        for (let i = 0; i < bodies.length; i++) {
          const b = bodies[i]
          const v = Body.getVelocity(b)
          out[6 * i] = b.position.x / S
          out[6 * i + 1] = b.position.y / S
          out[6 * i + 2] = b.angle
          out[6 * i + 3] = v.x * toMps
          out[6 * i + 4] = v.y * toMps
          out[6 * i + 5] = (Body.getAngularVelocity(b) * 1000) / /** @type {any} */ (Body)._baseDelta
        }
      },
      dispose() {
        Composite.clear(engine.world, false, true)
        Engine.clear(engine)
      },
    }
  },
}
