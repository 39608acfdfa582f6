// The platformer's rules, played headless by feeding world.input.keys through steps (as the
// gallery's keyboard would): coins raise the score, the one-way ledge lets the player jump up
// through it and stand on it, the goal wins, falling off costs a life, and a restart (R) is a
// fresh start: the same keys afterwards give the same game, step for step, to the last bit.
import { describe, expect, it } from 'vitest'
import { loadScene, setVelocity, step, teleport } from '../src/index.js'
import platformer from '../scenes/platformer/index.js'
import { sceneResources } from '../scenes/resources.js'

/** @param {any} w @param {string[]} keys @param {number} n */
function hold(w, keys, n) {
  for (let i = 0; i < n; i++) {
    w.input.keys.clear()
    for (const k of keys) w.input.keys.add(k)
    step(w)
  }
  w.input.keys.clear()
}

/** @param {any} w */
const game = (w) => /** @type {Record<string, any>} */ (platformer.metrics?.(w))

describe('platformer scene', () => {
  it('collecting a coin raises the score by one and takes the coin away', () => {
    const w = loadScene(platformer)
    const L = sceneResources(w).platformer
    const first = L.coins[0]
    hold(w, [], 30)
    expect(game(w).score).toBe(0)
    hold(w, ['ArrowRight'], 60) // to x ≈ 4, through the coin at x = 3
    expect(game(w).score).toBe(1)
    expect(L.taken[L.coins.indexOf(first)]).toBe(true)
    expect(w.components.Renderable.visible[first]).toBe(0)
    expect(game(w).coinsLeft).toBe(5)
    // the coin's sensor is gone: walking back over the spot scores nothing more
    hold(w, ['KeyA'], 40)
    expect(game(w).score).toBe(1)
  })

  it('the one-way ledge: jumping from below passes up through it, and the player lands on it', () => {
    const w = loadScene(platformer)
    const L = sceneResources(w).platformer
    const P = w.components.Position
    teleport(w, L.player, { x: 23.5, y: -0.75 }) // on the ground under the ledge (top at y = -2.3)
    hold(w, [], 30)
    expect(game(w).grounded).toBe(true)
    let minY = 0
    w.input.keys.add('Space')
    for (let i = 0; i < 120; i++) {
      step(w)
      minY = Math.min(minY, P.y[L.player])
    }
    w.input.keys.clear()
    // its feet (centre + 0.7 m) went above the ledge's top, then it stood on the ledge
    expect(minY + 0.7).toBeLessThan(-2.3)
    expect(P.y[L.player]).toBeCloseTo(-2.3 - 0.7, 1)
    expect(w.components.Character.ground[L.player]).toBe(L.oneWay)
    expect(game(w).score).toBe(2) // the two coins above the ledge
    // it keeps standing there
    hold(w, [], 300)
    expect(P.y[L.player]).toBeCloseTo(-3.0, 1)
  })

  it('reaching the goal wins, and the player stops', () => {
    const w = loadScene(platformer)
    const L = sceneResources(w).platformer
    teleport(w, L.player, { x: 29, y: -0.75 })
    hold(w, [], 10)
    expect(game(w).won).toBe(false)
    hold(w, ['ArrowRight'], 90)
    expect(game(w).won).toBe(true)
    hold(w, ['ArrowRight'], 30)
    expect(Math.abs(w.components.Velocity.x[L.player])).toBe(0)
  })

  it('falling off costs a life and puts the player back at the start; the last life restarts the level', () => {
    const w = loadScene(platformer)
    const L = sceneResources(w).platformer
    const P = w.components.Position
    hold(w, ['ArrowRight'], 60) // one coin
    for (let life = 2; life >= 1; life--) {
      teleport(w, L.player, { x: 15, y: 4 }) // in the gap, under the platform
      setVelocity(w, L.player, 0, 0)
      hold(w, [], 90)
      expect(game(w).lives).toBe(life)
      expect(P.x[L.player]).toBeCloseTo(-2, 1)
    }
    expect(game(w).score).toBe(1)
    teleport(w, sceneResources(w).platformer.player, { x: 15, y: 4 })
    hold(w, [], 90)
    expect(game(w)).toMatchObject({ lives: 3, score: 0, coinsLeft: 6, restarts: 1 })
  })

  it('a restart (R) matches a fresh start exactly: the same keys then give the same game to the last bit', () => {
    // a scripted run of 600 steps (10 s): walk, jump onto the step, wait, ride, jump over the gap
    /** @param {number} i @returns {string[]} */
    const keysAt = (i) => {
      const k = []
      if (i % 200 < 150) k.push('ArrowRight')
      if (i % 90 === 40 || i % 90 === 41) k.push('Space')
      if (i % 200 > 170) k.push('ArrowLeft')
      return k
    }
    /** @param {any} w */
    const state = (w) => {
      const L = sceneResources(w).platformer
      const c = w.components
      const bodies = [L.player, L.platform, ...L.coins].map((/** @type {number} */ e) => [
        e,
        c.Position.x[e],
        c.Position.y[e],
        c.Velocity.x[e],
        c.Velocity.y[e],
      ])
      return JSON.stringify({ bodies, m: { ...game(w), restarts: 0 } })
    }
    /** @param {any} w @param {number} [extraAt0] */
    const play = (w, extraAt0) => {
      const out = []
      for (let i = 0; i < 600; i++) {
        w.input.keys.clear()
        for (const k of keysAt(i)) w.input.keys.add(k)
        if (i === 0 && extraAt0) w.input.taps.add('KeyR')
        step(w)
        out.push(state(w))
      }
      w.input.keys.clear()
      return out
    }
    const fresh = play(loadScene(platformer))
    const w = loadScene(platformer)
    // a different game first: collect coins, fall once, stand around
    hold(w, ['ArrowRight'], 100)
    hold(w, ['ArrowRight', 'Space'], 20)
    teleport(w, sceneResources(w).platformer.player, { x: 15, y: 4 })
    hold(w, [], 120)
    expect(game(w).lives).toBe(2)
    expect(game(w).score).toBeGreaterThan(0)
    const again = play(w, 1)
    expect(game(w).restarts).toBe(1)
    for (let i = 0; i < fresh.length; i++)
      if (again[i] !== fresh[i]) expect({ step: i, s: again[i] }).toEqual({ step: i, s: fresh[i] })
    // the script itself does something (coins, a jump): the comparison is not of a still scene
    expect(JSON.parse(fresh[599]).m.score).toBeGreaterThan(0)
  })

  it('R is claimed from the gallery, and the phone layout gets on-screen buttons', () => {
    expect(platformer.claimKeys).toContain('KeyR')
    expect(platformer.claimKeys).toContain('Space')
    expect(platformer.touchControls?.map((t) => t.key)).toEqual(['ArrowLeft', 'ArrowRight', 'Space'])
  })
})
