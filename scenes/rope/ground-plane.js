import { defineSystem, Phase, Stage } from '../../src/pipeline.js'
import { sceneResources } from '../resources.js'

/**
 * The ground plane for particles: a horizontal floor at y = groundY (+y down). After
 * every substep's position update, a particle whose disc reaches below the floor is put back on
 * it and, if it was moving into the floor, its normal speed is reversed and scaled by
 * (1 − absorption) (absorption 1: no bounce). Friction is Coulomb's: the tangential speed
 * changes by at most μ times the normal speed change, so a particle resting on the floor (which
 * gains g·h downwards each substep) feels exactly μ·m·g.
 *
 * A scene sets sceneResources(world).ground = { y, friction, absorption }.
 * Reads Position, Velocity, Circle (radius, drawn size); writes Position, Velocity.
 */
export const groundPlane = defineSystem({
  name: 'groundPlane',
  phase: Phase.Substep,
  stage: Stage.Relax,
  run(world) {
    const G = sceneResources(world).ground
    if (!G) return
    const { Position, Velocity, Circle } = world.components
    const py = Position.y,
      vx = Velocity.x,
      vy = Velocity.y,
      r = Circle.radius
    const ground = G.y,
      mu = G.friction,
      keep = 1 - G.absorption
    const ids = world.q.dynamic.dense
    for (let i = 0; i < ids.length; i++) {
      const e = ids[i]
      const floor = ground - r[e]
      if (py[e] < floor) continue
      py[e] = floor
      const vn = vy[e]
      if (vn <= 0) continue
      vy[e] = -keep * vn
      // Coulomb: |Δv_t| ≤ μ·|Δv_n|
      const dvt = mu * (1 + keep) * vn
      const vt = vx[e]
      vx[e] = vt > dvt ? vt - dvt : vt < -dvt ? vt + dvt : 0
    }
  },
})
