import { describe, expect, it } from 'vitest'
import { formatMetric } from '../src/app/hud.js'

describe('HUD number format', () => {
  it('4 significant digits, exponents at the extremes, symbols for NaN and infinities', () => {
    expect(formatMetric(Math.PI)).toBe('3.142')
    expect(formatMetric(-2.5e-7)).toBe('-2.500e-7')
    expect(formatMetric(123456)).toBe('1.235e+5')
    expect(formatMetric(0)).toBe('0')
    expect(formatMetric(Number.NaN)).toBe('—')
    expect(formatMetric(Number.POSITIVE_INFINITY)).toBe('∞')
    expect(formatMetric(true)).toBe('true')
  })
})
