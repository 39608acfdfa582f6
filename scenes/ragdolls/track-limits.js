/**
 * The ragdolls' limit check: after each step, every limited joint's angle against its range.
 * The overshoot is how far the angle is outside [lower, upper] (0 inside); the scene reports the
 * largest this step and the largest since the start (degrees), which the issue's bar (2°) and
 * test/scene-ragdolls.test.js hold it to.
 */
import { defineSystem, jointAngle, Phase } from 'bitphys'
import { sceneResources } from '../resources.js'

const DEG = 180 / Math.PI

export const trackLimits = defineSystem({
  name: 'trackLimits',
  phase: Phase.Events,
  run(world) {
    const R = sceneResources(world).ragdolls
    let now = 0
    for (const doll of R.dolls) {
      const { joints, lower, upper } = doll
      for (let i = 0; i < joints.length; i++) {
        const q = jointAngle(world, joints[i])
        const over = Math.max(0, lower[i] - q, q - upper[i]) * DEG
        if (over > now) now = over
      }
    }
    R.overshoot = now
    if (now > R.worst) R.worst = now
    R.time += world.settings.dt
  },
})
