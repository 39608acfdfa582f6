/**
 * The gallery's physics worker (Worker mode, src/app/worker-mode.js): the library's host with
 * the scene registry as its resolver, so the bundler bundles the scenes into the worker's chunks
 * and a scene is named by its id.
 */
import { getScene } from '../../scenes/index.js'
import { hostWorld } from '../worker/host.js'

await hostWorld({ resolve: (id) => getScene(id) })
