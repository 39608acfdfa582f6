/**
 * The benchmark's own dependencies: the peer engines it compares (matter-js, planck, p2-es,
 * Rapier) and its chart library (Observable Plot on linkedom) live in bench/package.json with
 * their own lockfile, so `npm ci` of the library never fetches them. Whatever needs them installs
 * them on demand from bench/package-lock.json:
 *
 *   node bench/deps.js      install them when bench/node_modules is missing or does not match the lock
 *
 * `npm run bench`, `npm run typecheck` (tsc checks the bench too) and the headless Vitest suite
 * (test/bench-deps-setup.js, for test/bench-smoke.test.js) call it; once installed it does nothing.
 */
import { spawnSync } from 'node:child_process'
import { existsSync, readFileSync } from 'node:fs'
import { dirname, join } from 'node:path'
import { fileURLToPath } from 'node:url'

export const BENCH_DIR = dirname(fileURLToPath(import.meta.url))

/**
 * Names of the locked top-level packages whose installed version differs from the lock (or that
 * are missing); empty when bench/node_modules matches bench/package-lock.json.
 * @returns {string[]}
 */
export function staleBenchDeps() {
  const lock = JSON.parse(readFileSync(join(BENCH_DIR, 'package-lock.json'), 'utf8'))
  const wanted = Object.keys(lock.packages?.['']?.dependencies ?? {})
  return wanted.filter((name) => {
    const pj = join(BENCH_DIR, 'node_modules', name, 'package.json')
    if (!existsSync(pj)) return true
    const locked = lock.packages[`node_modules/${name}`]?.version
    return JSON.parse(readFileSync(pj, 'utf8')).version !== locked
  })
}

/**
 * Install the bench dependencies (`npm ci` in bench/) unless they already match the lock.
 * @param {{ log?: (line: string) => void }} [o]
 * @returns {boolean} whether an install ran
 */
export function ensureBenchDeps(o = {}) {
  const stale = staleBenchDeps()
  if (stale.length === 0) return false
  const log = o.log ?? console.error
  log(`bench/deps: installing the benchmark's dependencies into bench/node_modules (${stale.join(', ')})`)
  const npm = process.platform === 'win32' ? 'npm.cmd' : 'npm'
  const t0 = performance.now()
  const r = spawnSync(npm, ['ci', '--no-audit', '--no-fund'], { cwd: BENCH_DIR, stdio: 'inherit' })
  if (r.status !== 0)
    throw new Error(`bench/deps: npm ci in ${BENCH_DIR} failed with exit code ${r.status ?? r.signal}`)
  const still = staleBenchDeps()
  if (still.length) throw new Error(`bench/deps: still missing after npm ci: ${still.join(', ')}`)
  log(`bench/deps: installed in ${((performance.now() - t0) / 1000).toFixed(1)} s`)
  return true
}

if (import.meta.url === `file://${process.argv[1]}`) {
  try {
    ensureBenchDeps()
  } catch (err) {
    console.error(/** @type {Error} */ (err).message)
    process.exit(1)
  }
}
