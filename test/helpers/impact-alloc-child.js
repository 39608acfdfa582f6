// Run by test/impact-alloc.test.js in a plain Node process (the test runner's module transform
// changes how V8 compiles, see test/helpers/solver-alloc-child.js): the circles scene with
// gravity 9.8 and e = 0.5 in a 30 m box, 192 balls landed in a pile held by the exact-impact
// resolver's resting solve; what one whole step() adds to the young generation, less the
// reading's own cost.
import { loadScene, step, stepN } from '../../src/index.js'
import circles from '../../scenes/circles.js'
import { growth } from './young-growth.js'

const world = loadScene(circles, {
  params: { count: 192, width: 30, height: 10, gravity: 9.8, restitution: 0.5 },
})
// landed (6 s) and compiled
stepN(world, Number(process.argv[2] ?? 360))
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
