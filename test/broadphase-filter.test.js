/**
 * The broad phase leaves out pairs whose swept boxes are apart (filterPairs in
 * src/collision/broadphase-sap.js): that must never drop a pair that could make a manifold. An
 * audit system, run in the detect phase right after detection, collides every pair it dropped
 * with a margin at least the narrow phase's (speculative distance plus both bodies' whole
 * motion plus the wall sweep) and requires no contact point from any of them.
 */
import { describe, expect, it } from 'vitest'
import {
  attachPipeline,
  createPhysicsWorld,
  defineSystem,
  Phase,
  spawnBox,
  spawnCircle,
  step,
} from '../src/index.js'
import { pairCanMove } from '../src/collision/broadphase-sap.js'
import { collidePair } from '../src/collision/narrowphase.js'
import { createRng } from '../src/math/random.js'
import { rigidBodySystems } from '../systems/index.js'
import { mixedPile } from './helpers/mixed-pile.js'

/** @returns {{ dropped: number, kept: number, missed: string[] }} */
function auditState() {
  return { dropped: 0, kept: 0, missed: [] }
}

/** @param {ReturnType<typeof auditState>} st */
function auditSystem(st) {
  const out = new Float64Array(64)
  return defineSystem({
    name: 'auditDroppedPairs',
    phase: Phase.Detect,
    run(world) {
      const bp = /** @type {any} */ (world.broadphase)
      const c = world.components
      const cap = world.settings.capacity
      const type = c.Shape.type,
        owner = c.Shape.body
      const kept = new Set()
      for (let p = 0; p < bp.pairCount; p++) {
        const a = bp.pairs[2 * p],
          b = bp.pairs[2 * p + 1]
        kept.add(Math.min(a, b) * cap + Math.max(a, b))
      }
      for (let p = 0; p < bp.allCount; p++) {
        let a = bp.all[2 * p],
          b = bp.all[2 * p + 1]
        if (!pairCanMove(bp.cls[a], bp.cls[b]) || owner[a] === owner[b]) continue
        if (kept.has(Math.min(a, b) * cap + Math.max(a, b))) {
          st.kept++
          continue
        }
        st.dropped++
        // the kernels take the higher shape type first
        if (type[a] < type[b] || (type[a] === type[b] && a > b)) [a, b] = [b, a]
        const margin = world.settings.speculativeDistance + bp.ext[a] + bp.ext[b] + bp.wallSweep
        const pc = collidePair(bp.narrow, a, b, type[a], type[b], margin, out)
        if (pc > 0 && st.missed.length < 5) st.missed.push(`step ${world.stepCount}: shapes ${a}, ${b}`)
      }
    },
  })
}

describe('the broad phase drops only pairs that cannot touch', () => {
  it('mixed pile (every kernel pair, compounds, a sensor, bullets), 10 s: no dropped pair has a contact', () => {
    const st = auditState()
    const world = mixedPile(false)
    // the pile's pipeline again, with the audit after detection
    const systems = /** @type {import('../src/pipeline.js').Pipeline} */ (world.pipeline).systems
    for (const s of systems) s.teardown?.(world)
    attachPipeline(world, [...systems, auditSystem(st)])
    for (let i = 0; i < 600; i++) step(world)
    expect(st.missed).toEqual([])
    expect(st.dropped).toBeGreaterThan(1000)
    expect(st.kept).toBeGreaterThan(1000)
  })

  it('a shaken box of discs and boxes (fast, spinning, 60 Hz, 1 substep), 5 s: no dropped pair has a contact', () => {
    const st = auditState()
    const world = createPhysicsWorld({ capacity: 1024, substeps: 1, gravity: { x: 0, y: 0 } })
    attachPipeline(world, [...rigidBodySystems, auditSystem(st)])
    const rng = createRng(3)
    for (const [x, y, w, h] of [
      [0, 6, 14, 1],
      [0, -6, 14, 1],
      [7, 0, 1, 13],
      [-7, 0, 1, 13],
    ])
      spawnBox(world, { x, y, width: w, height: h, type: 'static' })
    for (let i = 0; i < 120; i++) {
      const x = rng.range(-6, 6),
        y = rng.range(-5, 5)
      const o = { x, y, vx: rng.range(-30, 30), vy: rng.range(-30, 30), omega: rng.range(-20, 20) }
      if (i % 2 === 0) spawnCircle(world, { ...o, radius: rng.range(0.1, 0.4), restitution: 0.9 })
      else
        spawnBox(world, { ...o, width: rng.range(0.2, 0.8), height: rng.range(0.2, 0.8), restitution: 0.9 })
    }
    for (let i = 0; i < 300; i++) step(world)
    expect(st.missed).toEqual([])
    expect(st.dropped).toBeGreaterThan(1000)
  })
})
