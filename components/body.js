/**
 * Rigid-body state, one typed array per field (structure of arrays), indexed by entity id.
 *
 * Units SI: metres, kilograms, seconds, radians. +y points down (screen convention), so a
 * positive angle turns clockwise on screen.
 *
 * Body frames (docs/architecture.md, "Body frames"). A body has an origin, its pose as the user
 * gave it (spawn options, teleport, moveKinematic, bodyPose: src/frame.js), and a centre of mass
 * at LocalCenter from the origin, in the body frame. The solver works on the centre: Position is
 * the centre of mass and Velocity its velocity, so every hot loop (integration, contacts,
 * joints' substeps) reads one array and needs no offset; the origin is derived where it is asked
 * for, origin = Position − R(Angle)·LocalCenter. What is fixed to the body (joint anchors, the
 * pointer grip, rope ends, compound parts' placement: Shape.localX/Y) is stored relative to the
 * origin, so a change of mass (addShape, removeShape) that moves the centre moves none of it; the
 * joint solver turns anchors into centre-relative arms once a step (systems/solve-joints.js).
 * A body with its own single shape has LocalCenter = 0 (its origin is its centre: spawnPolygon
 * places a polygon's centroid at the origin it is given plus the centroid, as before), so it
 * computes exactly what it did before the origin existed. Shapes store their geometry about the
 * centre of mass (src/body.js recentres polygons; a compound's parts sit at Shape.offsetX/Y from
 * it). A compound's part is not a body, but its slots of Position, Angle, Velocity and
 * AngularVelocity hold its world pose and centre velocity (written by syncParts:
 * components/shape.js).
 *
 * | component        | field(s)                      | written by                                     | read by |
 * |------------------|-------------------------------|------------------------------------------------|---------|
 * | Position         | x, y  (m, the centre of mass) | spawn, integratePositions, integrateParticles, pendulumMotion, teleport, addShape / removeShape (the centre moves, the origin stays) | everyone |
 * | PrevPosition     | x, y  (m)                     | the loop, before each step (interpolation)     | render |
 * | Angle            | value (rad)                   | spawn, integratePositions                      | detect, render |
 * | LocalCenter      | x, y  (m, centre of mass from the origin, body frame; 0 for a body with its own shape) | spawn, addShape, removeShape (src/compound.js) | src/frame.js, prepareJoints, teleport, moveKinematic, render |
 * | PrevAngle        | value (rad)                   | the loop, before each step                     | render |
 * | Velocity         | x, y  (m/s)                   | spawn, integrateVelocities, solvers            | integrators, solvers |
 * | AngularVelocity  | value (rad/s)                 | spawn, integrateVelocities, solvers            | integratePositions, solvers |
 * | Mass             | mass (kg), invMass (1/kg), inertia (kg·m²), invInertia | spawn only          | integrators, solvers |
 * | Force            | x, y (N), torque (N·m)        | user code (applyForce), cleared after each step | integrateVelocities, integrateParticles |
 * | Drag             | linear (N·s/m), angular (N·m·s) | spawn                                        | integrateVelocities, integrateParticles |
 * | GravityScale     | value (1 = world gravity)     | spawn                                          | integrateVelocities, integrateParticles |
 *
 * Tags (no fields): Body (every body), Dynamic / Static / Kinematic (exactly one per body),
 * Sleeping (set and cleared by the sleep system), Bullet (continuous collision against dynamic
 * bodies too), KeepAwake (never falls asleep, nor does its island: src/control.js keepAwake),
 * FixedRotation (invInertia held at 0: src/control.js setFixedRotation).
 *
 * Static and kinematic bodies have invMass = invInertia = 0, so the solvers can treat every
 * body alike (an infinite mass simply absorbs no impulse).
 */

/** @param {number} n capacity @returns {{x: Float64Array, y: Float64Array}} */
const vec = (n) => ({ x: new Float64Array(n), y: new Float64Array(n) })
/** @param {number} n @returns {{value: Float64Array}} */
const scalar = (n) => ({ value: new Float64Array(n) })

/**
 * @param {number} capacity number of entity ids the stores hold (ids 1..capacity-1)
 */
export function createBodyComponents(capacity) {
  return {
    Body: {},
    Dynamic: {},
    Static: {},
    Kinematic: {},
    Sleeping: {},
    Bullet: {},
    KeepAwake: {},
    FixedRotation: {},
    Position: vec(capacity),
    PrevPosition: vec(capacity),
    Angle: scalar(capacity),
    LocalCenter: vec(capacity),
    PrevAngle: scalar(capacity),
    Velocity: vec(capacity),
    AngularVelocity: scalar(capacity),
    Mass: {
      mass: new Float64Array(capacity),
      invMass: new Float64Array(capacity),
      inertia: new Float64Array(capacity),
      invInertia: new Float64Array(capacity),
    },
    Force: {
      x: new Float64Array(capacity),
      y: new Float64Array(capacity),
      torque: new Float64Array(capacity),
    },
    Drag: { linear: new Float64Array(capacity), angular: new Float64Array(capacity) },
    GravityScale: scalar(capacity),
  }
}
