// Named input actions (src/actions.js, systems/update-actions.js): down / pressed / released
// advance once per fixed step from world.input, so a tap shorter than a step counts once and a
// held key is "pressed" in one step only; bad definitions and unknown names are clear errors;
// a scene's claimed keys reach it instead of the gallery shortcuts.
import { describe, expect, it } from 'vitest'
import {
  attachPipeline,
  createPhysicsWorld,
  defineActions,
  defineScene,
  isActionDown,
  restore,
  snapshot,
  step,
  wasActionPressed,
  wasActionReleased,
} from '../src/index.js'
import { updateActions } from '../systems/index.js'
import { shortcutFor } from '../src/app/input.js'

function actionWorld() {
  const world = createPhysicsWorld()
  attachPipeline(world, [updateActions])
  defineActions(world, { jump: ['Space', 'ArrowUp', 'KeyW'], left: ['ArrowLeft', 'KeyA'], fire: ['pointer'] })
  return world
}

/** @param {any} w @param {string} a */
const state = (w, a) => [isActionDown(w, a), wasActionPressed(w, a), wasActionReleased(w, a)]

describe('named actions', () => {
  it('a held key is down every step, pressed in the first and released in the step after it goes up', () => {
    const w = actionWorld()
    step(w)
    expect(state(w, 'jump')).toEqual([false, false, false])
    w.input.keys.add('ArrowUp')
    step(w)
    expect(state(w, 'jump')).toEqual([true, true, false])
    let presses = 0
    for (let i = 0; i < 100; i++) {
      step(w)
      if (wasActionPressed(w, 'jump')) presses++
      expect(isActionDown(w, 'jump')).toBe(true)
    }
    expect(presses).toBe(0)
    w.input.keys.delete('ArrowUp')
    step(w)
    expect(state(w, 'jump')).toEqual([false, false, true])
    step(w)
    expect(state(w, 'jump')).toEqual([false, false, false])
  })

  it('any of the bound keys holds the action; releasing one of two keeps it down', () => {
    const w = actionWorld()
    w.input.keys.add('Space')
    step(w)
    w.input.keys.add('KeyW')
    step(w)
    w.input.keys.delete('Space')
    step(w)
    expect(state(w, 'jump')).toEqual([true, false, false])
    expect(state(w, 'left')).toEqual([false, false, false])
  })

  it('a tap that went down and up between two steps is pressed once, then released', () => {
    const w = actionWorld()
    step(w)
    // the app adds to keys and taps on keydown and deletes from keys on keyup, all before the step
    w.input.taps.add('KeyW')
    step(w)
    expect(state(w, 'jump')).toEqual([true, true, false])
    expect(w.input.taps.size).toBe(0)
    step(w)
    expect(state(w, 'jump')).toEqual([false, false, true])
  })

  it('a key held through several steps within one render frame counts once (edges are per step)', () => {
    const w = actionWorld()
    w.input.keys.add('Space')
    w.input.taps.add('Space')
    let presses = 0
    for (let i = 0; i < 4; i++) {
      step(w)
      if (wasActionPressed(w, 'jump')) presses++
    }
    expect(presses).toBe(1)
  })

  it("'pointer' follows pointerDown, and a pointer tap counts", () => {
    const w = actionWorld()
    w.input.pointerDown = true
    step(w)
    expect(state(w, 'fire')).toEqual([true, true, false])
    w.input.pointerDown = false
    step(w)
    expect(state(w, 'fire')).toEqual([false, false, true])
    w.input.taps.add('pointer')
    step(w)
    expect(wasActionPressed(w, 'fire')).toBe(true)
  })

  it('the same key sequence gives the same action history (deterministic), and taps survive a snapshot', () => {
    const run = () => {
      const w = actionWorld()
      const log = []
      for (let i = 0; i < 200; i++) {
        if (i % 7 === 0) w.input.keys.add('KeyA')
        if (i % 11 === 0) w.input.keys.delete('KeyA')
        if (i % 13 === 0) w.input.taps.add('Space')
        step(w)
        log.push(state(w, 'left').join() + state(w, 'jump').join())
      }
      return log.join('|')
    }
    expect(run()).toBe(run())
    const w = actionWorld()
    w.input.taps.add('Space')
    const back = restore(JSON.parse(JSON.stringify(snapshot(w))), { systems: [updateActions] })
    expect([...back.input.taps]).toEqual(['Space'])
  })

  it('bad definitions and unknown names are errors naming the function and the value', () => {
    const w = createPhysicsWorld()
    expect(() => defineActions(w, /** @type {any} */ (null))).toThrow(
      /defineActions: actions must be an object/,
    )
    expect(() => defineActions(w, {})).toThrow(/defineActions: actions must name at least one action/)
    expect(() => defineActions(w, { jump: [] })).toThrow(
      /defineActions: action 'jump' must list at least one key/,
    )
    expect(() => defineActions(w, { jump: ['space bar'] })).toThrow(
      /action 'jump': a binding must be a KeyboardEvent.code .* got "space bar"/,
    )
    expect(() => defineActions(w, /** @type {any} */ ({ jump: 'Space' }))).toThrow(
      /must list at least one key/,
    )
    expect(() => isActionDown(w, 'jump')).toThrow(/isActionDown: no actions defined/)
    defineActions(w, { jump: ['Space'] })
    expect(() => wasActionPressed(w, 'jmup')).toThrow(
      /wasActionPressed: unknown action "jmup"; defined actions are jump/,
    )
    expect(() => wasActionReleased(/** @type {any} */ ({}), 'jump')).toThrow(
      /wasActionReleased: world must be a world/,
    )
  })
})

describe('scenes claim gallery keys', () => {
  it('a claimed Space or R steers the scene; unclaimed they stay the gallery shortcuts', () => {
    const claimed = ['Space', 'KeyR']
    expect(shortcutFor({ code: 'Space', key: ' ', target: null }, false, claimed)).toBe('steer')
    expect(shortcutFor({ code: 'KeyR', key: 'r', target: null }, false, claimed)).toBe('steer')
    expect(shortcutFor({ code: 'KeyF', key: 'f', target: null }, false, claimed)).toBe('fit')
    expect(shortcutFor({ code: 'Space', key: ' ', target: null }, false)).toBe('pause')
    expect(shortcutFor({ code: 'KeyR', key: 'r', target: null }, false, [])).toBe('reset')
    // typing in a field, or Space on a focused button, still belongs to the control
    const text = { tagName: 'INPUT', type: 'text', isContentEditable: false }
    const button = { tagName: 'BUTTON', isContentEditable: false }
    expect(shortcutFor({ code: 'KeyR', key: 'r', target: /** @type {any} */ (text) }, false, claimed)).toBe(
      null,
    )
    expect(
      shortcutFor({ code: 'Space', key: ' ', target: /** @type {any} */ (button) }, false, claimed),
    ).toBe(null)
  })

  it('defineScene checks claimKeys, touchControls and assets', () => {
    const base = { id: 'x', title: 'x', systems: [updateActions], setup() {} }
    expect(() => defineScene({ ...base, claimKeys: /** @type {any} */ ('Space') })).toThrow(
      /defineScene\(x\): claimKeys must be KeyboardEvent.code values/,
    )
    expect(() => defineScene({ ...base, touchControls: [{ key: 'ArrowLeft', label: '' }] })).toThrow(
      /defineScene\(x\): touchControls must be/,
    )
    expect(() => defineScene({ ...base, assets: ['../secret.png'] })).toThrow(
      /defineScene\(x\): assets must be paths under public/,
    )
    // digits are significant digits (toPrecision): 0 threw in the gallery's HUD on the first frame
    for (const digits of [0, 1.5, 18, Number.NaN])
      expect(() => defineScene({ ...base, metricsSpec: { f: { label: 'force', digits } } })).toThrow(
        /defineScene\(x\): metricsSpec.f.digits must be an integer 1..17 \(significant digits\), got/,
      )
    expect(defineScene({ ...base, metricsSpec: { f: { label: 'force', digits: 1 } } }).id).toBe('x')
    expect(
      defineScene({
        ...base,
        claimKeys: ['Space'],
        touchControls: [{ key: 'Space', label: 'jump' }],
        assets: ['sprites/coin.png'],
      }).claimKeys,
    ).toEqual(['Space'])
  })
})
