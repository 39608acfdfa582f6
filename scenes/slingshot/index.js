import { defineActions, defineScene, restore, snapshot } from 'bitphys'
import { rigidBodySystems, updateActions } from 'bitphys/systems'
import { aimSling } from './aim-sling.js'
import { buildLevel, createGameComponents, loadProjectile, PROJECTILE_RADIUS, SLING } from './level.js'
import { scoreHits } from './score-hits.js'
import { flightPoint, launchVelocity } from './trajectory.js'
import { drawEndScreen, drawStatusBar, PLAY_AGAIN_ACTIONS } from '../game-hud.js'
import { sceneResources } from '../resources.js'

/** the whole level: sling (with room for a full pull behind it) to the tower, m */
const WHOLE = { minX: -12.5, minY: -6, maxX: 12, maxY: 1 }
/** px/m below which the whole level is too small to play in (a phone): the camera then moves */
const WHOLE_MIN_SCALE = 20
/** on a tall screen: the sling and the pull around it while aiming */
const SLING_VIEW = { minX: SLING.x - 3.6, minY: -6, maxX: SLING.x + 4.6, maxY: 0.8 }
/** the tower and its targets, close up */
const TOWER_VIEW = { minX: 5.6, minY: -3.8, maxX: 11.4, maxY: 0.4 }
/** the flight camera never shows beyond this */
const FLIGHT_BOUNDS = { minX: -14, minY: -16, maxX: 16, maxY: 1.5 }
/** s of simulated time a small screen shows the whole level at the start (the declared view) */
const INTRO = 3
/** s it shows the tower after each turn */
const TOWER_LINGER = 1.2
/** preview dots: every DOT_DT s of flight, up to DOTS of them */
const DOT_DT = 1 / 30
const DOTS = 45

/** @typedef {import('./level.js').GameState} GameState */

/**
 * Slingshot: a game built only on the public API. Drag the ball back from the sling and let go:
 * it flies at a speed proportional to the pull (capped); crates topple; a target hit harder than
 * its strength is destroyed and scores. Three shots per level. The game's data are its own bitECS
 * components (Target, Projectile in level.js) and sceneResources(world).slingshot; its rules are two
 * systems (aimSling: input; scoreHits: events, and the game's snapshot state). restartLevel()
 * returns the level as it started: one restore of the snapshot taken when it was built.
 */
const scene = defineScene({
  id: 'slingshot',
  title: 'Slingshot',
  description:
    'A game on the public API: drag the ball back and release to launch it at the tower; hard hits destroy the green targets.',
  hint: 'Press on the red ball, pull it back (up to 2 m) and release. Three shots; R restarts the level.',
  // the engine's rigid-body systems without the gallery's pointer drag: in this game the pointer
  // only aims (no dragging crates off the tower by hand)
  systems: [updateActions, aimSling, ...rigidBodySystems.filter((s) => s.name !== 'dragPointer'), scoreHits],
  settings: { dt: 1 / 60, substeps: 4 },
  params: {
    shots: { value: 3, min: 1, max: 10, step: 1, integer: true, label: 'shots' },
    strength: { value: 3, min: 0.1, max: 50, step: 0.1, label: 'target strength (N·s)' },
    launchGain: { value: 11, min: 1, max: 30, step: 0.5, label: 'launch speed per m of pull (1/s)' },
  },
  bounds: { minX: -45, minY: -60, maxX: 45, maxY: 10 },
  view: WHOLE,
  metricsSpec: {
    score: { label: 'score', integer: true, group: 'Game' },
    shots: { label: 'shots left', integer: true, group: 'Game' },
    targets: { label: 'targets left', integer: true, group: 'Game' },
    phase: { label: 'state', group: 'Game' },
    pull: { label: 'pull', unit: 'm', digits: 3, group: 'Aim' },
    launchSpeed: { label: 'launch speed', unit: 'm/s', digits: 3, group: 'Aim' },
  },
  setup(world, p) {
    // play again from the end screen (R is the gallery's reset, which starts the level afresh)
    defineActions(world, PLAY_AGAIN_ACTIONS)
    /** @type {GameState} */
    const G = {
      C: createGameComponents(world.settings.capacity),
      score: 0,
      shots: p.shots,
      phase: 'ready',
      projectile: 0,
      pullX: 0,
      pullY: 0,
      flightTime: 0,
      restTime: 0,
      targetsLeft: 0,
      targets: [],
      wasDown: false,
      turnEnd: 0,
      rules: {
        maxPull: 2,
        minPull: 0.2,
        launchGain: p.launchGain,
        grabRadius: 0.8,
        strength: p.strength,
        value: 100,
      },
    }
    sceneResources(world).slingshot = G
    buildLevel(world, G)
    loadProjectile(world, G)
    // the level as built: what restartLevel goes back to (the engine's state; the game's own
    // state is rebuilt from `shots`, the targets and the projectile listed here)
    sceneResources(world).slingshotLevel = {
      snapshot: snapshot(world),
      shots: p.shots,
      rules: { ...G.rules },
      targets: G.targets.map((e) => ({ e, value: G.C.Target.value[e], strength: G.C.Target.strength[e] })),
      projectile: G.projectile,
    }
  },
  metrics(world) {
    /** @type {GameState} */
    const G = sceneResources(world).slingshot
    const pull = Math.hypot(G.pullX, G.pullY)
    return {
      score: G.score,
      shots: G.shots,
      targets: G.targetsLeft,
      phase: G.phase,
      pull,
      launchSpeed: G.rules.launchGain * pull,
    }
  },
  draw(world, d) {
    /** @type {GameState} */
    const G = sceneResources(world).slingshot
    // the two bands from the fork to the ball while it is in the sling
    const P = world.components.Position
    const e = G.projectile
    if (e !== 0 && (G.phase === 'ready' || G.phase === 'aiming')) {
      d.line(SLING.x - 0.35, SLING.y + 0.1, P.x[e], P.y[e], 0x6d4c41, 4)
      d.line(SLING.x + 0.35, SLING.y + 0.1, P.x[e], P.y[e], 0x6d4c41, 4)
    }
    d.line(SLING.x - 0.35, SLING.y + 0.1, SLING.x, SLING.y + 1.5, 0x8d6e63, 5)
    d.line(SLING.x + 0.35, SLING.y + 0.1, SLING.x, SLING.y + 1.5, 0x8d6e63, 5)
    if (G.phase === 'aiming') drawAim(world, G, d)
    drawStatusBar(d, `Score ${G.score}   Shots ${G.shots}   Targets ${G.targetsLeft}`)
    if (G.phase === 'won')
      drawEndScreen(world, d, 'LEVEL CLEARED', `score ${G.score} · ${G.shots} shots to spare`, 0xc5e1a5)
    else if (G.phase === 'over') drawEndScreen(world, d, 'OUT OF SHOTS', `score ${G.score}`, 0xff8a80)
  },
  // the camera: on a large screen the whole level; on a small one (a phone) the whole level
  // first, then the sling while aiming, the ball in flight, and the tower after each turn
  camera(world, screen) {
    /** @type {GameState} */
    const G = sceneResources(world).slingshot
    // room for the whole level at 20 px/m or more (a desktop window): show it all the time
    const whole = Math.min(
      screen.width / (WHOLE.maxX - WHOLE.minX),
      screen.height / (WHOLE.maxY - WHOLE.minY),
    )
    if (whole * 0.92 >= WHOLE_MIN_SCALE) return { frame: WHOLE }
    const e = G.projectile
    if (G.phase === 'flying' && e !== 0) {
      const { Position, Velocity } = world.components
      return {
        x: Position.x[e],
        y: Position.y[e],
        vx: Velocity.x[e],
        vy: Velocity.y[e],
        width: 10,
        height: 8,
        bounds: FLIGHT_BOUNDS,
      }
    }
    if (G.phase === 'won' || G.phase === 'over') return { frame: TOWER_VIEW }
    // (an aim that began on the whole level keeps it: a camera moving under a held finger would
    // move the pull)
    const R = sceneResources(world)
    const C = R.slingshotCamera ?? { whole: false }
    R.slingshotCamera = C
    if (G.phase === 'ready' && G.turnEnd === 0 && world.time < INTRO) C.whole = true
    else if (G.phase !== 'aiming') C.whole = false
    if (C.whole) return { frame: WHOLE }
    if (G.phase === 'ready' && G.turnEnd > 0 && world.time - G.turnEnd < TOWER_LINGER)
      return { frame: TOWER_VIEW }
    return { frame: SLING_VIEW }
  },
})
export default scene

/**
 * The predicted flight while aiming: dots along the closed-form arc of the launch velocity the
 * release would give (trajectory.js), until they reach the ground.
 * @param {import('bitphys').PhysicsWorld} world @param {GameState} G @param {import('bitphys').DrawApi} d
 */
function drawAim(world, G, d) {
  const v = launchVelocity(G, { x: 0, y: 0 })
  if (v.x === 0 && v.y === 0) return
  const g = world.settings.gravity
  const p = { x: 0, y: 0 }
  for (let i = 1; i <= DOTS; i++) {
    flightPoint(v.x, v.y, g.x, g.y, i * DOT_DT, p)
    if (p.y > -PROJECTILE_RADIUS) break
    d.circle(p.x, p.y, 0.07, 0xffffff, 1 - (0.6 * i) / DOTS)
  }
}

/**
 * The level as it started, as a new world (swap your reference to it): one restore of the
 * snapshot taken when the level was built. The game's own state (score, shots, its components on
 * the targets and the projectile) is in that snapshot too: scoreHits declares it (its `state`).
 * @param {import('bitphys').PhysicsWorld} world a world of this scene
 * @returns {import('bitphys').PhysicsWorld}
 */
export function restartLevel(world) {
  const L = sceneResources(world).slingshotLevel
  if (!L)
    throw new Error('restartLevel: world is not a slingshot level (no sceneResources(world).slingshotLevel)')
  const w = restore(L.snapshot, { scene, systems: world.pipeline?.systems ?? scene.systems })
  // the snapshot was taken before the level kept it: hand the record on
  sceneResources(w).slingshotLevel = L
  return w
}
