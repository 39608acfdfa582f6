import { defineConfig } from 'vitest/config'

// One config for the gallery build and the headless Vitest suite.
export default defineConfig({
  base: './',
  build: { manifest: true, target: 'es2022', chunkSizeWarningLimit: 1500 },
  test: {
    environment: 'node',
    include: ['test/**/*.test.js'],
    exclude: ['test/e2e/**', 'node_modules/**'],
    testTimeout: 60000,
  },
})
