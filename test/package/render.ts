// With the optional peer pixi.js installed, bitphys/render is typed too (strict, NodeNext, the
// declarations of bitphys and pixi.js checked). Compiled by test/package/run.js after it installs
// pixi.js into the scratch consumer.
import type { PhysicsWorld, System } from 'bitphys'
import { loadScene } from 'bitphys'
import { createRenderBodies, createRenderDebug } from 'bitphys/render'
import pyramid from 'bitphys/scenes/pyramid'
import { Container } from 'pixi.js'

export function attach(view: Parameters<typeof createRenderBodies>[0]): PhysicsWorld {
  const extra: System[] = [createRenderBodies(view), createRenderDebug(view)]
  return loadScene(pyramid, { extraSystems: extra })
}
export const stage: Container = new Container()
