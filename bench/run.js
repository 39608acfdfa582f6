/**
 * `npm run bench` — every benchmark, then the plots, the summary and the README section.
 *
 *   npm run bench                     full run (tens of minutes on 2 cores)
 *   npm run bench -- --quick          the < 2 minute subset
 *   npm run bench -- --only throughput   one module: throughput | work-precision | stability | skip | report
 *   npm run bench -- --quick --out /tmp/b  write somewhere else (keeps the committed full results;
 *                                          the README is only rewritten from bench/results)
 *
 * Results go to bench/results/*.json, summary.md, headline.md and *.svg. Node is restarted with
 * --expose-gc (if it was not given) so garbage is collected between timed runs.
 */
import { spawnSync } from 'node:child_process'
import { fileURLToPath } from 'node:url'
import { report } from './report.js'
import { updateReadme } from './update-readme.js'

/** Bench modules in the order they run (cheap and most important first). */
export const MODULES = Object.freeze({
  throughput: () => import('./throughput.js'),
  'work-precision': () => import('./work-precision.js'),
  stability: () => import('./stability.js'),
  skip: () => import('./skip.js'),
})

/**
 * @param {string[]} argv
 * @returns {{ quick: boolean, only: string[], out?: string }}
 */
export function parseArgs(argv) {
  const only = []
  let quick = false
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
    else if (a === '--out') {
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
  return out === undefined ? { quick, only } : { quick, only, out }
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
  const { quick, only, out } = parseArgs(process.argv.slice(2))
  const names = only.length ? only.filter((n) => n !== 'report') : Object.keys(MODULES)
  const t0 = performance.now()
  for (const name of names) {
    console.log(`bench: ${name}${quick ? ' (quick)' : ''}`)
    const mod = await MODULES[/** @type {keyof typeof MODULES} */ (name)]()
    await mod.run({ quick, outDir: out })
    console.log(`bench: ${name} done at ${((performance.now() - t0) / 1000).toFixed(0)} s`)
  }
  const r = report(out ? { dir: out } : {})
  console.log(
    `bench: wrote summary.md, headline.md and ${r.plots.length} plots to ${out ?? 'bench/results/'}`,
  )
  if (!out) updateReadme()
}

if (import.meta.url === `file://${process.argv[1]}`) {
  main().catch((err) => {
    console.error(err)
    process.exit(1)
  })
}
