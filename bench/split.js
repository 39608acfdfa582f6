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
 * wrapped (here, in the bench only) by two readings of the young generation's used size
 * (v8.getHeapSpaceStatistics), which grows by what the call allocates; the reading's own cost,
 * the smallest growth seen across all calls, is taken off, and a call during which a collection
 * ran (negative growth; rare, as the process is restarted with a 64 MB young generation) is
 * dropped. A stage that allocates nothing reads 0 B per step, give or take the readings' jitter
 * of 16–32 B on a few calls.
 */
import { spawnSync } from 'node:child_process'
import { fileURLToPath } from 'node:url'
import os from 'node:os'
import v8 from 'node:v8'
import * as scenes from './lib/scenes.js'
import { bitphys } from './peers/bitphys.js'

const FLAG = '--min-semi-space-size=64'

/** Bytes in use in V8's young generation (where a step's short-lived objects are allocated). */
function newSpaceUsed() {
  for (const sp of v8.getHeapSpaceStatistics()) if (sp.space_name === 'new_space') return sp.space_used_size
  return 0
}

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

  // the whole step, unprofiled (not in --alloc mode: one world per process, so the allocation
  // figures are those of code the JIT trained on that world alone)
  if (!alloc) {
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
  if (alloc) {
    const schedule = /** @type {import('../src/pipeline.js').Pipeline} */ (world.pipeline).schedule
    const { substeps } = world.settings
    /** @type {{ name: string, perStep: number, deltas: number[] }[]} */
    const tasks = []
    let measuring = false
    for (const seg of schedule) {
      for (const task of seg.tasks) {
        const inner = task.fn
        const rec = {
          name: task.name,
          perStep: seg.repeat ? substeps : 1,
          deltas: /** @type {number[]} */ ([]),
        }
        tasks.push(rec)
        // bench-only wrapper: the young generation's growth across one call
        task.fn = (w, h) => {
          const a = newSpaceUsed()
          inner(w, h)
          const d = newSpaceUsed() - a
          if (measuring) rec.deltas.push(d)
        }
      }
    }
    for (let i = 0; i < steps; i++) {
      measuring = i >= steps - settled
      b.step()
    }
    // the reading's own cost: the smallest growth seen across any call (a task that allocates
    // nothing); a collection in between reads negative and is dropped
    let floor = Number.POSITIVE_INFINITY
    for (const t of tasks) for (const d of t.deltas) if (d >= 0 && d < floor) floor = d
    console.log(
      `${spec}: bytes allocated per step over the last ${settled} of ${steps} steps (the reading's own ${floor} B per call taken off; load ${os.loadavg()[0].toFixed(2)}):`,
    )
    const rows = tasks.map((t) => {
      const ok = t.deltas.filter((d) => d >= 0).map((d) => d - floor)
      const mean = ok.reduce((s, d) => s + d, 0) / Math.max(1, ok.length)
      return { t, mean, sorted: ok.sort((x, y) => x - y) }
    })
    const total = rows.reduce((s, r) => s + r.mean * r.t.perStep, 0)
    const solver = rows
      .filter((r) => r.t.name !== 'detectContacts')
      .reduce((s, r) => s + r.mean * r.t.perStep, 0)
    console.log(`  ${'all tasks'.padEnd(28)} ${total.toFixed(0).padStart(9)} B`)
    console.log(`  ${'all but detectContacts'.padEnd(28)} ${solver.toFixed(0).padStart(9)} B`)
    for (const { t, mean, sorted } of rows) {
      console.log(
        `  ${t.name.padEnd(28)} ${(mean * t.perStep).toFixed(0).padStart(9)} B   (median call ${sorted[sorted.length >> 1] ?? 0} B)`,
      )
    }
    return
  }
  world.settings.profile = true
  /** @type {Record<string, number>} */
  const sum = {}
  for (let i = 0; i < steps; i++) {
    b.step()
    if (i >= steps - settled) for (const [k, v] of Object.entries(world.profile)) sum[k] = (sum[k] ?? 0) + v
  }
  console.log(`profile, mean ms per step over the last ${settled} steps:`)
  for (const [k, v] of Object.entries(sum)) {
    if (v / settled >= 0.005) console.log(`  ${k.padEnd(28)} ${(v / settled).toFixed(3).padStart(8)}`)
  }
}

main()
