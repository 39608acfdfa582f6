// Ragdolls tumbling down stairs (scenes/ragdolls): nine revolute joints with limits per doll.
// The limits must hold however the ragdolls land: no joint is ever more than 2° past its limit
// (issue 30's bar), over 30 s, at every end of every slider. Before the limits' position pass
// (systems/solve-joints.js projectLimits) the defaults reached 3.6°, a hard push 11° and a hard
// push without joint friction 19°.
import { describe, expect, it } from 'vitest'
import { jointForce, loadScene, restore, snapshot, step } from '../src/index.js'
import ragdolls from '../scenes/ragdolls/index.js'
import { sceneResources } from '../scenes/resources.js'

const STEPS = 30 * 60

/** @param {Record<string, number>} params */
function run(params) {
  const w = loadScene(ragdolls, { params })
  const R = sceneResources(w).ragdolls
  const P = w.components.Position
  let startX = Infinity
  for (const d of R.dolls) for (const e of d.parts) startX = Math.min(startX, P.x[e])
  for (let i = 0; i < STEPS; i++) step(w)
  return { w, R, m: /** @type {Record<string, number>} */ (ragdolls.metrics?.(w)), startX }
}

describe('ragdolls on stairs', () => {
  /** @type {Record<string, number>[]} */
  const cases = [
    {},
    { push: 12, rise: 1 },
    { push: 12, rise: 1, jointFriction: 0 },
    { count: 8, push: 8 },
    { count: 8, push: 12, rise: 1, jointFriction: 0 },
    { count: 1, push: 0, rise: 0.1, jointFriction: 20 },
    { count: 8, push: 0.5, rise: 0.1, jointFriction: 0 },
  ]
  for (const params of cases) {
    it(`no joint more than 2° past its limit for 30 s: ${JSON.stringify(params)}`, () => {
      const { w, R, m } = run(params)
      expect(R.worst).toBeLessThan(2)
      // every body finite and inside the scene's box (the walls keep them on the floor)
      const P = w.components.Position
      for (const d of R.dolls)
        for (const e of d.parts) {
          expect(Number.isFinite(P.x[e]) && Number.isFinite(P.y[e])).toBe(true)
          expect(P.x[e]).toBeGreaterThan(ragdolls.bounds?.minX ?? -Infinity)
          expect(P.x[e]).toBeLessThan(ragdolls.bounds?.maxX ?? Infinity)
        }
      expect(m.worst).toBe(R.worst)
    })
  }

  it('pushed, they go down the stairs; each limb stays jointed (the pins hold)', () => {
    const { w, R, m, startX } = run({ push: 6 })
    expect(m.lowest).toBeGreaterThan(startX + 3) // past the third step at least
    // each joint's two anchors still meet: the pins held through the tumble
    const J = w.components.Joint
    const A = w.components.Angle.value
    const P = w.components.Position
    for (const d of R.dolls)
      for (const j of d.joints) {
        const a = J.a[j],
          b = J.b[j]
        const ax = P.x[a] + Math.cos(A[a]) * J.localAx[j] - Math.sin(A[a]) * J.localAy[j]
        const ay = P.y[a] + Math.sin(A[a]) * J.localAx[j] + Math.cos(A[a]) * J.localAy[j]
        const bx = P.x[b] + Math.cos(A[b]) * J.localBx[j] - Math.sin(A[b]) * J.localBy[j]
        const by = P.y[b] + Math.sin(A[b]) * J.localBx[j] + Math.cos(A[b]) * J.localBy[j]
        expect(Math.hypot(bx - ax, by - ay)).toBeLessThan(0.01)
        expect(Number.isFinite(jointForce(w, j).x)).toBe(true)
      }
  })

  it('a snapshot in the middle of the fall replays bit for bit, the limit record included', () => {
    const w = loadScene(ragdolls, { params: { count: 3, push: 8 } })
    for (let i = 0; i < 70; i++) step(w)
    const snap = JSON.parse(JSON.stringify(snapshot(w)))
    for (let i = 0; i < 120; i++) step(w)
    const after = ragdolls.metrics?.(w)
    const x = [...w.components.Position.x.slice(0, 64)]
    const r = restore(snap, { scene: ragdolls })
    for (let i = 0; i < 120; i++) step(r)
    expect(ragdolls.metrics?.(r)).toEqual(after)
    expect([...r.components.Position.x.slice(0, 64)]).toEqual(x)
  })
})
