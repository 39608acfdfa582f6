import { describe, expect, it } from 'vitest'
import {
  copyManifold,
  createContactStore,
  MANIFOLD_FIELDS,
  POINT_FIELDS,
} from '../src/collision/contact-store.js'

describe('contact store', () => {
  it('the field lists name every array of the store, and copyManifold copies every one', () => {
    const s = createContactStore(4)
    const arrays = Object.entries(s).filter(([, v]) => ArrayBuffer.isView(v))
    expect([...MANIFOLD_FIELDS, ...POINT_FIELDS].sort()).toEqual(arrays.map(([k]) => k).sort())
    let v = 1
    for (const [, a] of arrays)
      for (let i = 0; i < /** @type {any} */ (a).length; i++) /** @type {any} */ (a)[i] = (v++ % 200) + 1
    const d = createContactStore(4)
    copyManifold(s, 1, d, 3)
    for (const k of MANIFOLD_FIELDS) expect([k, d[k][3]]).toEqual([k, s[k][1]])
    for (const k of POINT_FIELDS) expect([k, d[k][6], d[k][7]]).toEqual([k, s[k][2], s[k][3]])
  })
})
