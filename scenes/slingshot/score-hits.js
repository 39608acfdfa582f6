import { hasComponent, query } from 'bitecs'
import { contactsOf, defineSystem, Phase, removeBody } from 'bitphys'
import { loadProjectile } from './level.js'

/** a projectile slower than this (m/s) for REST_TIME s, or flying for MAX_FLIGHT s, ends the turn */
const REST_SPEED = 0.05
const REST_TIME = 0.5
const MAX_FLIGHT = 10

/**
 * The game's scoring and turn rules, run after each step's events. A target whose begin events
 * this step include a hit harder than its strength (normal impulse, N·s, from contactsOf: any
 * body, the projectile or a falling crate) is destroyed and its value added to the score. The
 * turn ends when the projectile comes to rest, leaves the level or has flown MAX_FLIGHT s: with
 * no target left the level is won, with no shot left it is over, else the next projectile is
 * loaded.
 * Reads world.events (contactsOf), Velocity; writes world.resources.slingshot, removes targets.
 */
export const scoreHits = defineSystem({
  name: 'scoreHits',
  phase: Phase.Events,
  setup(world) {
    world.resources.slingshotHits = { hits: /** @type {any[]} */ ([]), doomed: /** @type {number[]} */ ([]) }
  },
  run(world, dt) {
    /** @type {import('./level.js').GameState} */
    const G = world.resources.slingshot
    if (!G) return
    const S = world.resources.slingshotHits
    const { Target } = G.C
    S.doomed.length = 0
    for (const t of query(world, [Target])) {
      for (const c of contactsOf(world, t, 'begin', S.hits)) {
        if (c.impulse > Target.strength[t]) {
          S.doomed.push(t)
          break
        }
      }
    }
    for (const t of S.doomed) {
      G.score += Target.value[t]
      G.targetsLeft--
      removeBody(world, t)
    }
    if (G.targetsLeft === 0 && G.phase !== 'won') {
      G.phase = 'won'
      return
    }
    if (G.phase !== 'flying') return
    const e = G.projectile
    const V = world.components.Velocity,
      P = world.components.Position
    G.flightTime += dt
    G.restTime = Math.hypot(V.x[e], V.y[e]) < REST_SPEED ? G.restTime + dt : 0
    const gone = Math.abs(P.x[e]) > 40 || P.y[e] > 5
    if (G.restTime < REST_TIME && G.flightTime < MAX_FLIGHT && !gone) return
    if (gone && hasComponent(world, e, G.C.Projectile)) removeBody(world, e)
    G.projectile = 0
    if (G.shots <= 0) G.phase = 'over'
    else {
      loadProjectile(world, G)
      G.phase = 'ready'
    }
  },
})
