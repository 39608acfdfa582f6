/**
 * The gallery's front page and scene list: scenes grouped by category (scenes/index.js
 * CATEGORIES), a search box that filters the cards and the sidebar list as you type, and card
 * thumbnails drawn only when a card scrolls into view.
 *
 * The landing page loads light: this module imports only the registry (titles, categories and
 * descriptions) and the router; a card's scene and the thumbnail painter (src/app/thumbnail.js,
 * which brings the physics core) are fetched when the card first becomes visible, so the first
 * load fetches the cards on screen and nothing else (no PixiJS: src/app/entry.js loads the
 * gallery shell only when a scene is opened).
 *
 * filterScenes and groupScenes are pure (unit-tested headless in test/landing.test.js).
 */
import { CATEGORIES, SCENES } from '../../scenes/index.js'
import { hashForScene } from './router.js'

/** @typedef {import('../../scenes/index.js').SceneEntry} SceneEntry */

/**
 * Lower case without accents, so "newton" finds "Newton's" and "cote" finds "côté".
 * @param {string} s
 * @returns {string}
 */
function fold(s) {
  return s
    .normalize('NFD')
    .replace(/[\u0300-\u036f]/g, '')
    .toLowerCase()
}

/**
 * The scenes a search matches: every word of the query appears somewhere in the scene's title,
 * description or category title (in any order); an empty query matches all. Order is kept.
 * @param {readonly SceneEntry[]} scenes
 * @param {string} query what the visitor typed
 * @param {readonly {id: string, title: string}[]} [categories]
 * @returns {SceneEntry[]}
 */
export function filterScenes(scenes, query, categories = CATEGORIES) {
  const words = fold(query).split(/\s+/).filter(Boolean)
  if (words.length === 0) return [...scenes]
  return scenes.filter((s) => {
    const cat = categories.find((c) => c.id === s.category)?.title ?? s.category
    const text = fold(`${s.title} ${s.description} ${cat}`)
    return words.every((w) => text.includes(w))
  })
}

/**
 * Scenes in headed groups, in CATEGORIES order; groups with no scene are left out.
 * @param {readonly SceneEntry[]} scenes
 * @param {readonly {id: string, title: string}[]} [categories]
 * @returns {{ id: string, title: string, scenes: SceneEntry[] }[]}
 */
export function groupScenes(scenes, categories = CATEGORIES) {
  for (const s of scenes) {
    if (!categories.some((c) => c.id === s.category))
      throw new Error(
        `groupScenes: scene '${s.id}' has category '${s.category}', expected one of ${categories.map((c) => c.id).join(', ')}`,
      )
  }
  return categories
    .map((c) => ({ id: c.id, title: c.title, scenes: scenes.filter((s) => s.category === c.id) }))
    .filter((g) => g.scenes.length > 0)
}

/**
 * A list of groups: `<li class="group"><h3>title</h3><ul>…items…</ul></li>` per category.
 * @param {HTMLElement} list the outer <ul>
 * @param {(s: SceneEntry) => HTMLElement} item one scene's <li>
 * @param {string} headingTag
 */
function fillGroups(list, item, headingTag) {
  for (const g of groupScenes(SCENES)) {
    const li = document.createElement('li')
    li.className = 'group'
    li.dataset.category = g.id
    const h = document.createElement(headingTag)
    h.textContent = g.title
    const ul = document.createElement('ul')
    for (const s of g.scenes) ul.appendChild(item(s))
    li.append(h, ul)
    list.appendChild(li)
  }
}

/**
 * The sidebar's scene list, grouped by category: plain links, keyboard-usable and shareable.
 * Built once (the entry may have built it before the gallery shell loads).
 * @param {HTMLElement} navEl the <ul id="scene-list">
 */
export function buildSceneList(navEl) {
  if (navEl.childElementCount > 0) return
  fillGroups(
    navEl,
    (s) => {
      const li = document.createElement('li')
      const a = document.createElement('a')
      a.href = hashForScene(s.id)
      a.textContent = s.title
      a.dataset.id = s.id
      li.appendChild(a)
      return li
    },
    'h3',
  )
}

/**
 * Count a drawn thumbnail on the test hook (window.__bitphys), whichever object it is by then.
 */
function countThumbnail() {
  const hook = /** @type {any} */ (window).__bitphys
  if (hook) hook.thumbnails = (hook.thumbnails ?? 0) + 1
}

/**
 * The landing page's cards, grouped by category, each with its scene's title and description
 * from the registry; thumbnails are painted one per idle slot once their card scrolls into view
 * (or is about to: 200 px below the fold). Built once.
 * @param {HTMLElement} cardsEl the <ul id="cards">
 */
export function buildCards(cardsEl) {
  if (cardsEl.childElementCount > 0) return
  const dpr = window.devicePixelRatio || 1
  /** @type {Map<Element, string>} canvas → scene id, until drawn */
  const pending = new Map()
  /** @type {{ canvas: HTMLCanvasElement, id: string }[]} */
  const todo = []
  let running = false
  const next = async () => {
    const job = todo.shift()
    if (!job) {
      running = false
      return
    }
    try {
      const [{ drawThumbnail }, scene] = await Promise.all([
        import('./thumbnail.js'),
        /** @type {SceneEntry} */ (SCENES.find((s) => s.id === job.id)).load(),
      ])
      drawThumbnail(job.canvas, scene.default)
      countThumbnail()
    } catch (err) {
      console.error(err)
    }
    setTimeout(next, 0)
  }
  const observer = new IntersectionObserver(
    (seen) => {
      for (const e of seen) {
        const id = pending.get(e.target)
        if (!e.isIntersecting || id === undefined) continue
        pending.delete(e.target)
        observer.unobserve(e.target)
        todo.push({ canvas: /** @type {HTMLCanvasElement} */ (e.target), id })
      }
      if (!running && todo.length > 0) {
        running = true
        setTimeout(next, 0)
      }
    },
    { rootMargin: '0px 0px 200px 0px' },
  )
  fillGroups(
    cardsEl,
    (s) => {
      const li = document.createElement('li')
      li.className = 'card'
      const a = document.createElement('a')
      a.href = hashForScene(s.id)
      a.dataset.id = s.id
      const canvas = document.createElement('canvas')
      canvas.width = Math.round(320 * dpr)
      canvas.height = Math.round(200 * dpr)
      canvas.setAttribute('aria-hidden', 'true')
      const h3 = document.createElement('h3')
      h3.textContent = s.title
      const p = document.createElement('p')
      p.textContent = s.description
      a.append(canvas, h3, p)
      li.appendChild(a)
      pending.set(canvas, s.id)
      observer.observe(canvas)
      return li
    },
    'h3',
  )
}

/**
 * Show only the scenes that match the query, in the cards and in the sidebar list (a group
 * whose scenes are all filtered out hides its heading too); says how many match.
 * @param {string} query
 * @param {HTMLElement[]} lists the cards' <ul> and the sidebar's <ul>
 * @param {HTMLElement | null} status where "3 of 16 scenes" is written
 */
export function applySearch(query, lists, status) {
  const shown = new Set(filterScenes(SCENES, query).map((s) => s.id))
  for (const list of lists) {
    for (const group of list.querySelectorAll('li.group')) {
      let any = false
      for (const a of group.querySelectorAll('a[data-id]')) {
        const li = a.parentElement
        const on = shown.has(a.getAttribute('data-id') ?? '')
        if (li) li.hidden = !on
        any ||= on
      }
      if (group instanceof HTMLElement) group.hidden = !any
    }
  }
  if (status)
    status.textContent =
      query.trim() === ''
        ? ''
        : shown.size === 0
          ? `No scene matches “${query.trim()}”.`
          : `${shown.size} of ${SCENES.length} scenes`
}

/**
 * Wire the search boxes (the landing page's and the sidebar's): typing in one filters the cards
 * and the list and mirrors the text into the other; Escape clears. Wired once.
 * @param {HTMLInputElement[]} boxes
 * @param {HTMLElement[]} lists
 * @param {HTMLElement | null} status
 */
export function wireSearch(boxes, lists, status) {
  for (const box of boxes) {
    if (box.dataset.wired) continue
    box.dataset.wired = '1'
    box.addEventListener('input', () => {
      for (const other of boxes) if (other !== box) other.value = box.value
      applySearch(box.value, lists, status)
    })
    box.addEventListener('keydown', (ev) => {
      if (ev.key !== 'Escape') return
      box.value = ''
      box.dispatchEvent(new Event('input'))
    })
  }
}

/**
 * The landing page and the sidebar list, built and wired once; main.js and entry.js both call it
 * (the second call finds them built and only wires what is not wired yet).
 */
export function setupLanding() {
  const $ = (/** @type {string} */ id) => /** @type {HTMLElement} */ (document.getElementById(id))
  const navEl = $('scene-list'),
    cardsEl = $('cards')
  buildSceneList(navEl)
  buildCards(cardsEl)
  const boxes = /** @type {HTMLInputElement[]} */ (
    [$('scene-search'), $('nav-search')].filter((b) => b !== null)
  )
  wireSearch(boxes, [cardsEl, navEl], $('search-status'))
  // "/" jumps to the search box (the landing page's, else the sidebar's), as on many sites
  if (cardsEl.dataset.searchKey) return
  cardsEl.dataset.searchKey = '1'
  window.addEventListener('keydown', (ev) => {
    if (ev.key !== '/' || ev.ctrlKey || ev.metaKey || ev.altKey) return
    const a = document.activeElement
    if (a instanceof HTMLInputElement || a instanceof HTMLTextAreaElement || a instanceof HTMLSelectElement)
      return
    const box = boxes.find((b) => b.offsetParent !== null)
    if (!box) return
    ev.preventDefault()
    box.focus()
  })
}
