/**
 * Turn bench/results/*.json into SVG plots, bench/results/summary.md (every table) and
 * bench/results/headline.md (the short table the README shows). Reads whatever result files
 * exist, so `--only` runs still refresh a complete summary from earlier results.
 */
import { existsSync, readFileSync, writeFileSync } from 'node:fs'
import { join } from 'node:path'
import { RESULTS_DIR, sig, spread } from './lib/harness.js'
import { barChart, lineChart } from './lib/plot.js'

/** Rapier's two builds, by adapter name (bench/peers/rapier.js). */
const SIMD = 'rapier2d-simd-compat'
const PLAIN = 'rapier2d-compat'

/** @param {string} name @param {string} dir @returns {any} */
function load(name, dir) {
  const p = join(dir, `${name}.json`)
  return existsSync(p) ? JSON.parse(readFileSync(p, 'utf8')) : null
}

/** JSON stores ±Infinity/NaN as strings. @param {unknown} v @returns {number} */
const num = (v) => (typeof v === 'number' ? v : Number(v))

/** @param {number} x @returns {string} */
const pct = (x) => (Number.isFinite(x) ? `${sig(100 * x, 3)}%` : String(x))

/** @param {any} m @returns {string} */
function machineLine(m) {
  if (!m) return ''
  return `${m.cpu}, ${m.cores} cores, Node ${m.node}, ${m.date.slice(0, 16).replace('T', ' ')} UTC, ${provenance(m)}, load average ${m.loadAverage?.join(' / ') ?? '?'}`
}

/** Commit and tree state of one result file. @param {any} m @returns {string} */
function provenance(m) {
  if (!m) return 'no result'
  return `commit ${String(m.commit).slice(0, 7)} ${m.dirty === false ? '(clean tree)' : '(**dirty tree: uncommitted changes**)'}`
}

/** The headline timing of a throughput row: median single step, or the old mean. @param {any} r */
const allMs = (r) => num((r.medianStep ?? r.msPerStep).median)
/** Mean of the last half of the steps (absent in results older than the settled window). @param {any} r */
const settledMs = (r) => num(r.settled?.median)
/** Median single step of the last half. @param {any} r */
const settledMedMs = (r) => num(r.settledMedian?.median)

/**
 * Ratio of row r's time to row ref's (window `key` of mergeRounds's per-round figures: 'all',
 * 'settled', 'settledMedian'): the median over the rounds both ran of the same-round ratio, so a
 * drift of the shared machine between rounds cancels. Results from before the rounds (no
 * `rounds`) give the ratio of the medians.
 * @param {any} r @param {any} ref @param {'all' | 'settled' | 'settledMedian'} key
 */
export function pairedRatio(r, ref, key) {
  if (r.rounds && ref.rounds) {
    /** @type {number[]} */
    const q = []
    for (const x of r.rounds) {
      const y = ref.rounds.find((/** @type {any} */ z) => z.round === x.round)
      if (y) q.push(num(x[key]) / num(y[key]))
    }
    if (q.length > 0) return spread(q).median
  }
  const pick = key === 'all' ? allMs : key === 'settled' ? settledMs : settledMedMs
  return pick(r) / pick(ref)
}

/** Quality figure of a throughput row in words. @param {string} scene @param {Record<string, any>} q */
function qualityText(scene, q) {
  if (scene.startsWith('pyramid'))
    return `drift ${sig(num(q.maxDrift) * 100, 3)} cm${num(q.fallen) ? `, ${q.fallen} fell` : ''}`
  if (scene.startsWith('rain')) return `${q.escaped} escaped${num(q.nan) ? `, ${q.nan} NaN` : ''}`
  // the deep pile still settling: its kinetic energy left after 10 s says how far it settled
  if (scene.startsWith('discPile'))
    return `${q.escaped} escaped${num(q.nan) ? `, ${q.nan} NaN` : ''}, KE ${sig(num(q.kineticEnergy), 2)} J`
  if (scene.startsWith('jointGrid')) return `stretch ${sig(num(q.maxStretch) * 100, 3)} cm`
  if (scene.startsWith('pendulums')) return `energy ${pct(num(q.meanEnergyChange))}`
  return JSON.stringify(q)
}

/**
 * Smallest ratio, over the points of `slow`, of its error to the error `fast` reaches in the same
 * run time: "at equal run time, fast's error is at least N× below slow's". fast's error at time t
 * is interpolated log–log between its neighbouring points, or extrapolated from its nearest two
 * points when t lies at most 2× outside fast's range (beyond that the point is not compared).
 * @param {any[]} slow @param {any[]} fast @param {string} key
 * @returns {number} NaN when no point could be compared
 */
export function equalTimeRatio(slow, fast, key) {
  let worst = Number.POSITIVE_INFINITY
  const f = fast
    .map((p) => ({ t: num(p.msPerSimSecond), e: Math.abs(num(p.errors[key])) }))
    .filter((p) => Number.isFinite(p.e) && p.e > 0 && p.t > 0)
    .sort((a, b) => a.t - b.t)
  if (f.length === 0) return Number.NaN
  for (const p of slow) {
    const t = num(p.msPerSimSecond),
      e = Math.abs(num(p.errors[key]))
    if (!Number.isFinite(e) || !(t > 0)) continue // a diverged slow point has no finite ratio
    let i = f.findIndex((q) => q.t >= t)
    if (i < 0) {
      if (t > 2 * f[f.length - 1].t) continue
      i = f.length - 1
    } else if (i === 0 && t < f[0].t / 2) continue
    let est
    if (f.length === 1) est = f[0].e
    else {
      const j = Math.max(1, i)
      const a = f[j - 1],
        b = f[j]
      const u = Math.log(t / a.t) / Math.log(b.t / a.t)
      est = Math.exp(Math.log(a.e) + u * Math.log(b.e / a.e))
    }
    worst = Math.min(worst, e / est)
  }
  return Number.isFinite(worst) ? worst : Number.NaN
}

/**
 * @param {{ dir?: string, log?: boolean }} [o]
 * @returns {{ summary: string, headline: string, plots: string[] }}
 */
export function report(o = {}) {
  const dir = o.dir ?? RESULTS_DIR
  const tp = load('throughput', dir)
  const sc = load('scaling', dir)
  // the ratios' reference: Rapier's SIMD build (what most Rapier users install), or its plain
  // build in results measured before the SIMD build was a peer
  const REF = tp?.engines?.some((/** @type {any} */ e) => e.name === SIMD) ? SIMD : PLAIN
  const refLabel = REF === SIMD ? 'Rapier SIMD' : 'Rapier'
  const wp = load('work-precision', dir)
  const st = load('stability', dir)
  const sk = load('skip', dir)
  /** @type {string[]} */
  const plots = []
  /** @type {string[]} */
  const md = [
    '# bitphys benchmarks',
    '',
    'Generated by `npm run bench` (bench/run.js); do not edit by hand.',
    '',
  ]
  /** @type {string[]} */
  const head = []
  /** @type {string[]} */
  const targets = []

  if (tp && !tp.engines) {
    // an interrupted run: rows written so far, no engine table
    tp.mode = 'partial (interrupted)'
    const names = [
      ...new Set(
        tp.scenes.flatMap((/** @type {any} */ s) => s.results.map((/** @type {any} */ r) => r.engine)),
      ),
    ]
    tp.engines = names.map((name) => ({ name, version: '', settings: '(interrupted run)' }))
  }
  if (tp) {
    md.push('## Throughput vs peer engines', '', machineLine(tp.machine), '')
    md.push(
      `Mode ${tp.mode}; dt 1/60 s for every engine, sleeping off; each engine × scene timed in a node process of its own (bench/lib/child.js), after a warm-up, from a freshly built scene. Cells: **all** = median single step over all N steps / settled mean = mean of the last N/2 steps / settled median = their median single step (a pause of the shared machine moves the mean, not the medians), each the median of up to ${tp.scenes[0]?.runs} ${tp.scenes[0]?.results?.[0]?.rounds ? 'rounds (every engine once per round, each in a fresh process, the order reversed in every other round; fewer for a slow engine: the rounds are shown)' : 'runs (fewer for a slow engine: the runs are shown)'}, (min–max of "all" over them); quality read after the last step.`,
      '',
    )
    md.push('| engine | settings |', '|---|---|')
    for (const e of tp.engines) md.push(`| ${e.name} ${e.version} | ${e.settings} |`)
    md.push('')
    const engines = tp.engines.map((/** @type {any} */ e) => e.name)
    md.push(
      `| scene (bodies, steps) | ${engines.join(' | ')} |`,
      `|---|${engines.map(() => '---').join('|')}|`,
    )
    /** @type {{ group: string, bar: string, value: number, note?: string }[]} */
    const bars = []
    for (const s of tp.scenes) {
      const cells = engines.map((/** @type {string} */ name) => {
        const r = s.results.find((/** @type {any} */ x) => x.engine === name)
        if (!r) return '—'
        bars.push({
          group: s.label,
          bar: name,
          value: allMs(r),
          note: qualityText(s.scene, r.quality),
        })
        const cut = r.truncated ? ` (only ${r.steps} steps: time budget)` : ''
        const spreadAll = r.medianStep ?? r.msPerStep
        const runs =
          r.runs !== undefined && r.runs !== s.runs ? `, ${r.runs} run${r.runs > 1 ? 's' : ''}` : ''
        return `**${sig(allMs(r))}** / ${sig(settledMs(r))} / ${sig(settledMedMs(r))} (${sig(num(spreadAll.min))}–${sig(num(spreadAll.max))}${runs}) · ${qualityText(s.scene, r.quality)}${cut}`
      })
      md.push(`| ${s.label} (${s.bodies}, ${s.steps}) | ${cells.join(' | ')} |`)
    }
    md.push('')
    md.push(
      `Ratios to ${refLabel} (engine ms/step ÷ ${REF} ms/step: all / settled mean / settled median, each the median over the rounds of the same-round ratio; < 1 means faster than ${refLabel}):`,
      '',
    )
    md.push(`| scene | ${engines.join(' | ')} |`, `|---|${engines.map(() => '---').join('|')}|`)
    for (const s of tp.scenes) {
      const ra = s.results.find((/** @type {any} */ x) => x.engine === REF)
      const cells = engines.map((/** @type {string} */ name) => {
        const r = s.results.find((/** @type {any} */ x) => x.engine === name)
        return r && ra
          ? `${sig(pairedRatio(r, ra, 'all'), 2)} / ${sig(pairedRatio(r, ra, 'settled'), 2)} / ${sig(pairedRatio(r, ra, 'settledMedian'), 2)}`
          : '—'
      })
      md.push(`| ${s.label} | ${cells.join(' | ')} |`)
    }
    md.push('')
    const oc = tp.orderCheck
    if (oc) {
      md.push(
        `Order check: ${oc.scene} timed twice, engines in the order ${oc.firstOrder.join(', ')} and then reversed; ms/step ${oc.rows.map((/** @type {any} */ r) => `${r.engine} ${sig(num(r.firstPass))} vs ${sig(num(r.reversedPass))}`).join(', ')}; largest difference ${pct(num(oc.maxRelDiff))}; rule: ${oc.rule}: ${
          oc.agree
            ? 'agree (the order does not matter)'
            : `**differ beyond the noise** for ${oc.rows
                .filter((/** @type {any} */ r) => !r.agree)
                .map((/** @type {any} */ r) => r.engine)
                .join(', ')}`
        }.`,
        '',
      )
    }
    const svg = 'throughput.svg'
    barChart(join(dir, svg), bars, {
      title: 'Throughput: ms per step (log), dt 1/60, sleeping off',
      x: 'ms/step (median) →',
      subtitle: `${tp.mode} mode · ${machineLine(tp.machine).split(', commit')[0]}`,
    })
    plots.push(svg)
    md.push(`![throughput](${svg})`, '')

    head.push('| scene | ' + engines.join(' | ') + ' |', `|---|${engines.map(() => '---').join('|')}|`)
    for (const s of tp.scenes) {
      const ra = s.results.find((/** @type {any} */ x) => x.engine === REF)
      const cells = engines.map((/** @type {string} */ name) => {
        const r = s.results.find((/** @type {any} */ x) => x.engine === name)
        const vsRapier =
          ra && r && name !== ra.engine ? ` (${sig(pairedRatio(r, ra, 'all'), 2)}× ${refLabel})` : ''
        return r
          ? `${sig(allMs(r))} / ${sig(settledMs(r))} / ${sig(settledMedMs(r))} ms${vsRapier} · ${qualityText(s.scene, r.quality)}${r.truncated ? ` (${r.steps} steps)` : ''}`
          : '—'
      })
      head.push(`| ${s.label} | ${cells.join(' | ')} |`)
    }
    head.push('')
    if (oc)
      head.push(
        `Each engine × scene ran in its own process; ${oc.scene} re-run with the engines in reverse order differs by at most ${pct(num(oc.maxRelDiff))} (${oc.agree ? 'within the runs’ own spread' : '**beyond the runs’ own spread: a noisy machine**'}).`,
        '',
      )
    // issue 33: Rapier SIMD ÷ bitphys ≥ 1 in both windows (same-round pairs), within 3× of Box2D
    // v3 in C on one thread (the issue's figures, measured beside Rapier SIMD on a quiet machine)
    /** @type {Record<string, number>} */
    const BOX2D_C = { pyramid20: 0.074, pyramid60: 0.67, rain1000: 0.144, discPile4000: 1.38 }
    for (const s of tp.scenes) {
      const b = s.results.find((/** @type {any} */ x) => x.engine === 'bitphys')
      const ra = s.results.find((/** @type {any} */ x) => x.engine === REF)
      if (!b || !ra) continue
      const all = pairedRatio(ra, b, 'all'),
        late = pairedRatio(ra, b, 'settled')
      const c = BOX2D_C[s.scene]
      targets.push(
        `- ${s.label}: ${refLabel}/bitphys ${sig(all, 3)} all steps, ${sig(late, 3)} last ${s.settledSteps} (target ≥ 1: ${all >= 1 && late >= 1 ? 'met' : 'missed'}; stretch 1.5: ${all >= 1.5 && late >= 1.5 ? 'met' : 'missed'})` +
          (c
            ? `; ${sig(allMs(b) / c, 2)}× Box2D v3 C's ${c} ms/step (target ≤ 3: ${allMs(b) / c <= 3 ? 'met' : 'missed'})`
            : ''),
      )
      if (s.scene.startsWith('pyramid')) {
        const drifts = s.results.map((/** @type {any} */ r) => ({ n: r.engine, d: num(r.quality.maxDrift) }))
        const mine = drifts.find((/** @type {any} */ d) => d.n === 'bitphys')?.d ?? Number.NaN
        const best = Math.min(
          ...drifts.filter((/** @type {any} */ d) => d.n !== 'bitphys').map((/** @type {any} */ d) => d.d),
        )
        targets.push(
          `  - drift ${sig(mine * 100)} cm vs best peer ${sig(best * 100)} cm (no worse: ${mine <= best ? 'met' : 'missed'})`,
        )
      }
    }
  }

  if (sc) scalingSection(sc, dir, md, head, targets, plots)

  if (wp) {
    md.push('## Work-precision', '', machineLine(wp.machine), '')
    md.push(
      'Run time is wall ms per simulated second per copy (timed on a batch of identical copies, median of 3); error from an untimed single copy. Lines: integrators (or engines); points: dt (or substeps / steps per orbit).',
      '',
    )
    const D = wp.diagrams
    /** @type {[string, string, string, string][]} */
    const charts = [
      [
        'pendulum60',
        'maxAngleError',
        'Pendulum θ0 = 60°: max angle error over 10 periods',
        'max |θ − θexact| (rad)',
      ],
      ['pendulum60', 'maxEnergyDrift', 'Pendulum θ0 = 60°: max energy drift over 10 periods', 'max |ΔE/E0|'],
      [
        'pendulum150',
        'maxAngleError',
        'Pendulum θ0 = 150°: max angle error over 10 periods',
        'max |θ − θexact| (rad)',
      ],
      [
        'pendulum150',
        'maxEnergyDrift',
        'Pendulum θ0 = 150°: max energy drift over 10 periods',
        'max |ΔE/E0|',
      ],
      ['spring', 'maxRelError', 'Harmonic spring vs 0.5·cos(2πt), 10 s', 'max |x − xexact| / amplitude'],
      [
        'rope',
        'maxPositionError',
        'Rope self-convergence (20 links): vs the same code with RK4 at 1/16 of the finest step (not an independent reference), 3 s',
        'max particle position error (m)',
      ],
      ['kepler', 'maxEnergyDrift', 'Kepler orbit e = 0.5, 100 orbits: energy drift', 'max |ΔE/E0|'],
      [
        'kepler',
        'positionErrorAfter',
        'Kepler orbit e = 0.5: position error after 100 orbits (period/phase)',
        '|r(100T) − r_p| / a',
      ],
      [
        'rigidPendulum',
        'maxAngleError',
        'Rigid-body pendulum (distance joint), θ0 = 60°, every engine at k = 1, 2, 4, 8 sub-steps per 1/60 s: max angle error',
        'max |θ − θexact| (rad)',
      ],
      [
        'rigidPendulum',
        'energyChange',
        'Rigid-body pendulum, k = 1, 2, 4, 8 sub-steps per frame: |energy change| after 60 s',
        '|ΔE/E0|',
      ],
      [
        'rigidPendulum',
        'periodError',
        'Rigid-body pendulum, k = 1, 2, 4, 8 sub-steps per frame: |period error|',
        '|ΔT/T|',
      ],
    ]
    for (const [id, key, title, ylabel] of charts) {
      const series = D[id]
      if (!series) continue
      const data = series.flatMap((/** @type {any} */ s) =>
        s.points.map((/** @type {any} */ p) => ({
          series: s.name,
          x: num(p.msPerSimSecond),
          y: Math.abs(num(p.errors[key])),
          label: p.label,
        })),
      )
      const file = `wp-${id}-${key}.svg`
      lineChart(join(dir, file), data, {
        title,
        x: 'run time: ms per simulated second →',
        y: `↑ ${ylabel}`,
        subtitle: `${wp.mode} mode · commit ${wp.machine.commit.slice(0, 7)}`,
      })
      plots.push(file)
      md.push(`### ${title}`, '', `![${id} ${key}](${file})`, '')
      md.push('| series | point | ms/sim s | error |', '|---|---|---|---|')
      for (const s of series)
        for (const p of s.points)
          md.push(`| ${s.name} | ${p.label} | ${sig(num(p.msPerSimSecond))} | ${sig(num(p.errors[key]))} |`)
      md.push('')
    }
    const rp = D.rigidPendulum
    if (rp) {
      md.push('### Rigid-body pendulum on the solver (θ0 = 60°, L = 2 m, frame dt 1/60)', '')
      md.push(
        `Every engine at k sub-steps per frame (step h = 1/(60k)): ${wp.settings.rigidPendulum.sweep ?? 'bitphys substeps; peers at defaults'}.`,
        '',
      )
      md.push(
        '| engine | setting | h | energy change | period error | max angle error (rad) | ms/sim s per pendulum |',
        '|---|---|---|---|---|---|---|',
      )
      for (const s of rp)
        for (const p of s.points)
          md.push(
            `| ${s.name} | ${p.label} | ${p.h ? `1/${Math.round(1 / p.h)}` : '—'} | ${pct(num(p.errors.energyChange))} | ${pct(num(p.errors.periodError))} | ${sig(num(p.errors.maxAngleError))} | ${sig(num(p.msPerSimSecond))} |`,
          )
      md.push('')
      /** @param {any} s @param {number} k */
      const at = (s, k) => s.points.find((/** @type {any} */ p) => p.param === k)
      const b4 = at(
        rp.find((/** @type {any} */ s) => s.name === 'bitphys'),
        4,
      )
      if (b4) {
        const e = Math.abs(num(b4.errors.energyChange)),
          t = Math.abs(num(b4.errors.periodError))
        targets.push(
          `- rigid-body pendulum (4 substeps, ${wp.settings.rigidPendulum.seconds} s): energy change ${pct(num(b4.errors.energyChange))} (target < 0.29%: ${e < 0.0029 ? 'met' : 'missed'}), period error ${pct(num(b4.errors.periodError))} (target < 0.0074%: ${t < 0.000074 ? 'met' : 'missed'})`,
        )
      }
      /** @param {number} k */
      const line = (k) =>
        rp
          .map((/** @type {any} */ s) => {
            const p = at(s, k)
            return p ? `${s.name} ${pct(num(p.errors.energyChange))}` : null
          })
          .filter(Boolean)
          .join(', ')
      const ks = [1, 4].filter((k) => rp.some((/** @type {any} */ s) => at(s, k)))
      const text = ks.map((k) => `k = ${k} (h = 1/${60 * k}): ${line(k)}`).join('; ')
      if (text) {
        targets.push(`  - energy change at equal step sizes, every engine: ${text}`)
        head.push(
          `Rigid-body pendulum (θ0 60°, ${wp.settings.rigidPendulum.seconds} s), energy change with every engine at the same step h (bitphys substeps, peers k × step(dt/k)): ${text}.`,
          '',
        )
      }
    }
    for (const id of ['pendulum60', 'pendulum150']) {
      const s = D[id]
      if (!s) continue
      /** @param {string} n */
      const pts = (n) => s.find((/** @type {any} */ x) => x.name === n)?.points ?? []
      const rk = equalTimeRatio(pts('euler'), pts('rk4'), 'maxAngleError')
      const vv = equalTimeRatio(pts('euler'), pts('verlet'), 'maxAngleError')
      const best = Math.max(rk, vv)
      targets.push(
        `- ${id}: at equal run time, Euler's angle error ÷ RK4's ≥ ${sig(rk)}×, ÷ Verlet's ≥ ${sig(vv)}× (target ≥ 100× for RK4 or Verlet: ${best >= 100 ? 'met' : 'missed'})`,
      )
    }
    if (wp.verletHour) {
      const h = wp.verletHour
      targets.push(
        `- Verlet pendulum energy drift over ${h.seconds} s simulated: ${sig(num(h.maxEnergyDrift))} (target < 1e-3 over 1 h: ${h.pass ? (h.seconds >= 3600 ? 'met' : 'met for the shorter quick run') : 'missed'})`,
      )
    }
    md.push('Kepler (100 orbits) at 100 steps per orbit:', '')
    md.push('| integrator | energy drift | position error after 100 orbits |', '|---|---|---|')
    for (const s of D.kepler ?? []) {
      const p = s.points.find((/** @type {any} */ q) => q.param === 100) ?? s.points[0]
      md.push(
        `| ${s.name} | ${sig(num(p.errors.maxEnergyDrift))} | ${sig(num(p.errors.positionErrorAfter))} |`,
      )
    }
    md.push('')
  }

  if (st) {
    md.push('## Stability stress', '', machineLine(st.machine), '')
    /** @param {boolean} p */
    const pf = (p) => (p ? 'pass' : '**FAIL**')
    md.push('Largest stable ω·dt on a spring (bisection; bounded = |x| < 1000× the initial stretch):', '')
    md.push('| integrator | found | theory | result |', '|---|---|---|---|')
    for (const r of st.springLimits)
      md.push(
        `| ${r.integrator} | ${sig(num(r.limit), 4)}${r.limitAt10xSteps !== undefined ? ` (${r.steps} steps; ${sig(num(r.limitAt10xSteps), 3)} at 10× the steps)` : ''} | ${typeof r.theory === 'number' ? sig(r.theory, 4) : r.theory} | ${pf(r.pass)} |`,
      )
    md.push(
      '',
      "Rope (20 links of 0.1 kg, 60 Hz, 60 s): the largest k for which the rope hanging at rest, displaced by 1 µm, stays near rest (theory: ω_max·dt below the limit above, ω_max² = λ_max·k/m with λ_max = 3.977 for this chain), and, for information, the largest k the rope released horizontally survives (no linear bound applies to its large swing; a symplectic method's energy error drifts up sooner the stiffer the rope):",
      '',
    )
    md.push(
      '| integrator | k max, hanging (N/m) | theory | ω_max·dt at k max | result | k max, released (N/m) | ω_max·dt there |',
      '|---|---|---|---|---|---|---|',
    )
    /** @param {any} k */
    const kCell = (k) => (Number.isFinite(num(k)) ? sig(num(k)) : 'none (unbounded at k = 10)')
    /** @param {any} y */
    const yCell = (y) => (Number.isFinite(num(y)) ? sig(num(y)) : '—')
    for (const r of st.ropeLimits)
      md.push(
        `| ${r.integrator} | ${kCell(r.kMax)} | ${r.kTheory ? sig(num(r.kTheory)) : 'none'} | ${yCell(r.omegaMaxDt)} | ${pf(r.pass)} | ${r.kReleased === undefined ? '—' : kCell(r.kReleased)} | ${r.kReleased === undefined ? '—' : yCell(r.omegaMaxDtReleased)} |`,
      )
    md.push('', 'Mass-ratio stacks (heavy box on a light box, 10 s, pass: drift < 2 cm):', '')
    md.push('| ratio | engine | drift | result |', '|---|---|---|---|')
    for (const r of st.massRatios)
      md.push(`| 1:${r.ratio} | ${r.engine} | ${sig(num(r.maxDrift) * 100)} cm | ${pf(r.pass)} |`)
    const d = st.deepOverlap
    md.push(
      '',
      `Deep overlap (two 1 m boxes 50% overlapping, no gravity): max separation speed ${sig(num(d.maxSeparationSpeed))} m/s (maxPushout ${d.maxPushout} m/s), final gap ${sig(num(d.finalGap))} m, NaN ${d.nan}: ${pf(d.pass)}`,
      '',
    )
    md.push(
      'Pyramid 10 km from the origin (10 s):',
      '',
      '| engine | drift at origin | drift at 10 km | result |',
      '|---|---|---|---|',
    )
    for (const r of st.farFromOrigin)
      md.push(
        `| ${r.engine} | ${sig(num(r.driftAtOrigin) * 100)} cm | ${sig(num(r.driftAt10km) * 100)} cm | ${pf(r.pass)} |`,
      )
    if (st.pyramidCreep) {
      md.push(
        '',
        'Pyramid creep (sleeping off, 60 Hz, 4 substeps; drift of the worst box from its start; pass: creep from 10 s to 30 s < 1 cm):',
        '',
        '| base | engine | drift at 10 s | drift at 30 s | creep 10 → 30 s | result |',
        '|---|---|---|---|---|---|',
      )
      for (const r of st.pyramidCreep)
        md.push(
          `| ${r.base} | ${r.engine} | ${sig(num(r.driftAt10s) * 100)} cm | ${sig(num(r.driftAt30s) * 100)} cm | ${sig(num(r.creep) * 100)} cm | ${pf(r.pass)} |`,
        )
    }
    if (st.pileSettle) {
      md.push(
        '',
        'Piles settle (bitphys, sleeping on; pass: all asleep by 20 s, no wake and no begin/end event after, to 60 s):',
        '',
        '| pile | bodies | all asleep at | wakes after | events after | wall time | result |',
        '|---|---|---|---|---|---|---|',
      )
      for (const r of st.pileSettle)
        md.push(
          `| ${r.pile} | ${r.bodies} | ${r.asleepAt > 0 ? `${sig(num(r.asleepAt))} s` : 'never'} | ${r.wakesAfter} | ${r.eventsAfter} | ${sig(num(r.wallSeconds))} s | ${pf(r.pass)} |`,
        )
    }
    /** @param {any} s */
    const soakLine = (s) =>
      `Rain soak (${s.count} circles, sleeping ${s.sleep === false ? 'off' : 'on (the scene default)'}, ${s.seconds} s simulated in ${sig(num(s.wallSeconds))} s): peak KE ${sig(num(s.peakKineticEnergy))} J, max KE after 30 s ${sig(num(s.maxKineticEnergyAfter30s))} J, escaped ${s.escapedMax}, NaN ${s.nan}: ${pf(s.pass)}`
    const soaks = [st.rainSoak, st.rainSoakAwake].filter(Boolean)
    md.push('')
    for (const s of soaks) md.push(soakLine(s), '')
    // The headline shows every case, each with its verdict and the peers' figures beside bitphys.
    /** @param {boolean} p */
    const v = (p) => (p ? 'pass' : 'FAIL')
    const ratios = [...new Set(st.massRatios.map((/** @type {any} */ r) => r.ratio))]
    const stacks = ratios
      .map((ratio) => {
        const rows = st.massRatios.filter((/** @type {any} */ r) => r.ratio === ratio)
        return `1:${ratio} ${rows.map((/** @type {any} */ r) => `${r.engine} ${sig(num(r.maxDrift) * 100, 2)} cm ${v(r.pass)}`).join(', ')}`
      })
      .join('; ')
    head.push(
      [
        `Stability (every case; pass/fail): ω·dt limits ${st.springLimits.map((/** @type {any} */ r) => `${r.integrator} ${sig(num(r.limit), 4)} ${v(r.pass)}`).join(', ')} (theory: Euler none, 2, 2, 2.83)`,
        `rope k max hanging ${st.ropeLimits.map((/** @type {any} */ r) => `${r.integrator} ${Number.isFinite(num(r.kMax)) ? `${sig(num(r.kMax))} N/m` : 'none'} ${v(r.pass)}`).join(', ')} (theory ${st.ropeLimits.map((/** @type {any} */ r) => (r.kTheory ? sig(num(r.kTheory)) : 'none')).join(', ')} N/m)${st.ropeLimits[0]?.kReleased === undefined ? '' : `, released (reported, no theory) ${st.ropeLimits.map((/** @type {any} */ r) => (Number.isFinite(num(r.kReleased)) ? sig(num(r.kReleased)) : 'none')).join(', ')} N/m`}`,
        `mass-ratio stacks (drift < 2 cm) ${stacks}`,
        `deep overlap ${v(d.pass)}`,
        ...(st.pyramidCreep
          ? [
              `pyramid creep 10 → 30 s ${[...new Set(st.pyramidCreep.map((/** @type {any} */ r) => r.base))]
                .map(
                  (base) =>
                    `base ${base}: ${st.pyramidCreep
                      .filter((/** @type {any} */ r) => r.base === base)
                      .map(
                        (/** @type {any} */ r) =>
                          `${r.engine} ${sig(num(r.driftAt10s) * 100, 3)} → ${sig(num(r.driftAt30s) * 100, 3)} cm ${v(r.pass)}`,
                      )
                      .join(', ')}`,
                )
                .join('; ')}`,
            ]
          : []),
        ...(st.pileSettle
          ? st.pileSettle.map(
              (/** @type {any} */ r) =>
                `${r.pile} asleep at ${r.asleepAt > 0 ? `${sig(num(r.asleepAt), 3)} s` : 'never'}, ${r.wakesAfter} wakes and ${r.eventsAfter} events after ${v(r.pass)}`,
            )
          : []),
        `pyramid 10 km out ${st.farFromOrigin.map((/** @type {any} */ r) => `${r.engine} ${sig(num(r.difference) * 100, 2)} cm ${v(r.pass)}`).join(', ')}`,
        ...soaks.map(
          (/** @type {any} */ s) =>
            `rain soak ${s.seconds} s sleeping ${s.sleep === false ? 'off' : 'on'}: ${s.escapedMax} escaped, NaN ${s.nan}, late KE ${sig(num(s.maxKineticEnergyAfter30s))} J ${v(s.pass)}`,
        ),
      ].join('; ') + '.',
      '',
    )
  }

  if (sk) {
    md.push('## Skip what a scene does not need', '', machineLine(sk.machine), '')
    md.push(
      'One step of each bundled scene (its own systems and settings, after settling), ms per system:',
      '',
    )
    md.push('| scene | bodies | step ms | systems (ms) |', '|---|---|---|---|')
    for (const p of sk.profile) {
      const parts = Object.entries(p.systemsMs)
        .sort((a, b) => num(b[1]) - num(a[1]))
        .map(([k, v]) => `${k} ${sig(num(v), 2)}`)
      md.push(`| ${p.scene} | ${p.bodies} | ${sig(num(p.stepMs))} | ${parts.join(', ')} |`)
    }
    md.push('')
    const b = sk.bundle
    if (b?.ready) {
      md.push(`Gallery build (vite build, gzip): app entry ${sig(b.entryGzip / 1024)} KiB; per scene:`, '')
      md.push('| scene | own chunk (gzip B) | loaded beyond the entry (gzip B) |', '|---|---|---|')
      for (const s of b.scenes) md.push(`| ${s.scene} | ${s.chunkGzip} | ${s.beyondEntryGzip} |`)
      md.push('')
    } else md.push(`Bundle sizes: ${b?.note ?? b?.skipped ?? 'not measured'}`, '')
    const sl = sk.sleeping
    md.push(
      'Pyramid 10 s after building, sleeping on vs off:',
      '',
      '| sleeping | base | asleep at start | ms/step |',
      '|---|---|---|---|',
    )
    for (const r of sl.runs)
      md.push(
        `| ${r.enableSleep ? 'on' : 'off'} | ${r.base} | ${r.sleepingAtStart}/${r.bodies} | ${sig(num(r.msPerStep.median))} |`,
      )
    md.push('')
    for (const [base, ratio] of Object.entries(sl.ratioOffToOn ?? {})) {
      const on = sl.runs.find((/** @type {any} */ r) => r.base === Number(base) && r.enableSleep)
      md.push(
        on && on.sleepingAtStart < on.bodies
          ? `Base ${base}: only ${on.sleepingAtStart} of ${on.bodies} boxes asleep after ${sl.settleSteps} steps, so sleeping cannot save anything (off/on ${sig(num(ratio), 3)}×).`
          : `Base ${base}: every box asleep; sleeping on makes a step ${sig(num(ratio), 3)}× cheaper.`,
      )
    }
    md.push('')
  }

  if (targets.length) md.splice(4, 0, '## Targets (issue 33)', '', ...targets, '')
  const summary = `${md.join('\n')}\n`
  writeFileSync(join(dir, 'summary.md'), summary)
  const links = plots
    .filter(
      (p) =>
        p === 'throughput.svg' ||
        p === 'scaling.svg' ||
        p.includes('pendulum60-maxAngleError') ||
        p.includes('kepler-maxEnergyDrift') ||
        p.includes('rigidPendulum-energyChange'),
    )
    .map((p) => `[${p.replace(/\.svg$/, '')}](bench/results/${p})`)
  const m0 = tp?.machine ?? wp?.machine ?? st?.machine
  const parts = [
    ['throughput', tp],
    ['work-precision', wp],
    ['stability', st],
    ['skip', sk],
    ['scaling', sc],
  ]
    .filter(([, r]) => r)
    .map(
      ([name, r]) =>
        `${name} ${r.mode ?? ''} ${provenance(r.machine)} ${r.machine?.date?.slice(0, 16).replace('T', ' ') ?? ''}`,
    )
  const headline = [
    `Measured by \`npm run bench\` on ${m0 ? `${m0.cpu}, ${m0.cores} cores, Node ${m0.node}` : 'an unknown machine'}. Each part names the commit it ran at: ${parts.join('; ')}. Full tables: [bench/results/summary.md](bench/results/summary.md).`,
    '',
    tp?.scenes?.[0]?.results?.[0]?.rounds
      ? `ms/step at dt 1/60, sleeping off, each engine × scene in its own process, in ${tp.scenes[0].runs} rounds (every engine once per round, the order reversed in every other round): median single step over all steps / mean of the settled last half / its median, each the median over the rounds; ratio to ${refLabel} (all steps, the median of the same-round ratios); and each scene's quality figure:`
      : `ms/step at dt 1/60, sleeping off, each engine × scene in its own process: median single step over all steps / mean of the settled last half / its median, ratio to ${refLabel} (all steps), and each scene's quality figure:`,
    '',
    ...head,
    `Plots: ${links.join(' · ')}`,
    '',
  ].join('\n')
  writeFileSync(join(dir, 'headline.md'), headline)
  return { summary, headline, plots }
}

/**
 * The scaling series (ms per step against bodies, log–log, every engine; bitphys's cost per body
 * along it) and the asleep figures, into the summary, the headline and the targets.
 * @param {any} sc scaling.json @param {string} dir @param {string[]} md @param {string[]} head
 * @param {string[]} targets @param {string[]} plots
 */
function scalingSection(sc, dir, md, head, targets, plots) {
  md.push('## Speed at scale', '', machineLine(sc.machine), '', sc.settings.note, '')
  if (sc.remeasured)
    md.push(
      `Sizes ${sc.remeasured.sizes.join(', ')} re-measured (\`--sizes\`) on ${machineLine(sc.remeasured.machine)}.`,
      '',
    )
  const engines = sc.engines.map((/** @type {any} */ e) => e.name)
  md.push(`| disc pile (bodies) | ${engines.join(' | ')} |`, `|---|${engines.map(() => '---').join('|')}|`)
  /** @type {import('./lib/plot.js').LineDatum[]} */
  const points = []
  for (const s of sc.series) {
    const cells = engines.map((/** @type {string} */ name) => {
      const r = s.results.find((/** @type {any} */ x) => x.engine === name)
      if (!r) return '—'
      points.push({ series: name, x: s.dynamicBodies, y: allMs(r) })
      const perBody = (1000 * allMs(r)) / s.dynamicBodies
      return `${sig(allMs(r))} ms (${sig(perBody, 3)} µs/body)${r.truncated ? ` (${r.steps} steps)` : ''}${r.runs < s.runs ? `, ${r.runs} round${r.runs > 1 ? 's' : ''}` : ''}`
    })
    md.push(`| ${s.label} | ${cells.join(' | ')} |`)
  }
  md.push('')
  const svg = 'scaling.svg'
  lineChart(join(dir, svg), points, {
    title: 'Scaling: ms per step against bodies (deep disc pile, first 10 s), log–log',
    x: 'dynamic bodies →',
    y: '↑ ms/step (median)',
    subtitle: `${sc.mode} mode · ${machineLine(sc.machine).split(', commit')[0]}`,
  })
  plots.push(svg)
  md.push(`![scaling](${svg})`, '')
  /** @param {string} name */
  const perBodySpread = (name) => {
    const per = sc.series
      .map((/** @type {any} */ s) => {
        const r = s.results.find((/** @type {any} */ x) => x.engine === name)
        return r && !r.truncated ? allMs(r) / s.dynamicBodies : Number.NaN
      })
      .filter(Number.isFinite)
    return per.length > 1 ? Math.max(...per) / Math.min(...per) : Number.NaN
  }
  /** @type {[string, number][]} */
  const spreads = engines
    .map((/** @type {string} */ n) => /** @type {[string, number]} */ ([n, perBodySpread(n)]))
    .filter((/** @type {[string, number]} */ e) => Number.isFinite(e[1]))
  const mine = perBodySpread('bitphys')
  const sizes = sc.series.map((/** @type {any} */ s) => s.dynamicBodies).join(', ')
  targets.push(
    `- scaling series (disc pile ${sizes}): bitphys's cost per body varies ${sig(mine, 3)}× along it (target < 1.5: ${mine < 1.5 ? 'met' : 'missed'}); the peers: ${spreads
      .filter(([n]) => n !== 'bitphys')
      .map(([n, v]) => `${n} ${sig(Number(v), 3)}×`)
      .join(', ')}`,
  )
  md.push(
    '| asleep (sleeping on, after ' +
      (sc.asleep[0]?.presteps ?? '?') +
      ' steps) | ' +
      sc.asleep[0]?.results.map((/** @type {any} */ r) => r.engine).join(' | ') +
      ' |',
    `|---|${(sc.asleep[0]?.results ?? []).map(() => '---').join('|')}|`,
  )
  for (const s of sc.asleep) {
    md.push(
      `| ${s.label} | ${s.results.map((/** @type {any} */ r) => `${sig(allMs(r))} ms · ${r.quality.moving} moving`).join(' | ')} |`,
    )
    const b = s.results.find((/** @type {any} */ r) => r.engine === 'bitphys')
    if (b)
      targets.push(
        `- ${s.label}: bitphys ${sig(allMs(b))} ms/step, ${b.quality.moving} bodies moving (target ≤ 0.01 ms: ${allMs(b) <= 0.01 && b.quality.moving === 0 ? 'met' : 'missed'})`,
      )
  }
  md.push('')
  head.push(
    `Scaling (deep disc pile, ${sc.series[0]?.steps} steps, ms/step, µs per body in brackets${sc.remeasured ? `; ${sc.remeasured.sizes.join(', ')} discs re-measured at commit ${String(sc.remeasured.machine.commit).slice(0, 7)}` : ''}): ${sc.series
      .map(
        (/** @type {any} */ s) =>
          `${s.dynamicBodies} discs ${s.results
            .map(
              (/** @type {any} */ r) =>
                `${r.engine} ${sig(allMs(r))} (${sig((1000 * allMs(r)) / s.dynamicBodies, 2)})${r.truncated ? '*' : ''}`,
            )
            .join(', ')}`,
      )
      .join(
        '; ',
      )}${sc.series.some((/** @type {any} */ s) => s.results.some((/** @type {any} */ r) => r.truncated)) ? ' (* fewer steps: time budget)' : ''}. Cost per body along the series, max/min: ${spreads.map(([n, v]) => `${n} ${sig(Number(v), 3)}×`).join(', ')}. Asleep (sleeping on, ms/step): ${sc.asleep
      .map(
        (/** @type {any} */ s) =>
          `${s.label.replace(' asleep', '')} ${s.results.map((/** @type {any} */ r) => `${r.engine} ${sig(allMs(r))}`).join(', ')}`,
      )
      .join('; ')}.`,
    '',
  )
}
