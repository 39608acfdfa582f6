/**
 * The slingshot level: where things are, the game's own bitECS components, and the projectile
 * loader. Built only on the public API ('bitphys'), as a game would be.
 */
import { addComponent } from 'bitecs'
import { setBodyType, spawnBox, spawnCircle } from 'bitphys'

/** where the projectile sits in the sling, m (+y down; the ground's top is y = 0) */
export const SLING = { x: -9, y: -2.4 }
export const PROJECTILE_RADIUS = 0.25

/**
 * The game's data, as its own bitECS components (one per world: their arrays are sized to the
 * world's capacity, and no module-level state is kept). Target: the score a target is worth and
 * the hit it survives (N·s of normal impulse in one contact's begin event, restitution included).
 * Projectile: a tag.
 * @param {number} capacity
 */
export function createGameComponents(capacity) {
  return {
    Target: { value: new Float64Array(capacity), strength: new Float64Array(capacity) },
    Projectile: {},
  }
}

/**
 * The game's state: everything the rules read and write besides the bodies.
 * @typedef {object} GameState
 * @property {ReturnType<typeof createGameComponents>} C the game's components
 * @property {number} score
 * @property {number} shots        shots left (the one in the sling counts)
 * @property {'ready' | 'aiming' | 'flying' | 'won' | 'over'} phase
 * @property {number} projectile   the body in the sling or in flight (0: none)
 * @property {number} pullX        current pull (sling − projectile), m
 * @property {number} pullY
 * @property {number} flightTime   s since launch
 * @property {number} restTime     s the projectile has been slower than restSpeed
 * @property {number} targetsLeft
 * @property {boolean} wasDown     the pointer was down last step (a press is a change)
 * @property {number} turnEnd      world.time when the last turn ended (0: the level's start)
 * @property {number[]} targets    target ids as built (destroyed ones are removed bodies)
 * @property {{ maxPull: number, minPull: number, launchGain: number, grabRadius: number, strength: number, value: number }} rules
 */

/**
 * Put a fresh projectile in the sling: a kinematic ball (it hangs there, untouched by gravity,
 * until launched).
 * @param {import('bitphys').PhysicsWorld} world @param {GameState} G
 * @returns {number}
 */
export function loadProjectile(world, G) {
  const e = spawnCircle(world, {
    x: SLING.x,
    y: SLING.y,
    radius: PROJECTILE_RADIUS,
    density: 8,
    friction: 0.5,
    restitution: 0.2,
    color: 0xef5350,
    bullet: true,
  })
  setBodyType(world, e, 'kinematic')
  addComponent(world, e, G.C.Projectile)
  G.projectile = e
  G.pullX = G.pullY = 0
  G.flightTime = G.restTime = 0
  return e
}

/**
 * The ground, the sling's post, the tower of crates and the targets.
 * @param {import('bitphys').PhysicsWorld} world @param {GameState} G
 */
export function buildLevel(world, G) {
  spawnBox(world, { x: 0, y: 0.5, width: 80, height: 1, type: 'static', material: 'normalGround' })
  // the sling's post (the projectile sits above it; it does not touch it)
  spawnBox(world, { x: SLING.x, y: -0.9, width: 0.25, height: 1.8, type: 'static', color: 0x8d6e63 })
  const crate = { width: 1, height: 1, density: 1, friction: 0.7, color: 0xc49a6c }
  // three crates on the ground, two on them, a plank on top
  for (const x of [7, 8, 9]) spawnBox(world, { ...crate, x, y: -0.5 })
  for (const x of [7.5, 8.5]) spawnBox(world, { ...crate, x, y: -1.5 })
  spawnBox(world, { x: 8, y: -2.1, width: 2.4, height: 0.2, density: 1, friction: 0.7, color: 0xa1887f })
  const targets = [
    { x: 8, y: -2.55, r: 0.35 }, // on the plank
    { x: 10.2, y: -0.35, r: 0.35 }, // behind the tower, on the ground
  ]
  for (const t of targets) {
    const e = spawnCircle(world, { x: t.x, y: t.y, radius: t.r, density: 1, friction: 0.6, color: 0x9ccc65 })
    addComponent(world, e, G.C.Target)
    G.C.Target.value[e] = G.rules.value
    G.C.Target.strength[e] = G.rules.strength
    G.targets.push(e)
  }
  G.targetsLeft = targets.length
}
