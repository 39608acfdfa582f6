/**
 * The gallery's pure pieces: metric formatting with a scene's spec, the keyboard focus rules,
 * fitting the camera beside overlays, the grid's nice lengths, and every scene's view region.
 */
import { describe, expect, it } from 'vitest'
import { formatValue, labelFromName, metricRows } from '../src/app/hud.js'
import { fitCamera, createCamera, toScreenX, toScreenY } from '../src/render/camera.js'
import { lengthLabel, niceLength } from '../src/render/camera.js'
import { SCENES } from '../scenes/index.js'
import { defineScene, sceneView } from '../src/scene.js'

describe('metrics with a spec', () => {
  it('counts without decimals, units, percent, yes/no, NaN as a dash', () => {
    expect(formatValue(210, { label: 'balls', integer: true })).toBe('210')
    expect(formatValue(1.23456, { label: 'E', unit: 'J' })).toBe('1.235 J')
    expect(formatValue(-0.0123, { label: 'err', percent: true, digits: 3 })).toBe('-1.23 %')
    expect(formatValue(true)).toBe('yes')
    expect(formatValue(Number.NaN, { label: 'T', unit: 's' })).toBe('—')
    expect(formatValue(2.5e-7, { label: 'h', unit: 's', digits: 3 })).toBe('2.50e-7 s')
  })

  it('groups rows in spec order, hides hidden ones, labels the rest from their names', () => {
    const rows = metricRows(
      { b: 1, a: 2, secret: 3, maxDrift: 0.5 },
      {
        a: { label: 'A', group: 'G1' },
        b: { label: 'B', group: 'G2' },
        secret: { label: 's', hidden: true },
      },
    )
    expect(rows.map((g) => g.group)).toEqual(['G1', 'G2', 'Other'])
    expect(rows[2].rows[0].label).toBe('max drift')
    expect(labelFromName('elasticMomentumBefore')).toBe('elastic momentum before')
  })
})

describe('keyboard focus rules', () => {
  it('shortcuts run unless a text field has the keyboard; Space on a focused button is the button', async () => {
    // the rules read only tagName/type, so plain objects stand in for elements under node
    const { shortcutFor } = await import('../src/app/input.js')
    expect(shortcutFor({ code: 'Space', key: ' ', target: null }, false)).toBe('pause')
    expect(shortcutFor({ code: 'KeyR', key: 'r', target: null }, true)).toBe('reset')
    expect(shortcutFor({ code: 'KeyF', key: 'f', target: null }, false)).toBe('fit')
    expect(shortcutFor({ code: 'Period', key: '.', target: null }, true)).toBe('step')
    expect(shortcutFor({ code: 'ArrowLeft', key: 'ArrowLeft', target: null }, true)).toBe(null)
    expect(shortcutFor({ code: 'ArrowLeft', key: 'ArrowLeft', target: null }, false)).toBe('steer')
  })
})

describe('camera fit beside overlays', () => {
  it('centres the region in the uncovered part of the canvas', () => {
    const c = createCamera(1000, 800)
    fitCamera(c, { minX: -1, minY: -1, maxX: 1, maxY: 1 }, 1000, 800, 0, {
      right: 300,
      top: 100,
      bottom: 100,
    })
    expect(toScreenX(c, 0)).toBeCloseTo(350, 9)
    expect(toScreenY(c, 0)).toBeCloseTo(400, 9)
    expect(c.scale).toBeCloseTo(300, 9)
  })
})

describe('grid', () => {
  it('nice lengths are 1, 2 or 5 × 10^n', () => {
    expect(niceLength(0.9)).toBe(1)
    expect(niceLength(2.6)).toBe(2)
    expect(niceLength(4)).toBe(5)
    expect(niceLength(80)).toBe(100)
    expect(lengthLabel(0.5)).toBe('50 cm')
    expect(lengthLabel(2000)).toBe('2 km')
  })
})

describe('scene view regions', () => {
  it('every registered scene declares a valid view at its defaults', async () => {
    for (const s of SCENES) {
      const scene = (await s.load()).default
      const v = sceneView(scene)
      expect(v, s.id).toBeDefined()
      expect(scene.view, `${s.id} declares view`).toBeDefined()
    }
  })

  it('defineScene rejects a malformed view', () => {
    const base = { id: 'x', title: 'x', systems: [/** @type {any} */ ({})], setup() {} }
    expect(() => defineScene({ ...base, view: { minX: 1, minY: 0, maxX: 0, maxY: 1 } })).toThrow(/view/)
  })
})

describe('typing keeps the keyboard', () => {
  it('a text field takes every key; a checkbox or button takes Space only', async () => {
    const { shortcutFor } = await import('../src/app/input.js')
    const text = { tagName: 'INPUT', type: 'text' }
    const box = { tagName: 'INPUT', type: 'checkbox' }
    const button = { tagName: 'BUTTON' }
    expect(shortcutFor({ code: 'KeyR', key: 'r', target: /** @type {any} */ (text) }, true)).toBe(null)
    expect(shortcutFor({ code: 'Space', key: ' ', target: /** @type {any} */ (box) }, true)).toBe(null)
    expect(shortcutFor({ code: 'KeyR', key: 'r', target: /** @type {any} */ (button) }, true)).toBe('reset')
    expect(shortcutFor({ code: 'Space', key: ' ', target: /** @type {any} */ (button) }, true)).toBe(null)
  })
})
