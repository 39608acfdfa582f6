/**
 * Every value a gallery control offers must run: each scene is loaded with each numeric
 * parameter at its declared min and at its max (the others at their defaults; choice parameters
 * at each option, booleans both ways), with the scene's own substep floor applied as the gallery
 * applies it (applyMinSubsteps), stepped for SECONDS of simulated time, and must not throw,
 * must keep every Float64 store finite and its metrics free of ±Infinity. The scene's view
 * region must be valid at every such value too.
 */
import { describe, expect, it } from 'vitest'
import { SCENES } from '../scenes/index.js'
import { applyMinSubsteps, loadScene, resolveParams, sceneView } from '../src/scene.js'
import { step } from '../src/loop.js'

/** simulated seconds per case: long enough for an unstable step to blow up */
const SECONDS = 1.5
/** heavy cases (thousands of bodies, or thousands of substeps) get fewer steps */
const WORK_BUDGET = 4e6

/**
 * @param {import('../src/world.js').PhysicsWorld} world
 * @returns {string} '' or the first non-finite field
 */
function firstNonFinite(world) {
  for (const [cname, comp] of Object.entries(world.components)) {
    for (const [fname, arr] of Object.entries(comp)) {
      if (!(arr instanceof Float64Array)) continue
      for (const e of world.q.bodies.dense) if (!Number.isFinite(arr[e])) return `${cname}.${fname}[${e}]`
    }
  }
  return ''
}

const entries = await Promise.all(SCENES.map(async (s) => ({ id: s.id, scene: (await s.load()).default })))

for (const { id, scene } of entries) {
  /** @type {[string, Record<string, unknown>][]} */
  const cases = []
  for (const [name, p] of Object.entries(scene.params ?? {})) {
    if (p.options) for (const o of p.options) cases.push([`${name} = ${o}`, { [name]: o }])
    else if (typeof p.value === 'boolean') cases.push([`${name} = ${!p.value}`, { [name]: !p.value }])
    else if (typeof p.value === 'number') {
      if (p.min !== undefined) cases.push([`${name} = ${p.min} (min)`, { [name]: p.min }])
      if (p.max !== undefined) cases.push([`${name} = ${p.max} (max)`, { [name]: p.max }])
    }
  }
  describe(`${id}: every parameter's declared range runs`, () => {
    for (const [label, params] of cases) {
      it(label, () => {
        const warn = console.warn
        console.warn = () => {}
        try {
          const world = loadScene(scene, { params })
          applyMinSubsteps(world)
          expect(sceneView(scene, resolveParams(scene, params)), 'view region').toBeDefined()
          const work = Math.max(1, world.q.bodies.dense.length) * world.settings.substeps
          const full = Math.ceil(SECONDS / world.settings.dt)
          const steps = Math.max(10, Math.min(full, Math.floor(WORK_BUDGET / work)))
          for (let i = 0; i < steps; i++) step(world)
          expect(world.failed, 'the NaN guard did not trip').toBe(false)
          expect(firstNonFinite(world)).toBe('')
          for (const [k, v] of Object.entries(scene.metrics?.(world) ?? {})) {
            if (typeof v === 'number') expect(Math.abs(v) !== Infinity, `metric ${k}`).toBe(true)
          }
        } finally {
          console.warn = warn
        }
      })
    }
  })
}
