import { defineSystem, Phase } from '../../src/pipeline.js'
import { sceneResources } from '../resources.js'

/**
 * Tracks how high the combined centre of mass of a group of bodies has risen above where it
 * started (+y down, so "rise" is y0 − y). Used by the ballistic pendulum: the block and the
 * bullet embedded in it swing up together to h = V²/(2g).
 *
 * A scene sets sceneResources(world).rise = createRiseTracker(world, bodies) in setup.
 * Reads Position, Mass; writes sceneResources(world).rise.maxRise.
 */
export const trackMaxRise = defineSystem({
  name: 'trackMaxRise',
  phase: Phase.PostSolve,
  run(world) {
    const R = sceneResources(world).rise
    if (!R) return
    const y = world.components.Position.y,
      m = world.components.Mass.mass
    const ids = R.bodies
    let my = 0,
      mm = 0
    for (let i = 0; i < ids.length; i++) {
      my += m[ids[i]] * y[ids[i]]
      mm += m[ids[i]]
    }
    const rise = R.y0 - my / mm
    if (rise > R.maxRise) R.maxRise = rise
  },
})

/**
 * @param {import('../../src/world.js').PhysicsWorld} world
 * @param {readonly number[]} bodies
 */
export function createRiseTracker(world, bodies) {
  const y = world.components.Position.y,
    m = world.components.Mass.mass
  let my = 0,
    mm = 0
  for (const e of bodies) {
    my += m[e] * y[e]
    mm += m[e]
  }
  return { bodies: Int32Array.from(bodies), y0: my / mm, maxRise: 0 }
}
