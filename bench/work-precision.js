/**
 * Work-precision diagrams (DESIGN §9, after SciML's): for each integrator or solver setting and
 * each step size (or substep count), the run time per simulated second against the error from a
 * reference — the exact elliptic pendulum, cos(ωt) for a spring, the same rope code at a fine step
 * (self-convergence only), Kepler's exact
 * period and energy, and the exact pendulum again for the rigid-body pendulum on the contact
 * solver (bitphys and the peers).
 *
 * Every point is two runs of the same configuration: a timed run of a batch of identical copies
 * (the integrator's cost must show above the per-step overhead; time is divided by the batch), and
 * an untimed run of one copy that measures the error at every step.
 */
import { createIntegratorScratch, getIntegrator, INTEGRATORS } from '../src/integrators/index.js'
import { step } from '../src/loop.js'
import { pendulumPeriod, pendulumTheta } from '../src/math/elliptic.js'
import { attachPipeline } from '../src/pipeline.js'
import { spawnParticle, spawnPendulum, spawnSpring } from '../src/body.js'
import { createPhysicsWorld } from '../src/world.js'
import { integrateParticles, pendulumMotion } from '../systems/index.js'
import {
  machineInfo,
  mapPool,
  runInChild,
  runInChildAsync,
  spread,
  timeCalls,
  timeRuns,
  writeResult,
} from './lib/harness.js'
export { rigidPendulumErrors } from './lib/rigid-pendulum.js'
import { ENGINES } from './peers/index.js'

const DEG = Math.PI / 180
const G = 9.81

/**
 * @typedef {object} WpPoint
 * @property {string} label         what varies along the line (dt or substeps)
 * @property {number} param         its value
 * @property {number} msPerSimSecond  median wall ms per simulated second (per copy)
 * @property {import('./lib/harness.js').Spread} timing  ms per simulated second, every run
 * @property {Record<string, number>} errors
 */

/** @typedef {{ name: string, points: WpPoint[] }} WpSeries */

/**
 * @param {import('./throughput.js').BenchOptions} o
 * @returns {number[]} step sizes, coarse to fine
 */
function stepSizes(o) {
  if (o.tiny) return [1 / 60]
  if (o.quick) return [1 / 30, 1 / 60, 1 / 120, 1 / 240]
  return [1 / 15, 1 / 30, 1 / 60, 1 / 120, 1 / 240, 1 / 480, 1 / 960]
}

/** @param {number} dt */
const dtLabel = (dt) => `1/${Math.round(1 / dt)}`

/**
 * Time `steps` steps of a freshly built world (median of runs), as ms per simulated second per copy.
 * @param {() => any} make
 * @param {number} steps
 * @param {number} dt
 * @param {number} copies
 * @param {import('./throughput.js').BenchOptions} o
 */
function timeWorld(make, steps, dt, copies, o) {
  const r = timeRuns(
    () => {
      const w = make()
      return { step: () => step(w) }
    },
    { steps, runs: o.tiny ? 1 : 3, warmup: o.tiny ? 0 : 1, warmupSteps: steps },
  )
  const scale = 1 / (dt * copies)
  const s = r.msPerStep
  return spread(s.values.map((v) => v * scale))
}

/**
 * Angle-space pendulum world: `copies` identical pendulums (L = 2 m) on pendulumMotion.
 * @param {string} integrator @param {number} dt @param {number} theta0 rad @param {number} copies
 */
function pendulumWorld(integrator, dt, theta0, copies) {
  const world = createPhysicsWorld({ dt, substeps: 1, integrator, gravity: { x: 0, y: G }, nanGuard: false })
  attachPipeline(world, [pendulumMotion])
  const ids = []
  for (let i = 0; i < copies; i++)
    ids.push(spawnPendulum(world, { pivotX: 3 * i, pivotY: 0, length: 2, theta: theta0 }))
  return { world, ids }
}

/**
 * Pendulum at θ0 vs the exact elliptic solution over 10 periods: max |θ − θexact| and the
 * relative energy drift (end and worst).
 * @param {number} theta0Deg
 * @param {import('./throughput.js').BenchOptions} o
 * @returns {WpSeries[]}
 */
export function pendulumDiagram(theta0Deg, o) {
  const L = 2
  const th0 = theta0Deg * DEG
  const T = pendulumPeriod(L, G, th0)
  const periods = o.tiny ? 0.2 : 10
  const copies = o.tiny ? 1 : o.quick ? 200 : 1000
  const e0 = G * L * (1 - Math.cos(th0))
  return INTEGRATORS.map((integrator) => ({
    name: integrator,
    points: stepSizes(o).map((dt) => {
      const steps = Math.round((periods * T) / dt)
      const { world, ids } = pendulumWorld(integrator, dt, th0, 1)
      const P = world.components.Pendulum
      let maxErr = 0
      let maxDrift = 0
      for (let i = 0; i < steps; i++) {
        step(world)
        const th = P.theta[ids[0]],
          om = P.omega[ids[0]]
        const err = Math.abs(th - pendulumTheta(L, G, th0, world.time))
        maxErr = Number.isFinite(err) ? Math.max(maxErr, err) : Number.POSITIVE_INFINITY
        const e = 0.5 * L * L * om * om + G * L * (1 - Math.cos(th))
        const d = Math.abs(e - e0) / e0
        maxDrift = Number.isFinite(d) ? Math.max(maxDrift, d) : Number.POSITIVE_INFINITY
      }
      const th = P.theta[ids[0]],
        om = P.omega[ids[0]]
      const endDrift = (0.5 * L * L * om * om + G * L * (1 - Math.cos(th)) - e0) / e0
      const timing = timeWorld(() => pendulumWorld(integrator, dt, th0, copies).world, steps, dt, copies, o)
      return {
        label: dtLabel(dt),
        param: dt,
        msPerSimSecond: timing.median,
        timing,
        errors: { maxAngleError: maxErr, maxEnergyDrift: maxDrift, endEnergyDrift: endDrift },
      }
    }),
  }))
}

/**
 * Verlet energy drift over one simulated hour at dt = 1/60, θ0 = 60° (target < 1e-3).
 * @param {import('./throughput.js').BenchOptions} o
 */
export function verletHour(o) {
  const seconds = o.tiny ? 1 : o.quick ? 600 : 3600
  const dt = 1 / 60
  const L = 2,
    th0 = 60 * DEG
  const e0 = G * L * (1 - Math.cos(th0))
  const { world, ids } = pendulumWorld('verlet', dt, th0, 1)
  const P = world.components.Pendulum
  let maxDrift = 0
  const steps = Math.round(seconds / dt)
  for (let i = 0; i < steps; i++) {
    step(world)
    const th = P.theta[ids[0]],
      om = P.omega[ids[0]]
    maxDrift = Math.max(maxDrift, Math.abs(0.5 * L * L * om * om + G * L * (1 - Math.cos(th)) - e0) / e0)
  }
  const th = P.theta[ids[0]],
    om = P.omega[ids[0]]
  const end = (0.5 * L * L * om * om + G * L * (1 - Math.cos(th)) - e0) / e0
  return {
    seconds,
    dt,
    theta0Deg: 60,
    maxEnergyDrift: maxDrift,
    endEnergyDrift: end,
    target: 1e-3,
    pass: maxDrift < 1e-3,
  }
}

/**
 * `copies` harmonic oscillators on the particle system: a unit mass on a spring k = ω² (ω = 2π,
 * rest length 1) to a static particle, stretched by 0.5 m along x and released: u = 0.5·cos ωt.
 * @param {string} integrator @param {number} dt @param {number} copies
 */
function springWorld(integrator, dt, copies) {
  const world = createPhysicsWorld({ dt, substeps: 1, integrator, gravity: { x: 0, y: 0 }, nanGuard: false })
  attachPipeline(world, [integrateParticles])
  const omega = 2 * Math.PI
  const movers = []
  for (let i = 0; i < copies; i++) {
    const a = spawnParticle(world, { x: 0, y: 2 * i, type: 'static' })
    const b = spawnParticle(world, { x: 1.5, y: 2 * i, mass: 1 })
    spawnSpring(world, { a, b, k: omega * omega, restLength: 1 })
    movers.push(b)
  }
  return { world, movers, omega }
}

/**
 * Harmonic spring vs 0.5·cos(ωt) over 10 periods: max relative displacement error.
 * @param {import('./throughput.js').BenchOptions} o
 * @returns {WpSeries[]}
 */
export function springDiagram(o) {
  const seconds = o.tiny ? 0.1 : 10
  const copies = o.tiny ? 1 : o.quick ? 200 : 1000
  return INTEGRATORS.map((integrator) => ({
    name: integrator,
    points: stepSizes(o).map((dt) => {
      const steps = Math.round(seconds / dt)
      const { world, movers, omega } = springWorld(integrator, dt, 1)
      const px = world.components.Position.x
      let maxErr = 0
      for (let i = 0; i < steps; i++) {
        step(world)
        const err = Math.abs(px[movers[0]] - 1 - 0.5 * Math.cos(omega * world.time)) / 0.5
        maxErr = Number.isFinite(err) ? Math.max(maxErr, err) : Number.POSITIVE_INFINITY
      }
      const timing = timeWorld(() => springWorld(integrator, dt, copies).world, steps, dt, copies, o)
      return {
        label: dtLabel(dt),
        param: dt,
        msPerSimSecond: timing.median,
        timing,
        errors: { maxRelError: maxErr },
      }
    }),
  }))
}

/** Rope parameters: 20 links of 0.1 m, 0.1 kg particles, k = 200 N/m (ω_max·(1/60) ≈ 1.49). */
export const ROPE = Object.freeze({ links: 20, spacing: 0.1, mass: 0.1, k: 200 })

/**
 * A spring–mass rope released horizontally from a static top particle, `copies` side by side.
 * @param {string} integrator @param {number} dt @param {number} copies
 * @param {{ k?: number }} [o]
 */
export function ropeWorld(integrator, dt, copies, o = {}) {
  const k = o.k ?? ROPE.k
  const world = createPhysicsWorld({
    dt,
    substeps: 1,
    integrator,
    gravity: { x: 0, y: G },
    nanGuard: false,
    capacity: Math.max(1024, 2 * copies * (2 * ROPE.links + 2)),
  })
  attachPipeline(world, [integrateParticles])
  /** @type {number[][]} */
  const ropes = []
  for (let c = 0; c < copies; c++) {
    const y = 0
    const x0 = 5 * c
    let prev = spawnParticle(world, { x: x0, y, type: 'static' })
    const ids = []
    for (let i = 1; i <= ROPE.links; i++) {
      const p = spawnParticle(world, { x: x0 + i * ROPE.spacing, y, mass: ROPE.mass })
      spawnSpring(world, { a: prev, b: p, k, restLength: ROPE.spacing })
      ids.push(p)
      prev = p
    }
    ropes.push(ids)
  }
  return { world, ropes }
}

/**
 * Positions of rope 0 at every sample time (every `sample` s) for `seconds`.
 * @param {string} integrator @param {number} dt @param {number} seconds @param {number} sample
 * @returns {Float64Array[]}
 */
function ropeTrace(integrator, dt, seconds, sample) {
  const { world, ropes } = ropeWorld(integrator, dt, 1)
  const P = world.components.Position
  const every = Math.round(sample / dt)
  const steps = Math.round(seconds / dt)
  const out = []
  for (let i = 1; i <= steps; i++) {
    step(world)
    if (i % every === 0) {
      const s = new Float64Array(2 * ROPE.links)
      ropes[0].forEach((e, j) => {
        s[2 * j] = P.x[e]
        s[2 * j + 1] = P.y[e]
      })
      out.push(s)
    }
  }
  return out
}

/**
 * Rope self-convergence: each run against a reference run of the same spring–mass code with RK4 at
 * 1/16 of the finest step (there is no closed form for a swinging 20-link rope, so this is not an
 * independent reference: a modelling error common to both would not show). Max position error of
 * any particle at the sample times (every 1/15 s) over 3 s.
 * @param {import('./throughput.js').BenchOptions} o
 * @returns {{ series: WpSeries[], reference: { integrator: string, dt: number } }}
 */
export function ropeDiagram(o) {
  const seconds = o.tiny ? 2 / 15 : 3
  const sample = 1 / 15
  const dts = stepSizes(o)
  const refDt = dts[dts.length - 1] / 16
  const ref = ropeTrace('rk4', refDt, seconds, sample)
  const copies = o.tiny ? 1 : o.quick ? 10 : 50
  const series = INTEGRATORS.map((integrator) => ({
    name: integrator,
    points: dts.map((dt) => {
      const tr = ropeTrace(integrator, dt, seconds, sample)
      let maxErr = 0
      for (let s = 0; s < ref.length; s++) {
        for (let j = 0; j < ROPE.links; j++) {
          const d = Math.hypot(tr[s][2 * j] - ref[s][2 * j], tr[s][2 * j + 1] - ref[s][2 * j + 1])
          maxErr = Number.isFinite(d) ? Math.max(maxErr, d) : Number.POSITIVE_INFINITY
        }
      }
      const steps = Math.round(seconds / dt)
      const timing = timeWorld(() => ropeWorld(integrator, dt, copies).world, steps, dt, copies, o)
      return {
        label: dtLabel(dt),
        param: dt,
        msPerSimSecond: timing.median,
        timing,
        errors: { maxPositionError: maxErr },
      }
    }),
  }))
  return { series, reference: { integrator: 'rk4', dt: refDt } }
}

/**
 * Central force a = −μ·r/|r|³ for `ctx.copies` independent bodies, (x, y) interleaved.
 * @param {{ copies: number, mu: number }} ctx @param {Float64Array} x @param {Float64Array} _v @param {Float64Array} out
 */
function keplerAccel(ctx, x, _v, out) {
  const mu = ctx.mu
  for (let i = 0; i < ctx.copies; i++) {
    const rx = x[2 * i],
      ry = x[2 * i + 1]
    const r2 = rx * rx + ry * ry
    const f = -mu / (r2 * Math.sqrt(r2))
    out[2 * i] = f * rx
    out[2 * i + 1] = f * ry
  }
}

/**
 * Kepler orbit, e = 0.5, a = 1, μ = 1 (T = 2π), started at periapsis, 100 orbits, with the pure
 * steppers of src/integrators: relative energy drift and the position error after 100 orbits
 * (the body should be back at periapsis: a phase/period error), per steps-per-orbit.
 * @param {import('./throughput.js').BenchOptions} o
 * @returns {WpSeries[]}
 */
export function keplerDiagram(o) {
  const ecc = 0.5,
    a = 1,
    mu = 1
  const T = 2 * Math.PI * Math.sqrt((a * a * a) / mu)
  const rp = a * (1 - ecc)
  const vp = Math.sqrt((mu * (1 + ecc)) / (a * (1 - ecc)))
  const E0 = -mu / (2 * a)
  const orbits = o.tiny ? 1 : 100
  const perOrbit = o.tiny ? [100] : o.quick ? [50, 100, 200, 400] : [25, 50, 100, 200, 400, 800, 1600]
  const copies = o.tiny ? 1 : o.quick ? 64 : 256
  /** @param {number} n */
  const make = (n) => {
    const x = new Float64Array(2 * n),
      v = new Float64Array(2 * n)
    for (let i = 0; i < n; i++) {
      x[2 * i] = rp
      v[2 * i + 1] = vp
    }
    return { x, v, scratch: createIntegratorScratch(2 * n), ctx: { copies: n, mu } }
  }
  return INTEGRATORS.map((name) => {
    const stepper = getIntegrator(name)
    return {
      name,
      points: perOrbit.map((N) => {
        const h = T / N
        const s = make(1)
        let maxDrift = 0
        for (let k = 0; k < orbits; k++) {
          for (let i = 0; i < N; i++) stepper(2, s.x, s.v, h, keplerAccel, s.ctx, s.scratch)
          const E = 0.5 * (s.v[0] ** 2 + s.v[1] ** 2) - mu / Math.hypot(s.x[0], s.x[1])
          const d = Math.abs((E - E0) / E0)
          maxDrift = Number.isFinite(d) ? Math.max(maxDrift, d) : Number.POSITIVE_INFINITY
        }
        const phaseErr = Math.hypot(s.x[0] - rp, s.x[1]) / a
        const batch = make(copies)
        const timing = timeCalls(
          () => {
            for (let i = 0; i < orbits * N; i++)
              stepper(2 * copies, batch.x, batch.v, h, keplerAccel, batch.ctx, batch.scratch)
          },
          o.tiny ? 1 : 3,
        )
        const perSim = spread(timing.values.map((ms) => ms / (orbits * T * copies)))
        return {
          label: `${N}/orbit`,
          param: N,
          msPerSimSecond: perSim.median,
          timing: perSim,
          errors: {
            maxEnergyDrift: maxDrift,
            positionErrorAfter: Number.isFinite(phaseErr) ? phaseErr : Number.POSITIVE_INFINITY,
          },
        }
      }),
    }
  })
}

/**
 * The rigid-body pendulum on the solver (θ0 = 60°, L = 2 m, 60 s, frame dt 1/60), every engine at
 * k = 1, 2, 4, 8 sub-steps per frame, so equal step sizes are compared: bitphys through its own
 * `substeps` setting (h = dt/k inside one solver step), every peer as k × step(dt/k) at its
 * default iterations (BuildOptions.split; Rapier keeps numSolverIterations 4). One diagram, one
 * line per engine. Each point runs in a child process of its own (bench/lib/child.js): the errors
 * of one pendulum, and the cost of a batch of pendulums.
 * @param {import('./throughput.js').BenchOptions} o
 * @returns {Promise<WpSeries[]>}
 */
export async function rigidPendulumDiagram(o) {
  const seconds = o.tiny ? 0.5 : o.quick ? 20 : 60
  const copies = o.tiny ? 2 : o.quick ? 50 : 200
  const ks = o.tiny ? [1] : [1, 2, 4, 8]
  /** @param {string} engine @param {number} k */
  const job = (engine, k) => ({
    task: 'rigidPendulum',
    engine,
    build:
      engine === 'bitphys'
        ? { dt: 1 / 60, substeps: k, sleep: false }
        : { dt: 1 / 60, split: k, sleep: false },
    seconds,
    copies,
    timedSteps: Math.min(Math.round(seconds * 60), 600),
    runs: o.tiny ? 1 : 3,
    warmup: o.tiny ? 0 : 1,
  })
  // tiny mode (untimed smoke test): one process per engine, engines side by side
  const tinyAnswers = o.tiny
    ? await mapPool([...ENGINES], 2, (eng) =>
        runInChildAsync({ task: 'batch', jobs: ks.map((k) => job(eng.name, k)) }),
      )
    : []
  /** @type {WpSeries[]} */
  const out = []
  for (const [ei, eng] of ENGINES.entries()) {
    const mine = eng.name === 'bitphys'
    const points = ks.map((k, ki) => {
      const r = o.tiny ? tinyAnswers[ei].results[ki] : runInChild(job(eng.name, k))
      return {
        label: mine ? `${k} substep${k > 1 ? 's' : ''}` : `${k} × step(dt/${k})`,
        param: k,
        h: 1 / (60 * k),
        settings: r.settings,
        msPerSimSecond: r.timing.median,
        timing: r.timing,
        errors: r.errors,
      }
    })
    out.push({ name: eng.name, points })
  }
  return out
}

/**
 * @param {import('./throughput.js').BenchOptions} [o]
 * @returns {Promise<Record<string, any>>}
 */
export async function run(o = {}) {
  const machine = machineInfo() // provenance as this part starts (the commit may move on)
  const t0 = performance.now()
  const log = (/** @type {string} */ m) => {
    if (!o.tiny) console.log(`  ${m} (${((performance.now() - t0) / 1000).toFixed(0)} s)`)
  }
  const p60 = pendulumDiagram(60, o)
  log('pendulum 60°')
  const p150 = pendulumDiagram(150, o)
  log('pendulum 150°')
  const hour = verletHour(o)
  log('Verlet hour')
  const spring = springDiagram(o)
  log('spring')
  const rope = ropeDiagram(o)
  log('rope')
  const kepler = keplerDiagram(o)
  log('Kepler')
  const rigid = await rigidPendulumDiagram(o)
  log('rigid-body pendulum')
  const result = {
    bench: 'work-precision',
    mode: o.tiny ? 'tiny' : o.quick ? 'quick' : 'full',
    settings: {
      pendulum: { L: 2, g: G, horizon: '10 periods', batch: 'timed on 1000 copies (quick 200)', substeps: 1 },
      spring: { omega: 2 * Math.PI, amplitude: 0.5, horizon: '10 s', system: 'integrateParticles' },
      rope: {
        ...ROPE,
        horizon: '3 s',
        sample: '1/15 s',
        reference: rope.reference,
        note: 'self-convergence: the reference is the same spring-mass code (RK4) at 1/16 of the finest step, not an independent solution; it shows how fast each integrator converges to what this code converges to, not the error against the true rope',
      },
      kepler: { eccentricity: 0.5, a: 1, mu: 1, orbits: 100, steppers: 'src/integrators (pure)' },
      rigidPendulum: {
        L: 2,
        theta0Deg: 60,
        dt: 1 / 60,
        seconds: o.tiny ? 0.5 : o.quick ? 20 : 60,
        joint: 'rigid distance joint to the world',
        sweep:
          'k = 1, 2, 4, 8 per 1/60 s frame: bitphys substeps = k; peers k × step(dt/k) at their default iterations',
      },
    },
    diagrams: {
      pendulum60: p60,
      pendulum150: p150,
      spring,
      rope: rope.series,
      kepler,
      rigidPendulum: rigid,
    },
    verletHour: hour,
  }
  if (o.write !== false) writeResult('work-precision', result, o.outDir, machine)
  return result
}
