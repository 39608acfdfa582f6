/**
 * The scene editor driven as a user drives it, by mouse, keyboard and touch events only (the
 * page's state is read, never written): the README's walkthrough (a static ramp tilted with the
 * rotate knob, a box, a ball named in the inspector, a revolute joint), Play proves the physics
 * ran (the ball rolled down the ramp), Stop returns to the edited world bit for bit, Save → Open
 * gives the same document (and `sim` runs the saved file), 20 edits undo and redo step by step, a
 * value the library refuses leaves the document unchanged with its message beside the field, a
 * bundled scene opens as a document, and a phone builds and moves a body by touch.
 */
import { execFileSync } from 'node:child_process'
import { mkdtempSync, readFileSync, rmSync } from 'node:fs'
import { tmpdir } from 'node:os'
import { join, resolve } from 'node:path'
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest'
import { DESKTOP, launchBrowser, openScene, PHONE, saveShot, waitFrames } from './harness.js'

/** @type {import('playwright-core').Browser} */
let browser
const baseUrl = inject('baseUrl')
const ROOT = resolve(import.meta.dirname, '../..')
/** ms: each test makes dozens of edits, each rebuilding the level's world; room for a slow machine */
const TIMEOUT = 150000

beforeAll(async () => {
  browser = await launchBrowser()
})
afterAll(async () => {
  await browser?.close()
})

/**
 * The editor on a new level (#/editor).
 * @param {{ width: number, height: number, mobile?: boolean }} size
 */
async function openEditor(size = DESKTOP) {
  const page = await browser.newPage({
    viewport: { width: size.width, height: size.height },
    deviceScaleFactor: 1,
    isMobile: size.mobile === true,
    hasTouch: size.mobile === true,
    acceptDownloads: true,
  })
  /** @type {string[]} */
  const errors = []
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text())
  })
  page.on('pageerror', (e) => errors.push(String(e)))
  await page.goto(`${baseUrl}#/editor`)
  await page.waitForFunction(() => {
    const b = /** @type {any} */ (window).__bitphys
    return b?.ready && b.editor?.state.active
  })
  return { page, errors }
}

/** the document being edited @param {import('playwright-core').Page} page */
const doc = (page) => page.evaluate(() => /** @type {any} */ (window).__bitphys.editor.state.history.doc)
/** @param {import('playwright-core').Page} page */
const selection = (page) =>
  page.evaluate(() => /** @type {string[]} */ (/** @type {any} */ (window).__bitphys.editor.state.selection))

/**
 * Page coordinates (CSS px) of the world point (x, y) m.
 * @param {import('playwright-core').Page} page @param {number} x @param {number} y
 * @returns {Promise<[number, number]>}
 */
const at = (page, x, y) =>
  page.evaluate(
    ([x, y]) => {
      const b = /** @type {any} */ (window).__bitphys
      const r = b.app.canvas.getBoundingClientRect()
      const [sx, sy] = b.toScreen(x, y)
      return /** @type {[number, number]} */ ([r.left + sx, r.top + sy])
    },
    [x, y],
  )

/**
 * Press at world a, move to world b in steps, release (mouse).
 * @param {import('playwright-core').Page} page @param {[number, number]} a @param {[number, number]} b
 */
async function drag(page, a, b) {
  const [x0, y0] = await at(page, ...a)
  const [x1, y1] = await at(page, ...b)
  await page.mouse.move(x0, y0)
  await page.mouse.down()
  await page.mouse.move(x1, y1, { steps: 4 })
  await page.mouse.up()
  await waitFrames(page, 2)
}

/** @param {import('playwright-core').Page} page @param {[number, number]} p */
async function click(page, p) {
  const [x, y] = await at(page, ...p)
  await page.mouse.click(x, y)
  await waitFrames(page, 1)
}

/**
 * Every body's pose and velocity in the world on the canvas, by document id.
 * @param {import('playwright-core').Page} page
 */
const state = (page) =>
  page.evaluate(() => {
    const b = /** @type {any} */ (window).__bitphys
    const w = b.world
    const c = w.components
    /** @type {Record<string, number[]>} */
    const out = {}
    for (const [id, e] of b.editor.state.ids) {
      if (!c.Position.x[e] && c.Position.x[e] !== 0) continue
      out[id] = [
        c.Position.x[e],
        c.Position.y[e],
        c.Angle.value[e],
        c.Velocity.x[e],
        c.Velocity.y[e],
        c.AngularVelocity.value[e],
      ]
    }
    return out
  })

/**
 * Type into the inspector's field for `key` and commit it (Enter).
 * @param {import('playwright-core').Page} page @param {string} key @param {string} text
 */
async function setField(page, key, text) {
  const f = page.locator(`#inspector [data-field="${key}"]`).first()
  await f.click()
  await f.fill(text)
  await page.keyboard.press('Enter')
  await waitFrames(page, 2)
}

/** The level of the README walkthrough: ramp, ball, box, pin. @param {import('playwright-core').Page} page */
async function buildLevel(page) {
  // a static ramp: the box tool with 'static' chosen, then the knob tilts it 15°
  await page.locator('#ed-body-type').selectOption('static')
  await page.click('#ed-box')
  await drag(page, [-6, 0], [2, 0.5])
  await page.click('#ed-select')
  let d = await doc(page)
  const ramp = d.bodies[d.bodies.length - 1]
  expect(ramp).toMatchObject({ shape: 'box', type: 'static', width: 8, height: 0.5 })
  await click(page, [-2, 0.25])
  expect(await selection(page)).toEqual([ramp.id])
  // the knob sits 28 px above the top edge's middle; drag it round the centre by +15°
  const [cx, cy] = await at(page, -2, 0.25)
  const [tx, ty] = await at(page, -2, 0)
  const kx = tx,
    ky = ty - 28
  const angle = (15 * Math.PI) / 180
  const rr = Math.hypot(kx - cx, ky - cy)
  const a0 = Math.atan2(ky - cy, kx - cx)
  await page.mouse.move(kx, ky)
  await page.mouse.down()
  for (let k = 1; k <= 8; k++) {
    const a = a0 + (angle * k) / 8
    await page.mouse.move(cx + rr * Math.cos(a), cy + rr * Math.sin(a))
  }
  await page.mouse.up()
  await waitFrames(page, 2)
  d = await doc(page)
  expect(d.bodies.find((/** @type {any} */ b) => b.id === ramp.id).angle).toBeCloseTo(angle, 12)
  // a ball above the ramp's high (left) end, named in the inspector
  await page.locator('#ed-body-type').selectOption('dynamic')
  await page.click('#ed-circle')
  await drag(page, [-5, -1.5], [-4.75, -1.5])
  d = await doc(page)
  const ball = d.bodies[d.bodies.length - 1]
  expect(ball).toMatchObject({ shape: 'circle', x: -5, y: -1.5, radius: 0.25 })
  await setField(page, 'name', 'ball')
  // a box dropped on the ramp's lower half
  await page.click('#ed-box')
  await drag(page, [0, -2], [0.5, -1.5])
  // a pendulum: a small box pinned to the world (empty space first, then the box)
  await drag(page, [4, -1], [4.5, -0.5])
  await page.locator('#ed-joint-kind').selectOption('revolute')
  await click(page, [6, -3])
  await click(page, [4.25, -0.75])
  d = await doc(page)
  expect(d.joints).toHaveLength(1)
  expect(d.joints[0]).toMatchObject({ kind: 'revolute', a: null, x: 4.25, y: -0.75 })
  await page.keyboard.press('Escape')
  await page.keyboard.press('Escape')
  return { ramp: ramp.id, ball: ball.id }
}

describe('scene editor', () => {
  it(
    'the walkthrough: build, play (the ball rolls down), stop (bit for bit), save, open, sim',
    async () => {
      const { page, errors } = await openEditor()
      const dir = mkdtempSync(join(tmpdir(), 'bitphys-editor-'))
      try {
        const { ball } = await buildLevel(page)
        const d = await doc(page)
        expect(d.bodies.find((/** @type {any} */ b) => b.id === ball).name).toBe('ball')
        saveShot('editor-desktop', await page.screenshot())
        const edited = await state(page)
        await page.keyboard.press('Space')
        await page.waitForFunction(() => /** @type {any} */ (window).__bitphys.editor.state.playing)
        // the ball rolls down the ramp: to the right and down, by more than a metre in 2 s
        await page.waitForFunction(
          () => {
            const w = /** @type {any} */ (window).__bitphys.world
            return w.time > 2
          },
          null,
          { timeout: 30000 },
        )
        const m = await page.evaluate(() => {
          const w = /** @type {any} */ (window).__bitphys.world
          return w.scene.metrics(w)
        })
        expect(m['ball.x'] - -5, 'rolled right, down the slope').toBeGreaterThan(1)
        expect(m['ball.y'] - -1.5, 'and down').toBeGreaterThan(0.2)
        await page.locator('#ed-play').click()
        await waitFrames(page, 2)
        expect(await page.evaluate(() => /** @type {any} */ (window).__bitphys.editor.state.playing)).toBe(
          false,
        )
        expect(await state(page)).toEqual(edited)
        // save → a file; open it again → the same document
        const [download] = await Promise.all([
          page.waitForEvent('download'),
          page.locator('#ed-save').click(),
        ])
        const file = join(dir, 'level.json')
        await download.saveAs(file)
        const saved = JSON.parse(readFileSync(file, 'utf8'))
        expect(saved).toEqual(d)
        await page.keyboard.press('Delete') // nothing selected: nothing changes
        await page.locator('#ed-file').setInputFiles(file)
        await page.waitForFunction(
          () => /** @type {any} */ (window).__bitphys.editor.state.source === 'level.json',
        )
        expect(await doc(page)).toEqual(d)
        // the saved level runs headless
        const out = execFileSync(process.execPath, ['bin/sim.js', file, '--seconds', '2', '--json'], {
          cwd: ROOT,
          encoding: 'utf8',
        })
        const sim = JSON.parse(out)
        expect(sim.metrics['ball.x'] - -5).toBeGreaterThan(1)
        expect(errors).toEqual([])
      } finally {
        rmSync(dir, { recursive: true, force: true })
        await page.close()
      }
    },
    TIMEOUT,
  )

  it(
    '20 edits by keyboard and mouse undo one by one to the start and redo to the end',
    async () => {
      const { page, errors } = await openEditor()
      try {
        /** @type {string[]} */
        const docs = [JSON.stringify(await doc(page))]
        const record = async () => docs.push(JSON.stringify(await doc(page)))
        await page.click('#ed-circle')
        for (let i = 0; i < 4; i++) {
          await drag(page, [-4 + 2 * i, -2], [-3.5 + 2 * i, -2])
          await record()
        }
        await page.click('#ed-select')
        await click(page, [-4, -2])
        const canvas = page.locator('#canvas-host canvas')
        await canvas.focus()
        for (const key of [
          'ArrowRight',
          'ArrowRight',
          'ArrowDown',
          'Shift+ArrowLeft',
          'ArrowUp',
          ']',
          ']',
          '[',
          '+',
          '-',
        ]) {
          await page.keyboard.press(key)
          await record()
        }
        await page.keyboard.press('Control+d')
        await record()
        await drag(page, [2, -2], [3, -3])
        await record()
        await page.keyboard.press('Delete')
        await record()
        await click(page, [0, -2])
        await page.keyboard.press('Shift+ArrowRight')
        await record()
        await setField(page, 'friction', '0.9')
        await record()
        await setField(page, 'restitution', '0.5')
        await record()
        expect(docs).toHaveLength(21)
        for (let i = 1; i < docs.length; i++)
          expect(docs[i], `edit ${i} changed the document`).not.toBe(docs[i - 1])
        for (let i = 20; i > 0; i--) {
          await page.keyboard.press('Control+z')
          expect(JSON.stringify(await doc(page)), `undo to step ${i - 1}`).toBe(docs[i - 1])
        }
        expect(await page.locator('#ed-undo').isDisabled()).toBe(true)
        for (let i = 1; i <= 20; i++) {
          if (i % 2 === 0) await page.keyboard.press('Control+Shift+z')
          else await page.locator('#ed-redo').click()
          expect(JSON.stringify(await doc(page)), `redo to step ${i}`).toBe(docs[i])
        }
        expect(errors).toEqual([])
      } finally {
        await page.close()
      }
    },
    TIMEOUT,
  )

  it(
    'a concave outline and a chain by clicking points, grouped and ungrouped from the toolbar',
    async () => {
      const { page, errors } = await openEditor()
      try {
        // an L-shaped outline, closed by a click on its first point
        await page.click('#ed-concave')
        for (const p of /** @type {[number, number][]} */ ([
          [-6, -3],
          [-4, -3],
          [-4, -2],
          [-5, -2],
          [-5, 0],
          [-6, 0],
          [-6, -3],
        ]))
          await click(page, p)
        let d = await doc(page)
        const l = d.bodies.at(-1)
        expect(l.shape).toBe('concave')
        expect(l.vertices).toHaveLength(12)
        // terrain: an open chain of three points, ended with Enter
        await page.click('#ed-chain')
        for (const p of /** @type {[number, number][]} */ ([
          [0, 3],
          [3, 2],
          [6, 3],
        ]))
          await click(page, p)
        await page.keyboard.press('Enter')
        d = await doc(page)
        expect(d.bodies.at(-1)).toMatchObject({ shape: 'chain' })
        expect(d.bodies.at(-1).points).toHaveLength(3)
        // two circles grouped into one compound, then split again
        await page.click('#ed-circle')
        await drag(page, [2, -3], [2.5, -3])
        await drag(page, [3.5, -3], [4, -3])
        await page.click('#ed-select')
        await click(page, [2, -3])
        const [sx, sy] = await at(page, 3.5, -3)
        await page.keyboard.down('Shift')
        await page.mouse.click(sx, sy)
        await page.keyboard.up('Shift')
        expect(await selection(page)).toHaveLength(2)
        await page.click('#ed-group')
        d = await doc(page)
        expect(d.bodies.at(-1)).toMatchObject({ shape: 'compound' })
        expect(d.bodies.at(-1).shapes).toHaveLength(2)
        await page.click('#ed-ungroup')
        d = await doc(page)
        expect(d.bodies.slice(-2).map((/** @type {any} */ b) => b.shape)).toEqual(['circle', 'circle'])
        // Play: the L and the circles fall onto the ground and the chain; nothing is refused
        await page.click('#ed-play')
        await page.waitForFunction(() => /** @type {any} */ (window).__bitphys.world.time > 0.5)
        await page.click('#ed-play')
        expect(errors).toEqual([])
      } finally {
        await page.close()
      }
    },
    TIMEOUT,
  )

  it(
    'a value the library refuses shows its message beside the field and changes nothing',
    async () => {
      const { page, errors } = await openEditor()
      try {
        await page.click('#ed-circle')
        await drag(page, [0, -2], [0.5, -2])
        const before = JSON.stringify(await doc(page))
        await setField(page, 'radius', '-1')
        expect(JSON.stringify(await doc(page))).toBe(before)
        const field = page.locator('#inspector [data-field="radius"]').first()
        expect(await field.getAttribute('aria-invalid')).toBe('true')
        const msg = await page.locator(`#${await field.getAttribute('aria-describedby')}`).textContent()
        expect(msg).toMatch(/radius/)
        expect(msg).toMatch(/-1/)
        // and a good value is taken
        await setField(page, 'radius', '0.75')
        expect((await doc(page)).bodies.at(-1).radius).toBe(0.75)
        expect(errors).toEqual([])
      } finally {
        await page.close()
      }
    },
    TIMEOUT,
  )

  it(
    'a bundled scene that is a pure layout opens as a document that builds the same world',
    async () => {
      const { page, errors } = await openScene(browser, baseUrl, 'pyramid')
      try {
        await waitFrames(page, 30)
        // paused where it is, the scene's bodies; E captures exactly that state
        await page.keyboard.press('Space')
        /** every dynamic body's pose and velocity, sorted (the ids differ between the worlds) */
        const poses = () =>
          page.evaluate(() => {
            const w = /** @type {any} */ (window).__bitphys.world
            const c = w.components
            return [...w.q.dynamic.dense]
              .map((/** @type {number} */ e) => [
                c.Position.x[e],
                c.Position.y[e],
                c.Angle.value[e],
                c.Velocity.x[e],
                c.Velocity.y[e],
              ])
              .sort((/** @type {number[]} */ p, /** @type {number[]} */ q) => p[0] - q[0] || p[1] - q[1])
          })
        const before = await poses()
        expect(before.length).toBeGreaterThan(10)
        await page.keyboard.press('KeyE')
        await page.waitForFunction(() => /** @type {any} */ (window).__bitphys.editor?.state.active)
        const d = await doc(page)
        expect(d.bodies.filter((/** @type {any} */ b) => (b.type ?? 'dynamic') === 'dynamic')).toHaveLength(
          before.length,
        )
        // pyramid is circles and boxes: the document rebuilds its world to the bit
        expect(await poses()).toEqual(before)
        await page.keyboard.press('KeyE')
        await page.waitForFunction(() => !(/** @type {any} */ (window).__bitphys.editor.state.active))
        expect(await page.evaluate(() => /** @type {any} */ (window).__bitphys.sceneId)).toBe('pyramid')
        expect(errors).toEqual([])
      } finally {
        await page.close()
      }
    },
    TIMEOUT,
  )

  it(
    'phone: tap a tool, tap to make a body, drag it with a finger, the inspector drawer',
    async () => {
      const { page, errors } = await openEditor(PHONE)
      try {
        const cdp = await page.context().newCDPSession(page)
        await page.locator('#ed-circle').tap()
        const [x, y] = await at(page, 0, -2)
        await page.touchscreen.tap(x, y)
        await waitFrames(page, 2)
        let d = await doc(page)
        const c = d.bodies.at(-1)
        expect(c).toMatchObject({ shape: 'circle', x: 0, y: -2 })
        await page.locator('#ed-select').tap()
        // a finger drags it 1 m right (snapped to the grid)
        const [x1] = await at(page, 1, -2)
        await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y, id: 1 }] })
        for (let k = 1; k <= 8; k++)
          await cdp.send('Input.dispatchTouchEvent', {
            type: 'touchMove',
            touchPoints: [{ x: x + ((x1 - x) * k) / 8, y, id: 1 }],
          })
        await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] })
        await waitFrames(page, 2)
        d = await doc(page)
        expect(d.bodies.at(-1).x).toBeCloseTo(1, 9)
        expect(await selection(page)).toEqual([c.id])
        // the inspector is a drawer: closed it is a strip, open it shows the fields
        const closed = await page.locator('#inspector').boundingBox()
        await page.locator('#inspector-toggle').tap()
        await page.waitForTimeout(300)
        const open = await page.locator('#inspector').boundingBox()
        expect(open?.height ?? 0).toBeGreaterThan((closed?.height ?? 0) * 3)
        expect(await page.locator('#inspector [data-field="radius"]').first().isVisible()).toBe(true)
        saveShot('editor-phone', await page.screenshot())
        expect(errors).toEqual([])
      } finally {
        await page.close()
      }
    },
    TIMEOUT,
  )
})
