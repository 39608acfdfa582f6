import { availableParallelism } from 'node:os'
import { defineConfig } from 'vitest/config'

// Cross-origin isolation (COOP + COEP) lets the page use SharedArrayBuffer: in Worker mode the
// worker then writes poses where the main thread reads them (src/worker/), instead of a copy a step.
const ISOLATED = {
  'Cross-Origin-Opener-Policy': 'same-origin',
  'Cross-Origin-Embedder-Policy': 'require-corp',
}

/** Test files that mock modules (vi.mock): they run with a module graph of their own. */
const MOCKING_FILES = ['test/impact-work.test.js']

// One config for the gallery build and the headless Vitest suite.
export default defineConfig({
  base: './',
  build: { manifest: true, target: 'es2022', chunkSizeWarningLimit: 1500 },
  server: { headers: ISOLATED },
  preview: { headers: ISOLATED },
  // the physics worker imports scenes on demand: ES module workers keep their chunks apart
  worker: { format: 'es' },
  test: {
    environment: 'node',
    // The headless suite (test/**/*.test.js but the browser tests), in two projects: most files share their workers' module cache (isolate off: each file
    // re-importing the library and its scenes cost about 20% of the suite's CPU, 322 -> 254 s on
    // a 2-core machine); a file that mocks a module (vi.mock) needs a fresh module graph, so it
    // runs isolated. Nothing of the engine is module state: every world carries its own.
    projects: [
      {
        extends: true,
        test: {
          name: 'shared',
          isolate: false,
          exclude: ['test/e2e/**', '**/node_modules/**', ...MOCKING_FILES],
        },
      },
      { extends: true, test: { name: 'isolated', include: MOCKING_FILES, isolate: true } },
    ],
    testTimeout: 60000,
    // one worker per core: Vitest's default (cores − 1) ran the suite in a single worker on the
    // 2-core machines, 322–336 s; with two, 170 s (the main process only waits)
    maxWorkers: Math.max(1, availableParallelism()),
    // the benchmark's peer engines (bench/package.json) for test/bench-smoke.test.js, installed when missing
    globalSetup: ['test/bench-deps-setup.js'],
    // it.fails tests carry meta.expectedFailure into the JSON report (.ci/run counts them apart)
    setupFiles: ['test/expected-failures-setup.js'],
    // under CI also a JSON report, which .ci/run sums into one "N passed, N failed" line
    reporters: process.env.CI ? ['default', ['json', { outputFile: 'test-results/unit.json' }]] : ['default'],
  },
})
