// The two games, headless: every parameter changes what it says (measured: top speed, apex,
// lives, shots, the hit a target survives, the launch speed), the on-canvas HUD and end screens
// (through a recording DrawApi), Play again by Enter and by a press on the button, the slingshot's
// aim preview against the real flight, and the game cameras' shots at phone size.
import { describe, expect, it } from 'vitest'
import { loadScene, setVelocity, step, stepN, teleport } from '../src/index.js'
import { createCamera } from '../src/render/camera.js'
import { createAudioState, createPlayContactSounds } from '../src/render/play-contact-sounds.js'
import { createFollowCamera, updateFollowCamera } from '../src/render/follow-camera.js'
import platformer from '../scenes/platformer/index.js'
import slingshot from '../scenes/slingshot/index.js'
import { SLING } from '../scenes/slingshot/level.js'
import { flightPoint } from '../scenes/slingshot/trajectory.js'
import { sceneResources } from '../scenes/resources.js'

/** @param {any} w @param {string[]} keys @param {number} n */
function hold(w, keys, n) {
  for (let i = 0; i < n; i++) {
    w.input.keys.clear()
    for (const k of keys) w.input.keys.add(k)
    step(w)
  }
  w.input.keys.clear()
}

/** A DrawApi that records the screen texts and the world circles a scene's draw() makes. */
function recorder(width = 390, height = 640) {
  /** @type {{ x: number, y: number, text: string, size: number, maxWidth: number }[]} */
  const texts = []
  /** @type {[number, number][]} */
  const dots = []
  /** @type {import('../src/scene.js').DrawApi} */
  const d = {
    line() {},
    circle(x, y) {
      dots.push([x, y])
    },
    ring() {},
    polygon() {},
    text() {},
    screenText(x, y, text, style = {}) {
      texts.push({ x, y, text, size: style.size ?? 16, maxWidth: style.maxWidth ?? Number.POSITIVE_INFINITY })
    },
    screenRect() {},
    screen: { x: 0, y: 0, width, height },
  }
  return { d, texts, dots }
}

/** @param {any} w @param {import('../src/scene.js').Scene} scene */
function drawn(w, scene) {
  const r = recorder()
  scene.draw?.(w, r.d)
  return r
}

/** Press the pointer at canvas px (x, y) for one step, then release. @param {any} w @param {number} x @param {number} y */
function tapAt(w, x, y) {
  w.input.pointerPx = x
  w.input.pointerPy = y
  w.input.pointerDown = true
  w.input.taps.add('pointer')
  step(w)
  w.input.pointerDown = false
  step(w)
}

describe('platformer parameters', () => {
  /** top speed walking right on the flat far ground @param {number} walkSpeed */
  const topSpeed = (walkSpeed) => {
    const w = loadScene(platformer, { params: { walkSpeed } })
    const p = sceneResources(w).platformer.player
    teleport(w, p, { x: 18.5, y: -0.75 })
    hold(w, [], 20)
    let top = 0
    for (let i = 0; i < 50; i++) {
      hold(w, ['ArrowRight'], 1)
      top = Math.max(top, w.components.Velocity.x[p])
    }
    return top
  }
  /** apex of a jump from standing, above the take-off point @param {number} jumpHeight */
  const apex = (jumpHeight) => {
    const w = loadScene(platformer, { params: { jumpHeight } })
    const p = sceneResources(w).platformer.player
    hold(w, [], 30)
    const y0 = w.components.Position.y[p]
    let top = y0
    hold(w, ['Space'], 1)
    for (let i = 0; i < 150; i++) {
      step(w)
      top = Math.min(top, w.components.Position.y[p])
    }
    return y0 - top
  }

  it('walk speed: the measured top speed is the slider value (2, 4, 9, 12 m/s) within 2 %', () => {
    for (const v of [2, 4, 9, 12]) expect(Math.abs(topSpeed(v) - v) / v, `walk speed ${v}`).toBeLessThan(0.02)
  })

  it('jump height: the measured apex is the slider value (1.5, 2, 3, 4 m) within 4 %', () => {
    for (const h of [1.5, 2, 3, 4]) expect(Math.abs(apex(h) - h) / h, `jump height ${h}`).toBeLessThan(0.04)
  })

  it('lives: that many falls end the game (the game-over screen), one fewer does not', () => {
    for (const lives of [1, 4]) {
      const w = loadScene(platformer, { params: { lives } })
      const L = sceneResources(w).platformer
      for (let k = 1; k <= lives; k++) {
        expect(L.over, `lives ${lives}, before fall ${k}`).toBe(false)
        teleport(w, L.player, { x: 15, y: 4 })
        setVelocity(w, L.player, 0, 0)
        hold(w, [], 90)
      }
      expect(L.over, `lives ${lives}`).toBe(true)
    }
  })
})

describe('platformer HUD and end screens', () => {
  it('draws score, lives and coins on the canvas; the win screen, then Play again by a press on its button', () => {
    const w = loadScene(platformer, { params: { lives: 5 } })
    const L = sceneResources(w).platformer
    hold(w, ['ArrowRight'], 60) // the first coin
    let bar = drawn(w, platformer).texts.map((t) => t.text)
    expect(bar).toContain('Score 1   Lives 5   Coins 1/6')
    teleport(w, L.player, { x: 29, y: -0.75 })
    hold(w, ['ArrowRight'], 90)
    expect(L.won).toBe(true)
    const end = drawn(w, platformer)
    bar = end.texts.map((t) => t.text)
    expect(bar).toContain('YOU WIN')
    expect(bar).toContain('Play again')
    // every text is given a width that fits the 390 px canvas
    for (const t of end.texts) expect(t.maxWidth, t.text).toBeLessThanOrEqual(390 - 32)
    // the player stands still on the win screen
    hold(w, ['ArrowLeft'], 30)
    expect(w.components.Velocity.x[L.player]).toBe(0)
    // a press away from the button does nothing; on it, the level starts again
    const b = /** @type {{ x: number, y: number, width: number, height: number }} */ (
      sceneResources(w).endButton
    )
    tapAt(w, b.x - 20, b.y - 20)
    expect(L.won).toBe(true)
    tapAt(w, b.x + b.width / 2, b.y + b.height / 2)
    expect(L.won).toBe(false)
    expect(L.restarts).toBe(1)
    expect(L.score).toBe(0)
  })

  it('out of lives: the game-over screen holds the fresh level still until Enter', () => {
    const w = loadScene(platformer, { params: { lives: 1 } })
    const L = sceneResources(w).platformer
    hold(w, ['ArrowRight'], 60)
    teleport(w, L.player, { x: 15, y: 4 })
    hold(w, [], 90)
    expect(L.over).toBe(true)
    expect(drawn(w, platformer).texts.map((t) => t.text)).toContain('GAME OVER')
    const x0 = w.components.Position.x[L.player]
    hold(w, ['ArrowRight'], 30)
    expect(w.components.Position.x[L.player]).toBeCloseTo(x0, 6)
    w.input.taps.add('Enter')
    step(w)
    expect(L.over).toBe(false)
    hold(w, ['ArrowRight'], 30)
    expect(w.components.Position.x[L.player]).toBeGreaterThan(x0 + 1)
  })

  it('the camera follows the player, at least 30 px tall on a phone, inside the level', () => {
    const w = loadScene(platformer)
    const L = sceneResources(w).platformer
    const cam = createCamera(390, 844)
    const fc = createFollowCamera()
    const inset = { top: 175, bottom: 130 } // the phone's HUD strip and the toolbar with the touch pad
    const free = { width: 390, height: 844 - 175 - 130 }
    const frame = (snap = false) => {
      const shot = /** @type {import('../src/render/follow-camera.js').CameraShot} */ (
        platformer.camera?.(w, free)
      )
      updateFollowCamera(fc, cam, snap ? { ...shot, snap } : shot, 1 / 60, inset)
    }
    frame()
    expect(cam.scale * 1.4).toBeGreaterThanOrEqual(30)
    const px = () => cam.x + cam.scale * w.components.Position.x[L.player]
    // from the far ground's start to the goal: 12.5 m at 6 m/s
    teleport(w, L.player, { x: 18.6, y: -0.75 })
    frame(true) // (the test's teleport is a cut)
    for (let i = 0; i < 200; i++) {
      hold(w, ['ArrowRight'], 1)
      frame()
      expect(px()).toBeGreaterThan(0)
      expect(px()).toBeLessThan(390)
    }
    // it walked to the goal: the camera went with it (the level's left end is far out of view)
    expect(L.won).toBe(true)
    expect(cam.x + cam.scale * -5).toBeLessThan(-500)
  })
})

/**
 * Press on the ball, pull it back by (px, py), hold it there one step, release. Returns the
 * launch velocity the HUD promised while aiming.
 * @param {any} w @param {number} px @param {number} py
 */
function shoot(w, px, py, release = true) {
  const input = w.input
  input.pointerX = SLING.x
  input.pointerY = SLING.y
  input.pointerDown = true
  step(w)
  input.pointerX = SLING.x - px
  input.pointerY = SLING.y - py
  step(w)
  const m = /** @type {Record<string, number>} */ (slingshot.metrics?.(w))
  if (release) {
    input.pointerDown = false
    step(w)
  }
  return m
}

describe('slingshot parameters', () => {
  it('shots: that many launches, then the level is over', () => {
    for (const shots of [1, 3]) {
      const w = loadScene(slingshot, { params: { shots } })
      const G = sceneResources(w).slingshot
      stepN(w, 30)
      for (let k = 0; k < shots; k++) {
        expect(G.phase, `shots ${shots}, shot ${k + 1}`).toBe('ready')
        shoot(w, 2 * Math.cos(Math.PI / 4), -2 * Math.sin(Math.PI / 4)) // far over the tower
        stepN(w, 900)
      }
      expect(G.phase, `shots ${shots}`).toBe('over')
      expect(drawn(w, slingshot).texts.map((t) => t.text)).toContain('OUT OF SHOTS')
    }
  })

  it('launch speed per m of pull: the ball leaves at launchGain × pull (1 m pull: 5, 11, 20 m/s)', () => {
    for (const launchGain of [5, 11, 20]) {
      const w = loadScene(slingshot, { params: { launchGain } })
      const G = sceneResources(w).slingshot
      stepN(w, 30)
      shoot(w, 1, 0)
      const V = w.components.Velocity
      const e = G.projectile
      expect(Math.hypot(V.x[e], V.y[e]), `gain ${launchGain}`).toBeCloseTo(launchGain, 1)
    }
  })

  it('target strength: a hit harder than the slider destroys a target, a softer one does not', () => {
    // the same shot into the tower: its hardest begin impulse on a target is what decides
    /** @param {number} strength */
    const destroyed = (strength) => {
      const w = loadScene(slingshot, { params: { strength, shots: 1 } })
      stepN(w, 30)
      const G = sceneResources(w).slingshot
      // straight at the target behind the tower along the ground: x = 10.2
      shoot(w, 2, 0.05)
      stepN(w, 240)
      return 2 - G.targetsLeft
    }
    expect(destroyed(0.1)).toBeGreaterThan(0)
    expect(destroyed(50)).toBe(0)
  })
})

describe('slingshot HUD, camera and aim preview', () => {
  it('the preview dots are the flight: the first second within 3 cm, until the first contact', () => {
    const w = loadScene(slingshot)
    const G = sceneResources(w).slingshot
    stepN(w, 30)
    const pull = [1.6, -0.9] // up and back: a high arc, clear of the tower for over a second
    shoot(w, pull[0], pull[1], false)
    const { dots } = drawn(w, slingshot)
    expect(dots.length).toBeGreaterThan(10)
    const vx = G.rules.launchGain * G.pullX,
      vy = G.rules.launchGain * G.pullY
    // the dots drawn are points of the closed-form arc
    const p = { x: 0, y: 0 }
    flightPoint(vx, vy, 0, 9.81, 1 / 30, p)
    expect(dots[0][0]).toBeCloseTo(p.x, 9)
    expect(dots[0][1]).toBeCloseTo(p.y, 9)
    // release and fly: the release step puts the ball at the sling and moves it one step
    w.input.pointerDown = false
    const e = G.projectile
    const dt = w.settings.dt
    let worst = 0
    let steps = 0
    for (let k = 1; k <= 60; k++) {
      step(w)
      if (w.events.begin.count > 0) break
      flightPoint(vx, vy, 0, 9.81, k * dt, p)
      worst = Math.max(worst, Math.hypot(w.components.Position.x[e] - p.x, w.components.Position.y[e] - p.y))
      steps = k
    }
    expect(steps).toBe(60) // a whole second before the first contact
    expect(worst).toBeLessThan(0.03)
  })

  it('draws score, shots and targets; the cleared screen plays again on Enter with the full shots', () => {
    const w = loadScene(slingshot, { params: { shots: 4 } })
    const G = sceneResources(w).slingshot
    expect(drawn(w, slingshot).texts.map((t) => t.text)).toContain('Score 0   Shots 4   Targets 2')
    stepN(w, 30)
    // the targets destroyed by hand: the level is cleared
    G.C.Target.strength.fill(-1)
    for (const t of G.targets) setVelocity(w, t, 0, -3)
    stepN(w, 60)
    expect(G.phase).toBe('won')
    const texts = drawn(w, slingshot).texts.map((t) => t.text)
    expect(texts).toContain('LEVEL CLEARED')
    expect(texts).toContain('Play again')
    w.input.taps.add('Enter')
    step(w)
    expect(G.phase).toBe('ready')
    expect(G.shots).toBe(4)
    expect(G.targetsLeft).toBe(2)
    expect(G.score).toBe(0)
    // and it plays: a launch flies
    stepN(w, 30)
    shoot(w, 2, 0.3)
    expect(G.phase).toBe('flying')
  })

  it('on a phone: the whole level first, the sling while aiming (a full pull well inside), the ball in flight, then the tower large', () => {
    const w = loadScene(slingshot)
    const G = sceneResources(w).slingshot
    const free = { width: 390, height: 540 }
    const inset = { top: 175, bottom: 130 }
    const cam = createCamera(390, 844)
    const fc = createFollowCamera()
    const frame = () =>
      updateFollowCamera(
        fc,
        cam,
        /** @type {import('../src/render/follow-camera.js').CameraShot} */ (slingshot.camera?.(w, free)),
        1 / 60,
        inset,
      )
    const sx = (/** @type {number} */ x) => cam.x + cam.scale * x
    // at the start the whole level, sling to tower (the scene's declared view)
    frame()
    expect(sx(SLING.x - 2)).toBeGreaterThanOrEqual(0)
    expect(sx(10.6)).toBeLessThanOrEqual(390)
    // while aiming, the sling: a full pull 2 m straight back keeps the ball (and the finger) 40 px in
    stepN(w, 200)
    frame()
    shoot(w, 2, 0, false)
    expect(G.phase).toBe('aiming')
    for (let i = 0; i < 120; i++) frame()
    expect(sx(SLING.x - 2)).toBeGreaterThan(40)
    expect(sx(SLING.x - 2)).toBeLessThan(390 - 40)
    // the flight: the camera keeps the ball on screen
    w.input.pointerDown = false
    const e = G.projectile
    for (let i = 0; i < 90 && G.phase === 'flying'; i++) {
      step(w)
      frame()
      if (i > 20) {
        expect(sx(w.components.Position.x[e])).toBeGreaterThan(0)
        expect(sx(w.components.Position.x[e])).toBeLessThan(390)
      }
    }
    // the turn over, the tower: its 2.9 m of crates and targets at least 150 px tall (56 before)
    for (let i = 0; i < 900 && G.turnEnd === 0; i++) step(w)
    expect(G.turnEnd).toBeGreaterThan(0)
    for (let i = 0; i < 60; i++) frame()
    expect(cam.scale * 2.9).toBeGreaterThan(150)
    expect(sx(8)).toBeGreaterThan(0)
    expect(sx(8)).toBeLessThan(390)
  })
})

describe('game sounds', () => {
  /** A stand-in AudioContext that counts the oscillators started. */
  function fakeAudio() {
    const node = () => ({
      connect() {},
      start() {},
      stop() {},
      gain: { value: 0, setValueAtTime() {}, exponentialRampToValueAtTime() {} },
      frequency: { value: 0, setValueAtTime() {}, exponentialRampToValueAtTime() {} },
      type: '',
    })
    let oscillators = 0
    const ctx = {
      currentTime: 0,
      destination: {},
      createGain: node,
      createBiquadFilter: node,
      createBufferSource: node,
      createOscillator: () => {
        oscillators++
        return node()
      },
    }
    const audio = createAudioState()
    audio.muted = false
    audio.ctx = /** @type {any} */ (ctx)
    return { audio, count: () => oscillators }
  }

  it('a coin and the goal cue sounds, which the gallery audio plays when unmuted and drops when muted', () => {
    const on = fakeAudio()
    const w = loadScene(platformer, { extraSystems: [createPlayContactSounds(on.audio)] })
    const L = sceneResources(w).platformer
    const heard = []
    for (let i = 0; i < 60; i++) {
      const before = on.audio.played
      hold(w, ['ArrowRight'], 1)
      if (on.audio.played > before) heard.push(i)
    }
    expect(L.score).toBe(1)
    expect(heard.length).toBeGreaterThan(0) // the coin's chime
    expect(on.count()).toBeGreaterThan(0)
    expect(sceneResources(w).soundCues).toEqual([]) // played and emptied
    teleport(w, L.player, { x: 29, y: -0.75 })
    const before = on.audio.played
    hold(w, ['ArrowRight'], 90)
    expect(L.won).toBe(true)
    expect(on.audio.played).toBeGreaterThan(before) // the win
    // muted (the default): nothing plays, and the cues do not pile up
    const off = fakeAudio()
    off.audio.muted = true
    const m = loadScene(platformer, { extraSystems: [createPlayContactSounds(off.audio)] })
    hold(m, ['ArrowRight'], 60)
    expect(sceneResources(m).platformer.score).toBe(1)
    expect(off.count()).toBe(0)
    expect(sceneResources(m).soundCues).toEqual([])
  })

  it('headless (no audio system) the scenes keep at most one step of cues', () => {
    const w = loadScene(platformer)
    hold(w, ['ArrowRight'], 60)
    expect(sceneResources(w).platformer.score).toBe(1)
    expect((sceneResources(w).soundCues ?? []).length).toBeLessThanOrEqual(1)
  })
})
