import { describe, expect, it } from 'vitest'
import { hashForScene, resolveRoute, sceneIdFromHash } from '../src/app/router.js'

describe('gallery routes', () => {
  it('reads the scene id from #/<id>', () => {
    expect(sceneIdFromHash('#/pendulum')).toBe('pendulum')
    expect(sceneIdFromHash('#pendulum')).toBe('pendulum')
    expect(sceneIdFromHash('#/rope?x=1')).toBe('rope')
    expect(sceneIdFromHash('')).toBe(null)
    expect(sceneIdFromHash('#/')).toBe(null)
  })

  it('round-trips ids through the hash', () => {
    expect(sceneIdFromHash(hashForScene('box-stack'))).toBe('box-stack')
  })

  it('default route opens the first scene; an unknown id falls back and is reported', () => {
    const ids = ['pendulum', 'rope']
    expect(resolveRoute('', ids)).toEqual({ id: 'pendulum', unknown: null })
    expect(resolveRoute('#/rope', ids)).toEqual({ id: 'rope', unknown: null })
    expect(resolveRoute('#/nope', ids)).toEqual({ id: 'pendulum', unknown: 'nope' })
    expect(() => resolveRoute('', [])).toThrow(/empty/)
  })
})
