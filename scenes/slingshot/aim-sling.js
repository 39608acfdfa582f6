import { setBodyType, setVelocity, teleport, defineSystem, Phase, removeBody } from 'bitphys'
import { playAgainPressed } from '../game-hud.js'
import { buildLevel, loadProjectile, SLING } from './level.js'
import { clearSoundCues, sceneResources } from '../resources.js'

/**
 * Aim and launch (the game's input rule). A press within grabRadius of the projectile in the
 * sling grabs it; while held, the projectile follows the pointer, its pull (sling − projectile)
 * capped at maxPull; releasing launches it at launchGain × pull (m/s per m of pull), towards the
 * sling and beyond, and spends a shot. A release with a pull under minPull puts it back: no shot.
 * On the win or out-of-shots screen a press on Play again, or Enter, plays the level again
 * (playAgain).
 * Reads world.input and sceneResources(world).slingshot; moves the projectile through the public API.
 */
export const aimSling = defineSystem({
  name: 'aimSling',
  phase: Phase.Input,
  // the scene takes primary presses itself: the gallery does not pan on them
  provides: ['pointer'],
  run(world) {
    /** @type {import('./level.js').GameState} */
    const G = sceneResources(world).slingshot
    if (!G) return
    clearSoundCues(world)
    const input = world.input
    if ((G.phase === 'won' || G.phase === 'over') && playAgainPressed(world)) {
      playAgain(world, G)
      G.wasDown = input.pointerDown // the press that played again does not grab
      return
    }
    const e = G.projectile
    if (G.phase === 'ready' && input.pointerDown && !G.wasDown && e !== 0) {
      const P = world.components.Position
      const dx = input.pointerX - P.x[e],
        dy = input.pointerY - P.y[e]
      if (dx * dx + dy * dy <= G.rules.grabRadius * G.rules.grabRadius) G.phase = 'aiming'
    }
    if (G.phase === 'aiming') {
      let px = SLING.x - input.pointerX,
        py = SLING.y - input.pointerY
      const len = Math.hypot(px, py)
      if (len > G.rules.maxPull) {
        px *= G.rules.maxPull / len
        py *= G.rules.maxPull / len
      }
      G.pullX = px
      G.pullY = py
      if (input.pointerDown) teleport(world, e, { x: SLING.x - px, y: SLING.y - py })
      else {
        const pull = Math.hypot(px, py)
        teleport(world, e, { x: SLING.x, y: SLING.y })
        if (pull < G.rules.minPull) {
          G.phase = 'ready' // a tap or a tiny pull: nothing happens
        } else {
          // the band pulls it back through the sling: launch from the sling at gain × pull
          setBodyType(world, e, 'dynamic')
          setVelocity(world, e, G.rules.launchGain * px, G.rules.launchGain * py)
          G.shots--
          G.phase = 'flying'
          G.flightTime = G.restTime = 0
        }
        G.pullX = G.pullY = 0
      }
    }
    G.wasDown = input.pointerDown
  },
})

/**
 * The level again, in this world: every body removed (newest first), the level and a projectile
 * built again, the game's state back to its start (score 0, the level's shots and rules).
 * @param {import('bitphys').PhysicsWorld} world @param {import('./level.js').GameState} G
 */
export function playAgain(world, G) {
  const L = sceneResources(world).slingshotLevel
  const ids = Array.from(world.q.bodies.dense).sort((a, b) => b - a)
  for (const e of ids) removeBody(world, e)
  G.score = 0
  G.shots = L.shots
  G.rules = { ...L.rules }
  G.phase = 'ready'
  G.targets = []
  G.targetsLeft = 0
  G.pullX = G.pullY = 0
  G.turnEnd = 0 // the level's start again
  buildLevel(world, G)
  loadProjectile(world, G)
}
