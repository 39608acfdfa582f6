/**
 * Systems and the order they run in.
 *
 * A step runs the phases in this order; inside a phase, systems run in the order the scene
 * lists them. The Substep phase runs `substeps` times with h = dt / substeps and is split into
 * stages (the soft-step sequence: integrate velocities → warm start → solve → integrate
 * positions → relax). A system that takes part in several stages (the contact solver) gives a
 * `stages` map instead of a single `run`.
 */

export const Phase = Object.freeze({
  Input: 'input',
  Forces: 'forces',
  Detect: 'detect',
  Substep: 'substep',
  PostSolve: 'postSolve',
  Events: 'events',
  Render: 'render',
})

/** Order of the once-per-step phases around the substep loop. */
export const PHASE_ORDER = Object.freeze([
  'input',
  'forces',
  'detect',
  'substep',
  'postSolve',
  'events',
  'render',
])

export const Stage = Object.freeze({
  IntegrateVelocities: 'integrateVelocities',
  WarmStart: 'warmStart',
  Solve: 'solve',
  IntegratePositions: 'integratePositions',
  Relax: 'relax',
})

export const STAGE_ORDER = Object.freeze([
  'integrateVelocities',
  'warmStart',
  'solve',
  'integratePositions',
  'relax',
])

/**
 * @typedef {(world: any, h: number) => void} RunFn  h = dt for once-per-step phases, dt/substeps in Substep
 * @typedef {object} SystemSpec
 * @property {string} name
 * @property {string} phase        one of Phase
 * @property {RunFn} [run]         the work (once per step, or once per substep at `stage`)
 * @property {string} [stage]      Substep only: which stage `run` belongs to (default 'solve')
 * @property {Partial<Record<string, RunFn>>} [stages]  Substep only: several stages at once
 * @property {string[]} [requires] capabilities another listed system must provide
 * @property {string[]} [provides] capabilities this system provides (its name is always one)
 * @property {(world: any) => void} [setup]     called once when the pipeline is attached to a world
 * @property {(world: any) => void} [teardown]  called once when the scene is unloaded
 * @typedef {Readonly<Omit<SystemSpec, 'provides' | 'requires'>> & { readonly provides: readonly string[], readonly requires: readonly string[] }} System
 */

const PHASES = new Set(Object.values(Phase))
const STAGES = new Set(STAGE_ORDER)

/**
 * Validate and freeze a system definition.
 * @param {SystemSpec} spec
 * @returns {System}
 */
export function defineSystem(spec) {
  if (!spec || typeof spec.name !== 'string' || spec.name === '') {
    throw new Error(`defineSystem: name must be a non-empty string, got ${spec ? String(spec.name) : spec}`)
  }
  const where = `defineSystem(${spec.name})`
  if (!PHASES.has(/** @type {any} */ (spec.phase))) {
    throw new Error(`${where}: phase must be one of ${[...PHASES].join(', ')}, got '${spec.phase}'`)
  }
  if (spec.stages) {
    if (spec.phase !== Phase.Substep) throw new Error(`${where}: stages are only for the substep phase`)
    if (spec.run) throw new Error(`${where}: give either run or stages, not both`)
    for (const [k, fn] of Object.entries(spec.stages)) {
      if (!STAGES.has(k))
        throw new Error(`${where}: unknown stage '${k}'; stages are ${STAGE_ORDER.join(', ')}`)
      if (typeof fn !== 'function') throw new Error(`${where}: stage ${k} must be a function`)
    }
  } else if (typeof spec.run !== 'function') {
    throw new Error(`${where}: run must be a function`)
  }
  if (spec.stage !== undefined && (spec.phase !== Phase.Substep || !STAGES.has(spec.stage))) {
    throw new Error(
      `${where}: stage '${spec.stage}' needs phase substep and one of ${STAGE_ORDER.join(', ')}`,
    )
  }
  const provides = [spec.name, ...(spec.provides ?? [])]
  return Object.freeze({
    ...spec,
    provides: Object.freeze(provides),
    requires: Object.freeze([...(spec.requires ?? [])]),
  })
}

/**
 * @typedef {object} Pipeline
 * @property {readonly System[]} systems
 * @property {Record<string, {name: string, fn: RunFn}[]>} phases   once-per-step phases
 * @property {{name: string, fn: RunFn}[]} substep                  flattened in stage order
 */

/**
 * Order the systems by phase (and stage), check every `requires` is provided by a listed system.
 * Throws at load time, naming the system and the missing capability.
 * @param {readonly System[]} systems
 * @returns {Pipeline}
 */
export function buildPipeline(systems) {
  if (!Array.isArray(systems))
    throw new Error(`buildPipeline: systems must be an array, got ${String(systems)}`)
  const provided = new Map()
  const names = new Set()
  systems.forEach((s, i) => {
    if (!s || !Array.isArray(s.provides) || !Object.isFrozen(s)) {
      throw new Error(`buildPipeline: systems[${i}] is not a system made by defineSystem`)
    }
    if (names.has(s.name)) throw new Error(`buildPipeline: system '${s.name}' is listed twice`)
    names.add(s.name)
    for (const p of s.provides) provided.set(p, s.name)
  })
  for (const s of systems) {
    for (const r of s.requires) {
      if (!provided.has(r)) {
        throw new Error(
          `buildPipeline: system '${s.name}' requires '${r}', which no listed system provides; add the system that provides '${r}' to the scene's systems`,
        )
      }
    }
  }
  /** @type {Record<string, {name: string, fn: RunFn}[]>} */
  const phases = {}
  for (const p of PHASE_ORDER) phases[p] = []
  /** @type {{name: string, fn: RunFn}[]} */
  const substep = []
  for (const stage of STAGE_ORDER) {
    for (const s of systems) {
      if (s.phase !== Phase.Substep) continue
      const fn = s.stages ? s.stages[stage] : (s.stage ?? Stage.Solve) === stage ? s.run : undefined
      if (fn) substep.push({ name: s.stages ? `${s.name}.${stage}` : s.name, fn })
    }
  }
  for (const s of systems) {
    if (s.phase !== Phase.Substep && s.run) phases[s.phase].push({ name: s.name, fn: s.run })
  }
  return { systems: Object.freeze([...systems]), phases, substep }
}

/**
 * Build the pipeline for `systems`, attach it to the world and run each system's setup once.
 * @param {any} world
 * @param {readonly System[]} systems
 * @returns {Pipeline}
 */
export function attachPipeline(world, systems) {
  const pipeline = buildPipeline(systems)
  world.pipeline = pipeline
  for (const s of pipeline.systems) s.setup?.(world)
  return pipeline
}

/**
 * Run the Render phase once (browser frame), with the loop's interpolation factor.
 * @param {any} world
 * @param {number} alpha 0..1 between the previous and the current step
 */
export function renderFrame(world, alpha) {
  const list = world.pipeline?.phases.render ?? []
  for (let i = 0; i < list.length; i++) list[i].fn(world, alpha)
}
