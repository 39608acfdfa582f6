/**
 * Once per e2e run: find Chromium (fail, never download), build the gallery into
 * test-results/dist with Vite's JS API, record which source modules went into which chunk, and
 * serve the build with `vite preview` on 127.0.0.1. The tests get the URL and the chunk map
 * through vitest's provide/inject.
 */
import { existsSync } from 'node:fs'
import { resolve } from 'node:path'
import { build, preview } from 'vite'
import { chromium } from 'playwright-core'
import { chromiumPath, LAUNCH_OPTIONS } from './harness.js'

const ROOT = resolve(import.meta.dirname, '../..')
export const OUT_DIR = resolve(ROOT, 'test-results/dist')

/** @param {import('vitest/node').TestProject} project */
export default async function setup(project) {
  const exe = chromiumPath()
  if (!existsSync(exe)) {
    throw new Error(
      `e2e: no Chromium at ${exe}. The browser tests need Debian's Chromium (this suite never downloads a browser): ` +
        'run `apt-get update && apt-get install -y --no-install-recommends chromium` as root, ' +
        'or point CHROMIUM_PATH at a Chromium/Chrome binary.',
    )
  }
  const result = await build({
    root: ROOT,
    configFile: resolve(ROOT, 'vite.config.js'),
    logLevel: 'warn',
    build: { outDir: OUT_DIR, emptyOutDir: true },
  })
  const outputs = Array.isArray(result) ? result : [result]
  /** @type {Record<string, string[]>} chunk file → source module ids relative to the repo */
  const chunks = {}
  for (const out of outputs) {
    if (!('output' in out)) continue
    for (const item of out.output) {
      if (item.type !== 'chunk') continue
      chunks[item.fileName] = item.moduleIds.map((id) => id.replace(`${ROOT}/`, '').replace(/\\/g, '/'))
    }
  }
  const server = await preview({
    root: ROOT,
    configFile: resolve(ROOT, 'vite.config.js'),
    logLevel: 'warn',
    build: { outDir: OUT_DIR },
    preview: { host: '127.0.0.1', port: 4173, strictPort: false, open: false },
  })
  const url = server.resolvedUrls?.local[0]
  if (!url) throw new Error('e2e: vite preview did not report a local URL')
  // one Chromium for every file (harness.js launchBrowser connects to it)
  const browserServer = await chromium.launchServer({ executablePath: exe, ...LAUNCH_OPTIONS })
  project.provide('browserWs', browserServer.wsEndpoint())
  project.provide('baseUrl', url)
  project.provide('outDir', OUT_DIR)
  project.provide('chunks', chunks)
  return async () => {
    await browserServer.close()
    await server.close()
  }
}
