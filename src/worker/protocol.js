/**
 * What the main thread and a Worker-hosted world exchange (docs/architecture.md, "Physics in a
 * Worker"): the pose block, its shared layout, the step's events as data, the commands a caller
 * may send, and the structure signature that tells the main thread's mirror to rebuild.
 *
 * Poses are per entity id, 0..n−1 (n = the largest id used + 1), one block of n doubles per
 * field in POSE_FIELDS order: the pose the step started from (what the render interpolates from),
 * the pose it ended at, the velocities (a game camera's look-ahead, a metric), and what a game
 * changes of a body's look from its systems (shown, alpha, tint: a taken coin hides). On a
 * SharedArrayBuffer the blocks are `capacity` long (fixed offsets), behind a header guarded by a
 * sequence number (a seqlock: odd while the worker writes, the reader retries when it changed).
 */
import { $internal, query } from 'bitecs'

/** The per-entity fields a pose block holds, in block order. */
export const POSE_FIELDS = /** @type {const} */ ([
  'prevX',
  'prevY',
  'prevAngle',
  'x',
  'y',
  'angle',
  'vx',
  'vy',
  'w',
  'visible',
  'alpha',
  'tint',
])

/** Doubles per entity in a pose block. */
export const POSE_STRIDE = POSE_FIELDS.length

/**
 * The shared block's header: Int32 [0] sequence, [1] structure version; Float64 from byte 8:
 * [1] step count, [2] simulated time, [3] the worker's leftover accumulator (s), [4] when the
 * step was published (ms since the epoch), [5] n. Poses start at byte HEADER_BYTES.
 */
export const HEADER_BYTES = 64
export const H_SEQ = 0
export const H_VERSION = 1
export const H_STEP = 1
export const H_TIME = 2
export const H_ACC = 3
export const H_AT = 4
export const H_N = 5

/**
 * The library functions a caller may run in the worker, each `fn(world, ...args)` as in the
 * in-thread API (and checked by it: a refused call throws the library's own message and leaves
 * the world as it was). Lifecycle (step, snapshot, restore, loading) has its own commands.
 */
export const CALLABLE = Object.freeze([
  'spawnCircle',
  'spawnBox',
  'spawnPolygon',
  'spawnCapsule',
  'spawnSegment',
  'spawnParticle',
  'spawnCompound',
  'spawnConcave',
  'spawnChain',
  'spawnRope',
  'removeRope',
  'removeBody',
  'addShape',
  'removeShape',
  'spawnDistanceJoint',
  'spawnRevoluteJoint',
  'spawnWeldJoint',
  'spawnRopeJoint',
  'spawnPrismaticJoint',
  'spawnWheelJoint',
  'spawnMotorJoint',
  'removeJoint',
  'setRevoluteJoint',
  'setPrismaticJoint',
  'setWheelJoint',
  'setMotorJoint',
  'setJointBreak',
  'applyForce',
  'applyImpulse',
  'applyForceAtPoint',
  'applyImpulseAtPoint',
  'applyTorque',
  'applyAngularImpulse',
  'setVelocity',
  'setAngularVelocity',
  'teleport',
  'wake',
  'putToSleep',
  'keepAwake',
  'setBodyType',
  'setFixedRotation',
  'moveKinematic',
  'explode',
  'setTint',
  'setLabel',
  'setCharacterInput',
  'setContactFriction',
  'setContactRestitution',
  'setContactTangentSpeed',
  'raycast',
  'raycastAll',
  'queryPoint',
  'queryAABB',
  'overlapShape',
  'shapeCast',
  'contactsOf',
  'groundOf',
  'isGrounded',
  'isAlive',
  'bodyPose',
  'centerOfMass',
  'worldCenterOfMass',
  'worldPoint',
  'localPoint',
  'jointForce',
  'jointAngle',
  'jointTranslation',
  'jointMotorTorque',
  'jointMotorForce',
  'shapesOf',
  'isActionDown',
  'wasActionPressed',
  'wasActionReleased',
])

/**
 * The options of createWorkerWorld the worker itself reads (the load message carries them; the
 * page's own `worker` option stays on the page).
 */
export const LOAD_OPTION_KEYS = /** @type {const} */ ([
  'scene',
  'params',
  'settings',
  'paused',
  'shared',
  'events',
  'metrics',
  'syncEvery',
  'resources',
])

/** The fields of world.input a caller sends (src/world.js). */
export const INPUT_KEYS = /** @type {const} */ ([
  'pointerX',
  'pointerY',
  'pointerPx',
  'pointerPy',
  'pointerDown',
  'dragTarget',
  'keys',
  'taps',
])

/**
 * What the mirror draws, summed: how many entities the render draws (Renderable: bodies, springs,
 * chains) or joins (Joint), and the sum of their generations and compound versions. A spawn
 * adds one; a removal drops one, and an id recycled by a later spawn comes back with its
 * generation bumped (src/body.js), so remove-then-spawn changes the sum; addShape and removeShape
 * bump the compound's version. The pointer drag's joint is left out: it comes and goes with every
 * grab, and the render draws the grab from world.input (the mirror's own), so a grab does not
 * rebuild the mirror. The mirror rebuilds when this changes.
 * @param {import('../world.js').PhysicsWorld} world
 * @returns {string}
 */
export function structureSignature(world) {
  const c = world.components
  const drawn = query(world, [c.Renderable])
  const joints = c.Joint ? query(world, [c.Joint]) : []
  const grab = /** @type {{ joint?: number } | undefined} */ (world.resources.drag)?.joint ?? 0
  return `${drawn.length}:${joints.length - (grab !== 0 ? 1 : 0)}:${sumOf(drawn, world.generation, c.Compound.version, 0)}:${sumOf(joints, world.generation, null, grab)}`
}

/**
 * Σ generation (+ version) over ids, leaving out `skip`.
 * @param {ArrayLike<number>} ids @param {Uint32Array} gen @param {ArrayLike<number> | null} version @param {number} skip
 */
function sumOf(ids, gen, version, skip) {
  let sum = 0
  for (let i = 0; i < ids.length; i++) {
    const e = ids[i]
    if (e !== skip) sum += gen[e] + (version === null ? 0 : version[e])
  }
  return sum
}

/**
 * The ids the component stores use: largest entity id + 1.
 * @param {import('../world.js').PhysicsWorld} world
 * @returns {number}
 */
export function usedIds(world) {
  return /** @type {any} */ (world)[$internal].entityIndex.maxId + 1
}

/**
 * The world's arrays in POSE_FIELDS order (doubles in the block: exact for every one of them).
 * @param {import('../world.js').PhysicsWorld} world
 * @returns {(Float64Array | Float32Array | Uint32Array | Uint8Array)[]}
 */
export function poseArrays(world) {
  const c = world.components
  return [
    c.PrevPosition.x,
    c.PrevPosition.y,
    c.PrevAngle.value,
    c.Position.x,
    c.Position.y,
    c.Angle.value,
    c.Velocity.x,
    c.Velocity.y,
    c.AngularVelocity.value,
    c.Renderable.visible,
    c.Renderable.alpha,
    c.Renderable.tint,
  ]
}

/**
 * Copy the world's poses of ids 0..n−1 into `out`, one block of `block` doubles per field.
 * @param {import('../world.js').PhysicsWorld} world @param {Float64Array} out
 * @param {number} n @param {number} block
 */
export function writePoses(world, out, n, block) {
  const arrays = poseArrays(world)
  for (let f = 0; f < POSE_STRIDE; f++) out.set(arrays[f].subarray(0, n), f * block)
}

/**
 * Copy poses of ids 0..n−1 from `src` (blocks of `block`) into a world's arrays.
 * @param {Float64Array} src @param {number} n @param {number} block
 * @param {import('../world.js').PhysicsWorld} world
 */
export function readPoses(src, n, block, world) {
  const arrays = poseArrays(world)
  for (let f = 0; f < POSE_STRIDE; f++) arrays[f].set(src.subarray(f * block, f * block + n))
}

/**
 * A step's events (world.events) as plain data with the same shape: each list's `count` and its
 * arrays cut to it, so a loop written for the in-thread world (`begin.a[k]`) reads them as is.
 * @param {import('../collision/events.js').Events} ev
 * @returns {import('../collision/events.js').Events}
 */
export function copyEvents(ev) {
  /** @type {any} */
  const out = {}
  for (const [name, list] of Object.entries(ev)) {
    /** @type {any} */
    const l = { count: list.count }
    for (const [k, v] of Object.entries(list)) if (typeof v !== 'number') l[k] = v.slice(0, list.count)
    out[name] = l
  }
  return out
}

/** Milliseconds since the epoch, comparable between the threads of one process. */
export function epochMs() {
  return performance.timeOrigin + performance.now()
}
