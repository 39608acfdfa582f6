/**
 * The gallery's controls and pointer, on the pendulum scene: pause stops the simulation clock,
 * '.' advances exactly one dt, R restores the initial state, pressing on a body sets
 * world.input.dragTarget and the pointer fields, pressing on empty space pans. Then, on any
 * scene that lists the pointer-joint system dragPointer, dragging a body moves it.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest'
import { SCENES, getScene } from '../../scenes/index.js'
import { loadScene } from '../../src/scene.js'
import { launchBrowser, openScene, waitForScene, waitFrames } from './harness.js'

/** @type {import('playwright-core').Browser} */
let browser
const baseUrl = inject('baseUrl')

beforeAll(async () => {
  browser = await launchBrowser()
})
afterAll(async () => {
  await browser?.close()
})

/** @param {import('playwright-core').Page} page */
const sim = (page) =>
  page.evaluate(() => {
    const b = /** @type {any} */ (window).__bitphys
    const w = b.world
    const c = w.components
    const bodies = [...w.q.bodies.dense].map((e) => [e, c.Position.x[e], c.Position.y[e], c.Angle.value[e]])
    return { time: w.time, steps: w.stepCount, dt: w.settings.dt, paused: b.loop.paused, bodies }
  })

/**
 * Canvas CSS px of a world point → page coordinates for page.mouse.
 * @param {import('playwright-core').Page} page @param {number} x @param {number} y
 */
const pagePoint = (page, x, y) =>
  page.evaluate(
    ([wx, wy]) => {
      const b = /** @type {any} */ (window).__bitphys
      const r = b.app.canvas.getBoundingClientRect()
      const [sx, sy] = b.toScreen(wx, wy)
      return { x: r.left + sx, y: r.top + sy }
    },
    [x, y],
  )

describe('pendulum: pause, step, reset, pointer', () => {
  it('Space pauses the clock, "." steps exactly one dt, R restores the initial state', async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'pendulum')
    try {
      await waitFrames(page, 20)
      await page.keyboard.press('Space')
      const a = await sim(page)
      expect(a.paused).toBe(true)
      expect(a.time).toBeGreaterThan(0)
      await waitFrames(page, 20)
      const b = await sim(page)
      expect(b.time, 'paused: world.time constant while frames render').toBe(a.time)
      expect(b.bodies).toEqual(a.bodies)

      await page.keyboard.press('.')
      const c = await sim(page)
      expect(c.time).toBe(a.time + a.dt)
      expect(c.steps).toBe(a.steps + 1)
      expect(c.paused).toBe(true)
      await page.keyboard.press('.')
      await page.keyboard.press('.')
      const d = await sim(page)
      expect(d.steps).toBe(a.steps + 3)
      expect(d.time).toBeCloseTo(a.time + 3 * a.dt, 12)

      // the initial state, built headless from the same scene file
      const fresh = loadScene(await getScene('pendulum'))
      const P = fresh.components.Position,
        A = fresh.components.Angle
      const initial = [...fresh.q.bodies.dense].map((e) => [e, P.x[e], P.y[e], A.value[e]])
      expect(d.bodies, 'the bob has moved away from its release point').not.toEqual(initial)

      await page.keyboard.press('KeyR')
      const r = await sim(page)
      expect(r.time).toBe(0)
      expect(r.steps).toBe(0)
      expect(r.paused, 'reset keeps the pause state').toBe(true)
      expect(r.bodies.length).toBe(initial.length)
      for (let i = 0; i < initial.length; i++) {
        expect(r.bodies[i][0]).toBe(initial[i][0])
        for (let k = 1; k < 4; k++) expect(r.bodies[i][k]).toBeCloseTo(initial[i][k], 12)
      }
      await waitFrames(page, 5)
      expect((await sim(page)).time).toBe(0)
      // reloads free the old world's display objects: one render layer and one debug layer, and
      // one display object per drawable entity
      await page.keyboard.press('KeyR')
      await page.keyboard.press('KeyR')
      await waitFrames(page, 3)
      const layers = await page.evaluate(() => {
        const b = /** @type {any} */ (window).__bitphys
        const labels = b.app.stage.children.map((/** @type {any} */ c) => c.label)
        const R = b.world.resources.render
        return {
          render: labels.filter((/** @type {string} */ l) => l === 'bitphys-render').length,
          debug: labels.filter((/** @type {string} */ l) => l === 'debug-draw').length,
          objects: R.objs.filter((/** @type {any} */ o) => o !== null).length,
          renderables: R.renderables.dense.length,
        }
      })
      expect(layers).toEqual({
        render: 1,
        debug: 1,
        objects: layers.renderables,
        renderables: layers.renderables,
      })
      expect(layers.renderables).toBeGreaterThan(0)
      // resume runs again
      await page.keyboard.press('Space')
      await waitFrames(page, 10)
      expect((await sim(page)).time).toBeGreaterThan(0)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })

  it('pressing on the bob sets world.input.dragTarget, moving updates the pointer, release clears it', async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'pendulum')
    try {
      await page.keyboard.press('Space')
      const { bob, x, y } = await page.evaluate(() => {
        const w = /** @type {any} */ (window).__bitphys.world
        const e = w.resources.pendulum.bob
        return { bob: e, x: w.components.Position.x[e], y: w.components.Position.y[e] }
      })
      const p = await pagePoint(page, x, y)
      await page.mouse.move(p.x, p.y)
      await page.mouse.down()
      const down = await page.evaluate(() => ({
        .../** @type {any} */ (window).__bitphys.world.input,
        keys: 0,
      }))
      expect(down.dragTarget).toBe(bob)
      expect(down.pointerDown).toBe(true)
      expect(down.pointerX).toBeCloseTo(x, 1)
      expect(down.pointerY).toBeCloseTo(y, 1)
      const scale = await page.evaluate(() => /** @type {any} */ (window).__bitphys.camera.scale)
      await page.mouse.move(p.x + 60, p.y - 30, { steps: 4 })
      const moved = await page.evaluate(() => ({
        .../** @type {any} */ (window).__bitphys.world.input,
        keys: 0,
      }))
      expect(moved.dragTarget).toBe(bob)
      expect(moved.pointerPx - down.pointerPx).toBeCloseTo(60, 3)
      expect(moved.pointerX - down.pointerX).toBeCloseTo(60 / scale, 6)
      expect(moved.pointerY - down.pointerY).toBeCloseTo(-30 / scale, 6)
      await page.mouse.up()
      const up = await page.evaluate(() => ({
        .../** @type {any} */ (window).__bitphys.world.input,
        keys: 0,
      }))
      expect(up.dragTarget).toBe(0)
      expect(up.pointerDown).toBe(false)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })

  it('a parameter typed into the panel reloads the scene with it; sound starts muted', async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'pendulum')
    try {
      expect(await page.evaluate(() => /** @type {any} */ (window).__bitphys.audio.muted)).toBe(true)
      await waitFrames(page, 20)
      const before = await sim(page)
      expect(before.time).toBeGreaterThan(0)
      const field = page.locator('.tp-lblv', { hasText: 'rod length' }).locator('input')
      await field.fill('3.5')
      await field.press('Enter')
      await page.waitForFunction(() => /** @type {any} */ (window).__bitphys.world.params.length === 3.5)
      const p = await page.evaluate(() => {
        const w = /** @type {any} */ (window).__bitphys.world
        return { L: w.components.Pendulum.length[w.resources.pendulum.bob], t: w.time }
      })
      expect(p.L).toBe(3.5)
      expect(p.t, 'the reloaded world starts again from t = 0').toBeLessThan(before.time)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })

  it('pressing on empty space pans the camera instead; the wheel zooms about the pointer', async () => {
    const { page, errors } = await openScene(browser, baseUrl, 'pendulum')
    try {
      const cam0 = await page.evaluate(() => ({ .../** @type {any} */ (window).__bitphys.camera }))
      // far from the pivot, rod and bob: the lower left of the canvas (the camera frames the
      // pendulum's swing, so a fixed world point could be off screen)
      const box = /** @type {{ x: number, y: number, width: number, height: number }} */ (
        await page.locator('#canvas-host canvas').boundingBox()
      )
      const p = { x: box.x + 30, y: box.y + box.height - 120 }
      await page.mouse.move(p.x, p.y)
      await page.mouse.down()
      expect(await page.evaluate(() => /** @type {any} */ (window).__bitphys.world.input.dragTarget)).toBe(0)
      await page.mouse.move(p.x + 40, p.y + 25, { steps: 5 })
      await page.mouse.up()
      const cam1 = await page.evaluate(() => ({ .../** @type {any} */ (window).__bitphys.camera }))
      expect(cam1.x - cam0.x).toBeCloseTo(40, 6)
      expect(cam1.y - cam0.y).toBeCloseTo(25, 6)
      await page.mouse.wheel(0, -200)
      await page.waitForFunction((s) => /** @type {any} */ (window).__bitphys.camera.scale > s, cam1.scale)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })
})

// --- dragging with the physics side's pointer joint --------------------------------------------

const entries = await Promise.all(
  SCENES.map(async (s) => ({ id: s.id, systems: (await s.load()).default.systems.map((x) => x.name) })),
)
const dragScene = entries.find((s) => s.systems.includes('dragPointer'))

describe('routes', () => {
  it('#/<id> opens that scene, the picker links navigate, the back button returns, unknown ids fall back', async () => {
    const [first, second] = SCENES
    const { page, errors } = await openScene(browser, baseUrl, 'no-such-scene')
    try {
      // the default route (and an unknown id) opens the first registered scene, with a notice
      await waitForScene(page, first.id)
      expect(new URL(page.url()).hash).toBe(`#/${first.id}`)
      expect(await page.locator('#notice').textContent()).toContain('no-such-scene')
      if (second) {
        await page.locator(`#scene-list a[data-id="${second.id}"]`).click()
        await waitForScene(page, second.id)
        expect(await page.locator(`#scene-list a[aria-current="page"]`).getAttribute('data-id')).toBe(
          second.id,
        )
        await page.goBack()
        await waitForScene(page, first.id)
        await page.goForward()
        await waitForScene(page, second.id)
      }
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })
})

describe('a scene that takes the pointer', () => {
  const maze = SCENES.find((s) => s.id === 'maze')
  it('maze: pressing and dragging on the board feeds the joystick and does not pan', async () => {
    expect(maze, 'the maze scene is registered').toBeDefined()
    const { page, errors } = await openScene(browser, baseUrl, 'maze')
    try {
      expect(await page.evaluate(() => /** @type {any} */ (window).__bitphys.scenePointer)).toBe(true)
      const cam0 = await page.evaluate(() => ({ .../** @type {any} */ (window).__bitphys.camera }))
      const box = /** @type {{ x: number, y: number, width: number, height: number }} */ (
        await page.locator('#canvas-host canvas').boundingBox()
      )
      const x = box.x + box.width * 0.3,
        y = box.y + box.height * 0.85
      await page.mouse.move(x, y)
      await page.mouse.down()
      await page.mouse.move(x + 30, y - 20, { steps: 5 })
      const input = await page.evaluate(() => ({
        .../** @type {any} */ (window).__bitphys.world.input,
        keys: 0,
      }))
      expect(input.pointerDown).toBe(true)
      // the interaction changes the simulation: the board tilts while the pointer is held
      await waitFrames(page, 5)
      const m = await page.evaluate(() => {
        const w = /** @type {any} */ (window).__bitphys.world
        return w.scene.metrics(w)
      })
      expect(Math.abs(Number(m.tiltX)) + Math.abs(Number(m.tiltY)), 'board tilt').toBeGreaterThan(0)
      await page.mouse.up()
      const cam1 = await page.evaluate(() => ({ .../** @type {any} */ (window).__bitphys.camera }))
      expect(cam1.x).toBe(cam0.x)
      expect(cam1.y).toBe(cam0.y)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })
})

// a scene with contacts, for the sound test: bouncing balls collide all the time
const contactScene =
  entries.find((s) => s.id === 'circles') ?? entries.find((s) => s.systems.includes('detectContacts'))

describe('contact sounds', () => {
  it(`${contactScene?.id ?? '(no scene detects contacts yet)'}: unmuting in the panel plays sounds on contact begin`, async () => {
    const id = /** @type {string} */ (contactScene?.id)
    const { page, errors } = await openScene(browser, baseUrl, id)
    try {
      await waitFrames(page, 10)
      const played0 = await page.evaluate(() => /** @type {any} */ (window).__bitphys.audio.played)
      expect(played0, 'muted by default: nothing played').toBe(0)
      await page.locator('.tp-fldv_b', { hasText: 'Sound' }).click()
      await page.locator('.tp-lblv', { hasText: 'muted' }).locator('.tp-ckbv_w').click()
      expect(await page.evaluate(() => /** @type {any} */ (window).__bitphys.audio.muted)).toBe(false)
      await page.waitForFunction(() => /** @type {any} */ (window).__bitphys.audio.played > 0, null, {
        timeout: 15000,
      })
      await page.locator('.tp-lblv', { hasText: 'muted' }).locator('.tp-ckbv_w').click()
      const n = await page.evaluate(() => /** @type {any} */ (window).__bitphys.audio.played)
      await waitFrames(page, 8)
      expect(
        await page.evaluate(() => /** @type {any} */ (window).__bitphys.audio.played),
        'muted again',
      ).toBe(n)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })
})

describe('dragging a body with the pointer moves it', () => {
  it('a scene lists dragPointer (the pointer-joint system), so the drag test has something to drag', () => {
    expect(
      dragScene,
      "no scene in scenes/index.js lists the pointer-joint system 'dragPointer'",
    ).toBeDefined()
  })

  it(`${dragScene?.id ?? '(no scene lists dragPointer yet)'}: drag moves the body`, async () => {
    const id = /** @type {string} */ (dragScene?.id)
    const { page, errors } = await openScene(browser, baseUrl, id)
    try {
      await waitFrames(page, 10)
      // a dynamic body on screen, away from the canvas edges
      const target = await page.evaluate(() => {
        const b = /** @type {any} */ (window).__bitphys
        const w = b.world
        const c = w.components
        const W = b.app.canvas.clientWidth,
          H = b.app.canvas.clientHeight
        for (const e of w.q.dynamic.dense) {
          const [x, y] = b.toScreen(c.Position.x[e], c.Position.y[e])
          if (x > 120 && y > 120 && x < W - 120 && y < H - 120)
            return { e, x: c.Position.x[e], y: c.Position.y[e] }
        }
        return null
      })
      expect(target, 'a dynamic body away from the edges').not.toBeNull()
      const t = /** @type {{ e: number, x: number, y: number }} */ (target)
      const p = await pagePoint(page, t.x, t.y)
      await page.mouse.move(p.x, p.y)
      await page.mouse.down()
      expect(await page.evaluate(() => /** @type {any} */ (window).__bitphys.world.input.dragTarget)).toBe(
        t.e,
      )
      await page.mouse.move(p.x + 80, p.y - 80, { steps: 10 })
      // give the pointer joint 0.75 s of simulated time (the loop steps in real time at any fps)
      const t0 = await page.evaluate(() => /** @type {any} */ (window).__bitphys.world.time)
      await page.waitForFunction((t) => /** @type {any} */ (window).__bitphys.world.time > t + 0.75, t0)
      const after = await page.evaluate((e) => {
        const w = /** @type {any} */ (window).__bitphys.world
        return {
          x: w.components.Position.x[e],
          y: w.components.Position.y[e],
          px: w.input.pointerX,
          py: w.input.pointerY,
        }
      }, t.e)
      await page.mouse.up()
      const d0 = Math.hypot(after.px - t.x, after.py - t.y)
      const d1 = Math.hypot(after.px - after.x, after.py - after.y)
      expect(d1, 'the body follows the pointer').toBeLessThan(0.5 * d0)
      expect(errors).toEqual([])
    } finally {
      await page.close()
    }
  })
})
