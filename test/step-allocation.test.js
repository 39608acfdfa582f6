// A settled scene's whole step allocates nothing (issue 14), once V8 has compiled the step's code:
// not only the systems' loops (test/solver-allocation.test.js, test/detect-allocation.test.js)
// but what runs once a step around them. Two things did, in every step: the schedule handed each
// task the step or substep length as a double, which V8 boxes at every call to a function it does
// not inline (16 B a call, about 50 calls: main before the change read ~730 B a step here), and
// the NaN guard's state sum came back boxed; the contact solver also rebuilt its softness through
// a call every step. Measured in a plain Node process (test/helpers/step-alloc-child.js): the
// median bytes one step() adds to the young generation over 600 steps after 3000, the least of
// up to three processes (V8 compiles the same code differently from one process to the next).
// The bound, 64 B, is four boxed doubles a step. Not a timed test.
import { spawnSync } from 'node:child_process'
import { fileURLToPath } from 'node:url'
import { describe, expect, it } from 'vitest'

/**
 * @param {string} [scene] 'pyramid' (the default), 'net' or 'circles'
 * @returns {{ awake: number, contacts: number, median: number, steps: number, overhead: number, mean: number | null }}
 */
function measureOnce(scene = 'pyramid') {
  const child = fileURLToPath(new URL('./helpers/step-alloc-child.js', import.meta.url))
  const r = spawnSync(process.execPath, [child, '3000', scene], { encoding: 'utf8', timeout: 110_000 })
  if (r.status !== 0) throw new Error(`step-alloc-child failed: ${r.stderr}`)
  return JSON.parse(r.stdout.trim().split('\n').pop() ?? '{}')
}

describe('a settled step allocates nothing', () => {
  it('pyramid base 20 (210 boxes), settled, sleeping off: the whole step() allocates < 64 B (median of 600 steps)', () => {
    let best = measureOnce()
    for (let i = 1; i < 3 && !(best.median < 64); i++) {
      const m = measureOnce()
      if (m.median < best.median) best = m
    }
    expect(best.awake).toBe(210)
    expect(best.contacts).toBeGreaterThan(500)
    expect(best.steps).toBeGreaterThan(500)
    expect(best.median).toBeLessThan(64)
  }, 120_000)

  // Joints (docs/architecture.md, "Hot loops"): V8 compiled the joint solver's step functions in
  // the middle of their first call, without feedback for the code around their loops, and in
  // some processes left them on their loops' on-stack compilation for thousands of steps. Before
  // each loop had its own function, this net read 71–73 B a step here in every process (one of
  // three still at 3.8 KB by the per-step median), after it 10–11 B. The mean over 600 steps
  // read twice, so the readings' 1.4 KB each does not enter; the least of up to six processes (on
  // 2026-12-22 this host trapped about half of them, the session's base commit included: 280 and 777 B
  // a step, and one at 4.6 KB; three tries then failed about one run in eight).
  it('a 30 × 30 net of discs on 1,740 revolute joints, 3000 steps in: the whole step() allocates < 32 B (mean of 600 steps)', () => {
    /** @type {number[]} */
    const means = []
    for (let i = 0; i < 6 && !(Math.min(...means) < 32); i++) {
      const m = measureOnce('net')
      expect(m.awake).toBe(897)
      if (m.mean !== null) means.push(m.mean)
    }
    expect(means.length).toBeGreaterThan(0)
    expect(Math.min(...means)).toBeLessThan(32)
  }, 330_000)

  // The exact impact resolver (systems/resolve-impacts.js) called its wall kernels with a dozen
  // scalar arguments each; V8 boxed every one, as the narrow phase's kernels did before they read
  // a pair block: the circles scene read 3.7 KB a step here in every process (three of three),
  // after the kernels read an impact block 72-96 B. The bound, 256 B, is sixteen boxed doubles
  // (a 40-disc scene's once-a-step code still runs partly in the interpreter).
  it('the circles scene as it loads (40 discs bouncing, exact impacts), 3000 steps in: the whole step() allocates < 256 B (median of 600 steps)', () => {
    let best = measureOnce('circles')
    for (let i = 1; i < 3 && !(best.median < 256); i++) {
      const m = measureOnce('circles')
      if (m.median < best.median) best = m
    }
    expect(best.awake).toBe(40)
    expect(best.steps).toBeGreaterThan(500)
    expect(best.median).toBeLessThan(256)
  }, 120_000)
})
