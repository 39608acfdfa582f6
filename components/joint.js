/**
 * Springs and joints are entities of their own that name two bodies.
 *
 * Spring (force element, the rope): force on a from b
 *   F = −k·(|x_a − x_b| − restLength)·n − damping·((v_a − v_b)·n)·n,   n = (x_a − x_b)/|x_a − x_b|
 * and the opposite force on b (Newton's third law, so momentum is conserved).
 *
 * | field      | unit  | written by | read by |
 * |------------|-------|------------|---------|
 * | a, b       | entity ids of the two bodies | spawnSpring | applySpringForces, integrateParticles, render |
 * | k          | N/m   | spawnSpring | same |
 * | restLength | m     | spawnSpring | same |
 * | damping    | N·s/m | spawnSpring | same (the inner friction p) |
 */

export const JOINT_DISTANCE = 1
export const JOINT_REVOLUTE = 2
export const JOINT_WELD = 3
export const JOINT_POINTER = 4
/** a distance joint that only pulls: keeps its anchors at most `length` apart (Box2D v2's rope joint) */
export const JOINT_ROPE = 5
/** a body slides along an axis fixed in another, without turning relative to it (Box2D's prismatic joint) */
export const JOINT_PRISMATIC = 6
/** a wheel on a suspension: slides along an axis fixed in a (sprung), turns freely (Box2D's wheel joint) */
export const JOINT_WHEEL = 7
/**
 * drives b's pose relative to a's (offsets in a's frame) with a force and a torque limit: top-down
 * friction, a body that follows a target (Box2D v3's motor joint). 6 and 7 are the prismatic and
 * wheel joints'.
 */
export const JOINT_MOTOR = 8

/**
 * Joint.breakForce / breakTorque of a joint that never breaks (the options' Infinity): the
 * largest double, so that every float of the stores stays finite; a reaction is finite and
 * never passes it.
 */
export const BREAK_NEVER = Number.MAX_VALUE

/** Joint.revolute bits: the motor, the limits and the spring of a revolute joint */
export const REVOLUTE_MOTOR = 1
export const REVOLUTE_LIMIT = 2
export const REVOLUTE_SPRING = 4

/** Joint.slider bits: the motor, the limits and the spring of a prismatic or wheel joint */
export const SLIDER_MOTOR = 1
export const SLIDER_LIMIT = 2
export const SLIDER_SPRING = 4

/**
 * Joint (constraint on the contact solver, warm-started; src/joints.js creates them, solveJoints
 * solves them). Body id 0 means "the world": a fixed point (entity 0 is never a body, so its
 * store slots stay zero: no velocity, no mass).
 *
 * | field                    | unit | meaning |
 * |--------------------------|------|---------|
 * | type                     |      | JOINT_DISTANCE, JOINT_REVOLUTE, JOINT_WELD, JOINT_POINTER, JOINT_ROPE, JOINT_PRISMATIC, JOINT_WHEEL, JOINT_MOTOR |
 * | a, b                     |      | entity ids (a = 0: world) |
 * | localAx, localAy         | m    | anchor on a in a's body frame, from a's origin (not its centre of mass: a change of mass leaves it where it is); world point if a = 0; a motor joint's linearOffset (its anchor on b is b's origin) |
 * | localBx, localBy         | m    | anchor on b in b's body frame, from b's origin |
 * | length                   | m    | distance joint rest length; rope joint: the largest distance |
 * | hertz, dampingRatio      | Hz, 1 | 0 Hz = rigid (uses the world's jointHertz softness for error correction); > 0 = a soft spring |
 * | referenceAngle           | rad  | weld: angle b − angle a to keep; revolute: the joint angle's zero; motor: its angularOffset |
 * | targetX, targetY         | m    | pointer joint target (written by dragPointer each step) |
 * | maxForce                 | N    | pointer and motor joints' force limit |
 * | rope                     |      | spawnRope's key of the rope this pin or tether belongs to (0: none) |
 * | ropeLo, ropeHi           |      | the rope's pin points it spans: a pin its own point (lo = hi), a tether the pins between its two ends; removing a pin removes the rope's tethers that span its point (src/remove.js) |
 * | revolute                 |      | a revolute joint's options: REVOLUTE_MOTOR, REVOLUTE_LIMIT, REVOLUTE_SPRING bits (0: a free pin, solved as before) |
 * | motorSpeed               | rad/s | the motor's target for ω_b − ω_a |
 * | maxMotorTorque           | N·m  | the most torque the motor applies (a motor joint's maxTorque) |
 * | lowerAngle, upperAngle   | rad  | the limits of the joint angle θ_b − θ_a − referenceAngle |
 * | springHertz, springDampingRatio | Hz, 1 | the angular spring towards joint angle 0 (a revolute's `hertz`/`dampingRatio` options; its `hertz` field stays 0: the pin itself is rigid) |
 * | motorImpulse, springImpulse, lowerImpulse, upperImpulse | N·m·s | their accumulated impulses (warm-started; impulseAngular is their sum, lower − upper); on a prismatic joint N·s along its axis, on a wheel joint the motor's is angular (N·m·s) and the others N·s along the axis |
 * | slider                   |      | a prismatic or wheel joint's options: SLIDER_MOTOR, SLIDER_LIMIT, SLIDER_SPRING bits |
 * | axisX, axisY             | 1    | a prismatic or wheel joint's axis, a unit vector in a's frame (the world's for a = 0) |
 * | maxMotorForce            | N    | the most force a prismatic joint's motor applies (its motorSpeed is m/s; a wheel joint's motor uses motorSpeed, rad/s, and maxMotorTorque) |
 * | lowerTranslation, upperTranslation | m | the limits of the translation along the axis (0: the pose it was made in) |
 * | perpImpulse              | N·s  | a prismatic or wheel joint's accumulated impulse across the axis (impulseX, impulseY: its linear impulse in the world frame, for jointForce; impulseAngular: the prismatic's angular lock, the wheel's motor) |
 * | correctionFactor         | 1    | motor joint: the fraction of its pose error it corrects per substep (0..1; its linear offset is localA, b's origin is localB, its angular offset referenceAngle, its force limit maxForce, its torque limit maxMotorTorque) |
 * | breakForce, breakTorque  | N, N·m | any joint: the reaction (jointForce) past which it breaks (BREAK_NEVER: never, the options' Infinity); a joint with either below BREAK_NEVER carries the JointBreakable tag (src/solver/joint-break.js reads them) |
 * Solver state (solveJoints only): rAx, rAy, rBx, rBy (the anchors from each body's centre of
 * mass, world frame, at step start: R·(local − LocalCenter), made once a step), dcx, dcy
 * (centre B − centre A at step start), impulseX, impulseY, impulseAxial, impulseAngular
 * (accumulated, warm-started), and the softness coefficients.
 * @param {number} capacity entity ids
 */
export function createJointStore(capacity) {
  const f = () => new Float64Array(capacity)
  return {
    type: new Uint8Array(capacity),
    a: new Int32Array(capacity),
    b: new Int32Array(capacity),
    localAx: f(),
    localAy: f(),
    localBx: f(),
    localBy: f(),
    length: f(),
    hertz: f(),
    dampingRatio: f(),
    referenceAngle: f(),
    targetX: f(),
    targetY: f(),
    maxForce: f(),
    rope: f(),
    ropeLo: new Int32Array(capacity),
    ropeHi: new Int32Array(capacity),
    revolute: new Uint8Array(capacity),
    motorSpeed: f(),
    maxMotorTorque: f(),
    lowerAngle: f(),
    upperAngle: f(),
    springHertz: f(),
    springDampingRatio: f(),
    motorImpulse: f(),
    springImpulse: f(),
    lowerImpulse: f(),
    upperImpulse: f(),
    slider: new Uint8Array(capacity),
    axisX: f(),
    axisY: f(),
    maxMotorForce: f(),
    lowerTranslation: f(),
    upperTranslation: f(),
    perpImpulse: f(),
    correctionFactor: f(),
    breakForce: f(),
    breakTorque: f(),
    rAx: f(),
    rAy: f(),
    rBx: f(),
    rBy: f(),
    dcx: f(),
    dcy: f(),
    impulseX: f(),
    impulseY: f(),
    impulseAxial: f(),
    impulseAngular: f(),
  }
}

/** @param {number} capacity */
export function createJointComponents(capacity) {
  return {
    Joint: createJointStore(capacity),
    /** tag: a joint with a finite breakForce or breakTorque (the break check walks only these) */
    JointBreakable: {},
    Spring: {
      a: new Int32Array(capacity),
      b: new Int32Array(capacity),
      k: new Float64Array(capacity),
      restLength: new Float64Array(capacity),
      damping: new Float64Array(capacity),
    },
  }
}
