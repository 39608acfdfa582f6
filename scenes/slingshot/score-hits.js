import { addComponent, hasComponent, query } from 'bitecs'
import { contactsOf, decodeValue, defineSystem, encodeValue, Phase, removeBody } from 'bitphys'
import { createGameComponents, loadProjectile } from './level.js'
import { cueSound, sceneResources } from '../resources.js'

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
 * Reads world.events (contactsOf), Velocity; writes sceneResources(world).slingshot, removes targets.
 */
export const scoreHits = defineSystem({
  name: 'scoreHits',
  phase: Phase.Events,
  state: { save: saveGame, load: loadGame },
  setup(world) {
    sceneResources(world).slingshotHits = {
      hits: /** @type {any[]} */ ([]),
      doomed: /** @type {number[]} */ ([]),
    }
  },
  run(world, dt) {
    /** @type {import('./level.js').GameState} */
    const G = sceneResources(world).slingshot
    if (!G) return
    const S = sceneResources(world).slingshotHits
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
      cueSound(world, 'score')
      G.score += Target.value[t]
      G.targetsLeft--
      removeBody(world, t)
    }
    if (G.targetsLeft === 0 && G.phase !== 'won') {
      G.phase = 'won'
      cueSound(world, 'win')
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
    G.turnEnd = world.time
    if (G.shots <= 0) {
      G.phase = 'over'
      cueSound(world, 'lose')
    } else {
      loadProjectile(world, G)
      G.phase = 'ready'
    }
  },
})

// ---- snapshot state (a SystemState): the game's state and its own components, so that a
// restored world plays on as the original would (and restartLevel is one restore) ------------

/**
 * @param {import('bitphys').PhysicsWorld} world
 */
function saveGame(world) {
  /** @type {import('./level.js').GameState | undefined} */
  const G = sceneResources(world).slingshot
  if (!G) return null
  const { C, ...plain } = G
  const targets = []
  const projectiles = []
  for (const e of world.q.bodies.dense) {
    if (hasComponent(world, e, C.Target)) targets.push([e, C.Target.value[e], C.Target.strength[e]])
    if (hasComponent(world, e, C.Projectile)) projectiles.push(e)
  }
  return {
    game: encodeValue('slingshot', plain),
    targets: encodeValue('slingshot.targets', targets),
    projectiles,
    level: encodeValue('slingshotLevel', sceneResources(world).slingshotLevel),
  }
}

/**
 * @param {import('bitphys').PhysicsWorld} world @param {unknown} data
 * @param {import('bitphys').RestoreContext} ctx
 */
function loadGame(world, data, { where, liveId }) {
  if (data === null) return
  const o = /** @type {Record<string, unknown>} */ (data)
  if (typeof o !== 'object' || Array.isArray(o)) throw new Error(`${where} must be an object`)
  const plain = /** @type {any} */ (decodeValue(`${where}.game`, o.game))
  if (plain === null || typeof plain !== 'object') throw new Error(`${where}.game must be the game state`)
  const C = createGameComponents(world.settings.capacity)
  const targets = decodeValue(`${where}.targets`, o.targets)
  const projectiles = o.projectiles
  if (!Array.isArray(targets) || !Array.isArray(projectiles))
    throw new Error(`${where}: targets and projectiles must be lists`)
  for (let i = 0; i < targets.length; i++) {
    const t = targets[i]
    if (!Array.isArray(t) || t.length !== 3 || typeof t[1] !== 'number' || typeof t[2] !== 'number')
      throw new Error(`${where}.targets[${i}] must be [entity, value, strength]`)
    const e = liveId(`${where}.targets[${i}][0]`, t[0])
    addComponent(world, e, C.Target)
    C.Target.value[e] = t[1]
    C.Target.strength[e] = t[2]
  }
  for (let i = 0; i < projectiles.length; i++)
    addComponent(world, liveId(`${where}.projectiles[${i}]`, projectiles[i]), C.Projectile)
  sceneResources(world).slingshot = { ...plain, C }
  sceneResources(world).slingshotLevel = /** @type {import('../resources.js').SlingshotLevel} */ (
    decodeValue(`${where}.level`, o.level)
  )
}
