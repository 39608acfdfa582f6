import { defineScene } from '../../src/scene.js'
import { resourceState } from '../../src/snapshot-codec.js'
import { spawnCapsule, spawnCircle } from '../../src/body.js'
import { detectContacts } from '../../systems/detect-contacts.js'
import { integratePositions } from '../../systems/integrate-positions.js'
import { integrateVelocities } from '../../systems/integrate-velocities.js'
import { mazeRules } from './maze-rules.js'
import { solveContacts } from '../../systems/solve-contacts.js'
import { tiltGravity } from './tilt-gravity.js'
import { tiltJoystick } from './tilt-joystick.js'
import { sceneResources } from '../resources.js'

const DEG = Math.PI / 180
const W = 12,
  H = 8
const WALL_R = 0.1
const BALL_R = 0.3

/** Wall cores [x1, y1, x2, y2] of the classic level (the border is added to every level). */
const CLASSIC_WALLS = [
  [3, 0, 3, 5],
  [6, 3, 6, 8],
  [9, 0, 9, 5],
  [1.2, 3.4, 2.1, 3.4],
  [7.1, 6.4, 7.9, 6.4],
]
/** holes [x, y, r]; the last one is the goal */
const CLASSIC_HOLES = [
  [4.5, 4, 0.45],
  [7.5, 2.2, 0.45],
  [10.5, 3.6, 0.45],
  [10.5, 1.2, 0.45],
]
const BORDER = [
  [0, 0, W, 0],
  [W, 0, W, H],
  [W, H, 0, H],
  [0, H, 0, 0],
]

/**
 * The ball on a tilting surface, seen from above. A virtual joystick tilts the board:
 * pointer down registers the start, pointer movement becomes rotation (1 px → 1° × sensitivity;
 * horizontal movement about the vertical axis, vertical about the horizontal axis), arrow keys too,
 * up to ±maxTilt. The ball accelerates by g·sin(angle) per axis (5/7 of it when rolling).
 *
 * Walls are static capsules: their rounded ends are the wall caps. On a wall the contact
 * solver removes the velocity component into the wall (wall mode 'friction': e = 0, the ball
 * rolls along it) or reverses it scaled by e (mode 'restitution'); on a cap the normal runs from
 * the cap centre to the ball, so the ball is pushed out along the impact direction and its
 * velocity turns around the cap. The walls are frictionless in the tangent direction (a top view
 * has no normal force to make friction from). Restitution applies at any speed (threshold 0).
 *
 * Level: start top left, goal hole top right (win state with time), holes that send the ball back.
 */
export default defineScene({
  id: 'maze',
  // what setup() builds besides the bodies, kept by snapshots (restore puts it back)
  state: resourceState('maze', 'tilt', 'sceneBounds'),
  title: 'Tilting maze',
  description:
    'A ball on a tilting board: joystick or arrow keys tilt it, g·sin(angle) per axis; reach the green goal.',
  hint: 'Press anywhere and drag (1 px → 1° × sensitivity) or use the arrow keys. Avoid the holes.',
  systems: [
    tiltJoystick,
    tiltGravity,
    detectContacts,
    integrateVelocities,
    solveContacts,
    integratePositions,
    mazeRules,
  ],
  settings: { dt: 1 / 60, substeps: 4, gravity: { x: 0, y: 0 }, restitutionThreshold: 0, enableSleep: false },
  params: {
    level: { value: 'classic', options: ['classic', 'open'], label: 'level' },
    maxTilt: { value: 12, min: 1, max: 45, step: 1, label: 'maximum tilt (°)' },
    sensitivity: { value: 0.25, min: 0.01, max: 2, step: 0.01, label: 'joystick (° per px)' },
    keyRate: { value: 20, min: 1, max: 180, step: 1, label: 'arrow keys (°/s)' },
    rolling: { value: true, label: 'rolling ball (5/7·g·sin α)' },
    wallMode: { value: 'restitution', options: ['friction', 'restitution'], label: 'walls' },
    wallRestitution: { value: 0.5, min: 0, max: 1, step: 0.05, label: 'wall restitution e' },
    g: { value: 9.81, min: 0.1, max: 30, step: 0.01, label: 'g (m/s²)' },
  },
  bounds: { minX: -0.5, minY: -0.5, maxX: W + 0.5, maxY: H + 0.5 },
  setup(world, p) {
    const e = p.wallMode === 'friction' ? 0 : p.wallRestitution
    const walls = p.level === 'classic' ? [...BORDER, ...CLASSIC_WALLS] : BORDER
    const segs = new Float64Array(4 * walls.length)
    walls.forEach(([x1, y1, x2, y2], i) => {
      spawnCapsule(world, {
        type: 'static',
        x1,
        y1,
        x2,
        y2,
        radius: WALL_R,
        restitution: e,
        friction: 0,
        color: 0x8d6e63,
      })
      segs.set([x1, y1, x2, y2], 4 * i)
    })
    const start = p.level === 'classic' ? { x: 1.5, y: 1.5 } : { x: W / 2, y: H / 2 }
    const ball = spawnCircle(world, {
      x: start.x,
      y: start.y,
      radius: BALL_R,
      mass: 1,
      restitution: e,
      friction: 0,
      color: 0xeceff1,
    })
    const holes = p.level === 'classic' ? CLASSIC_HOLES : []
    sceneResources(world).maze = {
      ball,
      startX: start.x,
      startY: start.y,
      holes: Float64Array.from(holes.flat()),
      goal: holes.length - 1,
      won: false,
      winTime: Number.NaN,
      resets: 0,
      walls: segs,
      wallRadius: WALL_R,
    }
    sceneResources(world).tilt = {
      angleX: 0,
      angleY: 0,
      maxAngle: p.maxTilt * DEG,
      sensitivity: p.sensitivity,
      keyRate: p.keyRate,
      rolling: p.rolling,
      g: p.g,
      locked: false,
      wasDown: false,
      startPx: 0,
      startPy: 0,
      startX: 0,
      startY: 0,
      startMx: 0,
      startMy: 0,
    }
    sceneResources(world).sceneBounds = { minX: 0, minY: 0, maxX: W, maxY: H }
  },
  metrics(world) {
    const M = sceneResources(world).maze,
      T = sceneResources(world).tilt
    const P = world.components.Position,
      V = world.components.Velocity
    const e = M.ball
    return {
      tiltX: T.angleX / DEG,
      tiltY: T.angleY / DEG,
      speed: Math.hypot(V.x[e], V.y[e]),
      won: M.won,
      winTime: M.winTime,
      resets: M.resets,
      wallClearance: wallClearance(M, P.x[e], P.y[e], BALL_R),
      insideWall: wallClearance(M, P.x[e], P.y[e], BALL_R) < -world.settings.linearSlop - 0.005,
    }
  },
  view: { minX: -0.4, minY: -0.9, maxX: W + 0.4, maxY: H + 0.4 },
  metricsSpec: {
    won: { label: 'reached the goal', group: 'Game' },
    winTime: { label: 'time to goal', unit: 's', digits: 3, group: 'Game' },
    resets: { label: 'fell in a hole', integer: true, group: 'Game' },
    tiltX: { label: 'tilt about the vertical axis', unit: '°', digits: 3, group: 'Board' },
    tiltY: { label: 'tilt about the horizontal axis', unit: '°', digits: 3, group: 'Board' },
    speed: { label: 'ball speed', unit: 'm/s', digits: 3, group: 'Ball' },
    wallClearance: { label: 'gap to the nearest wall', unit: 'm', digits: 3, group: 'Ball' },
    insideWall: { label: 'inside a wall', group: 'Ball' },
  },
  // The board is drawn under the walls and the ball, flat and exactly where the walls are (the
  // physics is a top view, so the walls do not move with the tilt); the tilt shows as shading
  // that darkens the board towards its low edge, clipped to the board, and a downhill arrow.
  drawUnder(world, d) {
    const T = sceneResources(world).tilt
    d.polygon([0, 0, W, 0, W, H, 0, H], 0x2e3b43, 1)
    const sx = Math.sin(T.angleX),
      sy = Math.sin(T.angleY)
    const tilt = Math.hypot(sx, sy)
    if (tilt > 1e-6) {
      const nx = sx / tilt,
        ny = sy / tilt
      // bands across the board, each darker the further downhill (u = along the slope, 0..1)
      const BANDS = 6
      const half = 0.5 * (Math.abs(nx) * W + Math.abs(ny) * H)
      for (let k = 0; k < BANDS; k++) {
        const u0 = k / BANDS,
          u1 = (k + 1) / BANDS
        const poly = clipBand(W / 2, H / 2, nx, ny, -half + 2 * half * u0, -half + 2 * half * u1)
        if (poly.length >= 6) d.polygon(poly, 0x000000, Math.min(0.45, 2.2 * tilt) * ((k + 0.5) / BANDS))
      }
    }
    const M = sceneResources(world).maze
    const h = M.holes
    for (let i = 0; i < h.length; i += 3) {
      const goal = i / 3 === M.goal
      d.circle(h[i], h[i + 1], h[i + 2], goal ? 0x1b5e20 : 0x07090b, 1)
      d.ring(h[i], h[i + 1], h[i + 2], goal ? 0x81c784 : 0x5d4037, 2, 1)
    }
    d.ring(M.startX, M.startY, 0.35, 0x90a4ae, 1, 0.5)
  },
  draw(world, d) {
    const T = sceneResources(world).tilt,
      M = sceneResources(world).maze
    const sx = Math.sin(T.angleX),
      sy = Math.sin(T.angleY)
    const cx = W / 2,
      cy = H / 2
    const tilt = Math.hypot(sx, sy)
    if (tilt > 1e-6) {
      // downhill arrow from the centre, length ∝ sin(tilt)
      const L = 12 * tilt
      d.line(cx, cy, cx + (sx / tilt) * L, cy + (sy / tilt) * L, 0xffb74d, 3, 0.8)
    }
    // the controlled ball stands out: a bright ring around it
    const P = world.components.Position
    d.ring(P.x[M.ball], P.y[M.ball], BALL_R + 0.06, 0xffffff, 2, 0.9)
    // the joystick: base where the press started, knob where the pointer is
    const input = world.input
    if (input.pointerDown && !T.locked) {
      d.ring(T.startMx, T.startMy, 0.6, 0xffffff, 2, 0.5)
      d.circle(input.pointerX, input.pointerY, 0.25, 0xffffff, 0.5)
      d.line(T.startMx, T.startMy, input.pointerX, input.pointerY, 0xffffff, 2, 0.4)
    }
    d.text(0.1, -0.75, `tilt ${(T.angleX / DEG).toFixed(1)}°, ${(T.angleY / DEG).toFixed(1)}°`, 0xcfd8dc)
    if (M.won) d.text(W / 2 - 1.5, H / 2, `Goal! ${M.winTime.toFixed(2)} s`, 0x81c784)
  },
})

/**
 * The part of the rectangle [0, W] × [0, H] whose coordinate along the unit direction (nx, ny),
 * measured from (cx, cy), lies in [s0, s1]: the rectangle clipped by two half-planes
 * (Sutherland–Hodgman). Flat [x, y, ...], empty when the band misses the board.
 * @param {number} cx @param {number} cy @param {number} nx @param {number} ny @param {number} s0 @param {number} s1
 * @returns {number[]}
 */
export function clipBand(cx, cy, nx, ny, s0, s1) {
  let poly = [0, 0, W, 0, W, H, 0, H]
  for (const [sign, lim] of [
    [1, s0],
    [-1, -s1],
  ]) {
    /** @type {number[]} */
    const out = []
    const n = poly.length / 2
    const f = (/** @type {number} */ i) =>
      sign * ((poly[2 * i] - cx) * nx + (poly[2 * i + 1] - cy) * ny) - lim
    for (let i = 0; i < n; i++) {
      const j = (i + 1) % n
      const fi = f(i),
        fj = f(j)
      if (fi >= 0) out.push(poly[2 * i], poly[2 * i + 1])
      if (fi >= 0 !== fj >= 0) {
        const t = fi / (fi - fj)
        out.push(
          poly[2 * i] + t * (poly[2 * j] - poly[2 * i]),
          poly[2 * i + 1] + t * (poly[2 * j + 1] - poly[2 * i + 1]),
        )
      }
    }
    poly = out
    if (poly.length < 6) return []
  }
  return poly
}

/**
 * Smallest gap between the ball and any wall capsule (negative: overlapping), m.
 * @param {Pick<import('../resources.js').MazeState, 'walls' | 'wallRadius'>} M the maze resource (its walls)
 * @param {number} x @param {number} y @param {number} r
 */
export function wallClearance(M, x, y, r) {
  const s = M.walls
  let best = Infinity
  for (let i = 0; i < s.length; i += 4) {
    const ax = s[i],
      ay = s[i + 1],
      bx = s[i + 2],
      by = s[i + 3]
    const ex = bx - ax,
      ey = by - ay
    let t = ((x - ax) * ex + (y - ay) * ey) / (ex * ex + ey * ey)
    t = t < 0 ? 0 : t > 1 ? 1 : t
    const gap = Math.hypot(x - ax - t * ex, y - ay - t * ey) - M.wallRadius - r
    if (gap < best) best = gap
  }
  return best
}
