/**
 * "Skip what a scene doesn't need", measured: the cost of one step of every bundled scene split
 * by system (settings.profile), the gzip size of each scene's chunk in the gallery build, and the
 * step cost of a settled pyramid with sleeping on vs off.
 */
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs'
import os from 'node:os'
import { join } from 'node:path'
import { gzipSync } from 'node:zlib'
import { step } from '../src/loop.js'
import { loadScene } from '../src/scene.js'
import { SCENES } from '../scenes/index.js'
import { machineInfo, ROOT, timeRuns, writeResult } from './lib/harness.js'
import pyramidScene from '../scenes/pyramid.js'

/**
 * Per-system ms of one step, averaged over `measure` profiled steps after `settle` plain steps
 * (the scene's own defaults: its substeps, its sleeping).
 * @param {import('./throughput.js').BenchOptions} o
 */
export async function profileScenes(o) {
  const settle = o.tiny ? 2 : o.quick ? 60 : 120
  const measure = o.tiny ? 2 : o.quick ? 60 : 120
  const out = []
  for (const entry of SCENES) {
    const scene = (await entry.load()).default
    const world = loadScene(scene)
    for (let i = 0; i < settle; i++) step(world)
    world.settings.profile = true
    /** @type {Record<string, number>} */
    const sum = {}
    let total = 0
    for (let i = 0; i < measure; i++) {
      const t0 = performance.now()
      step(world)
      total += performance.now() - t0
      for (const [k, v] of Object.entries(world.profile ?? {})) sum[k] = (sum[k] ?? 0) + Number(v)
    }
    /** @type {Record<string, number>} */
    const systems = {}
    for (const [k, v] of Object.entries(sum)) systems[k] = v / measure
    const bodies = world.q?.bodies?.dense?.length ?? 0
    out.push({
      scene: entry.id,
      systemsListed: scene.systems.map((s) => s.name),
      bodies,
      stepMs: total / measure,
      systemsMs: systems,
      settleSteps: settle,
      measuredSteps: measure,
    })
  }
  return out
}

/**
 * Build the gallery with Vite's JS API into a temporary folder and read .vite/manifest.json: for
 * every scene, the gzip size of its own chunk and of everything it loads beyond the app entry.
 * @param {import('./throughput.js').BenchOptions} o
 */
export async function bundleSizes(o) {
  if (o.tiny) return { skipped: 'tiny mode' }
  if (!existsSync(join(ROOT, 'index.html')))
    return { ready: false, note: 'no index.html: the gallery build is not ready' }
  const outDir = mkdtempSync(join(os.tmpdir(), 'bitphys-bench-build-'))
  try {
    const { build } = await import('vite')
    await build({
      root: ROOT,
      configFile: join(ROOT, 'vite.config.js'),
      logLevel: 'error',
      build: { outDir, emptyOutDir: true, manifest: true },
    })
    const manifestPath = join(outDir, '.vite', 'manifest.json')
    if (!existsSync(manifestPath)) return { ready: false, note: 'vite build wrote no manifest' }
    /** @type {Record<string, {file: string, imports?: string[], isEntry?: boolean, isDynamicEntry?: boolean}>} */
    const manifest = JSON.parse(readFileSync(manifestPath, 'utf8'))
    /** @param {string} key */
    const gz = (key) => gzipSync(readFileSync(join(outDir, manifest[key].file))).length
    /** @param {string} key @param {Set<string>} [seen] */
    const closure = (key, seen = new Set()) => {
      if (seen.has(key)) return seen
      seen.add(key)
      for (const k of manifest[key].imports ?? []) closure(k, seen)
      return seen
    }
    const entryKey = Object.keys(manifest).find((k) => manifest[k].isEntry)
    const entrySet = entryKey ? closure(entryKey) : new Set()
    const entryGzip = [...entrySet].reduce((s, k) => s + gz(k), 0)
    const scenes = Object.keys(manifest)
      .filter((k) => k.startsWith('scenes/') && manifest[k].isDynamicEntry)
      .map((k) => {
        const all = closure(k)
        const extra = [...all].filter((c) => !entrySet.has(c))
        return {
          scene: k.replace(/^scenes\//, '').replace(/\.js$/, ''),
          chunk: manifest[k].file,
          chunkGzip: gz(k),
          beyondEntryGzip: extra.reduce((s, c) => s + gz(c), 0),
          beyondEntryChunks: extra.map((c) => manifest[c].file),
        }
      })
    return { ready: true, entry: entryKey ? manifest[entryKey].file : null, entryGzip, scenes }
  } catch (err) {
    return {
      ready: false,
      note: `vite build failed: ${String(/** @type {Error} */ (err).message).split('\n')[0]}`,
    }
  } finally {
    rmSync(outDir, { recursive: true, force: true })
  }
}

/**
 * A pyramid 10 s after it was built, stepped with sleeping on and off: ms/step of the next steps,
 * and how many boxes were asleep when timing began (a pyramid that never falls asleep shows the
 * sleep system's overhead instead of its saving). Two sizes: base 10 (which sleeps) and a larger one.
 * @param {import('./throughput.js').BenchOptions} o
 */
export function sleepingPyramid(o) {
  const bases = o.tiny ? [3] : o.quick ? [10, 20] : [10, 40]
  const settle = o.tiny ? 5 : 600
  const steps = o.tiny ? 5 : 120
  const out = []
  for (const base of bases) {
    for (const enableSleep of [true, false]) {
      let sleeping = 0
      let bodies = 0
      const r = timeRuns(
        () => {
          const world = loadScene(pyramidScene, { params: { base }, settings: { enableSleep } })
          for (let i = 0; i < settle; i++) step(world)
          const m = pyramidScene.metrics?.(world) ?? {}
          sleeping = Number(m.sleeping)
          bodies = Number(m.bodies)
          return { step: () => step(world) }
        },
        { steps, runs: o.tiny ? 1 : 3, warmup: 0 },
      )
      out.push({ enableSleep, base, bodies, sleepingAtStart: sleeping, msPerStep: r.msPerStep })
    }
  }
  /** @type {Record<string, number>} */
  const ratioOffToOn = {}
  for (const base of bases) {
    const on = out.find((r) => r.base === base && r.enableSleep)
    const off = out.find((r) => r.base === base && !r.enableSleep)
    if (on && off) ratioOffToOn[base] = off.msPerStep.median / on.msPerStep.median
  }
  return { settleSteps: settle, runs: out, ratioOffToOn }
}

/**
 * @param {import('./throughput.js').BenchOptions} [o]
 * @returns {Promise<Record<string, any>>}
 */
export async function run(o = {}) {
  const machine = machineInfo()
  const profile = await profileScenes(o)
  const bundle = await bundleSizes(o)
  const sleeping = sleepingPyramid(o)
  const result = {
    bench: 'skip',
    mode: o.tiny ? 'tiny' : o.quick ? 'quick' : 'full',
    profile,
    bundle,
    sleeping,
  }
  if (o.write !== false) writeResult('skip', result, o.outDir, machine)
  return result
}
