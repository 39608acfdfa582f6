/**
 * Engine-neutral scene descriptions: every adapter in bench/peers/ builds exactly these bodies and
 * joints, so bitphys and the peers step the same geometry. Units SI, +y down, gravity (0, 9.81):
 * engines that default to y-up take gravity as a plain vector, so the geometry is identical
 * (a mirror image of the y-up world, which changes nothing physical).
 *
 * Angles use the usual rotation matrix [[c, −s], [s, c]] in every engine, so a local anchor maps to
 * the world as p + R(θ)·local everywhere.
 */
import { createRng } from '../../src/math/random.js'

/**
 * @typedef {object} BodyDesc
 * @property {'box' | 'circle'} shape
 * @property {number} x
 * @property {number} y
 * @property {number} [angle]
 * @property {number} [w]          box width, m
 * @property {number} [h]          box height, m
 * @property {number} [r]          circle radius, m
 * @property {boolean} [isStatic]
 * @property {number} density      kg/m²
 * @property {number} friction
 * @property {number} restitution
 * @property {boolean} [noCollide] never collides with another noCollide body (joint grid, pendulums)
 */

/**
 * A joint between bodies a and b (indices into bodies; −1 = the world).
 * revolute: a and b share the world point (x, y). distance: rigid rod between world points
 * (ax, ay) on a and (bx, by) on b.
 * @typedef {{ type: 'revolute', a: number, b: number, x: number, y: number }
 *   | { type: 'distance', a: number, b: number, ax: number, ay: number, bx: number, by: number, length: number }} JointDesc
 */

/**
 * @typedef {object} SceneDesc
 * @property {string} name
 * @property {BodyDesc[]} bodies
 * @property {JointDesc[]} joints
 * @property {{x: number, y: number}} gravity
 * @property {(state: Float64Array, desc: SceneDesc) => Record<string, number>} quality
 *   state: 6 numbers per body (x, y, angle, vx, vy, ω), in bodies order
 */

export const GRAVITY = Object.freeze({ x: 0, y: 9.81 })

/**
 * The bitphys pyramid scene (scenes/pyramid.js) as data: a static ground box 2 m thick whose top is
 * y = 0, then `base` 1 m boxes in the bottom row, each row half a box in, exactly touching.
 * Quality: the largest drift of any box from its start (m) and how many fell below the ground top.
 * @param {number} base
 * @param {{ x0?: number, y0?: number }} [o] offset of the whole scene (far-from-origin test)
 * @returns {SceneDesc}
 */
export function pyramid(base, o = {}) {
  const x0 = o.x0 ?? 0,
    y0 = o.y0 ?? 0
  /** @type {BodyDesc[]} */
  const bodies = [
    {
      shape: 'box',
      x: x0,
      y: y0 + 1,
      w: Math.max(200, 2 * base + 20),
      h: 2,
      isStatic: true,
      density: 1,
      friction: 0.6,
      restitution: 0,
    },
  ]
  for (let row = 0; row < base; row++) {
    for (let i = 0; i < base - row; i++) {
      bodies.push({
        shape: 'box',
        x: x0 + i - (base - row - 1) / 2,
        y: y0 - 0.5 - row,
        w: 1,
        h: 1,
        density: 1,
        friction: 0.6,
        restitution: 0,
      })
    }
  }
  return {
    name: `pyramid${base}`,
    bodies,
    joints: [],
    gravity: GRAVITY,
    quality(state, desc) {
      let drift = 0
      let fallen = 0
      let nan = 0
      const b = desc.bodies
      for (let i = 1; i < b.length; i++) {
        const x = state[6 * i],
          y = state[6 * i + 1]
        if (!Number.isFinite(x) || !Number.isFinite(y)) {
          nan++
          continue
        }
        drift = Math.max(drift, Math.hypot(x - b[i].x, y - b[i].y))
        if (y > y0) fallen++
      }
      return { maxDrift: nan ? Number.POSITIVE_INFINITY : drift, fallen, nan }
    },
  }
}

/** Height of the rain and disc-pile boxes' inside: y ∈ [−160, 0]. */
const RAIN_H = 160

/**
 * The bitphys rain scene (scenes/rain.js) as data, same seeded radii and positions: `count`
 * circles of radius 0.2–0.4 m in rows above a 40 m wide, 160 m tall closed box (walls 2 m thick).
 * Quality: circles outside the box (must be 0) and non-finite states.
 * @param {number} count
 * @param {number} [seed]
 * @returns {SceneDesc}
 */
export function rain(count, seed = 1) {
  return discBox(`rain${count}`, count, 40, seed)
}

/**
 * A deep pile of discs that is still settling: rain's discs (radius 0.2–0.4 m, the same seeded
 * rows 0.9 m apart) in a box whose width grows with the count, count/100 m (at least 10 m), so
 * every size drops 91 rows from the same height (the top row 84 m up lands at about 4.1 s) onto a
 * pile about 34 m deep: the work per disc is the same at every size, and the scaling series
 * (bench/scaling.js) reads what grows faster than the world. discPile(4000) is rain(4000).
 * @param {number} count
 * @param {number} [seed]
 * @returns {SceneDesc}
 */
export function discPile(count, seed = 1) {
  return discBox(`discPile${count}`, count, Math.max(10, count / 100), seed)
}

/**
 * `count` circles in rows of floor(width / 0.9) above a closed box `width` m wide and 160 m
 * tall inside (walls 2 m thick). Quality: circles outside the box (must be 0), non-finite states
 * and the kinetic energy left (J).
 * @param {string} name @param {number} count @param {number} width @param {number} seed
 * @returns {SceneDesc}
 */
function discBox(name, count, width, seed) {
  const t = 2
  const wall = {
    shape: /** @type {const} */ ('box'),
    isStatic: true,
    density: 1,
    friction: 0.6,
    restitution: 0,
  }
  /** @type {BodyDesc[]} */
  const bodies = [
    { ...wall, x: width / 2, y: -RAIN_H - t / 2, w: width + 2 * t, h: t },
    { ...wall, x: width / 2, y: t / 2, w: width + 2 * t, h: t },
    { ...wall, x: -t / 2, y: -RAIN_H / 2, w: t, h: RAIN_H },
    { ...wall, x: width + t / 2, y: -RAIN_H / 2, w: t, h: RAIN_H },
  ]
  const rng = createRng(seed)
  const cols = Math.floor(width / 0.9)
  for (let i = 0; i < count; i++) {
    const r = rng.range(0.2, 0.4)
    const x = 0.45 + (i % cols) * 0.9 + rng.range(-0.04, 0.04)
    const y = -2 - Math.floor(i / cols) * 0.9
    bodies.push({ shape: 'circle', x, y, r, density: 1, friction: 0.4, restitution: 0.1 })
  }
  return {
    name,
    bodies,
    joints: [],
    gravity: GRAVITY,
    quality(state, desc) {
      let escaped = 0
      let nan = 0
      let ke = 0
      const b = desc.bodies
      for (let i = 4; i < b.length; i++) {
        const x = state[6 * i],
          y = state[6 * i + 1]
        if (!Number.isFinite(x) || !Number.isFinite(y)) {
          nan++
          continue
        }
        if (x < 0 || x > width || y > 0 || y < -RAIN_H) escaped++
        const r = b[i].r ?? 0
        const m = b[i].density * Math.PI * r * r
        ke += 0.5 * m * (state[6 * i + 3] ** 2 + state[6 * i + 4] ** 2)
      }
      return { escaped, nan, kineticEnergy: ke }
    },
  }
}

/**
 * Box2D v3's joint grid benchmark: n×n circles (r 0.4 m) 1 m apart, each pinned to its right and
 * lower neighbour by a revolute joint at the midpoint; the 7 middle bodies of the top row are
 * static; circles never collide with each other. Quality: joint stretch, the largest distance
 * between the two anchor points of any joint (m; 0 for a perfectly rigid joint).
 * @param {number} n
 * @returns {SceneDesc}
 */
export function jointGrid(n) {
  /** @type {BodyDesc[]} */
  const bodies = []
  /** @type {JointDesc[]} */
  const joints = []
  for (let k = 0; k < n; k++) {
    for (let i = 0; i < n; i++) {
      const isStatic = k >= n / 2 - 3 && k <= n / 2 + 3 && i === 0
      const idx = bodies.length
      bodies.push({
        shape: 'circle',
        x: k,
        y: i,
        r: 0.4,
        isStatic,
        density: 1,
        friction: 0.6,
        restitution: 0,
        noCollide: true,
      })
      if (i > 0) joints.push({ type: 'revolute', a: idx - 1, b: idx, x: k, y: i - 0.5 })
      if (k > 0) joints.push({ type: 'revolute', a: idx - n, b: idx, x: k - 0.5, y: i })
    }
  }
  return {
    name: `jointGrid${n}`,
    bodies,
    joints,
    gravity: GRAVITY,
    quality(state, desc) {
      let stretch = 0
      let nan = 0
      for (const j of desc.joints) {
        if (j.type !== 'revolute') continue
        const pa = anchorWorld(state, desc, j.a, j.x, j.y)
        const pb = anchorWorld(state, desc, j.b, j.x, j.y)
        const d = Math.hypot(pa[0] - pb[0], pa[1] - pb[1])
        if (!Number.isFinite(d)) nan++
        else stretch = Math.max(stretch, d)
      }
      return { maxStretch: nan ? Number.POSITIVE_INFINITY : stretch, nan }
    },
  }
}

/**
 * Where the anchor that started at world point (x, y) on body i is now.
 * @param {Float64Array} s @param {SceneDesc} desc @param {number} i @param {number} x @param {number} y
 * @returns {[number, number]}
 */
function anchorWorld(s, desc, i, x, y) {
  const b = desc.bodies[i]
  const lx = x - b.x,
    ly = y - b.y
  const a0 = b.angle ?? 0
  // local frame at spawn: rotate back by the spawn angle, then forward by the current angle
  const c0 = Math.cos(-a0),
    s0 = Math.sin(-a0)
  const ux = c0 * lx - s0 * ly,
    uy = s0 * lx + c0 * ly
  const c = Math.cos(s[6 * i + 2]),
    sn = Math.sin(s[6 * i + 2])
  return [s[6 * i] + c * ux - sn * uy, s[6 * i + 1] + sn * ux + c * uy]
}

/**
 * `count` independent rigid-body pendulums: a circle (r 0.1 m) on a rigid distance joint of length
 * L to a fixed world point, released from rest at θ0; pivots 5 m apart so they never meet (and
 * they are non-colliding anyway). Quality: relative energy change (mean and worst) — the energy
 * includes the spin of the circle, which a distance joint at its centre never changes.
 * @param {number} count
 * @param {{ L?: number, theta0Deg?: number, r?: number }} [o]
 * @returns {SceneDesc}
 */
export function pendulums(count, o = {}) {
  const L = o.L ?? 2
  const th = ((o.theta0Deg ?? 60) * Math.PI) / 180
  const r = o.r ?? 0.1
  /** @type {BodyDesc[]} */
  const bodies = []
  /** @type {JointDesc[]} */
  const joints = []
  for (let i = 0; i < count; i++) {
    const px = 5 * i
    const x = px + L * Math.sin(th),
      y = L * Math.cos(th)
    bodies.push({ shape: 'circle', x, y, r, density: 1, friction: 0, restitution: 0, noCollide: true })
    joints.push({ type: 'distance', a: -1, b: i, ax: px, ay: 0, bx: x, by: y, length: L })
  }
  return {
    name: `pendulums${count}`,
    bodies,
    joints,
    gravity: GRAVITY,
    quality(state, desc) {
      const g = desc.gravity.y
      let sum = 0
      let worst = 0
      let nan = 0
      for (let i = 0; i < desc.bodies.length; i++) {
        // per unit mass, from the pivot height (y = 0): ½v² − g·y (y down)
        const e0 = -g * desc.bodies[i].y
        const e = 0.5 * (state[6 * i + 3] ** 2 + state[6 * i + 4] ** 2) - g * state[6 * i + 1]
        const rel = (e - e0) / Math.abs(e0 - -g * L) // relative to the swing energy above the lowest point
        if (!Number.isFinite(rel)) nan++
        else {
          sum += rel
          if (Math.abs(rel) > Math.abs(worst)) worst = rel
        }
      }
      return { meanEnergyChange: sum / desc.bodies.length, worstEnergyChange: worst, nan }
    },
  }
}

/**
 * Two boxes stacked on the ground: a light w×w box under a box `ratio` times heavier (same size,
 * density scaled). Quality: drift of the top box (m) from where it started.
 * @param {number} ratio
 * @returns {SceneDesc}
 */
export function massRatioStack(ratio) {
  /** @type {BodyDesc[]} */
  const bodies = [
    { shape: 'box', x: 0, y: 1, w: 40, h: 2, isStatic: true, density: 1, friction: 0.6, restitution: 0 },
    { shape: 'box', x: 0, y: -0.5, w: 1, h: 1, density: 1, friction: 0.6, restitution: 0 },
    { shape: 'box', x: 0, y: -1.5, w: 1, h: 1, density: ratio, friction: 0.6, restitution: 0 },
  ]
  return {
    name: `stack1to${ratio}`,
    bodies,
    joints: [],
    gravity: GRAVITY,
    quality(state, desc) {
      let drift = 0
      for (let i = 1; i < 3; i++) {
        const d = Math.hypot(state[6 * i] - desc.bodies[i].x, state[6 * i + 1] - desc.bodies[i].y)
        drift = Math.max(drift, Number.isFinite(d) ? d : Number.POSITIVE_INFINITY)
      }
      return { maxDrift: drift, topY: state[6 * 2 + 1] }
    },
  }
}
