import { describe, expect, it } from 'vitest'
import { cleanParam, paramsFromHash, stepDecimals } from '../src/app/params.js'
import { runsInWorker, workerFlags } from '../src/app/worker-mode.js'

describe('panel parameter values', () => {
  it('counts the decimals of a step', () => {
    expect(stepDecimals(0.1)).toBe(1)
    expect(stepDecimals(0.25)).toBe(2)
    expect(stepDecimals(5)).toBe(0)
    expect(stepDecimals(1e-7)).toBe(7)
    expect(stepDecimals(2.5e-7)).toBe(8)
    expect(stepDecimals(0)).toBe(0)
  })

  it("gives the scene the decimal the panel shows, inside the parameter's range", () => {
    // the value tweakpane 4.0.5 reported in the browser for 3.5 typed into a step-0.1 field
    expect(cleanParam(3.5000000000000004, { value: 2, step: 0.1 })).toBe(3.5)
    expect(cleanParam(3 * 0.1, { value: 2, step: 0.1 })).toBe(0.3)
    expect(cleanParam(2.6, { value: 1, integer: true })).toBe(3)
    expect(cleanParam(9, { value: 1, min: 0, max: 5 })).toBe(5)
    expect(cleanParam(-1, { value: 1, min: 0, max: 5 })).toBe(0)
    expect(cleanParam(0.123456, { value: 1 })).toBe(0.123456)
    expect(cleanParam('rk4', { value: 'verlet', options: ['verlet', 'rk4'] })).toBe('rk4')
    expect(cleanParam(true, { value: false })).toBe(true)
  })
})

describe('the hash query (#/rain?count=4000&worker=1)', () => {
  const specs = {
    count: { value: 1000, min: 1 },
    seed: { value: 1 },
    mode: { value: 'a', options: ['a', 'b'] },
  }
  it("takes the scene's own parameters, numbers as numbers, and nothing else", () => {
    expect(paramsFromHash('#/rain?count=4000&worker=1&mode=b', specs)).toEqual({ count: 4000, mode: 'b' })
    expect(paramsFromHash('#/rain', specs)).toEqual({})
    // a value that is no number is passed on as given: the scene's loader refuses it, naming it
    expect(paramsFromHash('#/rain?count=lots', specs)).toEqual({ count: 'lots' })
    expect(paramsFromHash('#/rain?constructor=1&__proto__=2', specs)).toEqual({})
  })
  it('reads the Worker mode flags, and which scenes run in a worker', () => {
    expect(workerFlags('#/rain?worker=1')).toEqual({ worker: true, shared: true })
    expect(workerFlags('#/rain?worker=1&shared=0')).toEqual({ worker: true, shared: false })
    expect(workerFlags('#/rain')).toEqual({ worker: false, shared: true })
    expect(['rain', 'pyramid', 'platformer', 'slingshot'].every(runsInWorker)).toBe(true)
    expect(runsInWorker('maze')).toBe(false)
    expect(runsInWorker('constructor')).toBe(false)
  })
})
