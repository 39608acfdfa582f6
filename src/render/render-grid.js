/**
 * renderGrid (browser only, PixiJS v8): a subtle metre grid behind the bodies and a scale bar in
 * the lower right corner of the canvas, so a visitor can read sizes and distances in metres.
 *
 * The grid pitch is the "nice" length (1, 2 or 5 × 10^n m) closest to GRID_PX on screen, with a
 * brighter line every fifth; the scale bar shows a nice length of about SCALE_PX. Both are
 * redrawn only when the camera or the canvas size changes (a handful of lines, no per-body work).
 */
import { Container, Graphics, Text } from 'pixi.js'
import { defineSystem, Phase } from '../pipeline.js'
import { lengthLabel, niceLength } from './camera.js'
import { destroyTree } from './destroy.js'

/** @typedef {{ layer: Container, grid: Graphics, bar: Graphics, label: Text, key: string }} GridState  world.resources.renderGrid */

export { lengthLabel, niceLength }

/** target grid pitch and scale bar length, CSS px */
const GRID_PX = 48
const SCALE_PX = 110
/** the grid never draws more lines than this per axis (a zoomed-out view) */
const MAX_LINES = 400

/**
 * @param {import('./render-bodies.js').RenderView} view
 * @returns {import('../pipeline.js').System}
 */
export function createRenderGrid(view) {
  return defineSystem({
    name: 'renderGrid',
    phase: Phase.Render,
    setup(world) {
      const layer = new Container({ label: 'grid' })
      const grid = new Graphics()
      const bar = new Graphics()
      const label = new Text({
        text: '',
        style: { fontFamily: 'system-ui, sans-serif', fontSize: 12, fill: 0xaab4be },
      })
      layer.addChild(grid, bar, label)
      // under everything the other render systems add
      view.stage.addChildAt(layer, 0)
      world.resources.renderGrid = { layer, grid, bar, label, key: '' }
    },
    teardown(world) {
      const R = /** @type {GridState | undefined} */ (world.resources.renderGrid)
      if (!R) return
      destroyTree(R.layer)
      world.resources.renderGrid = undefined
    },
    run(world) {
      const R = /** @type {GridState} */ (world.resources.renderGrid) // made by setup
      const cam = view.camera
      const sb = view.scaleBar
      const key = `${cam.scale}|${cam.x}|${cam.y}|${cam.width}|${cam.height}|${sb?.right}|${sb?.bottom}`
      if (key === R.key) return
      R.key = key
      const g = /** @type {Graphics} */ (R.grid)
      g.clear()
      const pitch = niceLength(GRID_PX / cam.scale)
      const px = pitch * cam.scale
      const i0 = Math.floor(-cam.x / px),
        i1 = Math.ceil((cam.width - cam.x) / px)
      const j0 = Math.floor(-cam.y / px),
        j1 = Math.ceil((cam.height - cam.y) / px)
      if (i1 - i0 < MAX_LINES && j1 - j0 < MAX_LINES) {
        for (let pass = 0; pass < 2; pass++) {
          const major = pass === 1
          for (let i = i0; i <= i1; i++) {
            if ((i % 5 === 0) !== major) continue
            const x = Math.round(cam.x + i * px) + 0.5
            g.moveTo(x, 0).lineTo(x, cam.height)
          }
          for (let j = j0; j <= j1; j++) {
            if ((j % 5 === 0) !== major) continue
            const y = Math.round(cam.y + j * px) + 0.5
            g.moveTo(0, y).lineTo(cam.width, y)
          }
          g.stroke({ width: 1, color: 0xffffff, alpha: major ? 0.075 : 0.035 })
        }
      }
      // scale bar, lower right
      const len = niceLength(SCALE_PX / cam.scale)
      const w = len * cam.scale
      // the app may say where (view.scaleBar: clear of its toolbar and touch buttons); else on a
      // narrow (phone) canvas the toolbar takes the bottom: the bar sits above it
      const x1 = cam.width - (sb ? sb.right : 16),
        x0 = x1 - w,
        y = sb ? cam.height - sb.bottom : cam.width < 560 ? cam.height - 76 : cam.height - 14
      const b = /** @type {Graphics} */ (R.bar)
      b.clear()
      b.moveTo(x0, y)
        .lineTo(x1, y)
        .moveTo(x0, y - 5)
        .lineTo(x0, y + 1)
        .moveTo(x1, y - 5)
        .lineTo(x1, y + 1)
      b.stroke({ width: 2, color: 0xaab4be, alpha: 0.9 })
      R.label.text = lengthLabel(len)
      R.label.position.set(Math.round(x0 + w / 2 - R.label.width / 2), Math.round(y - 20))
    },
  })
}
