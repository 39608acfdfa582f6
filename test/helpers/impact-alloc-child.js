// Run by test/impact-alloc.test.js in a plain Node process (the test runner's module transform
// changes how V8 compiles, see test/helpers/solver-alloc-child.js): the circles scene with
// gravity 9.8 and e = 0.5 in a 30 m box, 192 balls landed in a pile held by the exact-impact
// resolver's resting solve; what one whole step() adds to the young generation, less the
// reading's own cost.
import v8 from 'node:v8'
import { loadScene, step, stepN } from '../../src/index.js'
import circles from '../../scenes/circles.js'

/** Bytes in use in the young generation. */
function newSpaceUsed() {
  for (const s of v8.getHeapSpaceStatistics()) if (s.space_name === 'new_space') return s.space_used_size
  throw new Error('no new_space in v8.getHeapSpaceStatistics()')
}

const world = loadScene(circles, {
  params: { count: 192, width: 30, height: 10, gravity: 9.8, restitution: 0.5 },
})
// landed (6 s) and compiled
stepN(world, Number(process.argv[2] ?? 360))
/**
 * Young-generation growth across `f`, per call, over `n` calls (a collection during a call, seen
 * as negative growth, drops that call), sorted.
 * @param {() => void} f @param {number} n
 */
function growth(f, n) {
  /** @type {number[]} */
  const out = []
  for (let i = 0; i < n; i++) {
    const a = newSpaceUsed()
    f()
    const d = newSpaceUsed() - a
    if (d >= 0) out.push(d)
  }
  return out.sort((x, y) => x - y)
}
const noop = () => {}
growth(noop, 3000)
const base = growth(noop, 300)
const overhead = base[base.length >> 1]
const bytes = growth(() => step(world), Number(process.argv[3] ?? 300)).map((d) => d - overhead)
console.log(
  JSON.stringify({
    contacts: world.contacts.awakeCount,
    median: bytes[bytes.length >> 1],
    steps: bytes.length,
  }),
)
