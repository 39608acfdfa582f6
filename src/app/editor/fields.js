/**
 * The scene editor's inspector schema (issue 31 item 3), pure and headless: which fields the
 * selection of a scene document has (fieldsFor) and the document edit a change of one makes
 * (editFor). src/app/editor/inspector.js draws them; this module knows no DOM.
 *
 * A field is named by its key, the `data-field` of its input: a spawn option (`friction`,
 * `radius`, `anchorA`), a part of one (`settings.gravity.y`), a world setting (`settings.dt`),
 * the document's or an item's custom property (`properties.title`, `properties.coins`). Values are
 * judged by the library, not here: a number field's text that is not a number goes to the
 * library as the text itself, so the spawn function's (or resolveSettings') own message names
 * the field and the value (`spawnCircle: friction must be a finite number, got 'abc'`). Only
 * text the library never sees as such is refused here, with a message naming the field: a point
 * or vertex list that is not "x, y; x, y", a custom property that is not JSON.
 *
 * Angles are shown in degrees and stored in radians: deg → rad is `deg * Math.PI / 180` in
 * double arithmetic (each step rounded to the nearest double; 90° is Math.PI / 2 exactly), and a
 * stored angle is shown as the shortest decimal of degrees that converts back to the same double,
 * so committing the text shown never changes the value.
 */
import { DEFAULT_SETTINGS } from '../../settings.js'
import {
  BODY_DEFS,
  BODY_META,
  COMMON,
  G_PROPS,
  J_BODIES,
  JOINT_DEFS,
  SETTING_DEFS,
  SHAPE_KEYS,
} from './field-defs.js'

/** @typedef {import('../../document.js').SceneDocument} SceneDocument */
/** @typedef {import('../../document.js').DocumentEdit} DocumentEdit */
/** @typedef {import('../../document.js').DocumentBody} DocumentBody */
/** @typedef {import('../../document.js').DocumentJoint} DocumentJoint */

/** @typedef {import('./field-defs.js').FieldKind} FieldKind */
/** @typedef {import('./field-defs.js').Def} Def */

/**
 * @typedef {object} Field
 * @property {string} key - the data-field: what editFor takes
 * @property {string} option - the document key it writes (gravity for settings.gravity.x)
 * @property {string} label - without the unit
 * @property {string} unit - '' when none ('°' for angles)
 * @property {FieldKind} kind
 * @property {string} group - section heading, in the order fields come
 * @property {{ value: string, label: string }[]} [options] - select: value '' is "none" / "world"
 * @property {string} placeholder - the default as text ('' when none is known; 'mixed')
 * @property {string | boolean} value - the current value as the input shows it: text, or a
 *   checkbox's state ('' or false when unset or mixed)
 * @property {boolean} mixed - several items with different values
 * @property {boolean} [readOnly]
 * @property {string} [note] - a line shown under the field
 */

/** the placeholder of a mixed field */
export const MIXED = 'mixed'

export const SETTING_FIELDS = Object.freeze(Object.keys(SETTING_DEFS))

/**
 * The spawn options the inspector edits for a body shape or joint kind (for tests and tools).
 * @param {'body' | 'joint'} what @param {string} kind a body's shape or a joint's kind
 * @returns {string[]}
 */
export function optionsOf(what, kind) {
  if (what === 'body') return [...(SHAPE_KEYS[kind] ?? [])]
  return Object.keys(JOINT_DEFS[kind] ?? {})
}

/** @param {unknown} v @returns {v is Record<string, unknown>} */
function isRecord(v) {
  return typeof v === 'object' && v !== null && !Array.isArray(v)
}

/**
 * Degrees → radians, `deg * Math.PI / 180` in doubles (90 → Math.PI / 2 exactly).
 * @param {number} deg @returns {number}
 */
export function toRadians(deg) {
  return (deg * Math.PI) / 180
}

/**
 * Radians → the shortest decimal text of degrees that toRadians turns back into rad exactly.
 * @param {number} rad @returns {string}
 */
export function degreesText(rad) {
  const deg = (rad * 180) / Math.PI
  for (let p = 1; p <= 17; p++) {
    const t = String(Number(deg.toPrecision(p)))
    if (toRadians(Number(t)) === rad) return t
  }
  return String(deg)
}

/** @param {number} c @returns {string} */
function hex(c) {
  return `#${c.toString(16).padStart(6, '0')}`
}

/**
 * A document value as its input shows it.
 * @param {Def} d @param {unknown} v @returns {string | boolean}
 */
function display(d, v) {
  if (d.kind === 'bool') return typeof v === 'boolean' ? v : d.def === 'true'
  if (v === undefined || v === null) return d.kind === 'select' && d.def !== undefined ? d.def : ''
  switch (d.kind) {
    case 'angle':
      return typeof v === 'number' ? degreesText(v) : String(v)
    case 'color':
      return typeof v === 'number' && Number.isInteger(v) && v >= 0 ? hex(v) : String(v)
    case 'point':
      return isRecord(v) ? `${v.x}, ${v.y}` : JSON.stringify(v)
    case 'vertices':
      return vertexText(v)
    case 'parts':
      return partsText(v)
    case 'select':
      return typeof v === 'string' ? v : 'custom'
    case 'json':
      return JSON.stringify(v)
    default:
      return typeof v === 'string' ? v : JSON.stringify(v)
  }
}

/** flat [x0, y0, …] or [{x, y}, …] as 'x, y; x, y' @param {unknown} v @returns {string} */
function vertexText(v) {
  if (!Array.isArray(v)) return JSON.stringify(v)
  if (v.every(isRecord)) return v.map((p) => `${p.x}, ${p.y}`).join('; ')
  const out = []
  for (let i = 0; i < v.length; i += 2) out.push(i + 1 < v.length ? `${v[i]}, ${v[i + 1]}` : `${v[i]}`)
  return out.join('; ')
}

/** a compound's parts, one line each @param {unknown} v @returns {string} */
function partsText(v) {
  if (!Array.isArray(v)) return ''
  return v
    .map((p, i) => {
      if (!isRecord(p)) return `${i + 1}. ?`
      const size =
        p.type === 'circle'
          ? `r ${p.radius} m`
          : p.type === 'box'
            ? `${p.width} × ${p.height} m`
            : p.type === 'capsule'
              ? `(${p.x1}, ${p.y1})–(${p.x2}, ${p.y2}) r ${p.radius ?? 0} m`
              : `${Array.isArray(p.vertices) ? p.vertices.length / 2 : '?'} vertices`
      return `${i + 1}. ${p.type} ${size} at (${p.x ?? 0}, ${p.y ?? 0})`
    })
    .join('\n')
}

/**
 * The body or joint of the document with this id.
 * @param {SceneDocument} doc @param {string} id
 * @returns {{ what: 'body', item: DocumentBody } | { what: 'joint', item: DocumentJoint }}
 */
function find(doc, id) {
  const b = doc.bodies.find((x) => x.id === id)
  if (b) return { what: 'body', item: b }
  const j = doc.joints.find((x) => x.id === id)
  if (j) return { what: 'joint', item: j }
  throw new Error(`fieldsFor: no body or joint with id ${JSON.stringify(id)} in the document`)
}

/**
 * @param {string} key @param {string} option @param {Def} d @param {unknown} v
 * @returns {Field}
 */
function field(key, option, d, v) {
  /** @type {Field} */
  const f = {
    key,
    option,
    label: d.label,
    unit: d.unit ?? '',
    kind: d.kind,
    group: d.group,
    placeholder: d.kind === 'bool' || d.kind === 'select' ? '' : (d.def ?? ''),
    value: display(d, v),
    mixed: false,
  }
  if (d.options) {
    f.options = d.options
    if (d.kind === 'select' && v !== undefined && typeof v !== 'string')
      f.options = [...d.options, { value: 'custom', label: `custom: ${JSON.stringify(v)}` }]
  }
  if (d.kind === 'parts') {
    f.readOnly = true
    f.note = "Parts are changed with the editor's Ungroup and Group tools."
  }
  return f
}

/**
 * The fields of one body or joint, in order.
 * @param {SceneDocument} doc @param {ReturnType<typeof find>} found
 * @returns {Field[]}
 */
function itemFields(doc, found) {
  if (found.what === 'body') {
    const b = found.item
    const keys = SHAPE_KEYS[b.shape] ?? COMMON
    const out = []
    for (const [k, d] of Object.entries(BODY_DEFS)) {
      if (!BODY_META.includes(k) && !keys.includes(k)) continue
      // a body's default colour is its type's (src/body.js resolveBody)
      const def =
        k === 'color' ? { ...d, def: (b.type ?? 'dynamic') === 'dynamic' ? '#4fc3f7' : '#8a8f98' } : d
      out.push(field(k, k, def, b[k]))
    }
    return out
  }
  const j = found.item
  const bodies = [
    { value: '', label: 'world' },
    ...doc.bodies.map((b) => ({ value: b.id, label: b.name ? `${b.id} (${b.name})` : b.id })),
  ]
  const out = [
    field('name', 'name', BODY_DEFS.name, j.name),
    field('a', 'a', { label: 'Body a', kind: 'select', group: J_BODIES, options: bodies }, j.a ?? ''),
    field('b', 'b', { label: 'Body b', kind: 'select', group: J_BODIES, options: bodies }, j.b ?? ''),
  ]
  for (const [k, d] of Object.entries(JOINT_DEFS[j.kind] ?? {})) out.push(field(k, k, d, j[k]))
  return out
}

/**
 * Custom property rows: one JSON field per key of props.
 * @param {Record<string, unknown> | undefined} props @param {string[]} skip
 * @returns {Field[]}
 */
function propertyFields(props, skip = []) {
  const out = []
  for (const [k, v] of Object.entries(props ?? {}))
    if (!skip.includes(k))
      out.push(field(`properties.${k}`, 'properties', { label: k, kind: 'json', group: G_PROPS }, v))
  return out
}

/**
 * The world settings and the document's properties (nothing selected).
 * @param {SceneDocument} doc @returns {Field[]}
 */
function sceneFields(doc) {
  const s = doc.settings
  const out = [
    field(
      'properties.title',
      'properties',
      { label: 'Title', kind: 'text', group: 'Document' },
      doc.properties.title,
    ),
  ]
  for (const [k, d] of Object.entries(SETTING_DEFS)) {
    const [top, sub] = k.split('.')
    const v = sub
      ? isRecord(s[top])
        ? /** @type {Record<string, unknown>} */ (s[top])[sub]
        : undefined
      : s[top]
    out.push(field(`settings.${k}`, top, d, v))
  }
  return [...out, ...propertyFields(doc.properties, ['title'])]
}

/**
 * The inspector's fields for a selection of the document: nothing selected, the world settings
 * and the document's properties (title, custom properties); one body or joint, every option its
 * spawn function takes, its name (and label, sprite, tint for a body), bodies a and b of a joint,
 * its custom properties; several, the fields all of them have (bodies with joints: the name), a
 * value the items differ in shown empty with placeholder 'mixed' (custom properties are edited
 * one item at a time).
 * @param {SceneDocument} doc @param {readonly string[]} selection body and joint ids
 * @returns {Field[]}
 */
export function fieldsFor(doc, selection) {
  if (selection.length === 0) return sceneFields(doc)
  const found = selection.map((id) => find(doc, id))
  const lists = found.map((f) => itemFields(doc, f))
  if (lists.length === 1) return [...lists[0], ...propertyFields(found[0].item.properties)]
  // bodies and joints together share their names only (a body's x is not a joint anchor's)
  const both = found.some((f) => f.what === 'body') && found.some((f) => f.what === 'joint')
  const out = []
  for (const f of lists[0]) {
    if (both && f.key !== 'name') continue
    const same = lists.map((l) => l.find((g) => g.key === f.key && g.kind === f.kind && g.unit === f.unit))
    if (same.some((g) => g === undefined)) continue
    const mixed = same.some((g) => /** @type {Field} */ (g).value !== f.value)
    if (!mixed) {
      out.push(f)
      continue
    }
    out.push({
      ...f,
      value: f.kind === 'bool' ? false : '',
      mixed: true,
      placeholder: f.kind === 'bool' || f.kind === 'select' ? '' : MIXED,
    })
  }
  return out
}

/** @param {string} key @param {string} msg @returns {never} */
function refuse(key, msg) {
  throw new Error(`inspector: ${key} ${msg}`)
}

/**
 * Text of 'x, y; x, y; …' as [[x, y], …], or refused naming the field.
 * @param {string} key @param {string} text @returns {[number, number][]}
 */
function parsePairs(key, text) {
  return text
    .split(';')
    .map((s) => s.trim())
    .filter((s, i, all) => s !== '' || i < all.length - 1)
    .map((s, i) => {
      const xy = s.split(',').map((t) => t.trim())
      const n = xy.map((t) => (t === '' ? Number.NaN : Number(t)))
      if (n.length !== 2 || !n.every(Number.isFinite))
        refuse(key, `point ${i + 1} must be two numbers 'x, y', got '${s}'`)
      return /** @type {[number, number]} */ (n)
    })
}

/**
 * An input's value as the document value of a field (null: remove the key). Numbers are parsed
 * strictly (Number(text)); text that is not a finite number is handed on as it is, for the
 * library to refuse with its own message naming the field.
 * @param {Field} f @param {unknown} value @returns {unknown}
 */
function parseValue(f, value) {
  if (f.readOnly) refuse(f.key, 'is read-only here')
  if (f.kind === 'bool') return value
  if (typeof value !== 'string') return value
  const t = value.trim()
  if (t === '') return null
  switch (f.kind) {
    case 'number':
    case 'angle': {
      const n = Number(t)
      if (!Number.isFinite(n)) return value
      return f.kind === 'angle' ? toRadians(n) : n
    }
    case 'color': {
      const m = /^#?([0-9a-f]{6})$/i.exec(t)
      if (m) return Number.parseInt(m[1], 16)
      return /^0x[0-9a-f]{1,6}$/i.test(t) ? Number(t) : value
    }
    case 'point': {
      const p = parsePairs(f.key, t)
      if (p.length !== 1) refuse(f.key, `must be one point 'x, y', got '${t}'`)
      return { x: p[0][0], y: p[0][1] }
    }
    case 'vertices': {
      const p = parsePairs(f.key, t)
      return f.option === 'points' ? p.map(([x, y]) => ({ x, y })) : p.flat()
    }
    case 'json':
      try {
        return JSON.parse(t)
      } catch (err) {
        return refuse(
          f.key,
          `must be JSON (a number, "text", true, [..], {..}): ${/** @type {Error} */ (err).message}`,
        )
      }
    default:
      return value
  }
}

/**
 * The edit of one item's field.
 * @param {SceneDocument} doc @param {string} id @param {Field} f @param {unknown} v parsed
 * @returns {DocumentEdit}
 */
function itemEdit(doc, id, f, v) {
  const found = find(doc, id)
  const op = found.what === 'body' ? 'setBody' : 'setJoint'
  if (f.key.startsWith('properties.')) {
    const props = { ...(found.item.properties ?? {}) }
    const k = f.key.slice('properties.'.length)
    if (v === null) delete props[k]
    else props[k] = v
    return { op, id, changes: { properties: Object.keys(props).length > 0 ? props : null } }
  }
  if (found.what === 'joint' && (f.key === 'a' || f.key === 'b') && v === null) {
    // the world is a = null, which a change cannot write (null removes a key): put the joint back
    // in its place with the side changed, one undo step
    const index = doc.joints.indexOf(found.item)
    return {
      op: 'batch',
      edits: [
        { op: 'removeJoint', id },
        { op: 'addJoint', joint: { ...found.item, [f.key]: null }, index },
      ],
    }
  }
  return { op, id, changes: { [f.option]: v } }
}

/**
 * The document edit that sets field `key` of the selection to `value`, an input's value: text
 * for text inputs (empty: remove the option, so the library's default applies), a boolean for a
 * checkbox, an option's value for a select ('' for none or the world). Angles are degrees,
 * stored as radians (toRadians). Several items make one `{ op: 'batch' }` edit: one undo step.
 * Throws, naming the field, for a key the selection does not have and for a point, vertex list
 * or custom property the text of which cannot be read; every other value goes into the edit for
 * the library to judge when it is applied.
 * @param {SceneDocument} doc @param {readonly string[]} selection @param {string} key
 * @param {unknown} value
 * @returns {DocumentEdit}
 */
export function editFor(doc, selection, key, value) {
  let f = fieldsFor(doc, selection).find((g) => g.key === key)
  if (!f && key.startsWith('properties.') && selection.length <= 1)
    f = field(key, 'properties', { label: key.slice(11), kind: 'json', group: G_PROPS }, undefined) // a new one
  if (!f)
    throw new Error(
      `editFor: ${selection.length === 0 ? 'the scene' : `the selection ${selection.join(', ')}`} has no field '${key}'`,
    )
  const v = parseValue(f, value)
  if (selection.length === 0) {
    if (key.startsWith('properties.')) return { op: 'setProperties', changes: { [key.slice(11)]: v } }
    const name = key.slice('settings.'.length)
    if (name.startsWith('gravity.')) {
      const g = isRecord(doc.settings.gravity) ? doc.settings.gravity : DEFAULT_SETTINGS.gravity
      const sub = name.slice(8)
      const next = { x: g.x, y: g.y, [sub]: v ?? DEFAULT_SETTINGS.gravity[/** @type {'x'} */ (sub)] }
      const isDefault = next.x === DEFAULT_SETTINGS.gravity.x && next.y === DEFAULT_SETTINGS.gravity.y
      return { op: 'setSettings', changes: { gravity: isDefault ? null : next } }
    }
    return { op: 'setSettings', changes: { [name]: v } }
  }
  const fld = f
  const edits = selection.map((id) => itemEdit(doc, id, fld, v))
  return edits.length === 1 ? edits[0] : { op: 'batch', edits }
}

/**
 * The edit that renames custom property `from` to `to` (its value kept) on the selection (one
 * item) or on the document (nothing selected). Throws naming the key when `to` is empty or taken.
 * @param {SceneDocument} doc @param {readonly string[]} selection @param {string} from @param {string} to
 * @returns {DocumentEdit}
 */
export function renamePropertyEdit(doc, selection, from, to) {
  const props = selection.length === 0 ? doc.properties : (find(doc, selection[0]).item.properties ?? {})
  if (!Object.hasOwn(props, from)) throw new Error(`inspector: no custom property '${from}'`)
  const name = to.trim()
  if (name === '') throw new Error(`inspector: properties.${from}: a custom property needs a name`)
  if (name !== from && Object.hasOwn(props, name))
    throw new Error(`inspector: properties.${name} exists already`)
  if (selection.length === 0) {
    if (name === 'title') throw new Error(`inspector: properties.title is the Title field`)
    return { op: 'setProperties', changes: { [from]: null, [name]: props[from] } }
  }
  const next = Object.fromEntries(Object.entries(props).map(([k, v]) => [k === from ? name : k, v]))
  const found = find(doc, selection[0])
  return {
    op: found.what === 'body' ? 'setBody' : 'setJoint',
    id: selection[0],
    changes: { properties: next },
  }
}
