// With the optional peer pixi.js installed, bitphys/render is typed too (strict, NodeNext, the
// declarations of bitphys and pixi.js checked). Compiled by test/package/run.js after it installs
// pixi.js into the scratch consumer. It names every export and type of the render entry point
// (run.js checks it does): the camera's math, pure numbers, holds no `any` at any depth; the
// render systems' types hold PixiJS's own, so they are checked not to be `any` themselves.
import type { PhysicsWorld, System } from 'bitphys'
import { loadScene } from 'bitphys'
import type * as render from 'bitphys/render'
import {
  MAX_SCALE,
  MIN_SCALE,
  clampScale,
  clampViewCenter,
  createAudioState,
  createCamera,
  createFollowCamera,
  createPlayContactSounds,
  createRenderBodies,
  createRenderDebug,
  deadZoneFocus,
  easeFraction,
  fitCamera,
  impulseGain,
  loadSceneAssets,
  mulColor,
  panCamera,
  resizeCamera,
  setMuted,
  shade,
  toScreenX,
  toScreenY,
  toWorldX,
  toWorldY,
  updateFollowCamera,
  wheelZoomFactor,
  zoomCameraAt,
} from 'bitphys/render'
import type * as R from 'bitphys/render'
import pyramid from 'bitphys/scenes/pyramid'
import { Container } from 'pixi.js'
import type { AnyMembers, AnyMembersShallow, Expect } from './no-any.js'

export const stage: Container = new Container()

export function attach(view: Parameters<typeof createRenderBodies>[0]): PhysicsWorld {
  const extra: System[] = [createRenderBodies(view), createRenderDebug(view)]
  return loadScene(pyramid, { extraSystems: extra })
}

// a game's camera: fit a region, then map between world metres and canvas pixels
const camera: R.Camera = createCamera(800, 600, 40)
const region: R.Bounds = { minX: -10, minY: -6, maxX: 10, maxY: 6 }
const insets: R.Insets = { right: 240 }
fitCamera(camera, region, 800, 600, 0.05, insets)
resizeCamera(camera, 1024, 768)
panCamera(camera, 10, 0)
zoomCameraAt(camera, wheelZoomFactor(-100, 0), 512, 384)
const sx: number = toScreenX(camera, 1)
const sy: number = toScreenY(camera, 1)
const wx: number = toWorldX(camera, sx)
const wy: number = toWorldY(camera, sy)
const scale: number = clampScale(camera.scale * 2)
export const view: R.RenderView = { stage, camera }
// a game camera: follow a point with a dead zone and look-ahead, or frame a region
const options: R.FollowOptions = { deadZoneX: 1, lookAhead: 0.5 }
const follow: R.FollowCamera = createFollowCamera(options)
const shot: R.CameraShot = { x: 1, y: 2, vx: 3, vy: 0, width: 14, height: 9, bounds: region }
const wrote: boolean = updateFollowCamera(follow, camera, shot, 1 / 60, insets)
updateFollowCamera(follow, camera, { frame: region, snap: true }, 1 / 60)
const eased: number = easeFraction(1 / 60, 0.25) + deadZoneFocus(0, 2, 1) + clampViewCenter(0, 5, -10, 10)
void [wrote, eased]
void [wx, wy, scale, MIN_SCALE, MAX_SCALE, shade, mulColor, impulseGain, setMuted]
void [createAudioState, createPlayContactSounds, loadSceneAssets]

export type NoAny = [
  Expect<
    AnyMembers<
      Pick<
        typeof render,
        | 'createCamera'
        | 'fitCamera'
        | 'resizeCamera'
        | 'clampScale'
        | 'toScreenX'
        | 'toScreenY'
        | 'toWorldX'
        | 'toWorldY'
        | 'panCamera'
        | 'zoomCameraAt'
        | 'wheelZoomFactor'
        | 'MIN_SCALE'
        | 'MAX_SCALE'
        | 'shade'
        | 'mulColor'
        | 'impulseGain'
        | 'createFollowCamera'
        | 'updateFollowCamera'
        | 'easeFraction'
        | 'deadZoneFocus'
        | 'clampViewCenter'
      >
    >
  >,
  Expect<AnyMembers<{ Camera: R.Camera; Bounds: R.Bounds; Insets: R.Insets }>>,
  Expect<
    AnyMembers<{ CameraShot: R.CameraShot; FollowCamera: R.FollowCamera; FollowOptions: R.FollowOptions }>
  >,
  Expect<AnyMembersShallow<typeof render>>,
  Expect<AnyMembersShallow<{ RenderView: R.RenderView } & R.RenderView>>,
]
