/**
 * The scene registry. Each entry loads its scene with a dynamic import(), so Vite gives every
 * scene its own chunk and the gallery fetches only the one being opened.
 * `file` is the scene's source in the repository (the gallery's "view source").
 * @type {readonly {id: string, title: string, file: string, load: () => Promise<{default: import('../src/scene.js').Scene}>}[]}
 */
export const SCENES = Object.freeze([
  {
    id: 'pendulum',
    title: 'Simple pendulum',
    file: 'scenes/pendulum.js',
    load: () => import('./pendulum.js'),
  },
  {
    id: 'pendulum-rigid',
    title: 'Pendulum: angle space vs rigid body',
    file: 'scenes/pendulum-rigid/index.js',
    load: () => import('./pendulum-rigid/index.js'),
  },
  { id: 'pyramid', title: 'Box pyramid', file: 'scenes/pyramid.js', load: () => import('./pyramid.js') },
  { id: 'rain', title: 'Circle rain', file: 'scenes/rain.js', load: () => import('./rain.js') },
  {
    id: 'newtons-cradle',
    title: "Newton's cradle",
    file: 'scenes/newtons-cradle.js',
    load: () => import('./newtons-cradle.js'),
  },
  {
    id: 'collisions',
    title: 'Collision types',
    file: 'scenes/collisions/index.js',
    load: () => import('./collisions/index.js'),
  },
  { id: 'circles', title: 'Bouncing balls', file: 'scenes/circles.js', load: () => import('./circles.js') },
  { id: 'rope', title: 'Spring rope', file: 'scenes/rope/index.js', load: () => import('./rope/index.js') },
  {
    id: 'rope-crate',
    title: 'Rope and crate',
    file: 'scenes/rope/crate.js',
    load: () => import('./rope/crate.js'),
  },
  { id: 'maze', title: 'Tilting maze', file: 'scenes/maze/index.js', load: () => import('./maze/index.js') },
  { id: 'sat', title: 'SAT polygons', file: 'scenes/sat.js', load: () => import('./sat.js') },
  {
    id: 'platformer',
    title: 'Platformer',
    file: 'scenes/platformer/index.js',
    load: () => import('./platformer/index.js'),
  },
  {
    id: 'slingshot',
    title: 'Slingshot',
    file: 'scenes/slingshot/index.js',
    load: () => import('./slingshot/index.js'),
  },
  { id: 'car', title: 'Car on hills', file: 'scenes/car/index.js', load: () => import('./car/index.js') },
  {
    id: 'mechanisms',
    title: 'Mechanisms',
    file: 'scenes/mechanisms/index.js',
    load: () => import('./mechanisms/index.js'),
  },
  {
    id: 'ragdolls',
    title: 'Ragdolls on stairs',
    file: 'scenes/ragdolls/index.js',
    load: () => import('./ragdolls/index.js'),
  },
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
