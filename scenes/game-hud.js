/**
 * The games' on-canvas HUD (platformer, slingshot): a status bar along the top of the free
 * canvas and a win / game-over screen with a "Play again" button, drawn in screen pixels through
 * the scene's draw hook (DrawApi.screenText / screenRect; thumbnails have neither and draw none).
 * Sizes follow the canvas, and every text is given a maxWidth, so a phone's 390 px holds them.
 */

import { wasActionPressed } from 'bitphys'
import { sceneResources } from './resources.js'

/** @typedef {import('bitphys').DrawApi} DrawApi */

/**
 * The actions a game with an end screen defines (defineActions): 'again' by key, 'tap' the
 * pointer (a press counts when it lands on the Play again button).
 */
export const PLAY_AGAIN_ACTIONS = { again: ['Enter', 'NumpadEnter'], tap: ['pointer'] }

/**
 * Did the player ask to play again this step: Enter, or a press on the Play again button the
 * last end screen drew (its rectangle is kept in sceneResources(world).endButton, CSS px)?
 * @param {import('bitphys').PhysicsWorld} world
 * @returns {boolean}
 */
export function playAgainPressed(world) {
  if (wasActionPressed(world, 'again')) return true
  if (!wasActionPressed(world, 'tap')) return false
  const b = sceneResources(world).endButton
  const x = world.input.pointerPx,
    y = world.input.pointerPy
  if (!b || x === undefined || y === undefined) return false
  return x >= b.x && x <= b.x + b.width && y >= b.y && y <= b.y + b.height
}

/**
 * The status bar: one line ("Score 3   Lives 2   Coins 3/6") at the top right of the free
 * canvas (the gallery's own HUD sits at the top left).
 * @param {DrawApi} d @param {string} text
 */
export function drawStatusBar(d, text) {
  if (!d.screenText || !d.screenRect || !d.screen) return
  const a = d.screen
  const size = Math.max(14, Math.min(20, a.width / 22))
  const w = Math.min(a.width - 16, 30 + text.length * size * 0.62)
  const right = a.x + a.width - 8
  d.screenRect(right - w, a.y + 8, w, size + 14, 0x14171c, 0.78)
  d.screenText(right - w / 2, a.y + 15, text, { size, bold: true, align: 'center', maxWidth: w - 16 })
}

/**
 * The end screen: the canvas dimmed, a title, a line under it and the Play again button (a tap
 * or click on it, or Enter, plays again: playAgainPressed). The button's rectangle is kept for it.
 * @param {import('bitphys').PhysicsWorld} world
 * @param {DrawApi} d @param {string} title @param {string} line @param {number} color of the title
 */
export function drawEndScreen(world, d, title, line, color) {
  if (!d.screenText || !d.screenRect || !d.screen) return
  const a = d.screen
  const cx = a.x + a.width / 2
  const room = a.width - 48
  d.screenRect(a.x, a.y, a.width, a.height, 0x0b0d10, 0.62)
  const big = Math.max(24, Math.min(56, a.width / 8))
  const top = a.y + a.height * 0.3
  d.screenText(cx, top, title, { size: big, bold: true, color, align: 'center', maxWidth: room })
  d.screenText(cx, top + big * 1.35, line, { size: 18, align: 'center', maxWidth: room })
  const bw = Math.min(240, room),
    bh = 50
  const by = top + big * 1.35 + 44
  d.screenRect(cx - bw / 2, by, bw, bh, 0x2e7d32, 0.96)
  sceneResources(world).endButton = { x: cx - bw / 2, y: by, width: bw, height: bh }
  d.screenText(cx, by + 13, 'Play again', { size: 21, bold: true, align: 'center', maxWidth: bw - 16 })
  d.screenText(cx, by + bh + 12, 'tap · R · Enter', {
    size: 14,
    color: 0xb0bec5,
    align: 'center',
    maxWidth: room,
  })
}
