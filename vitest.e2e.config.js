import { defineConfig } from 'vitest/config'

// Browser end-to-end tests: test/e2e/global-setup.js builds the gallery with Vite's JS API,
// serves it with `vite preview` and checks that a system Chromium exists (never downloads one);
// the tests drive that Chromium headless through playwright-core.
export default defineConfig({
  test: {
    environment: 'node',
    include: ['test/e2e/**/*.test.js'],
    globalSetup: ['test/e2e/global-setup.js'],
    // it.fails tests carry meta.expectedFailure into the JSON report (.ci/run counts them apart)
    setupFiles: ['test/expected-failures-setup.js'],
    testTimeout: 60000,
    hookTimeout: 120000,
    // one browser per file; files run one after the other (2-core machines, one preview server)
    fileParallelism: false,
    reporters: process.env.CI ? ['default', ['json', { outputFile: 'test-results/e2e.json' }]] : ['default'],
  },
})
