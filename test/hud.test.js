import { describe, expect, it } from 'vitest'
import { formatMetric, formatMetrics } from '../src/app/hud.js'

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

  it('lines up metric names in a column', () => {
    expect(formatMetrics({ energy: 1.5, periodError: -2e-7 })).toBe(
      'energy       1.5\nperiodError  -2.000e-7',
    )
  })
})
