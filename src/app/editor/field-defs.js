/**
 * The scene editor inspector's field definitions (src/app/editor/fields.js reads them): for every
 * body option, joint option and world setting its label, unit, kind, section and default as the
 * library documents it (src/body.js, src/compound.js, src/chain.js, src/joints.js,
 * src/settings.js). Data only.
 */
import { DEFAULT_SETTINGS } from '../../settings.js'
import { MATERIALS } from '../../materials.js'

/**
 * number: a decimal (or 0x…) text; angle: degrees shown, radians stored; bool: a checkbox;
 * select: one of `options`; text: a string; color: '#rrggbb' for 0xRRGGBB; json: a custom
 * property's JSON text; point: 'x, y' for {x, y}; vertices: 'x, y; x, y; …' for a flat list (or
 * {x, y} points for a chain); parts: a compound's parts, read-only summary.
 * @typedef {'number' | 'angle' | 'bool' | 'select' | 'text' | 'color' | 'json' | 'point' | 'vertices' | 'parts'} FieldKind
 */

/**
 * @typedef {{ label: string, unit?: string, kind: FieldKind, group: string, def?: string,
 *   options?: { value: string, label: string }[] }} Def
 */

const G_ID = 'Name and look',
  G_SHAPE = 'Shape',
  G_POSE = 'Pose',
  G_MOTION = 'Motion',
  G_MAT = 'Type and material',
  G_DAMP = 'Drag and gravity',
  G_FLAGS = 'Behaviour',
  G_FILTER = 'Collision filter',
  G_DRAW = 'Drawing',
  G_PROPS = 'Custom properties'
/** the sections fields.js adds its own fields to */
export { G_PROPS }

const TYPE_OPTIONS = ['dynamic', 'static', 'kinematic'].map((v) => ({ value: v, label: v }))
const MATERIAL_OPTIONS = [
  { value: '', label: 'none' },
  ...Object.keys(MATERIALS).map((v) => ({ value: v, label: v })),
]

/** the body options, in the inspector's order (Tab order) @type {Record<string, Def>} */
export const BODY_DEFS = {
  name: { label: 'Name', kind: 'text', group: G_ID },
  label: { label: 'Label', kind: 'text', group: G_ID },
  sprite: { label: 'Sprite', kind: 'text', group: G_ID, def: 'sprites/….png' },
  tint: { label: 'Sprite tint', kind: 'color', group: G_ID, def: '#ffffff' },
  radius: { label: 'Radius', unit: 'm', kind: 'number', group: G_SHAPE },
  width: { label: 'Width', unit: 'm', kind: 'number', group: G_SHAPE },
  height: { label: 'Height', unit: 'm', kind: 'number', group: G_SHAPE },
  x1: { label: 'End 1 x', unit: 'm', kind: 'number', group: G_SHAPE },
  y1: { label: 'End 1 y', unit: 'm', kind: 'number', group: G_SHAPE },
  x2: { label: 'End 2 x', unit: 'm', kind: 'number', group: G_SHAPE },
  y2: { label: 'End 2 y', unit: 'm', kind: 'number', group: G_SHAPE },
  vertices: { label: 'Vertices (x, y; …)', unit: 'm', kind: 'vertices', group: G_SHAPE },
  points: { label: 'Points (x, y; …)', unit: 'm', kind: 'vertices', group: G_SHAPE },
  loop: { label: 'Closed loop', kind: 'bool', group: G_SHAPE, def: 'false' },
  shapes: { label: 'Parts', kind: 'parts', group: G_SHAPE },
  x: { label: 'x', unit: 'm', kind: 'number', group: G_POSE, def: '0' },
  y: { label: 'y', unit: 'm', kind: 'number', group: G_POSE, def: '0' },
  angle: { label: 'Angle', unit: '°', kind: 'angle', group: G_POSE, def: '0' },
  vx: { label: 'Velocity x', unit: 'm/s', kind: 'number', group: G_MOTION, def: '0' },
  vy: { label: 'Velocity y', unit: 'm/s', kind: 'number', group: G_MOTION, def: '0' },
  omega: { label: 'Angular velocity', unit: 'rad/s', kind: 'number', group: G_MOTION, def: '0' },
  type: { label: 'Type', kind: 'select', group: G_MAT, def: 'dynamic', options: TYPE_OPTIONS },
  material: { label: 'Material preset', kind: 'select', group: G_MAT, options: MATERIAL_OPTIONS },
  density: { label: 'Density', unit: 'kg/m²', kind: 'number', group: G_MAT, def: "material's, else 1" },
  mass: { label: 'Mass', unit: 'kg', kind: 'number', group: G_MAT, def: 'from density' },
  friction: { label: 'Friction μ', kind: 'number', group: G_MAT, def: "material's, else 0.6" },
  restitution: { label: 'Restitution (0..1)', kind: 'number', group: G_MAT, def: "material's, else 0" },
  restitutionThreshold: {
    label: 'Restitution threshold',
    unit: 'm/s',
    kind: 'number',
    group: G_MAT,
    def: "material's, else the world's",
  },
  tangentSpeed: { label: 'Surface speed', unit: 'm/s', kind: 'number', group: G_MAT, def: '0' },
  linearDrag: { label: 'Linear drag', unit: 'N·s/m', kind: 'number', group: G_DAMP, def: '0' },
  angularDrag: { label: 'Angular drag', unit: 'N·m·s', kind: 'number', group: G_DAMP, def: '0' },
  gravityScale: { label: 'Gravity scale', kind: 'number', group: G_DAMP, def: '1' },
  bullet: { label: 'Bullet (continuous vs dynamic)', kind: 'bool', group: G_FLAGS, def: 'false' },
  sensor: { label: 'Sensor (no contact response)', kind: 'bool', group: G_FLAGS, def: 'false' },
  sticky: { label: 'Sticky (welds on first touch)', kind: 'bool', group: G_FLAGS, def: 'false' },
  fixedRotation: { label: 'Fixed rotation (never turns)', kind: 'bool', group: G_FLAGS, def: 'false' },
  keepAwake: { label: 'Keep awake (never sleeps)', kind: 'bool', group: G_FLAGS, def: 'false' },
  layer: { label: 'Layer bits', kind: 'number', group: G_FILTER, def: '1' },
  mask: { label: 'Mask bits', kind: 'number', group: G_FILTER, def: '0xffffffff (all)' },
  group: { label: 'Group', kind: 'number', group: G_FILTER, def: '0 (none)' },
  color: { label: 'Colour', kind: 'color', group: G_DRAW },
  renderLayer: { label: 'Draw order', kind: 'number', group: G_DRAW, def: '0' },
  alpha: { label: 'Opacity (0..1)', kind: 'number', group: G_DRAW, def: '1' },
  visible: { label: 'Visible', kind: 'bool', group: G_DRAW, def: 'true' },
}

/** every body's spawn options (src/body.js BODY_KEYS) */
export const COMMON = [
  'x',
  'y',
  'angle',
  'vx',
  'vy',
  'omega',
  'type',
  'material',
  'density',
  'mass',
  'friction',
  'restitution',
  'restitutionThreshold',
  'tangentSpeed',
  'linearDrag',
  'angularDrag',
  'gravityScale',
  'bullet',
  'sensor',
  'sticky',
  'layer',
  'mask',
  'group',
  'color',
  'renderLayer',
  'alpha',
  'visible',
]
/** the spawn options of each body shape (the document's `shape`) */
export const SHAPE_KEYS = /** @type {Record<string, string[]>} */ ({
  circle: ['radius', ...COMMON],
  box: ['width', 'height', ...COMMON],
  capsule: ['x1', 'y1', 'x2', 'y2', 'radius', ...COMMON],
  polygon: ['vertices', ...COMMON],
  concave: ['vertices', ...COMMON],
  compound: ['shapes', ...COMMON],
  // src/chain.js: a static body's options
  chain: [
    'points',
    'loop',
    ...[
      'x',
      'y',
      'angle',
      'material',
      'friction',
      'restitution',
      'restitutionThreshold',
      'layer',
      'mask',
      'group',
      'color',
      'renderLayer',
      'alpha',
      'visible',
    ],
  ],
})
/**
 * the document's own fields of a body (src/document.js BODY_META, less id, shape, properties):
 * fixedRotation and keepAwake are applied after the spawn (setFixedRotation, keepAwake)
 */
export const BODY_META = ['name', 'label', 'sprite', 'tint', 'fixedRotation', 'keepAwake']

const J_ANCHOR = 'Anchors',
  J_SPRING = 'Spring',
  J_MOTOR = 'Motor',
  J_LIMIT = 'Limits',
  J_BREAK = 'Breaking',
  J_BODIES = 'Bodies'
export { J_BODIES }

/** a joint's options by kind, in order; the defs differ by kind (units of motorSpeed) */
/** @type {Record<string, Def>} */
const BREAK = {
  breakForce: { label: 'Break force', unit: 'N', kind: 'number', group: J_BREAK, def: 'never' },
  breakTorque: { label: 'Break torque', unit: 'N·m', kind: 'number', group: J_BREAK, def: 'never' },
}
/** @param {string} def @returns {Def} */
const collide = (def) => ({ label: 'Bodies collide', kind: 'bool', group: J_BODIES, def })
/** @param {string} def @returns {Record<string, Def>} */
const anchors = (def) => ({
  anchorA: { label: 'Anchor on a (world point)', unit: 'm', kind: 'point', group: J_ANCHOR, def },
  anchorB: { label: 'Anchor on b (world point)', unit: 'm', kind: 'point', group: J_ANCHOR, def },
  localAnchorA: { label: "Anchor on a (a's frame)", unit: 'm', kind: 'point', group: J_ANCHOR, def },
  localAnchorB: { label: "Anchor on b (b's frame)", unit: 'm', kind: 'point', group: J_ANCHOR, def },
})
/**
 * A joint placed at one world point (x, y), or by its anchors in each body's frame and the angle
 * between the bodies it holds (as Box2D's joint definitions; what documentFromWorld writes).
 * @param {string} def @returns {Record<string, Def>}
 */
const pin = (def) => ({
  x: { label: 'Anchor x', unit: 'm', kind: 'number', group: J_ANCHOR, def },
  y: { label: 'Anchor y', unit: 'm', kind: 'number', group: J_ANCHOR, def },
  localAnchorA: {
    label: "Anchor on a (a's frame)",
    unit: 'm',
    kind: 'point',
    group: J_ANCHOR,
    def: 'from x, y',
  },
  localAnchorB: {
    label: "Anchor on b (b's frame)",
    unit: 'm',
    kind: 'point',
    group: J_ANCHOR,
    def: 'from x, y',
  },
  referenceAngle: {
    label: 'Reference angle θb − θa',
    unit: '°',
    kind: 'angle',
    group: J_ANCHOR,
    def: 'the current one',
  },
})
/** a slider's axis as a direction in a's frame */
const LOCAL_AXIS = /** @type {Def} */ ({
  label: "Axis (a's frame)",
  kind: 'point',
  group: J_ANCHOR,
  def: 'from axis',
})
/**
 * @param {'m/s' | 'rad/s'} speedUnit @param {string} maxKey @param {string} maxUnit
 * @param {string} lo @param {string} hi @param {'angle' | 'number'} limKind
 * @param {{ spring: string, hertz: string }} defs
 * @returns {Record<string, Def>}
 */
const motorLimitSpring = (speedUnit, maxKey, maxUnit, lo, hi, limKind, defs) => ({
  enableMotor: { label: 'Motor on', kind: 'bool', group: J_MOTOR, def: 'false' },
  motorSpeed: { label: 'Motor speed', unit: speedUnit, kind: 'number', group: J_MOTOR, def: '0' },
  [maxKey]: {
    label: maxUnit === 'N' ? 'Max motor force' : 'Max motor torque',
    unit: maxUnit,
    kind: 'number',
    group: J_MOTOR,
    def: '0',
  },
  enableLimit: { label: 'Limits on', kind: 'bool', group: J_LIMIT, def: 'false' },
  [lo]: {
    label: 'Lower limit',
    unit: limKind === 'angle' ? '°' : 'm',
    kind: limKind,
    group: J_LIMIT,
    def: '0',
  },
  [hi]: {
    label: 'Upper limit',
    unit: limKind === 'angle' ? '°' : 'm',
    kind: limKind,
    group: J_LIMIT,
    def: '0',
  },
  enableSpring: { label: 'Spring on', kind: 'bool', group: J_SPRING, def: defs.spring },
  hertz: { label: 'Spring stiffness', unit: 'Hz', kind: 'number', group: J_SPRING, def: defs.hertz },
  dampingRatio: { label: 'Spring damping ratio ζ', kind: 'number', group: J_SPRING, def: '0.7' },
})

/** @type {Record<string, Record<string, Def>>} */
export const JOINT_DEFS = {
  distance: {
    ...anchors("the body's origin"),
    length: { label: 'Length', unit: 'm', kind: 'number', group: J_ANCHOR, def: 'current distance' },
    hertz: { label: 'Stiffness (0: rigid)', unit: 'Hz', kind: 'number', group: J_SPRING, def: '0' },
    dampingRatio: { label: 'Damping ratio ζ', kind: 'number', group: J_SPRING, def: '0.7' },
    collideConnected: collide('false'),
    ...BREAK,
  },
  rope: {
    ...anchors("the body's origin"),
    length: { label: 'Max length', unit: 'm', kind: 'number', group: J_ANCHOR, def: 'current distance' },
    collideConnected: collide('true'),
    ...BREAK,
  },
  revolute: {
    ...pin(''),
    ...motorLimitSpring('rad/s', 'maxMotorTorque', 'N·m', 'lowerAngle', 'upperAngle', 'angle', {
      spring: 'false',
      hertz: '0',
    }),
    collideConnected: collide('false'),
    ...BREAK,
  },
  weld: { ...pin("b's origin"), collideConnected: collide('false'), ...BREAK },
  prismatic: {
    ...pin("b's origin"),
    axis: { label: 'Axis (world direction)', kind: 'point', group: J_ANCHOR, def: '1, 0' },
    localAxisA: LOCAL_AXIS,
    ...motorLimitSpring('m/s', 'maxMotorForce', 'N', 'lowerTranslation', 'upperTranslation', 'number', {
      spring: 'false',
      hertz: '0',
    }),
    collideConnected: collide('false'),
    ...BREAK,
  },
  wheel: {
    ...pin("b's origin"),
    axis: { label: 'Suspension axis (world direction)', kind: 'point', group: J_ANCHOR, def: '0, 1' },
    localAxisA: LOCAL_AXIS,
    ...motorLimitSpring('rad/s', 'maxMotorTorque', 'N·m', 'lowerTranslation', 'upperTranslation', 'number', {
      spring: 'true',
      hertz: '1',
    }),
    collideConnected: collide('false'),
    ...BREAK,
  },
  motor: {
    linearOffset: {
      label: "Target offset (b in a's frame)",
      unit: 'm',
      kind: 'point',
      group: J_MOTOR,
      def: 'where it is',
    },
    angularOffset: {
      label: 'Target angle',
      unit: '°',
      kind: 'angle',
      group: J_MOTOR,
      def: 'the current one',
    },
    maxForce: { label: 'Max force', unit: 'N', kind: 'number', group: J_MOTOR, def: '0' },
    maxTorque: { label: 'Max torque', unit: 'N·m', kind: 'number', group: J_MOTOR, def: '0' },
    correctionFactor: { label: 'Correction factor (0..1)', kind: 'number', group: J_MOTOR, def: '0.3' },
    collideConnected: collide('false'),
    ...BREAK,
  },
}

/** @type {Record<string, Def>} */
export const SETTING_DEFS = {
  'gravity.x': { label: 'Gravity x', unit: 'm/s²', kind: 'number', group: 'Gravity' },
  'gravity.y': { label: 'Gravity y (+ down)', unit: 'm/s²', kind: 'number', group: 'Gravity' },
  dt: { label: 'Time step', unit: 's', kind: 'number', group: 'Stepping' },
  substeps: { label: 'Substeps', kind: 'number', group: 'Stepping' },
  integrator: {
    label: 'Integrator (particles, pendulums)',
    kind: 'select',
    group: 'Stepping',
    options: ['euler', 'semi-implicit', 'verlet', 'rk4'].map((v) => ({ value: v, label: v })),
  },
  lengthUnit: { label: 'Length unit', unit: 'm', kind: 'number', group: 'Stepping' },
  capacity: { label: 'Capacity (entity ids)', kind: 'number', group: 'Stepping' },
  workers: { label: 'Solver threads', kind: 'number', group: 'Stepping' },
  contactHertz: { label: 'Contact stiffness', unit: 'Hz', kind: 'number', group: 'Contacts' },
  contactDampingRatio: { label: 'Contact damping ratio ζ', kind: 'number', group: 'Contacts' },
  maxPushout: { label: 'Max push-out speed', unit: 'm/s', kind: 'number', group: 'Contacts' },
  restitutionThreshold: { label: 'Restitution threshold', unit: 'm/s', kind: 'number', group: 'Contacts' },
  linearSlop: { label: 'Linear slop', unit: 'm', kind: 'number', group: 'Contacts' },
  speculativeDistance: { label: 'Speculative distance', unit: 'm', kind: 'number', group: 'Contacts' },
  manifoldReuse: { label: 'Manifold reuse distance', unit: 'm', kind: 'number', group: 'Contacts' },
  frictionMixing: {
    label: 'Friction mixing',
    kind: 'select',
    group: 'Contacts',
    options: ['sqrt', 'min', 'max', 'mean'].map((v) => ({ value: v, label: v })),
  },
  restitutionMixing: {
    label: 'Restitution mixing',
    kind: 'select',
    group: 'Contacts',
    options: ['max', 'min', 'mean'].map((v) => ({ value: v, label: v })),
  },
  warmStarting: { label: 'Warm starting', kind: 'bool', group: 'Contacts' },
  massScaling: { label: 'Mass scaling (stacks)', kind: 'bool', group: 'Contacts' },
  jointHertz: { label: 'Joint stiffness', unit: 'Hz', kind: 'number', group: 'Joints' },
  jointDampingRatio: { label: 'Joint damping ratio ζ', kind: 'number', group: 'Joints' },
  broadphase: {
    label: 'Broad phase',
    kind: 'select',
    group: 'Broad phase',
    options: [
      { value: 'sap', label: 'sort and sweep' },
      { value: 'grid', label: 'uniform grid' },
    ],
  },
  gridCellSize: { label: 'Grid cell (0: automatic)', unit: 'm', kind: 'number', group: 'Broad phase' },
  enableSleep: { label: 'Sleep', kind: 'bool', group: 'Sleep' },
  sleepTime: { label: 'Time before sleep', unit: 's', kind: 'number', group: 'Sleep' },
  sleepLinearSpeed: { label: 'Sleep speed', unit: 'm/s', kind: 'number', group: 'Sleep' },
  sleepAngularSpeed: { label: 'Sleep angular speed', unit: 'rad/s', kind: 'number', group: 'Sleep' },
  enableContinuous: { label: 'Continuous collision', kind: 'bool', group: 'Checks' },
  nanGuard: { label: 'NaN guard', kind: 'bool', group: 'Checks' },
  profile: { label: 'Profile systems', kind: 'bool', group: 'Checks' },
}
for (const [k, d] of Object.entries(SETTING_DEFS)) {
  const [top, sub] = k.split('.')
  const v = /** @type {Record<string, unknown>} */ (DEFAULT_SETTINGS)[top]
  d.def = String(sub ? /** @type {Record<string, unknown>} */ (v)[sub] : v)
}

/** the world settings a document may set, in the inspector's order (every key of DEFAULT_SETTINGS) */
