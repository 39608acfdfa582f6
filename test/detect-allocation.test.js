// Detection allocates nothing per pair in a settled scene (issue 14): the narrow-phase kernels
// take their doubles through a pair block (src/collide/manifold.js), so no double is boxed on
// their calls. Measured in a plain Node process (test/helpers/detect-alloc-child.js; the test
// runner's transform changes how V8 compiles): the median bytes one detectContacts call adds to
// the young generation over 600 settled steps. Anything allocated per candidate pair costs at
// least 16 B (a boxed double), so the bound is a quarter of that, 4 B per pair per step. Main
// before this change read 262,104 B per step on the pyramid (~440 B per pair: ~28 boxed doubles
// in the kernels' scalar argument lists) and 140,032 B on the mixed pile; after it, 48 B and
// 768-1,648 B (what remains on the pile is outside the kernels: the sensor sweep's and the
// events' bookkeeping; the asleep pile, 0 pairs, reads 560-576 B, as on main). V8 compiles the
// same code differently from one process to the next (in about one run in three of the pyramid
// 60 bench, on main too, the box update boxes one double per body), so the least of up to three
// processes is taken: a real per-pair allocation shows in every one. Not a timed test.
import { spawnSync } from 'node:child_process'
import { fileURLToPath } from 'node:url'
import { describe, expect, it } from 'vitest'

/**
 * @param {'pyramid' | 'pile' | 'pile-sleep'} which
 * @returns {{ awake: number, contacts: number, median: number, max: number, calls: number, pairs: number }}
 */
function measureOnce(which) {
  const child = fileURLToPath(new URL('./helpers/detect-alloc-child.js', import.meta.url))
  const r = spawnSync(process.execPath, [child, which], { encoding: 'utf8', timeout: 110_000 })
  if (r.status !== 0) throw new Error(`detect-alloc-child ${which} failed: ${r.stderr}`)
  return JSON.parse(r.stdout.trim().split('\n').pop() ?? '{}')
}

/**
 * The run with the least median of up to three processes, stopping at the first under `bound`.
 * @param {'pyramid' | 'pile' | 'pile-sleep'} which @param {(m: ReturnType<typeof measureOnce>) => number} bound
 */
function measure(which, bound) {
  let best = measureOnce(which)
  for (let i = 1; i < 3 && !(best.median < bound(best)); i++) {
    const m = measureOnce(which)
    if (m.median < best.median) best = m
  }
  return best
}

describe('detection allocates nothing per pair in a settled scene', () => {
  it('pyramid base 20 (210 boxes, 590 contacts), settled 5 s, sleeping off: < 4 B per candidate pair per step', () => {
    const m = measure('pyramid', (r) => 4 * r.pairs)
    expect(m.awake).toBe(210)
    expect(m.contacts).toBeGreaterThan(500)
    expect(m.calls).toBeGreaterThan(500)
    expect(m.median).toBeLessThan(4 * m.pairs)
  }, 360_000)

  it('mixed pile (boxes, polygons, circles, capsules, compounds, a sensor), settled 15 s, sleeping off: < 4 B per candidate pair per step', () => {
    const m = measure('pile', (r) => 4 * r.pairs)
    expect(m.awake).toBe(160)
    // candidate pairs: those whose swept boxes overlap (filterPairs), 452 here
    expect(m.pairs).toBeGreaterThan(400)
    expect(m.calls).toBeGreaterThan(500)
    expect(m.median).toBeLessThan(4 * m.pairs)
  }, 360_000)

  it('the same pile with sleeping on, all asleep after 15 s: < 1 KB per step', () => {
    const m = measure('pile-sleep', () => 1024)
    expect(m.awake).toBe(0)
    expect(m.contacts).toBeGreaterThan(200)
    expect(m.median).toBeLessThan(1024)
  }, 360_000)
})
