/**
 * A scene ships only what it uses: the pendulum's chunk, and every chunk it imports statically
 * (read from Vite's build manifest), contain no collision code (src/collide/*, the SAT polygon
 * kernels) and no PixiJS. The source modules of each chunk come from the build output of the
 * global setup, so the check does not depend on minified names.
 */
import { readFileSync } from 'node:fs'
import { resolve } from 'node:path'
import { describe, expect, inject, it } from 'vitest'

const outDir = inject('outDir')
const chunks = inject('chunks')
/** @type {Record<string, { file: string, imports?: string[], isDynamicEntry?: boolean, isEntry?: boolean }>} */
const manifest = JSON.parse(readFileSync(resolve(outDir, '.vite/manifest.json'), 'utf8'))

/**
 * Files of a manifest entry and everything it imports statically.
 * @param {string} key
 * @returns {string[]}
 */
function staticClosure(key) {
  const seen = new Set()
  const files = []
  const stack = [key]
  while (stack.length > 0) {
    const k = /** @type {string} */ (stack.pop())
    if (seen.has(k)) continue
    seen.add(k)
    const m = manifest[k]
    if (!m) throw new Error(`manifest has no entry '${k}'`)
    files.push(m.file.replace(/^.*\//, ''))
    for (const i of m.imports ?? []) stack.push(i)
  }
  return files
}

/** @param {string} key @returns {string[]} source module ids in the chunk closure */
function modulesOf(key) {
  const out = []
  for (const f of staticClosure(key)) {
    const name = Object.keys(chunks).find((c) => c.endsWith(f))
    if (!name) throw new Error(`no build output for chunk ${f}`)
    out.push(...chunks[name])
  }
  return out
}

describe('build: scenes are their own chunks and ship only what they use', () => {
  it('the pendulum is a dynamic entry with its own chunk', () => {
    expect(manifest['scenes/pendulum.js']?.isDynamicEntry).toBe(true)
    const mods = modulesOf('scenes/pendulum.js')
    // positive control: the module list is real
    expect(mods).toContain('scenes/pendulum.js')
    expect(mods).toContain('systems/pendulum-motion.js')
  })

  it('the pendulum chunk and its static imports contain no SAT/polygon collision code and no PixiJS', () => {
    const mods = modulesOf('scenes/pendulum.js')
    expect(mods.filter((m) => m.startsWith('src/collide/'))).toEqual([])
    expect(mods.filter((m) => /systems\/(detect|solve)-/.test(m))).toEqual([])
    expect(mods.filter((m) => m.includes('node_modules/pixi.js'))).toEqual([])
    // and, as plain text, no collision kernel's name survives in the shipped code
    for (const f of staticClosure('scenes/pendulum.js')) {
      const code = readFileSync(resolve(outDir, 'assets', f), 'utf8')
      expect(code).not.toMatch(/collidePolygons|collidePolygonCircle|polygonSAT/)
    }
  })

  it('every registered scene has a chunk of its own', async () => {
    const { SCENES } = await import('../../scenes/index.js')
    const dynamic = Object.entries(manifest)
      .filter(([, v]) => v.isDynamicEntry)
      .map(([k]) => k)
    for (const s of SCENES) expect(dynamic, `scene ${s.id}`).toContain(s.file)
  })
})
