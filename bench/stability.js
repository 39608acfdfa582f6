/**
 * Stability stress (DESIGN §9): the largest stable ω·dt per integrator (bisection on a spring),
 * the stiffest rope that stays bounded (hanging near rest, and released to swing), mass-ratio stacks, deep initial overlap, a pyramid far
 * from the origin, and a long soak of the rain scene. Each case reports pass/fail and its figure.
 */
import { INTEGRATORS } from '../src/integrators/index.js'
import { step } from '../src/loop.js'
import { loadScene } from '../src/scene.js'
import rainScene from '../scenes/rain.js'
import { machineInfo, writeResult } from './lib/harness.js'
import { massRatioStack, pyramid } from './lib/scenes.js'
import { bitphys } from './peers/bitphys.js'
import { ENGINES, initEngines } from './peers/index.js'
import { ROPE, ropeWorld } from './work-precision.js'
import { attachPipeline } from '../src/pipeline.js'
import { spawnParticle, spawnSpring, spawnBox, spawnCircle } from '../src/body.js'
import { createRng } from '../src/math/random.js'
import { createPhysicsWorld } from '../src/world.js'
import { integrateParticles, rigidBodySystems } from '../systems/index.js'

/** Theory (docs/physics.md, linear stability on x'' = −ω²x). */
export const THEORY = Object.freeze({ euler: 0, 'semi-implicit': 2, verlet: 2, rk4: 2 * Math.SQRT2 })

/**
 * Does a unit mass on a spring (particle system, dt = 1) with ω·dt = y stay bounded for `steps`
 * steps? The spring's rest length is 10⁴ m and the initial stretch 1 m, so the motion stays on the
 * linear x'' = −ω²x (it never swings through the anchor, where the spring's direction flips).
 * Bounded: the stretch never exceeds 1000× its initial value (the symplectic methods' amplitude
 * grows like 1/sqrt(1 − (ωh/2)²) near the limit, so a tight bound would stop the bisection short).
 * @param {string} integrator @param {number} y @param {number} steps
 */
function springBounded(integrator, y, steps) {
  const world = createPhysicsWorld({
    dt: 1,
    substeps: 1,
    integrator,
    gravity: { x: 0, y: 0 },
    nanGuard: false,
  })
  attachPipeline(world, [integrateParticles])
  const rest = 1e4
  const a = spawnParticle(world, { x: 0, y: 0, type: 'static' })
  const b = spawnParticle(world, { x: rest + 1, y: 0, mass: 1 })
  spawnSpring(world, { a, b, k: y * y, restLength: rest })
  const px = world.components.Position.x
  for (let i = 0; i < steps; i++) {
    step(world)
    const u = Math.abs(px[b] - rest)
    if (!(u < 1000)) return false
  }
  return true
}

/**
 * Largest bounded value of a monotone predicate on [lo, hi] by bisection.
 * @param {(x: number) => boolean} ok @param {number} lo @param {number} hi @param {number} iters
 * @param {boolean} [logScale]
 */
function bisect(ok, lo, hi, iters, logScale = false) {
  if (!ok(lo)) return lo === 0 ? 0 : Number.NaN
  if (ok(hi)) return hi
  for (let i = 0; i < iters; i++) {
    const mid = logScale ? Math.sqrt(lo * hi) : 0.5 * (lo + hi)
    if (ok(mid)) lo = mid
    else hi = mid
  }
  return lo
}

/**
 * Largest stable ω·dt per integrator; explicit Euler is also run at 10× the steps to show that
 * its "limit" is only how long it takes to blow up (it shrinks as the run gets longer).
 * @param {import('./throughput.js').BenchOptions} o
 */
export function springLimits(o) {
  const steps = o.tiny ? 200 : o.quick ? 5000 : 20000
  const iters = o.tiny ? 6 : 30
  return INTEGRATORS.map((name) => {
    const limit = bisect((y) => springBounded(name, y, steps), 1e-4, 4, iters)
    const theory = THEORY[/** @type {keyof typeof THEORY} */ (name)]
    if (name === 'euler') {
      const longer = bisect((y) => springBounded(name, y, 10 * steps), 1e-4, 4, iters)
      return {
        integrator: name,
        steps,
        limit,
        limitAt10xSteps: longer,
        theory: 'none (grows for every ωh)',
        pass: longer < limit && limit < 0.2,
      }
    }
    return {
      integrator: name,
      steps,
      limit,
      theory,
      relError: (limit - theory) / theory,
      pass: Math.abs(limit - theory) / theory < 0.01,
    }
  })
}

/**
 * Total energy of rope 0 (kinetic + spring + gravity, y down), J.
 * @param {any} world @param {number[]} ids particles from the top down (the static top excluded)
 * @param {number} k
 */
function ropeEnergy(world, ids, k) {
  const { Position: P, Velocity: V } = world.components
  let e = 0
  let px = P.x[ids[0] - 1],
    py = P.y[ids[0] - 1] // the static top particle was spawned just before the first link
  for (const id of ids) {
    e += 0.5 * ROPE.mass * (V.x[id] ** 2 + V.y[id] ** 2) - ROPE.mass * 9.81 * P.y[id]
    const len = Math.hypot(P.x[id] - px, P.y[id] - py)
    e += 0.5 * k * (len - ROPE.spacing) ** 2
    px = P.x[id]
    py = P.y[id]
  }
  return e
}

/**
 * Largest eigenvalue of the stiffness matrix (in units of k) of n equal springs in a chain fixed
 * at the top and free at the bottom: tridiagonal 2, −1 with a last diagonal of 1, whose
 * eigenvalues are 4·sin²((2j − 1)·π / (2·(2n + 1))), j = 1 … n (docs/physics.md). So the chain's
 * top mode is ω_max² = λ_max·k/m, a little below the infinite chain's 4·k/m (3.9766 for n = 20).
 * @param {number} n
 */
export function chainTopEigenvalue(n) {
  return 4 * Math.sin(((2 * n - 1) * Math.PI) / (2 * (2 * n + 1))) ** 2
}

/**
 * The rope of work-precision hanging at rest from its static top (each spring stretched by the
 * weight below it, docs/physics.md), every particle then displaced by ±eps alternately (x and y),
 * which excites the top mode. Does the largest displacement from rest (or dt·speed) stay below
 * 10⁶·eps for `seconds`? The motion stays on the linearised equations, so this measures the
 * linear stability limit the theory gives.
 * @param {string} integrator @param {number} dt @param {number} k @param {number} seconds
 */
function hangingRopeBounded(integrator, dt, k, seconds) {
  const eps = 1e-6
  const world = createPhysicsWorld({
    dt,
    substeps: 1,
    integrator,
    gravity: { x: 0, y: 9.81 },
    nanGuard: false,
    capacity: 1024,
  })
  attachPipeline(world, [integrateParticles])
  const n = ROPE.links
  let prev = spawnParticle(world, { x: 0, y: 0, type: 'static' })
  /** @type {number[]} */
  const ids = []
  const rest = new Float64Array(n)
  let y = 0
  for (let i = 1; i <= n; i++) {
    y += ROPE.spacing + ((n - i + 1) * ROPE.mass * 9.81) / k
    rest[i - 1] = y
    const sign = i % 2 === 0 ? 1 : -1
    const p = spawnParticle(world, { x: sign * eps, y: y + sign * eps, mass: ROPE.mass })
    spawnSpring(world, { a: prev, b: p, k, restLength: ROPE.spacing })
    ids.push(p)
    prev = p
  }
  const { Position: P, Velocity: V } = world.components
  const bound = 1e6 * eps
  const small = () => {
    let d = 0
    for (let i = 0; i < n; i++) {
      const e = ids[i]
      d = Math.max(
        d,
        Math.abs(P.x[e]),
        Math.abs(P.y[e] - rest[i]),
        dt * Math.abs(V.x[e]),
        dt * Math.abs(V.y[e]),
      )
    }
    return d < bound // false for NaN too
  }
  const steps = Math.round(seconds / dt)
  for (let i = 0; i < steps; i++) {
    step(world)
    if (i % 10 === 0 && !small()) return false
  }
  return small()
}

/**
 * Rope stiffness limits per integrator, two ways (60 s at 60 Hz each):
 * - **linear**: the largest k (N/m) for which the hanging rope, displaced by 1 µm, stays near rest
 *   (hangingRopeBounded). Theory: ω_max·h < limit with ω_max² = λ_max·k/m (chainTopEigenvalue),
 *   so k < m·(limit/h)²/λ_max: 362.1 N/m for semi-implicit Euler and Verlet, 724.2 for RK4.
 *   Pass: within 1% (symplectic); RK4 at least 99% and at most 10% above (just past its limit
 *   RK4's amplification exceeds 1 so little that a 60 s run does not see it grow 10⁶ times).
 * - **released**: the largest k for which the rope released horizontally (work-precision's) keeps
 *   its total energy below 100 × m_total·g·L for the run. No linear theory bounds this: the swing
 *   stretches the springs many times over, and a symplectic method's energy error, bounded for
 *   exponentially long times only while ω·h is small, drifts up until the rope blows up, sooner
 *   the stiffer it is (so the figure falls as the run lengthens: it is reported, not judged).
 * @param {import('./throughput.js').BenchOptions} o
 */
export function ropeLimits(o) {
  const seconds = o.tiny ? 0.5 : o.quick ? 20 : 60
  const dt = 1 / 60
  const iters = o.tiny ? 4 : 14
  const scale = 100 * ROPE.links * ROPE.mass * 9.81 * ROPE.links * ROPE.spacing
  const lambda = chainTopEigenvalue(ROPE.links)
  return INTEGRATORS.map((name) => {
    /** @param {number} k */
    const released = (k) => {
      const { world, ropes } = ropeWorld(name, dt, 1, { k })
      const ids = ropes[0]
      const steps = Math.round(seconds / dt)
      for (let i = 0; i < steps; i++) {
        step(world)
        if (i % 10 === 0 && !(Math.abs(ropeEnergy(world, ids, k)) < scale)) return false
      }
      return Math.abs(ropeEnergy(world, ids, k)) < scale
    }
    const kLinear = bisect((k) => hangingRopeBounded(name, dt, k, seconds), 10, 1e5, o.tiny ? 4 : 20, true)
    const kReleased = bisect(released, 10, 1e5, iters, true)
    const limitY = THEORY[/** @type {keyof typeof THEORY} */ (name)]
    const theory = limitY > 0 ? (ROPE.mass * (limitY / dt) ** 2) / lambda : 0
    const r = kLinear / theory
    return {
      integrator: name,
      seconds,
      kMax: kLinear,
      kTheory: theory,
      omegaMaxDt: Math.sqrt((lambda * kLinear) / ROPE.mass) * dt,
      kReleased,
      omegaMaxDtReleased: Math.sqrt((lambda * kReleased) / ROPE.mass) * dt,
      // explicit Euler grows at every k: unbounded already at the sweep's lowest k (NaN)
      pass:
        name === 'euler'
          ? Number.isNaN(kLinear)
          : name === 'rk4'
            ? r >= 0.99 && r <= 1.1
            : Math.abs(r - 1) < 0.01,
    }
  })
}

/**
 * Mass-ratio stacks on every engine: a box `ratio` times heavier on a light box on the ground,
 * 10 s; drift of either box (pass < 2 cm, the collision issue's test for 100:1).
 * @param {import('./throughput.js').BenchOptions} o
 */
export async function massRatios(o) {
  await initEngines()
  const steps = o.tiny ? 10 : 600
  const engines = o.quick || o.tiny ? [bitphys] : ENGINES
  const out = []
  for (const ratio of [10, 100, 1000]) {
    const desc = massRatioStack(ratio)
    for (const eng of engines) {
      const b = eng.build(desc, { dt: 1 / 60, substeps: 4, sleep: false })
      for (let i = 0; i < steps; i++) b.step()
      const s = new Float64Array(6 * desc.bodies.length)
      b.read(s)
      b.dispose()
      const q = desc.quality(s, desc)
      out.push({ ratio, engine: eng.name, maxDrift: q.maxDrift, pass: q.maxDrift < 0.02 })
    }
  }
  return out
}

/**
 * Deep initial overlap: two 1 m boxes with centres 0.5 m apart (50% overlap), no gravity. The
 * push-out must stay at or below settings.maxPushout, with no NaN, and end separated.
 * @param {import('./throughput.js').BenchOptions} o
 */
export function deepOverlap(o) {
  const world = createPhysicsWorld({ dt: 1 / 60, substeps: 4, gravity: { x: 0, y: 0 }, enableSleep: false })
  attachPipeline(world, rigidBodySystems)
  const a = spawnBox(world, { x: 0, y: 0, width: 1, height: 1 })
  const b = spawnBox(world, { x: 0.5, y: 0, width: 1, height: 1 })
  const { Position, Velocity } = world.components
  const steps = o.tiny ? 10 : 120
  let maxRel = 0
  let nan = false
  try {
    for (let i = 0; i < steps; i++) {
      step(world)
      maxRel = Math.max(maxRel, Math.abs(Velocity.x[b] - Velocity.x[a]))
    }
  } catch {
    nan = true
  }
  const gap = Position.x[b] - Position.x[a] - 1
  const limit = world.settings.maxPushout
  return {
    maxSeparationSpeed: maxRel,
    maxPushout: limit,
    finalGap: gap,
    nan,
    pass: !nan && maxRel <= limit * (1 + 1e-6) && (o.tiny || gap > -2 * world.settings.linearSlop),
  }
}

/**
 * Pyramid 20 at the origin and 10 km away (x0 = 10 000 m): same drift after 10 s? Engines in
 * float32 (Rapier) lose millimetres there; bitphys stores float64 and measures separations from
 * per-step displacements.
 * @param {import('./throughput.js').BenchOptions} o
 */
export async function farFromOrigin(o) {
  await initEngines()
  const steps = o.tiny ? 5 : 600
  const base = o.tiny ? 3 : 20
  const engines = o.quick || o.tiny ? [bitphys] : ENGINES
  const out = []
  for (const eng of engines) {
    /** @type {number[]} */
    const drifts = []
    for (const x0 of [0, 10000]) {
      const desc = pyramid(base, { x0 })
      const b = eng.build(desc, { dt: 1 / 60, substeps: 4, sleep: false })
      for (let i = 0; i < steps; i++) b.step()
      const s = new Float64Array(6 * desc.bodies.length)
      b.read(s)
      b.dispose()
      drifts.push(desc.quality(s, desc).maxDrift)
    }
    const diff = Math.abs(drifts[1] - drifts[0])
    out.push({
      engine: eng.name,
      base,
      driftAtOrigin: drifts[0],
      driftAt10km: drifts[1],
      difference: diff,
      pass: diff < 0.005,
    })
  }
  return out
}

/**
 * Long-window creep of big pyramids on every engine (sleeping off): the drift of the worst box
 * from its start at 10 s and at 30 s. A solver that holds a pile adds nothing after the first
 * seconds; the target for bitphys is creep (30 s minus 10 s) < 1 cm at base 20, 40, 60.
 * @param {import('./throughput.js').BenchOptions} o
 */
export async function pyramidCreep(o) {
  await initEngines()
  const bases = o.tiny ? [3] : [20, 40, 60]
  const s10 = o.tiny ? 5 : 600,
    s30 = o.tiny ? 10 : 1800
  const engines = o.quick || o.tiny ? [bitphys] : ENGINES
  const out = []
  for (const base of bases) {
    const desc = pyramid(base)
    for (const eng of engines) {
      const b = eng.build(desc, { dt: 1 / 60, substeps: 4, sleep: false })
      const st = new Float64Array(6 * desc.bodies.length)
      let at10 = Number.NaN
      for (let i = 1; i <= s30; i++) {
        b.step()
        if (i === s10) {
          b.read(st)
          at10 = desc.quality(st, desc).maxDrift
        }
      }
      b.read(st)
      const at30 = desc.quality(st, desc).maxDrift
      b.dispose()
      out.push({
        base,
        engine: eng.name,
        driftAt10s: at10,
        driftAt30s: at30,
        creep: at30 - at10,
        pass: at30 - at10 < 0.01,
      })
    }
  }
  return out
}

/**
 * Piles settle (bitphys, sleeping on, as shipped): a seeded pile of 300 boxes and circles and
 * the rain scene's 1000 circles, stepped to 60 s: when everything first slept, and the wakes and
 * begin/end events after that (target: asleep by 20 s, none after).
 * @param {import('./throughput.js').BenchOptions} o
 */
export function pileSettle(o) {
  const seconds = o.tiny ? 1 : 60
  /** @param {string} name @param {import('../src/world.js').PhysicsWorld} world */
  const settle = (name, world) => {
    const n = world.q.dynamic.dense.length
    const steps = Math.round(seconds / world.settings.dt)
    let asleepAt = -1,
      wakes = 0,
      events = 0,
      prev = 0
    const t0 = performance.now()
    for (let s = 1; s <= steps; s++) {
      step(world)
      const sleeping = world.q.sleeping.dense.length
      if (asleepAt >= 0) {
        if (sleeping < prev) wakes++
        events += world.events.begin.count + world.events.end.count
      } else if (sleeping === n) asleepAt = s * world.settings.dt
      prev = sleeping
    }
    const wallSeconds = (performance.now() - t0) / 1000
    return {
      pile: name,
      bodies: n,
      seconds,
      asleepAt,
      wakesAfter: wakes,
      eventsAfter: events,
      wallSeconds,
      pass: o.tiny || (asleepAt > 0 && asleepAt <= 20 && wakes === 0 && events === 0),
    }
  }
  const pile = createPhysicsWorld({ dt: 1 / 60, substeps: 4 })
  attachPipeline(pile, rigidBodySystems)
  spawnBox(pile, { x: 0, y: 1, width: 40, height: 2, type: 'static' })
  spawnBox(pile, { x: -10.5, y: -10, width: 1, height: 20, type: 'static' })
  spawnBox(pile, { x: 10.5, y: -10, width: 1, height: 20, type: 'static' })
  const rng = createRng(7)
  const count = o.tiny ? 30 : 300
  for (let i = 0; i < count; i++) {
    const x = rng.range(-9, 9),
      y = -1 - (i / count) * 30 - rng.range(0, 1)
    if (i % 2) spawnCircle(pile, { x, y, radius: rng.range(0.2, 0.5) })
    else spawnBox(pile, { x, y, width: rng.range(0.3, 1), height: rng.range(0.3, 1), angle: rng.range(0, 3) })
  }
  const rain = loadScene(rainScene, { params: { count: o.tiny ? 50 : 1000 } })
  return [settle(`random ${count} boxes and circles`, pile), settle(`rain ${o.tiny ? 50 : 1000}`, rain)]
}

/**
 * Soak of the rain scene (scenes/rain.js: 1000 circles) for an hour simulated (quick: 45 s): no NaN,
 * nothing escapes, kinetic energy after the first 30 s never exceeds 1% of its peak during the
 * fall. Run twice: as shipped (sleeping on, where a sleeping pile hides jitter by not stepping it)
 * and with sleeping off (every contact solved every step for the whole hour).
 * @param {import('./throughput.js').BenchOptions} o
 * @param {boolean} [sleep] sleeping on (the scene's default) or off
 */
export function rainSoak(o, sleep = true) {
  const seconds = o.tiny ? 0.5 : o.quick ? 45 : 3600
  const count = o.tiny ? 50 : 1000
  const world = loadScene(rainScene, { params: { count }, settings: { enableSleep: sleep } })
  const steps = Math.round(seconds / world.settings.dt)
  let peak = 0
  let lateMax = 0
  let escapedMax = 0
  let nan = false
  const t0 = performance.now()
  try {
    for (let i = 1; i <= steps; i++) {
      step(world)
      if (i % 30 === 0 || i === steps) {
        const m = rainScene.metrics?.(world) ?? {}
        const ke = Number(m.kineticEnergy)
        if (!Number.isFinite(ke)) nan = true
        if (world.time <= 30) peak = Math.max(peak, ke)
        else lateMax = Math.max(lateMax, ke)
        escapedMax = Math.max(escapedMax, Number(m.escaped))
      }
    }
  } catch {
    nan = true
  }
  const wallSeconds = (performance.now() - t0) / 1000
  const m = rainScene.metrics?.(world) ?? {}
  return {
    seconds,
    count,
    sleep,
    peakKineticEnergy: peak,
    maxKineticEnergyAfter30s: lateMax,
    escapedMax,
    sleepingAtEnd: m.sleeping,
    nan,
    wallSeconds,
    pass: !nan && escapedMax === 0 && (o.tiny || lateMax <= 0.01 * peak),
  }
}

/**
 * @param {import('./throughput.js').BenchOptions} [o]
 * @returns {Promise<Record<string, any>>}
 */
export async function run(o = {}) {
  const machine = machineInfo() // provenance as this part starts
  const t0 = performance.now()
  const log = (/** @type {string} */ m) => {
    if (!o.tiny) console.log(`  ${m} (${((performance.now() - t0) / 1000).toFixed(0)} s)`)
  }
  const spring = springLimits(o)
  log('spring ω·dt limits')
  const rope = ropeLimits(o)
  log('rope stiffness')
  const stacks = await massRatios(o)
  log('mass ratios')
  const overlap = deepOverlap(o)
  log('deep overlap')
  const far = await farFromOrigin(o)
  log('far from origin')
  const creep = await pyramidCreep(o)
  log('pyramid creep')
  const settle = pileSettle(o)
  log('pile settle')
  const soak = rainSoak(o, true)
  log('rain soak, sleeping on')
  const soakAwake = rainSoak(o, false)
  log('rain soak, sleeping off')
  const result = {
    bench: 'stability',
    mode: o.tiny ? 'tiny' : o.quick ? 'quick' : 'full',
    settings: { dt: 1 / 60, substeps: 4, note: 'spring limits at dt = 1 (ω·dt = ω); rope at 60 Hz' },
    springLimits: spring,
    ropeLimits: rope,
    massRatios: stacks,
    deepOverlap: overlap,
    farFromOrigin: far,
    pyramidCreep: creep,
    pileSettle: settle,
    rainSoak: soak,
    rainSoakAwake: soakAwake,
  }
  if (o.write !== false) writeResult('stability', result, o.outDir, machine)
  return result
}
