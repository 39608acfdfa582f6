/**
 * The Worker-hosted world (bitphys/worker) in Node's worker_threads: the worker steps exactly
 * what the in-thread world steps (poses and events bit for bit, on the SharedArrayBuffer and the
 * transfer path), snapshot/restore across the boundary continues as if uninterrupted, every
 * command's error reaches the caller with the library's own message and leaves the world as it
 * was, and a step the NaN guard stops is reported with the entity it blames and undone.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest'
import {
  loadScene,
  raycast,
  removeBody,
  restore,
  setVelocity,
  applyImpulse,
  snapshot,
  spawnCircle,
  stepN,
} from '../src/index.js'
import { applyMinSubsteps } from '../src/scene.js'
import { createMirror, createWorkerWorld } from '../src/worker/index.js'
import { POSE_FIELDS } from '../src/worker/protocol.js'
import { stopTeam } from '../src/solver/parallel.js'
import rain from '../scenes/rain.js'
import fixture from './fixtures/worker-scene.js'

const RAIN = new URL('../scenes/rain.js', import.meta.url)
const FIXTURE = new URL('./fixtures/worker-scene.js', import.meta.url)
const PARAMS = { count: 150 }

/** The same scene stepped in this thread, as the worker loads it (its substep floor applied). */
function inThread(steps = 0) {
  const w = loadScene(rain, { params: PARAMS })
  applyMinSubsteps(w)
  stepN(w, steps)
  return w
}

/**
 * Every pose field of ids 0..n−1, as raw bits (−0 and NaN payloads count).
 * @param {import('../src/worker/client.js').Poses} p
 */
function poseBits(p) {
  return POSE_FIELDS.map((f) => Buffer.from(/** @type {any} */ (p)[f].buffer).toString('hex'))
}

/** @param {import('../src/world.js').PhysicsWorld} w */
function worldBits(w) {
  const c = w.components
  const n = w.q.bodies.dense.length > 0 ? Math.max(...w.q.bodies.dense) + 1 : 0
  const arrays = [
    c.PrevPosition.x,
    c.PrevPosition.y,
    c.PrevAngle.value,
    c.Position.x,
    c.Position.y,
    c.Angle.value,
    c.Velocity.x,
    c.Velocity.y,
    c.AngularVelocity.value,
    c.Renderable.visible,
    c.Renderable.alpha,
    c.Renderable.tint,
  ]
  return arrays.map((a) => Buffer.from(Float64Array.from(a.slice(0, n)).buffer).toString('hex'))
}

/** @param {Promise<unknown>} p @returns {Promise<any>} the rejection */
async function rejection(p) {
  try {
    await p
  } catch (err) {
    return err
  }
  throw new Error('expected the command to be refused')
}

/** @param {() => unknown} fn @returns {string} what the in-thread call throws */
function thrown(fn) {
  try {
    fn()
  } catch (err) {
    return /** @type {Error} */ (err).message
  }
  throw new Error('expected the in-thread call to throw')
}

describe.each([
  ['SharedArrayBuffer', true],
  ['transferred copies', false],
])('a rain world in a worker, poses on %s', (_name, shared) => {
  /** @type {import('../src/worker/client.js').WorkerWorld} */
  let ww
  beforeAll(async () => {
    ww = await createWorkerWorld({ scene: RAIN, params: PARAMS, paused: true, shared })
  })
  afterAll(async () => {
    await ww?.terminate()
  })

  it('steps bit for bit what the in-thread world steps, events included', async () => {
    expect(ww.shared).toBe(shared)
    /** @type {number[][]} */
    const begins = []
    const off = ww.onStep((s) => begins.push([s.stepCount, ...s.events.begin.a, ...s.events.begin.b]))
    await ww.step(80)
    off()
    const w = loadScene(rain, { params: PARAMS })
    applyMinSubsteps(w)
    /** @type {number[][]} */
    const want = []
    for (let i = 0; i < 80; i++) {
      stepN(w, 1)
      want.push([
        w.stepCount,
        ...w.events.begin.a.slice(0, w.events.begin.count),
        ...w.events.begin.b.slice(0, w.events.begin.count),
      ])
    }
    const p = ww.poses()
    expect(p.stepCount).toBe(80)
    expect(poseBits(p)).toEqual(worldBits(w))
    expect(begins).toEqual(want)
    // the circles fell: a check that the poses are not all still where setup put them
    const start = inThread(0)
    expect(p.y[150]).not.toBe(start.components.Position.y[150])
  })

  it('a snapshot taken in the worker, restored there or here, continues as if uninterrupted', async () => {
    const snap = await ww.snapshot()
    await ww.step(40)
    const straight = poseBits(ww.poses())
    expect(await ww.restore(snap)).toBe(80)
    await ww.step(40)
    expect(poseBits(ww.poses())).toEqual(straight)
    // across the boundary the other way: the worker's snapshot here, this thread's there
    const here = restore(snap, { scene: rain })
    stepN(here, 40)
    expect(worldBits(here)).toEqual(straight)
    expect(worldBits(inThread(120))).toEqual(straight)
    const mine = snapshot(inThread(100))
    await ww.restore(mine)
    await ww.step(20)
    expect(poseBits(ww.poses())).toEqual(straight)
  })

  it("every command's error reaches the caller with the library's message; the world is unchanged", async () => {
    const before = JSON.stringify(await ww.snapshot())
    const w = inThread(0)
    const cases = /** @type {[Promise<unknown>, string | RegExp][]} */ ([
      [
        ww.call('spawnCircle', { x: 0, y: 0, radius: -1 }),
        thrown(() => spawnCircle(w, { x: 0, y: 0, radius: -1 })),
      ],
      [
        ww.call('spawnCircle', { x: 0, y: 0, radius: 1, thicknes: 2 }),
        thrown(() => spawnCircle(w, /** @type {any} */ ({ x: 0, y: 0, radius: 1, thicknes: 2 }))),
      ],
      [ww.remove(9000), thrown(() => removeBody(w, 9000))],
      [ww.call('applyImpulse', 10, Number.NaN, 0), thrown(() => applyImpulse(w, 10, Number.NaN, 0))],
      [ww.call('setVelocity', 10, '1', 0), thrown(() => setVelocity(w, 10, /** @type {any} */ ('1'), 0))],
      [
        ww.call('raycast', { x: 0, y: 0, dx: 0, dy: 0 }),
        thrown(() => raycast(w, { x: 0, y: 0, dx: 0, dy: 0 })),
      ],
      [ww.call('snapshot'), /unknown function 'snapshot'/],
      [ww.input({ dragTarget: 9000 }), /WorkerWorld\.input: dragTarget must be 0 or a live body, got 9000/],
      [ww.input({ keys: /** @type {any} */ ('Space') }), /WorkerWorld\.input: keys must be an array/],
      [ww.step(-1), /WorkerWorld\.step: count must be an integer >= 0, got -1/],
      [ww.setTimeScale(0), /WorkerWorld\.setTimeScale: scale must be a number in \(0, 64\], got 0/],
      [
        ww.reload({ params: { count: -5 } }),
        /WorkerWorld\.reload: scene 'rain': parameter count must be >= 1, got -5/,
      ],
      [ww.reload({ params: { cuont: 5 } }), /unknown parameter 'cuont'/],
      [ww.restore({ format: 'nope' }), thrown(() => restore({ format: 'nope' }, { scene: rain }))],
    ])
    for (const [p, msg] of cases) {
      const err = await rejection(p)
      expect(err).toBeInstanceOf(Error)
      if (typeof msg === 'string') expect(err.message).toBe(msg)
      else expect(err.message).toMatch(msg)
    }
    expect(JSON.stringify(await ww.snapshot())).toBe(before)
    // and a good command still works, answered with what the library returns
    const hit = await ww.call('raycast', { x: 20, y: -30, dx: 0, dy: 1 })
    const here = restore(JSON.parse(before), { scene: rain })
    expect(hit).toEqual(raycast(here, { x: 20, y: -30, dx: 0, dy: 1 }))
  })
})

describe('structural changes reach a mirror; failures are reported and undone', () => {
  it("a game's resources and a body's tint and visibility reach the mirror without a rebuild", async () => {
    const ww = await createWorkerWorld({ scene: FIXTURE, paused: true, resources: ['game'] })
    try {
      const mirror = createMirror(ww, fixture)
      const built = mirror.version
      await ww.call('award', 7)
      await ww.call('setTint', 3, 0xff8800)
      await ww.step(1)
      mirror.sync()
      expect(mirror.version).toBe(built)
      expect(mirror.world.resources.game).toEqual({ score: 7 })
      expect(mirror.world.components.Renderable.tint[3]).toBe(0xff8800)
      expect(mirror.world.components.Renderable.visible[4]).toBe(0)
      mirror.dispose()
    } finally {
      await ww.terminate()
    }
  })

  it('spawns and removals rebuild the mirror; its poses are the worker’s', async () => {
    const ww = await createWorkerWorld({ scene: RAIN, params: { count: 40 }, paused: true })
    try {
      const mirror = createMirror(ww, rain)
      const built = mirror.version
      // a grab (the pointer drag's joint) is drawn from the input: no rebuild for it
      await ww.input({ pointerX: 10, pointerY: -10, pointerDown: true, dragTarget: 20 })
      await ww.step(3)
      const snap = /** @type {any} */ (await ww.snapshot())
      expect(snap.systems.dragPointer.joint, 'the drag made its joint').toBeGreaterThan(0)
      mirror.sync()
      expect(mirror.version).toBe(built)
      await ww.input({ pointerDown: false, dragTarget: 0 })
      await ww.step(1)
      mirror.sync()
      expect(mirror.version).toBe(built)
      const v0 = mirror.version
      // a key the page holds down (written into the mirror's input) stays held across a rebuild
      mirror.world.input.keys.add('ArrowRight')
      const e = /** @type {number} */ (await ww.call('spawnCircle', { x: 3, y: -20, radius: 0.5 }))
      await ww.step(5)
      mirror.sync()
      expect(mirror.version).toBeGreaterThan(v0)
      expect([...mirror.world.input.keys]).toEqual(['ArrowRight'])
      expect(mirror.world.q.bodies.has(e)).toBe(true)
      expect(worldBits(mirror.world)).toEqual(poseBits(ww.poses()))
      await ww.remove(e)
      mirror.sync()
      expect(mirror.world.q.bodies.has(e)).toBe(false)
      mirror.dispose()
    } finally {
      await ww.terminate()
    }
  })

  it('a NaN a command causes is reported with the entity and the world is as before the command', async () => {
    const ww = await createWorkerWorld({ scene: FIXTURE, paused: true })
    try {
      expect(ww.info.commands).toEqual(['poison', 'award'])
      await ww.step(10)
      const clean = poseBits(ww.poses())
      const body = 3
      /** @type {any[]} */
      const reported = []
      ww.onError((err) => reported.push(err))
      // paused: the command applies; the step it breaks is refused and undone
      await ww.call('poison', body)
      const err = await rejection(ww.step(1))
      expect(err.message).toMatch(
        new RegExp(`^step: non-finite .* the cause: non-finite Force\\.x = NaN on entity ${body}\\b`),
      )
      expect(err.entity).toBe(body)
      expect(reported.map((r) => r.entity)).toEqual([body])
      expect(ww.paused).toBe(true)
      expect(ww.poses().stepCount).toBe(10)
      expect(poseBits(ww.poses())).toEqual(clean)
      // running: the command's own promise is rejected and the world is back before it
      await ww.reload()
      await ww.play()
      const err2 = await rejection(ww.call('poison', 2))
      expect(err2.entity).toBe(2)
      expect(err2.message).toMatch(/on entity 2\b/)
      expect(ww.paused).toBe(true)
      const snap = await ww.snapshot()
      const back = restore(snap, { scene: fixture })
      expect(back.failed).toBe(false)
      expect(Number.isFinite(back.components.Force.x[2])).toBe(true)
      // and it runs on from there
      const n = back.stepCount
      expect(await ww.step(30)).toBe(n + 30)
      const p = /** @type {any} */ (ww.poses())
      expect(POSE_FIELDS.every((f) => p[f].every(Number.isFinite))).toBe(true)
    } finally {
      await ww.terminate()
    }
  })
})

describe('a Worker-hosted world with a threaded solve (settings.workers 2: helpers inside the worker)', () => {
  it('steps bit for bit what the in-thread world with the same settings steps, and differs from workers 1', async () => {
    // 1000 discs: enough rows that the colours are shared by two threads once the pile forms
    const params = { count: 1000 }
    const settings = { workers: 2 }
    const ww = await createWorkerWorld({ scene: RAIN, params, settings, paused: true })
    try {
      await ww.step(150)
      const got = poseBits(ww.poses())
      const w = loadScene(rain, { params, settings })
      applyMinSubsteps(w)
      stepN(w, 150)
      expect(got).toEqual(worldBits(w))
      // the one-thread order gives other bits: the worker did run the coloured solve
      const one = loadScene(rain, { params })
      applyMinSubsteps(one)
      stepN(one, 150)
      expect(got).not.toEqual(worldBits(one))
      for (const x of [w, one]) {
        const team = x.resources.contactSolver?.team
        if (team) stopTeam(team, 'test done')
      }
    } finally {
      await ww.terminate()
    }
  }, 60_000)
})
