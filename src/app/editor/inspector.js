/**
 * Placeholder inspector (replaced by the full one): lists the selection.
 * @param {HTMLElement} container
 * @param {{ commit: (edit: import('../../document.js').DocumentEdit) => void }} _host
 */
export function createInspector(container, _host) {
  return {
    /** @param {import('../../document.js').SceneDocument} doc @param {readonly string[]} selection */
    show(doc, selection) {
      container.textContent = `${doc.bodies.length} bodies; selected: ${selection.join(', ')}`
    },
    dispose() {
      container.textContent = ''
    },
  }
}
