/**
 * p2-es adapter (the maintained ES-module fork of p2.js). SI units; gravity is a vector, so the
 * y-down geometry is built as is. p2 takes a body's mass, not a density: mass = density × area,
 * inertia from the shape. Linear and angular damping (default 0.1) are set to 0. Solver: p2's
 * defaults (Gauss–Seidel, 10 iterations, SPOOK stiffness 1e6 and relaxation 4 for contacts and
 * constraints; SAP broad phase; island split), one world.step(dt) per step; sleeping off
 * (NO_SLEEPING). Contact materials per pair with friction sqrt(a·b) and restitution max, as in
 * bitphys.
 */
import * as p2 from 'p2-es'
import pkg from '../package.json' with { type: 'json' }
import { fmtDt, fmtSplit } from './format.js'

/** @type {import('./bitphys.js').EngineAdapter} */
export const p2Adapter = {
  name: 'p2-es',
  version: pkg.dependencies['p2-es'],
  describe: (o) =>
    `dt ${fmtDt(o.dt)}, ${fmtSplit(o.split)} (world.step(h), fixed), SI units, GS solver 10 iterations (default), damping 0, sleeping ${o.sleep ? 'on' : 'off'}`,
  async init() {},
  build(desc, o = {}) {
    const split = o.split ?? 1
    const h = (o.dt ?? 1 / 60) / split
    const world = new p2.World({ gravity: [desc.gravity.x, desc.gravity.y] })
    world.sleepMode = o.sleep ? p2.World.ISLAND_SLEEPING : p2.World.NO_SLEEPING
    /** @type {Map<string, p2.Material>} */
    const materials = new Map()
    /** @type {{m: p2.Material, f: number, e: number}[]} */
    const list = []
    /** @param {number} f @param {number} e */
    const material = (f, e) => {
      const key = `${f}/${e}`
      let m = materials.get(key)
      if (!m) {
        m = new p2.Material()
        for (const other of [...list, { m, f, e }]) {
          world.addContactMaterial(
            new p2.ContactMaterial(m, other.m, {
              friction: Math.sqrt(f * other.f),
              restitution: Math.max(e, other.e),
            }),
          )
        }
        list.push({ m, f, e })
        materials.set(key, m)
      }
      return m
    }
    const ground = new p2.Body({ type: p2.Body.STATIC, position: [0, 0] })
    world.addBody(ground)
    const bodies = desc.bodies.map((b) => {
      const area = b.shape === 'box' ? (b.w ?? 1) * (b.h ?? 1) : Math.PI * (b.r ?? 0.5) ** 2
      const body = new p2.Body({
        type: b.isStatic ? p2.Body.STATIC : p2.Body.DYNAMIC,
        mass: b.isStatic ? 0 : b.density * area,
        position: [b.x, b.y],
        angle: b.angle ?? 0,
        damping: 0,
        angularDamping: 0,
      })
      const shapeOpts = {
        material: material(b.friction, b.restitution),
        collisionGroup: b.noCollide ? 2 : 1,
        collisionMask: b.noCollide ? ~2 : -1,
      }
      body.addShape(
        b.shape === 'box'
          ? new p2.Box({ width: b.w ?? 1, height: b.h ?? 1, ...shapeOpts })
          : new p2.Circle({ radius: b.r ?? 0.5, ...shapeOpts }),
      )
      world.addBody(body)
      return body
    })
    /** @param {number} i */
    const body = (i) => (i < 0 ? ground : bodies[i])
    for (const j of desc.joints) {
      if (j.type === 'revolute') {
        world.addConstraint(new p2.RevoluteConstraint(body(j.a), body(j.b), { worldPivot: [j.x, j.y] }))
      } else {
        const A = j.a < 0 ? { x: 0, y: 0 } : desc.bodies[j.a]
        const B = desc.bodies[j.b]
        world.addConstraint(
          new p2.DistanceConstraint(body(j.a), body(j.b), {
            distance: j.length,
            localAnchorA: [j.ax - A.x, j.ay - A.y],
            localAnchorB: [j.bx - B.x, j.by - B.y],
          }),
        )
      }
    }
    return {
      world,
      step: () => {
        for (let k = 0; k < split; k++) world.step(h)
      },
      read(out) {
        for (let i = 0; i < bodies.length; i++) {
          const b = bodies[i]
          out[6 * i] = b.position[0]
          out[6 * i + 1] = b.position[1]
          out[6 * i + 2] = b.angle
          out[6 * i + 3] = b.velocity[0]
          out[6 * i + 4] = b.velocity[1]
          out[6 * i + 5] = b.angularVelocity
        }
      },
      dispose() {
        world.clear()
      },
    }
  },
}
