/**
 * Smoke test of the bench harness: every bench module runs in a tiny configuration (a few steps,
 * tiny scenes, peers included) into a temporary folder, the report turns the results into
 * summary, headline and SVG files, and each peer adapter builds the shared scene description and
 * sees gravity as 9.81 m/s². No timing is asserted: the machines are shared and noisy.
 */
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs'
import os from 'node:os'
import { join } from 'node:path'
import { afterAll, describe, expect, it } from 'vitest'
import { ENGINES, initEngines } from '../bench/peers/index.js'
import { equalTimeRatio, pairedRatio, report } from '../bench/report.js'
import { parseArgs, QUICK_DIR } from '../bench/run.js'
import { run as runScaling } from '../bench/scaling.js'
import { run as runSkip } from '../bench/skip.js'
import { chainTopEigenvalue, ropeLimits, run as runStability } from '../bench/stability.js'
import { run as runThroughput } from '../bench/throughput.js'
import { provenanceProblems, updateReadme } from '../bench/update-readme.js'
import { run as runWorkPrecision } from '../bench/work-precision.js'
import { RESULTS_DIR, spread } from '../bench/lib/harness.js'

const dir = mkdtempSync(join(os.tmpdir(), 'bitphys-bench-smoke-'))
afterAll(() => rmSync(dir, { recursive: true, force: true }))
const tiny = { tiny: true, outDir: dir }

describe('bench peers', () => {
  it('every adapter free-falls at 9.81 m/s² (1 s at dt 1/60 lands within the semi-implicit/substep bracket)', async () => {
    await initEngines()
    const desc = {
      name: 'fall',
      bodies: [
        {
          shape: /** @type {const} */ ('circle'),
          x: 0,
          y: 0,
          r: 0.5,
          density: 1,
          friction: 0,
          restitution: 0,
        },
      ],
      joints: [],
      gravity: { x: 0, y: 9.81 },
      quality: () => ({}),
    }
    for (const eng of ENGINES) {
      const b = eng.build(desc)
      for (let i = 0; i < 60; i++) b.step()
      const s = new Float64Array(6)
      b.read(s)
      b.dispose()
      // exact ½gt² = 4.905; explicit-velocity-first steppers land at ½g·t·(t + h) for h = dt or dt/substeps
      expect(s[1], eng.name).toBeGreaterThan(4.9)
      expect(s[1], eng.name).toBeLessThan(4.99)
      expect(s[4], eng.name).toBeCloseTo(9.81, 3) // Rapier stores float32
    }
  })
})

describe('bench modules (tiny)', () => {
  it('throughput runs every scene on every engine, engines in separate processes, with both windows and a finite quality figure', async () => {
    const r = await runThroughput(tiny)
    expect(r.scenes.length).toBe(4)
    const pids = new Set()
    for (const s of r.scenes) {
      expect(s.results.map((/** @type {any} */ x) => x.engine)).toEqual(ENGINES.map((e) => e.name))
      for (const x of s.results) {
        pids.add(x.pid)
        expect(x.msPerStep.values.length).toBeGreaterThanOrEqual(1)
        expect(x.medianStep.values.length).toBe(x.msPerStep.values.length)
        expect(x.settled.values.length).toBe(x.msPerStep.values.length)
        expect(x.settledMedian.values.length).toBe(x.msPerStep.values.length)
        expect(x.settledSteps).toBe(s.steps / 2)
        for (const v of Object.values(x.quality))
          expect(Number.isFinite(v), `${s.scene} ${x.engine}`).toBe(true)
        expect(x.quality.nan ?? 0).toBe(0)
      }
    }
    // engines never share a process, and none runs in this test's process (tiny mode batches one
    // engine's scenes in one child; full and quick runs give every engine × scene its own)
    expect(pids.size).toBe(ENGINES.length)
    expect(pids.has(process.pid)).toBe(false)
    for (const s of r.scenes)
      expect(new Set(s.results.map((/** @type {any} */ x) => x.pid)).size).toBe(ENGINES.length)
    // the order check times the first scene again with the engines reversed
    expect(r.orderCheck.reversedOrder).toEqual([...ENGINES].map((e) => e.name).reverse())
    expect(r.orderCheck.rows.map((/** @type {any} */ x) => x.engine)).toEqual(ENGINES.map((e) => e.name))
    expect(existsSync(join(dir, 'throughput.json'))).toBe(true)
  })

  it('work-precision produces every diagram with one series per integrator or engine', async () => {
    const r = await runWorkPrecision(tiny)
    for (const id of ['pendulum60', 'pendulum150', 'spring', 'rope', 'kepler'])
      expect(r.diagrams[id].map((/** @type {any} */ s) => s.name)).toEqual([
        'euler',
        'semi-implicit',
        'verlet',
        'rk4',
      ])
    expect(r.diagrams.rigidPendulum.map((/** @type {any} */ s) => s.name)).toEqual(ENGINES.map((e) => e.name))
    // every engine on the same sub-step sweep (tiny mode: k = 1 only)
    for (const s of r.diagrams.rigidPendulum)
      expect(
        s.points.map((/** @type {any} */ p) => p.param),
        s.name,
      ).toEqual([1])
    // the exact solution and the integrators agree to first order over a fraction of a period
    const rk4 = r.diagrams.pendulum60.find((/** @type {any} */ s) => s.name === 'rk4')
    expect(rk4.points[0].errors.maxAngleError).toBeLessThan(1e-6)
  })

  it('stability and skip run', async () => {
    const s = await runStability(tiny)
    expect(s.springLimits.length).toBe(4)
    expect(s.deepOverlap.nan).toBe(false)
    const k = await runSkip(tiny)
    expect(k.profile.length).toBeGreaterThan(0)
    expect(k.sleeping.runs.length).toBe(2)
  })

  it('scaling runs the disc pile series and the asleep cases, with per-engine rows and the moving count', async () => {
    const r = await runScaling(tiny)
    expect(r.series.length).toBeGreaterThan(0)
    for (const s of [...r.series, ...r.asleep]) {
      expect(s.results.map((/** @type {any} */ x) => x.engine)).toEqual(['bitphys', 'rapier2d-simd-compat'])
      for (const x of s.results) expect(x.medianStep.median).toBeGreaterThan(0)
    }
    // the asleep cases count the bodies still moving (a 3-step tiny run: the pyramid is not asleep yet)
    for (const x of r.asleep[0].results) expect(Number.isInteger(x.quality.moving)).toBe(true)
    expect(r.series[0].results[0].quality.escaped).toBe(0)
    // --sizes re-measures one size and keeps the rest of the last run (here: the asleep cases)
    const again = await runScaling({ ...tiny, sizes: [50] })
    expect(again.series.map((/** @type {any} */ s) => s.dynamicBodies)).toEqual([50, 100])
    expect(again.asleep.length).toBe(r.asleep.length)
    expect(again.remeasured.sizes).toEqual([50])
  })

  it("chainTopEigenvalue is the largest eigenvalue of a fixed–free chain's stiffness matrix (power iteration)", () => {
    for (const n of [1, 2, 5, 20]) {
      // K = tridiag(−1, 2, −1) with K[n−1][n−1] = 1; its eigenvalues lie in (0, 4), so power
      // iteration on 4·I − K converges to 4 − λ_min; on K itself (positive definite) to λ_max
      let v = Array.from({ length: n }, (_, i) => (i % 2 === 0 ? 1 : -1) * (1 + i / n))
      let lambda = 0
      for (let it = 0; it < 20000; it++) {
        const u = v.map(
          (x, i) => (i === n - 1 ? 1 : 2) * x - (i > 0 ? v[i - 1] : 0) - (i < n - 1 ? v[i + 1] : 0),
        )
        const norm = Math.hypot(...u)
        lambda = u.reduce((acc, x, i) => acc + x * v[i], 0) / v.reduce((acc, x) => acc + x * x, 0)
        v = u.map((x) => x / norm)
      }
      expect(Math.abs(chainTopEigenvalue(n) - lambda)).toBeLessThan(1e-9)
    }
    expect(chainTopEigenvalue(2)).toBeCloseTo((3 + Math.sqrt(5)) / 2, 12)
  })

  it('the hanging rope goes unstable where linear theory says, per integrator (20 s runs)', () => {
    const rows = ropeLimits({ quick: true })
    const by = Object.fromEntries(rows.map((r) => [r.integrator, r]))
    // explicit Euler grows at every k; symplectic Euler and Verlet stop at ω_max·h = 2
    // (362.1 N/m); RK4 at 2√2 (724.2 N/m), seen up to a few % late in a finite run
    expect(Number.isNaN(by.euler.kMax)).toBe(true)
    for (const name of ['semi-implicit', 'verlet']) {
      expect(by[name].kTheory).toBeCloseTo(362.12, 1)
      expect(Math.abs(by[name].kMax / by[name].kTheory - 1)).toBeLessThan(0.01)
    }
    expect(by.rk4.kMax / by.rk4.kTheory).toBeGreaterThan(0.99)
    expect(by.rk4.kMax / by.rk4.kTheory).toBeLessThan(1.1)
    for (const r of rows) expect(r.pass).toBe(true)
  })

  it('the report writes summary, headline and SVG plots; update-readme fills only between the markers', () => {
    const r = report({ dir })
    expect(r.plots.length).toBeGreaterThan(5)
    for (const p of r.plots)
      expect(readFileSync(join(dir, p), 'utf8')).toMatch(/^<svg xmlns="http:\/\/www.w3.org\/2000\/svg"/)
    expect(r.summary).toContain('## Throughput vs peer engines')
    expect(r.summary).toContain('## Speed at scale')
    expect(r.plots).toContain('scaling.svg')
    const readme = join(dir, 'README.md')
    writeFileSync(readme, '# x\n\n<!-- bench:start -->\nold\n<!-- bench:end -->\n\nafter\n')
    const headline = join(dir, 'headline.md')
    /** @type {string[]} */
    const lines = []
    const log = (/** @type {string} */ line) => lines.push(line)
    // tiny results are not publishable: refused with the reason
    expect(() => updateReadme({ readme, headline, log })).toThrow(/refusing.*tiny run, not a full one/)
    expect(readFileSync(readme, 'utf8')).toContain('old')
    expect(updateReadme({ readme, headline, requireClean: false, log })).toBe(true)
    expect(lines).toEqual(['update-readme: README.md benchmark section rewritten'])
    const text = readFileSync(readme, 'utf8')
    expect(text).not.toContain('old')
    expect(text.endsWith('<!-- bench:end -->\n\nafter\n')).toBe(true)
    writeFileSync(readme, '# no markers\n')
    expect(updateReadme({ readme, headline, requireClean: false, log })).toBe(false)
    expect(lines[1]).toMatch(
      /has no <!-- bench:start --> … <!-- bench:end --> markers yet; section not written/,
    )
  })

  it('provenance: a full run from a clean tree is publishable, a dirty or quick one is not', () => {
    const p = mkdtempSync(join(os.tmpdir(), 'bitphys-bench-prov-'))
    try {
      /** @param {boolean} dirty @param {string} mode */
      const write = (dirty, mode) =>
        writeFileSync(
          join(p, 'throughput.json'),
          JSON.stringify({ machine: { commit: 'a'.repeat(40), dirty }, bench: 'throughput', mode }),
        )
      write(false, 'full')
      expect(provenanceProblems(p, { checkTree: false })).toEqual([])
      write(true, 'full')
      expect(provenanceProblems(p, { checkTree: false }).join()).toMatch(/throughput.json .*uncommitted/)
      write(false, 'quick')
      expect(provenanceProblems(p, { checkTree: false }).join()).toMatch(/quick run/)
    } finally {
      rmSync(p, { recursive: true, force: true })
    }
  })

  it('the summary names every part with its commit and tree state', () => {
    const r = report({ dir })
    for (const part of ['throughput', 'work-precision', 'stability', 'skip'])
      expect(r.headline).toMatch(
        new RegExp(`${part} tiny commit [0-9a-f]{7} \\((clean tree|\\*\\*dirty tree)`),
      )
  })
})

describe('bench helpers', () => {
  it('spread gives median, quartiles and range', () => {
    const s = spread([5, 1, 3, 2, 4])
    expect([s.median, s.min, s.max, s.q1, s.q3]).toEqual([3, 1, 5, 2, 4])
  })

  it('equalTimeRatio compares errors at equal run time', () => {
    const slow = [{ msPerSimSecond: 10, errors: { e: 0.1 } }]
    const fast = [
      { msPerSimSecond: 1, errors: { e: 1e-3 } },
      { msPerSimSecond: 100, errors: { e: 1e-7 } },
    ]
    // at t = 10, log-log interpolation between (1, 1e-3) and (100, 1e-7) gives 1e-5
    expect(equalTimeRatio(slow, fast, 'e')).toBeCloseTo(1e4, 6)
  })

  it('a quick run writes outside the committed results by default', () => {
    expect(QUICK_DIR).not.toBe(RESULTS_DIR)
    expect(QUICK_DIR.startsWith(os.tmpdir())).toBe(true)
  })

  it('pairedRatio takes the median of same-round ratios, so a machine slowing between rounds cancels', () => {
    // the host runs at 1×, 2× and 3× slowness in rounds 0, 1, 2; A is 0.8× B's time in every round
    const a = {
      rounds: [0, 1, 2].map((round) => ({
        round,
        all: 0.8 * (round + 1),
        settled: 1.6 * (round + 1),
        settledMedian: 1,
      })),
    }
    const b = {
      rounds: [2, 0, 1].map((round) => ({
        round,
        all: round + 1,
        settled: 2 * (round + 1),
        settledMedian: 1,
      })),
    }
    expect(pairedRatio(a, b, 'all')).toBeCloseTo(0.8, 12)
    expect(pairedRatio(a, b, 'settled')).toBeCloseTo(0.8, 12)
    // an engine with fewer rounds (a slow peer cut to fit the budget) pairs only the rounds both ran
    const c = { rounds: [{ round: 1, all: 5, settled: 5, settledMedian: 5 }] }
    expect(pairedRatio(c, b, 'all')).toBeCloseTo(2.5, 12)
    // results from before the rounds: the ratio of the medians
    const old = { medianStep: { median: 3 }, settled: { median: 4 }, settledMedian: { median: 5 } }
    const ref = { medianStep: { median: 2 }, settled: { median: 2 }, settledMedian: { median: 2 } }
    expect(pairedRatio(old, ref, 'all')).toBe(1.5)
    expect(pairedRatio(old, ref, 'settledMedian')).toBe(2.5)
  })

  it('parseArgs accepts --quick and --only, rejects the rest', () => {
    expect(parseArgs(['--quick', '--only', 'throughput'])).toEqual({ quick: true, only: ['throughput'] })
    expect(() => parseArgs(['--fast'])).toThrow(/unknown argument/)
    expect(() => parseArgs(['--only', 'nope'])).toThrow(/unknown module/)
    expect(parseArgs(['--only', 'scaling', '--sizes', '1000,2000'])).toEqual({
      quick: false,
      only: ['scaling'],
      sizes: [1000, 2000],
    })
    expect(() => parseArgs(['--sizes', '1000,x'])).toThrow(/--sizes needs disc counts/)
  })
})
