/**
 * `npm run bench` — every benchmark, then the plots, the summary and the README section.
 *
 *   npm run bench                     full run (tens of minutes on 2 cores) into bench/results,
 *                                     then the README section (refused unless every result
 *                                     file and the working tree are clean; bench/update-readme.js)
 *   npm run bench -- --quick          the few-minute subset, into QUICK_DIR (a temporary folder):
 *                                     it never overwrites the committed full results or the README
 *   npm run bench -- --only throughput   one module: throughput | work-precision | stability | skip | report
 *   npm run bench -- --out /tmp/b     write somewhere else (the README is only rewritten from
 *                                     bench/results)
 *   npm run bench -- --only scaling --sizes 1000,2000
 *                                     re-measure only those sizes of the scaling series, kept
 *                                     beside the other sizes of the last scaling.json (a size the
 *                                     first run timed while something else held a core)
 *
 * Results go to bench/results/*.json, summary.md, headline.md and *.svg. Node is restarted with
 * --expose-gc (if it was not given) so garbage is collected between timed runs; every timed engine
 * × scene runs in a child process of its own (bench/lib/child.js).
 */
import { spawnSync } from 'node:child_process'
import os from 'node:os'
import { join } from 'node:path'
import { fileURLToPath } from 'node:url'
import { ensureBenchDeps } from './deps.js'

/** Where `--quick` writes unless `--out` says otherwise (quick figures are not the published ones). */
export const QUICK_DIR = join(os.tmpdir(), 'bitphys-bench-quick')

/** Bench modules in the order they run (cheap and most important first). */
export const MODULES = Object.freeze({
  throughput: () => import('./throughput.js'),
  'work-precision': () => import('./work-precision.js'),
  stability: () => import('./stability.js'),
  skip: () => import('./skip.js'),
  scaling: () => import('./scaling.js'),
})

/**
 * @param {string[]} argv
 * @returns {{ quick: boolean, only: string[], out?: string, sizes?: number[] }}
 */
export function parseArgs(argv) {
  const only = []
  let quick = false
  /** @type {number[] | undefined} */
  let sizes
  /** @type {string | undefined} */
  let out
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i]
    if (a === '--quick') quick = true
    else if (a === '--only') {
      const v = argv[++i]
      if (!v) throw new Error('bench: --only needs a name')
      only.push(...v.split(','))
    } else if (a.startsWith('--only=')) only.push(...a.slice(7).split(','))
    else if (a === '--sizes') {
      const v = argv[++i] ?? ''
      sizes = v.split(',').map(Number)
      if (!v || sizes.some((n) => !Number.isInteger(n) || n < 1))
        throw new Error(`bench: --sizes needs disc counts like 1000,2000, got '${v}'`)
    } else if (a === '--out') {
      out = argv[++i]
      if (!out) throw new Error('bench: --out needs a folder')
    } else
      throw new Error(
        `bench: unknown argument '${a}'; use --quick and/or --only <${[...Object.keys(MODULES), 'report'].join('|')}>`,
      )
  }
  for (const n of only) {
    if (n !== 'report' && !(n in MODULES))
      throw new Error(
        `bench: unknown module '${n}'; choose from ${[...Object.keys(MODULES), 'report'].join(', ')}`,
      )
  }
  return { quick, only, ...(out === undefined ? {} : { out }), ...(sizes === undefined ? {} : { sizes }) }
}

async function main() {
  if (typeof (/** @type {any} */ (globalThis).gc) !== 'function' && !process.env.BITPHYS_BENCH_CHILD) {
    const r = spawnSync(
      process.execPath,
      ['--expose-gc', fileURLToPath(import.meta.url), ...process.argv.slice(2)],
      {
        stdio: 'inherit',
        env: { ...process.env, BITPHYS_BENCH_CHILD: '1' },
      },
    )
    process.exit(r.status ?? 1)
  }
  const args = parseArgs(process.argv.slice(2))
  // the peer engines and the chart library are the bench's own dependencies (bench/deps.js);
  // loaded only after they are installed
  ensureBenchDeps()
  const { report } = await import('./report.js')
  const { updateReadme } = await import('./update-readme.js')
  const { quick, only } = args
  const out = args.out ?? (quick ? QUICK_DIR : undefined)
  const names = only.length ? only.filter((n) => n !== 'report') : Object.keys(MODULES)
  const t0 = performance.now()
  for (const name of names) {
    console.log(`bench: ${name}${quick ? ' (quick)' : ''}`)
    const mod = await MODULES[/** @type {keyof typeof MODULES} */ (name)]()
    await mod.run({ quick, outDir: out, sizes: args.sizes })
    console.log(`bench: ${name} done at ${((performance.now() - t0) / 1000).toFixed(0)} s`)
  }
  const r = report(out ? { dir: out } : {})
  console.log(
    `bench: wrote summary.md, headline.md and ${r.plots.length} plots to ${out ?? 'bench/results/'}`,
  )
  if (!out) {
    try {
      updateReadme()
    } catch (err) {
      console.error(/** @type {Error} */ (err).message)
      process.exitCode = 1
    }
  }
}

if (import.meta.url === `file://${process.argv[1]}`) {
  main().catch((err) => {
    console.error(err)
    process.exit(1)
  })
}
