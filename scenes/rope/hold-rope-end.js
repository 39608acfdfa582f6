import { defineSystem, Phase } from '../../src/pipeline.js'
import { sceneResources } from '../resources.js'

/**
 * The pointer holds one end of a particle rope (the "planar force" that drags it). The
 * held end is a kinematic particle: integrateParticles moves it at its velocity and springs
 * cannot move it. While the pointer is down and holding (the press picked a rope particle, i.e.
 * world.input.dragTarget is one, or started within grabRadius of the end), the end's velocity is
 * set so that it reaches the pointer in one step, capped at maxSpeed; otherwise it stays where
 * it is (velocity 0).
 *
 * A scene sets sceneResources(world).ropeHold = { end, members: Uint8Array (1 for rope particles),
 * grabRadius, maxSpeed, holding: false, wasDown: false }.
 * Reads world.input, Position; writes the end's Velocity.
 */
export const holdRopeEnd = defineSystem({
  name: 'holdRopeEnd',
  phase: Phase.Input,
  // the scene takes primary presses on empty space (the gallery does not pan the camera)
  provides: ['pointer'],
  run(world, dt) {
    const H = sceneResources(world).ropeHold
    if (!H) return
    const input = world.input
    const P = world.components.Position,
      V = world.components.Velocity
    const e = H.end
    if (input.pointerDown && !H.wasDown) {
      const dx = input.pointerX - P.x[e],
        dy = input.pointerY - P.y[e]
      const t = input.dragTarget
      H.holding = (t > 0 && H.members[t] === 1) || dx * dx + dy * dy <= H.grabRadius * H.grabRadius
    }
    if (!input.pointerDown) H.holding = false
    H.wasDown = input.pointerDown
    if (!H.holding) {
      V.x[e] = 0
      V.y[e] = 0
      return
    }
    let vx = (input.pointerX - P.x[e]) / dt,
      vy = (input.pointerY - P.y[e]) / dt
    const speed = Math.sqrt(vx * vx + vy * vy)
    if (speed > H.maxSpeed) {
      vx *= H.maxSpeed / speed
      vy *= H.maxSpeed / speed
    }
    V.x[e] = vx
    V.y[e] = vy
  },
})
