// Sprites, labels and tint as data (src/appearance.js): what they write, that a recycled id
// starts plain, that a scene's sprite must be one of its assets, and bad input.
import { describe, expect, it } from 'vitest'
import {
  createPhysicsWorld,
  defineScene,
  loadScene,
  removeBody,
  setLabel,
  setSprite,
  setTint,
  spawnBox,
  spawnCircle,
} from '../src/index.js'
import { updateActions } from '../systems/index.js'

describe('appearance', () => {
  it('writes interned indices and the tint; a recycled id starts with none', () => {
    const w = createPhysicsWorld()
    const R = w.components.Renderable
    const a = spawnCircle(w, { x: 0, y: 0, radius: 1 })
    const b = spawnBox(w, { x: 3, y: 0, width: 1, height: 1 })
    expect([R.sprite[a], R.label[a], R.tint[a]]).toEqual([0, 0, 0xffffff])
    setSprite(w, a, 'sprites/coin.png')
    setSprite(w, b, 'sprites/coin.png')
    setLabel(w, a, 'score 1')
    setTint(w, b, 0xff0000)
    expect(R.sprite[a]).toBe(R.sprite[b])
    expect(w.resources.appearance?.sprites[R.sprite[a] - 1]).toBe('sprites/coin.png')
    expect(w.resources.appearance?.labels[R.label[a] - 1]).toBe('score 1')
    expect(R.tint[b]).toBe(0xff0000)
    // the same text again is the same entry: a score label does not grow the table per frame
    setLabel(w, b, 'score 1')
    expect(w.resources.appearance?.labels.length).toBe(1)
    setSprite(w, a, null)
    setLabel(w, a, '')
    expect([R.sprite[a], R.label[a]]).toEqual([0, 0])
    removeBody(w, b)
    const c = spawnBox(w, { x: 3, y: 0, width: 1, height: 1 })
    expect(c).toBe(b)
    expect([R.sprite[c], R.label[c], R.tint[c]]).toEqual([0, 0, 0xffffff])
  })

  it("in a scene, a sprite must be one of the scene's assets (so that it is loaded before the first frame)", () => {
    const scene = defineScene({
      id: 'sprites',
      title: 'sprites',
      systems: [updateActions],
      assets: ['sprites/coin.png'],
      setup(world) {
        world.resources.e = spawnCircle(world, { x: 0, y: 0, radius: 1 })
      },
    })
    const w = loadScene(scene)
    const e = /** @type {number} */ (w.resources.e)
    setSprite(w, e, 'sprites/coin.png')
    expect(() => setSprite(w, e, 'sprites/player.png')).toThrow(
      /setSprite: url 'sprites\/player.png' is not in scene 'sprites' assets \(sprites\/coin.png\); list it in defineScene/,
    )
  })

  it('bad input is an error naming the function, the field and the value', () => {
    const w = createPhysicsWorld()
    const a = spawnCircle(w, { x: 0, y: 0, radius: 1 })
    expect(() => setSprite(w, a, '/etc/passwd')).toThrow(/setSprite: url must be a path under public\//)
    expect(() => setSprite(w, a, '../x.png')).toThrow(/setSprite: url must be a path under public\//)
    expect(() => setSprite(w, a, /** @type {any} */ (3))).toThrow(/setSprite: url must be .* got 3/)
    expect(() => setLabel(w, a, /** @type {any} */ (5))).toThrow(/setLabel: text must be a string/)
    expect(() => setTint(w, a, 0x1000000)).toThrow(/setTint: color must be 0xRRGGBB, got 16777216/)
    expect(() => setTint(w, a, 1.5)).toThrow(/setTint: color must be 0xRRGGBB, got 1.5/)
    expect(() => setTint(w, 999, 0)).toThrow(/setTint/)
    expect(() => setLabel(/** @type {any} */ (null), a, 'x')).toThrow(/setLabel: world must be a world/)
    expect(w.components.Renderable.tint[a]).toBe(0xffffff)
  })
})
