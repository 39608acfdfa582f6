import { defineSystem, Phase } from '../../src/pipeline.js'
import { sceneResources } from '../resources.js'

/**
 * Records the outcome of the first collision of each watched pair: at the end of the first step
 * in which a manifold between the two bodies carried a normal impulse, the velocities of both
 * bodies are copied (the restitution pass has run by then, so they are the "after" velocities).
 *
 * A scene fills sceneResources(world).impacts = createImpactLog(pairs) in setup; pairs are
 * [a, b] entity ids. Reads world.contacts, Velocity; writes the log.
 */
export const recordFirstImpacts = defineSystem({
  name: 'recordFirstImpacts',
  phase: Phase.PostSolve,
  requires: ['contacts'],
  run(world) {
    const log = sceneResources(world).impacts
    if (!log || log.pending === 0) return
    const C = world.contacts
    const V = world.components.Velocity
    const ni = C.normalImpulse
    for (let i = 0; i < C.count; i++) {
      const a = C.bodyA[i],
        b = C.bodyB[i]
      for (let p = 0; p < log.count; p++) {
        if (log.done[p] === 1) continue
        const pa = log.a[p],
          pb = log.b[p]
        if (!((a === pa && b === pb) || (a === pb && b === pa))) continue
        let impulse = 0
        for (let j = 0; j < C.pointCount[i]; j++) impulse += ni[2 * i + j]
        if (!(impulse > 0)) continue
        log.done[p] = 1
        log.time[p] = world.time + world.settings.dt // PostSolve runs before the clock advances
        log.vax[p] = V.x[pa]
        log.vay[p] = V.y[pa]
        log.vbx[p] = V.x[pb]
        log.vby[p] = V.y[pb]
        log.pending--
      }
    }
  },
})

/**
 * @param {readonly (readonly [number, number])[]} pairs
 */
export function createImpactLog(pairs) {
  const n = pairs.length
  const f = () => new Float64Array(n)
  return {
    count: n,
    pending: n,
    a: Int32Array.from(pairs, (p) => p[0]),
    b: Int32Array.from(pairs, (p) => p[1]),
    done: new Uint8Array(n),
    /** s, end of the step of the first impulse */
    time: f().fill(Number.NaN),
    vax: f(),
    vay: f(),
    vbx: f(),
    vby: f(),
  }
}
