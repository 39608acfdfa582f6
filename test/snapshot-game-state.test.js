// A level reset is one restore: what the game sees survives snapshot → JSON → restore, and a game
// snapshotted mid-play and restored plays on exactly as if it had never stopped (issue 28, defect
// 7). Before systems owned their state, restore dropped the sprites' and labels' tables, the
// action definitions (isActionDown threw; defined again, a held key read as a fresh press),
// world.scene and its params (the draw overlay vanished), and every scene's own state.
import { describe, expect, it } from 'vitest'
import {
  attachPipeline,
  createPhysicsWorld,
  defineActions,
  defineSystem,
  isActionDown,
  loadScene,
  Phase,
  restore,
  setLabel,
  setSprite,
  setTint,
  snapshot,
  spawnBox,
  spawnCircle,
  step,
  teleport,
  wasActionPressed,
  wasActionReleased,
  warnOnce,
} from '../src/index.js'
import { SCENES } from '../scenes/index.js'
import { rigidBodySystems, updateActions } from '../systems/index.js'
import platformer from '../scenes/platformer/index.js'
import slingshot, { restartLevel } from '../scenes/slingshot/index.js'
import { SLING } from '../scenes/slingshot/level.js'
import { sceneResources } from '../scenes/resources.js'

/** @param {any} s @returns {any} */
const throughJson = (s) => JSON.parse(JSON.stringify(s))

/** @param {any} w @param {number} e what the render system draws for e (src/render/render-bodies.js) */
function looks(w, e) {
  const R = w.components.Renderable
  const A = sceneResources(w).appearance
  return {
    sprite: R.sprite[e] > 0 ? A?.sprites[R.sprite[e] - 1] : null,
    label: R.label[e] > 0 ? A?.labels[R.label[e] - 1] : null,
    tint: R.tint[e],
  }
}

/** Every component array of the world (poses, velocities, characters, ...), as bytes. @param {any} w */
function bodyBytes(w) {
  /** @type {Buffer[]} */
  const parts = []
  for (const comp of Object.values(w.components))
    for (const a of Object.values(/** @type {Record<string, any>} */ (comp)))
      parts.push(Buffer.from(a.buffer, a.byteOffset, a.byteLength))
  return Buffer.concat(parts)
}

describe('restore keeps the game-facing state', () => {
  it('sprites, labels and tints survive snapshot → JSON → restore', () => {
    const w = createPhysicsWorld({ capacity: 64 })
    attachPipeline(w, rigidBodySystems)
    spawnBox(w, { x: 0, y: 1, width: 10, height: 1, type: 'static' })
    const coin = spawnCircle(w, { x: 0, y: 0, radius: 0.3 })
    const goal = spawnBox(w, { x: 2, y: 0, width: 1, height: 1 })
    setSprite(w, coin, 'sprites/coin.png')
    setLabel(w, goal, 'GOAL')
    setTint(w, goal, 0xff8800)
    for (let i = 0; i < 10; i++) step(w)
    const r = restore(throughJson(snapshot(w)), { systems: rigidBodySystems })
    expect(looks(r, coin)).toEqual({ sprite: 'sprites/coin.png', label: null, tint: 0xffffff })
    expect(looks(r, goal)).toEqual({ sprite: null, label: 'GOAL', tint: 0xff8800 })
    // the tables go on: a new text on another body is a new entry, the old ones stay
    setLabel(r, coin, 'COIN')
    expect(looks(r, coin).label).toBe('COIN')
    expect(looks(r, goal).label).toBe('GOAL')
  })

  it('actions stay defined and a key held across the snapshot is still down, not pressed again', () => {
    const build = () => {
      const w = createPhysicsWorld({ capacity: 64 })
      attachPipeline(w, [updateActions, ...rigidBodySystems])
      defineActions(w, { jump: ['Space'], left: ['ArrowLeft'] })
      return w
    }
    const w = build()
    w.input.keys.add('Space')
    step(w)
    expect(wasActionPressed(w, 'jump')).toBe(true)
    for (let i = 0; i < 5; i++) step(w)
    expect(isActionDown(w, 'jump')).toBe(true)
    expect(wasActionPressed(w, 'jump')).toBe(false)
    const r = restore(throughJson(snapshot(w)), { systems: [updateActions, ...rigidBodySystems] })
    // as it was when the snapshot was taken
    expect(isActionDown(r, 'jump')).toBe(true)
    expect(wasActionPressed(r, 'jump')).toBe(false)
    expect(isActionDown(r, 'left')).toBe(false)
    // the key is still held (world.input.keys): the next step sees it held, not a new press
    step(r)
    expect(isActionDown(r, 'jump')).toBe(true)
    expect(wasActionPressed(r, 'jump')).toBe(false)
    r.input.keys.delete('Space')
    step(r)
    expect(wasActionReleased(r, 'jump')).toBe(true)
  })

  it("world.scene and its params come back, and the scene's draw overlay with them", () => {
    const w = loadScene(slingshot, { params: { shots: 5, strength: 4 } })
    for (let i = 0; i < 30; i++) step(w)
    const r = restore(throughJson(snapshot(w)), { scene: slingshot })
    expect(r.scene).toBe(slingshot)
    expect(r.params).toEqual({ ...w.params })
    expect(r.params.shots).toBe(5)
    expect(typeof r.scene?.draw).toBe('function')
    // the overlay draws the same lines on both (it reads the game's state, restored too)
    /** @param {any} world */
    const drawn = (world) => {
      /** @type {unknown[][]} */
      const calls = []
      const d = {
        line: (/** @type {unknown[]} */ ...a) => calls.push(['line', ...a]),
        circle: (/** @type {unknown[]} */ ...a) => calls.push(['circle', ...a]),
        ring: (/** @type {unknown[]} */ ...a) => calls.push(['ring', ...a]),
        polygon: (/** @type {unknown[]} */ ...a) => calls.push(['polygon', ...a]),
        text: (/** @type {unknown[]} */ ...a) => calls.push(['text', ...a]),
      }
      world.scene.draw(world, d)
      return calls
    }
    expect(drawn(r)).toEqual(drawn(w))
    expect(drawn(r).length).toBeGreaterThan(0)
    expect(slingshot.metrics?.(r)).toEqual(slingshot.metrics?.(w))
  })

  it('warnings already issued stay issued: listed, and not issued again', () => {
    const w = createPhysicsWorld({ capacity: 16 })
    attachPipeline(w, rigidBodySystems)
    const warn = console.warn
    console.warn = () => {}
    try {
      warnOnce(w, 'springs-unstable', 'springs are unstable at this step')
      const r = restore(throughJson(snapshot(w)), { systems: rigidBodySystems })
      expect(r.warnings).toEqual(['springs are unstable at this step'])
      warnOnce(r, 'springs-unstable', 'springs are unstable at this step')
      expect(r.warnings.length).toBe(1)
    } finally {
      console.warn = warn
    }
  })

  it('a restore of a scene needs the scene, and the scene must be the one snapshotted', () => {
    const w = loadScene(slingshot)
    const s = throughJson(snapshot(w))
    expect(() => restore(s, { systems: slingshot.systems })).toThrow(
      /restore: the snapshot is of scene 'slingshot': give options.scene/,
    )
    expect(() => restore(s, { scene: platformer })).toThrow(
      /restore: options.scene is 'platformer', but the snapshot is of scene 'slingshot'/,
    )
    s.scene.params = { $: 'object', v: { ...s.scene.params.v, shots: 99 } }
    expect(() => restore(s, { scene: slingshot })).toThrow(/parameter shots must be <= 10, got 99/)
  })
})

/**
 * The platformer played by a script of held keys: walk right over the first coins, jump onto the
 * step, on to the gap (a fall costs a life and the player starts again), and so on.
 * @param {number} k step index
 * @returns {string[]}
 */
function platformerKeys(k) {
  if (k < 20) return []
  if (k < 240) return k % 50 > 40 ? ['ArrowRight', 'Space'] : ['ArrowRight']
  if (k < 260) return ['ArrowLeft']
  if (k < 700) return k % 70 > 55 ? ['KeyD', 'KeyW'] : ['KeyD']
  return ['ArrowLeft']
}

/** @param {any} w @param {number} k */
function playPlatformer(w, k) {
  // into the gap under the moving platform: a fall, a life lost, back to the start
  if (k === 450) teleport(w, sceneResources(w).platformer.player, { x: 16, y: 2 })
  w.input.keys.clear()
  for (const key of platformerKeys(k)) w.input.keys.add(key)
  step(w)
}

/** The slingshot played by a script of pointer moves: one shot from step 40, another later. */
const SHOT = [2 * Math.cos((6.5 * Math.PI) / 180), -2 * Math.sin((6.5 * Math.PI) / 180)]
/** @param {any} w @param {number} k */
function playSlingshot(w, k) {
  const input = w.input
  const t = k % 400
  if (t >= 40 && t <= 51) {
    const f = Math.min(t - 40, 10) / 10
    input.pointerX = SLING.x - SHOT[0] * f
    input.pointerY = SLING.y - SHOT[1] * f
    input.pointerDown = t <= 50
  }
  step(w)
}

describe('a game snapshotted mid-play and restored continues bit for bit', () => {
  it('platformer: positions, score, lives, coins, the platform and the player to the last bit', () => {
    const a = loadScene(platformer)
    const b = loadScene(platformer)
    const cut = 400
    for (let k = 0; k < cut; k++) {
      playPlatformer(a, k)
      playPlatformer(b, k)
    }
    const mid = /** @type {Record<string, any>} */ (platformer.metrics?.(a))
    const r = restore(throughJson(snapshot(b)), { scene: platformer })
    const m0 = /** @type {Record<string, any>} */ (platformer.metrics?.(r))
    expect(m0).toEqual(mid)
    let changed = false
    for (let k = cut; k < 900; k++) {
      playPlatformer(a, k)
      playPlatformer(r, k)
      const ma = platformer.metrics?.(a)
      expect(platformer.metrics?.(r)).toEqual(ma)
      if (JSON.stringify(ma) !== JSON.stringify({ ...mid, time: ma?.time, grounded: ma?.grounded }))
        changed = true
    }
    expect(Buffer.compare(bodyBytes(r), bodyBytes(a))).toBe(0)
    expect(r.components.Character.grounded).toEqual(a.components.Character.grounded)
    expect(changed).toBe(true) // the game's state moved on after the cut (the test means something)
    const end = /** @type {Record<string, any>} */ (platformer.metrics?.(a))
    expect(end.lives).toBeLessThan(mid.lives) // falls after the cut cost lives on both
    expect(throughJson(snapshot(r))).toEqual(throughJson(snapshot(a)))
  })

  it('slingshot: mid-flight restore gives the same score, shots, phase and tower', () => {
    const a = loadScene(slingshot)
    for (let k = 0; k < 130; k++) playSlingshot(a, k) // the ball is in flight
    expect(sceneResources(a).slingshot.phase).toBe('flying')
    expect(sceneResources(a).slingshot.score).toBe(0) // the hit comes after the cut
    const r = restore(throughJson(snapshot(a)), { scene: slingshot })
    for (let k = 130; k < 900; k++) {
      playSlingshot(a, k)
      playSlingshot(r, k)
      expect(slingshot.metrics?.(r)).toEqual(slingshot.metrics?.(a))
    }
    expect(sceneResources(a).slingshot.score).toBeGreaterThan(0)
    expect(sceneResources(a).slingshot.shots).toBeLessThan(2)
    expect(Buffer.compare(bodyBytes(r), bodyBytes(a))).toBe(0)
    // and the restored world's level restart is still the level as built
    const again = restartLevel(r)
    expect(throughJson(snapshot(again))).toEqual(throughJson(snapshot(loadScene(slingshot))))
  })

  it("a scene system's own state is saved under its name (systems.<name>), not by snapshot.js", () => {
    // a game's own resource, typed through WorldWith
    /** @param {import('../src/index.js').PhysicsWorld} world */
    const counts = (world) =>
      /** @type {import('../src/index.js').WorldWith<{ countSteps: { n: number } }>} */ (world).resources
        .countSteps
    const counter = defineSystem({
      name: 'countSteps',
      phase: Phase.Events,
      setup(world) {
        world.resources.countSteps = { n: 0 }
      },
      run(world) {
        counts(world).n++
      },
      state: {
        save: (world) => ({ n: counts(world).n }),
        load(world, data) {
          counts(world).n = /** @type {{ n: number }} */ (data).n
        },
      },
    })
    const w = createPhysicsWorld({ capacity: 16 })
    attachPipeline(w, [counter])
    for (let i = 0; i < 7; i++) step(w)
    const s = throughJson(snapshot(w))
    expect(s.systems.countSteps).toEqual({ n: 7 })
    const r = restore(s, { systems: [counter] })
    step(r)
    expect(counts(r).n).toBe(8)
  })
})

describe('every registered scene restored mid-run continues as the original', () => {
  for (const entry of SCENES) {
    it(entry.id, async () => {
      const scene = (await entry.load()).default
      const a = loadScene(scene)
      for (let i = 0; i < 90; i++) step(a)
      const r = restore(throughJson(snapshot(a)), { scene })
      expect(scene.metrics?.(r)).toEqual(scene.metrics?.(a))
      for (let i = 0; i < 90; i++) {
        step(a)
        step(r)
      }
      expect(scene.metrics?.(r)).toEqual(scene.metrics?.(a))
      expect(Buffer.compare(bodyBytes(r), bodyBytes(a))).toBe(0)
      expect(r.warnings).toEqual(a.warnings) // issued once, not again after the restore
      expect(throughJson(snapshot(r))).toEqual(throughJson(snapshot(a)))
    })
  }
})
