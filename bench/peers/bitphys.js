/**
 * bitphys adapter: builds a bench/lib/scenes.js description with the public spawn and joint API
 * and steps it with the standard rigid-body pipeline (systems/index.js rigidBodySystems).
 * Settings: dt 1/60, 4 substeps (each: integrate velocities, warm start, soft solve, integrate
 * positions, relax), then restitution; sleeping off unless asked; NaN guard and continuous
 * collision on (the defaults a user gets).
 */
import { spawnDistanceJoint, spawnRevoluteJoint } from '../../src/joints.js'
import { step } from '../../src/loop.js'
import { attachPipeline } from '../../src/pipeline.js'
import { spawnBox, spawnCircle } from '../../src/body.js'
import { createPhysicsWorld } from '../../src/world.js'
import { rigidBodySystems } from '../../systems/index.js'
import pkg from '../../package.json' with { type: 'json' }
import { fmtDt } from './format.js'

/**
 * @typedef {object} BuildOptions
 * @property {number} [dt]         s (default 1/60)
 * @property {number} [substeps]   solver substeps or iterations (default 4; see each adapter)
 * @property {boolean} [sleep]     sleeping on (default off)
 * @property {number} [split]      peers only: engine steps of dt/split per bench step (k × step(dt/k),
 *                                 the peers' counterpart of bitphys's substeps; default 1)
 * @property {Record<string, unknown>} [settings]  engine-specific extra settings (bitphys only)
 */

/**
 * @typedef {object} Built
 * @property {() => void} step
 * @property {(out: Float64Array) => void} read   6 numbers per body: x, y, angle, vx, vy, ω
 * @property {() => void} dispose
 * @property {any} [world]                         the engine's world, for engine-specific probes
 */

/**
 * @typedef {object} EngineAdapter
 * @property {string} name
 * @property {string} version
 * @property {(o: BuildOptions) => string} describe  solver settings in words
 * @property {() => Promise<void>} init
 * @property {(desc: import('../lib/scenes.js').SceneDesc, o?: BuildOptions) => Built} build
 */

/** @type {EngineAdapter} */
export const bitphys = {
  name: 'bitphys',
  version: pkg.version,
  describe: (o) =>
    `dt ${fmtDt(o.dt)}, ${o.substeps ?? 4} substeps (soft step: solve + relax per substep), sleeping ${o.sleep ? 'on' : 'off'}`,
  async init() {},
  build(desc, o = {}) {
    const joints = desc.joints.length
    const capacity = Math.max(16384, 2 ** Math.ceil(Math.log2(desc.bodies.length + joints + 16)))
    const world = createPhysicsWorld({
      dt: o.dt ?? 1 / 60,
      substeps: o.substeps ?? 4,
      gravity: desc.gravity,
      enableSleep: o.sleep ?? false,
      capacity,
      ...(o.settings ?? {}),
    })
    attachPipeline(world, rigidBodySystems)
    const ids = new Int32Array(desc.bodies.length)
    desc.bodies.forEach((b, i) => {
      const common = {
        x: b.x,
        y: b.y,
        angle: b.angle ?? 0,
        type: /** @type {'static' | 'dynamic'} */ (b.isStatic ? 'static' : 'dynamic'),
        density: b.density,
        friction: b.friction,
        restitution: b.restitution,
        group: b.noCollide ? -1 : 0,
      }
      ids[i] =
        b.shape === 'box'
          ? spawnBox(world, { ...common, width: b.w ?? 1, height: b.h ?? 1 })
          : spawnCircle(world, { ...common, radius: b.r ?? 0.5 })
    })
    /** @param {number} i */
    const body = (i) => (i < 0 ? 0 : ids[i])
    for (const j of desc.joints) {
      if (j.type === 'revolute') spawnRevoluteJoint(world, { a: body(j.a), b: body(j.b), x: j.x, y: j.y })
      else
        spawnDistanceJoint(world, {
          a: body(j.a),
          b: body(j.b),
          anchorA: { x: j.ax, y: j.ay },
          anchorB: { x: j.bx, y: j.by },
          length: j.length,
        })
    }
    const { Position, Angle, Velocity, AngularVelocity } = world.components
    return {
      world,
      step: () => step(world),
      read(out) {
        for (let i = 0; i < ids.length; i++) {
          const e = ids[i]
          out[6 * i] = Position.x[e]
          out[6 * i + 1] = Position.y[e]
          out[6 * i + 2] = Angle.value[e]
          out[6 * i + 3] = Velocity.x[e]
          out[6 * i + 4] = Velocity.y[e]
          out[6 * i + 5] = AngularVelocity.value[e]
        }
      },
      dispose() {},
    }
  },
}

export { fmtDt }
