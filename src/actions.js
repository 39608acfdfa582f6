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
 * Everything lives in world.resources.actions (no module state). Like every world.resources
 * entry it is not part of snapshots (README, Known limits): a restored world starts with every
 * action up.
 */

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
        `${where}: action '${name}' must list at least one key (KeyboardEvent.code) or 'pointer', got ${JSON.stringify(keys)}`,
      )
    for (const k of keys) {
      if (typeof k !== 'string' || !CODE.test(k))
        throw new Error(
          `${where}: action '${name}': a binding must be a KeyboardEvent.code ('Space', 'KeyW', 'ArrowUp') or 'pointer', got ${JSON.stringify(k)}`,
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
    throw new Error(
      `${where}: unknown action ${JSON.stringify(name)}; defined actions are ${A.names.join(', ')}`,
    )
  return A
}

/** @param {string} where @param {unknown} world */
function checkWorld(where, world) {
  const w = /** @type {any} */ (world)
  if (!w || typeof w !== 'object' || !w.input || !w.resources)
    throw new Error(`${where}: world must be a world made by createPhysicsWorld, got ${String(world)}`)
}
