import { hasComponent } from 'bitecs'
import { wakeBody } from '../src/body.js'
import { removeJoint, spawnPointerJoint } from '../src/joints.js'
import { defineSystem, Phase } from '../src/pipeline.js'
import { fullRecord } from '../src/snapshot-codec.js'

/**
 * Drag a body with the pointer: while world.input.dragTarget names a dynamic body, a pointer
 * joint pulls the grabbed point towards world.input.pointerX/Y (the app writes both; headless
 * tests can too). Releasing (dragTarget = 0) removes the joint.
 * Reads world.input; creates/removes a pointer joint entity; writes its target.
 */
export const dragPointer = defineSystem({
  name: 'dragPointer',
  phase: Phase.Input,
  requires: ['joints'],
  hooks: { bodyRemoved: releaseRemoved },
  // snapshot state: the drag's joint and the body it holds
  state: {
    save(world) {
      const D = world.resources.drag
      return { joint: D.joint, body: D.body }
    },
    load(world, data, { where, liveId }) {
      const d = fullRecord(where, data, ['joint', 'body'])
      const D = world.resources.drag
      D.joint = liveId(`${where}.joint`, d.joint, true)
      D.body = liveId(`${where}.body`, d.body, true)
    },
  },
  setup(world) {
    world.resources.drag = { joint: 0, body: 0 }
  },
  run(world) {
    const D = world.resources.drag
    const input = world.input
    const target = input.dragTarget
    if (D.joint !== 0 && target !== D.body) {
      removeJoint(world, D.joint)
      D.joint = 0
      D.body = 0
    }
    if (target === 0) return
    if (D.joint === 0) {
      if (!world.q.dynamic.has(target)) return
      // grab the body where the pointer is, or by its centre if the pointer is off the body; the
      // joint keeps the grip in the body's frame from its origin (src/joints.js), so a change of
      // the body's parts (addShape, removeShape), which moves its centre, leaves the grip in place
      const P = world.components.Position
      const dx = input.pointerX - P.x[target],
        dy = input.pointerY - P.y[target]
      const C = world.components
      const reach = hasComponent(world, target, C.Compound)
        ? C.Compound.boundRadius[target]
        : C.Shape.boundRadius[target]
      const onBody = Math.hypot(dx, dy) <= reach
      const anchor = onBody ? { x: input.pointerX, y: input.pointerY } : { x: P.x[target], y: P.y[target] }
      D.joint = spawnPointerJoint(world, { b: target, x: input.pointerX, y: input.pointerY, anchor })
      D.body = target
    }
    const J = world.components.Joint
    J.targetX[D.joint] = input.pointerX
    J.targetY[D.joint] = input.pointerY
    wakeBody(world, target)
  },
})

/**
 * The dragged body (or the drag's joint) is being removed: let go, so the drag state names no
 * id that a later spawn may recycle (removeBody removes the joint with the body).
 * @param {import('../src/world.js').PhysicsWorld} world @param {number} e
 */
function releaseRemoved(world, e) {
  const D = world.resources.drag
  if (!D || (e !== D.body && e !== D.joint)) return
  if (world.input.dragTarget === D.body) world.input.dragTarget = 0
  D.joint = 0
  D.body = 0
}
