// Issue 29 item 7, allocation: a resting pile under the exact-impact resolver (systems/
// resolve-impacts.js) allocates nothing per step once compiled. Its resting solve's warm start
// handed eight doubles a pair to a call V8 did not inline, which boxes them: about 145 KB a step
// in a 192-ball pile. Measured in a plain Node process (test/helpers/impact-alloc-child.js), the
// median bytes one step() adds to the young generation, the least of up to three processes. The
// bound, 256 B, is that of the circles scene in test/step-allocation.test.js. Not a timed test.
import { spawnSync } from 'node:child_process'
import { fileURLToPath } from 'node:url'
import { describe, expect, it } from 'vitest'

/** @returns {{ contacts: number, median: number, steps: number }} */
function measureOnce() {
  const child = fileURLToPath(new URL('./helpers/impact-alloc-child.js', import.meta.url))
  const r = spawnSync(process.execPath, [child, '360', '300'], { encoding: 'utf8', timeout: 280_000 })
  if (r.status !== 0) throw new Error(`impact-alloc-child failed: ${r.stderr}`)
  return JSON.parse(r.stdout.trim().split('\n').pop() ?? '{}')
}

describe('exact impacts in a resting pile allocate nothing', () => {
  it('192 balls landed in a 30 m box (g 9.8, e 0.5): the whole step() allocates < 256 B (median of 300 steps)', () => {
    let best = measureOnce()
    for (let i = 1; i < 3 && !(best.median < 256); i++) {
      const m = measureOnce()
      if (m.median < best.median) best = m
    }
    expect(best.contacts).toBeGreaterThan(350)
    expect(best.steps).toBeGreaterThan(250)
    expect(best.median).toBeLessThan(256)
  }, 900_000)
})
