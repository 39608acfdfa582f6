import { describe, expect, it, vi } from 'vitest'
import { main } from '../bin/sim.js'

describe('sim CLI', () => {
  it('prints metrics as JSON', async () => {
    const log = vi.spyOn(console, 'log').mockImplementation(() => {})
    const out = await main(['pendulum', '--seconds', '10', '--length', '3', '--theta0', '30', '--json'])
    log.mockRestore()
    expect(out.steps).toBe(600)
    expect(out.params.length).toBe(3)
    expect(typeof out.metrics.period).toBe('number')
  })

  it('an unknown scene lists the valid ones', async () => {
    await expect(main(['pendulm'])).rejects.toThrow(/unknown scene 'pendulm'; available scenes: .*pendulum/)
  })

  it('an unknown parameter lists the valid ones', async () => {
    await expect(main(['pendulum', '--lenght', '3'])).rejects.toThrow(
      /unknown parameter 'lenght' for scene 'pendulum'; parameters: length, theta0/,
    )
  })

  it('an out-of-range parameter is rejected with its bounds', async () => {
    await expect(main(['pendulum', '--theta0', '500'])).rejects.toThrow(
      "scene 'pendulum': parameter theta0 must be <= 179, got 500",
    )
  })
})
