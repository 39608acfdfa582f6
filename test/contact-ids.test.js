// Contacts have stable ids (ContactStore.cid): a contact's begin and end events carry the same
// id, ids are never reused in a world, and they survive sleep, waking, the store's swaps and
// compactions, removal and snapshot/restore (docs/architecture.md, "Structural changes").
import { describe, expect, it } from 'vitest'
import {
  applyImpulse,
  contactsOf,
  loadScene,
  removeBody,
  restore,
  snapshot,
  spawnBox,
  spawnCircle,
  step,
} from '../src/index.js'
import { getScene } from '../scenes/index.js'
import { rigidBodySystems } from '../systems/index.js'
import { rigidWorld } from './helpers/rigid.js'

/**
 * Every begin and end event of the world's steps, checked as they come: a contact's touches
 * alternate begin, end, begin… under one id (a contact lives while detection finds its pair,
 * touching or within the speculative margin, so it may touch more than once), an id always names
 * the same shape pair, and an end closes an open begin.
 * @param {import('../src/world.js').PhysicsWorld} world @param {number} steps
 * @param {{ begins: Map<number, string>, ends: Map<number, string>, open: Set<number> }} log
 *   contact id → "shapeA-shapeB" of its begins and of its ends, and the ids touching now
 */
function record(world, steps, log) {
  for (let s = 0; s < steps; s++) {
    step(world)
    for (const kind of /** @type {const} */ (['begin', 'end'])) {
      const l = world.events[kind]
      for (let k = 0; k < l.count; k++) {
        const id = l.contact[k]
        const pair = `${l.shapeA[k]}-${l.shapeB[k]}`
        expect(id).toBeGreaterThan(0)
        const named = log.begins.get(id)
        if (named !== undefined) expect(named, `contact ${id} names one pair`).toBe(pair)
        if (kind === 'begin') {
          expect(log.open.has(id), `begin ${id} (${pair}) while it touches`).toBe(false)
          log.begins.set(id, pair)
          log.open.add(id)
        } else {
          expect(log.open.has(id), `end ${id} (${pair}) of an open begin`).toBe(true)
          log.ends.set(id, pair)
          log.open.delete(id)
        }
      }
    }
  }
}

/** @returns {{ begins: Map<number, string>, ends: Map<number, string>, open: Set<number> }} */
const newLog = () => ({ begins: new Map(), ends: new Map(), open: new Set() })

describe('contact ids', () => {
  it('a bouncing ball: each touch has its own id, the same in its begin and its end', () => {
    const world = rigidWorld()
    const ground = spawnBox(world, { x: 0, y: 1, width: 10, height: 1, type: 'static' })
    const ball = spawnCircle(world, { x: 0, y: -2, radius: 0.25, restitution: 0.8 })
    const log = newLog()
    record(world, 240, log)
    expect(log.begins.size).toBeGreaterThan(2) // it bounced several times
    const ids = [...log.begins.keys()]
    for (let i = 1; i < ids.length; i++) expect(ids[i]).toBeGreaterThan(ids[i - 1])
    // always the same pair (the kernel's order: the box's shape first)
    for (const id of ids) expect(log.begins.get(id)).toBe(`${ground}-${ball}`)
    // contactsOf carries it, seen from either body
    const w2 = rigidWorld()
    spawnBox(w2, { x: 0, y: 1, width: 10, height: 1, type: 'static' })
    const b2 = spawnCircle(w2, { x: 0, y: -0.5, radius: 0.25 })
    let seen = 0
    for (let s = 0; s < 60 && seen === 0; s++) {
      step(w2)
      const c = contactsOf(w2, b2, 'begin')
      if (c.length > 0) {
        seen = c[0].contact
        expect(seen).toBe(w2.events.begin.contact[0])
      }
    }
    expect(seen).toBeGreaterThan(0)
  })

  it('rain 1000 for 10 s, asleep and woken again: touches alternate under their ids, an id names one pair, waking begins none again', async () => {
    const world = loadScene(await getScene('rain'), { params: { count: 1000 } })
    const log = newLog()
    record(world, 600, log)
    const asleep = world.q.sleeping.dense.length
    expect(asleep).toBeGreaterThan(0)
    // wake the pile with a push on every sleeping body: the contacts it keeps keep their ids, and
    // waking begins none of them again (the begins of that step are new contacts, if any)
    const open = new Set(log.open)
    for (const e of [...world.q.sleeping.dense]) applyImpulse(world, e, 0, -1e-6)
    record(world, 1, log)
    for (let k = 0; k < world.events.begin.count; k++)
      expect(open.has(world.events.begin.contact[k])).toBe(false)
    record(world, 120, log)
  }, 60_000)

  it('a removed body: the end events its removal raises carry the ids of its begins', () => {
    const world = rigidWorld({ gravity: { x: 0, y: 0 } })
    const a = spawnBox(world, { x: 0, y: 0, width: 1, height: 1 })
    spawnBox(world, { x: 0.99, y: 0, width: 1, height: 1 })
    spawnBox(world, { x: -0.99, y: 0, width: 1, height: 1 })
    const log = newLog()
    record(world, 2, log)
    const mine = [...log.begins].filter(([, p]) => p.split('-').map(Number).includes(a)).map(([id]) => id)
    expect(mine.length).toBe(2)
    removeBody(world, a)
    record(world, 1, log)
    for (const id of mine) expect(log.ends.has(id)).toBe(true)
  })

  it('a contact begun before a snapshot ends after restore with the same id; new ids continue the serial', () => {
    const world = rigidWorld()
    spawnBox(world, { x: 0, y: 1, width: 10, height: 1, type: 'static' })
    spawnCircle(world, { x: 0, y: -1, radius: 0.25, restitution: 0.9 })
    const log = newLog()
    // until the ball is on the ground (a begin without its end yet)
    let s = 0
    while (s < 300 && log.open.size === 0) {
      record(world, 1, log)
      s++
    }
    expect(log.open.size).toBe(1)
    const back = restore(JSON.parse(JSON.stringify(snapshot(world))), { systems: rigidBodySystems })
    const last = Math.max(...log.begins.keys())
    record(back, 240, log)
    expect(log.ends.has(last)).toBe(true) // ended in the restored world with its own id
    const later = [...log.begins.keys()].filter((id) => id > last)
    expect(later.length).toBeGreaterThan(0)
    expect(Math.min(...later)).toBe(last + 1)
  })
})
