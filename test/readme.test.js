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
    expect(pkg.scripts.test).toContain('vitest run')
    const ci = readFileSync(new URL('../.ci/run', import.meta.url), 'utf8')
    expect(ci).toMatch(/npm ci\s*\n\s*npm test/)
  })
})
