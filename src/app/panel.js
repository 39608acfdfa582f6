/**
 * The control panel (tweakpane 4): simulation controls, the scene's parameters generated from
 * scene.params, debug-draw toggles and the sound toggle. Rebuilt for each scene.
 *
 * Tweakpane renders real <button>/<input> elements, so every control is reachable with Tab and
 * operable from the keyboard.
 */
import { Pane } from 'tweakpane'
import { formatParam } from './hud.js'
import { INTEGRATORS } from '../integrators/index.js'

/**
 * What the panel edits (the app owns these objects).
 * @typedef {object} PanelModel
 * @property {{ paused: boolean, timeScale: number, substeps: number, integrator: string, muted: boolean, profiler: boolean, worker: boolean }} sim
 * @property {Record<string, any>} params   current scene parameters
 * @property {{ aabbs: boolean, contacts: boolean, velocities: boolean, sleeping: boolean }} flags
 */

/**
 * @typedef {object} PanelActions
 * @property {() => void} pause        toggle pause (reads model.sim.paused)
 * @property {() => void} step
 * @property {() => void} reset
 * @property {() => void} timeScale    model.sim.timeScale changed
 * @property {() => void} reload       params, substeps or integrator changed: reload the scene with them
 * @property {() => void} mute         model.sim.muted changed
 * @property {() => void} profiler     model.sim.profiler changed: time the steps and show the profiler
 * @property {() => void} worker       model.sim.worker changed: reload the scene in a worker or here
 */

/**
 * @param {HTMLElement} container
 * @param {import('../scene.js').Scene} scene
 * @param {PanelModel} model
 * @param {PanelActions} actions
 * @param {{ expanded?: boolean, worker?: boolean }} [options] expanded: false starts with only the title bar
 *   (phones); worker: the scene can run in a worker (src/app/worker-mode.js), else the toggle says it cannot
 * @returns {{ refresh: () => void, dispose: () => void, setExpanded: (on: boolean) => void }}
 */
export function createPanel(container, scene, model, actions, options = {}) {
  // tweakpane's types come from a package it does not install (@tweakpane/core); use it untyped.
  /** @type {any} */
  const pane = new Pane({ container, title: 'Controls', expanded: options.expanded ?? true })

  const sim = pane.addFolder({ title: 'Simulation' })
  sim.addBinding(model.sim, 'paused', { label: 'paused (Space)' }).on('change', actions.pause)
  sim.addButton({ title: 'Step one dt', label: 'step (.)' }).on('click', actions.step)
  sim.addButton({ title: 'Reset', label: 'reset (R)' }).on('click', actions.reset)
  sim
    .addBinding(model.sim, 'timeScale', { label: 'time scale', min: 0.05, max: 4, step: 0.05 })
    .on('change', actions.timeScale)
  sim
    .addBinding(model.sim, 'substeps', { label: 'substeps', min: 1, max: 64, step: 1 })
    .on('change', (/** @type {{ last: boolean }} */ ev) => ev.last && actions.reload())
  if (scene.settings?.integrator !== undefined) {
    /** @type {Record<string, string>} */
    const options = {}
    for (const k of INTEGRATORS) options[k] = k
    sim.addBinding(model.sim, 'integrator', { label: 'integrator', options }).on('change', actions.reload)
  }
  sim.addBinding(model.sim, 'profiler', { label: 'profiler' }).on('change', actions.profiler)
  sim
    .addBinding(model.sim, 'worker', {
      label: options.worker ? 'physics in a worker' : 'worker: not for this scene',
      disabled: !options.worker,
    })
    .on('change', actions.worker)

  const specs = Object.entries(scene.params ?? {})
  if (specs.length > 0) {
    const pf = pane.addFolder({ title: 'Parameters' })
    for (const [name, p] of specs) {
      const label = p.label ?? name
      /** @type {Record<string, any>} */
      let opts = { label }
      if (p.options) {
        /** @type {Record<string, string>} */
        const options = {}
        for (const o of p.options) options[o] = o
        opts = { label, options }
      } else if (typeof p.value === 'number') {
        const step = p.step ?? (p.integer ? 1 : undefined)
        // small values read (0.001 kg is not '0.00'): src/app/hud.js formatParam
        opts = {
          label,
          min: p.min,
          max: p.max,
          step,
          format: (/** @type {number} */ v) => formatParam(v, step),
        }
      }
      pf.addBinding(model.params, name, opts).on(
        'change',
        (/** @type {{ last: boolean }} */ ev) => ev.last && actions.reload(),
      )
    }
  }

  const dbg = pane.addFolder({ title: 'Debug draw', expanded: false })
  dbg.addBinding(model.flags, 'aabbs', { label: 'AABBs' })
  dbg.addBinding(model.flags, 'contacts', { label: 'contacts + MTV' })
  dbg.addBinding(model.flags, 'velocities', { label: 'velocities' })
  dbg.addBinding(model.flags, 'sleeping', { label: 'tint sleeping' })

  const snd = pane.addFolder({ title: 'Sound', expanded: false })
  snd.addBinding(model.sim, 'muted', { label: 'muted' }).on('change', actions.mute)

  return {
    refresh: () => pane.refresh(),
    dispose: () => pane.dispose(),
    /** @param {boolean} on */
    setExpanded: (on) => {
      pane.expanded = on
    },
  }
}
