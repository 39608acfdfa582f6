#!/usr/bin/env node
/**
 * npm run sim -- <scene> [--seconds N] [--steps N] [--dt S] [--substeps N] [--<param> value ...] [--<setting> value] [--json]
 * Runs a scene headless and prints its metrics.
 */
import { DEFAULT_SETTINGS } from '../src/settings.js'
import { getScene, sceneIds } from '../scenes/index.js'
import { runScene } from '../src/headless.js'

const RUN_KEYS = new Set(['seconds', 'steps'])

/** @param {string[]} argv */
export async function main(argv) {
  const args = [...argv]
  const id = args.shift()
  if (!id || id.startsWith('--')) {
    throw new Error(
      `usage: npm run sim -- <scene> [--seconds N] [--param value ...] [--json]; scenes: ${sceneIds().join(', ')}`,
    )
  }
  const scene = await getScene(id)
  /** @type {Record<string, string>} */
  const params = {}
  /** @type {Record<string, any>} */
  const settings = {}
  /** @type {{seconds?: number, steps?: number}} */
  const run = {}
  let json = false
  while (args.length) {
    const flag = /** @type {string} */ (args.shift())
    if (flag === '--json') {
      json = true
      continue
    }
    if (!flag.startsWith('--')) throw new Error(`sim: expected --name value, got '${flag}'`)
    const key = flag.slice(2)
    const value = args.shift()
    if (value === undefined) throw new Error(`sim: ${flag} needs a value`)
    if (RUN_KEYS.has(key)) {
      const v = Number(value)
      if (!Number.isFinite(v) || v < 0) throw new Error(`sim: ${flag} must be a number >= 0, got '${value}'`)
      run[/** @type {'seconds' | 'steps'} */ (key)] = v
    } else if (key in DEFAULT_SETTINGS && !(scene.params && key in scene.params)) {
      const d = /** @type {any} */ (DEFAULT_SETTINGS)[key]
      settings[key] =
        typeof d === 'number' ? Number(value) : typeof d === 'boolean' ? value === 'true' : value
    } else if (scene.params && key in scene.params) {
      params[key] = value
    } else {
      const valid = Object.keys(scene.params ?? {})
      throw new Error(
        `sim: unknown parameter '${key}' for scene '${id}'; parameters: ${valid.join(', ') || '(none)'}; ` +
          `run options: --seconds, --steps, --json; settings: ${Object.keys(DEFAULT_SETTINGS).join(', ')}`,
      )
    }
  }
  const result = runScene(scene, { ...run, params, settings })
  const out = {
    scene: id,
    steps: result.steps,
    simTime: result.simTime,
    wallMs: result.wallMs,
    params: result.world.params,
    metrics: result.metrics,
  }
  if (json) {
    console.log(JSON.stringify(out, null, 2))
  } else {
    console.log(
      `${scene.title} (${id}): ${result.steps} steps, ${result.simTime.toFixed(3)} s simulated in ${result.wallMs.toFixed(1)} ms`,
    )
    const rows = Object.entries(result.metrics)
    const w = Math.max(...rows.map(([k]) => k.length), 6)
    for (const [k, v] of rows) console.log(`  ${k.padEnd(w)}  ${typeof v === 'number' ? fmt(v) : String(v)}`)
  }
  return out
}

/** @param {number} v */
function fmt(v) {
  if (!Number.isFinite(v)) return String(v)
  const a = Math.abs(v)
  return a !== 0 && (a < 1e-3 || a >= 1e6) ? v.toExponential(6) : v.toPrecision(10)
}

if (import.meta.url === `file://${process.argv[1]}`) {
  main(process.argv.slice(2)).catch((err) => {
    console.error(err instanceof Error ? err.message : String(err))
    process.exit(1)
  })
}
