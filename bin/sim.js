#!/usr/bin/env node
/**
 * npm run sim -- <scene | level.json> [--seconds N | --steps N] [--json] [--<param> value ...] [--<setting> value ...]
 * (installed from the package: bitphys-sim <scene> ...; --help lists everything)
 *
 * Runs a scene headless and prints its metrics. No flag is ever ignored: an unknown, repeated,
 * malformed or contradictory flag is an error that names it, before anything runs.
 */
import { readFileSync, realpathSync } from 'node:fs'
import { basename } from 'node:path'
import { fileURLToPath } from 'node:url'
import { runScene } from '../src/headless.js'
import { INTEGRATORS } from '../src/integrators/index.js'
import { DEFAULT_SETTINGS } from '../src/settings.js'
import { getScene, sceneIds } from '../scenes/index.js'
import { parseDocument, sceneFromDocument } from '../src/document.js'
import { rigidBodySystems } from '../systems/index.js'

/** Run options: not scene parameters, not world settings. */
const RUN_HELP = [
  ['--seconds N', 'simulated seconds, rounded to whole steps (default 10)'],
  ['--steps N', 'whole fixed steps instead (not together with --seconds)'],
  ['--json', 'print JSON instead of a table'],
  ['-h, --help', 'this help; after a scene name it also lists that scene’s parameters'],
]

/**
 * What --help shows for the settings whose type alone does not say it; resolveSettings
 * (src/settings.js) is the judge, test/cli.test.js checks that it accepts every value listed.
 * @type {Record<string, string>}
 */
export const SETTING_KINDS = Object.freeze({
  substeps: 'integer 1..64',
  capacity: 'integer',
  gravity: 'x,y m/s² (+y down)',
  integrator: INTEGRATORS.join(' | '),
  broadphase: 'sap | grid',
  frictionMixing: 'sqrt | min | max | mean',
  restitutionMixing: 'max | min | mean',
})

/** Wall time before the first progress line, and between lines, ms. */
const PROGRESS_AFTER_MS = 3000

/**
 * @typedef {object} Io
 * @property {(line: string) => void} out    results (stdout)
 * @property {(line: string) => void} err    progress and notices (stderr)
 * @property {() => number} now              wall clock, ms (tests pass a fake one)
 */

/** @type {Io} */
const CONSOLE = {
  out: (line) => console.log(line),
  err: (line) => console.error(line),
  now: () => performance.now(),
}

/**
 * @param {string} flag @param {string} value
 * @returns {number}
 */
function number(flag, value) {
  const v = value.trim() === '' ? Number.NaN : Number(value)
  if (!Number.isFinite(v)) throw new Error(`sim: ${flag} must be a finite number, got '${value}'`)
  return v
}

/**
 * @param {string} flag @param {string} value
 * @returns {boolean}
 */
function boolean(flag, value) {
  if (value === 'true') return true
  if (value === 'false') return false
  throw new Error(`sim: ${flag} must be true or false, got '${value}'`)
}

/**
 * `--gravity x,y` in m/s² (+y down).
 * @param {string} flag @param {string} value
 * @returns {{ x: number, y: number }}
 */
function gravity(flag, value) {
  const parts = value.split(',')
  if (parts.length !== 2)
    throw new Error(`sim: ${flag} must be two numbers x,y in m/s² (+y down, e.g. 0,9.81), got '${value}'`)
  return { x: number(`${flag} x`, parts[0]), y: number(`${flag} y`, parts[1]) }
}

/**
 * Split argv into flags: `--key value`, `--key=value`, `--json`, `-h`/`--help`. A repeated flag is
 * an error (which of the two values was meant?), so is anything that is not a flag.
 * @param {string[]} args
 * @returns {{ help: boolean, json: boolean, flags: Map<string, string> }}
 */
function splitFlags(args) {
  /** @type {Map<string, string>} */
  const flags = new Map()
  let help = false
  let json = false
  for (let i = 0; i < args.length; i++) {
    const arg = args[i]
    if (arg === '-h' || arg === '--help') {
      help = true
      continue
    }
    if (!arg.startsWith('--') || arg === '--') throw new Error(`sim: expected --name value, got '${arg}'`)
    const eq = arg.indexOf('=')
    const key = eq < 0 ? arg.slice(2) : arg.slice(2, eq)
    if (key === '') throw new Error(`sim: expected --name value, got '${arg}'`)
    if (key === 'json') {
      if (eq >= 0) throw new Error(`sim: --json takes no value, got '${arg}'`)
      if (json) throw new Error('sim: --json is given twice')
      json = true
      continue
    }
    let value
    if (eq >= 0) value = arg.slice(eq + 1)
    else {
      value = args[++i]
      if (value === undefined) throw new Error(`sim: --${key} needs a value`)
    }
    if (flags.has(key))
      throw new Error(`sim: --${key} is given twice ('${flags.get(key)}' and '${value}'); give it once`)
    flags.set(key, value)
  }
  return { help, json, flags }
}

/**
 * @param {unknown} v
 * @returns {string}
 */
function show(v) {
  if (typeof v === 'number') return String(Number(v.toPrecision(6)))
  if (v && typeof v === 'object' && 'x' in v && 'y' in v) return `${show(v.x)},${show(v.y)}`
  return String(v)
}

/**
 * @param {import('../src/scene.js').Scene | null} scene
 * @returns {string}
 */
export function helpText(scene) {
  const lines = [
    'usage: npm run sim -- <scene> [options]      (from the package: bitphys-sim <scene> [options])',
    'Runs a scene headless and prints its metrics. Flags are --name value or --name=value.',
    '',
    `scenes: ${sceneIds().join(', ')}`,
    '',
    'run options:',
  ]
  for (const [f, d] of RUN_HELP) lines.push(`  ${f.padEnd(22)} ${d}`)
  lines.push('')
  if (scene) {
    const params = Object.entries(scene.params ?? {})
    lines.push(`parameters of '${scene.id}' (${scene.title}):`)
    if (params.length === 0) lines.push('  (none)')
    for (const [name, p] of params) {
      const kind = p.options
        ? p.options.join(' | ')
        : typeof p.value === 'boolean'
          ? 'true | false'
          : `${p.integer ? 'integer' : 'number'}${p.min !== undefined || p.max !== undefined ? ` ${p.min ?? ''}..${p.max ?? ''}` : ''}`
      lines.push(`  --${name.padEnd(20)} ${kind}, default ${show(p.value)}${p.label ? `  (${p.label})` : ''}`)
    }
    lines.push('')
  } else {
    lines.push('scene parameters: see npm run sim -- <scene> --help')
    lines.push('')
  }
  lines.push(
    scene
      ? `settings (default${scene.settings ? `; this scene's own value after '->'` : ''}):`
      : 'settings (default):',
  )
  for (const [key, d] of Object.entries(DEFAULT_SETTINGS)) {
    const kind =
      SETTING_KINDS[key] ??
      (typeof d === 'boolean' ? 'true | false' : typeof d === 'number' ? 'number' : 'string')
    const own =
      scene?.settings && key in scene.settings ? ` -> ${show(/** @type {any} */ (scene.settings)[key])}` : ''
    const shadowed = scene?.params && key in scene.params ? ` (here --${key} is the scene parameter)` : ''
    lines.push(`  --${key.padEnd(20)} ${kind}, default ${show(d)}${own}${shadowed}`)
  }
  lines.push(
    '',
    "A scene that declares a substep floor (the rope's stability bound) raises --substeps to it, and says so.",
  )
  return lines.join('\n')
}

/**
 * A saved scene document (the editor's JSON, src/document.js) as a scene on the rigid-body
 * systems; its id is the file's name.
 * @param {string} file
 */
function documentScene(file) {
  /** @type {string} */
  let text
  try {
    text = readFileSync(file, 'utf8')
  } catch (err) {
    throw new Error(`sim: cannot read ${file}: ${err instanceof Error ? err.message : String(err)}`)
  }
  const doc = parseDocument(text)
  const id =
    basename(file, '.json')
      .toLowerCase()
      .replace(/[^a-z0-9-]+/g, '-') || 'document'
  return sceneFromDocument(doc, { systems: rigidBodySystems, id })
}

/**
 * @param {string[]} argv
 * @param {Io} [io]
 * @returns {Promise<Record<string, any>>} what was printed: { help } or the run's summary
 */
export async function main(argv, io = CONSOLE) {
  const args = [...argv]
  const id = args[0] !== undefined && !args[0].startsWith('-') ? /** @type {string} */ (args.shift()) : null
  const { help, json, flags } = splitFlags(args)
  const scene = id === null ? null : id.endsWith('.json') ? documentScene(id) : await getScene(id)
  if (help) {
    const text = helpText(scene)
    io.out(text)
    return { help: text }
  }
  if (!scene) {
    throw new Error(
      `usage: npm run sim -- <scene> [--seconds N | --steps N] [--param value ...] [--json]; --help lists everything; scenes: ${sceneIds().join(', ')}`,
    )
  }
  /** @type {Record<string, unknown>} */
  const params = {}
  /** @type {Record<string, any>} */
  const settings = {}
  /** @type {{seconds?: number, steps?: number}} */
  const run = {}
  const specs = scene.params ?? {}
  for (const [key, value] of flags) {
    const flag = `--${key}`
    if (key === 'seconds' || key === 'steps') {
      const v = number(flag, value)
      if (v < 0 || (key === 'steps' && !Number.isInteger(v)))
        throw new Error(
          `sim: ${flag} must be ${key === 'steps' ? 'a whole number' : 'a number'} >= 0, got '${value}'`,
        )
      run[key] = v
    } else if (Object.hasOwn(specs, key)) {
      // a scene parameter (it wins over a setting of the same name; --help says which)
      const p = specs[key]
      params[key] = p.options
        ? value
        : typeof p.value === 'boolean'
          ? boolean(flag, value)
          : number(flag, value)
    } else if (Object.hasOwn(DEFAULT_SETTINGS, key)) {
      const d = /** @type {any} */ (DEFAULT_SETTINGS)[key]
      settings[key] =
        key === 'gravity'
          ? gravity(flag, value)
          : typeof d === 'number'
            ? number(flag, value)
            : typeof d === 'boolean'
              ? boolean(flag, value)
              : value
    } else {
      const valid = Object.keys(specs)
      throw new Error(
        `sim: unknown parameter '${key}' for scene '${scene.id}'; parameters: ${valid.join(', ') || '(none)'}; ` +
          `run options: --seconds, --steps, --json, --help; settings: ${Object.keys(DEFAULT_SETTINGS).join(', ')}`,
      )
    }
  }
  if (run.seconds !== undefined && run.steps !== undefined)
    throw new Error(
      'sim: give --seconds or --steps, not both (--steps counts fixed steps, --seconds simulated time)',
    )

  // progress on stderr once a run has taken PROGRESS_AFTER_MS of wall time, then every as long;
  // the clock is read every 64 steps (a step can be microseconds)
  const t0 = io.now()
  let next = t0 + PROGRESS_AFTER_MS
  let total = 0
  const result = runScene(scene, {
    ...run,
    params,
    settings,
    onStep(world, i) {
      if ((i & 63) !== 63) return
      const t = io.now()
      if (t < next) return
      next = t + PROGRESS_AFTER_MS
      if (total === 0) total = run.steps ?? Math.round((run.seconds ?? 10) / world.settings.dt)
      io.err(
        `sim: ${scene.id}: step ${i + 1} of ${total} (${Math.floor(((i + 1) / total) * 100)} %), ` +
          `${clean(world.time)} s simulated, ${((t - t0) / 1000).toFixed(0)} s wall`,
      )
    },
  })
  if (result.substepsRaised) {
    io.err(
      `sim: ${scene.id}: substeps raised from ${result.substepsRaised.from} to ${result.substepsRaised.to}, ` +
        `the scene's stability floor at these parameters (scene.minSubsteps)`,
    )
  }
  const out = {
    scene: scene.id,
    steps: result.steps,
    simTime: clean(result.simTime),
    wallMs: Math.round(result.wallMs * 10) / 10,
    substeps: result.substeps,
    substepsRaised: result.substepsRaised,
    params: result.world.params,
    metrics: result.metrics,
  }
  if (json) {
    io.out(JSON.stringify(out, null, 2))
  } else {
    io.out(
      `${scene.title} (${scene.id}): ${out.steps} steps × ${out.substeps} substeps, ${out.simTime} s simulated in ${out.wallMs.toFixed(1)} ms`,
    )
    const rows = Object.entries(result.metrics)
    const w = Math.max(...rows.map(([k]) => k.length), 6)
    for (const [k, v] of rows) io.out(`  ${k.padEnd(w)}  ${typeof v === 'number' ? fmt(v) : String(v)}`)
  }
  return out
}

/**
 * Simulated time is a sum of dt's (1/60 has no exact binary form), so 600 steps read
 * 9.999999999999831 s: 12 significant digits drop that rounding noise and keep any real time.
 * @param {number} t
 */
function clean(t) {
  return Number(t.toPrecision(12))
}

/** @param {number} v */
export function fmt(v) {
  if (!Number.isFinite(v)) return String(v)
  if (Number.isInteger(v) && Math.abs(v) < 1e15) return String(v) // counts: 12, not 12.00000000
  const a = Math.abs(v)
  return a < 1e-3 || a >= 1e6 ? v.toExponential(6) : String(Number(v.toPrecision(10)))
}

// run when executed directly, also through the symlink npm puts in node_modules/.bin
if (process.argv[1] && realpathSync(process.argv[1]) === fileURLToPath(import.meta.url)) {
  main(process.argv.slice(2)).catch((err) => {
    console.error(err instanceof Error ? err.message : String(err))
    process.exit(1)
  })
}
