/**
 * Named input actions for games: `defineActions(world, { jump: ['Space', 'ArrowUp'], fire:
 * ['pointer'] })`, then `isActionDown`, `wasActionPressed`, `wasActionReleased` from any system
 * or from game code between steps.
 *
 * The state is a pure state machine fed by world.input, which the gallery (or a game's own page,
 * or a headless test) fills: `keys` (the KeyboardEvent.code values held now), `taps` (codes that
 * went down since the last step, so a press shorter than a step still counts once), and
 * `pointerDown` (the binding 'pointer': mouse button, pen or touch). The systems/update-actions.js
 * system advances it once per fixed step (Phase.Input), never per render frame, so the same key
 * sequence gives the same steps in the browser and headless: an action held across several steps
 * is "pressed" in the first of them only; a tap that went down and up between two steps is down
 * and pressed for one step and released in the next.
 *
 * Everything lives in world.resources.actions (no module state). Snapshots keep it
 * (actionsState): the definitions and every action's down / pressed / released, so a key held
 * across a snapshot is still held after restore, not pressed again.
 */
import { fullRecord, list } from './snapshot-codec.js'
import { quoted } from './validate.js'

/** @typedef {import('./world.js').PhysicsWorld} PhysicsWorld */

/**
 * @typedef {object} ActionState
 * @property {string[]} names            action names, in definition order
 * @property {string[][]} bindings       per action, the KeyboardEvent.code values (and 'pointer')
 * @property {Uint8Array} down           1 while held (this step)
 * @property {Uint8Array} pressed        1 in the step it went down
 * @property {Uint8Array} released       1 in the step it went up
 * @property {Map<string, number>} index name → slot
 */

/** a KeyboardEvent.code: letters and digits ('KeyW', 'Space', 'ArrowUp', 'Digit1', 'F5') */
const CODE = /^[A-Za-z][A-Za-z0-9]*$/

/**
 * Map action names to keys (KeyboardEvent.code values) and 'pointer'. Replaces any earlier
 * definition; every action starts up.
 * @param {PhysicsWorld} world
 * @param {Record<string, readonly string[]>} map  e.g. { jump: ['Space', 'ArrowUp', 'KeyW'], fire: ['pointer'] }
 * @returns {ActionState}
 */
export function defineActions(world, map) {
  const where = 'defineActions'
  checkWorld(where, world)
  if (map === null || typeof map !== 'object' || Array.isArray(map))
    throw new Error(`${where}: actions must be an object { name: [keys] }, got ${String(map)}`)
  const names = Object.keys(map)
  if (names.length === 0) throw new Error(`${where}: actions must name at least one action, got {}`)
  /** @type {string[][]} */
  const bindings = []
  for (const name of names) {
    if (!/^[A-Za-z_$][\w$-]*$/.test(name))
      throw new Error(`${where}: action name must be an identifier, got '${name}'`)
    const keys = map[name]
    if (!Array.isArray(keys) || keys.length === 0)
      throw new Error(
        `${where}: action '${name}' must list at least one key (KeyboardEvent.code) or 'pointer', got ${quoted(keys)}`,
      )
    for (const k of keys) {
      if (typeof k !== 'string' || !CODE.test(k))
        throw new Error(
          `${where}: action '${name}': a binding must be a KeyboardEvent.code ('Space', 'KeyW', 'ArrowUp') or 'pointer', got ${quoted(k)}`,
        )
    }
    bindings.push([...keys])
  }
  const n = names.length
  /** @type {ActionState} */
  const state = {
    names,
    bindings,
    down: new Uint8Array(n),
    pressed: new Uint8Array(n),
    released: new Uint8Array(n),
    index: new Map(names.map((s, i) => [s, i])),
  }
  world.resources.actions = state
  return state
}

/**
 * Advance every action by one step from world.input: called by the updateActions system
 * (systems/update-actions.js) at the start of each step; then forgets this step's taps.
 * @param {PhysicsWorld} world
 */
export function updateActionState(world) {
  const A = /** @type {ActionState | undefined} */ (world.resources.actions)
  const input = world.input
  if (A !== undefined) {
    const keys = input.keys,
      taps = input.taps
    const pointer = input.pointerDown
    for (let i = 0; i < A.names.length; i++) {
      const b = A.bindings[i]
      let now = 0
      for (let k = 0; k < b.length; k++) {
        const code = b[k]
        if (keys.has(code) || taps.has(code) || (code === 'pointer' && pointer)) {
          now = 1
          break
        }
      }
      const was = A.down[i]
      A.pressed[i] = now & (was ^ 1)
      A.released[i] = was & (now ^ 1)
      A.down[i] = now
    }
  }
  if (input.taps.size > 0) input.taps.clear()
}

/**
 * Is the action held in this step?
 * @param {PhysicsWorld} world @param {string} name
 * @returns {boolean}
 */
export function isActionDown(world, name) {
  const A = stateOf('isActionDown', world, name)
  return A.down[/** @type {number} */ (A.index.get(name))] === 1
}

/**
 * Did the action go down in this step (once per press, however long it is held)?
 * @param {PhysicsWorld} world @param {string} name
 * @returns {boolean}
 */
export function wasActionPressed(world, name) {
  const A = stateOf('wasActionPressed', world, name)
  return A.pressed[/** @type {number} */ (A.index.get(name))] === 1
}

/**
 * Did the action go up in this step?
 * @param {PhysicsWorld} world @param {string} name
 * @returns {boolean}
 */
export function wasActionReleased(world, name) {
  const A = stateOf('wasActionReleased', world, name)
  return A.released[/** @type {number} */ (A.index.get(name))] === 1
}

/**
 * @param {string} where @param {PhysicsWorld} world @param {string} name
 * @returns {ActionState}
 */
function stateOf(where, world, name) {
  checkWorld(where, world)
  const A = /** @type {ActionState | undefined} */ (world.resources.actions)
  if (A === undefined) throw new Error(`${where}: no actions defined; call defineActions(world, { … }) first`)
  if (!A.index.has(name))
    throw new Error(`${where}: unknown action ${quoted(name)}; defined actions are ${A.names.join(', ')}`)
  return A
}

/** @param {string} where @param {unknown} world */
function checkWorld(where, world) {
  const w = /** @type {any} */ (world)
  if (!w || typeof w !== 'object' || !w.input || !w.resources)
    throw new Error(`${where}: world must be a world made by createPhysicsWorld, got ${String(world)}`)
}

/**
 * The actions' state for snapshots (src/snapshot.js): definitions and this step's flags; null
 * when none are defined.
 * @type {import('./pipeline.js').SystemState}
 */
export const actionsState = Object.freeze({
  /** @param {PhysicsWorld} world */
  save(world) {
    const A = /** @type {ActionState | undefined} */ (world.resources.actions)
    if (A === undefined) return null
    return {
      names: [...A.names],
      bindings: A.bindings.map((b) => [...b]),
      down: Array.from(A.down),
      pressed: Array.from(A.pressed),
      released: Array.from(A.released),
    }
  },
  /** @param {PhysicsWorld} world @param {unknown} data @param {import('./snapshot-codec.js').RestoreContext} ctx */
  load(world, data, ctx) {
    const where = ctx.where
    if (data === null) {
      world.resources.actions = undefined
      return
    }
    const o = fullRecord(where, data, ['names', 'bindings', 'down', 'pressed', 'released'])
    const names = list(`${where}.names`, o.names, 1024)
    const bindings = list(`${where}.bindings`, o.bindings, 1024)
    if (bindings.length !== names.length)
      throw new Error(`${where}.bindings must list ${names.length} actions, got ${bindings.length}`)
    /** @type {Record<string, string[]>} */
    const map = {}
    for (let i = 0; i < names.length; i++) {
      const name = names[i]
      if (typeof name !== 'string' || Object.hasOwn(map, name))
        throw new Error(`${where}.names[${i}] must be a new action name, got ${quoted(name)}`)
      map[name] = /** @type {string[]} */ (list(`${where}.bindings[${i}]`, bindings[i], 64))
    }
    let A
    try {
      A = defineActions(world, map)
    } catch (err) {
      throw new Error(`${where}: ${/** @type {Error} */ (err).message}`)
    }
    for (const f of /** @type {const} */ (['down', 'pressed', 'released'])) {
      const v = list(`${where}.${f}`, o[f], names.length)
      if (v.length !== names.length)
        throw new Error(`${where}.${f} must list ${names.length} flags, got ${v.length}`)
      for (let i = 0; i < v.length; i++) {
        if (v[i] !== 0 && v[i] !== 1)
          throw new Error(`${where}.${f}[${i}] must be 0 or 1, got ${String(v[i])}`)
        A[f][i] = /** @type {number} */ (v[i])
      }
    }
  },
})
