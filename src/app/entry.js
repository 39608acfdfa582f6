/**
 * The gallery's entry (index.html loads it). On the landing page (#/ or no hash) it shows the
 * scene cards and the grouped list (src/app/landing.js) without loading the gallery shell, so
 * the front page fetches no PixiJS, no panel and no plots; the shell (src/app/main.js) is
 * imported when the visitor opens a scene, or at once when the address names a scene or the
 * editor.
 */
import { setupLanding } from './landing.js'
import { sceneIdFromHash } from './router.js'

/** @returns {boolean} */
const onLanding = () => sceneIdFromHash(location.hash) === null

if (onLanding()) {
  // the test hook until the shell replaces it (it keeps the thumbnail count)
  Object.assign(window, { __bitphys: { landing: true, thumbnails: 0, ready: false } })
  document.body.classList.add('landing')
  if (location.hash !== '#/') history.replaceState(null, '', '#/')
  const $ = (/** @type {string} */ id) => /** @type {HTMLElement} */ (document.getElementById(id))
  // the sidebar's words for the landing page (main.js showLanding says the same once loaded)
  $('scene-title').textContent = 'All scenes'
  $('topbar-title').textContent = 'bitphys gallery'
  $('scene-description').textContent = 'Pick a scene card, or a name in the list.'
  $('scene-hint').textContent =
    'Every scene runs the same in the browser, in headless tests and in the benchmarks.'
  setupLanding()
  // the phone drawer, until the shell (which wires its own) is loaded
  const drawer = (/** @type {boolean} */ on) => {
    document.body.classList.toggle('drawer-open', on)
    $('menu-button').setAttribute('aria-expanded', String(on))
  }
  const toggle = () => drawer(!document.body.classList.contains('drawer-open'))
  const close = () => drawer(false)
  $('menu-button').addEventListener('click', toggle)
  $('drawer-backdrop').addEventListener('click', close)
  const open = () => {
    if (onLanding()) return
    window.removeEventListener('hashchange', open)
    $('menu-button').removeEventListener('click', toggle)
    $('drawer-backdrop').removeEventListener('click', close)
    close()
    import('./main.js').catch((err) => console.error(err))
  }
  window.addEventListener('hashchange', open)
} else {
  await import('./main.js')
}
