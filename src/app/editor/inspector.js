/**
 * The scene editor's inspector (issue 31 item 3): the fields of the selection (src/app/editor/
 * fields.js) drawn as plain accessible DOM, a `<label>` and an `<input>` or `<select>` per field
 * with an `<output role="alert">` beside it for the library's message when a value is refused.
 *
 * A text field commits on Enter or when it loses focus, a checkbox or select at once; Escape puts the field's value back. Numbers are typed in text inputs, not
 * `type="number"` ones, because a number input empties itself on text it cannot read, and the
 * inspector keeps what was typed so that it can be fixed: the text goes to the library, whose
 * message is shown beside the field (aria-invalid="true") while the document stays as it was.
 * Every input carries `data-field` (its field's key: `friction`, `settings.gravity.y`,
 * `properties.coins`) for tests and tools.
 */
import { editFor, fieldsFor, renamePropertyEdit } from './fields.js'

/** @typedef {import('./fields.js').Field} Field */
/** @typedef {import('../../document.js').SceneDocument} SceneDocument */
/** @typedef {import('../../document.js').DocumentEdit} DocumentEdit */

/**
 * @typedef {object} Row one field on screen
 * @property {string} key
 * @property {Field} field
 * @property {HTMLInputElement | HTMLSelectElement} input
 * @property {HTMLOutputElement} error
 * @property {string} shown the value the document has, as the input shows it
 * @property {string | null} tried the text last committed and refused (not sent again unchanged)
 * @property {HTMLInputElement} [swatch] a colour field's picker
 */

const STYLE_ID = 'insp-style'
const MIXED_OPTION = '\u0000mixed'

/** the inspector's styles, injected once per page (the gallery's dark theme, index.html) */
const CSS = `
.insp { height: 100%; overflow-y: auto; overscroll-behavior: contain; padding: 0.6rem 0.75rem 1.2rem;
  background: var(--side, #1d2127); color: var(--fg, #dfe3e8); font-size: 0.85rem; box-sizing: border-box; }
.insp *, .insp *::before { box-sizing: border-box; }
.insp-title { font-size: 0.95rem; margin: 0 0 0.4rem; overflow-wrap: anywhere; }
.insp-title small { color: var(--dim, #9aa3ad); font-weight: 400; }
.insp-group { border: 0; border-top: 1px solid #2a3038; margin: 0.5rem 0 0; padding: 0.35rem 0 0; min-width: 0; }
.insp-group > legend { font-size: 0.72rem; text-transform: uppercase; letter-spacing: 0.06em;
  color: var(--dim, #9aa3ad); padding: 0 0.4em 0 0; }
.insp-row { display: grid; grid-template-columns: minmax(0, 9.5rem) minmax(0, 1fr); align-items: center;
  gap: 0.15rem 0.5rem; margin: 0.25rem 0; }
.insp-row > label { color: var(--dim, #9aa3ad); line-height: 1.2; overflow-wrap: anywhere; }
.insp-input { width: 100%; min-width: 0; min-height: 1.9rem; padding: 0.2rem 0.4rem; border: 1px solid #323a44;
  border-radius: 4px; background: var(--bg, #15181d); color: var(--fg, #dfe3e8); font: inherit; }
.insp-input::placeholder { color: #6c7580; }
.insp-input:focus-visible, .insp-button:focus-visible, .insp-check:focus-visible {
  outline: 2px solid var(--accent, #4fc3f7); outline-offset: 1px; }
.insp-input[aria-invalid='true'] { border-color: #ff8a80; background: #4a2a2a; }
.insp-input[readonly] { color: var(--dim, #9aa3ad); }
.insp-error { grid-column: 1 / -1; color: #ff8a80; background: #4a2a2a; border-radius: 4px; padding: 0.25rem 0.45rem;
  font-size: 0.78rem; line-height: 1.3; overflow-wrap: anywhere; }
.insp-error:empty { padding: 0; background: none; }
.insp-check { justify-self: start; width: 1.2rem; height: 1.2rem; margin: 0.35rem 0; accent-color: var(--accent, #4fc3f7); }
.insp-color { display: flex; gap: 0.3rem; min-width: 0; }
.insp-swatch { flex: 0 0 2.4rem; min-height: 1.9rem; padding: 0.1rem; border: 1px solid #323a44; border-radius: 4px;
  background: var(--bg, #15181d); }
.insp-note, .insp-parts { grid-column: 1 / -1; margin: 0; color: var(--dim, #9aa3ad); font-size: 0.75rem; }
.insp-parts { white-space: pre-wrap; font-family: ui-monospace, 'SF Mono', Menlo, Consolas, monospace; color: var(--fg, #dfe3e8); }
.insp-prop { grid-template-columns: minmax(0, 1fr) minmax(0, 1.4fr) auto; }
.insp-button { min-height: 1.9rem; padding: 0 0.6rem; border: 1px solid #323a44; border-radius: 4px; background: #242a32;
  color: var(--fg, #dfe3e8); font: inherit; cursor: pointer; touch-action: manipulation; }
.insp-button:hover { background: #2d3540; }
@media (pointer: coarse) {
  .insp-input, .insp-button, .insp-swatch { min-height: 2.75rem; font-size: 1rem; }
  .insp-check { width: 2.75rem; height: 2.75rem; margin: 0; }
  .insp-row { margin: 0.4rem 0; }
}
@media (max-width: 420px) { .insp-row:not(.insp-prop) { grid-template-columns: minmax(0, 1fr); } }
`

/** @param {Document} d */
function injectStyle(d) {
  if (d.getElementById(STYLE_ID)) return
  const s = d.createElement('style')
  s.id = STYLE_ID
  s.textContent = CSS
  d.head.append(s)
}

/**
 * @template {keyof HTMLElementTagNameMap} K
 * @param {Document} d @param {K} tag @param {Record<string, string>} [attrs] @param {string} [text]
 * @returns {HTMLElementTagNameMap[K]}
 */
function el(d, tag, attrs = {}, text) {
  const e = d.createElement(tag)
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v)
  if (text !== undefined) e.textContent = text
  return e
}

/** @param {Field} f @returns {string} */
function labelText(f) {
  return f.unit ? `${f.label} (${f.unit})` : f.label
}

/**
 * The inspector, drawn into `container` (an empty element it fills; its size is the caller's:
 * the panel scrolls inside it). host.commit applies an edit through the editor's history and
 * throws, with the library's message, when the value is refused (the document then unchanged).
 * show(doc, selection) draws the fields of the selection's ids (ids no longer in doc are
 * ignored); call it again after every change of the document or the selection (a field being
 * typed in keeps its text). focus() focuses the first field; dispose() removes it all.
 * @param {HTMLElement} container
 * @param {{ commit: (edit: DocumentEdit) => void }} host
 * @returns {{ show: (doc: SceneDocument, selection: readonly string[]) => void, dispose: () => void,
 *   focus: () => void, element: HTMLElement }}
 */
export function createInspector(container, host) {
  const d = container.ownerDocument
  injectStyle(d)
  let n = 0
  while (d.getElementById(`insp${n}`)) n++
  const prefix = `insp${n}`
  const root = el(d, 'section', { id: prefix, class: 'insp', 'aria-label': 'Inspector' })
  container.append(root)
  /** @type {SceneDocument | null} */
  let doc = null
  /** @type {readonly string[]} */
  let selection = []
  let signature = ''
  /** @type {Map<string, Row>} */
  const rows = new Map()

  /** @param {Row} row @param {string} msg */
  const fail = (row, msg) => {
    row.error.textContent = msg
    row.input.setAttribute('aria-invalid', 'true')
  }
  /** @param {Row} row */
  const clear = (row) => {
    row.error.textContent = ''
    row.input.removeAttribute('aria-invalid')
    row.tried = null
  }
  /**
   * Commit one change: an edit made from the current document, refused ones shown on the row.
   * @param {Row} row @param {() => DocumentEdit} make @param {string} text
   */
  const commit = (row, make, text) => {
    if (!doc) return
    const before = ctx.shows
    try {
      const edit = make()
      ctx.busy = true
      host.commit(edit)
    } catch (err) {
      row.tried = text
      const msg = err instanceof Error ? err.message : String(err)
      // the library's values are radians; this field shows degrees
      fail(row, row.field?.kind === 'angle' ? `${msg} (in radians; this field is in degrees)` : msg)
      return
    } finally {
      ctx.busy = false
    }
    clear(row)
    // the host did not show the new document: what was typed is the document's value now
    if (ctx.shows === before) row.shown = text
  }
  /** @param {Row} row */
  const commitRow = (row) => {
    const input = row.input
    if (input instanceof HTMLInputElement && input.type === 'checkbox') {
      const v = input.checked
      commit(row, () => editFor(/** @type {SceneDocument} */ (doc), selection, row.key, v), String(v))
      return
    }
    const text = input.value
    if (text === MIXED_OPTION || text === row.tried) return
    // typed back to the document's value: nothing to commit, nothing wrong
    if (text === row.shown) return clear(row)
    commit(row, () => editFor(/** @type {SceneDocument} */ (doc), selection, row.key, text), text)
  }

  /** @type {Ctx} */
  const ctx = { d, prefix, rows, commitRow, commit, fail, clear, root, busy: false, shows: 0 }

  /** @param {SceneDocument} next @param {readonly string[]} sel */
  const show = (next, sel) => {
    doc = next
    ctx.shows++
    const ids = new Set([...next.bodies.map((b) => b.id), ...next.joints.map((j) => j.id)])
    selection = sel.filter((id) => ids.has(id))
    const fields = fieldsFor(next, selection)
    const sig = `${selection.join(',')}\n${fields.map((f) => `${f.key}:${f.kind}:${(f.options ?? []).map((o) => o.value).join(',')}`).join('\n')}`
    if (sig === signature) {
      for (const f of fields) {
        const row = rows.get(f.key)
        if (row) update(ctx, row, f)
      }
      return
    }
    // a field of the inspector that had focus keeps it (the same field of the new selection)
    const active = d.activeElement
    const focused = active instanceof HTMLElement && root.contains(active) ? active.dataset.field : undefined
    signature = sig
    rows.clear()
    root.replaceChildren(heading(d, next, selection))
    build(
      ctx,
      fields,
      () => /** @type {SceneDocument} */ (doc),
      () => selection,
    )
    if (focused) focusField(root, `[data-field="${selectorString(focused)}"]`)
  }

  return {
    show,
    focus() {
      focusField(root, '[data-field]')
    },
    dispose() {
      rows.clear()
      root.remove()
    },
    element: root,
  }
}

/** focuses the first element of root matching selector @param {HTMLElement} root @param {string} selector */
function focusField(root, selector) {
  const e = root.querySelector(selector)
  if (e instanceof HTMLElement) e.focus()
}

/** a data-field value as a selector string @param {string} s */
function selectorString(s) {
  return s.replace(/["\\]/g, '\\$&')
}

/**
 * The inspector's heading: the scene, one item (its id and shape or kind) or a count.
 * @param {Document} d @param {SceneDocument} doc @param {readonly string[]} sel
 */
function heading(d, doc, sel) {
  const h = el(d, 'h2', { class: 'insp-title' })
  if (sel.length === 0) h.textContent = 'Scene'
  else if (sel.length > 1) {
    h.textContent = `${sel.length} items `
    h.append(el(d, 'small', {}, '(a change applies to each)'))
  } else {
    const b = doc.bodies.find((x) => x.id === sel[0])
    const j = doc.joints.find((x) => x.id === sel[0])
    h.textContent = `${b ? 'Body' : 'Joint'} ${sel[0]} `
    h.append(el(d, 'small', {}, `(${b ? b.shape : j?.kind})`))
  }
  return h
}

/**
 * A row's input shows field f (a field being typed in keeps its text, unless it is the one being
 * committed); show() clears errors.
 * @param {Ctx} ctx @param {Row} row @param {Field} f
 */
function update(ctx, row, f) {
  row.field = f
  const input = row.input
  const typing = !ctx.busy && ctx.d.activeElement === input && input.value !== row.shown && row.tried === null
  row.error.textContent = ''
  input.removeAttribute('aria-invalid')
  row.tried = null
  if (input instanceof HTMLInputElement && input.type === 'checkbox') {
    input.checked = f.value === true
    input.indeterminate = f.mixed
    row.shown = String(input.checked)
    return
  }
  const text = f.mixed && f.kind === 'select' ? MIXED_OPTION : String(f.value)
  row.shown = text
  if (!typing) input.value = text
  if (input instanceof HTMLInputElement) input.placeholder = f.placeholder
  // the picker shows the value, else the default the placeholder names
  const colour = text === '' ? f.placeholder : text
  if (row.swatch && /^#[0-9a-f]{6}$/i.test(colour)) row.swatch.value = colour
}

/**
 * @typedef {{ d: Document, prefix: string, rows: Map<string, Row>, root: HTMLElement,
 *   commitRow: (row: Row) => void, commit: (row: Row, make: () => DocumentEdit, text: string) => void,
 *   fail: (row: Row, msg: string) => void, clear: (row: Row) => void, busy: boolean, shows: number }} Ctx
 *   busy: a commit is under way (the host may show() the new document inside it); shows: show() calls
 */

/**
 * Draws the fields, grouped in fieldsets in the order they come (the Tab order), then the custom
 * properties with a row to add one.
 * @param {Ctx} ctx @param {Field[]} fields @param {() => SceneDocument} getDoc
 * @param {() => readonly string[]} getSel
 */
function build(ctx, fields, getDoc, getSel) {
  const { d, root } = ctx
  /** @type {Map<string, HTMLFieldSetElement>} */
  const groups = new Map()
  /** @param {string} name */
  const group = (name) => {
    let g = groups.get(name)
    if (!g) {
      g = el(d, 'fieldset', { class: 'insp-group' })
      g.append(el(d, 'legend', {}, name))
      groups.set(name, g)
      root.append(g)
    }
    return g
  }
  for (const f of fields) {
    if (f.kind === 'json') continue
    group(f.group).append(fieldRow(ctx, f))
  }
  if (getSel().length <= 1) {
    const g = group('Custom properties')
    for (const f of fields) if (f.kind === 'json') g.append(propertyRow(ctx, f, getDoc, getSel))
    g.append(newPropertyRow(ctx, getDoc, getSel))
  }
}

/**
 * One field: label, input (or select, checkbox), error output, note.
 * @param {Ctx} ctx @param {Field} f
 */
function fieldRow(ctx, f) {
  const { d, prefix } = ctx
  const id = `${prefix}-${f.key.replace(/[^\w-]/g, '_')}`
  const div = el(d, 'div', { class: 'insp-row' })
  div.append(el(d, 'label', { for: id }, labelText(f)))
  if (f.kind === 'parts') {
    // read-only: a summary, focusable so that Tab reaches it
    const out = el(
      d,
      'output',
      { id, class: 'insp-parts', 'data-field': f.key, tabindex: '0' },
      String(f.value),
    )
    div.append(out)
    if (f.note) div.append(el(d, 'p', { class: 'insp-note' }, f.note))
    return div
  }
  /** @type {HTMLInputElement | HTMLSelectElement} */
  let input
  if (f.kind === 'select') {
    input = el(d, 'select', { id, class: 'insp-input' })
    if (f.mixed) input.append(el(d, 'option', { value: MIXED_OPTION, disabled: '' }, 'mixed'))
    for (const o of f.options ?? []) input.append(el(d, 'option', { value: o.value }, o.label))
  } else if (f.kind === 'bool') {
    input = el(d, 'input', { id, type: 'checkbox', class: 'insp-check' })
  } else {
    input = el(d, 'input', {
      id,
      type: 'text',
      class: 'insp-input',
      autocomplete: 'off',
      spellcheck: 'false',
    })
    if (f.kind === 'number' || f.kind === 'angle') input.inputMode = 'decimal'
  }
  input.dataset.field = f.key
  const error = el(d, 'output', { id: `${id}-error`, class: 'insp-error', role: 'alert', for: id })
  input.setAttribute('aria-describedby', error.id)
  /** @type {Row} */
  const row = { key: f.key, field: f, input, error, shown: '', tried: null }
  ctx.rows.set(f.key, row)
  if (f.kind === 'color') {
    const wrap = el(d, 'div', { class: 'insp-color' })
    const swatch = el(d, 'input', { type: 'color', class: 'insp-swatch', 'aria-label': `${f.label} picker` })
    swatch.dataset.swatch = f.key
    swatch.addEventListener('input', () => {
      input.value = swatch.value
    })
    swatch.addEventListener('change', () => ctx.commitRow(row))
    row.swatch = swatch
    wrap.append(input, swatch)
    div.append(wrap)
  } else div.append(input)
  div.append(error)
  if (f.note) div.append(el(d, 'p', { class: 'insp-note' }, f.note))
  listen(ctx, row)
  update(ctx, row, f)
  return div
}

/**
 * Commit on change (Enter or blur for text, at once for checkboxes and selects); Escape restores.
 * @param {Ctx} ctx @param {Row} row
 */
function listen(ctx, row) {
  const input = row.input
  if (input instanceof HTMLInputElement && input.type === 'text')
    // blur, not 'change': that fires only when the text differs from what it was on focus, and a
    // refused text typed back to the document's value must still clear its error
    input.addEventListener('blur', () => {
      if (ctx.rows.get(row.key) === row) ctx.commitRow(row) // (not a row a rebuild dropped)
    })
  else input.addEventListener('change', () => ctx.commitRow(row))
  input.addEventListener('keydown', (ev) => {
    const e = /** @type {KeyboardEvent} */ (ev)
    if (e.key === 'Escape') {
      if (input instanceof HTMLInputElement && input.type === 'checkbox') input.checked = row.shown === 'true'
      else input.value = row.shown
      ctx.clear(row)
      e.stopPropagation() // the editor's own Escape (leave a tool) is for the canvas
    } else if (e.key === 'Enter' && input instanceof HTMLInputElement && input.type === 'text') {
      e.preventDefault()
      ctx.commitRow(row)
    }
  })
}

/**
 * A custom property: its name (renamed on change), its JSON value, a remove button.
 * @param {Ctx} ctx @param {Field} f @param {() => SceneDocument} getDoc @param {() => readonly string[]} getSel
 */
function propertyRow(ctx, f, getDoc, getSel) {
  const div = fieldRow(ctx, f)
  div.classList.add('insp-prop')
  const row = /** @type {Row} */ (ctx.rows.get(f.key))
  const name = f.key.slice('properties.'.length)
  const label = /** @type {HTMLLabelElement} */ (div.querySelector('label'))
  const keyInput = el(ctx.d, 'input', {
    type: 'text',
    class: 'insp-input',
    'aria-label': `Name of custom property ${name}`,
    autocomplete: 'off',
    spellcheck: 'false',
  })
  keyInput.value = name
  keyInput.dataset.field = `${f.key}#key`
  keyInput.setAttribute('aria-describedby', row.error.id)
  label.replaceWith(keyInput)
  row.input.setAttribute('aria-label', `Value of ${name} (JSON)`)
  const rename = () => {
    if (keyInput.value === name) return ctx.clear(row)
    ctx.commit(row, () => renamePropertyEdit(getDoc(), getSel(), name, keyInput.value), row.input.value)
  }
  keyInput.addEventListener('blur', () => {
    if (ctx.rows.get(row.key) === row) rename()
  })
  keyInput.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') rename()
    if (e.key === 'Escape') {
      keyInput.value = name
      ctx.clear(row)
    }
  })
  const remove = el(
    ctx.d,
    'button',
    { type: 'button', class: 'insp-button', 'aria-label': `Remove ${name}` },
    '×',
  )
  remove.dataset.remove = f.key
  remove.addEventListener('click', () => ctx.commit(row, () => editFor(getDoc(), getSel(), f.key, ''), ''))
  row.error.before(remove)
  return div
}

/**
 * The row that adds a custom property: a name, a JSON value, an Add button (or Enter).
 * @param {Ctx} ctx @param {() => SceneDocument} getDoc @param {() => readonly string[]} getSel
 */
function newPropertyRow(ctx, getDoc, getSel) {
  const { d, prefix } = ctx
  const div = el(d, 'div', { class: 'insp-row insp-prop' })
  const attrs = { type: 'text', class: 'insp-input', autocomplete: 'off', spellcheck: 'false' }
  const key = el(d, 'input', { ...attrs, 'aria-label': 'New custom property name', placeholder: 'name' })
  key.dataset.field = 'properties#new-key'
  const value = el(d, 'input', {
    ...attrs,
    'aria-label': 'New custom property value (JSON)',
    placeholder: 'value (JSON)',
  })
  value.dataset.field = 'properties#new-value'
  const add = el(d, 'button', { type: 'button', class: 'insp-button' }, 'Add')
  add.dataset.field = 'properties#add'
  const error = el(d, 'output', { id: `${prefix}-new-property-error`, class: 'insp-error', role: 'alert' })
  key.setAttribute('aria-describedby', error.id)
  value.setAttribute('aria-describedby', error.id)
  /** @type {Row} */
  const row = {
    key: 'properties#new',
    field: /** @type {any} */ (null),
    input: value,
    error,
    shown: '',
    tried: null,
  }
  const submit = () => {
    const name = key.value.trim()
    const doc = getDoc()
    const sel = getSel()
    const props =
      sel.length === 0
        ? doc.properties
        : ([...doc.bodies, ...doc.joints].find((x) => x.id === sel[0])?.properties ?? {})
    if (name === '') return ctx.fail(row, 'inspector: a custom property needs a name')
    if (Object.hasOwn(props, name) || (sel.length === 0 && name === 'title'))
      return ctx.fail(row, `inspector: properties.${name} exists already`)
    if (value.value.trim() === '')
      return ctx.fail(row, `inspector: properties.${name} needs a value (JSON: 1, "text", true, [..], {..})`)
    ctx.commit(row, () => editFor(doc, sel, `properties.${name}`, value.value), '')
  }
  add.addEventListener('click', submit)
  for (const input of [key, value])
    input.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') {
        e.preventDefault()
        submit()
      }
    })
  div.append(key, value, add, error)
  return div
}
