/**
 * The gallery's groups of scenes, in the order the landing page and the sidebar show them (the
 * games and the richer scenes first; the registry's own order below is the prev/next order).
 * @type {readonly {id: string, title: string}[]}
 */
export const CATEGORIES = Object.freeze([
  { id: 'games', title: 'Games' },
  { id: 'machines', title: 'Joints and machines' },
  { id: 'stacking', title: 'Stacking and piles' },
  { id: 'collisions', title: 'Collisions' },
  { id: 'pendulums', title: 'Pendulums and springs' },
])

/**
 * @typedef {{id: string, title: string, category: string, description: string, file: string, load: () => Promise<{default: import('../src/scene.js').Scene}>}} SceneEntry
 */

/**
 * The scene registry. Each entry loads its scene with a dynamic import(), so Vite gives every
 * scene its own chunk and the gallery fetches only the one being opened.
 * `file` is the scene's source in the repository (the gallery's "view source").
 * `category` is one of CATEGORIES' ids (the gallery's headed groups); `description` repeats the
 * scene's own description (test/scene-registry.test.js keeps them equal), so the landing page can
 * show and search it without fetching the scene.
 * @type {readonly SceneEntry[]}
 */
export const SCENES = Object.freeze([
  {
    id: 'pendulum',
    title: 'Simple pendulum',
    category: 'pendulums',
    description:
      "θ'' = −(g/L)·sin θ integrated in angle space; the ghost is the exact elliptic solution (Jacobi sn).",
    file: 'scenes/pendulum.js',
    load: () => import('./pendulum.js'),
  },
  {
    id: 'pendulum-rigid',
    title: 'Pendulum: angle space vs rigid body',
    category: 'pendulums',
    description:
      'The angle-space pendulum, the exact solution (ghost) and a rigid body on a distance joint, side by side with their errors.',
    file: 'scenes/pendulum-rigid/index.js',
    load: () => import('./pendulum-rigid/index.js'),
  },
  {
    id: 'pyramid',
    title: 'Box pyramid',
    category: 'stacking',
    description: 'Stacking stress test: a pyramid of boxes resting exactly on each other.',
    file: 'scenes/pyramid.js',
    load: () => import('./pyramid.js'),
  },
  {
    id: 'rain',
    title: 'Circle rain',
    category: 'stacking',
    description: 'Throughput test: many circles falling into a box and piling up.',
    file: 'scenes/rain.js',
    load: () => import('./rain.js'),
  },
  {
    id: 'newtons-cradle',
    title: "Newton's cradle",
    category: 'pendulums',
    description: 'Five elastic balls on rods: momentum and energy pass down the line.',
    file: 'scenes/newtons-cradle.js',
    load: () => import('./newtons-cradle.js'),
  },
  {
    id: 'collisions',
    title: 'Collision types',
    category: 'collisions',
    description:
      'Elastic, inelastic and sticky collisions on frictionless tracks, with momentum and energy before/after; a ballistic pendulum below.',
    file: 'scenes/collisions/index.js',
    load: () => import('./collisions/index.js'),
  },
  {
    id: 'circles',
    title: 'Bouncing balls',
    category: 'collisions',
    description: 'Circle–circle elastic collisions inside the screen edges; mass proportional to area.',
    file: 'scenes/circles.js',
    load: () => import('./circles.js'),
  },
  {
    id: 'rope',
    title: 'Spring rope',
    category: 'pendulums',
    description:
      'Particles on springs with inner and air friction, gravity and a ground plane; the pointer holds one end.',
    file: 'scenes/rope/index.js',
    load: () => import('./rope/index.js'),
  },
  {
    id: 'rope-crate',
    title: 'Rope and crate',
    category: 'pendulums',
    description:
      'A crate hangs from a rope of rigid links pinned end to end; a ball lands on a rope bridge. The ropes collide with bodies and carry their weight.',
    file: 'scenes/rope/crate.js',
    load: () => import('./rope/crate.js'),
  },
  {
    id: 'maze',
    title: 'Tilting maze',
    category: 'games',
    description:
      'A ball on a tilting board: joystick or arrow keys tilt it, g·sin(angle) per axis; reach the green goal.',
    file: 'scenes/maze/index.js',
    load: () => import('./maze/index.js'),
  },
  {
    id: 'sat',
    title: 'SAT polygons',
    category: 'collisions',
    description:
      'Convex and decomposed concave polygons; the overlay shows the separating axes, projections and MTV.',
    file: 'scenes/sat.js',
    load: () => import('./sat.js'),
  },
  {
    id: 'platformer',
    title: 'Platformer',
    category: 'games',
    description:
      'A small game on the public API: walk and jump, ride the moving platform, jump up through the one-way ledge, collect the coins and reach the goal.',
    file: 'scenes/platformer/index.js',
    load: () => import('./platformer/index.js'),
  },
  {
    id: 'slingshot',
    title: 'Slingshot',
    category: 'games',
    description:
      'A game on the public API: drag the ball back and release to launch it at the tower; hard hits destroy the green targets.',
    file: 'scenes/slingshot/index.js',
    load: () => import('./slingshot/index.js'),
  },
  {
    id: 'car',
    title: 'Car on hills',
    category: 'machines',
    description:
      'A car on two wheel joints (suspension springs and wheel motors) over smooth chain terrain. Drive it over the bumps and the hill; if it rolls over, put it back.',
    file: 'scenes/car/index.js',
    load: () => import('./car/index.js'),
  },
  {
    id: 'mechanisms',
    title: 'Mechanisms',
    category: 'machines',
    description:
      'A crank and piston on revolute and prismatic joints, a conveyor belt, a one-way door on a limited hinge and a bridge of breakable joints that gives way under load.',
    file: 'scenes/mechanisms/index.js',
    load: () => import('./mechanisms/index.js'),
  },
  {
    id: 'ragdolls',
    title: 'Ragdolls on stairs',
    category: 'machines',
    description:
      'Ragdolls of capsules on revolute joints with limits and joint friction, pushed down a flight of stairs. No joint bends past its limit.',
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
