/**
 * Rewrite the README section between `<!-- bench:start -->` and `<!-- bench:end -->` with
 * bench/results/headline.md (written by bench/report.js). Without a README or without the markers
 * it prints a notice and changes nothing.
 *
 * Provenance: the README's figures must be reproducible from a commit, so it refuses (throws) when
 * the working tree has uncommitted changes now, or when any result file next to the headline was
 * measured on a dirty tree, in quick/tiny mode, or outside git. Each result file records its own
 * commit and dirty flag (bench/lib/harness.js machineInfo), and the headline names them per part.
 */
import { existsSync, readFileSync, writeFileSync } from 'node:fs'
import { dirname, join } from 'node:path'
import { pathToFileURL } from 'node:url'
import { RESULTS_DIR, ROOT, treeDirty } from './lib/harness.js'

const START = '<!-- bench:start -->'
const END = '<!-- bench:end -->'

/** The result files a headline is made of. */
const PARTS = ['throughput', 'work-precision', 'stability', 'skip', 'scaling']

/**
 * Why the results in `dir` (and the tree, unless `checkTree` is false) may not go into the README.
 * @param {string} dir
 * @param {{ checkTree?: boolean }} [o]
 * @returns {string[]} one sentence per problem; empty when the results are publishable
 */
export function provenanceProblems(dir, o = {}) {
  const problems = []
  if (o.checkTree !== false && treeDirty())
    problems.push('the working tree has uncommitted changes (commit them, then run npm run bench again)')
  for (const part of PARTS) {
    const p = join(dir, `${part}.json`)
    if (!existsSync(p)) continue
    const r = JSON.parse(readFileSync(p, 'utf8'))
    const m = r.machine ?? {}
    const at = `${part}.json (commit ${String(m.commit ?? 'unknown').slice(0, 7)})`
    if (!m.commit || m.commit === 'unknown') problems.push(`${at} was not measured in a git checkout`)
    if (m.dirty !== false) problems.push(`${at} was measured on a tree with uncommitted changes`)
    if (r.mode !== 'full') problems.push(`${at} is a ${r.mode ?? 'partial'} run, not a full one`)
  }
  return problems
}

/**
 * @param {{ readme?: string, headline?: string, requireClean?: boolean, log?: (line: string) => void }} [o]
 *   paths (defaults: README.md, bench/results/headline.md); requireClean (default true) applies the
 *   provenance rule; log receives the progress lines (default console.log; tests collect them)
 * @returns {boolean} whether the README was rewritten
 */
export function updateReadme(o = {}) {
  const readme = o.readme ?? join(ROOT, 'README.md')
  const headlinePath = o.headline ?? join(RESULTS_DIR, 'headline.md')
  const log = o.log ?? console.log
  if (!existsSync(headlinePath)) {
    log(`update-readme: ${headlinePath} not found; run npm run bench first`)
    return false
  }
  if (o.requireClean !== false) {
    const problems = provenanceProblems(dirname(headlinePath))
    if (problems.length)
      throw new Error(
        `update-readme: refusing to regenerate the README benchmark section: ${problems.join('; ')}`,
      )
  }
  if (!existsSync(readme)) {
    log(`update-readme: notice: ${readme} does not exist; add a README with ${START} … ${END} markers`)
    return false
  }
  const text = readFileSync(readme, 'utf8')
  const a = text.indexOf(START),
    b = text.indexOf(END)
  if (a < 0 || b < a) {
    log(`update-readme: notice: README.md has no ${START} … ${END} markers yet; section not written`)
    return false
  }
  const body = readFileSync(headlinePath, 'utf8').trim()
  const next = `${text.slice(0, a + START.length)}\n${body}\n${text.slice(b)}`
  if (next !== text) writeFileSync(readme, next)
  log('update-readme: README.md benchmark section rewritten')
  return true
}

if (import.meta.url === pathToFileURL(process.argv[1] ?? '').href) {
  try {
    updateReadme()
  } catch (err) {
    console.error(/** @type {Error} */ (err).message)
    process.exit(1)
  }
}
