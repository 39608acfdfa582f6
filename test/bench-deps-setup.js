/**
 * Vitest global setup: test/bench-smoke.test.js runs the benchmark against its peer engines,
 * which live in bench/package.json (not the library's dependencies). Install them once when they
 * are missing (bench/deps.js), so `npx vitest run` in a fresh clone needs nothing more than `npm ci`.
 */
import { ensureBenchDeps } from '../bench/deps.js'

export default function setup() {
  ensureBenchDeps()
}
