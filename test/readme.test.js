import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs'
import { join } from 'node:path'
import { pathToFileURL } from 'node:url'
import { describe, expect, it, vi } from 'vitest'

const readme = readFileSync(new URL('../README.md', import.meta.url), 'utf8')

describe('README', () => {
  it('the "build your own game" example runs and does what it says', async () => {
    const block = readme.split('<!-- example:start -->')[1].split('<!-- example:end -->')[0]
    const code = block.replace(/^[\s\S]*?```js\n/, '').replace(/```[\s\S]*$/, '')
    expect(code.split('\n').length).toBeLessThan(30)
    // run it as a module inside the repo so that 'bitphys' resolves to this package
    const dir = mkdtempSync(join(new URL('.', import.meta.url).pathname, '.readme-'))
    const file = join(dir, 'example.mjs')
    writeFileSync(file, code)
    const log = vi.spyOn(console, 'log').mockImplementation(() => {})
    try {
      await import(pathToFileURL(file).href)
    } finally {
      rmSync(dir, { recursive: true, force: true })
    }
    const line = String(log.mock.calls[0]?.[0])
    log.mockRestore()
    const m = /crates hit: (\d+), knocked over: (\d+), ball at x = (-?[\d.]+) m/.exec(line)
    expect(m).not.toBeNull()
    const [, hits, knocked, ballX] = /** @type {RegExpExecArray} */ (m).map(Number)
    expect(hits).toBeGreaterThan(0)
    // The crates have fallen asleep by the time the ball (1.3 kg at 14 m/s against 1 kg crates)
    // arrives: they must still be knocked about like awake ones, not act as a wall. Before the
    // fix the sleeping stack was solved as immovable on the impact step: 1 hit, nothing moved,
    // and the ball bounced back to x = -9.8 m.
    expect(knocked).toBeGreaterThanOrEqual(3)
    expect(ballX).toBeGreaterThan(0)
  })

  it('names the two set-up commands that package.json provides', () => {
    expect(readme).toContain('npm ci && npm start')
    expect(readme).toContain('npm ci && npm test')
    const pkg = JSON.parse(readFileSync(new URL('../package.json', import.meta.url), 'utf8'))
    expect(pkg.scripts.start).toBeTruthy()
    // npm test is test/run-all.js, which runs every check: both Vitest suites among them
    expect(pkg.scripts.test).toBe('node test/run-all.js')
    const runAll = readFileSync(new URL('./run-all.js', import.meta.url), 'utf8')
    for (const script of ['typecheck', 'lint', 'test:unit', 'test:package', 'test:e2e'])
      expect(runAll).toContain(`'run', '${script}'`)
    expect(pkg.scripts['test:unit']).toBe('vitest run')
    expect(pkg.scripts['test:e2e']).toContain('vitest run --config vitest.e2e.config.js')
    const ci = readFileSync(new URL('../.ci/run', import.meta.url), 'utf8')
    // .ci/run installs (npm ci, beside Chromium's install) and then runs exactly npm test
    expect(ci).toMatch(/^npm ci\b[^\n]*&\n[\s\S]*wait "\$npm_ci"[\s\S]*^npm test$/m)
  })
})

/**
 * Run a marked README example (<!-- example:NAME:start --> … <!-- example:NAME:end -->) as a
 * module inside the repo, so that 'bitphys' resolves to this package; returns what it logged.
 * @param {string} name
 */
async function runExample(name) {
  const start = `<!-- example:${name}:start -->`
  const end = `<!-- example:${name}:end -->`
  expect(readme).toContain(start)
  const block = readme.split(start)[1].split(end)[0]
  const code = block.replace(/^[\s\S]*?```js\n/, '').replace(/```[\s\S]*$/, '')
  expect(code.split('\n').length).toBeLessThan(36)
  const dir = mkdtempSync(join(new URL('.', import.meta.url).pathname, '.readme-'))
  const file = join(dir, `${name}.mjs`)
  writeFileSync(file, code)
  const log = vi.spyOn(console, 'log').mockImplementation(() => {})
  try {
    await import(pathToFileURL(file).href)
  } finally {
    rmSync(dir, { recursive: true, force: true })
  }
  const line = String(log.mock.calls[0]?.[0])
  log.mockRestore()
  return line
}

describe('README: the "Build your own game" examples of queries, body control and contact hooks', () => {
  it('every marked example has a test here', () => {
    const names = [...readme.matchAll(/<!-- example:([\w-]+):start -->/g)].map((m) => m[1])
    expect(names.sort()).toEqual([
      'break',
      'chain',
      'character',
      'compound',
      'control',
      'conveyor',
      'distance',
      'document',
      'explode',
      'hooks',
      'motor',
      'pointer',
      'prismatic',
      'queries',
      'revolute',
      'rope',
      'wheel',
      'worker',
    ])
  })

  it('worker: the worker refuses a bad spawn with the library message, events arrive, restore goes back', async () => {
    const line = await runExample('worker')
    const m = /refused: (.*); (\d+) contacts began; ray hit (\d+); ball y (-?[\d.]+) → (-?[\d.]+) m/.exec(
      line,
    )
    expect(m, line).not.toBeNull()
    const [, refused, began, hit, back, later] = /** @type {RegExpExecArray} */ (m)
    const { createPhysicsWorld, spawnBox } = await import('../src/index.js')
    expect(() => spawnBox(createPhysicsWorld(), { x: 0, y: 0, width: -1, height: 1 })).toThrow(refused)
    expect(Number(began)).toBeGreaterThan(0)
    expect(Number(hit)).toBeGreaterThan(0)
    // after the restore the ball is where it was spawned (y = -30), before its 30 steps' fall
    expect(Number(back)).toBe(-30)
    expect(Number(later)).toBeGreaterThan(-30)
  })

  it('character: walks at maxSpeed, climbs the 25 cm step, jumps v0²/2g = 2 m (within 1%), lands', async () => {
    const line = await runExample('character')
    const m =
      /walked at (-?[\d.]+) m\/s, up the step to y = (-?[\d.]+) m, jumped (-?[\d.]+) m, grounded again: (\w+)/.exec(
        line,
      )
    expect(m, line).not.toBeNull()
    const [, speed, standY, apex, grounded] = /** @type {RegExpExecArray} */ (m)
    expect(Number(speed)).toBeCloseTo(5, 6)
    // on the step: its top at y = −0.25, the box's centre 0.8 m above (within the contact slop)
    expect(Math.abs(Number(standY) - (-0.25 - 0.8))).toBeLessThan(0.006)
    expect(Math.abs(Number(apex) - 2) / 2).toBeLessThan(0.01)
    expect(grounded).toBe('true')
  })

  it('chain: the box slides across the vertices at its speed, the wheel rolls, the back side lets a ray through', async () => {
    const line = await runExample('chain')
    const m =
      /box at (-?[\d.]+) m\/s after (-?[\d.]+) m, \|v_y\| below 1 mm\/s; wheel rolling at v \/ \(ω·r\) = (-?[\d.]+); ray from below: (\w+), from above: (the ground|none)/.exec(
        line,
      )
    expect(m, line).not.toBeNull()
    const [, speed, dist, ratio, below, above] = /** @type {RegExpExecArray} */ (m)
    expect(Number(speed)).toBeCloseTo(6, 3) // frictionless: 6 m/s kept over 2 s, 60 vertices
    expect(Number(dist)).toBeCloseTo(12, 1)
    expect(Math.abs(Number(ratio) - 1)).toBeLessThan(0.01)
    expect(below).toBe('none')
    expect(above).toBe('the ground')
  })

  it('queries: the ray meets the crate face, the pointer picks it, a dropped box lands on the ground', async () => {
    const line = await runExample('queries')
    const m =
      /ray: (\w+) at x = (-?[\d.]+) m, normal x (-?[\d.]+); picked: (\w+); box lands at y = (-?[\d.]+) m; coins in reach: (\d+)/.exec(
        line,
      )
    expect(m, line).not.toBeNull()
    const [, what, x, nx, picked, landY, coins] = /** @type {RegExpExecArray} */ (m)
    expect(what).toBe('crate')
    expect(Number(x)).toBeCloseTo(2.5, 2) // the crate (1 m, centred at x = 3) settles in place
    expect(Number(nx)).toBeCloseTo(-1, 2)
    expect(picked).toBe('crate')
    // a 1 m box on a ground whose top is y = 0 has its centre at y = −0.5
    expect(Number(landY)).toBeCloseTo(-0.5, 2)
    expect(Number(coins)).toBe(1)
  })

  it('body control: walks at the set speed without tipping, the lift reaches its targets, respawn, the lift falls', async () => {
    const line = await runExample('control')
    const m =
      /walked to x = (-?[\d.]+) m upright \(angle (-?[\d.e-]+)\), respawned at x = (-?[\d.]+) m; lift fell from y = (-?[\d.]+) m to y = (-?[\d.]+) m/.exec(
        line,
      )
    expect(m, line).not.toBeNull()
    const [, walked, angle, respawned, top, fell] = /** @type {RegExpExecArray} */ (m).map(Number)
    expect(walked).toBeCloseTo(3 * 2, 2) // 3 m/s for 2 s on a frictionless foot
    expect(angle).toBe(0)
    expect(respawned).toBe(-5)
    expect(top).toBeCloseTo(-0.25 - 0.02 * 120, 9)
    expect(fell).toBeCloseTo(-0.25, 1) // resting on the ground (top at 0), 0.5 m thick
  })

  it('compound bodies: the hammer weighs its parts, lands on its heavy head; the ray names the L and its part; the L rests', async () => {
    const line = await runExample('compound')
    const m =
      /hammer ([\d.]+) kg, centre of mass ([\d.]+) m from the handle's middle; landed on its (\w+); ray hit (.+?), part (\d+) of (\d+), at x = (-?[\d.]+) m; L at y = (-?[\d.]+) m/.exec(
        line,
      )
    expect(m, line).not.toBeNull()
    const [, mass, com, landed, what, part, parts, x, y] = /** @type {RegExpExecArray} */ (m)
    // handle 2 × 0.15 m at 1 kg/m² (0.3 kg), head 0.3 × 0.6 m at 8 kg/m² (1.44 kg) 1 m along it
    expect(Number(mass)).toBeCloseTo(0.3 + 1.44, 9)
    expect(Number(com)).toBeCloseTo(1.44 / 1.74, 2)
    expect(landed).toBe('head') // tilted 0.3 rad clockwise: the head end is lower
    expect(what).toBe('the L')
    expect(Number(parts)).toBeGreaterThanOrEqual(2)
    expect(Number(part)).toBeGreaterThanOrEqual(1)
    // the L (origin x = 3) reaches x = 6 along its foot; its centre of mass is 0.1 m above the
    // foot's middle line: resting on the ground top (y = 0) it sits at y = −1.1
    expect(Number(x)).toBeCloseTo(6, 2)
    expect(Number(y)).toBeCloseTo(-1.1, 2)
  })

  it('contact hooks: the hard hit breaks the crate (m (1 + e) v > its strength), the ball lands on the one-way platform', async () => {
    const line = await runExample('hooks')
    const m =
      /^(crate broken by a ([\d.]+) N·s hit|crate intact); ball rests on the platform at y = (-?[\d.]+) m/.exec(
        line,
      )
    expect(m, line).not.toBeNull()
    const [, , impulse, y] = /** @type {RegExpExecArray} */ (m)
    // a 0.3 m disc at 8 kg/m² (2.26 kg) at 12 m/s into a static crate, e = 0: 27.1 N·s > 10
    expect(Number(impulse)).toBeCloseTo(Math.PI * 0.09 * 8 * 12, 0)
    // through the platform on the way up, then on its top (y = −2.25) with its 0.2 m radius
    expect(Number(y)).toBeCloseTo(-2.25 - 0.2, 1)
  })

  it('conveyor: the crate reaches the belt speed in v/(μ·g) = 0.41 s, rides at it, and follows the reversed belt', async () => {
    const line = await runExample('conveyor')
    const m =
      /crate up to belt speed in ([\d.]+) s, rides at (-?[\d.]+) m\/s; reversed: (-?[\d.]+) m\/s/.exec(line)
    expect(m, line).not.toBeNull()
    const [, t, riding, reversed] = /** @type {RegExpExecArray} */ (m).map(Number)
    expect(Math.abs(t - 2 / (0.5 * 9.81))).toBeLessThan(2 / 60)
    expect(Math.abs(riding - 2)).toBeLessThan(1e-3)
    expect(Math.abs(reversed + 1)).toBeLessThan(1e-3)
  })

  it('explode: 4 N·s/m on 1 m crates of 1 kg: 4 m/s within the radius, 4·(5 − d)/3 beyond', async () => {
    const line = await runExample('explode')
    const m = /crate over the bomb: ([\d.]+) m\/s up; then ([\d.]+), ([\d.]+), ([\d.]+) m\/s/.exec(line)
    expect(m, line).not.toBeNull()
    const [, over, next, third, last] = /** @type {RegExpExecArray} */ (m).map(Number)
    // the bomb inside the first crate's bottom face: pushed from its centre, up; the others' near
    // faces at d = 1, 2.5 and 4 m
    expect(over).toBeCloseTo(4, 1)
    expect(next).toBeCloseTo(4, 1)
    expect(third).toBeCloseTo((4 * (5 - 2.5)) / 3, 1)
    expect(last).toBeCloseTo((4 * (5 - 4)) / 3, 1)
  })

  it('revolute: the flipper flips up to its lower limit and rests there, its motor at its torque limit', async () => {
    const line = await runExample('revolute')
    const m = /flipper at (-?[\d.]+)° \(its limit −28.6°\), motor torque (-?[\d.]+) N·m/.exec(line)
    expect(m, line).not.toBeNull()
    const [, deg, torque] = /** @type {RegExpExecArray} */ (m).map(Number)
    expect(Math.abs(deg - (-0.5 * 180) / Math.PI)).toBeLessThan(1)
    expect(torque).toBeCloseTo(-200, 3)
  })

  it('prismatic: the lift rises at its motor speed on m·g of force and stops on its limit', async () => {
    const line = await runExample('prismatic')
    const m = /rose at ([\d.]+) m\/s on ([\d.]+) N \(m·g = 588.6\), stopped ([\d.]+) m up/.exec(line)
    expect(m, line).not.toBeNull()
    const [, v, force, up] = /** @type {RegExpExecArray} */ (m).map(Number)
    expect(v).toBeCloseTo(0.5, 3)
    expect(force / (60 * 9.81)).toBeCloseTo(1, 3)
    expect(Math.abs(up - 2)).toBeLessThan(0.005)
  })

  it('wheel: the car drives at motorSpeed × r, its suspension sagging about M·g/(2k)', async () => {
    const line = await runExample('wheel')
    const m = /car at ([\d.]+) m\/s \(12 rad\/s × 0.4 m = 4.8\), suspension sag ([\d.]+) mm/.exec(line)
    expect(m, line).not.toBeNull()
    const [, v, sag] = /** @type {RegExpExecArray} */ (m).map(Number)
    expect(Math.abs(v / 4.8 - 1)).toBeLessThan(0.01)
    // at rest M·g/(2k) = 97.3 mm, k = m_u·(2π·4)², m_u = 1/(1/20 + 1/2 + 0.8²/I), I = 20·(2.2² + 0.4²)/12;
    // driven, the motors' reaction on the chassis shifts the load a little
    const I = (20 * (2.2 ** 2 + 0.4 ** 2)) / 12
    const k = (1 / (1 / 20 + 1 / 2 + 0.64 / I)) * (2 * Math.PI * 4) ** 2
    expect(Math.abs(sag / ((1000 * 20 * 9.81) / (2 * k)) - 1)).toBeLessThan(0.05)
  })

  it('distance, rope and weld: the spring turns at half its period, the rope never passes its length, the weld holds', async () => {
    const line = await runExample('distance')
    const m =
      /spring turned back at t = ([\d.]+) s \(1\/\(2·2 Hz\) = 0.250\), rope stretched to ([\d.]+) m \(of 1\), weld moved ([\d.]+) mm/.exec(
        line,
      )
    expect(m, line).not.toBeNull()
    const [, turned, farthest, moved] = /** @type {RegExpExecArray} */ (m).map(Number)
    // the half period within 1 % (the soft step's spring at ζ = 0 keeps its period, docs/physics.md)
    expect(Math.abs(turned / 0.25 - 1)).toBeLessThan(0.01)
    expect(farthest).toBeLessThan(1.01)
    expect(farthest).toBeGreaterThan(0.99) // it did go taut
    expect(moved).toBeLessThan(5)
  })

  it('pointer: dragged for 2 s, the crate sits at the pointer; released, its joint is gone', async () => {
    const line = await runExample('pointer')
    const m = /crate ([\d.]+) mm from the pointer after 2 s; joints left: (\d+)/.exec(line)
    expect(m, line).not.toBeNull()
    const [, mm, left] = /** @type {RegExpExecArray} */ (m).map(Number)
    // 5 Hz, ζ 0.7: the error decays as e^(−ζωt), about e^(−44) of the 3.6 m start after 2 s
    expect(mm).toBeLessThan(1)
    expect(left).toBe(0)
  })

  it('document: the level built by edits plays (the ball rolls down the ramp); undo works; a refused value names the item', async () => {
    const line = await runExample('document')
    const m = /ball rolled from x = -4 to (-?[\d.]+) m; refused: (.*)$/.exec(line)
    expect(m, line).not.toBeNull()
    expect(Number(/** @type {RegExpExecArray} */ (m)[1])).toBeGreaterThan(-2)
    expect(/** @type {RegExpExecArray} */ (m)[2]).toMatch(
      /createHistory: bodies\[1\] \(ball\): spawnCircle: radius must be > 0/,
    )
  })

  it('motor joint: the crate slides v²/(2μg) within 1 %, the cursor lags its target by the closed form within 1 %', async () => {
    const line = await runExample('motor')
    const m = /crate slid ([\d.]+) m \(v²\/2μg = ([\d.]+) m\), cursor ([\d.]+) mm behind its target/.exec(
      line,
    )
    expect(m, line).not.toBeNull()
    const [, slid, want, mm] = /** @type {RegExpExecArray} */ (m).map(Number)
    expect(want).toBeCloseTo(16 / 9.81, 3)
    expect(Math.abs(slid / want - 1)).toBeLessThan(0.01)
    // R·q·2 sin(Ωdt/2)/|1 − q·e^(−iΩdt)|, q = 0.7⁴ (docs/physics.md, "Motor joint"): 5.27 mm
    const q = 0.7 ** 4,
      th = 1 / 60
    const lag = (1000 * q * 2 * Math.sin(th / 2)) / Math.hypot(1 - q * Math.cos(th), q * Math.sin(th))
    expect(Math.abs(mm / lag - 1)).toBeLessThan(0.01)
  })

  it('breakable joint: the chain past its 50 N breaks on the first step of the 58.9 N load and is gone', async () => {
    const line = await runExample('break')
    const m = /the chain broke at ([\d.]+) N in step (\d+) after the grab; alive: (true|false)/.exec(line)
    expect(m, line).not.toBeNull()
    const [, force, stepNo] = /** @type {RegExpExecArray} */ (m).map(Number)
    expect(force).toBeGreaterThan(50)
    expect(stepNo).toBe(1)
    expect(/** @type {RegExpExecArray} */ (m)[3]).toBe('false')
  })

  it('rope: the hook carries the crate and the rope, (M + m_rope)·g, and the rope stretches under 1% of its 3 m', async () => {
    const line = await runExample('rope')
    const m = /hook carries (-?[\d.]+) N for a weight of ([\d.]+) N; stretch (-?[\d.]+) mm/.exec(line)
    expect(m, line).not.toBeNull()
    const [, up, weight, mm] = /** @type {RegExpExecArray} */ (m).map(Number)
    expect(up / weight).toBeCloseTo(1, 3)
    expect(Math.abs(mm)).toBeLessThan(30)
  })
})
