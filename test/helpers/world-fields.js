// Field-by-field comparison of the bodies and joints of two worlds, for the scene document
// capture tests (test/document-capture.test.js): every value the spawn functions write that
// the step reads, read straight from the component stores.
import { hasComponent } from 'bitecs'
import { JOINT_DISTANCE, JOINT_MOTOR, JOINT_ROPE } from '../../components/joint.js'
import { shapesOf } from '../../src/index.js'

const TAGS = ['Dynamic', 'Static', 'Kinematic', 'Bullet', 'Sensor', 'Sticky', 'FixedRotation', 'KeepAwake']

/**
 * A body's fields, grouped: pose and motion, mass, shape data, material, filter, render.
 * @param {any} w @param {number} e
 * @returns {Record<string, number>}
 */
export function bodyFields(w, e) {
  const c = w.components
  /** @type {Record<string, number>} */
  const f = {
    'pose.x': c.Position.x[e],
    'pose.y': c.Position.y[e],
    'pose.angle': c.Angle.value[e],
    'pose.localCenterX': c.LocalCenter.x[e],
    'pose.localCenterY': c.LocalCenter.y[e],
    'velocity.x': c.Velocity.x[e],
    'velocity.y': c.Velocity.y[e],
    'velocity.omega': c.AngularVelocity.value[e],
    'mass.mass': c.Mass.mass[e],
    'mass.invMass': c.Mass.invMass[e],
    'mass.inertia': c.Mass.inertia[e],
    'mass.invInertia': c.Mass.invInertia[e],
    'mass.density': c.Material.density[e],
    'motion.linearDrag': c.Drag.linear[e],
    'motion.angularDrag': c.Drag.angular[e],
    'motion.gravityScale': c.GravityScale.value[e],
    'render.color': c.Renderable.color[e],
    'render.layer': c.Renderable.layer[e],
    'render.alpha': c.Renderable.alpha[e],
    'render.visible': c.Renderable.visible[e],
    'render.tint': c.Renderable.tint[e],
  }
  for (const t of TAGS) f[`tag.${t}`] = hasComponent(w, e, c[t]) ? 1 : 0
  const parts = shapesOf(w, e)
  f['shape.count'] = parts.length
  parts.forEach((s, k) => {
    const p = `shape${k}`
    f[`${p}.type`] = c.Shape.type[s]
    f[`${p}.localX`] = c.Shape.localX[s]
    f[`${p}.localY`] = c.Shape.localY[s]
    f[`${p}.offsetX`] = c.Shape.offsetX[s]
    f[`${p}.offsetY`] = c.Shape.offsetY[s]
    f[`${p}.boundRadius`] = c.Shape.boundRadius[s]
    if (hasComponent(w, s, c.Circle)) f[`${p}.radius`] = c.Circle.radius[s]
    if (hasComponent(w, s, c.Capsule))
      for (const k2 of ['p1x', 'p1y', 'p2x', 'p2y', 'radius']) f[`${p}.capsule.${k2}`] = c.Capsule[k2][s]
    if (hasComponent(w, s, c.ChainSegment))
      for (const k2 of ['g1x', 'g1y', 'g2x', 'g2y']) f[`${p}.ghost.${k2}`] = c.ChainSegment[k2][s]
    if (hasComponent(w, s, c.Polygon)) {
      const start = c.Polygon.start[s],
        n = c.Polygon.count[s]
      f[`${p}.vertexCount`] = n
      for (let i = 0; i < 2 * n; i++) {
        f[`${p}.vertex${i}`] = w.shapes.verts[2 * start + i]
        f[`${p}.normal${i}`] = w.shapes.norms[2 * start + i]
      }
    }
    if (s !== e) f[`${p}.density`] = c.Material.density[s]
    f[`${p}.material.friction`] = c.Material.friction[s]
    f[`${p}.material.restitution`] = c.Material.restitution[s]
    f[`${p}.material.restitutionThreshold`] = c.Material.restitutionThreshold[s]
    f[`${p}.material.tangentSpeed`] = c.Material.tangentSpeed[s]
    f[`${p}.filter.layer`] = c.CollisionFilter.layer[s]
    f[`${p}.filter.mask`] = c.CollisionFilter.mask[s]
    f[`${p}.filter.group`] = c.CollisionFilter.group[s]
    f[`${p}.sensor`] = hasComponent(w, s, c.Sensor) ? 1 : 0
    f[`${p}.color`] = c.Renderable.color[s]
  })
  return f
}

/** a joint's option fields (its solver state aside) */
const JOINT_FIELDS = [
  'type',
  'localAx',
  'localAy',
  'localBx',
  'localBy',
  'length',
  'hertz',
  'dampingRatio',
  'referenceAngle',
  'maxForce',
  'revolute',
  'motorSpeed',
  'maxMotorTorque',
  'lowerAngle',
  'upperAngle',
  'springHertz',
  'springDampingRatio',
  'slider',
  'axisX',
  'axisY',
  'maxMotorForce',
  'lowerTranslation',
  'upperTranslation',
  'correctionFactor',
  'breakForce',
  'breakTorque',
]

/**
 * @param {any} w @param {number} j @param {(e: number) => string} name the body's id
 * @returns {Record<string, number | string>}
 */
export function jointFields(w, j, name) {
  const J = w.components.Joint
  /** @type {Record<string, number | string>} */
  const f = {}
  for (const k of JOINT_FIELDS) f[k] = J[k][j]
  // a distance or rope joint has no reference angle (no option, nothing reads it): spawning
  // leaves the bodies' angle difference there
  if (f.type === JOINT_DISTANCE || f.type === JOINT_ROPE) delete f.referenceAngle
  // nor has a motor joint a length (its solver row holds maxTorque·h there: src/solver/motor-joint.js)
  if (f.type === JOINT_MOTOR) delete f.length
  f.a = J.a[j] === 0 ? 'world' : name(J.a[j])
  f.b = J.b[j] === 0 ? 'world' : name(J.b[j])
  f.breakable = hasComponent(w, j, w.components.JointBreakable) ? 1 : 0
  const cap = w.settings.capacity
  f.noCollide = J.a[j] !== 0 && J.b[j] !== 0 && w.noCollide.has(J.a[j] * cap + J.b[j]) ? 1 : 0
  return f
}

/**
 * Compares two field records: the fields that differ in any bit (a zero's sign aside), and the worst difference
 * relative to max(|a|, |b|, 1) (metres, seconds, kilograms: a value near 0 is compared absolutely).
 * @param {Record<string, number | string>} a @param {Record<string, number | string>} b
 */
export function compareFields(a, b) {
  /** @type {string[]} */
  const inexact = []
  let worst = 0,
    worstField = ''
  const keys = new Set([...Object.keys(a), ...Object.keys(b)])
  for (const k of keys) {
    const x = a[k],
      y = b[k]
    // −0 and 0 count as the same: a document is JSON, which has no −0 (and they differ in no
    // sum or product but the sign of a zero result)
    if (x === y) continue
    inexact.push(k)
    const d =
      typeof x === 'number' && typeof y === 'number'
        ? Math.abs(x - y) / Math.max(Math.abs(x), Math.abs(y), 1)
        : Number.POSITIVE_INFINITY
    if (!(d <= worst)) {
      worst = d
      worstField = k
    }
  }
  return { inexact, worst, worstField }
}
