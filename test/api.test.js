import { describe, expect, it } from 'vitest'
import * as api from '../src/index.js'

// The public API is deliberate: adding or removing an export must change this list too.
const EXPECTED = [
  'DEFAULT_SETTINGS',
  'INTEGRATORS',
  'Phase',
  'SHAPE_CAPSULE',
  'SHAPE_CIRCLE',
  'SHAPE_POLYGON',
  'Stage',
  'agm',
  'applyForce',
  'applyImpulse',
  'attachPipeline',
  'buildPipeline',
  'checkFinite',
  'createIntegratorScratch',
  'createLoop',
  'createPhysicsWorld',
  'createRng',
  'defineScene',
  'defineSystem',
  'ellipticK',
  'getIntegrator',
  'jacobiSn',
  'loadScene',
  'pendulumPeriod',
  'pendulumTheta',
  'removeBody',
  'renderFrame',
  'resolveParams',
  'resolveSettings',
  'runScene',
  'spawnBox',
  'spawnCapsule',
  'spawnCircle',
  'spawnDistanceJoint',
  'spawnParticle',
  'spawnPendulum',
  'spawnPointerJoint',
  'spawnPolygon',
  'spawnRevoluteJoint',
  'spawnScreenBounds',
  'spawnSegment',
  'spawnSpring',
  'spawnWeldJoint',
  'removeJoint',
  'step',
  'stepEuler',
  'stepN',
  'stepRK4',
  'stepSemiImplicitEuler',
  'stepVerlet',
  'unloadScene',
  'warnOnce',
].sort()

describe('public API', () => {
  it('exports exactly the pinned names', () => {
    expect(Object.keys(api).sort()).toEqual(EXPECTED)
  })
})
