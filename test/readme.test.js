import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs'
import { join } from 'node:path'
import { pathToFileURL } from 'node:url'
import { describe, expect, it, vi } from 'vitest'

const readme = readFileSync(new URL('../README.md', import.meta.url), 'utf8')

/**
 * Run the README's "build your own game" example as a module inside the repo (so 'bitphys'
 * resolves to this package), with `edit` applied to its code and an export of its world and ball
 * appended, so the test can read the physics, not just the printed line.
 * @param {(code: string) => string} [edit]
 * @returns {Promise<{ line: string, world: any, ball: number, ground: number }>}
 */
async function runExample(edit = (c) => c) {
  const block = readme.split('<!-- example:start -->')[1].split('<!-- example:end -->')[0]
  const code = block.replace(/^[\s\S]*?```js\n/, '').replace(/```[\s\S]*$/, '')
  expect(code.split('\n').length).toBeLessThan(30)
  const dir = mkdtempSync(join(new URL('.', import.meta.url).pathname, '.readme-'))
  const file = join(dir, 'example.mjs')
  writeFileSync(file, `${edit(code)}\nexport { world, ball, ground }\n`)
  const log = vi.spyOn(console, 'log').mockImplementation(() => {})
  try {
    const mod = await import(pathToFileURL(file).href)
    return { line: String(log.mock.calls[0]?.[0]), world: mod.world, ball: mod.ball, ground: mod.ground }
  } finally {
    log.mockRestore()
    rmSync(dir, { recursive: true, force: true })
  }
}

/**
 * The five crates of the example (every dynamic box: the ball is a circle), and how far the
 * farthest moved sideways from x = 8 m, where the example stacks them, or turned.
 * @param {any} world @param {number} ball
 */
function crates(world, ball) {
  const P = world.components.Position,
    A = world.components.Angle
  const ids = [...world.q.dynamic.dense].filter((e) => e !== ball)
  const finite = ids.every((e) => Number.isFinite(P.x[e]) && Number.isFinite(P.y[e]))
  return {
    count: ids.length,
    finite,
    maxShift: Math.max(...ids.map((e) => Math.abs(P.x[e] - 8))),
    maxTurn: Math.max(...ids.map((e) => Math.abs(A.value[e]))),
  }
}

describe('README', () => {
  it('the "build your own game" example runs, prints its line, and the ball reaches the crates', async () => {
    const { line, world, ball } = await runExample()
    const m = /crates hit: (\d+), ball at x = (-?[\d.]+) m/.exec(line)
    expect(m).not.toBeNull()
    expect(Number(/** @type {RegExpExecArray} */ (m)[1])).toBeGreaterThan(0)
    const c = crates(world, ball)
    expect(c.count).toBe(5)
    expect(c.finite).toBe(true)
    expect(Number.isFinite(world.components.Position.x[ball])).toBe(true)
  })

  // A 1.1 kg ball at 14 m/s into a stack of five 1 kg crates knocks it over: after the 5 s of the
  // example some crate has moved more than half a crate (0.5 m) from the stack's line, or turned
  // by more than 45°. ENGINE (issue 10 item 1): fails today. The crates fall asleep on the ground
  // before the ball arrives, and a sleeping body is not woken by the ball's contact, so the
  // stack stops the ball like a wall and nothing moves (the control below, with sleeping off,
  // knocks the stack over). Remove `.fails` when the engine fix lands. The test above checks
  // that the example runs and its state is finite, so this one cannot pass by crashing.
  it.fails('the ball knocks the stack of crates over (example as printed, sleeping on)', async () => {
    const { world, ball } = await runExample()
    const c = crates(world, ball)
    expect(c.maxShift > 0.5 || c.maxTurn > Math.PI / 4).toBe(true)
  })

  it('control: with sleeping off, the same throw knocks the stack over', async () => {
    const setup = 'createPhysicsWorld({ dt: 1 / 60, substeps: 4 })'
    const { world, ball } = await runExample((code) => {
      expect(code).toContain(setup)
      return code.replace(setup, 'createPhysicsWorld({ dt: 1 / 60, substeps: 4, enableSleep: false })')
    })
    const c = crates(world, ball)
    expect(c.finite).toBe(true)
    expect(c.maxShift > 0.5 || c.maxTurn > Math.PI / 4).toBe(true)
  })

  it('names the two set-up commands that package.json provides', () => {
    expect(readme).toContain('npm ci && npm start')
    expect(readme).toContain('npm ci && npm test')
    const pkg = JSON.parse(readFileSync(new URL('../package.json', import.meta.url), 'utf8'))
    expect(pkg.scripts.start).toBeTruthy()
    expect(pkg.scripts.test).toContain('vitest run')
    const ci = readFileSync(new URL('../.ci/run', import.meta.url), 'utf8')
    expect(ci).toMatch(/npm ci\s*\n\s*npm test/)
  })
})
