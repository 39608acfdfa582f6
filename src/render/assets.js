/**
 * Load a scene's images (defineScene({ assets }): paths under public/) through PixiJS v8's
 * Assets loader, before its first frame; the render system then takes them from Assets' cache
 * (src/render/render-bodies.js). Each image loads on its own, so one missing file does not stop
 * the others: the failures are returned (URL and reason) for the app to show, and the bodies that
 * use them are drawn as their shapes (src/appearance.js).
 */
import { Assets } from 'pixi.js'

/**
 * @param {{ assets?: readonly string[] }} scene
 * @returns {Promise<{ url: string, reason: string }[]>} the images that did not load
 */
export async function loadSceneAssets(scene) {
  const urls = scene.assets ?? []
  const results = await Promise.allSettled(urls.map((u) => Assets.load(u)))
  /** @type {{ url: string, reason: string }[]} */
  const failed = []
  results.forEach((r, i) => {
    if (r.status === 'rejected' || !r.value)
      failed.push({
        url: urls[i],
        reason: r.status === 'rejected' ? String(r.reason?.message ?? r.reason) : 'empty',
      })
  })
  return failed
}
