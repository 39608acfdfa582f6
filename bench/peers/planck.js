/**
 * planck.js adapter (a JavaScript port of Box2D v2.4). SI units as in Box2D; y-up by default but
 * gravity is a vector, so we pass (0, +9.81) and build the same y-down geometry. Solver: Box2D
 * v2's recommended 8 velocity / 3 position iterations, one step per dt; sleeping off
 * (allowSleep false). Friction mixing sqrt(a·b), restitution max — the same rules as bitphys.
 * Joints to the world attach to one static body without fixtures; distance joints are rigid
 * (frequencyHz 0).
 */
import * as planckNs from 'planck'
import pkg from '../package.json' with { type: 'json' }
import { fmtDt, fmtSplit } from './format.js'

/** @type {any} */
const planck = planckNs

/** @type {import('./bitphys.js').EngineAdapter} */
export const planckAdapter = {
  name: 'planck',
  version: pkg.dependencies.planck,
  describe: (o) =>
    `dt ${fmtDt(o.dt)}, ${fmtSplit(o.split)}, SI units (metres, as Box2D is tuned for), 8 velocity / 3 position iterations (Box2D v2 defaults), sleeping ${o.sleep ? 'on' : 'off'}`,
  async init() {},
  build(desc, o = {}) {
    const split = o.split ?? 1
    const h = (o.dt ?? 1 / 60) / split
    const world = new planck.World({
      gravity: planck.Vec2(desc.gravity.x, desc.gravity.y),
      allowSleep: !!o.sleep,
    })
    const ground = world.createBody({ type: 'static', position: planck.Vec2(0, 0) })
    const bodies = desc.bodies.map((b) => {
      const body = world.createBody({
        type: b.isStatic ? 'static' : 'dynamic',
        position: planck.Vec2(b.x, b.y),
        angle: b.angle ?? 0,
        allowSleep: !!o.sleep,
      })
      const shape =
        b.shape === 'box' ? new planck.Box((b.w ?? 1) / 2, (b.h ?? 1) / 2) : new planck.Circle(b.r ?? 0.5)
      body.createFixture(shape, {
        density: b.density,
        friction: b.friction,
        restitution: b.restitution,
        filterGroupIndex: b.noCollide ? -1 : 0,
      })
      return body
    })
    /** @param {number} i */
    const body = (i) => (i < 0 ? ground : bodies[i])
    for (const j of desc.joints) {
      if (j.type === 'revolute') {
        world.createJoint(new planck.RevoluteJoint({}, body(j.a), body(j.b), planck.Vec2(j.x, j.y)))
      } else {
        world.createJoint(
          new planck.DistanceJoint(
            { length: j.length, frequencyHz: 0, dampingRatio: 0 },
            body(j.a),
            body(j.b),
            planck.Vec2(j.ax, j.ay),
            planck.Vec2(j.bx, j.by),
          ),
        )
      }
    }
    return {
      world,
      step: () => {
        for (let k = 0; k < split; k++) world.step(h, 8, 3)
      },
      read(out) {
        for (let i = 0; i < bodies.length; i++) {
          const b = bodies[i]
          const p = b.getPosition(),
            v = b.getLinearVelocity()
          out[6 * i] = p.x
          out[6 * i + 1] = p.y
          out[6 * i + 2] = b.getAngle()
          out[6 * i + 3] = v.x
          out[6 * i + 4] = v.y
          out[6 * i + 5] = b.getAngularVelocity()
        }
      },
      dispose() {},
    }
  },
}
