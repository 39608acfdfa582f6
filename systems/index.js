/**
 * Every bundled system, and the standard rigid-body list in its canonical order.
 */
import { applySpringForces } from './apply-spring-forces.js'
import { clampChainCrossings } from './clamp-chain-crossings.js'
import { controlCharacters } from './control-characters.js'
import { detectContacts } from './detect-contacts.js'
import { dragPointer } from './drag-pointer.js'
import { integrateParticles } from './integrate-particles.js'
import { integratePositions } from './integrate-positions.js'
import { integrateVelocities } from './integrate-velocities.js'
import { pendulumMotion } from './pendulum-motion.js'
import { resolveImpacts } from './resolve-impacts.js'
import { solveContacts } from './solve-contacts.js'
import { solveJoints } from './solve-joints.js'
import { trackPendulumPeriod } from './track-pendulum-period.js'
import { updateActions } from './update-actions.js'
import { updateSleep } from './update-sleep.js'

export {
  applySpringForces,
  clampChainCrossings,
  controlCharacters,
  detectContacts,
  dragPointer,
  integrateParticles,
  integratePositions,
  integrateVelocities,
  pendulumMotion,
  resolveImpacts,
  solveContacts,
  solveJoints,
  trackPendulumPeriod,
  updateActions,
  updateSleep,
}

/**
 * The full rigid-body step: pointer drag, collision detection, soft-step substeps (velocities →
 * warm start → solve contacts and joints → positions → relax, then restitution), sleeping.
 * Scenes that need less list less.
 */
export const rigidBodySystems = Object.freeze([
  dragPointer,
  detectContacts,
  integrateVelocities,
  solveContacts,
  solveJoints,
  integratePositions,
  clampChainCrossings,
  updateSleep,
])

/**
 * The rigid-body step with exact, time-ordered impacts (resolveImpacts) in place of the soft
 * contact solve: for discs against discs and against static or kinematic walls, where every
 * collision must be an exact two-body impact (elastic balls, Newton's cradle). Joints still run
 * the soft step.
 */
export const impactSystems = Object.freeze([
  dragPointer,
  detectContacts,
  integrateVelocities,
  solveJoints,
  resolveImpacts,
  updateSleep,
])
