import { pairKey } from '../src/contacts.js'
import { spawnWeldJoint } from '../src/joints.js'
import { defineSystem, Phase } from '../src/pipeline.js'

/**
 * Welds a Sticky body to what it hits at the end of the first step in which their contact
 * carried a normal impulse.
 *
 * Why a scene needs this next to the engine's own sticky rule: the engine welds on "first touch"
 * (a contact begin, i.e. separation < 0 at the start of a step), but a speculative contact stops
 * the bodies exactly at the surface (separation → 0⁺), so a sticky bullet can hit, stop and slide
 * off without ever overlapping, and the weld never forms (reported to the physics lead). A normal
 * impulse is the physical sign of a collision, so this rule fires for speculative hits too. Once
 * welded the pair is in world.noCollide, so neither rule fires twice.
 * Reads world.contacts, Sticky; creates weld joints.
 */
export const weldStickyOnImpact = defineSystem({
  name: 'weldStickyOnImpact',
  phase: Phase.PostSolve,
  requires: ['contacts', 'joints'],
  run(world) {
    const sticky = world.q.sticky
    if (sticky.dense.length === 0) return
    const C = world.contacts
    const cap = world.settings.capacity
    const px = world.components.Position.x,
      py = world.components.Position.y
    for (let i = 0; i < C.count; i++) {
      const a = C.bodyA[i],
        b = C.bodyB[i]
      if (!sticky.has(a) && !sticky.has(b)) continue
      if (world.noCollide.has(pairKey(a, b, cap))) continue
      let impulse = 0
      for (let j = 0; j < C.pointCount[i]; j++) impulse += C.normalImpulse[2 * i + j]
      if (!(impulse > 0)) continue
      // weld at the contact point (anchor on A, relative to A's centre at the end of the step)
      spawnWeldJoint(world, { a, b, x: px[a] + C.anchorAx[2 * i], y: py[a] + C.anchorAy[2 * i] })
    }
  },
})
