// The rope-and-crate scene (scenes/rope/crate.js): its HUD numbers against statics.
import { describe, expect, it } from 'vitest'
import { loadScene, stepN } from '../src/index.js'
import scene from '../scenes/rope/crate.js'
import { sceneResources } from '../scenes/resources.js'

describe('rope-crate scene', () => {
  for (const params of [{}, { crateMass: 40, segments: 40 }]) {
    it(`the top anchor carries the crate and the rope, (M + m_rope)·g; stretch < 1% (${JSON.stringify(params)})`, () => {
      const world = loadScene(scene, { params })
      stepN(world, 600)
      const m = /** @type {Record<string, number>} */ (scene.metrics?.(world))
      // the weight is computed from the masses, the force from the joints' impulses
      expect(m.anchorForce / m.weight).toBeCloseTo(1, 3)
      expect(Math.abs(m.stretch)).toBeLessThan(0.01)
    })
  }

  it('the ball lands on the bridge and stays on it; the bridge sags under it and everything comes to rest', () => {
    const world = loadScene(scene)
    const R = sceneResources(world).crateRope
    const P = world.components.Position
    stepN(world, 60)
    const sag0 = /** @type {number} */ (scene.metrics?.(world).bridgeSag)
    stepN(world, 1140)
    const ball = world.q.dynamic.dense.find((e) => world.components.Circle.radius[e] === 0.2)
    expect(ball).toBeDefined()
    const b = /** @type {number} */ (ball)
    // above the bridge links under it, between the posts
    const under = R.bridge.links.filter((/** @type {number} */ l) => Math.abs(P.x[l] - P.x[b]) < 0.2)
    expect(under.length).toBeGreaterThan(0)
    for (const l of under) expect(P.y[b]).toBeLessThan(P.y[l])
    expect(P.x[b]).toBeGreaterThan(0.9)
    expect(P.x[b]).toBeLessThan(4.1)
    expect(/** @type {number} */ (scene.metrics?.(world).bridgeSag)).toBeGreaterThan(sag0)
    expect(/** @type {number} */ (scene.metrics?.(world).kinetic)).toBeLessThan(1e-3)
  })
})
