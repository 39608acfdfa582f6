import { readFileSync } from 'node:fs'
import { describe, expect, it } from 'vitest'
import * as api from '../src/index.js'
import * as workerApi from '../src/worker/index.js'

// The public API is deliberate: adding or removing an export must change this list too.
const EXPECTED = [
  'DEFAULT_SETTINGS',
  'INTEGRATORS',
  'MATERIALS',
  'PROFILE_STAGES',
  'Phase',
  'SHAPE_CAPSULE',
  'SHAPE_CHAIN_SEGMENT',
  'SHAPE_CIRCLE',
  'SHAPE_POLYGON',
  'Stage',
  'agm',
  'setVelocity',
  'setAngularVelocity',
  'teleport',
  'wake',
  'putToSleep',
  'keepAwake',
  'setBodyType',
  'setFixedRotation',
  'moveKinematic',
  'applyForceAtPoint',
  'applyImpulseAtPoint',
  'applyTorque',
  'applyAngularImpulse',
  'applyForce',
  'applyImpulse',
  'attachPipeline',
  'bodyHandle',
  'buildPipeline',
  'checkFinite',
  'contactsOf',
  'setContactFriction',
  'setContactRestitution',
  'setContactTangentSpeed',
  'explode',
  'createIntegratorScratch',
  'createLoop',
  'createPhysicsWorld',
  'createRng',
  'worldCounters',
  'defineScene',
  'defineSystem',
  'ellipticK',
  'getIntegrator',
  'groundOf',
  // appearance (src/appearance.js)
  'setSprite',
  'setLabel',
  'setTint',
  // character controller (src/character.js)
  'spawnCharacter',
  'setCharacterInput',
  'isGrounded',
  // input actions (src/actions.js)
  'defineActions',
  'isActionDown',
  'wasActionPressed',
  'wasActionReleased',
  'isAlive',
  'jacobiSn',
  'loadScene',
  'pendulumPeriod',
  'pendulumTheta',
  'removeBody',
  'raycast',
  'raycastAll',
  'queryPoint',
  'queryAABB',
  'overlapShape',
  'shapeCast',
  'refreshQueries',
  'renderFrame',
  'resolveParams',
  'resolveSettings',
  'restore',
  'resourceState',
  'encodeValue',
  'decodeValue',
  'runScene',
  'snapshot',
  'spawnBox',
  'spawnCapsule',
  'spawnCircle',
  'spawnCompound',
  'spawnChain',
  'spawnConcave',
  'shapesOf',
  'addShape',
  'removeShape',
  'bodyPose',
  'centerOfMass',
  'worldCenterOfMass',
  'worldPoint',
  'localPoint',
  'decomposePolygon',
  'spawnDistanceJoint',
  'spawnParticle',
  'spawnPendulum',
  'spawnPointerJoint',
  'spawnPolygon',
  'spawnRevoluteJoint',
  'spawnRope',
  'DOCUMENT_FORMAT',
  'DOCUMENT_VERSION',
  'createDocument',
  'validateDocument',
  'checkDocument',
  'buildDocument',
  'serializeDocument',
  'parseDocument',
  'applyEdit',
  'createHistory',
  'sceneFromDocument',
  'exportSceneModule',
  'documentFromWorld',
  'spawnRopeJoint',
  'removeRope',
  'jointForce',
  'setRevoluteJoint',
  'jointMotorTorque',
  'spawnPrismaticJoint',
  'setPrismaticJoint',
  'jointMotorForce',
  'jointTranslation',
  'jointAngle',
  'spawnWheelJoint',
  'setWheelJoint',
  'spawnMotorJoint',
  'setMotorJoint',
  'setJointBreak',
  'spawnScreenBounds',
  'spawnSegment',
  'spawnSpring',
  'spawnWeldJoint',
  'removeJoint',
  'solverThreads',
  'step',
  'stepEuler',
  'stepN',
  'stepRK4',
  'stepSemiImplicitEuler',
  'stepVerlet',
  'unloadScene',
  'warnOnce',
].sort()

// bitphys/render, read from its index (importing it needs a browser: PixiJS reads navigator)
const EXPECTED_RENDER = [
  'createRenderBodies',
  'mulColor',
  'shade',
  'loadSceneAssets',
  'createRenderDebug',
  'createAudioState',
  'createPlayContactSounds',
  'impulseGain',
  'setMuted',
  // the camera (src/render/camera.js)
  'MIN_SCALE',
  'MAX_SCALE',
  'createCamera',
  'fitCamera',
  'resizeCamera',
  'clampScale',
  'toScreenX',
  'toScreenY',
  'toWorldX',
  'toWorldY',
  'panCamera',
  'zoomCameraAt',
  'wheelZoomFactor',
  // the game camera (src/render/follow-camera.js)
  'createFollowCamera',
  'updateFollowCamera',
  'easeFraction',
  'deadZoneFocus',
  'clampViewCenter',
].sort()

// bitphys/worker (src/worker/index.js)
const EXPECTED_WORKER = ['createWorkerWorld', 'createMirror', 'hostWorld', 'CALLABLE', 'POSE_FIELDS'].sort()

describe('public API', () => {
  it('exports exactly the pinned names', () => {
    expect(Object.keys(api).sort()).toEqual(EXPECTED)
  })

  it('bitphys/worker exports exactly the pinned names; every function it lets a caller run is the library’s', () => {
    expect(Object.keys(workerApi).sort()).toEqual(EXPECTED_WORKER)
    for (const name of workerApi.CALLABLE)
      expect(typeof (/** @type {any} */ (api)[name]), name).toBe('function')
  })

  it('bitphys/render exports exactly the pinned names, each from a module that defines it', () => {
    const src = readFileSync(new URL('../src/render/index.js', import.meta.url), 'utf8')
    /** @type {string[]} */
    const names = []
    for (const m of src.matchAll(/export \{([^}]*)\} from '(\.\/[\w-]+\.js)'/g)) {
      const from = readFileSync(new URL(`../src/render/${m[2].slice(2)}`, import.meta.url), 'utf8')
      for (const name of m[1]
        .split(',')
        .map((s) => s.trim())
        .filter(Boolean)) {
        names.push(name)
        expect(from, `${name} in ${m[2]}`).toMatch(
          new RegExp(`export (async function|function|const) ${name}\\b`),
        )
      }
    }
    expect(src).not.toMatch(/export \*/)
    expect(names.sort()).toEqual(EXPECTED_RENDER)
  })
})
