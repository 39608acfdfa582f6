import { mkdtempSync, rmSync, writeFileSync } from 'node:fs'
import { tmpdir } from 'node:os'
import { join } from 'node:path'
import { describe, expect, it } from 'vitest'
import { createDocument, createHistory, serializeDocument } from '../src/document.js'
import { fmt, main, SETTING_KINDS } from '../bin/sim.js'
import { DEFAULT_SETTINGS, resolveSettings } from '../src/settings.js'
import { getScene } from '../scenes/index.js'

/**
 * An Io that collects what the CLI prints; `tick` ms pass on every clock read (a fake clock:
 * no test here depends on real time).
 * @param {number} [tick]
 */
function io(tick = 0) {
  /** @type {string[]} */
  const out = []
  /** @type {string[]} */
  const err = []
  let t = 0
  return {
    out,
    err,
    io: {
      out: (/** @type {string} */ l) => out.push(l),
      err: (/** @type {string} */ l) => err.push(l),
      now: () => (t += tick),
    },
  }
}

describe('sim CLI', () => {
  it('runs a saved scene document (a ball rolls down a static ramp) and names a bad one', async () => {
    const h = createHistory(createDocument({ settings: { substeps: 4 } }))
    h.apply({
      op: 'addBody',
      body: { id: 'ramp', shape: 'box', type: 'static', x: 0, y: 2, width: 12, height: 0.5, angle: 0.3 },
    })
    h.apply({ op: 'addBody', body: { id: 'ball', name: 'ball', shape: 'circle', x: -4, y: -2, radius: 0.3 } })
    const dir = mkdtempSync(join(tmpdir(), 'bitphys-sim-'))
    try {
      const file = join(dir, 'level.json')
      writeFileSync(file, serializeDocument(h.doc))
      const out = await main([file, '--seconds', '3', '--json'], io().io)
      expect(out.scene).toBe('level')
      expect(out.metrics.bodies).toBe(2)
      expect(out.metrics['ball.x']).toBeGreaterThan(-3) // it rolled right, down the slope
      const bad = join(dir, 'bad.json')
      writeFileSync(bad, serializeDocument(h.doc).replace('"radius": 0.3', '"radius": -1'))
      await expect(main([bad], io().io)).rejects.toThrow(
        /parseDocument: bodies\[1\] \(ball\): spawnCircle: radius must be > 0/,
      )
    } finally {
      rmSync(dir, { recursive: true, force: true })
    }
  })

  it('prints metrics as JSON', async () => {
    const c = io()
    const out = await main(['pendulum', '--seconds', '10', '--length', '3', '--theta0', '30', '--json'], c.io)
    expect(out.steps).toBe(600)
    expect(out.params.length).toBe(3)
    expect(typeof out.metrics.period).toBe('number')
    expect(JSON.parse(c.out.join('\n')).steps).toBe(600)
  })

  it('an unknown scene lists the valid ones', async () => {
    await expect(main(['pendulm'], io().io)).rejects.toThrow(
      /unknown scene 'pendulm'; available scenes: .*pendulum/,
    )
  })

  it('an unknown parameter lists the valid ones', async () => {
    await expect(main(['pendulum', '--lenght', '3'], io().io)).rejects.toThrow(
      /unknown parameter 'lenght' for scene 'pendulum'; parameters: length, theta0/,
    )
  })

  it('an out-of-range parameter is rejected with its bounds', async () => {
    await expect(main(['pendulum', '--theta0', '500'], io().io)).rejects.toThrow(
      "scene 'pendulum': parameter theta0 must be <= 179, got 500",
    )
  })

  it('--help and -h list the scene parameters, the run options and every setting with its default', async () => {
    for (const flag of ['--help', '-h']) {
      const c = io()
      const r = await main(['pyramid', flag], c.io)
      const text = c.out.join('\n')
      expect(r).toEqual({ help: text })
      for (const o of ['--seconds', '--steps', '--json', '--help']) expect(text).toContain(o)
      const pyramid = await getScene('pyramid')
      for (const [name, p] of Object.entries(pyramid.params ?? {}))
        expect(text).toMatch(new RegExp(`--${name} .*default ${p.value}`))
      for (const key of Object.keys(DEFAULT_SETTINGS)) expect(text).toMatch(new RegExp(`--${key} .*default `))
      expect(text).toMatch(/--gravity .*default 0,9\.81/)
    }
    // without a scene: the scenes and the settings, no parameters
    const c = io()
    await main(['--help'], c.io)
    expect(c.out.join('\n')).toMatch(/scenes: .*pyramid/)
  })

  it('every choice --help lists for a setting is one resolveSettings accepts', () => {
    for (const [key, kind] of Object.entries(SETTING_KINDS)) {
      if (!kind.includes(' | ')) continue
      for (const v of kind.split(' | '))
        expect(() => resolveSettings({ [key]: v }), `${key} ${v}`).not.toThrow()
    }
  })

  it('--gravity x,y is used (moon gravity lengthens the period by sqrt(9.81 / 1.62)), a malformed one is an error', async () => {
    const earth = await main(['pendulum', '--seconds', '20', '--theta0', '10'], io().io)
    const moon = await main(['pendulum', '--seconds', '20', '--theta0', '10', '--gravity', '0,1.62'], io().io)
    const ratio = Number(moon.metrics.period) / Number(earth.metrics.period)
    expect(ratio).toBeCloseTo(Math.sqrt(9.81 / 1.62), 3)
    await expect(main(['pendulum', '--gravity', '9.81'], io().io)).rejects.toThrow(
      "sim: --gravity must be two numbers x,y in m/s² (+y down, e.g. 0,9.81), got '9.81'",
    )
    await expect(main(['pendulum', '--gravity', '0,down'], io().io)).rejects.toThrow(
      "sim: --gravity y must be a finite number, got 'down'",
    )
  })

  it('booleans accept only true and false; numbers must be numbers', async () => {
    for (const bad of ['yes', '1', 'TRUE', ''])
      await expect(main(['pyramid', '--enableSleep', bad, '--steps', '1'], io().io)).rejects.toThrow(
        `sim: --enableSleep must be true or false, got '${bad}'`,
      )
    const off = await main(['pyramid', '--enableSleep', 'false', '--steps', '1'], io().io)
    expect(off.params.base).toBe(20)
    await expect(main(['pyramid', '--dt', 'fast'], io().io)).rejects.toThrow(
      "sim: --dt must be a finite number, got 'fast'",
    )
    await expect(main(['pyramid', '--base', ''], io().io)).rejects.toThrow(
      "sim: --base must be a finite number, got ''",
    )
  })

  it('--seconds with --steps is an error, not an override', async () => {
    await expect(main(['pendulum', '--seconds', '1', '--steps', '5'], io().io)).rejects.toThrow(
      /give --seconds or --steps, not both/,
    )
  })

  it('--key=value works like --key value', async () => {
    const a = await main(['pendulum', '--steps=30', '--length=2.5', '--integrator=rk4'], io().io)
    const b = await main(['pendulum', '--steps', '30', '--length', '2.5', '--integrator', 'rk4'], io().io)
    expect(a.steps).toBe(30)
    expect(a.params.length).toBe(2.5)
    expect(a.metrics).toEqual(b.metrics)
  })

  it('a repeated flag is an error, in either form', async () => {
    await expect(main(['pendulum', '--length', '3', '--length=4'], io().io)).rejects.toThrow(
      "sim: --length is given twice ('3' and '4'); give it once",
    )
    await expect(main(['pendulum', '--json', '--json'], io().io)).rejects.toThrow(
      'sim: --json is given twice',
    )
  })

  it('a long run prints progress on stderr, a short one does not', async () => {
    const slow = io(1000) // the fake clock moves 1 s per read: 64 steps "take" a second
    await main(['pendulum', '--steps', '640'], slow.io)
    expect(slow.err.length).toBeGreaterThan(0)
    expect(slow.err[0]).toMatch(/^sim: pendulum: step \d+ of 640 \(\d+ %\), [\d.]+ s simulated, \d+ s wall$/)
    const quick = io(0)
    await main(['pendulum', '--steps', '640'], quick.io)
    expect(quick.err).toEqual([])
  })

  it('integer metrics print as integers, simTime without float noise', async () => {
    const c = io()
    const out = await main(['pyramid', '--seconds', '10', '--base', '5'], c.io)
    // 600 additions of 1/60 do not sum to exactly 10 in binary
    let t = 0
    for (let i = 0; i < 600; i++) t += 1 / 60
    expect(t).not.toBe(10)
    expect(out.simTime).toBe(10)
    expect(c.out[0]).toMatch(/600 steps × 4 substeps, 10 s simulated/)
    // the boxes of a 5-row pyramid, 5 + 4 + 3 + 2 + 1, printed as a count (not 15.00000000)
    expect(c.out.find((l) => /^\s+bodies\s/.test(l))).toMatch(/^\s+bodies\s+15$/)
    expect(fmt(12)).toBe('12')
    expect(fmt(0.1 + 0.2)).toBe('0.3')
    expect(fmt(2.5e-7)).toBe('2.500000e-7')
  })

  it("raises substeps to the scene's floor and says so: a stiff rope runs without NaN", async () => {
    const c = io()
    const out = await main(['rope', '--k', '1e7', '--seconds', '0.5', '--json'], c.io)
    expect(out.substepsRaised?.from).toBe(4)
    expect(out.substeps).toBeGreaterThan(4)
    expect(c.err.join('\n')).toMatch(/substeps raised from 4 to \d+/)
    for (const v of Object.values(out.metrics))
      if (typeof v === 'number') expect(Number.isFinite(v)).toBe(true)
  })
})
