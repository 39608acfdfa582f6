/**
 * `npm test`: every check, in three phases, the independent ones side by side.
 *
 *   1. the bench's peer engines installed (bench/deps.js, when missing) beside lint;
 *   2. the headless Vitest suite, and beside it typecheck (one tsc process) and the package check
 *      (test/package/run.js: mostly npm packing and installing into a scratch folder);
 *   3. the browser suite (it needs both cores: Chromium draws in software here).
 *
 * Each task's output is printed whole when it ends (Vitest's stays live: it is the long one), so
 * two tasks' lines never interleave. A failed phase stops the run with the failing tasks named;
 * the exit code is 1 then.
 */
import { spawn } from 'node:child_process'

const npm = process.platform === 'win32' ? 'npm.cmd' : 'npm'

/**
 * @typedef {{ name: string, args: string[], live?: boolean }} Task
 */

/** @type {Task[][]} */
const PHASES = [
  [
    // the bench's peer engines (bench/deps.js) first: typecheck and the headless suite both need
    // them, and two installs into bench/node_modules at once would collide
    { name: 'bench deps', args: ['run', 'bench:deps'] },
    { name: 'lint', args: ['run', 'lint'] },
  ],
  [
    { name: 'unit', args: ['run', 'test:unit'], live: true },
    { name: 'typecheck', args: ['run', 'typecheck'] },
    { name: 'package', args: ['run', 'test:package'] },
  ],
  [{ name: 'e2e', args: ['run', 'test:e2e'], live: true }],
]

/**
 * Run one task; resolve with its exit code once it ends (its buffered output printed then).
 * @param {Task} t @returns {Promise<number>}
 */
function run(t) {
  return new Promise((resolve) => {
    const t0 = performance.now()
    const child = spawn(npm, t.args, { stdio: t.live ? 'inherit' : ['ignore', 'pipe', 'pipe'] })
    /** @type {Buffer[]} */
    const out = []
    child.stdout?.on('data', (d) => out.push(d))
    child.stderr?.on('data', (d) => out.push(d))
    child.on('close', (code, signal) => {
      if (!t.live) process.stdout.write(Buffer.concat(out))
      const s = ((performance.now() - t0) / 1000).toFixed(1)
      console.log(`test: ${t.name} ${code === 0 ? 'passed' : `failed (${code ?? signal})`} in ${s} s`)
      resolve(code ?? 1)
    })
  })
}

for (const phase of PHASES) {
  const codes = await Promise.all(phase.map(run))
  const failed = phase.filter((_, i) => codes[i] !== 0).map((t) => t.name)
  if (failed.length) {
    console.error(`test: stopped: ${failed.join(', ')} failed`)
    process.exit(1)
  }
}
