import { describe, expect, it } from 'vitest'
import { cleanParam, stepDecimals } from '../src/app/params.js'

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
