// The house rules of docs/architecture.md as a test: the library never imports a scene or an
// application, no system imports another system, the headless core never loads PixiJS or the
// render entry point, and the pure kernels import nothing from the ECS.
import { readdirSync, readFileSync, statSync } from 'node:fs'
import { dirname, join, relative, resolve } from 'node:path'
import { fileURLToPath } from 'node:url'
import { describe, expect, it } from 'vitest'

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..')

/** @param {string} dir @returns {string[]} repo-relative .js paths under dir */
function jsFiles(dir) {
  /** @type {string[]} */
  const out = []
  for (const name of readdirSync(join(root, dir))) {
    const p = join(dir, name)
    if (statSync(join(root, p)).isDirectory()) out.push(...jsFiles(p))
    else if (name.endsWith('.js')) out.push(p)
  }
  return out
}

/**
 * Every module a file imports (static, dynamic and JSDoc type imports), as repo-relative paths
 * for relative specifiers and bare names for packages.
 * @param {string} file @returns {string[]}
 */
function importsOf(file) {
  const src = readFileSync(join(root, file), 'utf8')
  const specs = [...src.matchAll(/(?:from|import)\s*\(?\s*['"]([^'"]+)['"]/g)].map((m) => m[1])
  return specs.map((s) => (s.startsWith('.') ? relative(root, resolve(root, dirname(file), s)) : s))
}

const library = [...jsFiles('src'), ...jsFiles('systems'), ...jsFiles('components')].filter(
  (f) => !f.startsWith('src/app/'),
)
const core = library.filter((f) => !f.startsWith('src/render/'))

describe('layout rules', () => {
  it('finds the files it checks (positive control)', () => {
    expect(library).toContain('systems/detect-contacts.js')
    expect(library).toContain('src/render/render-bodies.js')
    expect(importsOf('systems/detect-contacts.js')).toContain('src/collision/events.js')
    expect(importsOf('src/app/main.js')).toContain('scenes/index.js')
  })

  it('the library never imports a scene, the gallery shell or the CLI', () => {
    const bad = library.flatMap((f) =>
      importsOf(f)
        .filter((i) => i.startsWith('scenes/') || i.startsWith('src/app/') || i.startsWith('bin/'))
        .map((i) => `${f} -> ${i}`),
    )
    expect(bad).toEqual([])
  })

  it('no system imports another system (systems/index.js is the registry)', () => {
    const bad = jsFiles('systems')
      .filter((f) => f !== 'systems/index.js')
      .flatMap((f) =>
        importsOf(f)
          .filter((i) => i.startsWith('systems/'))
          .map((i) => `${f} -> ${i}`),
      )
    expect(bad).toEqual([])
  })

  it('the headless core never loads PixiJS or the render entry point', () => {
    const bad = core.flatMap((f) =>
      importsOf(f)
        .filter((i) => i === 'pixi.js' || i.startsWith('pixi.js/') || i.startsWith('src/render/'))
        .map((i) => `${f} -> ${i}`),
    )
    expect(bad).toEqual([])
  })

  it('collision kernels and integrators are pure: no ECS, no world', () => {
    const pure = [...jsFiles('src/collide'), ...jsFiles('src/integrators'), ...jsFiles('src/math')]
    const bad = pure.flatMap((f) =>
      importsOf(f)
        .filter((i) => i === 'bitecs' || i.startsWith('components/') || i === 'src/world.js')
        .map((i) => `${f} -> ${i}`),
    )
    expect(bad).toEqual([])
  })

  it('scene-only systems live with their scene: every file in systems/ is exported by systems/index.js', async () => {
    const index = readFileSync(join(root, 'systems/index.js'), 'utf8')
    const missing = jsFiles('systems')
      .filter((f) => f !== 'systems/index.js')
      .filter((f) => !index.includes(`./${f.slice('systems/'.length)}`))
    expect(missing).toEqual([])
  })

  it('comments and code refer only to files inside the repository', () => {
    const everything = [...library, ...jsFiles('scenes'), ...jsFiles('bin'), ...jsFiles('src/app')]
    const bad = everything.filter((f) =>
      /\.\.\/shared|\/work\/shared|REFERENCE\.md|STYLE\.md|DESIGN\.md/.test(
        readFileSync(join(root, f), 'utf8'),
      ),
    )
    expect(bad).toEqual([])
  })
})
