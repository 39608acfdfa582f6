/**
 * A small platformer, built only on the public API (as a game outside this repository would be):
 * walk and jump with named actions, a platform moving sideways over a gap, a one-way platform
 * (a preSolve hook), coins (sensors) that raise the score, a goal, lives, and a restart that is
 * exactly a fresh start (test/scene-platformer.test.js).
 *
 * Level rules (the platformerRules system, after each step's events): touching a coin collects it
 * (+1 score; the coin stops colliding and is hidden); touching the goal wins; falling below the
 * level costs a life and puts the player back at the start; with no lives left, or on R, the
 * level restarts: every body is removed, newest first, and the level is built again (with no
 * lives left it then waits behind the game-over screen; the win screen waits too: a tap, a click,
 * R or Enter plays again). The walk speed and jump height parameters are the character's
 * maxSpeed and jumpHeight. The camera follows the player (the scene's `camera` hook: a dead zone
 * and a look-ahead, inside the level), and the score, lives and coins are drawn on the canvas.
 * Nothing is
 * removed during play, so the ids come back in the same order and the restarted level is the
 * fresh one to the last bit (the step's order depends on ids: bitECS hands out freed ids last
 * freed first).
 */
import {
  contactsOf,
  defineActions,
  defineScene,
  defineSystem,
  isActionDown,
  moveKinematic,
  Phase,
  removeBody,
  resourceState,
  setCharacterInput,
  setLabel,
  setSprite,
  setTint,
  setVelocity,
  spawnBox,
  spawnCharacter,
  spawnCircle,
  teleport,
  wasActionPressed,
} from 'bitphys'
import { controlCharacters, rigidBodySystems, updateActions } from 'bitphys/systems'
import { drawEndScreen, drawStatusBar, PLAY_AGAIN_ACTIONS, playAgainPressed } from '../game-hud.js'
import { clearSoundCues, cueSound, sceneResources } from '../resources.js'

const START = { x: -2, y: -0.8 }
/** below this the player has fallen off the level, m (+y down) */
const FALL_Y = 8
const COINS = [
  [3, -1.2],
  [7, -1.6],
  [15, -2.2],
  [22.8, -3.4],
  [24.2, -3.4],
  [28, -1.2],
]
/** the moving platform: centre x = MID + AMP·sin(2π·t/PERIOD) at height Y */
const PLATFORM = { mid: 15, amp: 2.2, period: 5, y: -0.25, width: 2.4 }
const ONE_WAY = { x: 23.5, y: -2.2, width: 3.4 }
/** what the camera may show: the level between its walls, from above the ledges to below the ground, m */
const LEVEL = { minX: -5, minY: -8, maxX: 35, maxY: 2 }

/** @typedef {import('bitphys').PhysicsWorld} PhysicsWorld */

/**
 * Build (or rebuild) the level into sceneResources(world).platformer.
 * @param {PhysicsWorld} world
 */
function build(world) {
  const L = sceneResources(world).platformer
  const ground = { type: /** @type {const} */ ('static'), color: 0x5d6b7a, material: 'normalGround' }
  L.bodies = [
    spawnBox(world, { ...ground, x: 4, y: 0.5, width: 16, height: 1 }), // x −4 … 12, top at 0
    spawnBox(world, { ...ground, x: 7, y: -0.15, width: 2, height: 0.3 }), // a step to climb
    spawnBox(world, { ...ground, x: 26, y: 0.5, width: 16, height: 1 }), // x 18 … 34
    spawnBox(world, { ...ground, x: -4.5, y: -2, width: 1, height: 5 }), // walls at both ends
    spawnBox(world, { ...ground, x: 34.5, y: -2, width: 1, height: 5 }),
  ]
  L.platform = spawnBox(world, {
    x: PLATFORM.mid,
    y: PLATFORM.y,
    width: PLATFORM.width,
    height: 0.3,
    type: 'kinematic',
    color: 0x8d6e63,
  })
  L.oneWay = spawnBox(world, { ...ONE_WAY, height: 0.2, type: 'static', color: 0x90a4ae })
  L.bodies.push(L.platform, L.oneWay)
  L.coins = COINS.map(([x, y]) => {
    const c = spawnCircle(world, {
      x,
      y,
      radius: 0.3,
      type: 'static',
      sensor: true,
      layer: 2,
      color: 0xffd54f,
    })
    setSprite(world, c, 'sprites/coin.png')
    return c
  })
  L.goal = spawnBox(world, {
    x: 32,
    y: -1,
    width: 1,
    height: 2,
    type: 'static',
    sensor: true,
    color: 0x66bb6a,
  })
  setLabel(world, L.goal, 'GOAL')
  L.bodies.push(L.goal)
  L.player = spawnCharacter(world, {
    ...START,
    width: 0.8,
    height: 1.4,
    // the scene's parameters (the sliders): top walking speed, m/s, and the apex of a jump, m
    maxSpeed: /** @type {number} */ (world.params.walkSpeed),
    jumpHeight: /** @type {number} */ (world.params.jumpHeight),
    color: 0x4fc3f7,
  })
  setSprite(world, L.player, 'sprites/player.png')
  L.bodies.push(L.player)
  L.taken = L.coins.map(() => false)
  L.score = 0
  L.lives = /** @type {number} */ (world.params.lives) // the scene's `lives` parameter
  L.won = false
  L.over = false
  L.finalScore = 0
  L.winTime = 0
  L.time = 0
  L.falls = 0
}

/** @param {PhysicsWorld} world */
function restart(world) {
  const L = sceneResources(world).platformer
  const all = [...L.bodies, ...L.coins].sort((a, b) => b - a)
  for (const e of all) removeBody(world, e)
  L.restarts++
  build(world)
}

/**
 * Input → the character, restart on R (the scene claims R from the gallery). On the win or
 * game-over screen the player stands still, and a tap, a click, R or Enter plays again.
 */
const platformerInput = defineSystem({
  name: 'platformerInput',
  phase: Phase.Input,
  requires: ['actions'],
  run(world) {
    clearSoundCues(world)
    const L = sceneResources(world).platformer
    const again = (L.won || L.over) && playAgainPressed(world)
    if (L.over && (again || wasActionPressed(world, 'restart'))) {
      L.over = false // the level behind the game-over screen is already the fresh one
    } else if (wasActionPressed(world, 'restart') || again) restart(world)
    const still = L.won || L.over
    const move = still ? 0 : (isActionDown(world, 'right') ? 1 : 0) - (isActionDown(world, 'left') ? 1 : 0)
    setCharacterInput(world, L.player, move, !still && wasActionPressed(world, 'jump'))
  },
})

/** The platform over the gap: a sine along x, driven to this step's pose (moveKinematic). */
const movePlatform = defineSystem({
  name: 'movePlatform',
  phase: Phase.Forces,
  run(world, dt) {
    const L = sceneResources(world).platformer
    L.time += dt
    const x = PLATFORM.mid + PLATFORM.amp * Math.sin((2 * Math.PI * L.time) / PLATFORM.period)
    moveKinematic(world, L.platform, x, PLATFORM.y)
  },
})

/**
 * One-way platform: the contact is off while the other body is below its top or moving up
 * through it (a jump from below), on when it comes down from above.
 */
const oneWayPlatform = defineSystem({
  name: 'oneWayPlatform',
  phase: Phase.Forces,
  run() {},
  hooks: {
    preSolve(world, a, b) {
      const L = sceneResources(world).platformer
      if (a !== L.oneWay && b !== L.oneWay) return true
      const other = a === L.oneWay ? b : a
      const c = world.components
      const top = c.Position.y[L.oneWay] - 0.1
      const bottom = c.Position.y[other] + (other === L.player ? c.Character.halfHeight[other] : 0)
      return c.Velocity.y[other] >= -0.01 && bottom <= top + 0.1
    },
  },
})

/** Coins, goal and falls, from this step's events. */
const platformerRules = defineSystem({
  name: 'platformerRules',
  phase: Phase.Events,
  // the level's state (score, lives, coins taken, the platform's clock) is saved in snapshots
  state: resourceState('platformer'),
  run(world) {
    const L = sceneResources(world).platformer
    const p = L.player
    for (const ev of contactsOf(world, p, 'sensorBegin', L.scratch)) {
      const k = L.coins.indexOf(ev.other)
      if (k >= 0 && !L.taken[k]) {
        // taken: it no longer overlaps anything and is not drawn (removing it would change the
        // order ids come back in on a restart)
        L.taken[k] = true
        world.components.CollisionFilter.mask[ev.other] = 0
        world.components.Renderable.visible[ev.other] = 0
        L.score++
        cueSound(world, 'coin')
      } else if (ev.other === L.goal && !L.won) {
        L.won = true
        L.winTime = L.time
        setTint(world, L.goal, 0xfff59d)
        cueSound(world, 'win')
      }
    }
    if (world.components.Position.y[p] > FALL_Y) {
      L.lives--
      L.falls++
      if (L.lives <= 0) {
        const score = L.score
        restart(world)
        L.over = true
        L.finalScore = score
        cueSound(world, 'lose')
      } else {
        cueSound(world, 'hit')
        teleport(world, p, START)
        setVelocity(world, p, 0, 0)
      }
    }
  },
})

export default defineScene({
  id: 'platformer',
  title: 'Platformer',
  description:
    'A small game on the public API: walk and jump, ride the moving platform, jump up through the one-way ledge, collect the coins and reach the goal.',
  hint: '← → or A D walk, Space / ↑ / W jump, R restarts the level. On a phone: the on-screen buttons.',
  systems: [
    updateActions,
    platformerInput,
    movePlatform,
    controlCharacters,
    oneWayPlatform,
    ...rigidBodySystems,
    platformerRules,
  ],
  claimKeys: ['Space', 'KeyR'],
  touchControls: [
    { key: 'ArrowLeft', label: '◀' },
    { key: 'ArrowRight', label: '▶' },
    { key: 'Space', label: '▲' },
  ],
  assets: ['sprites/coin.png', 'sprites/player.png'],
  params: {
    lives: { value: 3, min: 1, max: 9, step: 1, integer: true, label: 'lives' },
    walkSpeed: { value: 6, min: 2, max: 12, label: 'walk speed (m/s)' },
    jumpHeight: { value: 2.6, min: 1.5, max: 4, label: 'jump height (m)' },
  },
  // the level's start: what the following camera shows first (14 m × 8 m from the left wall;
  // fit-view and the thumbnail frame it too)
  view: { minX: -5, minY: -6, maxX: 9, maxY: 2 },
  bounds: { minX: -6, minY: -40, maxX: 36, maxY: FALL_Y + 20 },
  setup(world) {
    defineActions(world, {
      left: ['ArrowLeft', 'KeyA'],
      right: ['ArrowRight', 'KeyD'],
      jump: ['Space', 'ArrowUp', 'KeyW'],
      restart: ['KeyR'],
      // play again from the win or game-over screen (Enter is not a gallery shortcut)
      ...PLAY_AGAIN_ACTIONS,
    })
    // build() writes the rest of the level
    sceneResources(world).platformer = /** @type {import('../resources.js').PlatformerLevel} */ (
      /** @type {unknown} */ ({ restarts: 0, scratch: [] })
    )
    build(world)
  },
  metrics(world) {
    const L = sceneResources(world).platformer
    return {
      score: L.score,
      coinsLeft: L.taken.filter((/** @type {boolean} */ t) => !t).length,
      lives: L.lives,
      won: L.won,
      over: L.over,
      time: L.time,
      restarts: L.restarts,
      grounded: world.components.Character.grounded[L.player] === 1,
    }
  },
  metricsSpec: {
    score: { label: 'score', integer: true, group: 'game' },
    coinsLeft: { label: 'coins left', integer: true, group: 'game' },
    lives: { label: 'lives', integer: true, group: 'game' },
    won: { label: 'reached the goal', group: 'game' },
    over: { label: 'game over', group: 'game' },
    time: { label: 'level time', unit: 's', digits: 3, group: 'game' },
    restarts: { label: 'restarts', integer: true, group: 'game' },
    grounded: { label: 'on the ground', group: 'player' },
  },
  // the camera follows the player: 14 m × 8 m of the level at least, leading where it walks (a
  // fall or a restart puts the player back at the start: the camera cuts there)
  camera(world) {
    const R = sceneResources(world)
    const L = R.platformer
    const { Position, Velocity } = world.components
    const p = L.player
    const seen = R.platformerCamera ?? { falls: L.falls, restarts: L.restarts }
    const snap = seen.falls !== L.falls || seen.restarts !== L.restarts
    seen.falls = L.falls
    seen.restarts = L.restarts
    R.platformerCamera = seen
    const x = Position.x[p],
      y = Position.y[p]
    return { x, y, vx: Velocity.x[p], vy: 0, width: 14, height: 8, bounds: LEVEL, snap }
  },
  // the HUD on the canvas: score, lives, coins; the win and game-over screens
  draw(world, d) {
    const L = sceneResources(world).platformer
    const taken = L.taken.filter((/** @type {boolean} */ t) => t).length
    drawStatusBar(d, `Score ${L.score}   Lives ${L.lives}   Coins ${taken}/${L.coins.length}`)
    if (L.won)
      drawEndScreen(
        world,
        d,
        'YOU WIN',
        `${L.score} of ${L.coins.length} coins in ${L.winTime.toFixed(1)} s`,
        0xfff59d,
      )
    else if (L.over) drawEndScreen(world, d, 'GAME OVER', `out of lives · score ${L.finalScore}`, 0xff8a80)
  },
})
