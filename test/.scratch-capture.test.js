import { it } from 'vitest'
import { SCENES } from '../scenes/index.js'
import { loadScene, documentFromWorld, sceneFromDocument, step } from '../src/index.js'
import { rigidBodySystems } from '../systems/index.js'
import { bodyFields, compareFields, jointFields } from './helpers/world-fields.js'
function cmp(a, capA, b) {
  const idsB = b.resources.document.ids
  const nameA = new Map([...capA.entities].map(([k, v]) => [v, k]))
  const nameB = new Map(Object.entries(idsB).map(([k, v]) => [v, k]))
  let worst = 0, wf = '', inexactBodies = {}, njInexact = 0
  for (const body of capA.doc.bodies) {
    const r = compareFields(bodyFields(a, capA.entities.get(body.id)), bodyFields(b, idsB[body.id]))
    if (r.inexact.length) { inexactBodies[body.shape] = (inexactBodies[body.shape] ?? 0) + 1 }
    if (r.worst > worst) { worst = r.worst; wf = body.shape + ' ' + r.worstField }
  }
  for (const j of capA.doc.joints) {
    const r = compareFields(jointFields(a, capA.entities.get(j.id), (e) => nameA.get(e)), jointFields(b, idsB[j.id], (e) => nameB.get(e)))
    if (r.inexact.length) { njInexact++; if (r.worst > worst) { worst = r.worst; wf = j.kind + ' ' + r.worstField } }
  }
  let dp = 0
  for (const body of capA.doc.bodies) { const ea = capA.entities.get(body.id), eb = idsB[body.id]; dp = Math.max(dp, Math.hypot(a.components.Position.x[ea] - b.components.Position.x[eb], a.components.Position.y[ea] - b.components.Position.y[eb])) }
  return `maxdp ${dp.toExponential(2)} worst ${worst.toExponential(2)} (${wf}) inexact bodies ${JSON.stringify(inexactBodies)} joints ${njInexact}`
}
it('scratch', async () => {
  for (const id of ['pyramid', 'rain', 'rope-crate', 'sat']) {
    const scene = (await SCENES.find((s) => s.id === id).load()).default
    const a = loadScene(scene)
    const cap = documentFromWorld(a)
    const b = loadScene(sceneFromDocument(cap.doc, { systems: rigidBodySystems }))
    console.log(id, 'at load:', cmp(a, cap, b), cap.skipped.length)
    for (let i = 0; i < 120; i++) { step(a); step(b) }
    console.log(id, 'after 120:', cmp(a, cap, b))
    const a2 = loadScene(scene)
    for (let i = 0; i < 60; i++) step(a2)
    const cap2 = documentFromWorld(a2)
    const b2 = loadScene(sceneFromDocument(cap2.doc, { systems: rigidBodySystems }))
    console.log(id, 'moving, at capture:', cmp(a2, cap2, b2))
    for (let i = 0; i < 60; i++) { step(a2); step(b2) }
    console.log(id, 'moving, after 60:', cmp(a2, cap2, b2))
  }
}, 300000)
