// A strict TypeScript (NodeNext) consumer: the declarations shipped in the tarball type every
// export path it uses; `tsc --noEmit` must pass.
import { type PhysicsWorld, createPhysicsWorld, runScene, spawnCircle, step } from 'bitphys'
import { spawnScreenBounds } from 'bitphys/bounds'
import { runScene as runHeadless } from 'bitphys/headless'
import { removeJoint } from 'bitphys/joints'
import { SCENES, getScene } from 'bitphys/scenes'
import rope from 'bitphys/scenes/rope'
import { rigidBodySystems } from 'bitphys/systems'

const world: PhysicsWorld = createPhysicsWorld({ dt: 1 / 120, substeps: 8, gravity: { x: 0, y: 9.81 } })
const ball: number = spawnCircle(world, { x: 0, y: 0, radius: 0.25 })
step(world)
const x: number = world.components.Position.x[ball]
const ids: string[] = SCENES.map((s) => s.id)
const result = runScene(rope, { steps: 1, settings: { enableSleep: false } })
const metrics: Record<string, number | string | boolean> = result.metrics
void [x, ids, metrics, runHeadless, removeJoint, spawnScreenBounds, rigidBodySystems.length, getScene]
