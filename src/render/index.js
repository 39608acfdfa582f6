/**
 * bitphys/render: the PixiJS v8 render, debug-draw and contact-sound systems, for games and the
 * gallery alike. A separate entry point, so a headless user of `bitphys` never loads PixiJS.
 *
 *   import { createRenderBodies, createRenderDebug } from 'bitphys/render'
 *   const view = { stage: app.stage, renderer: app.renderer, camera }     // see RenderView
 *   loadScene(scene, { extraSystems: [createRenderBodies(view), createRenderDebug(view)] })
 *   // each frame: step the loop, then renderFrame(world, loop.alpha) and app.render()
 */
export { createRenderBodies, mulColor, shade } from './render-bodies.js'
export { loadSceneAssets } from './assets.js'
export { createRenderDebug } from './render-debug.js'
export { createAudioState, createPlayContactSounds, impulseGain, setMuted } from './play-contact-sounds.js'
// the camera: world metres ↔ canvas CSS pixels (RenderView.camera; pure math, no PixiJS)
export {
  MIN_SCALE,
  MAX_SCALE,
  createCamera,
  fitCamera,
  resizeCamera,
  clampScale,
  toScreenX,
  toScreenY,
  toWorldX,
  toWorldY,
  panCamera,
  zoomCameraAt,
  wheelZoomFactor,
} from './camera.js'
// the game camera: follow a body (dead zone, look-ahead, eased, clamped) or frame a region
export {
  createFollowCamera,
  updateFollowCamera,
  easeFraction,
  deadZoneFocus,
  clampViewCenter,
} from './follow-camera.js'

// Types (declarations only): import type { Camera, RenderView } from 'bitphys/render'
/** @typedef {import('./camera.js').Camera} Camera */
/** @typedef {import('./camera.js').Bounds} Bounds */
/** @typedef {import('./camera.js').Insets} Insets */
/** @typedef {import('./render-bodies.js').RenderView} RenderView */
/** @typedef {import('./follow-camera.js').CameraShot} CameraShot */
/** @typedef {import('./follow-camera.js').FollowCamera} FollowCamera */
/** @typedef {import('./follow-camera.js').FollowOptions} FollowOptions */
