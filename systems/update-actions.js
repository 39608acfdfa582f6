import { updateActionState } from '../src/actions.js'
import { defineSystem, Phase } from '../src/pipeline.js'

/**
 * Named input actions, advanced once per fixed step from world.input (keys, taps, pointerDown):
 * down / pressed / released for every action defineActions declared (src/actions.js). List it
 * before the systems that read the actions; with no actions defined it only forgets the taps.
 * Reads world.input; writes world.resources.actions and clears world.input.taps.
 */
export const updateActions = defineSystem({
  name: 'updateActions',
  phase: Phase.Input,
  provides: ['actions'],
  run(world) {
    updateActionState(world)
  },
})
