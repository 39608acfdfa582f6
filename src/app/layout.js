/**
 * Layout rules of the gallery shell that follow the page's boxes as they change: refitting when
 * an overlay the fit leaves out changes size, keeping the scale bar clear of the toolbar and a
 * scene's touch buttons, and collapsing the controls panel when the window becomes narrow.
 */

/**
 * Call `onChange` when any of `els` changes size (after its first layout).
 * @param {readonly HTMLElement[]} els @param {() => void} onChange
 */
export function watchOverlays(els, onChange) {
  /** @type {WeakMap<Element, string>} */
  const sizes = new WeakMap()
  const ro = new ResizeObserver((entries) => {
    let changed = false
    for (const en of entries) {
      const key = `${Math.round(en.contentRect.width)}x${Math.round(en.contentRect.height)}`
      if (sizes.has(en.target) && sizes.get(en.target) !== key) changed = true
      sizes.set(en.target, key)
    }
    if (changed) onChange()
  })
  for (const el of els) ro.observe(el)
}

/**
 * Where the scale bar goes: its right end and its baseline as px from the canvas's lower right
 * corner, above the toolbar and above a scene's touch buttons when they show (a phone).
 * @param {HTMLElement} host the canvas host @param {readonly HTMLElement[]} below boxes at the bottom
 * @returns {{ right: number, bottom: number }}
 */
export function scaleBarOffset(host, below) {
  const h = host.getBoundingClientRect()
  let bottom = 14
  for (const el of below) {
    if (el.hidden || getComputedStyle(el).display === 'none') continue
    const r = el.getBoundingClientRect()
    if (r.width === 0 || r.height === 0) continue
    // a box that spans the canvas's right part takes the bottom there: the bar sits over it
    if (r.right > h.right - 140) bottom = Math.max(bottom, h.bottom - r.top + 10)
  }
  return { right: 16, bottom: Math.round(bottom) }
}

/**
 * Collapse the controls panel when the window becomes narrow (a wide window shrunk to a phone's
 * width: the open panel would cover half the canvas and the HUD).
 * @param {MediaQueryList} narrow @param {() => void} collapse
 */
export function collapseWhenNarrow(narrow, collapse) {
  narrow.addEventListener('change', (ev) => {
    if (ev.matches) collapse()
  })
}
