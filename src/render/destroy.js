/**
 * Teardown of a render system's display tree (browser only, PixiJS v8).
 *
 * `container.destroy({ children: true })` hands its options to every child, and a Graphics given
 * options keeps the GraphicsContext it made (Pixi destroys an owned context only for a bare
 * `destroy()`); the renderer keeps its GPU data for that context, so every scene reset leaked the
 * tessellated shapes of the whole scene. destroyTree destroys each node with what it owns: a
 * Graphics with its own context, a Text with its style, a Sprite without its texture (textures are
 * shared: the disc texture, the scene's images; their owner destroys them).
 */
import { Graphics, Text } from 'pixi.js'

/**
 * Destroy `node` and everything under it, releasing each node's own resources.
 * @param {import('pixi.js').Container} node
 */
export function destroyTree(node) {
  if (node.destroyed) return
  // a copy: destroying a child removes it from node.children
  for (const child of node.children.slice()) destroyTree(child)
  if (node instanceof Graphics) node.destroy()
  else if (node instanceof Text) node.destroy({ style: true })
  else node.destroy()
}
