/**
 * bitphys public API. Every export is named here explicitly; test/api.test.js pins the list so
 * a change to it is deliberate.
 */
export { createPhysicsWorld, warnOnce } from './world.js'
export { solverThreads } from './solver/parallel.js'
export { DEFAULT_SETTINGS, resolveSettings } from './settings.js'
export { Phase, Stage, defineSystem, buildPipeline, attachPipeline, renderFrame } from './pipeline.js'
export { step, stepN, createLoop, checkFinite } from './loop.js'
export { PROFILE_STAGES, worldCounters } from './profile.js'
export { defineScene, loadScene, unloadScene, resolveParams } from './scene.js'
export { runScene } from './headless.js'
export { snapshot, restore } from './snapshot.js'
export { resourceState, encodeValue, decodeValue } from './snapshot-codec.js'
export {
  spawnCircle,
  spawnBox,
  spawnPolygon,
  spawnCapsule,
  spawnSegment,
  spawnParticle,
  spawnPendulum,
  spawnSpring,
  bodyHandle,
  isAlive,
  applyForce,
  applyImpulse,
} from './body.js'
export { removeBody } from './remove.js'
export {
  spawnDistanceJoint,
  spawnRevoluteJoint,
  spawnWeldJoint,
  spawnPointerJoint,
  spawnRopeJoint,
  removeJoint,
  jointForce,
  setRevoluteJoint,
  jointMotorTorque,
  spawnPrismaticJoint,
  setPrismaticJoint,
  jointMotorForce,
  jointTranslation,
  jointAngle,
  spawnWheelJoint,
  setWheelJoint,
  spawnMotorJoint,
  setMotorJoint,
  setJointBreak,
} from './joints.js'
export { spawnCompound, spawnConcave, shapesOf, addShape, removeShape } from './compound.js'
export { spawnChain } from './chain.js'
export { bodyPose, centerOfMass, worldCenterOfMass, worldPoint, localPoint } from './frame.js'
export { decomposePolygon } from './math/decompose.js'
export { spawnRope, removeRope } from './rope.js'
export {
  DOCUMENT_FORMAT,
  DOCUMENT_VERSION,
  createDocument,
  validateDocument,
  checkDocument,
  buildDocument,
  serializeDocument,
  parseDocument,
  applyEdit,
  createHistory,
  sceneFromDocument,
  exportSceneModule,
} from './document.js'
export { documentFromWorld } from './document-capture.js'
export { spawnScreenBounds } from './bounds.js'
export {
  contactsOf,
  groundOf,
  setContactFriction,
  setContactRestitution,
  setContactTangentSpeed,
} from './contacts.js'
export { explode } from './explode.js'
export { MATERIALS } from './materials.js'
export { setSprite, setLabel, setTint } from './appearance.js'
export { spawnCharacter, setCharacterInput, isGrounded } from './character.js'
export { defineActions, isActionDown, wasActionPressed, wasActionReleased } from './actions.js'
export {
  setVelocity,
  setAngularVelocity,
  teleport,
  wake,
  putToSleep,
  keepAwake,
  setBodyType,
  setFixedRotation,
  moveKinematic,
  applyForceAtPoint,
  applyImpulseAtPoint,
  applyTorque,
  applyAngularImpulse,
} from './control.js'
export {
  raycast,
  raycastAll,
  queryPoint,
  queryAABB,
  overlapShape,
  shapeCast,
  refreshQueries,
} from './query.js'
export { INTEGRATORS, getIntegrator, createIntegratorScratch } from './integrators/index.js'
export { stepEuler } from './integrators/euler.js'
export { stepSemiImplicitEuler } from './integrators/semi-implicit-euler.js'
export { stepVerlet } from './integrators/verlet.js'
export { stepRK4 } from './integrators/rk4.js'
export { agm, ellipticK, jacobiSn, pendulumPeriod, pendulumTheta } from './math/elliptic.js'
export { createRng } from './math/random.js'
export { SHAPE_CIRCLE, SHAPE_POLYGON, SHAPE_CAPSULE, SHAPE_CHAIN_SEGMENT } from '../components/shape.js'

// Types for TypeScript and JSDoc users (declarations only; no runtime export, so the list that
// test/api.test.js pins is unchanged): import type { PhysicsWorld, Scene } from 'bitphys'
/** @typedef {import('./world.js').PhysicsWorld} PhysicsWorld */
/** @typedef {import('./world.js').Components} Components */
/** @typedef {import('./settings.js').WorldSettings} WorldSettings */
/** @typedef {import('./profile.js').StepProfile} StepProfile */
/** @typedef {import('./profile.js').ProfileStage} ProfileStage */
/** @typedef {import('./profile.js').WorldCounters} WorldCounters */
/** @typedef {import('./pipeline.js').System} System */
/** @typedef {import('./pipeline.js').SystemSpec} SystemSpec */
/** @typedef {import('./pipeline.js').SystemState} SystemState */
/** @typedef {import('./resources.js').Resources} Resources */
/**
 * @template {Record<string, unknown>} R
 * @typedef {import('./resources.js').WorldWith<R>} WorldWith
 */
/** @typedef {import('./snapshot-codec.js').RestoreContext} RestoreContext */
/** @typedef {import('./snapshot-codec.js').SaveContext} SaveContext */
/** @typedef {import('./scene.js').Scene} Scene */
/** @typedef {import('./scene.js').SceneSpec} SceneSpec */
/** @typedef {import('./scene.js').ParamSpec} ParamSpec */
/** @typedef {import('./headless.js').RunOptions} RunOptions */
/** @typedef {import('./scene.js').ParamValue} ParamValue */
/** @typedef {import('./scene.js').Params} Params */
/**
 * @template {Record<string, import('./scene.js').ParamSpec>} S
 * @typedef {import('./scene.js').ParamValues<S>} ParamValues
 */
/** @typedef {import('./scene.js').Region} Region */
/** @typedef {import('./scene.js').MetricSpec} MetricSpec */
/** @typedef {import('./scene.js').PlotSpec} PlotSpec */
/** @typedef {import('./scene.js').DrawApi} DrawApi */
/** @typedef {import('./scene.js').TouchControl} TouchControl */
/** @typedef {import('./pipeline.js').Hooks} Hooks */
/** @typedef {import('./body.js').BodyOptions} BodyOptions */
/** @typedef {import('./compound.js').PartOptions} PartOptions */
/** @typedef {import('./compound.js').CompoundOptions} CompoundOptions */
/** @typedef {import('./chain.js').ChainOptions} ChainOptions */
/** @typedef {import('./rope.js').RopeOptions} RopeOptions */
/** @typedef {import('./joints.js').MotorOptions} MotorOptions */
/** @typedef {import('./joints.js').BreakOptions} BreakOptions */
/** @typedef {import('./collision/events.js').JointBreakList} JointBreakList */
/** @typedef {import('./rope.js').RopeEnd} RopeEnd */
/** @typedef {import('./materials.js').Material} Material */
/** @typedef {import('./character.js').CharacterOptions} CharacterOptions */
/** @typedef {import('./query.js').QueryOptions} QueryOptions */
/** @typedef {import('./query.js').QueryShape} QueryShape */
/** @typedef {import('./query.js').Ray} Ray */
/** @typedef {import('./query.js').RayHit} RayHit */
/** @typedef {import('./query.js').ShapeCastHit} ShapeCastHit */
/** @typedef {import('./query.js').Pose} Pose */
/** @typedef {import('./contacts.js').ContactOf} ContactOf */
/** @typedef {import('./contacts.js').Ground} Ground */
/** @typedef {import('./explode.js').ExplosionOptions} ExplosionOptions */
/** @typedef {import('./document.js').SceneDocument} SceneDocument */
/** @typedef {import('./document.js').DocumentBody} DocumentBody */
/** @typedef {import('./document.js').DocumentJoint} DocumentJoint */
/** @typedef {import('./document.js').DocumentEdit} DocumentEdit */
/** @typedef {import('./document-capture.js').SkippedEntity} SkippedEntity */
/** @typedef {import('./actions.js').ActionState} ActionState */
/**
 * @template [C=unknown]
 * @typedef {import('./integrators/index.js').AccelFn<C>} AccelFn
 */
/** @typedef {import('./integrators/index.js').Stepper} Stepper */
/** @typedef {import('./integrators/index.js').IntegratorScratch} IntegratorScratch */
