// Run by test/step-allocation.test.js in a plain Node process (the test runner's module transform
// changes how V8 compiles, see test/helpers/solver-alloc-child.js). Steps a settled scene and
// reads V8's young generation (where short-lived objects go) around every whole step(): what the
// step allocated, less the reading's own cost.
import { loadScene, step, stepN } from '../../src/index.js'
import circles from '../../scenes/circles.js'
import pyramid from '../../scenes/pyramid.js'
import { spawnJointNet } from './joint-net.js'
import { rigidWorld } from './rigid.js'
import { growth, newSpaceUsed } from './young-growth.js'

// argv[3]: 'pyramid' (210 boxes resting), 'net' (a 30 × 30 net of discs on 1,740 revolute joints)
// or 'circles' (the gallery's circles scene as it loads: discs bouncing off each other and the
// screen edges, resolved by the exact impact resolver)
const mode = process.argv[3]
const world =
  mode === 'net'
    ? rigidWorld({ enableSleep: false })
    : mode === 'circles'
      ? loadScene(circles)
      : loadScene(pyramid, { params: { base: 20 }, settings: { enableSleep: false } })
if (mode === 'net') spawnJointNet(world, 30)
// long enough for V8 to have compiled every function a step calls (the ones called once a step
// are compiled last: until then their doubles are boxed by the interpreter)
stepN(world, Number(process.argv[2] ?? 3000))
// the reading's own cost: the same readings around a call that does nothing, warmed up alike
const noop = () => {}
growth(noop, 3000)
const base = growth(noop, 600)
const overhead = base[base.length >> 1]
const bytes = growth(() => step(world), 600).map((d) => d - overhead)
// and the whole growth across 600 more steps read only twice (so the readings' own cost, about
// 1.4 KB a reading and not the same every time, is spread over the steps): the mean a step;
// null when a collection ran in between (the young generation shrank)
const before = newSpaceUsed()
stepN(world, 600)
const grown = newSpaceUsed() - before
console.log(
  JSON.stringify({
    awake: world.q.awake.dense.length,
    contacts: /** @type {any} */ (world.contacts).count,
    median: bytes[bytes.length >> 1],
    steps: bytes.length,
    overhead,
    mean: grown >= 0 ? grown / 600 : null,
  }),
)
