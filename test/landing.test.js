/**
 * The landing page's pure pieces (src/app/landing.js) and the registry fields it relies on:
 * every scene has a known category and the registry's description is the scene's own, so the
 * landing page can group and search scenes without fetching them.
 */
import { describe, expect, it } from 'vitest'
import { CATEGORIES, SCENES } from '../scenes/index.js'
import { filterScenes, groupScenes } from '../src/app/landing.js'

/** @param {ReturnType<typeof filterScenes>} list */
const ids = (list) => list.map((s) => s.id)

describe('scene registry: categories and descriptions', () => {
  it('every scene has one of the known categories, and every category has a scene', () => {
    const known = CATEGORIES.map((c) => c.id)
    expect(known.length).toBeGreaterThanOrEqual(4)
    for (const s of SCENES) expect(known, `scene ${s.id}`).toContain(s.category)
    for (const c of known)
      expect(
        SCENES.some((s) => s.category === c),
        `category ${c}`,
      ).toBe(true)
  })

  it("the registry's description is the scene's own", async () => {
    for (const s of SCENES) {
      const scene = (await s.load()).default
      expect(typeof s.description, `scene ${s.id}`).toBe('string')
      expect(s.description, `scene ${s.id}`).toBe(scene.description)
    }
  })
})

describe('groupScenes', () => {
  it('puts every scene in exactly one group, in category order, no empty group', () => {
    const groups = groupScenes(SCENES)
    expect(groups.flatMap((g) => g.scenes.map((s) => s.id)).sort()).toEqual(SCENES.map((s) => s.id).sort())
    const order = CATEGORIES.map((c) => c.id)
    const seen = groups.map((g) => order.indexOf(g.id))
    expect(seen).toEqual([...seen].sort((a, b) => a - b))
    for (const g of groups) expect(g.scenes.length).toBeGreaterThan(0)
    expect(groups.find((g) => g.id === 'games')?.scenes.map((s) => s.id)).toEqual(
      expect.arrayContaining(['platformer', 'slingshot']),
    )
  })

  it('names the scene, its category and the known ones when a category is unknown', () => {
    const bad = [{ ...SCENES[0], id: 'x', category: 'nope' }]
    expect(() => groupScenes(bad)).toThrow(
      /groupScenes: scene 'x' has category 'nope', expected one of games, machines/,
    )
  })
})

describe('filterScenes', () => {
  const cats = [
    { id: 'a', title: 'Pendulums and springs' },
    { id: 'g', title: 'Games' },
  ]
  const scenes = [
    { ...SCENES[0], id: 'one', title: 'Simple pendulum', description: 'A bob on a rod.', category: 'a' },
    {
      ...SCENES[0],
      id: 'two',
      title: 'Platformer',
      description: 'Jump on the moving platform.',
      category: 'g',
    },
    {
      ...SCENES[0],
      id: 'three',
      title: "Newton's cradle",
      description: 'Five balls côte à côte.',
      category: 'a',
    },
  ]

  it('an empty or blank query keeps every scene, in order', () => {
    expect(ids(filterScenes(scenes, '', cats))).toEqual(['one', 'two', 'three'])
    expect(ids(filterScenes(scenes, '   ', cats))).toEqual(['one', 'two', 'three'])
  })

  it('matches the title, the description and the category title, ignoring case', () => {
    expect(ids(filterScenes(scenes, 'SIMPLE', cats))).toEqual(['one'])
    expect(ids(filterScenes(scenes, 'Pendulum', cats))).toEqual(['one', 'three'])
    expect(ids(filterScenes(scenes, 'moving', cats))).toEqual(['two'])
    expect(ids(filterScenes(scenes, 'games', cats))).toEqual(['two'])
    expect(ids(filterScenes(scenes, 'springs', cats))).toEqual(['one', 'three'])
  })

  it('every word must match, anywhere and in any order; accents do not matter', () => {
    expect(ids(filterScenes(scenes, 'springs rod', cats))).toEqual(['one'])
    expect(ids(filterScenes(scenes, 'rod springs', cats))).toEqual(['one'])
    expect(ids(filterScenes(scenes, 'cote newton', cats))).toEqual(['three'])
    expect(ids(filterScenes(scenes, 'pendulum jump', cats))).toEqual([])
  })

  it('as you type: each prefix of a word narrows the list', () => {
    const sizes = ['p', 'pl', 'pla', 'plat'].map((q) => filterScenes(scenes, q, cats).length)
    for (let i = 1; i < sizes.length; i++) expect(sizes[i]).toBeLessThanOrEqual(sizes[i - 1])
    expect(ids(filterScenes(scenes, 'plat', cats))).toEqual(['two'])
  })

  it('on the real registry: "game" finds both games, "joint" finds the joint scenes', () => {
    expect(ids(filterScenes(SCENES, 'game'))).toEqual(expect.arrayContaining(['platformer', 'slingshot']))
    expect(ids(filterScenes(SCENES, 'joint'))).toEqual(
      expect.arrayContaining(['mechanisms', 'car', 'ragdolls']),
    )
    expect(filterScenes(SCENES, 'zzzz-no-such-scene')).toEqual([])
  })
})
