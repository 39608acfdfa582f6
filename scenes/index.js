/**
 * The scene registry. Each entry loads its scene with a dynamic import(), so Vite gives every
 * scene its own chunk and the gallery fetches only the one being opened.
 * @type {readonly {id: string, title: string, load: () => Promise<{default: import('../src/scene.js').Scene}>}[]}
 */
export const SCENES = Object.freeze([
  { id: 'pendulum', title: 'Simple pendulum', load: () => import('./pendulum.js') },
  {
    id: 'pendulum-rigid',
    title: 'Pendulum: angle space vs rigid body',
    load: () => import('./pendulum-rigid/index.js'),
  },
  { id: 'pyramid', title: 'Box pyramid', load: () => import('./pyramid.js') },
  { id: 'rain', title: 'Circle rain', load: () => import('./rain.js') },
  { id: 'newtons-cradle', title: "Newton's cradle", load: () => import('./newtons-cradle.js') },
  { id: 'collisions', title: 'Collision types', load: () => import('./collisions/index.js') },
  { id: 'circles', title: 'Bouncing balls', load: () => import('./circles.js') },
  { id: 'rope', title: 'Spring rope', load: () => import('./rope/index.js') },
  { id: 'maze', title: 'Tilting maze', load: () => import('./maze/index.js') },
  { id: 'sat', title: 'SAT polygons', load: () => import('./sat.js') },
])

/** @returns {string[]} */
export function sceneIds() {
  return SCENES.map((s) => s.id)
}

/**
 * @param {string} id
 * @returns {Promise<import('../src/scene.js').Scene>}
 */
export async function getScene(id) {
  const entry = SCENES.find((s) => s.id === id)
  if (!entry) throw new Error(`unknown scene '${id}'; available scenes: ${sceneIds().join(', ')}`)
  return (await entry.load()).default
}
