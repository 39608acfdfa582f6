// Steady state allocates nothing per body (issue 14): the solver stages of a settled scene are
// called on their own, many times, and V8's young generation (where short-lived objects go) is
// read around them. Anything allocated per body, contact or joint (a sort comparator boxing its
// doubles, a tuple per constraint, a subarray per pass) costs at least 16 bytes each (a boxed
// double, the smallest heap object), so the bound is a quarter of that: 4 B per body (joint)
// per call. What is left is a few hundred bytes to ~2 KB a call in some runs, whatever the
// scene's size: the JIT's (frames that box their doubles while a function changes tier), not the
// solver's. Main before issue 14 read 117 B per body per call (the support pass's sort). Not a
// timed test.
// Run by test/solver-allocation.test.js in a plain Node process (node --expose-gc is not
// needed): under the test runner's module transform V8 compiled the contact solve differently in
// some runs (one boxed double per manifold per call), which is not how a game runs the engine.
import { loadScene, stepN } from '../../src/index.js'
import { spawnJointNet } from './joint-net.js'
import pyramid from '../../scenes/pyramid.js'
import { rigidWorld } from './rigid.js'
import { newSpaceUsed } from './young-growth.js'

/**
 * Bytes allocated per call of each solver task (not detection), the least of five rounds of
 * `calls` calls.
 * @param {import('../../src/world.js').PhysicsWorld} world @param {number} calls
 * @returns {Record<string, number>}
 */
function solverBytesPerCall(world, calls) {
  const { dt, substeps } = world.settings
  /** @type {Record<string, number>} */
  const out = {}
  for (const seg of /** @type {import('../../src/pipeline.js').Pipeline} */ (world.pipeline).schedule) {
    for (const task of seg.tasks) {
      if (task.name === 'detectContacts') continue
      const h = seg.substep ? dt / substeps : dt
      for (let i = 0; i < 1000; i++) task.fn(world, h) // let the JIT settle on this call site
      // in chunks of 20 calls: a chunk during which a collection ran (the young generation
      // shrank) is dropped, so even a stage that allocates a lot is measured. Three rounds, the
      // least kept: a round may catch the JIT moving the function between tiers (unoptimised
      // frames box their doubles once), which is not the steady state
      let least = Number.POSITIVE_INFINITY
      // a round in which V8 re-tiers the function (baseline code boxes doubles) allocates; a real
      // per-body allocation shows in every round
      for (let round = 0; round < 5; round++) {
        let bytes = 0
        let measured = 0
        for (let chunk = 0; chunk < calls / 10 && measured < calls; chunk++) {
          const a = newSpaceUsed()
          for (let i = 0; i < 20; i++) task.fn(world, h)
          const d = newSpaceUsed() - a
          if (d < 0) continue
          bytes += d
          measured += 20
        }
        if (measured > 0) least = Math.min(least, bytes / measured)
      }
      out[task.name] = least
    }
  }
  return out
}

const which = process.argv[2]
if (which === 'pyramid') {
  const world = loadScene(pyramid, { params: { base: 20 }, settings: { enableSleep: false } })
  stepN(world, 300)
  console.log(JSON.stringify({ count: world.q.awake.dense.length, bytes: solverBytesPerCall(world, 2000) }))
} else {
  const world = rigidWorld({ enableSleep: false })
  spawnJointNet(world, 30)
  stepN(world, 300)
  console.log(JSON.stringify({ count: world.q.joints.dense.length, bytes: solverBytesPerCall(world, 1000) }))
}
