/**
 * A simple character controller for platformers: spawnCharacter makes a dynamic box with fixed
 * rotation (it never tips over), friction 0 and restitution 0, kept awake, and gives it a
 * Character component (components/character.js); the controlCharacters system
 * (systems/control-characters.js) walks it, jumps it, keeps it still on walkable slopes, lifts it
 * up steps and carries it on moving platforms; game code says what the player wants with
 * setCharacterInput once per step.
 *
 * Why a dynamic body and not a kinematic one moved by shape casts: a dynamic character is solved
 * with everything else, so it pushes crates, is pushed and stopped by them, stands on other
 * dynamic bodies and takes part in events, sensors and pre-solve hooks (one-way platforms) for
 * free; a kinematic character would need its own collide-and-slide loop against every shape and
 * still could not push anything. What a dynamic body lacks (standing still on a slope, climbing
 * steps, riding platforms exactly, no bounce on landing) the system adds on top, with groundOf
 * and shape casts (src/contacts.js, src/query.js).
 */
import { addComponent, hasComponent } from 'bitecs'
import { boxBody, entityId } from './body.js'
import { bool, checkOptions, checkWorld, finite, nonNegative, num, positive, show, size } from './validate.js'
import { keepAwake, setFixedRotation } from './control.js'

/** @typedef {import('./world.js').PhysicsWorld} PhysicsWorld */

const DEG = Math.PI / 180

/**
 * @typedef {object} CharacterOptions
 * @property {number} x            centre, m
 * @property {number} y
 * @property {number} [width]      box, m (default 0.8)
 * @property {number} [height]     (default 1.6)
 * @property {number} [density]    kg/m² (default 1; its friction and restitution are 0: the controller does the walking)
 * @property {number} [maxSpeed]   walking speed, m/s (default 6)
 * @property {number} [accel]      ground acceleration, m/s² (default 60)
 * @property {number} [airAccel]   air control, m/s² (default 25)
 * @property {number} [jumpHeight] apex above the take-off point, m (default 2.5)
 * @property {number} [maxSlope]   steepest walkable ground, rad (default 50°; 0 < maxSlope < 90°)
 * @property {number} [maxStep]    highest step climbed, m (default 0.3; 0 turns climbing off; at most height / 2)
 * @property {number} [coyoteTime] s (default 0.1)
 * @property {number} [jumpBuffer] s (default 0.1)
 * @property {number} [layer]      collision filter, as for every body
 * @property {number} [mask]
 * @property {number} [group]
 * @property {number} [color]      render, as for every body (default 0x4fc3f7)
 * @property {number} [renderLayer]
 * @property {number} [alpha]
 * @property {boolean} [visible]
 */

const BODY_PASS = ['x', 'y', 'density', 'layer', 'mask', 'group', 'color', 'renderLayer', 'alpha', 'visible']
const CONTROL = [
  'width',
  'height',
  'maxSpeed',
  'accel',
  'airAccel',
  'jumpHeight',
  'maxSlope',
  'maxStep',
  'coyoteTime',
  'jumpBuffer',
]

/**
 * Spawn a character: a dynamic, fixed-rotation box driven by the controlCharacters system (list
 * it in the scene's systems before the contact detection, after the systems that move kinematic
 * platforms, so it rides them at this step's velocity).
 * @param {PhysicsWorld} world
 * @param {CharacterOptions} o
 * @returns {number} the body
 */
export function spawnCharacter(world, o) {
  const where = 'spawnCharacter'
  checkWorld(where, world)
  checkOptions(where, o, [...BODY_PASS, ...CONTROL])
  const width = size(where, 'width', o.width ?? 0.8)
  const height = size(where, 'height', o.height ?? 1.6)
  // speeds and accelerations past these are no walk a solver step can follow (1e6 m/s, 1e9 m/s²)
  const maxSpeed = nonNegative(where, 'maxSpeed', o.maxSpeed ?? 6, 1e6)
  const accel = positive(where, 'accel', o.accel ?? 60, 1e9)
  const airAccel = nonNegative(where, 'airAccel', o.airAccel ?? 25, 1e9)
  const jumpHeight = nonNegative(where, 'jumpHeight', o.jumpHeight ?? 2.5, 1e6)
  const maxSlope = finite(where, 'maxSlope', o.maxSlope ?? 50 * DEG)
  if (!(maxSlope > 0 && maxSlope < 90 * DEG))
    throw new Error(`${where}: maxSlope must be an angle in (0, π/2) rad, got ${maxSlope}`)
  const maxStep = nonNegative(where, 'maxStep', o.maxStep ?? 0.3)
  if (maxStep > height / 2)
    throw new Error(`${where}: maxStep must be at most half the height (${height / 2} m), got ${maxStep}`)
  const coyoteTime = nonNegative(where, 'coyoteTime', o.coyoteTime ?? 0.1, 1e6)
  const jumpBuffer = nonNegative(where, 'jumpBuffer', o.jumpBuffer ?? 0.1, 1e6)
  /** @type {Record<string, any>} */
  const body = { width, height, friction: 0, restitution: 0, restitutionThreshold: 0 }
  for (const k of BODY_PASS) if (/** @type {any} */ (o)[k] !== undefined) body[k] = /** @type {any} */ (o)[k]
  if (body.x === undefined || body.y === undefined)
    throw new Error(`${where}: x and y are required, got x = ${show(o.x)}, y = ${show(o.y)}`)
  const e = boxBody(world, where, /** @type {any} */ (body))
  setFixedRotation(world, e, true)
  keepAwake(world, e, true)
  const C = world.components.Character
  addComponent(world, e, C)
  C.maxSpeed[e] = maxSpeed
  C.accel[e] = accel
  C.airAccel[e] = airAccel
  C.jumpHeight[e] = jumpHeight
  C.maxSlope[e] = maxSlope
  C.maxStep[e] = maxStep
  C.coyoteTime[e] = coyoteTime
  C.jumpBuffer[e] = jumpBuffer
  C.halfWidth[e] = width / 2
  C.halfHeight[e] = height / 2
  C.move[e] = 0
  C.jumpPending[e] = 0
  // born in the air: no coyote jump before it has touched the ground
  C.airTime[e] = Number.MAX_VALUE
  C.sinceJump[e] = Number.MAX_VALUE
  C.grounded[e] = 0
  C.ground[e] = 0
  C.groundVx[e] = 0
  C.groundVy[e] = 0
  C.jumps[e] = 0
  return e
}

/**
 * What the player wants this step: walk (move −1 … 1, a fraction of maxSpeed; + is +x) and
 * whether jump was pressed (true in the step it is pressed: the request is kept jumpBuffer
 * seconds, so a press just before landing still jumps).
 * @param {PhysicsWorld} world @param {number} e the character (id or handle)
 * @param {number} move @param {boolean} [jump]
 */
export function setCharacterInput(world, e, move, jump = false) {
  const where = 'setCharacterInput'
  const id = characterId(where, world, e)
  const m = num(where, 'move', move, -1, 1)
  bool(where, 'jump', jump)
  const C = world.components.Character
  C.move[id] = m
  if (jump) C.jumpPending[id] = Math.max(C.jumpBuffer[id], world.settings.dt * 0.5)
}

/**
 * Is the character standing on walkable ground (as of the last step)?
 * @param {PhysicsWorld} world @param {number} e
 * @returns {boolean}
 */
export function isGrounded(world, e) {
  const id = characterId('isGrounded', world, e)
  return world.components.Character.grounded[id] === 1
}

/**
 * @param {string} where @param {PhysicsWorld} world @param {number} e
 * @returns {number}
 */
function characterId(where, world, e) {
  checkWorld(where, world)
  const id = entityId(world, where, 'e', e, 'character')
  if (!hasComponent(world, id, world.components.Character))
    throw new Error(`${where}: e must be a character made by spawnCharacter, got ${show(e)}`)
  return id
}
