/**
 * Placeholder (replaced by the full capture).
 * @param {import('./world.js').PhysicsWorld} _world
 * @returns {{ doc: import('./document.js').SceneDocument, skipped: { entity: number, reason: string }[] }}
 */
export function documentFromWorld(_world) {
  return {
    doc: { format: 'bitphys-scene', version: 1, settings: {}, bodies: [], joints: [], properties: {} },
    skipped: [],
  }
}
