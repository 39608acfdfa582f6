// Values test/e2e/global-setup.js provides to the e2e tests (vitest provide/inject).
import 'vitest'

declare module 'vitest' {
  export interface ProvidedContext {
    baseUrl: string
    /** the run's Chromium server (global-setup.js); harness.js launchBrowser connects to it */
    browserWs: string
    outDir: string
    chunks: Record<string, string[]>
  }
}
