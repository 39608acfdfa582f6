// settings.workers: the contact solve shared by helper threads (src/solver/parallel.js). The
// threads split each graph colour's rows, and how they split them must never show in the
// result: the state after the steps is compared byte for byte across thread counts, against the
// same settings solved in one thread (the team stopped before the first step).
import { createHash } from 'node:crypto'
import { describe, expect, it } from 'vitest'
import { removeBody, restore, snapshot, solverThreads, spawnBox, spawnCircle, step } from '../src/index.js'
import { createRng } from '../src/math/random.js'
import { stopTeam, sweepShare } from '../src/solver/parallel.js'
import { rigidBodySystems } from '../systems/index.js'
import { spawnJointNet } from './helpers/joint-net.js'
import { rigidWorld } from './helpers/rigid.js'

/**
 * sha256 of the poses and velocities of every entity id.
 * @param {import('../src/world.js').PhysicsWorld} world
 */
function stateHash(world) {
  const c = world.components
  const h = createHash('sha256')
  for (const a of [
    c.Position.x,
    c.Position.y,
    c.Angle.value,
    c.Velocity.x,
    c.Velocity.y,
    c.AngularVelocity.value,
  ]) {
    h.update(new Uint8Array(a.buffer, a.byteOffset, a.byteLength))
  }
  return h.digest('hex')
}

/**
 * A pile big enough that its colours are shared at 4 threads (≥ 4 × 48 rows each): 700 discs
 * and boxes falling into a 24 m box, and a 10 × 10 joint net beside them.
 * @param {Partial<import('../src/settings.js').WorldSettings>} settings
 */
function pileWorld(settings) {
  const world = rigidWorld({ capacity: 2048, ...settings })
  const rng = createRng(11)
  spawnBox(world, { x: 0, y: 1, width: 26, height: 2, type: 'static' })
  spawnBox(world, { x: -13, y: -15, width: 2, height: 32, type: 'static' })
  spawnBox(world, { x: 13, y: -15, width: 2, height: 32, type: 'static' })
  for (let i = 0; i < 700; i++) {
    const x = -11 + (i % 28) * 0.8 + rng.range(-0.1, 0.1)
    const y = -1 - Math.floor(i / 28) * 0.9
    if (i % 5 === 0) spawnBox(world, { x, y, angle: rng.range(0, 3), width: 0.6, height: 0.5 })
    else spawnCircle(world, { x, y, radius: rng.range(0.2, 0.38) })
  }
  spawnJointNet(world, 10)
  return world
}

/** @param {import('../src/world.js').PhysicsWorld} world */
function team(world) {
  const t = world.resources.contactSolver.team
  if (t === null) throw new Error('no team')
  return t
}

describe('parallel solve (settings.workers)', () => {
  it('gives bit-identical state after 600 steps in 1, 2 and 4 threads, and the threads did share the sweeps', async () => {
    /** @type {Record<string, string>} */
    const hashes = {}
    /** @type {Record<string, number>} */
    const jobs = {}
    for (const workers of [2, 4]) {
      const world = pileWorld({ workers, enableSleep: false })
      expect(await solverThreads(world)).toBe(workers)
      for (let i = 0; i < 600; i++) step(world)
      hashes[`${workers} threads`] = stateHash(world)
      jobs[workers] = team(world).jobs
      stopTeam(team(world), 'test done')
    }
    // the same settings, every sweep in this thread
    const alone = pileWorld({ workers: 4, enableSleep: false })
    stopTeam(team(alone), 'swept in-thread')
    for (let i = 0; i < 600; i++) step(alone)
    hashes['1 thread'] = stateHash(alone)
    expect(new Set(Object.values(hashes)).size, JSON.stringify(hashes, null, 1)).toBe(1)
    // 4 substeps × 3 sweeps a step, most of them shared (the settled pile's colours are large)
    for (const w of [2, 4]) expect(jobs[w]).toBeGreaterThan(600 * 12 * 0.5)
    expect(team(alone).jobs).toBe(0)
  }, 120_000)

  it('stays bit-identical through sleep, wake and churn (rows growing and shrinking), in 2 threads and in 1', async () => {
    /** @param {boolean} threaded */
    const run = async (threaded) => {
      const world = pileWorld({ workers: 2, enableSleep: true })
      if (threaded) await solverThreads(world)
      else stopTeam(team(world), 'in-thread')
      const rng = createRng(3)
      /** @type {number[]} */
      const spawned = []
      for (let i = 0; i < 600; i++) {
        // a disc every 3rd step, the oldest removed every 5th: the row count moves both ways
        if (i % 3 === 0) spawned.push(spawnCircle(world, { x: rng.range(-10, 10), y: -28, radius: 0.3 }))
        if (i % 5 === 0 && spawned.length > 40) removeBody(world, /** @type {number} */ (spawned.shift()))
        step(world)
      }
      return { hash: stateHash(world), jobs: team(world).jobs }
    }
    const a = await run(true)
    const b = await run(false)
    expect(a.hash).toBe(b.hash)
    expect(a.jobs).toBeGreaterThan(0)
  }, 120_000)

  it('a snapshot of a threaded world restores into a threaded world that goes on bit-identically', async () => {
    const world = pileWorld({ workers: 2, enableSleep: false })
    await solverThreads(world)
    for (let i = 0; i < 200; i++) step(world)
    const snap = snapshot(world)
    for (let i = 0; i < 200; i++) step(world)
    const back = restore(JSON.parse(JSON.stringify(snap)), { systems: rigidBodySystems })
    expect(back.settings.workers).toBe(2)
    expect(await solverThreads(back)).toBe(2)
    for (let i = 0; i < 200; i++) step(back)
    expect(stateHash(back)).toBe(stateHash(world))
    expect(team(back).jobs).toBeGreaterThan(0)
    stopTeam(team(world), 'test done')
    stopTeam(team(back), 'test done')
  }, 60_000)

  it('workers 1 (the default) starts no thread and keeps the one-thread sweep order', async () => {
    const world = rigidWorld({})
    expect(world.settings.workers).toBe(1)
    expect(world.resources.contactSolver.team).toBe(null)
    expect(world.resources.contactSolver.coloured).toBe(false)
    expect(await solverThreads(world)).toBe(1)
    // and its velocities are ordinary arrays (nothing shared)
    expect(world.components.Velocity.x.buffer).toBeInstanceOf(ArrayBuffer)
    const two = rigidWorld({ workers: 2 })
    expect(two.components.Velocity.x.buffer).toBeInstanceOf(SharedArrayBuffer)
    stopTeam(team(two), 'test done')
  })

  it('rejects a workers value that is not an integer in 1..64, naming the field and the value', () => {
    for (const bad of [0, -1, 1.5, 65, Number.NaN, '2']) {
      expect(() => rigidWorld({ workers: /** @type {any} */ (bad) })).toThrow(
        new RegExp(`createPhysicsWorld: workers must be an integer in 1\\.\\.64, got ${String(bad)}`),
      )
    }
  })

  it('a helper that exits stops the team, and the world goes on in-thread with the same result', async () => {
    const world = pileWorld({ workers: 2, enableSleep: false })
    const ref = pileWorld({ workers: 2, enableSleep: false })
    stopTeam(team(ref), 'in-thread')
    await solverThreads(world)
    for (let i = 0; i < 300; i++) {
      step(world)
      step(ref)
    }
    const t = team(world)
    expect(t.jobs).toBeGreaterThan(0)
    await t.helpers[0].terminate()
    expect(t.error).toMatch(/a helper thread exited/)
    expect(await solverThreads(world)).toBe(1)
    for (let i = 0; i < 60; i++) {
      step(world)
      step(ref)
    }
    expect(stateHash(world)).toBe(stateHash(ref))
  }, 60_000)

  it('a thread that never reaches a barrier is blamed after the stall limit instead of hanging the step', () => {
    // one thread of two runs a shared colour: its partner never arrives
    const ctl = new Int32Array(new SharedArrayBuffer(4 * 72))
    ctl[7] = 100
    const colourEnd = new Int32Array(33).fill(400)
    const B = /** @type {any} */ ({ colourEnd })
    let rows = 0
    const run = (
      /** @type {any} */ _B,
      /** @type {number} */ _job,
      /** @type {number} */ from,
      /** @type {number} */ to,
    ) => {
      rows += to - from
    }
    const t0 = Date.now()
    expect(() => sweepShare(ctl, B, 2, 33, 0, 2, run, true)).toThrow(
      /parallel solve \(settings\.workers 2\): a helper thread did not reach the barrier within 3000 ms/,
    )
    expect(Date.now() - t0).toBeGreaterThanOrEqual(3000)
    // thread 0 swept its half of colour 0 (400 rows), then waited
    expect(rows).toBe(200)
  }, 20_000)
})
