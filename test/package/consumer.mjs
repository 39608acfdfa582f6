// A JavaScript consumer of the packed tarball: every export path but the render one resolves,
// a world built from the public API steps, a bundled scene runs headless.
import assert from 'node:assert/strict'
import { attachPipeline, createPhysicsWorld, spawnBox, spawnCircle, step } from 'bitphys'
import { spawnScreenBounds } from 'bitphys/bounds'
import { runScene } from 'bitphys/headless'
import { spawnDistanceJoint } from 'bitphys/joints'
import { getScene, sceneIds } from 'bitphys/scenes'
import pyramid from 'bitphys/scenes/pyramid'
import { rigidBodySystems } from 'bitphys/systems'

const world = createPhysicsWorld({ dt: 1 / 60, substeps: 4 })
attachPipeline(world, rigidBodySystems)
spawnBox(world, { x: 0, y: 0.5, width: 10, height: 1, type: 'static' })
const ball = spawnCircle(world, { x: 0, y: -5, radius: 0.5 })
for (let i = 0; i < 120; i++) step(world)
const y = world.components.Position.y[ball]
// dropped from y = -5 onto the ground's top face at y = 0: at rest on it after 2 s (+y is down)
assert.ok(Math.abs(y + 0.5) < 0.05, `ball should rest on the ground at y = -0.5, got ${y}`)
assert.equal(typeof spawnScreenBounds, 'function')
assert.equal(typeof spawnDistanceJoint, 'function')

assert.ok(sceneIds().includes('pyramid'))
assert.equal(await getScene('pyramid'), pyramid)
const run = runScene(pyramid, { steps: 10 })
assert.equal(run.steps, 10)

// a world in a worker (worker_threads) from the tarball's own worker module, stepping a bundled scene
const { createWorkerWorld } = await import('bitphys/worker')
const ww = await createWorkerWorld({ scene: import.meta.resolve('bitphys/scenes/pyramid'), paused: true })
assert.equal(await ww.step(5), 5)
assert.ok(ww.poses().n > 0)
await ww.terminate()

// the render entry point needs the optional peer pixi.js, which this consumer did not install
await assert.rejects(import('bitphys/render'), /pixi\.js/)
console.log('consumer.mjs: ok')
