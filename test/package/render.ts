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
  createAudioState,
  createCamera,
  createPlayContactSounds,
  createRenderBodies,
  createRenderDebug,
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
      >
    >
  >,
  Expect<AnyMembers<{ Camera: R.Camera; Bounds: R.Bounds; Insets: R.Insets }>>,
  Expect<AnyMembersShallow<typeof render>>,
  Expect<AnyMembersShallow<{ RenderView: R.RenderView } & R.RenderView>>,
]
