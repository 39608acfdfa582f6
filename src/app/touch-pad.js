/**
 * On-screen buttons for the scenes that declare touchControls (defineScene: [{ key, label }]):
 * a finger on a button holds its key in world.input.keys (and adds it to world.input.taps), the
 * same as the keyboard, so a scene's named actions (src/actions.js) work on a phone unchanged.
 * Shown on touch screens and narrow windows (index.html, #touch-pad), hidden elsewhere.
 */

/**
 * @param {HTMLElement} host  the #touch-pad element
 * @param {() => any} world   the current world (it changes when a scene reloads)
 * @returns {{ show: (controls: readonly import('../scene.js').TouchControl[] | undefined) => void }}
 */
export function createTouchPad(host, world) {
  /** @param {readonly import('../scene.js').TouchControl[] | undefined} controls */
  const show = (controls) => {
    host.textContent = ''
    host.hidden = !controls || controls.length === 0
    for (const c of controls ?? []) {
      const b = document.createElement('button')
      b.type = 'button'
      b.textContent = c.label
      b.dataset.key = c.key
      b.setAttribute('aria-label', `${c.label} (${c.key})`)
      const up = () => world()?.input.keys.delete(c.key)
      b.addEventListener('pointerdown', (ev) => {
        ev.preventDefault()
        const input = world()?.input
        input?.keys.add(c.key)
        input?.taps.add(c.key)
        // the finger may slide off the button: keep its events until it lifts
        try {
          b.setPointerCapture(ev.pointerId)
        } catch {
          // a synthetic or already-ended pointer cannot be captured; pointerup still releases
        }
      })
      b.addEventListener('pointerup', up)
      b.addEventListener('pointercancel', up)
      b.addEventListener('contextmenu', (ev) => ev.preventDefault())
      host.appendChild(b)
    }
  }
  return { show }
}
