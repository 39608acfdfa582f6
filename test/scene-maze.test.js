import { describe, expect, it } from 'vitest'
import { createRng, loadScene, spawnCapsule, step } from '../src/index.js'
import maze from '../scenes/maze/index.js'
import { sceneResources } from '../scenes/resources.js'

const DEG = Math.PI / 180
const g = 9.81

/**
 * Distance from (x, y) to the segment (ax, ay)–(bx, by).
 * @param {number} x
 * @param {number} y
 * @param {number} ax
 * @param {number} ay
 * @param {number} bx
 * @param {number} by
 */
function segDist(x, y, ax, ay, bx, by) {
  const ex = bx - ax,
    ey = by - ay
  const t = Math.max(0, Math.min(1, ((x - ax) * ex + (y - ay) * ey) / (ex * ex + ey * ey)))
  return Math.hypot(x - ax - t * ex, y - ay - t * ey)
}

/**
 * Hold a constant tilt (degrees about each axis) by pointer: press at (0, 0), move by angle/sensitivity px.
 * @param {import('../src/world.js').PhysicsWorld} world
 * @param {number} degX
 * @param {number} degY
 */
function holdTilt(world, degX, degY) {
  const s = sceneResources(world).tilt.sensitivity
  world.input.pointerPx = 0
  world.input.pointerPy = 0
  world.input.pointerDown = true
  step(world) // registers the start (no movement yet: tilt 0 during this step)
  world.input.pointerPx = degX / s
  world.input.pointerPy = degY / s
}

describe('maze: constant tilt, no walls in the way', () => {
  for (const rolling of [false, true]) {
    it(`${rolling ? 'rolling' : 'sliding'} ball: discrete closed form to 1e-9 and ${rolling ? '5/14' : '1/2'}·g·sin α·t² within 2% at 2 s`, () => {
      const alpha = 5
      const world = loadScene(maze, { params: { level: 'open', rolling } })
      const e = sceneResources(world).maze.ball
      const P = world.components.Position
      holdTilt(world, alpha, 0)
      const x0 = P.x[e],
        y0 = P.y[e]
      const h = world.settings.dt / world.settings.substeps
      const a = (rolling ? 5 / 7 : 1) * g * Math.sin(alpha * DEG)
      const steps = 120 // 2 s
      for (let i = 1; i <= steps; i++) {
        step(world)
        // semi-implicit Euler from rest: v_n = n·a·h, x_n = a·h²·n(n+1)/2 after n substeps
        const n = i * world.settings.substeps
        expect(Math.abs(P.x[e] - x0 - (a * h * h * n * (n + 1)) / 2)).toBeLessThan(1e-9)
      }
      expect(P.y[e]).toBe(y0)
      const t = steps * world.settings.dt
      expect(Math.abs(P.x[e] - x0 - 0.5 * a * t * t) / (0.5 * a * t * t)).toBeLessThan(0.02)
    })
  }

  it('the joystick maps 1 px to 1° × sensitivity on each axis and clamps at the maximum tilt', () => {
    const world = loadScene(maze, { params: { sensitivity: 0.5, maxTilt: 10 } })
    const T = sceneResources(world).tilt
    holdTilt(world, 4, -3)
    step(world)
    expect(T.angleX).toBeCloseTo(4 * DEG, 12)
    expect(T.angleY).toBeCloseTo(-3 * DEG, 12)
    world.input.pointerPx = 1000
    step(world)
    expect(T.angleX).toBeCloseTo(10 * DEG, 12)
    // release and press again: the new press is the new start, the tilt carries on from where it is
    world.input.pointerDown = false
    step(world)
    world.input.pointerDown = true
    world.input.pointerPx = 500
    world.input.pointerPy = 0
    step(world)
    expect(T.angleX).toBeCloseTo(10 * DEG, 12)
    world.input.pointerPx = 490
    step(world)
    expect(T.angleX).toBeCloseTo(5 * DEG, 12)
  })

  it('arrow keys tilt at keyRate °/s', () => {
    const world = loadScene(maze, { params: { keyRate: 30 } })
    world.input.keys.add('ArrowDown')
    for (let i = 0; i < 12; i++) step(world)
    expect(sceneResources(world).tilt.angleY).toBeCloseTo(30 * DEG * 12 * world.settings.dt, 12)
  })
})

describe('maze: walls and caps', () => {
  for (const e of [0.5, 0.8, 1]) {
    it(`a wall hit with restitution e = ${e} leaves e times the incoming normal speed, tangential kept`, () => {
      const world = loadScene(maze, {
        params: { level: 'open', wallMode: 'restitution', wallRestitution: e },
      })
      const b = sceneResources(world).maze.ball
      const V = world.components.Velocity
      V.x[b] = 3 // towards the right border wall (normal −x)
      V.y[b] = 1.2
      for (let i = 0; i < 120; i++) step(world) // reaches the wall after 1.87 s
      expect(V.x[b]).toBeCloseTo(-e * 3, 9)
      expect(V.y[b]).toBeCloseTo(1.2, 9)
    })
  }

  it("'friction' walls remove the normal component: the ball rolls along the wall", () => {
    const world = loadScene(maze, { params: { level: 'open', wallMode: 'friction' } })
    const b = sceneResources(world).maze.ball
    const V = world.components.Velocity,
      P = world.components.Position
    V.x[b] = 3
    V.y[b] = 1.2
    for (let i = 0; i < 120; i++) step(world)
    expect(Math.abs(V.x[b])).toBeLessThan(1e-9)
    expect(V.y[b]).toBeCloseTo(1.2, 9)
    expect(P.x[b]).toBeCloseTo(12 - 0.1 - 0.3, 2)
  })

  it('a cap pushes the ball out along the impact direction and turns its velocity around it (e = 1: speed kept)', () => {
    const world = loadScene(maze, { params: { level: 'open', wallRestitution: 1 } })
    spawnCapsule(world, {
      type: 'static',
      x1: 8,
      y1: 4.25,
      x2: 10,
      y2: 4.25,
      radius: 0.1,
      restitution: 1,
      friction: 0,
    })
    const b = sceneResources(world).maze.ball
    const V = world.components.Velocity,
      P = world.components.Position
    V.x[b] = 2 // the ball (centre y = 4) hits the cap at (8, 4.25) off centre
    let closest = Infinity
    for (let i = 0; i < 60; i++) {
      step(world)
      closest = Math.min(closest, Math.hypot(P.x[b] - 8, P.y[b] - 4.25))
    }
    expect(Math.hypot(V.x[b], V.y[b])).toBeCloseTo(2, 9)
    expect(V.y[b]).toBeLessThan(-0.5) // deflected away from the cap, upwards
    expect(V.x[b]).toBeLessThan(2)
    expect(closest).toBeGreaterThan(0.4 - world.settings.linearSlop - 1e-3)
  })

  it('at maximum tilt for 60 s with a seeded random joystick the ball never ends up inside a wall or cap', () => {
    const world = loadScene(maze, { params: { maxTilt: 12 } })
    const rng = createRng(2024)
    const M = sceneResources(world).maze
    const P = world.components.Position
    const walls = M.walls
    let worst = Infinity
    world.input.pointerDown = true
    for (let i = 0; i < 3600; i++) {
      if (i % 20 === 0) {
        world.input.pointerPx = rng.range(-120, 120)
        world.input.pointerPy = rng.range(-120, 120)
      }
      step(world)
      const x = P.x[M.ball],
        y = P.y[M.ball]
      for (let k = 0; k < walls.length; k += 4) {
        const gap = segDist(x, y, walls[k], walls[k + 1], walls[k + 2], walls[k + 3]) - 0.1 - 0.3
        worst = Math.min(worst, gap)
      }
    }
    const T = sceneResources(world).tilt
    expect(Math.max(Math.abs(T.angleX), Math.abs(T.angleY))).toBeLessThanOrEqual(12 * DEG + 1e-15)
    // allowed: the soft contact's resting overlap (linear slop), never more
    expect(worst).toBeGreaterThan(-world.settings.linearSlop - 1e-3)
  })
})

describe('maze: holes and the goal', () => {
  it('a hole sends the ball back to the start', () => {
    const world = loadScene(maze)
    const M = sceneResources(world).maze
    const P = world.components.Position,
      V = world.components.Velocity
    P.x[M.ball] = M.holes[0] - 0.6
    P.y[M.ball] = M.holes[1]
    V.x[M.ball] = 2
    for (let i = 0; i < 30; i++) step(world)
    expect(M.resets).toBe(1)
    expect(M.won).toBe(false)
    expect(P.x[M.ball]).toBe(M.startX)
    expect(P.y[M.ball]).toBe(M.startY)
  })

  it('reaching the goal fires the win state with the time, and locks the board', () => {
    const world = loadScene(maze)
    const M = sceneResources(world).maze
    const P = world.components.Position
    const gx = M.holes[3 * M.goal],
      gy = M.holes[3 * M.goal + 1]
    P.x[M.ball] = gx
    P.y[M.ball] = gy + 1.2 // below the goal, nothing in between
    world.input.keys.add('ArrowUp') // tilt the top edge down
    let wonAt = Number.NaN
    for (let i = 0; i < 300 && Number.isNaN(wonAt); i++) {
      step(world)
      if (M.won) wonAt = world.time
    }
    expect(M.won).toBe(true)
    expect(M.winTime).toBeCloseTo(wonAt, 12)
    const m = maze.metrics?.(world) ?? {}
    expect(m.won).toBe(true)
    expect(Math.hypot(P.x[M.ball] - gx, P.y[M.ball] - gy)).toBeLessThan(1e-12)
    const before = sceneResources(world).tilt.angleY
    for (let i = 0; i < 30; i++) step(world)
    expect(sceneResources(world).tilt.angleY).toBe(before)
    expect(Math.hypot(P.x[M.ball] - gx, P.y[M.ball] - gy)).toBeLessThan(1e-12)
  })
})
