/**
 * Per-system split of one bench scene: time and bytes allocated per step, system by system.
 *
 *   node bench/split.js pyramid:60 [steps]          e.g. jointGrid:100, rain:4000 (default 600 steps)
 *   node bench/split.js pyramid:20 600 --alloc      bytes allocated per step and per system
 *
 * The scene is a bench/lib/scenes.js description built by the bitphys adapter (dt 1/60,
 * 4 substeps, sleeping off), stepped `steps` times; the figures are over the last half (the
 * settled window). Time: settings.profile's per-task ms (src/loop.js), averaged, beside the mean
 * and median of the whole step timed without the profile. Allocation: each pipeline task is
 * wrapped (here, in the bench only) by two reads of process.memoryUsage().heapUsed; the young
 * generation grows by exactly what a call allocates unless a collection runs in between, and such
 * samples (negative) are dropped. The wrapper's own cost (calibrated on an empty function) is
 * taken off. The node process is restarted with a 64 MB young generation so collections are
 * rare. A steady state that allocates nothing reads 0 B per step for every solver stage.
 */
import { spawnSync } from 'node:child_process'
import { fileURLToPath } from 'node:url'
import os from 'node:os'
import * as scenes from './lib/scenes.js'
import { bitphys } from './peers/bitphys.js'

const FLAG = '--min-semi-space-size=64'

function main() {
  if (!process.execArgv.includes(FLAG)) {
    const r = spawnSync(
      process.execPath,
      [FLAG, '--max-semi-space-size=64', fileURLToPath(import.meta.url), ...process.argv.slice(2)],
      { stdio: 'inherit' },
    )
    process.exit(r.status ?? 1)
  }
  const args = process.argv.slice(2).filter((a) => !a.startsWith('--'))
  const alloc = process.argv.includes('--alloc')
  const spec = args[0] ?? 'pyramid:20'
  const steps = Number(args[1] ?? 600)
  const [fn, ...rest] = spec.split(':')
  const make = /** @type {Record<string, (...a: number[]) => import('./lib/scenes.js').SceneDesc>} */ (
    /** @type {unknown} */ (scenes)
  )[fn]
  if (typeof make !== 'function') throw new Error(`bench/split: unknown scene '${fn}'`)
  const desc = make(...rest.map(Number))
  const settled = Math.floor(steps / 2)

  // the whole step, unprofiled
  {
    const b = bitphys.build(desc, {})
    const times = []
    for (let i = 0; i < steps; i++) {
      const t = performance.now()
      b.step()
      times.push(performance.now() - t)
    }
    const last = times.slice(steps - settled)
    const sorted = [...times].sort((x, y) => x - y)
    const mean = last.reduce((s, x) => s + x, 0) / last.length
    console.log(
      `${spec}: ${steps} steps, median ${sorted[steps >> 1].toFixed(3)} ms/step, settled mean ${mean.toFixed(3)} ms (load ${os.loadavg()[0].toFixed(2)})`,
    )
  }

  const b = bitphys.build(desc, {})
  const world = b.world
  const schedule = /** @type {import('../src/pipeline.js').Pipeline} */ (world.pipeline).schedule
  /** @type {Record<string, number>} */
  const sum = {}
  /** @type {Record<string, number>} */
  const bytes = {}
  /** @type {Record<string, number>} */
  const samples = {}
  let measuring = false
  let overhead = 0
  if (alloc) {
    const probe = () => {}
    const d = []
    for (let i = 0; i < 2000; i++) {
      const a = process.memoryUsage().heapUsed
      probe()
      d.push(process.memoryUsage().heapUsed - a)
    }
    overhead = d.sort((x, y) => x - y)[d.length >> 1]
    for (const seg of schedule) {
      for (const task of seg.tasks) {
        const inner = task.fn
        const name = task.name
        bytes[name] = 0
        samples[name] = 0
        task.fn = (w, h) => {
          const a = process.memoryUsage().heapUsed
          inner(w, h)
          const dlt = process.memoryUsage().heapUsed - a - overhead
          if (measuring && dlt >= 0) {
            bytes[name] += dlt
            samples[name]++
          }
        }
      }
    }
  } else world.settings.profile = true
  let whole = 0
  let wholeN = 0
  for (let i = 0; i < steps; i++) {
    measuring = i >= steps - settled
    const a = alloc ? process.memoryUsage().heapUsed : 0
    b.step()
    if (alloc && measuring) {
      const dlt = process.memoryUsage().heapUsed - a - overhead
      if (dlt >= 0) {
        whole += dlt
        wholeN++
      }
    }
    if (!alloc && measuring) for (const [k, v] of Object.entries(world.profile)) sum[k] = (sum[k] ?? 0) + v
  }
  if (alloc) {
    console.log(`bytes allocated per step over the last ${settled} steps (wrapper cost ${overhead} B taken off):`)
    console.log(`  ${'whole step'.padEnd(28)} ${(whole / Math.max(1, wholeN)).toFixed(0).padStart(9)} B`)
    for (const [k, v] of Object.entries(bytes)) {
      // per step: a substep task runs `substeps` times a step; samples count calls
      const calls = samples[k] / Math.max(1, wholeN)
      console.log(`  ${k.padEnd(28)} ${((v / Math.max(1, samples[k])) * calls).toFixed(0).padStart(9)} B`)
    }
  } else {
    console.log(`profile, mean ms per step over the last ${settled} steps:`)
    for (const [k, v] of Object.entries(sum)) {
      if (v / settled >= 0.005) console.log(`  ${k.padEnd(28)} ${(v / settled).toFixed(3).padStart(8)}`)
    }
  }
}

main()
