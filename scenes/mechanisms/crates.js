/**
 * The mechanisms board's crates: one is made at the conveyor's start every `interval` seconds,
 * and a crate that has fallen to the pit floor (through the broken bridge, or off its end) is
 * removed, so the board runs for as long as it is left open with a bounded number of bodies.
 * At most MAX_CRATES are alive: the oldest goes first.
 */
import { defineSystem, Phase, removeBody, spawnBox } from 'bitphys'
import { sceneResources } from '../resources.js'

const MAX_CRATES = 40
/** below this a crate is in the pit, m (+y down) */
const PIT_Y = 1.4

export const feedCrates = defineSystem({
  name: 'feedCrates',
  phase: Phase.Forces,
  run(world, dt) {
    const M = sceneResources(world).mechanisms
    const P = world.components.Position
    // the pit first (ids freed here are the ones the new crate may reuse)
    for (let i = M.crates.length - 1; i >= 0; i--)
      if (P.y[M.crates[i]] > PIT_Y) {
        removeBody(world, M.crates[i])
        M.crates.splice(i, 1)
        M.removed++
      }
    M.clock += dt
    if (M.clock < M.interval) return
    M.clock -= M.interval
    if (M.crates.length >= MAX_CRATES) {
      removeBody(world, /** @type {number} */ (M.crates.shift()))
      M.removed++
    }
    M.crates.push(
      spawnBox(world, {
        x: M.spawn.x,
        y: M.spawn.y,
        width: 0.5,
        height: 0.5,
        density: M.crateDensity,
        friction: 0.6,
        color: 0xffb74d,
      }),
    )
    M.made++
  },
})
