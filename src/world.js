/**
 * createPhysicsWorld: a bitECS 0.4 world carrying its own component stores and resources.
 *
 * Components are per world (two worlds never share arrays), sized by `settings.capacity`.
 * Capacity is fixed: spawning past it throws a clear error instead of growing, because systems
 * hoist the typed arrays once per run and a silent reallocation would be a source of stale
 * references. Pick the capacity for the largest scene you build (default 16384 entity ids).
 */
import { Not, createWorld, registerQuery } from 'bitecs'
import { createBodyComponents } from '../components/body.js'
import { createCharacterComponents } from '../components/character.js'
import { createCollisionComponents } from '../components/collision.js'
import { createJointComponents } from '../components/joint.js'
import { createMaterialComponents } from '../components/material.js'
import { createPendulumComponents } from '../components/pendulum.js'
import { createRenderComponents } from '../components/render.js'
import { createShapeComponents } from '../components/shape.js'
import { createContactEdit } from './collision/contact-edit.js'
import { createContactStore } from './collision/contact-store.js'
import { createEvents } from './collision/events.js'
import { createStepProfile } from './profile.js'
import { arrayMakers, sharesMemory } from './solver/parallel.js'
import { createStructureState } from './structure.js'
import { resolveSettings } from './settings.js'
import { WORLDS, checkWorld, show } from './validate.js'

/** @param {number} capacity */
export function createComponents(capacity) {
  return {
    ...createBodyComponents(capacity),
    ...createMaterialComponents(capacity),
    ...createShapeComponents(capacity),
    ...createCollisionComponents(capacity),
    ...createPendulumComponents(capacity),
    ...createJointComponents(capacity),
    ...createRenderComponents(capacity),
    ...createCharacterComponents(capacity),
  }
}

/** @typedef {ReturnType<typeof createComponents>} Components */

/**
 * Shared vertex pool for polygons: local vertices and outward normals, 2 numbers per vertex.
 * A removed polygon's block goes on a free list by vertex count and the next polygon with that
 * count takes it, so spawning and removing forever keeps the pool bounded by the most polygons
 * alive at once (per count); the pool grows by doubling at spawn time, never during a step.
 */
function createShapePool() {
  return {
    verts: new Float64Array(1024),
    norms: new Float64Array(1024),
    used: 0,
    /** free[count]: start slots of removed polygons with `count` vertices, reused first (LIFO) */
    free: /** @type {number[][]} */ ([]),
  }
}

/**
 * @param {Partial<import('./settings.js').WorldSettings>} [options] settings overrides (see src/settings.js)
 */
export function createPhysicsWorld(options = {}) {
  const settings = resolveSettings(options, 'createPhysicsWorld')
  const n = settings.capacity
  const components = createComponents(n)
  // settings.workers > 1: what the parallel contact solve's helper threads read and write lives on
  // SharedArrayBuffers (src/solver/parallel.js); zero-filled like the arrays they replace
  const shared = sharesMemory(settings)
  const { f64 } = arrayMakers(shared)
  if (shared) {
    components.Velocity.x = f64(n)
    components.Velocity.y = f64(n)
    components.AngularVelocity.value = f64(n)
  }
  const world = createWorld({
    settings,
    /** alias of settings.gravity: systems read world.gravity.x/y */
    gravity: settings.gravity,
    components,
    /** simulated time, s, and completed steps */
    time: 0,
    stepCount: 0,
    /** set when the NaN guard fired; the world should be reloaded */
    failed: false,
    /** the body the NaN guard blamed (src/loop.js checkFinite), 0 if none */
    failedEntity: 0,
    /** this step's NaN origin found before detection, '' if none (src/loop.js) */
    nanOrigin: '',
    shapes: createShapePool(),
    /**
     * Per-body solver scratch, reset at the start of every step: displacement (dpx, dpy) and
     * rotation (dqc, dqs = cos, sin of the rotation) accumulated since the step began. The
     * contact solver measures current separation from them (Box2D v3's deltaPosition /
     * deltaRotation), which stays exact far from the origin.
     */
    solverBodies: {
      dpx: f64(n),
      dpy: f64(n),
      dqc: f64(n).fill(1),
      dqs: f64(n),
    },
    /** set by applyForce; Force accumulators are zeroed after a step only when dirty */
    forcesDirty: false,
    /** per-system wall time of the last step, ms (settings.profile) */
    profile: /** @type {Record<string, number>} */ ({}),
    /** the last profiled step by stage, ms, and its total (settings.profile; src/profile.js) */
    stepProfile: createStepProfile(),
    /** one-time warnings already issued, by key */
    warned: /** @type {Set<string>} */ (new Set()),
    /** warnings issued, newest last (also sent to console.warn once each) */
    warnings: /** @type {string[]} */ ([]),
    /** pipeline built by loadScene / setPipeline */
    pipeline: /** @type {import('./pipeline.js').Pipeline | null} */ (null),
    /** per-world state that is not per entity, by owner (typed in src/resources.js) */
    resources: /** @type {import('./resources.js').Resources} */ (/** @type {unknown} */ ({})),
    /** pointer/keyboard state written by the app (or by tests, headless) */
    input: {
      pointerX: 0,
      pointerY: 0,
      /** pointer position in CSS pixels of the canvas (scenes that read raw screen motion, e.g. a joystick) */
      pointerPx: 0,
      pointerPy: 0,
      pointerDown: false,
      dragTarget: 0,
      keys: /** @type {Set<string>} */ (new Set()),
      /** codes (and 'pointer') that went down since the last step: a tap shorter than a step (src/actions.js) */
      taps: /** @type {Set<string>} */ (new Set()),
    },
    /** the scene this world was loaded from, and its resolved parameters */
    scene: /** @type {import('./scene.js').Scene | null} */ (null),
    params: /** @type {import('./scene.js').Params} */ ({}),
    /**
     * Generation of every entity id, bumped when the id is removed: a handle (src/body.js
     * bodyHandle) carries the generation it was made at, so a handle kept past its body's
     * removal is an error instead of naming whatever body recycles the id.
     */
    generation: new Uint32Array(n),
    /** end / sensorEnd events of removed bodies, raised with the next step's events */
    pendingEvents: createEvents(4),
    /** the structure lock and the changes waiting for its end (src/structure.js) */
    structure: createStructureState(),
    /** body pairs (pairKey) that must not collide: bodies joined by a joint */
    noCollide: /** @type {Set<number>} */ (new Set()),
    /** broad-phase state, created by detectContacts (absent in scenes without collision) */
    broadphase: /** @type {import('./collision/broadphase.js').BroadPhase | undefined} */ (undefined),
    /**
     * This step's contact manifolds and last step's (double-buffered; empty until a detection
     * system runs; they grow by doubling as a scene needs more).
     */
    contacts: createContactStore(64),
    contactsPrev: createContactStore(64),
    /** what a preSolve hook changes of the contact it is asked about (src/collision/contact-edit.js) */
    contactEdit: createContactEdit(),
    /** contact and sensor events of the last step (src/collision/events.js) */
    events: createEvents(16),
    /**
     * World queries' bounding-volume tree (src/query.js), built by the first query after a step
     * or a change; queryVersion is bumped by every call that creates, removes or moves a body
     * between steps, so the next query rebuilds it. Derived data: not in snapshots.
     */
    queryCache: /** @type {import('./query.js').QueryCache | null} */ (null),
    queryVersion: 0,
    /** live queries (registered once; .dense is the current id list) */
    q: /** @type {Queries} */ (/** @type {unknown} */ (null)),
  })
  // world.time holds fractions from the first step on. Created as the integer 0, V8 would store
  // it as a small integer and, at the end of the first step, change the world's layout to hold
  // a double, throwing away every function already compiled for the old one (in a large scene
  // the first step's long loops are compiled during that step). A double from the start keeps
  // the layout (assigning 0 back keeps the field a double).
  world.time = 0.5
  world.time = 0
  const c = components
  /** @param {object[]} terms @returns {Query} */
  const live = (terms) => /** @type {Query} */ (registerQuery(world, terms))
  world.q = {
    bodies: live([c.Body]),
    dynamic: live([c.Dynamic]),
    awake: live([c.Dynamic, Not(c.Sleeping)]),
    kinematic: live([c.Kinematic]),
    colliders: live([c.Shape]),
    pendulums: live([c.Pendulum]),
    springs: live([c.Spring]),
    joints: live([c.Joint]),
    breakable: live([c.Joint, c.JointBreakable]),
    sensors: live([c.Sensor]),
    sticky: live([c.Sticky]),
    bullets: live([c.Bullet]),
    sleeping: live([c.Sleeping]),
    keepAwake: live([c.KeepAwake]),
    parts: live([c.Part]),
    compounds: live([c.Compound]),
    chainSegments: live([c.ChainSegment]),
  }
  WORLDS.add(world) // the public functions' world check (src/validate.js checkWorld)
  return world
}

/**
 * The live queries every world registers (bitECS 0.4 queries: .dense is the current id list,
 * .has(e) a membership test).
 * @typedef {{ bodies: Query, dynamic: Query, awake: Query, kinematic: Query, colliders: Query,
 *   pendulums: Query, springs: Query, joints: Query, breakable: Query, sensors: Query, sticky: Query, bullets: Query,
 *   sleeping: Query, keepAwake: Query, parts: Query, compounds: Query, chainSegments: Query }} Queries
 * bitECS's default sparse set keeps `dense` as a plain array (the typed-array variant is opt-in).
 * The engine's view of a bitECS query (what it reads; the query's bookkeeping stays bitECS's):
 * `dense` the matching ids (read only: bitECS keeps it), `sparse` each id's index in it, `has`.
 * @typedef {{ readonly dense: number[], readonly sparse: number[], has(e: number): boolean }} Query
 */

/** @typedef {ReturnType<typeof createPhysicsWorld>} PhysicsWorld */

/**
 * Zero a body's motion-since-step-start accumulators (world.solverBodies), for a body that
 * joins a step late (spawned, or woken during detection).
 * @param {import('./world.js').PhysicsWorld} world
 * @param {number} eid
 */
export function resetSolverBody(world, eid) {
  const sb = world.solverBodies
  sb.dpx[eid] = sb.dpy[eid] = sb.dqs[eid] = 0
  sb.dqc[eid] = 1
}

/**
 * Issue a warning once per key: stored on world.warnings and printed with console.warn.
 * @param {PhysicsWorld} world
 * @param {string} key
 * @param {string} message
 */
export function warnOnce(world, key, message) {
  checkWorld('warnOnce', world)
  if (typeof key !== 'string') throw new Error(`warnOnce: key must be a string, got ${show(key)}`)
  if (typeof message !== 'string') throw new Error(`warnOnce: message must be a string, got ${show(message)}`)
  if (world.warned.has(key)) return
  world.warned.add(key)
  world.warnings.push(message)
  console.warn(`bitphys: ${message}`)
}
