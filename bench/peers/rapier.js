/**
 * Rapier adapters, one per build: @dimforge/rapier2d-compat (the plain WebAssembly build) and
 * @dimforge/rapier2d-simd-compat (the build compiled with WebAssembly SIMD, the one most users
 * install; its newest release is 0.19.3, two minors behind the plain build's 0.21). Both inline
 * their WebAssembly as base64 and need `await RAPIER.init()` once, and both take the same calls,
 * so one factory builds both adapters. SI units; gravity is a vector, so the y-down geometry is built as is.
 * Solver: Rapier's soft-step TGS solver with numSolverIterations = `substeps` (default 4, Rapier's
 * own default, the closest match to bitphys's 4 substeps); CCD off (Rapier's default); sleeping off
 * (setCanSleep(false) on every body). Friction combine rule Multiply is not sqrt(a·b), so friction
 * uses Rapier's default Average (equal frictions in the pyramid; 0.5 vs sqrt's 0.49 for rain
 * circles on walls); restitution combine Max as in bitphys. Rigid distance joints to the world are
 * rope joints (a maximum-distance limit: the rod of a pendulum below its pivot is always in
 * tension, so it acts as a rigid rod). The world is freed after each run (WebAssembly heap).
 */
import RAPIER_PLAIN from '@dimforge/rapier2d-compat'
import RAPIER_SIMD from '@dimforge/rapier2d-simd-compat'
import pkg from '../package.json' with { type: 'json' }
import { fmtDt, fmtSplit } from './format.js'

/**
 * @param {typeof RAPIER_PLAIN} RAPIER the build's module
 * @param {'@dimforge/rapier2d-compat' | '@dimforge/rapier2d-simd-compat'} packageName
 * @returns {import('./bitphys.js').EngineAdapter}
 */
function rapierAdapter(RAPIER, packageName) {
  let ready = false
  return {
    name: packageName.slice('@dimforge/'.length),
    version: pkg.dependencies[packageName],
    describe: (o) =>
      `dt ${fmtDt(o.dt)}, ${fmtSplit(o.split)}, SI units, numSolverIterations ${o.substeps ?? 4} (soft-step TGS), CCD off, sleeping ${o.sleep ? 'on' : 'off'}`,
    async init() {
      if (!ready) {
        // the 0.19 SIMD build's own init calls its WebAssembly loader in a form that loader calls
        // deprecated, and it says so on the console at every start: that one line is dropped
        const warn = console.warn
        console.warn = (/** @type {unknown[]} */ ...a) => {
          if (!String(a[0]).startsWith('using deprecated parameters')) warn(...a)
        }
        try {
          await RAPIER.init()
        } finally {
          console.warn = warn
        }
        ready = true
      }
    },
    build(desc, o = {}) {
      if (!ready) throw new Error('rapier adapter: call await rapier.init() first')
      const world = new RAPIER.World({ x: desc.gravity.x, y: desc.gravity.y })
      const split = o.split ?? 1
      world.timestep = (o.dt ?? 1 / 60) / split
      world.numSolverIterations = o.substeps ?? 4
      const ground = world.createRigidBody(RAPIER.RigidBodyDesc.fixed())
      const bodies = desc.bodies.map((b) => {
        const bd = (b.isStatic ? RAPIER.RigidBodyDesc.fixed() : RAPIER.RigidBodyDesc.dynamic())
          .setTranslation(b.x, b.y)
          .setRotation(b.angle ?? 0)
          .setCanSleep(!!o.sleep)
        const rb = world.createRigidBody(bd)
        const cd = (
          b.shape === 'box'
            ? RAPIER.ColliderDesc.cuboid((b.w ?? 1) / 2, (b.h ?? 1) / 2)
            : RAPIER.ColliderDesc.ball(b.r ?? 0.5)
        )
          .setDensity(b.density)
          .setFriction(b.friction)
          .setRestitution(b.restitution)
          .setRestitutionCombineRule(RAPIER.CoefficientCombineRule.Max)
        // membership 0x0002, filter everything but 0x0002: noCollide bodies skip each other
        if (b.noCollide) cd.setCollisionGroups(0x0002fffd)
        world.createCollider(cd, rb)
        return rb
      })
      /** @param {number} i */
      const body = (i) => (i < 0 ? ground : bodies[i])
      for (const j of desc.joints) {
        if (j.type === 'revolute') {
          const A = j.a < 0 ? { x: 0, y: 0 } : desc.bodies[j.a]
          const B = desc.bodies[j.b]
          const data = RAPIER.JointData.revolute(
            { x: j.x - A.x, y: j.y - A.y },
            { x: j.x - B.x, y: j.y - B.y },
          )
          world.createImpulseJoint(data, body(j.a), body(j.b), true)
        } else {
          const A = j.a < 0 ? { x: 0, y: 0 } : desc.bodies[j.a]
          const B = desc.bodies[j.b]
          const data = RAPIER.JointData.rope(
            j.length,
            { x: j.ax - A.x, y: j.ay - A.y },
            { x: j.bx - B.x, y: j.by - B.y },
          )
          world.createImpulseJoint(data, body(j.a), body(j.b), true)
        }
      }
      return {
        world,
        step: () => {
          for (let k = 0; k < split; k++) world.step()
        },
        read(out) {
          for (let i = 0; i < bodies.length; i++) {
            const b = bodies[i]
            const p = b.translation(),
              v = b.linvel()
            out[6 * i] = p.x
            out[6 * i + 1] = p.y
            out[6 * i + 2] = b.rotation()
            out[6 * i + 3] = v.x
            out[6 * i + 4] = v.y
            out[6 * i + 5] = b.angvel()
          }
        },
        dispose() {
          world.free()
        },
      }
    },
  }
}

/** Rapier's plain WebAssembly build. */
export const rapier = rapierAdapter(RAPIER_PLAIN, '@dimforge/rapier2d-compat')

/** Rapier's SIMD WebAssembly build. */
export const rapierSimd = rapierAdapter(
  /** @type {typeof RAPIER_PLAIN} */ (/** @type {unknown} */ (RAPIER_SIMD)),
  '@dimforge/rapier2d-simd-compat',
)
