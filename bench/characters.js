/**
 * Character controller cost, headless: n characters walking back and forth over a floor with
 * steps (so the step climbing's shape casts run), with controlCharacters, against the same
 * boxes walked by setting their velocity in a plain loop. Not part of `npm run bench` and not a
 * test (timings belong to no test): run it by hand,
 *   node bench/characters.js [n=200] [steps=1200]
 */
import {
  attachPipeline,
  createPhysicsWorld,
  setCharacterInput,
  setVelocity,
  spawnBox,
  spawnCharacter,
  step,
} from '../src/index.js'
import { controlCharacters, rigidBodySystems } from '../systems/index.js'

const n = Number(process.argv[2] ?? 200)
const steps = Number(process.argv[3] ?? 1200)

/** @param {boolean} controlled */
function run(controlled) {
  const w = createPhysicsWorld()
  attachPipeline(w, controlled ? [controlCharacters, ...rigidBodySystems] : [...rigidBodySystems])
  spawnBox(w, { x: 0, y: 0.5, width: 4 * n + 40, height: 1, type: 'static' })
  const ids = []
  for (let i = 0; i < n; i++) {
    // each walks in its own 4 m lane (group −1: characters do not collide with each other)
    spawnBox(w, { x: 4 * i + 2, y: -0.1, width: 1, height: 0.2, type: 'static' })
    const o = { x: 4 * i, y: -0.8, group: -1 }
    ids.push(controlled ? spawnCharacter(w, o) : spawnBox(w, { ...o, width: 0.8, height: 1.6, friction: 0 }))
  }
  for (let k = 0; k < 60; k++) step(w)
  const t0 = performance.now()
  for (let k = 0; k < steps; k++) {
    const move = Math.floor(k / 60) % 2 === 0 ? 1 : -1
    for (const e of ids) {
      if (controlled) setCharacterInput(w, e, move)
      else setVelocity(w, e, 3 * move, w.components.Velocity.y[e])
    }
    step(w)
  }
  const perStep = (performance.now() - t0) / steps
  // the controller alone, on the world as it is now (walking into the steps: casts included)
  let alone = 0
  if (controlled) {
    const run = /** @type {(w: any, dt: number) => void} */ (controlCharacters.run)
    const t1 = performance.now()
    for (let k = 0; k < steps; k++) run(w, w.settings.dt)
    alone = (performance.now() - t1) / steps
  }
  return { perStep, alone }
}
run(true) // warm up
const plain = run(false)
const ctl = run(true)
console.log(
  `${n} characters: ${ctl.perStep.toFixed(3)} ms/step with controlCharacters (the system alone ${ctl.alone.toFixed(3)} ms, ` +
    `${((1000 * ctl.alone) / n).toFixed(2)} µs per character); the same boxes walked by setVelocity: ${plain.perStep.toFixed(3)} ms/step`,
)
