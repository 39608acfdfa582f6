/**
 * The bundled scenes' world.resources entries, by type. Each is built by its scene's setup and is
 * there while that scene is loaded (and is put back by restore: every scene declares it in its
 * `state`). The library does not know them (it never imports a scene): a scene reads its own
 * through sceneResources(world), typed with them, as a game outside this repository names its own
 * with WorldWith<{ ... }>.
 */

/** @typedef {{ x: number, y: number }} Point */
/** @typedef {{ links: number[], joints: number[], tethers: number[], length: number }} RopeParts */

/**
 * The platformer's level (scenes/platformer/index.js).
 * @typedef {object} PlatformerLevel
 * @property {number} restarts
 * @property {import('../src/contacts.js').ContactOf[]} scratch  contactsOf's reused events
 * @property {number[]} bodies
 * @property {number} platform
 * @property {number} oneWay
 * @property {number[]} coins
 * @property {number} goal
 * @property {number} player
 * @property {boolean[]} taken
 * @property {number} score
 * @property {number} lives
 * @property {boolean} won
 * @property {boolean} over   out of lives: the fresh level waits behind the game-over screen
 * @property {number} finalScore  the score of the game that ended
 * @property {number} winTime  s on the level's clock when the goal was reached
 * @property {number} time  s, the moving platform's clock
 * @property {number} falls
 */

/**
 * The slingshot's level as built, for restartLevel (scenes/slingshot/index.js).
 * @typedef {object} SlingshotLevel
 * @property {Record<string, unknown>} snapshot
 * @property {number} shots
 * @property {import('./slingshot/level.js').GameState['rules']} rules
 * @property {{ e: number, value: number, strength: number }[]} targets
 * @property {number} projectile
 */

/**
 * The maze's ball, holes and walls (scenes/maze/index.js) and its tilt (the joystick and keys).
 * @typedef {{ ball: number, startX: number, startY: number, holes: Float64Array, goal: number,
 *   won: boolean, winTime: number, resets: number, walls: Float64Array, wallRadius: number }} MazeState
 * @typedef {{ angleX: number, angleY: number, maxAngle: number, sensitivity: number, keyRate: number,
 *   rolling: boolean, g: number, locked: boolean, wasDown: boolean, startPx: number, startPy: number,
 *   startX: number, startY: number, startMx: number, startMy: number }} TiltState
 */

/**
 * The mechanisms board (scenes/mechanisms/index.js).
 * @typedef {object} MechanismsBoard
 * @property {import('./mechanisms/crank.js').Crank} crank
 * @property {{ flap: number, hinge: number }} door
 * @property {import('./mechanisms/bridge.js').Bridge} bridge  its joints; a broken one is −1
 * @property {number[]} crates  alive, oldest first
 * @property {Point} spawn  where a crate is made
 * @property {number} interval  s between crates
 * @property {number} crateDensity  kg/m²
 * @property {number} clock  s since the last crate
 * @property {number} made
 * @property {number} removed
 * @property {number} drops  weights dropped (B)
 * @property {number} broken  the first bridge joint to break, from the left (−1: none yet)
 * @property {number} brokenForce  N, its force when it broke
 * @property {number} breaks  bridge joints broken
 * @property {number} mostLoaded  N, the largest force a bridge joint carries now
 * @property {{ x: number, y: number, torque: number }} force  jointForce's reused output
 */

/**
 * @typedef {{
 *   pendulum: { bob: number, L: number, theta0: number, g: number },
 *   rigidPendulum: ReturnType<typeof import('./pendulum-rigid/track-rigid-pendulum.js').createRigidPendulumTracker>,
 *   pyramid: { boxes: number[], x0: number[], y0: number[] },
 *   sceneBounds: import('../src/scene.js').Region,
 *   rain: { circles: number[], width: number, top: number },
 *   cradle: { balls: number[], r: number, L: number, gap: number },
 *   impacts: ReturnType<typeof import('./collisions/record-first-impacts.js').createImpactLog>,
 *   rise: ReturnType<typeof import('./collisions/track-max-rise.js').createRiseTracker>,
 *   collisions: { pairs: [number, number][], before: number[], block: number, bullet: number, L: number,
 *     half: number, pivot: Point, bulletMass: number, blockMass: number, bulletSpeed: number },
 *   circles: { balls: number[], width: number, height: number, requested: number },
 *   rope: { ids: number[], springs: number[], m: number, k: number, d: number },
 *   ground: { y: number, friction: number, absorption: number },
 *   ropeHold: { end: number, members: Uint8Array, grabRadius: number, maxSpeed: number, holding: boolean, wasDown: boolean },
 *   springStability: { limit: number, step: number, ratio: number, omegaMax: number, key: string, sum: Float64Array },
 *   crateRope: { crate: number, rope: RopeParts, bridge: RopeParts, ropeMass: number, length: number,
 *     force: { x: number, y: number, torque: number } },
 *   maze: MazeState,
 *   tilt: TiltState,
 *   sat: { bodies: number[], compounds: number[], shapes: number, wanted: number },
 *   platformer: PlatformerLevel,
 *   slingshot: import('./slingshot/level.js').GameState,
 *   slingshotHits: { hits: import('../src/contacts.js').ContactOf[], doomed: number[] },
 *   slingshotLevel: SlingshotLevel,
 *   car: { car: import('./car/build-car.js').Car, hills: number, torque: number, topSpeed: number,
 *     motorSpeed: number, motorTorque: number, resets: number },
 *   mechanisms: MechanismsBoard,
 *   ragdolls: { dolls: import('./ragdolls/ragdoll.js').Ragdoll[], overshoot: number, worst: number, time: number },
 *   soundCues: string[] | undefined,
 *   platformerCamera: { falls: number, restarts: number } | undefined,
 *   slingshotCamera: { whole: boolean } | undefined,
 *   endButton: { x: number, y: number, width: number, height: number } | undefined,
 * }} SceneResources
 */

/**
 * world.resources, typed with the engine's entries and the bundled scenes' (the same object).
 * @param {import('../src/world.js').PhysicsWorld} world
 * @returns {import('../src/resources.js').EngineResources & SceneResources}
 */
export function sceneResources(world) {
  return /** @type {any} */ (world.resources)
}

/**
 * Ask for a game sound ('coin', 'score', 'win', 'lose', 'hit'): the gallery's audio system
 * (src/render/play-contact-sounds.js) plays the cues of each step, when sound is on.
 * @param {import('../src/world.js').PhysicsWorld} world @param {string} name
 */
export function cueSound(world, name) {
  const R = sceneResources(world)
  if (!R.soundCues) R.soundCues = []
  R.soundCues.push(name)
}

/**
 * Forget the cues nobody played (a headless run has no audio system): a game calls this at the
 * start of its step, so the list never grows.
 * @param {import('../src/world.js').PhysicsWorld} world
 */
export function clearSoundCues(world) {
  const cues = sceneResources(world).soundCues
  if (cues) cues.length = 0
}
