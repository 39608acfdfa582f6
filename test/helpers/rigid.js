import { attachPipeline, createPhysicsWorld } from '../../src/index.js'
import { rigidBodySystems } from '../../systems/index.js'

/**
 * A world running the standard rigid-body pipeline.
 * @param {Partial<import('../../src/settings.js').WorldSettings>} [settings]
 */
export function rigidWorld(settings = {}) {
  const world = createPhysicsWorld({ capacity: 4096, ...settings })
  attachPipeline(world, rigidBodySystems)
  return world
}
