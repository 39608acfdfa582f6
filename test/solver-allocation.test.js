// Steady state allocates nothing per body (issue 14): the solver stages of a settled scene are
// called on their own, many times, and V8's young generation (where short-lived objects go) is
// read around them. Anything allocated per body, contact or joint (a sort comparator boxing its
// doubles, a tuple per constraint, a subarray per pass) costs at least 16 bytes each (a boxed
// double, the smallest heap object), so the bound is a quarter of that: 4 B per body (joint)
// per call. What is left is a few hundred bytes to ~2 KB a call in some runs, whatever the
// scene's size: the JIT's (frames that box their doubles while a function changes tier), not the
// solver's. Main before issue 14 read 117 B per body per call (the support pass's sort). Not a
// timed test.
import { spawnSync } from 'node:child_process'
import { fileURLToPath } from 'node:url'
import { describe, expect, it } from 'vitest'

/**
 * Bytes allocated per call of each solver task, measured in a plain Node process
 * (test/helpers/solver-alloc-child.js: the least of five rounds after a warm-up).
 * @param {'pyramid' | 'grid'} which
 * @returns {{ count: number, bytes: Record<string, number> }}
 */
function measure(which) {
  const child = fileURLToPath(new URL('./helpers/solver-alloc-child.js', import.meta.url))
  const r = spawnSync(process.execPath, [child, which], { encoding: 'utf8', timeout: 110_000 })
  if (r.status !== 0) throw new Error(`solver-alloc-child ${which} failed: ${r.stderr}`)
  return JSON.parse(r.stdout.trim().split('\n').pop() ?? '{}')
}

describe('the solver allocates nothing per body in a settled scene', () => {
  it('pyramid base 20 (210 boxes, ~400 manifolds), settled 5 s, sleeping off: < 4 B per body per solver call', () => {
    const { count, bytes } = measure('pyramid')
    expect(count).toBe(210)
    expect(Object.keys(bytes).length).toBeGreaterThan(8)
    for (const [name, b] of Object.entries(bytes)) expect(b / count, name).toBeLessThan(4)
  }, 120_000)

  it('a 30 × 30 grid of discs on revolute joints (1740 joints), settled 5 s: < 4 B per joint per solver call', () => {
    const { count, bytes } = measure('grid')
    expect(count).toBe(2 * 30 * 29)
    for (const [name, b] of Object.entries(bytes)) expect(b / count, name).toBeLessThan(4)
  }, 120_000)
})
