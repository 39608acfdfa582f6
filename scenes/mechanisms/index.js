/**
 * A board of mechanisms, each on the joints it is named for: a wheel turned by a revolute motor
 * drives a piston on a prismatic joint through a rod (a slider-crank, checked against its
 * closed form), a conveyor belt (a surface with a tangent speed) carries crates through a
 * one-way flap door (a hinge with limits) onto a bridge of breakable joints, which gives way
 * when the crates (or a dropped weight) load one joint past its break force; the panel names the
 * joint that broke and the force that broke it.
 */
import {
  defineActions,
  defineScene,
  defineSystem,
  jointForce,
  jointMotorTorque,
  Phase,
  resourceState,
  spawnBox,
  spawnCircle,
  wasActionPressed,
} from 'bitphys'
import { rigidBodySystems, updateActions } from 'bitphys/systems'
import { sceneResources } from '../resources.js'
import { spawnBridge } from './bridge.js'
import { pistonPosition, spawnCrank } from './crank.js'
import { feedCrates } from './crates.js'
import { spawnFlap } from './flap.js'

const DEG = 180 / Math.PI

/** B drops a 40 kg ball on the bridge; the bridge's joint forces and breaks are read each step. */
const watchBridge = defineSystem({
  name: 'watchBridge',
  phase: Phase.Events,
  run(world) {
    const M = sceneResources(world).mechanisms
    if (wasActionPressed(world, 'drop')) {
      spawnCircle(world, { x: 6.3, y: -6, radius: 0.4, mass: 40, color: 0x546e7a })
      M.drops++
    }
    const ev = world.events.jointBreak
    for (let i = 0; i < ev.count; i++) {
      const k = M.bridge.joints.indexOf(ev.joint[i])
      if (k < 0) continue
      M.bridge.joints.splice(k, 1, -1)
      if (M.broken < 0) {
        M.broken = k
        M.brokenForce = ev.force[i]
      }
      M.breaks++
    }
    let most = 0
    for (const j of M.bridge.joints) {
      if (j < 0) continue
      const f = jointForce(world, j, M.force)
      most = Math.max(most, Math.hypot(f.x, f.y))
    }
    M.mostLoaded = most
  },
})

export default defineScene({
  id: 'mechanisms',
  state: resourceState('mechanisms'),
  title: 'Mechanisms',
  description:
    'A crank and piston on revolute and prismatic joints, a conveyor belt, a one-way door on a limited hinge and a bridge of breakable joints that gives way under load.',
  hint: 'Crates ride the belt through the door onto the bridge. B drops a heavy weight on the bridge; drag anything. Reset rebuilds the bridge.',
  systems: [updateActions, feedCrates, ...rigidBodySystems, watchBridge],
  settings: { dt: 1 / 60, substeps: 4 },
  claimKeys: ['KeyB'],
  touchControls: [{ key: 'KeyB', label: 'drop' }],
  params: {
    crankSpeed: { value: 2, min: -8, max: 8, step: 0.5, label: 'crank motor speed (rad/s)' },
    crankTorque: { value: 300, min: 0, max: 2000, step: 50, label: 'crank motor torque (N·m)' },
    beltSpeed: { value: 2, min: -4, max: 6, step: 0.5, label: 'belt speed (m/s)' },
    interval: { value: 1.5, min: 0.3, max: 5, step: 0.1, label: 'a crate every (s)' },
    crateDensity: { value: 10, min: 1, max: 200, step: 1, label: 'crate density (kg/m²)' },
    breakForce: { value: 4000, min: 500, max: 20000, step: 100, label: 'bridge break force (N)' },
  },
  view: { minX: -11, minY: -7, maxX: 12, maxY: 3 },
  bounds: { minX: -20, minY: -40, maxX: 24, maxY: 10 },
  metricsSpec: {
    crankTorque: { label: 'crank motor torque', unit: 'N·m', digits: 1, group: 'Crank and piston' },
    pistonError: { label: 'piston from its closed form', unit: 'm', digits: 4, group: 'Crank and piston' },
    flapAngle: { label: 'door open', unit: '°', digits: 1, group: 'Door' },
    crates: { label: 'crates on the board', integer: true, group: 'Belt' },
    mostLoaded: { label: 'most-loaded bridge joint', unit: 'N', group: 'Bridge' },
    breakForce: { label: 'break force', unit: 'N', group: 'Bridge' },
    broken: { label: 'first joint to break (from the left)', group: 'Bridge' },
    brokenForce: { label: 'its force when it broke', unit: 'N', group: 'Bridge' },
  },
  plots: [{ title: 'Bridge load', unit: 'N', series: ['mostLoaded', 'breakForce'] }],
  setup(world, p) {
    defineActions(world, { drop: ['KeyB'] })
    const ground = { type: /** @type {const} */ ('static'), color: 0x607d8b }
    spawnBox(world, { ...ground, x: 0.5, y: 2.5, width: 24, height: 1 }) // the floor (and the pit's)
    spawnBox(world, { ...ground, x: -11, y: -2, width: 0.6, height: 9 }) // walls at both ends
    spawnBox(world, { ...ground, x: 12, y: -2, width: 0.6, height: 9 })
    // the belt: its top surface moves right at beltSpeed (a tangent speed, clockwise on screen)
    spawnBox(world, {
      ...ground,
      x: -3.5,
      y: -1.8,
      width: 13,
      height: 0.4,
      tangentSpeed: p.beltSpeed,
      color: 0x455a64,
    })
    // the belt ends over the bridge's middle, 1.6 m above it: the crates drop onto it and pile up
    const crank = spawnCrank(world, { x: -8, y: 0.8, speed: p.crankSpeed, torque: p.crankTorque })
    const door = spawnFlap(world, { x: -4, y: -3.8, length: 1.5 })
    const bridge = spawnBridge(world, {
      x0: 0.5,
      x1: 7.5,
      y: -0.4,
      floorY: 2,
      planks: 10,
      breakForce: p.breakForce,
    })
    sceneResources(world).mechanisms = {
      crank,
      door,
      bridge,
      crates: [],
      spawn: { x: -9.6, y: -2.35 },
      interval: p.interval,
      crateDensity: p.crateDensity,
      clock: 0,
      made: 0,
      removed: 0,
      drops: 0,
      broken: -1,
      brokenForce: 0,
      breaks: 0,
      mostLoaded: 0,
      force: { x: 0, y: 0, torque: 0 },
    }
  },
  metrics(world) {
    const M = sceneResources(world).mechanisms
    const piston = pistonPosition(world, M.crank)
    return {
      crankTorque: jointMotorTorque(world, M.crank.motor),
      pistonError: Math.abs(piston.actual - piston.expected),
      flapAngle: -world.components.Angle.value[M.door.flap] * DEG,
      crates: M.crates.length,
      mostLoaded: M.mostLoaded,
      breakForce: M.bridge.breakForce,
      broken: M.broken < 0 ? 'none' : `joint ${M.broken + 1} of ${M.bridge.joints.length}`,
      brokenForce: M.brokenForce,
    }
  },
})
