import { defineSystem, Phase } from '../../src/pipeline.js'
import { sceneResources } from '../resources.js'

/**
 * Gravity on a tilted board seen from above: the in-plane acceleration per axis is g·sin(angle)
 * (docs/physics.md "Inclines and tilting surfaces"), and 5/7 of it for a solid sphere rolling without
 * slipping (the "rolling ball" option: I = 2/5·m·r² takes 2/7 of the work into spin). The world's
 * gravity is set from the tilt once per step, so integrateVelocities applies it like any gravity.
 *
 * Reads sceneResources(world).tilt (angleX, angleY in rad, g, rolling, locked); writes world.gravity.
 */
export const tiltGravity = defineSystem({
  name: 'tiltGravity',
  phase: Phase.Forces,
  run(world) {
    const T = sceneResources(world).tilt
    if (!T) return
    if (T.locked) {
      world.gravity.x = 0
      world.gravity.y = 0
      return
    }
    const f = T.rolling ? (5 / 7) * T.g : T.g
    world.gravity.x = f * Math.sin(T.angleX)
    world.gravity.y = f * Math.sin(T.angleY)
  },
})
