/**
 * Throughput vs peer engines: the same scene descriptions (bench/lib/scenes.js) built by every
 * adapter in bench/peers/, stepped at dt = 1/60 with sleeping off, in this one process. Reports
 * ms/step (median and range of ≥ 3 runs after a warm-up) and each scene's quality figure, so a
 * fast engine that collapses the pyramid or lets circles escape shows it in the same row.
 */
import { machineInfo, medianOfKeys, timeRuns, writeResult } from './lib/harness.js'
import { jointGrid, pendulums, pyramid, rain } from './lib/scenes.js'
import { ENGINES, initEngines } from './peers/index.js'

/**
 * @typedef {object} BenchOptions
 * @property {boolean} [quick]   the < 2 minute subset
 * @property {boolean} [tiny]    a few steps of tiny scenes (the smoke test)
 * @property {string} [outDir]   where to write JSON (default bench/results)
 * @property {boolean} [write]   write the JSON file (default true)
 */

/**
 * Scene list and step counts per mode (every engine runs the same count, 3 runs + a warm-up, so
 * the slowest peer sets the budget). Pyramid 20 runs 10 s (the standard drift window), pyramid 60
 * 5 s; rain 1000 5 s (everything has landed), rain 4000 4 s (its top row, 83 m up, lands at about
 * 4.1 s, so most of the pile is in contact); the joint grid 2 s (its worst stretch comes as it
 * first swings); pendulums 10 s.
 * @param {BenchOptions} o
 * @returns {{ desc: import('./lib/scenes.js').SceneDesc, steps: number, label: string }[]}
 */
export function throughputCases(o) {
  if (o.tiny) {
    return [
      { desc: pyramid(3), steps: 5, label: 'pyramid 3' },
      { desc: rain(20), steps: 5, label: 'rain 20' },
      { desc: jointGrid(4), steps: 5, label: 'joint grid 4×4' },
      { desc: pendulums(3), steps: 5, label: 'pendulums 3' },
    ]
  }
  if (o.quick) {
    return [
      { desc: pyramid(20), steps: 120, label: 'pyramid 20' },
      { desc: rain(1000), steps: 90, label: 'rain 1000' },
      { desc: jointGrid(20), steps: 30, label: 'joint grid 20×20' },
      { desc: pendulums(300), steps: 30, label: 'pendulums 300' },
    ]
  }
  return [
    { desc: pyramid(20), steps: 600, label: 'pyramid 20' },
    { desc: pyramid(60), steps: 300, label: 'pyramid 60' },
    { desc: rain(1000), steps: 300, label: 'rain 1000' },
    { desc: rain(4000), steps: 240, label: 'rain 4000' },
    { desc: jointGrid(100), steps: 120, label: 'joint grid 100×100' },
    { desc: pendulums(1000), steps: 600, label: 'pendulums 1000' },
  ]
}

/**
 * @param {BenchOptions} [o]
 * @returns {Promise<Record<string, any>>}
 */
export async function run(o = {}) {
  const machine = machineInfo()
  await initEngines()
  const build = { dt: 1 / 60, substeps: 4, sleep: false }
  const runs = o.tiny ? 1 : 3
  const scenes = []
  for (const c of throughputCases(o)) {
    const rows = []
    for (const eng of ENGINES) {
      const state = new Float64Array(6 * c.desc.bodies.length)
      const r = timeRuns(
        () => {
          const b = eng.build(c.desc, build)
          return {
            step: b.step,
            quality: () => {
              b.read(state)
              return c.desc.quality(state, c.desc)
            },
            dispose: b.dispose,
          }
        },
        {
          steps: c.steps,
          runs,
          warmup: o.tiny ? 0 : 1,
          warmupSteps: Math.min(60, c.steps),
          budgetMs: o.tiny ? undefined : o.quick ? 12000 : 120000,
        },
      )
      rows.push({
        engine: eng.name,
        version: eng.version,
        msPerStep: r.msPerStep,
        steps: r.steps,
        truncated: r.truncated,
        quality: medianOfKeys(r.quality),
        qualityRuns: r.quality,
      })
      if (!o.tiny) {
        const q = Object.entries(medianOfKeys(r.quality))
          .map(([k, v]) => `${k} ${Number(v.toPrecision(3))}`)
          .join(', ')
        console.log(
          `  ${c.label.padEnd(20)} ${eng.name.padEnd(16)} ${r.msPerStep.median.toFixed(2).padStart(8)} ms/step  ${q}`,
        )
      }
    }
    scenes.push({
      scene: c.desc.name,
      label: c.label,
      bodies: c.desc.bodies.length,
      joints: c.desc.joints.length,
      steps: c.steps,
      simulatedSeconds: c.steps * build.dt,
      runs,
      results: rows,
    })
    if (o.write !== false && !o.tiny)
      writeResult('throughput', { bench: 'throughput', partial: true, scenes }, o.outDir, machine)
  }
  const result = {
    bench: 'throughput',
    mode: o.tiny ? 'tiny' : o.quick ? 'quick' : 'full',
    settings: {
      ...build,
      note: 'same dt for every engine; timing covers only the steps, from a freshly built scene; quality read after the last step; an engine whose 3 runs would exceed the time budget (full 120 s, quick 12 s per scene) runs fewer steps and is marked truncated',
    },
    engines: ENGINES.map((e) => ({ name: e.name, version: e.version, settings: e.describe(build) })),
    scenes,
  }
  if (o.write !== false) writeResult('throughput', result, o.outDir, machine)
  return result
}
