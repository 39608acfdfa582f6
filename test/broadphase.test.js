import { describe, expect, it } from 'vitest'
import {
  sortByMin,
  sweepAllPairs,
  sweepPairs,
  sweepVisits,
  toSweepOrder,
  updatePairs,
} from '../src/collision/broadphase-sap.js'
import { createPairTable } from '../src/collision/pair-table.js'
import { createGridScratch, gridPairs } from '../src/collision/broadphase-grid.js'
import { createRng } from '../src/math/random.js'
import { runScene } from '../src/headless.js'
import { spawnBox, stepN } from '../src/index.js'
import { rigidWorld } from './helpers/rigid.js'
import rain from '../scenes/rain.js'

/**
 * n random boxes (ids 1..n) of mixed sizes, some huge (walls), classes random.
 * @param {number} seed
 * @param {number} n
 */
function randomBoxes(seed, n) {
  const rng = createRng(seed)
  const aabb = new Float64Array(4 * (n + 1))
  const cls = new Uint8Array(n + 1)
  for (let e = 1; e <= n; e++) {
    const big = rng.next() < 0.03
    const w = big ? rng.range(5, 40) : rng.range(0.1, 1.2)
    const h = big ? rng.range(0.2, 2) : rng.range(0.1, 1.2)
    const x = rng.range(-20, 20),
      y = rng.range(-20, 20)
    aabb.set([x, y, x + w, y + h], 4 * e)
    cls[e] = big ? 0 : [1, 2, 2, 2, 3][rng.int(5)]
  }
  return { aabb, cls, ids: Array.from({ length: n }, (_, i) => i + 1) }
}

/**
 * Brute force: every pair that overlaps and may move something.
 * @param {{ aabb: Float64Array, cls: Uint8Array, ids: number[] }} boxes
 */
function brute({ aabb, cls, ids }) {
  const set = new Set()
  for (const a of ids) {
    for (const b of ids) {
      if (b <= a) continue
      const ca = cls[a],
        cb = cls[b]
      if (ca !== 2 && cb !== 2 && !((ca === 1 && cb === 3) || (ca === 3 && cb === 1))) continue
      const oa = 4 * a,
        ob = 4 * b
      if (
        aabb[ob] > aabb[oa + 2] ||
        aabb[ob + 2] < aabb[oa] ||
        aabb[ob + 1] > aabb[oa + 3] ||
        aabb[ob + 3] < aabb[oa + 1]
      )
        continue
      set.add(`${a},${b}`)
    }
  }
  return set
}

/** @param {Int32Array} out @param {number} n */
function asSet(out, n) {
  const set = new Set()
  for (let i = 0; i < n; i++) {
    const a = out[2 * i],
      b = out[2 * i + 1]
    const key = a < b ? `${a},${b}` : `${b},${a}`
    expect(set.has(key)).toBe(false) // never reported twice
    set.add(key)
  }
  return set
}

describe('broad phase', () => {
  for (const seed of [1, 2, 3]) {
    it(`sort-and-sweep (both axes) and the grid find exactly the brute-force pairs (seed ${seed})`, () => {
      const boxes = randomBoxes(seed, 600)
      const expected = brute(boxes)
      expect(expected.size).toBeGreaterThan(100)
      for (const axis of [0, 1]) {
        const order = Int32Array.from(boxes.ids)
        sortByMin(order, order.length, boxes.aabb, axis)
        const out = new Int32Array(200000)
        const n = sweepPairs(order, order.length, boxes.aabb, boxes.cls, out, axis)
        expect(asSet(out, n)).toEqual(expected)
      }
      for (const cell of [0.5, 1.5, 4]) {
        const out = new Int32Array(200000)
        const n = gridPairs(
          boxes.ids,
          boxes.aabb,
          boxes.cls,
          cell,
          createGridScratch(boxes.ids.length + 1),
          out,
        )
        expect(asSet(out, n)).toEqual(expected)
      }
    })
  }

  it('a too-small output buffer is reported (−1) so the caller can grow it', () => {
    const boxes = randomBoxes(4, 300)
    expect(gridPairs(boxes.ids, boxes.aabb, boxes.cls, 1, createGridScratch(301), new Int32Array(4))).toBe(-1)
  })

  it('the grid broad phase runs a whole scene: nothing escapes, deterministic', () => {
    const run = () => runScene(rain, { seconds: 3, params: { count: 300 }, settings: { broadphase: 'grid' } })
    const a = run(),
      b = run()
    expect(a.metrics.escaped).toBe(0)
    expect(
      Buffer.from(a.world.components.Position.x.buffer).equals(
        Buffer.from(b.world.components.Position.x.buffer),
      ),
    ).toBe(true)
  })
})

/**
 * A square net of n × n boxes 1 m apart, each `size` wide, jittered: every column shares one
 * interval along x and every row one along y, so a sweep along either axis visits about n
 * candidates a box.
 * @param {number} n @param {number} size @param {number} seed
 */
function squareNet(n, size, seed) {
  const rng = createRng(seed)
  const aabb = new Float64Array(4 * (n * n + 1))
  const ids = []
  for (let k = 0; k < n; k++)
    for (let i = 0; i < n; i++) {
      const e = 1 + k * n + i
      const x = k + rng.range(-0.05, 0.05),
        y = i + rng.range(-0.05, 0.05)
      aabb.set([x - size / 2, y - size / 2, x + size / 2, y + size / 2], 4 * e)
      ids.push(e)
    }
  return { aabb, cls: new Uint8Array(n * n + 1).fill(2), ids }
}

describe('the pair list rebuilt on a grid (src/collision/broadphase.js rebuildPairs)', () => {
  const cases = [
    ['random boxes with walls', () => randomBoxes(5, 800)],
    ['a square net', () => squareNet(40, 1.2, 6)],
  ]
  for (const [name, make] of /** @type {[string, () => ReturnType<typeof randomBoxes>][]} */ (cases)) {
    it(`${name}: the grid's pairs put in sweep order are the sweep's list, pair for pair`, () => {
      const boxes = make()
      for (const axis of [0, 1]) {
        const n = boxes.ids.length
        const order = Int32Array.from(boxes.ids)
        sortByMin(order, n, boxes.aabb, axis)
        const sweep = new Int32Array(400000)
        const ns = sweepAllPairs(order, n, boxes.aabb, sweep, axis, new Float64Array(4 * n))
        expect(ns).toBeGreaterThan(500)
        for (const cell of [0.7, 2.5]) {
          const grid = new Int32Array(400000)
          const ng = gridPairs(boxes.ids, boxes.aabb, boxes.cls, cell, createGridScratch(n + 1), grid, true)
          expect(ng).toBe(ns)
          const pos = new Int32Array(n + 1)
          for (let i = 0; i < n; i++) pos[order[i]] = i
          toSweepOrder(grid, ng, order, pos, n, new Int32Array(n + 1), new Int32Array(2 * ng))
          expect(Array.from(grid.subarray(0, 2 * ng))).toEqual(Array.from(sweep.subarray(0, 2 * ns)))
        }
        // with collision groups (ids in three negative groups and group 0): both leave out
        // exactly the pairs that share a negative group, and still agree pair for pair
        const group = new Int32Array(n + 1)
        for (const e of boxes.ids) group[e] = [0, -1, -2, -3][e % 4]
        const sweepG = new Int32Array(400000)
        const nsg = sweepAllPairs(order, n, boxes.aabb, sweepG, axis, new Float64Array(4 * n), group)
        const same = (/** @type {number} */ p) =>
          group[sweep[2 * p]] < 0 && group[sweep[2 * p]] === group[sweep[2 * p + 1]]
        const want = []
        for (let p = 0; p < ns; p++) if (!same(p)) want.push(sweep[2 * p], sweep[2 * p + 1])
        expect(nsg).toBeLessThan(ns)
        expect(Array.from(sweepG.subarray(0, 2 * nsg))).toEqual(want)
        const gridG = new Int32Array(400000)
        const ngg = gridPairs(
          boxes.ids,
          boxes.aabb,
          boxes.cls,
          2.5,
          createGridScratch(n + 1),
          gridG,
          true,
          group,
        )
        const pos = new Int32Array(n + 1)
        for (let i = 0; i < n; i++) pos[order[i]] = i
        toSweepOrder(gridG, ngg, order, pos, n, new Int32Array(n + 1), new Int32Array(2 * ngg))
        expect(Array.from(gridG.subarray(0, 2 * ngg))).toEqual(want)
      }
    })
  }

  it('sweepVisits estimates the candidates a sweep visits: ~n a box in an n × n net, few in a loose scatter', () => {
    const net = squareNet(60, 1.2, 7)
    const order = Int32Array.from(net.ids)
    sortByMin(order, order.length, net.aabb, 0)
    // a column's 60 boxes, and part of the next column's (1.2 m boxes, 1 m apart), lie ahead of
    // a box on average by half of that
    const v = sweepVisits(order, order.length, net.aabb, 0, 1)
    expect(v).toBeGreaterThan(40)
    expect(v).toBeLessThan(130)
    expect(Math.abs(sweepVisits(order, order.length, net.aabb, 0, 16) - v)).toBeLessThan(0.25 * v)
    const loose = randomBoxes(8, 600)
    const lo = Int32Array.from(loose.ids)
    sortByMin(lo, lo.length, loose.aabb, 0)
    expect(sweepVisits(lo, lo.length, loose.aabb, 0, 1)).toBeLessThan(20)
  })
})

describe('persistent pairs (fat boxes, refits, incremental repair)', () => {
  it('after every step of a falling, settling pile the kept pair list is exactly the fat-box overlaps (brute force)', () => {
    let checked = 0,
      repaired = 0,
      kept = 0
    runScene(rain, {
      seconds: 8,
      params: { count: 250 },
      settings: { enableSleep: false },
      onStep(w) {
        const bp = /** @type {NonNullable<typeof w.broadphase>} */ (w.broadphase)
        const ids = [...w.q.colliders.dense]
        const fat = bp.fat
        /** @type {Set<string>} */
        const want = new Set()
        for (let i = 0; i < ids.length; i++)
          for (let j = i + 1; j < ids.length; j++) {
            const a = ids[i],
              b = ids[j]
            if (bp.cls[a] === 0 && bp.cls[b] === 0) continue // static pairs are never needed
            if (fat[4 * a] > fat[4 * b + 2] || fat[4 * b] > fat[4 * a + 2]) continue
            if (fat[4 * a + 1] > fat[4 * b + 3] || fat[4 * b + 1] > fat[4 * a + 3]) continue
            want.add(a < b ? `${a},${b}` : `${b},${a}`)
          }
        /** @type {Set<string>} */
        const got = new Set()
        for (let p = 0; p < bp.allCount; p++) {
          const a = bp.all[2 * p],
            b = bp.all[2 * p + 1]
          if (bp.cls[a] === 0 && bp.cls[b] === 0) continue
          const k = a < b ? `${a},${b}` : `${b},${a}`
          expect(got.has(k), `pair ${k} listed twice`).toBe(false)
          got.add(k)
        }
        expect(got).toEqual(want)
        // every swept box lies inside its fat box
        for (const e of ids)
          if (bp.cls[e] !== 3)
            for (let k = 0; k < 2; k++) {
              expect(bp.aabb[4 * e + k]).toBeGreaterThanOrEqual(fat[4 * e + k])
              expect(bp.aabb[4 * e + 2 + k]).toBeLessThanOrEqual(fat[4 * e + 2 + k])
            }
        checked++
        if (bp.refits === 0) kept++
        else if (8 * bp.refits < ids.length) repaired++
      },
    })
    expect(checked).toBeGreaterThan(400)
    // all three paths ran: full sweeps while it falls, repairs as it settles, the list kept at rest
    expect(repaired).toBeGreaterThan(10)
    expect(kept).toBeGreaterThan(10)
  }, 120_000)

  // A repair drops the pairs of the colliders that moved and adds back the ones that still
  // overlap. They used to come back without their memo (last step's manifold index), so the narrow
  // phase looked each one up by key, and filled its key table with every manifold to do so: on
  // every repair step (this pile: 166 of 166; settled rain 4000: 8,500 keys a step for 156 lookups).
  it('a repair gives the pairs it adds back their memos, and pairs new to the list "no manifold last step"', () => {
    // colliders 1..4 along x; 2 moved; pairs (1,2), (2,3), (3,4) listed with memos
    const order = new Int32Array([1, 2, 3, 4])
    const pos = new Int32Array([0, 0, 1, 2, 3])
    const aabb = new Float64Array(4 * 5)
    // 1: [0,1], 2: [0.5,2.5] (moved, now overlaps 1, 3 and 4), 3: [2,3], 4: [2.4,3.4]
    aabb.set([0, 0, 1, 1], 4)
    aabb.set([0.5, 0, 2.5, 1], 8)
    aabb.set([2, 0, 3, 1], 12)
    aabb.set([2.4, 0, 3.4, 1], 16)
    const cls = new Uint8Array([0, 2, 2, 2, 2])
    const moved = new Uint8Array(5)
    moved[2] = 1
    const all = new Int32Array(32)
    all.set([1, 2, 3, 2, 3, 4])
    const memo = new Int32Array(32).fill(-7)
    memo.set([5, 41, 6, 41, 7, 41]) // manifolds 5, 6, 7, collided at step 41
    const n = updatePairs(
      all,
      3,
      order,
      pos,
      4,
      aabb,
      moved,
      new Int32Array([2]),
      1,
      cls,
      new Int32Array(4),
      0,
      1,
      0,
      memo,
      createPairTable(16),
      new Int32Array(32),
      16,
      42,
      null,
    )
    /** @type {Map<string, [number, number]>} */
    const got = new Map()
    for (let p = 0; p < n; p++) {
      const a = all[2 * p],
        b = all[2 * p + 1]
      got.set(a < b ? `${a},${b}` : `${b},${a}`, [memo[2 * p], memo[2 * p + 1]])
    }
    expect(got).toEqual(
      new Map([
        ['3,4', [7, 41]], // kept, with its memo
        ['1,2', [5, 41]], // dropped and added back: its own memo again (either order)
        ['2,3', [6, 41]],
        ['2,4', [-1, 41]], // new to the list: no manifold at step 41
      ]),
    )
  })

  it('on a settling pile the narrow phase never fills its key table on a repair step (sleeping off)', () => {
    let repaired = 0,
      filledOnRepair = 0
    runScene(rain, {
      seconds: 8,
      params: { count: 250 },
      settings: { enableSleep: false },
      onStep(w) {
        const bp = /** @type {NonNullable<typeof w.broadphase>} */ (w.broadphase)
        if (!(bp.refits > 0 && 8 * bp.refits < w.q.colliders.dense.length)) return
        repaired++
        if (bp.tableFilled) filledOnRepair++
      },
    })
    expect(repaired).toBeGreaterThan(100)
    expect(filledOnRepair).toBe(0)
  }, 60_000)

  // Two shapes sharing a negative group never collide, so the pair list leaves their pair out
  // (the 100 × 100 joint grid, whose discs share one: 36,457 listed pairs → none, about 10% of
  // its step). The group is a component array a game may write at any time: the list is then
  // built again. Two boxes at rest, one inside the other, are the case where nothing else would
  // rebuild it (neither leaves its fat box).
  it('a pair left out for a shared negative group comes back when a group is written: two resting, overlapping boxes push apart', () => {
    const world = rigidWorld({ enableSleep: false })
    spawnBox(world, { x: 0, y: 1, width: 20, height: 1, type: 'static' })
    const a = spawnBox(world, { x: 0, y: 0, width: 1, height: 1, group: -3 })
    const b = spawnBox(world, { x: 0.3, y: 0, width: 1, height: 1, group: -3 })
    stepN(world, 120) // settled on the floor, overlapping: they share group −3
    const bp = /** @type {NonNullable<typeof world.broadphase>} */ (world.broadphase)
    const listed = () => {
      for (let p = 0; p < bp.allCount; p++) {
        const x = bp.all[2 * p],
          y = bp.all[2 * p + 1]
        if ((x === a && y === b) || (x === b && y === a)) return true
      }
      return false
    }
    const { Position } = world.components
    expect(listed()).toBe(false)
    expect(Math.abs(Position.x[b] - Position.x[a])).toBeLessThan(0.31)
    expect(bp.refits).toBe(0) // at rest: only a rebuild can bring the pair back
    world.components.CollisionFilter.group[b] = 0
    stepN(world, 1)
    expect(listed()).toBe(true)
    stepN(world, 120)
    // pushed apart until they no longer overlap (1 m wide boxes: centres ≥ 1 m apart, less the slop)
    expect(Math.abs(Position.x[b] - Position.x[a])).toBeGreaterThan(0.95)
  })
})
