/**
 * Query throughput, headless: settle the rain scene, then time seeded random raycasts across
 * the box (closest hit) and the tree rebuild the first query after a step pays. Not part of
 * `npm run bench` and not a test (timings belong to no test): run it by hand,
 *   node bench/raycast.js [count=1000] [seconds=10] [rays=20000]
 */
import { createRng, raycast, refreshQueries } from '../src/index.js'
import { loadScene } from '../src/scene.js'
import { step } from '../src/loop.js'
import rain from '../scenes/rain.js'

const count = Number(process.argv[2] ?? 1000)
const seconds = Number(process.argv[3] ?? 10)
const rays = Number(process.argv[4] ?? 20000)
const world = loadScene(rain, { params: { count } })
for (let i = 0; i < Math.round(seconds / world.settings.dt); i++) step(world)
const rng = createRng(7)
const hit = { entity: 0, shape: 0, x: 0, y: 0, nx: 0, ny: 0, fraction: 0 }
// rays from random points of the lower box towards random directions, 10 m long
const ray = { x: 0, y: 0, dx: 0, dy: 0 }
/** @param {number} n */
function cast(n) {
  let hits = 0
  for (let i = 0; i < n; i++) {
    ray.x = rng.range(0, 40)
    ray.y = rng.range(-20, 0)
    const a = rng.range(0, 2 * Math.PI)
    ray.dx = 10 * Math.cos(a)
    ray.dy = 10 * Math.sin(a)
    if (raycast(world, ray, hit)) hits++
  }
  return hits
}
cast(2000) // warm up (and build the tree)
const t0 = performance.now()
const hits = cast(rays)
const ms = performance.now() - t0
let build = Infinity
for (let i = 0; i < 20; i++) {
  refreshQueries(world)
  const t1 = performance.now()
  raycast(world, { x: 20, y: -1, dx: 0, dy: 1 })
  build = Math.min(build, performance.now() - t1)
}
console.log(
  `rain ${count} after ${seconds} s (${world.q.colliders.dense.length} colliders, ${world.q.sleeping.dense.length} asleep): ` +
    `${(rays / ms).toFixed(0)} raycasts/ms (${hits} of ${rays} hit), tree rebuild + 1 ray ${build.toFixed(3)} ms`,
)
