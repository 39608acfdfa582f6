/**
 * The scene editor's toolbar: the tools, the joint kind and the new bodies' type, snapping,
 * undo/redo, Play/Stop, the selection's commands and the files (save, open, export). Plain
 * buttons (Tab reaches each one; each has an id `ed-<name>` the browser tests press), shortcuts
 * in their titles.
 */

import { JOINT_KINDS } from './geometry.js'

/**
 * @typedef {object} BarActions
 * @property {(tool: string) => void} tool
 * @property {(kind: string) => void} jointKind
 * @property {(type: string) => void} bodyType
 * @property {(on: boolean) => void} snap
 * @property {() => void} undo
 * @property {() => void} redo
 * @property {() => void} play
 * @property {() => void} duplicate
 * @property {() => void} remove
 * @property {() => void} group
 * @property {() => void} ungroup
 * @property {() => void} save
 * @property {(file: File) => void} open
 * @property {() => void} exportModule
 * @property {() => void} exit
 * @property {() => void} fresh  a new level
 */

/** [tool, label, key] */
const TOOL_BUTTONS = /** @type {const} */ ([
  ['select', 'Select', 'V'],
  ['circle', 'Circle', 'C'],
  ['box', 'Box', 'B'],
  ['capsule', 'Capsule', 'K'],
  ['polygon', 'Polygon', 'P'],
  ['concave', 'Concave', 'O'],
  ['chain', 'Chain', 'H'],
  ['joint', 'Joint', 'J'],
])

/**
 * @param {HTMLElement} root the bar's element (emptied)
 * @param {BarActions} act
 */
export function buildEditorBar(root, act) {
  root.textContent = ''
  root.setAttribute('role', 'toolbar')
  root.setAttribute('aria-label', 'scene editor')
  /** @type {Record<string, HTMLButtonElement>} */
  const buttons = {}
  /**
   * @param {string} id @param {string} label @param {string} title @param {() => void} fn
   * @param {HTMLElement} [into]
   */
  const button = (id, label, title, fn, into = root) => {
    const b = document.createElement('button')
    b.type = 'button'
    b.id = `ed-${id}`
    b.className = 'ed-button'
    b.textContent = label
    b.title = title
    b.addEventListener('click', fn)
    into.appendChild(b)
    buttons[id] = b
    return b
  }
  const group = () => {
    const g = document.createElement('span')
    g.className = 'ed-group'
    root.appendChild(g)
    return g
  }

  const tools = group()
  for (const [tool, label, key] of TOOL_BUTTONS) {
    const b = button(tool, label, `${label} (${key})`, () => act.tool(tool), tools)
    b.setAttribute('aria-pressed', 'false')
  }
  const kinds = document.createElement('select')
  kinds.id = 'ed-joint-kind'
  kinds.className = 'ed-button'
  kinds.title = 'the kind of joint the joint tool makes'
  kinds.setAttribute('aria-label', 'joint kind')
  for (const k of JOINT_KINDS) kinds.add(new Option(k, k))
  kinds.addEventListener('change', () => act.jointKind(kinds.value))
  tools.appendChild(kinds)
  const types = document.createElement('select')
  types.id = 'ed-body-type'
  types.className = 'ed-button'
  types.title = 'the type new bodies get'
  types.setAttribute('aria-label', 'new body type')
  for (const k of ['dynamic', 'static', 'kinematic']) types.add(new Option(k, k))
  types.addEventListener('change', () => act.bodyType(types.value))
  tools.appendChild(types)

  const edit = group()
  button('undo', 'Undo', 'undo (Ctrl/Cmd+Z)', act.undo, edit)
  button('redo', 'Redo', 'redo (Shift+Ctrl/Cmd+Z)', act.redo, edit)
  button('duplicate', 'Duplicate', 'duplicate the selection (Ctrl/Cmd+D)', act.duplicate, edit)
  button('delete', 'Delete', 'delete the selection (Delete)', act.remove, edit)
  button('group', 'Group', 'group the selected bodies into one compound body (Ctrl/Cmd+G)', act.group, edit)
  button('ungroup', 'Ungroup', 'split a compound body into its parts (Shift+Ctrl/Cmd+G)', act.ungroup, edit)
  const snap = button(
    'snap',
    'Snap',
    'snap to the grid and to 15° (hold Alt to turn it off for one drag)',
    () => {
      const on = snap.getAttribute('aria-pressed') !== 'true'
      act.snap(on)
    },
    edit,
  )
  snap.setAttribute('aria-pressed', 'true')

  const run = group()
  button('play', 'Play', 'play the level / stop and return to the edited state (Space)', act.play, run)

  const files = group()
  button('new', 'New', 'a new level (Undo brings this one back)', act.fresh, files)
  button('save', 'Save', 'save the level as a JSON document (Ctrl/Cmd+S)', act.save, files)
  const input = document.createElement('input')
  input.type = 'file'
  input.accept = '.json,application/json'
  input.id = 'ed-file'
  input.hidden = true
  input.addEventListener('change', () => {
    const f = input.files?.[0]
    if (f) act.open(f)
    input.value = ''
  })
  files.appendChild(input)
  button('open', 'Open', 'open a saved level (or drop its file on the canvas)', () => input.click(), files)
  button('export', 'Export', 'export the level as a defineScene module for scenes/', act.exportModule, files)
  button('exit', 'Exit', 'leave the editor (E)', act.exit, files)

  return {
    /**
     * @param {{ canUndo: boolean, canRedo: boolean, playing: boolean, tool: string, selection: number, snapOn: boolean }} s
     */
    update(s) {
      buttons.undo.disabled = !s.canUndo
      buttons.redo.disabled = !s.canRedo
      buttons.play.textContent = s.playing ? 'Stop' : 'Play'
      buttons.play.setAttribute('aria-pressed', String(s.playing))
      for (const [tool] of TOOL_BUTTONS) {
        buttons[tool].setAttribute('aria-pressed', String(s.tool === tool))
        buttons[tool].disabled = s.playing
      }
      for (const k of ['duplicate', 'delete', 'group', 'ungroup'])
        buttons[k].disabled = s.playing || s.selection === 0
      snap.setAttribute('aria-pressed', String(s.snapOn))
    },
  }
}
