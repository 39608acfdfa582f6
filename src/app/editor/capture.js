/**
 * The gallery's scene as a document for the editor: its world captured (documentFromWorld,
 * src/document-capture.js) and a note saying what the document leaves out: what a document cannot
 * hold (particles, springs, pendulum bobs, …) and the scene's own systems (a document plays with
 * the rigid-body pipeline only, so a scene with its own rules keeps its layout, not its game).
 */
import { documentFromWorld } from '../../document-capture.js'
import { rigidBodySystems } from '../../../systems/index.js'

/**
 * @param {import('../../world.js').PhysicsWorld} world @param {import('../../scene.js').Scene} scene
 * @returns {{ doc: import('../../document.js').SceneDocument, note: string }}
 */
export function captureScene(world, scene) {
  const { doc, skipped } = documentFromWorld(world)
  doc.properties.title = `${scene.title} (edited)`
  const core = new Set(rigidBodySystems.map((s) => s.name))
  const own = scene.systems.map((s) => s.name).filter((n) => !core.has(n))
  /** @type {string[]} */
  const notes = []
  if (own.length > 0)
    notes.push(
      `'${scene.id}' runs its own systems (${own.join(', ')}): the editor keeps its layout, and Play runs it with the rigid-body systems only`,
    )
  if (skipped.length > 0) {
    const reasons = [...new Set(skipped.map((s) => s.reason))]
    notes.push(
      `left out ${skipped.length} item${skipped.length === 1 ? '' : 's'} a document cannot hold (${reasons.join('; ')})`,
    )
  }
  return { doc, note: notes.join(' · ') }
}
