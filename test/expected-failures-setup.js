/**
 * Vitest setup file: marks every `it.fails` test in its report metadata (meta.expectedFailure),
 * so the JSON report (.ci/run's summary) can count expected failures apart from real passes; the
 * JSON report lists an it.fails test that failed as expected as plain "passed".
 */
import { beforeEach } from 'vitest'

beforeEach((ctx) => {
  if (ctx.task.fails) /** @type {Record<string, unknown>} */ (ctx.task.meta).expectedFailure = true
})
