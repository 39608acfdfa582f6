// A strict TypeScript (NodeNext) consumer: the declarations shipped in the tarball type every
// export path it uses; `tsc --noEmit` must pass. It imports every export path but the render one
// (render.ts, with pixi.js installed) and every type 'bitphys' exports, and checks that none of
// them is, or holds, `any` (no-any.ts). test/package/run.js checks that this file names every
// export path of package.json and every type src/index.js exports, so a new one is checked too.
import type * as bitphys from 'bitphys'
import {
  type ActionState,
  type ChainOptions,
  type CompoundOptions,
  type ContactOf,
  type ExplosionOptions,
  type Ground,
  type PartOptions,
  type PhysicsWorld,
  type QueryOptions,
  type QueryShape,
  type RayHit,
  type Scene,
  addShape,
  contactsOf,
  createPhysicsWorld,
  defineScene,
  documentFromWorld,
  explode,
  groundOf,
  jointTranslation,
  raycast,
  runScene,
  solverThreads,
  spawnChain,
  spawnCircle,
  spawnCompound,
  spawnWheelJoint,
  step,
} from 'bitphys'
import type * as T from 'bitphys'
import type * as bounds from 'bitphys/bounds'
import { spawnScreenBounds } from 'bitphys/bounds'
import type * as headless from 'bitphys/headless'
import { runScene as runHeadless } from 'bitphys/headless'
import type * as joints from 'bitphys/joints'
import { removeJoint } from 'bitphys/joints'
import type * as scenes from 'bitphys/scenes'
import { CATEGORIES, SCENES, getScene } from 'bitphys/scenes'
import type * as circles from 'bitphys/scenes/circles'
import type * as collisions from 'bitphys/scenes/collisions'
import type * as maze from 'bitphys/scenes/maze'
import type * as newtonsCradle from 'bitphys/scenes/newtons-cradle'
import type * as pendulum from 'bitphys/scenes/pendulum'
import type * as pendulumRigid from 'bitphys/scenes/pendulum-rigid'
import type * as platformer from 'bitphys/scenes/platformer'
import type * as pyramid from 'bitphys/scenes/pyramid'
import type * as rain from 'bitphys/scenes/rain'
import rope from 'bitphys/scenes/rope'
import type * as ropeScene from 'bitphys/scenes/rope'
import type * as ropeCrate from 'bitphys/scenes/rope-crate'
import type * as sat from 'bitphys/scenes/sat'
import type * as slingshot from 'bitphys/scenes/slingshot'
import type * as ragdolls from 'bitphys/scenes/ragdolls'
import type * as mechanisms from 'bitphys/scenes/mechanisms'
import type * as carScene from 'bitphys/scenes/car'
import type * as systemsModule from 'bitphys/systems'
import type * as workerModule from 'bitphys/worker'
import { createMirror, createWorkerWorld } from 'bitphys/worker'
import { rigidBodySystems } from 'bitphys/systems'
import type { Expect, AnyMembers, IsAny } from './no-any.js'

const world: PhysicsWorld = createPhysicsWorld({ dt: 1 / 120, substeps: 8, gravity: { x: 0, y: 9.81 } })
const ball: number = spawnCircle(world, { x: 0, y: 0, radius: 0.25 })
step(world)
const x: number = world.components.Position.x[ball]
// settings.workers: the threads the contact solve runs in, once its helpers have started
const threaded: PhysicsWorld = createPhysicsWorld({ workers: 2 })
const threads: Promise<number> = solverThreads(threaded)
const ids: string[] = SCENES.map((s) => s.id)
// the registry's gallery fields: every entry's category is one of CATEGORIES
const entry: scenes.SceneEntry = SCENES[0]
const groups: string[] = CATEGORIES.filter((c) => c.id === entry.category).map(
  (c) => `${c.title}: ${entry.description}`,
)
const result = runScene(rope, { steps: 1, settings: { enableSleep: false } })
const metrics: Record<string, number | string | boolean> = result.metrics
const wheel: number = spawnWheelJoint(world, {
  a: 0,
  b: ball,
  hertz: 4,
  enableMotor: true,
  maxMotorTorque: 2,
})
const travel: number = jointTranslation(world, wheel)
void [
  x,
  ids,
  groups,
  metrics,
  travel,
  runHeadless,
  removeJoint,
  spawnScreenBounds,
  rigidBodySystems.length,
  getScene,
]

// the types a game names
const part: PartOptions = { type: 'circle', x: 1, radius: 0.2, density: 2 }
const body: CompoundOptions = { x: 0, y: -2, shapes: [{ type: 'box', width: 1, height: 0.5 }, part] }
const crate = spawnCompound(world, body)
addShape(world, crate, { type: 'box', x: -1, width: 0.5, height: 0.5 })
const hills: ChainOptions = {
  points: [
    { x: -5, y: 2 },
    { x: 0, y: 1.5 },
    { x: 5, y: 2 },
  ],
  friction: 0.7,
}
const terrain: number = spawnChain(world, hills)
const opts: QueryOptions = { includeSensors: false, filter: (e: number) => e !== crate }
const hit: RayHit | null = raycast(world, { x: 0, y: -10, dx: 0, dy: 20, ...opts })
const probe: QueryShape = { type: 'capsule', x1: 0, y1: 0, x2: 1, y2: 0, radius: 0.1 }
const begins: ContactOf[] = contactsOf(world, ball, 'begin')
const ground: Ground | null = groundOf(world, ball)
const actions: ActionState | undefined = world.resources.actions
const blast: ExplosionOptions = { x: 0, y: 0, radius: 2, falloff: 1, impulsePerLength: 3 }
const reached: number = explode(world, blast)
const captured = documentFromWorld(world)
const skippedWhy: string[] = captured.skipped.map((s: T.SkippedEntity) => s.reason)
const ballId: string | undefined = [...captured.entities].find(([, e]) => e === ball)?.[0]
void [
  hit?.fraction,
  probe,
  begins.length,
  ground?.slope,
  actions?.names,
  reached,
  terrain,
  skippedWhy,
  ballId,
]
void captured.doc.bodies.length

// a world in a worker: typed commands, poses and events
async function inWorker(): Promise<number> {
  const ww: workerModule.WorkerWorld = await createWorkerWorld({
    scene: 'bitphys/scenes/rain',
    params: { count: 10 },
    paused: true,
  })
  const id = await ww.call<number>('spawnCircle', { x: 0, y: -5, radius: 0.3 })
  ww.onStep((s: workerModule.StepEvents) => void s.events.begin.count)
  ww.onError((e: workerModule.WorkerError) => void e.entity)
  await ww.step(2)
  const p: workerModule.Poses = ww.poses()
  const m: workerModule.Mirror = createMirror(ww, rope)
  void m.sync()
  const opts: workerModule.WorkerWorldOptions = { scene: 'x' }
  const host: workerModule.HostOptions = {}
  void [opts, host]
  await ww.terminate()
  return p.x[id]
}
void inWorker

// a scene's setup gets its parameters typed from their specs
const scene: Scene = defineScene({
  id: 'consumer',
  title: 'a consumer scene',
  systems: rigidBodySystems,
  params: { count: { value: 3, min: 1, integer: true }, shape: { value: 'disc', options: ['disc', 'box'] } },
  setup(w, p) {
    const n: number = p.count
    const s: string = p.shape
    for (let i = 0; i < n; i++) spawnCircle(w, { x: i, y: 0, radius: s === 'disc' ? 0.2 : 0.3 })
  },
})
void scene

// no export of any entry point, scene or type is, or holds, any
const worldIsNotAny: IsAny<PhysicsWorld['resources']> = false
const paramsAreNotAny: IsAny<PhysicsWorld['params'][string]> = false
void [worldIsNotAny, paramsAreNotAny]
export type NoAny = [
  Expect<AnyMembers<typeof bitphys>>,
  Expect<AnyMembers<typeof systemsModule>>,
  Expect<AnyMembers<typeof workerModule>>,
  Expect<AnyMembers<typeof joints>>,
  Expect<AnyMembers<typeof bounds>>,
  Expect<AnyMembers<typeof headless>>,
  Expect<AnyMembers<typeof scenes>>,
  Expect<AnyMembers<typeof circles>>,
  Expect<AnyMembers<typeof collisions>>,
  Expect<AnyMembers<typeof maze>>,
  Expect<AnyMembers<typeof newtonsCradle>>,
  Expect<AnyMembers<typeof pendulum>>,
  Expect<AnyMembers<typeof pendulumRigid>>,
  Expect<AnyMembers<typeof platformer>>,
  Expect<AnyMembers<typeof pyramid>>,
  Expect<AnyMembers<typeof rain>>,
  Expect<AnyMembers<typeof ropeScene>>,
  Expect<AnyMembers<typeof ropeCrate>>,
  Expect<AnyMembers<typeof sat>>,
  Expect<AnyMembers<typeof slingshot>>,
  Expect<AnyMembers<typeof ragdolls>>,
  Expect<AnyMembers<typeof mechanisms>>,
  Expect<AnyMembers<typeof carScene>>,
  Expect<
    AnyMembers<{
      PhysicsWorld: T.PhysicsWorld
      Components: T.Components
      WorldSettings: T.WorldSettings
      StepProfile: T.StepProfile
      ProfileStage: T.ProfileStage
      WorldCounters: T.WorldCounters
      System: T.System
      SystemSpec: T.SystemSpec
      SystemState: T.SystemState
      Resources: T.Resources
      WorldWith: T.WorldWith<{ level: { score: number } }>
      RestoreContext: T.RestoreContext
      SaveContext: T.SaveContext
      Scene: T.Scene
      SceneSpec: T.SceneSpec
      ParamSpec: T.ParamSpec
      RunOptions: T.RunOptions
      ParamValue: T.ParamValue
      Params: T.Params
      ParamValues: T.ParamValues<{ n: { value: 1 } }>
      Region: T.Region
      MetricSpec: T.MetricSpec
      PlotSpec: T.PlotSpec
      DrawApi: T.DrawApi
      TouchControl: T.TouchControl
      Hooks: T.Hooks
      BodyOptions: T.BodyOptions
      PartOptions: T.PartOptions
      CompoundOptions: T.CompoundOptions
      ChainOptions: T.ChainOptions
      RopeOptions: T.RopeOptions
      RopeEnd: T.RopeEnd
      MotorOptions: T.MotorOptions
      BreakOptions: T.BreakOptions
      JointBreakList: T.JointBreakList
      Material: T.Material
      CharacterOptions: T.CharacterOptions
      QueryOptions: T.QueryOptions
      QueryShape: T.QueryShape
      Ray: T.Ray
      RayHit: T.RayHit
      ShapeCastHit: T.ShapeCastHit
      Pose: T.Pose
      ContactOf: T.ContactOf
      Ground: T.Ground
      ExplosionOptions: T.ExplosionOptions
      SceneDocument: T.SceneDocument
      DocumentBody: T.DocumentBody
      DocumentJoint: T.DocumentJoint
      DocumentEdit: T.DocumentEdit
      SkippedEntity: T.SkippedEntity
      ActionState: T.ActionState
      AccelFn: T.AccelFn<{ k: number }>
      Stepper: T.Stepper
      IntegratorScratch: T.IntegratorScratch
    }>
  >,
]
