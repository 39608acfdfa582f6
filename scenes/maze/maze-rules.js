import { defineSystem, Phase } from '../../src/pipeline.js'
import { sceneResources } from '../resources.js'

/**
 * The maze's rules, after the solve: the ball falls into a hole when its centre is over it
 * (closer to the hole's centre than the hole's radius). The goal hole wins: the time is recorded,
 * the ball is parked in the goal and the board locks. Any other hole sends the ball back to the
 * start, at rest.
 *
 * A scene sets sceneResources(world).maze = { ball, startX, startY, holes: Float64Array [x, y, r, ...],
 * goal (index of the goal hole), won, winTime, resets }, and sceneResources(world).tilt (locked on a win).
 * Reads Position; writes Position, PrevPosition, Velocity of the ball, sceneResources(world).maze.
 */
export const mazeRules = defineSystem({
  name: 'mazeRules',
  phase: Phase.PostSolve,
  run(world, dt) {
    const M = sceneResources(world).maze
    if (!M || M.won) return
    const { Position: P, PrevPosition: Q, Velocity: V } = world.components
    const e = M.ball
    const x = P.x[e],
      y = P.y[e]
    const holes = M.holes
    for (let i = 0; i < holes.length; i += 3) {
      const dx = x - holes[i],
        dy = y - holes[i + 1],
        r = holes[i + 2]
      if (dx * dx + dy * dy >= r * r) continue
      if (i / 3 === M.goal) {
        M.won = true
        M.winTime = world.time + dt // PostSolve runs before the clock advances
        P.x[e] = Q.x[e] = holes[i]
        P.y[e] = Q.y[e] = holes[i + 1]
        sceneResources(world).tilt.locked = true
      } else {
        P.x[e] = Q.x[e] = M.startX
        P.y[e] = Q.y[e] = M.startY
        M.resets++
      }
      V.x[e] = 0
      V.y[e] = 0
      return
    }
  },
})
