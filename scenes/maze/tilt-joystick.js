import { defineSystem, Phase } from '../../src/pipeline.js'
import { sceneResources } from '../resources.js'

const DEG = Math.PI / 180

/**
 * The virtual joystick for the tilting maze: pointer down registers the start (pixel
 * position and the tilt at that moment); while the pointer is down its movement turns into
 * rotation one to one, 1 px → 1° × sensitivity: horizontal movement tilts the board about its
 * vertical axis (angleX: the ball runs along ±x), vertical movement about its horizontal axis
 * (angleY: along ±y). Arrow keys tilt at keyRate °/s. Both angles are clamped to ±maxAngle.
 *
 * Reads world.input (pointerPx/pointerPy in CSS px, pointerDown, keys); writes sceneResources(world).tilt.
 */
export const tiltJoystick = defineSystem({
  name: 'tiltJoystick',
  phase: Phase.Input,
  // the scene takes primary presses on empty space (the gallery does not pan the camera)
  provides: ['pointer'],
  run(world, dt) {
    const T = sceneResources(world).tilt
    if (!T || T.locked) return
    const input = world.input
    const px = input.pointerPx ?? 0,
      py = input.pointerPy ?? 0
    if (input.pointerDown) {
      if (!T.wasDown) {
        T.startPx = px
        T.startPy = py
        T.startX = T.angleX
        T.startY = T.angleY
        T.startMx = input.pointerX
        T.startMy = input.pointerY
      }
      const k = T.sensitivity * DEG
      T.angleX = T.startX + (px - T.startPx) * k
      T.angleY = T.startY + (py - T.startPy) * k
    }
    T.wasDown = input.pointerDown
    const keys = input.keys
    if (keys.size > 0) {
      const step = T.keyRate * DEG * dt
      if (keys.has('ArrowRight')) T.angleX += step
      if (keys.has('ArrowLeft')) T.angleX -= step
      if (keys.has('ArrowDown')) T.angleY += step
      if (keys.has('ArrowUp')) T.angleY -= step
    }
    const m = T.maxAngle
    if (T.angleX > m) T.angleX = m
    else if (T.angleX < -m) T.angleX = -m
    if (T.angleY > m) T.angleY = m
    else if (T.angleY < -m) T.angleY = -m
  },
})
