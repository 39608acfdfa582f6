/**
 * package.json's exports map against the repository: every bundled scene is exported under
 * bitphys/scenes/<id> at the file the registry loads, and every export's JavaScript exists with a
 * types condition beside it (the tarball itself is checked by npm run test:package).
 */
import { existsSync, readFileSync } from 'node:fs'
import { describe, expect, it } from 'vitest'
import { SCENES } from '../scenes/index.js'

const root = new URL('..', import.meta.url)
const pkg = JSON.parse(readFileSync(new URL('package.json', root), 'utf8'))

describe('package.json', () => {
  it('exports every bundled scene at the file the registry loads', () => {
    for (const s of SCENES) expect(pkg.exports[`./scenes/${s.id}`]?.default, s.id).toBe(`./${s.file}`)
  })

  it('every export path has its JavaScript in the repository and a types condition in dist/types', () => {
    for (const [path, t] of Object.entries(pkg.exports)) {
      if (typeof t === 'string') continue
      expect(existsSync(new URL(t.default, root)), path).toBe(true)
      expect(t.types, path).toBe(`./dist/types/${t.default.slice(2).replace(/\.js$/, '.d.ts')}`)
      expect(Object.keys(t)[0], `${path}: types must come first`).toBe('types')
    }
  })

  it('is publishable and lean: pixi.js an optional peer, no benchmark engine among its dependencies', () => {
    expect(pkg.private).toBeUndefined()
    expect(pkg.peerDependenciesMeta['pixi.js'].optional).toBe(true)
    const all = { ...pkg.dependencies, ...pkg.devDependencies }
    for (const peer of ['matter-js', 'planck', 'p2-es', '@dimforge/rapier2d-compat', 'tweakpane'])
      expect(Object.keys(pkg.dependencies)).not.toContain(peer)
    for (const peer of ['matter-js', 'planck', 'p2-es', '@dimforge/rapier2d-compat'])
      expect(all).not.toHaveProperty(peer)
    expect(existsSync(new URL('LICENSE', root))).toBe(true)
  })
})
