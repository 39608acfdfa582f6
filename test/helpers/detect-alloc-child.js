// Run by test/detect-allocation.test.js in a plain Node process (the test runner's module
// transform changes how V8 compiles, see test/helpers/solver-alloc-child.js). Steps a settled
// scene and reads V8's young generation (where short-lived objects go) around every
// detectContacts call: what the call allocated, less the reading's own cost.
import { loadScene, stepN } from '../../src/index.js'
import pyramid from '../../scenes/pyramid.js'
import { mixedPile } from './mixed-pile.js'
import { newSpaceUsed } from './young-growth.js'

/**
 * Median bytes allocated per detectContacts call over `steps` ordinary steps (a call during
 * which a collection ran, so that the young generation shrank, is dropped).
 * @param {import('../../src/world.js').PhysicsWorld} world @param {number} steps
 * @returns {{ median: number, max: number, calls: number, overhead: number, pairs: number }}
 */
function detectBytesPerStep(world, steps) {
  const schedule = /** @type {import('../../src/pipeline.js').Pipeline} */ (world.pipeline).schedule
  const task = schedule.flatMap((s) => s.tasks).find((t) => t.name === 'detectContacts')
  if (!task) throw new Error('detect-alloc-child: no detectContacts task')
  /** @type {number[]} */
  const bytes = []
  const fn = task.fn
  /** @type {(w: any, h: number) => void} */
  let inner = fn
  task.fn = (w, h) => {
    const a = newSpaceUsed()
    inner(w, h)
    const d = newSpaceUsed() - a
    if (d >= 0) bytes.push(d)
  }
  stepN(world, steps)
  // the reading's own cost: the same wrapper around a call that allocates nothing, warmed up
  // like the real one, its least reading (a reading that caught a tier change reads more)
  const measured = bytes.splice(0)
  inner = () => {}
  for (let i = 0; i < 3000; i++) task.fn(world, 0)
  const overhead = Math.min(...bytes)
  task.fn = fn
  for (let i = 0; i < measured.length; i++) measured[i] -= overhead
  measured.sort((x, y) => x - y)
  const bp = /** @type {any} */ (world).broadphase
  return {
    median: measured[measured.length >> 1],
    max: measured[measured.length - 1],
    calls: measured.length,
    overhead,
    pairs: bp.pairCount,
  }
}

const which = process.argv[2]
/** @type {import('../../src/world.js').PhysicsWorld} */
let world
if (which === 'pyramid') {
  world = loadScene(pyramid, { params: { base: 20 }, settings: { enableSleep: false } })
  stepN(world, 300)
} else {
  world = mixedPile(which === 'pile-sleep')
  stepN(world, 900)
}
const awake = world.q.awake.dense.length
console.log(
  JSON.stringify({
    awake,
    contacts: /** @type {any} */ (world.contacts).count,
    ...detectBytesPerStep(world, 600),
  }),
)
