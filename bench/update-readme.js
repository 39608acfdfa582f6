/**
 * Rewrite the README section between `<!-- bench:start -->` and `<!-- bench:end -->` with
 * bench/results/headline.md (written by bench/report.js). Without a README or without the markers
 * it prints a notice and changes nothing.
 */
import { existsSync, readFileSync, writeFileSync } from 'node:fs'
import { join } from 'node:path'
import { pathToFileURL } from 'node:url'
import { RESULTS_DIR, ROOT } from './lib/harness.js'

const START = '<!-- bench:start -->'
const END = '<!-- bench:end -->'

/**
 * @param {{ readme?: string, headline?: string }} [o] paths (defaults: README.md, bench/results/headline.md)
 * @returns {boolean} whether the README was rewritten
 */
export function updateReadme(o = {}) {
  const readme = o.readme ?? join(ROOT, 'README.md')
  const headlinePath = o.headline ?? join(RESULTS_DIR, 'headline.md')
  if (!existsSync(headlinePath)) {
    console.log(`update-readme: ${headlinePath} not found; run npm run bench first`)
    return false
  }
  if (!existsSync(readme)) {
    console.log(
      `update-readme: notice: ${readme} does not exist; add a README with ${START} … ${END} markers`,
    )
    return false
  }
  const text = readFileSync(readme, 'utf8')
  const a = text.indexOf(START),
    b = text.indexOf(END)
  if (a < 0 || b < a) {
    console.log(`update-readme: notice: README.md has no ${START} … ${END} markers yet; section not written`)
    return false
  }
  const body = readFileSync(headlinePath, 'utf8').trim()
  const next = `${text.slice(0, a + START.length)}\n${body}\n${text.slice(b)}`
  if (next !== text) writeFileSync(readme, next)
  console.log('update-readme: README.md benchmark section rewritten')
  return true
}

if (import.meta.url === pathToFileURL(process.argv[1] ?? '').href) updateReadme()
