/**
 * The gallery's side of a game camera: each frame, a scene with a `camera` hook says what to
 * show (a body to follow, a region to frame) and bitphys/render's follow camera eases the
 * gallery camera there; the user's pan and zoom hold it off for a few seconds (R takes it back at
 * once). It also tells the render view which part of the canvas the overlays leave free, where
 * a scene lays out its on-canvas HUD (DrawApi.screen).
 */
import { createFollowCamera, freeRect, updateFollowCamera } from '../render/follow-camera.js'

/** s between two reads of the overlays' insets (the HUD grows as its rows fill in) */
const INSETS_EVERY = 0.5

/**
 * @param {import('../render/render-bodies.js').RenderView} view
 * @param {() => import('../render/camera.js').Insets} readInsets  the canvas px the overlays cover now
 */
export function createGameCamera(view, readInsets) {
  const follow = createFollowCamera({ deadZoneX: 1.2, deadZoneY: 0.8, lookAhead: 0.35, maxLookAhead: 2.5 })
  /** @type {import('../render/camera.js').Insets} */
  let insets = {}
  let sinceInsets = 0
  return {
    /**
     * The overlays' insets changed (a fit, a resize): the free canvas is the rest.
     * @param {import('../render/camera.js').Insets} ins
     */
    setInsets(ins) {
      insets = ins
      view.free = freeRect(view.camera.width, view.camera.height, ins)
    },
    /**
     * One frame: ask the scene for its shot and ease the camera to it.
     * @param {import('../world.js').PhysicsWorld} world @param {number} dt real s since the last frame
     */
    frame(world, dt) {
      const hook = world.scene?.camera
      if (!hook) return
      const cam = view.camera
      sinceInsets += dt
      if (sinceInsets >= INSETS_EVERY || !view.free) {
        sinceInsets = 0
        insets = readInsets()
        view.free = freeRect(cam.width, cam.height, insets)
      }
      const shot = hook(world, { width: view.free.width, height: view.free.height })
      if (shot) updateFollowCamera(follow, cam, shot, Math.min(dt, 0.1), insets)
    },
  }
}
