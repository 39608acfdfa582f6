/**
 * `npm run test:package`: the package as a user gets it. Packs the tarball (prepack generates the
 * declarations into dist/types), checks what it carries, installs it alone into a scratch
 * consumer under the OS temp dir, then
 *   1. runs a JavaScript consumer (consumer.mjs: every export path, a world stepped, a scene run,
 *      and bitphys/render failing for want of the optional peer pixi.js),
 *   2. runs the `bitphys-sim` bin the package declares,
 *   3. compiles a strict NodeNext TypeScript consumer (consumer.ts: skipLibCheck off, so the
 *      declarations are checked too) that must pass: it imports every export path but the render
 *      one, every scene, and every type src/index.js exports, and checks that none of them is or
 *      holds `any` (no-any.ts); this script first checks that consumer.ts names them all, and
 *   4. one with a misspelt setting (misspelt.ts) that must fail, naming the key, then
 *   5. installs the optional peer pixi.js (this repository's devDependencies version) and compiles
 *      render.ts, the render entry point's types against pixi's own (every type and camera
 *      function src/render/index.js exports, none of them `any`).
 * tsc is this repository's own (devDependencies); the consumer installs only the tarball, its
 * dependencies and, last, pixi.js. Prints the tarball's file count and size and the consumer's
 * install size without and with pixi.js.
 */
import { execFileSync, spawnSync } from 'node:child_process'
import { copyFileSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs'
import os from 'node:os'
import { dirname, join } from 'node:path'
import { fileURLToPath } from 'node:url'

const here = dirname(fileURLToPath(import.meta.url))
const root = join(here, '..', '..')
const tsc = join(root, 'node_modules', 'typescript', 'bin', 'tsc')
const npm = process.platform === 'win32' ? 'npm.cmd' : 'npm'
const pkg = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8'))

/** @param {string} msg */
function fail(msg) {
  throw new Error(`test:package: ${msg}`)
}

/**
 * The type names an entry point's index exports (its `@typedef {…} Name` lines).
 * @param {string} file @returns {string[]}
 */
function typedefNames(file) {
  return [...readFileSync(join(root, file), 'utf8').matchAll(/@typedef\s+\{.*\}\s+(\w+)/g)].map((m) => m[1])
}

/**
 * The consumers must name everything they check: consumer.ts every export path but the render
 * one (as an import) and every type of src/index.js (as T.Name), render.ts every type and every
 * export of src/render/index.js. A new export path, scene or type is then checked or this fails.
 */
function checkConsumersComplete() {
  const consumer = readFileSync(join(here, 'consumer.ts'), 'utf8')
  const render = readFileSync(join(here, 'render.ts'), 'utf8')
  const missing = []
  for (const path of Object.keys(pkg.exports)) {
    if (path === './package.json' || path === './render') continue
    const spec = path === '.' ? 'bitphys' : `bitphys/${path.slice(2)}`
    if (!consumer.includes(`from '${spec}'`)) missing.push(`consumer.ts: an import from '${spec}'`)
  }
  for (const name of typedefNames('src/index.js'))
    if (!consumer.includes(`T.${name}`)) missing.push(`consumer.ts: the type T.${name}`)
  for (const name of typedefNames('src/render/index.js'))
    if (!render.includes(`R.${name}`)) missing.push(`render.ts: the type R.${name}`)
  const renderIndex = readFileSync(join(root, 'src/render/index.js'), 'utf8')
  for (const block of renderIndex.matchAll(/export \{([^}]*)\}/g))
    for (const name of block[1]
      .split(',')
      .map((s) => s.trim())
      .filter(Boolean))
      if (!new RegExp(`\\b${name}\\b`).test(render)) missing.push(`render.ts: the export ${name}`)
  if (missing.length)
    fail(`the TypeScript consumers do not check everything exported:\n  ${missing.join('\n  ')}`)
}

/** @param {string} dir @returns {number} bytes under dir (files only, not following links) */
function du(dir) {
  const out = execFileSync('du', ['-sk', dir], { encoding: 'utf8' })
  return Number(out.split(/\s+/)[0]) * 1024
}

checkConsumersComplete()
const tmp = mkdtempSync(join(os.tmpdir(), 'bitphys-package-'))
const t0 = performance.now()
try {
  // 1. pack (runs prepack: tsc -p tsconfig.types.json)
  const packed = JSON.parse(
    execFileSync(npm, ['pack', '--json', '--pack-destination', tmp], {
      cwd: root,
      encoding: 'utf8',
      stdio: ['ignore', 'pipe', 'inherit'],
    }),
  )[0]
  /** @type {string[]} */
  const files = packed.files.map((/** @type {{path: string}} */ f) => f.path)
  const have = new Set(files)
  const stray = files.filter(
    (f) => /^(test|bench|\.ci|docs|public|src\/app)\//.test(f) || /config|tsconfig/.test(f),
  )
  if (stray.length) fail(`the tarball carries files a user does not run: ${stray.join(', ')}`)
  for (const f of ['LICENSE', 'README.md', 'package.json', 'bin/sim.js'])
    if (!have.has(f)) fail(`the tarball lacks ${f}`)
  // every export path's JavaScript and declarations are in the tarball
  for (const [path, target] of Object.entries(pkg.exports)) {
    if (typeof target === 'string') continue
    for (const cond of ['types', 'default']) {
      const f = String(target[cond] ?? '').replace(/^\.\//, '')
      if (!have.has(f)) fail(`exports['${path}'].${cond} = ${target[cond]} is not in the tarball`)
    }
  }
  console.log(
    `test:package: ${packed.filename}: ${packed.entryCount} files, ${(packed.size / 1024).toFixed(0)} kB packed, ` +
      `${(packed.unpackedSize / 1024).toFixed(0)} kB unpacked`,
  )

  // 2. a fresh consumer that installs the tarball alone
  const consumer = join(tmp, 'consumer')
  execFileSync('mkdir', [consumer])
  writeFileSync(
    join(consumer, 'package.json'),
    `${JSON.stringify({ name: 'bitphys-consumer', private: true, type: 'module' }, null, 2)}\n`,
  )
  const ti = performance.now()
  execFileSync(npm, ['install', '--no-audit', '--no-fund', '--loglevel=error', join(tmp, packed.filename)], {
    cwd: consumer,
    stdio: ['ignore', 'inherit', 'inherit'],
  })
  console.log(
    `test:package: consumer install ${((performance.now() - ti) / 1000).toFixed(1)} s, ` +
      `node_modules ${(du(join(consumer, 'node_modules')) / 1e6).toFixed(1)} MB (without the optional pixi.js)`,
  )

  // 3. the JavaScript consumer
  for (const f of ['consumer.mjs', 'consumer.ts', 'misspelt.ts', 'render.ts', 'no-any.ts'])
    copyFileSync(join(here, f), join(consumer, f))
  execFileSync(process.execPath, ['consumer.mjs'], { cwd: consumer, stdio: 'inherit' })

  // 4. the CLI the package declares, from the consumer's node_modules/.bin
  const sim = spawnSync(
    join(consumer, 'node_modules', '.bin', 'bitphys-sim'),
    ['pendulum', '--steps', '60', '--json'],
    {
      cwd: consumer,
      encoding: 'utf8',
    },
  )
  if (sim.status !== 0) fail(`bitphys-sim exited ${sim.status}: ${sim.stderr}`)
  if (JSON.parse(sim.stdout).steps !== 60) fail(`bitphys-sim printed ${sim.stdout}`)
  console.log('test:package: bitphys-sim pendulum --steps 60 --json: ok')

  // 5. strict TypeScript, NodeNext, the declarations checked too (skipLibCheck off)
  const tsconfig = {
    compilerOptions: {
      target: 'ES2022',
      module: 'NodeNext',
      moduleResolution: 'NodeNext',
      lib: ['ES2022'],
      types: [],
      strict: true,
      noImplicitAny: true,
      skipLibCheck: false,
      noEmit: true,
    },
  }
  /** @param {string} file @param {string[]} [lib] */
  const compile = (file, lib = ['ES2022']) => {
    const config = { compilerOptions: { ...tsconfig.compilerOptions, lib }, files: [file] }
    writeFileSync(join(consumer, 'tsconfig.json'), JSON.stringify(config, null, 2))
    return spawnSync(process.execPath, [tsc, '-p', 'tsconfig.json'], { cwd: consumer, encoding: 'utf8' })
  }
  const ok = compile('consumer.ts')
  if (ok.status !== 0) fail(`the strict TypeScript consumer does not compile:\n${ok.stdout}${ok.stderr}`)
  console.log('test:package: strict NodeNext TypeScript consumer compiles')
  const bad = compile('misspelt.ts')
  if (bad.status === 0) fail('misspelt.ts compiled: the declarations do not reject an unknown setting')
  if (!/misspelt\.ts.*error TS\d+:.*'substep'/.test(bad.stdout))
    fail(`misspelt.ts failed, but not on the misspelt key 'substep':\n${bad.stdout}${bad.stderr}`)
  console.log(`test:package: misspelt.ts rejected as it must: ${bad.stdout.trim().split('\n')[0]}`)

  // 6. the render side: pixi.js is an optional peer; with it installed, bitphys/render type-checks
  const pixi = `pixi.js@${pkg.devDependencies['pixi.js']}`
  const tp = performance.now()
  execFileSync(npm, ['install', '--no-audit', '--no-fund', '--loglevel=error', pixi], {
    cwd: consumer,
    stdio: ['ignore', 'inherit', 'inherit'],
  })
  console.log(
    `test:package: ${pixi} install ${((performance.now() - tp) / 1000).toFixed(1)} s, ` +
      `node_modules ${(du(join(consumer, 'node_modules')) / 1e6).toFixed(1)} MB with it`,
  )
  // pixi's declarations name DOM types (canvas, WebGL): a browser project's lib
  const render = compile('render.ts', ['ES2022', 'DOM', 'DOM.Iterable'])
  if (render.status !== 0)
    fail(`render.ts does not compile with pixi.js installed:\n${render.stdout}${render.stderr}`)
  console.log('test:package: bitphys/render type-checks against pixi.js')
  console.log(`test:package: passed in ${((performance.now() - t0) / 1000).toFixed(1)} s`)
} finally {
  rmSync(tmp, { recursive: true, force: true })
}
