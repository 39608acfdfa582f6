// The slingshot game's rules, played headless through world.input as the gallery feeds it
// (pointer in world metres, pointerDown), and its level restart against a fresh start.
import { hasComponent } from 'bitecs'
import { describe, expect, it } from 'vitest'
import { loadScene, snapshot, spawnCircle, step, stepN } from '../src/index.js'
import scene, { restartLevel } from '../scenes/slingshot/index.js'
import { SLING } from '../scenes/slingshot/level.js'

/** @typedef {import('../scenes/slingshot/level.js').GameState} GameState */

/** @param {any} w @returns {GameState} */
const game = (w) => w.resources.slingshot

/**
 * Press on the ball in the sling, drag it back by (px, py) over 10 steps, release.
 * @param {any} w @param {number} px @param {number} py
 */
function shoot(w, px, py) {
  const input = w.input
  input.pointerX = SLING.x
  input.pointerY = SLING.y
  input.pointerDown = true
  step(w)
  for (let k = 1; k <= 10; k++) {
    input.pointerX = SLING.x - (px * k) / 10
    input.pointerY = SLING.y - (py * k) / 10
    step(w)
  }
  input.pointerDown = false
  step(w)
}

/**
 * 2 m back and 6.5° down: the ball leaves at 22 m/s, 6.5° up, into the upper crates; the tower
 * tumbles and throws the top target off (step 129 after the shot). The shot's outcome goes through
 * the tumble, which is chaotic: of the shots from 5° to 8° in half degrees, 5.5°, 6° and 6.5°
 * scored, and after the support weights of the mass scaling changed (src/solver/support.js)
 * 5.5°, 6.5° and 7°. The 6° shot used before lost its target; 6.5° scores at the same step under
 * both, and its tower is asleep within 0.1 s of the turn's end under both (5.5°: 17 s).
 */
const GOOD = [2 * Math.cos((6.5 * Math.PI) / 180), -2 * Math.sin((6.5 * Math.PI) / 180)]

/** @param {any} w */
function settle(w) {
  stepN(w, 60)
}

describe('slingshot rules', () => {
  it('a known launch knocks the tower and destroys a target: the score rises by its value, a shot is spent', () => {
    const w = loadScene(scene)
    settle(w)
    const G = game(w)
    const value = G.C.Target.value[G.targets[0]]
    const crates = w.q.dynamic.dense.filter((/** @type {number} */ e) => !G.targets.includes(e))
    const P = w.components.Position
    const x0 = crates.map((/** @type {number} */ e) => [P.x[e], P.y[e]])
    shoot(w, GOOD[0], GOOD[1])
    expect(G.phase).toBe('flying')
    expect(G.shots).toBe(2)
    // launched at gain × pull
    const V = w.components.Velocity
    expect(Math.hypot(V.x[G.projectile], V.y[G.projectile])).toBeGreaterThan(0.9 * 11 * 2)
    stepN(w, 600)
    expect(G.score).toBe(value)
    expect(G.targetsLeft).toBe(1)
    // a destroyed target is removed (its id may be recycled by the next ball, never as a target)
    expect(G.targets.filter((t) => hasComponent(w, t, G.C.Target)).length).toBe(1)
    // the tower was knocked: some crate moved by more than 0.5 m
    const moved = crates.filter(
      (/** @type {number} */ e, /** @type {number} */ i) =>
        Math.hypot(P.x[e] - x0[i][0], P.y[e] - x0[i][1]) > 0.5,
    )
    expect(moved.length).toBeGreaterThan(0)
    // the turn ended and the next ball is in the sling
    expect(G.phase).toBe('ready')
    expect(P.x[G.projectile]).toBe(SLING.x)
  })

  it('a soft hit does not destroy a target, a hard one does (the strength threshold, from contactsOf impulses)', () => {
    for (const [speed, destroyed] of /** @type {[number, boolean][]} */ ([
      [1, false],
      [12, true],
    ])) {
      const w = loadScene(scene)
      settle(w)
      const G = game(w)
      const ground = G.targets[1]
      const P = w.components.Position
      // a 0.2 m ball of 4 kg/m² rolled at the ground target from 1 m away at `speed`
      spawnCircle(w, { x: P.x[ground] + 1, y: P.y[ground], radius: 0.2, density: 4, vx: -speed })
      stepN(w, 60)
      expect(w.q.bodies.has(ground)).toBe(!destroyed)
      expect(G.score).toBe(destroyed ? G.rules.value : 0)
    }
  })

  it('launching with no pull does nothing: no shot spent, the ball stays in the sling; a press away from it does not grab', () => {
    const w = loadScene(scene)
    settle(w)
    const G = game(w)
    const before = /** @type {any} */ (snapshot(w).components)
    // press and release on the ball without moving
    w.input.pointerX = SLING.x
    w.input.pointerY = SLING.y
    w.input.pointerDown = true
    step(w)
    expect(G.phase).toBe('aiming')
    w.input.pointerDown = false
    step(w)
    expect(G.phase).toBe('ready')
    // a pull under minPull
    shoot(w, 0.1, 0)
    expect(G.phase).toBe('ready')
    // a press 3 m away and a drag: not a grab
    w.input.pointerX = SLING.x - 3
    w.input.pointerDown = true
    step(w)
    w.input.pointerX = SLING.x - 5
    step(w)
    w.input.pointerDown = false
    step(w)
    expect(G.phase).toBe('ready')
    expect(G.shots).toBe(3)
    const P = w.components.Position
    expect([P.x[G.projectile], P.y[G.projectile]]).toEqual([SLING.x, SLING.y])
    // nothing in the level moved (everything was asleep and stays so)
    const after = /** @type {any} */ (snapshot(w).components)
    expect(after.Position).toEqual(before.Position)
  })

  it('out of shots ends the level: after the last turn the state is over and input does nothing', () => {
    const w = loadScene(scene, { params: { shots: 1 } })
    settle(w)
    const G = game(w)
    shoot(w, 2 * Math.cos(Math.PI / 4), -2 * Math.sin(Math.PI / 4)) // 45°: far over the tower
    expect(G.shots).toBe(0)
    stepN(w, 900)
    expect(G.phase).toBe('over')
    expect(G.projectile).toBe(0)
    const bodies = w.q.bodies.dense.length
    shoot(w, GOOD[0], GOOD[1])
    expect(G.phase).toBe('over')
    expect(w.q.bodies.dense.length).toBe(bodies)
    expect(scene.metrics?.(w).phase).toBe('over')
  })

  it('restartLevel after play equals a fresh start: engine snapshot, game state and components; and it replays identically', () => {
    const w = loadScene(scene)
    settle(w)
    shoot(w, GOOD[0], GOOD[1])
    stepN(w, 300)
    expect(game(w).score).toBeGreaterThan(0)
    const r = restartLevel(w)
    const fresh = loadScene(scene)
    expect(JSON.parse(JSON.stringify(snapshot(r)))).toEqual(JSON.parse(JSON.stringify(snapshot(fresh))))
    const Gr = game(r),
      Gf = game(fresh)
    const plain = (/** @type {GameState} */ G) => ({ ...G, C: undefined })
    expect(plain(Gr)).toEqual(plain(Gf))
    for (const t of Gf.targets) {
      expect(hasComponent(r, t, Gr.C.Target)).toBe(true)
      expect(Gr.C.Target.value[t]).toBe(Gf.C.Target.value[t])
      expect(Gr.C.Target.strength[t]).toBe(Gf.C.Target.strength[t])
    }
    expect(hasComponent(r, Gr.projectile, Gr.C.Projectile)).toBe(true)
    expect(scene.metrics?.(r)).toEqual(scene.metrics?.(fresh))
    // the same game on both gives the same result to the last bit
    for (const x of [r, fresh]) {
      settle(x)
      shoot(x, GOOD[0], GOOD[1])
      stepN(x, 300)
    }
    expect(Array.from(r.components.Position.x)).toEqual(Array.from(fresh.components.Position.x))
    expect(game(r).score).toBe(game(fresh).score)
  })

  it('30 s after the shot settles: everything is asleep and nothing wakes again', () => {
    const w = loadScene(scene)
    settle(w)
    shoot(w, GOOD[0], GOOD[1])
    let t = 0
    while (game(w).phase === 'flying' && t < 1200) {
      step(w)
      t++
    }
    expect(game(w).phase).toBe('ready')
    let asleepAt = -1
    let wokeAfter = 0
    for (let s = 0; s < 1800; s++) {
      step(w)
      const awake = w.q.awake.dense.length
      if (awake === 0 && asleepAt < 0) asleepAt = s
      else if (awake > 0 && asleepAt >= 0) wokeAfter++
    }
    expect(asleepAt).toBeGreaterThanOrEqual(0)
    expect(asleepAt).toBeLessThan(600) // asleep within 10 s of the turn's end
    expect(wokeAfter).toBe(0)
  })
})
