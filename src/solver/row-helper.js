/**
 * A helper thread of the parallel contact solve (src/solver/parallel.js): it takes its share of
 * every colour of the sweeps the stepping thread starts, over the shared buffers it was sent.
 * Loaded as a Web Worker or a worker_threads Worker; it imports only the sweep kernels.
 */
import { runRows } from '../../systems/solve-contacts.js'
import { ackBuffers, helperLoop } from './parallel.js'

/** @type {Int32Array | null} */
let ctl = null
let index = 0

/** @param {any} msg */
function onMessage(msg) {
  if (msg.ctl) {
    ctl = msg.ctl
    index = msg.index
    // loaded: the team counts its helpers in (src/solver/parallel.js startHelpers)
    if (port) port.postMessage('ready')
    /** @type {any} */ else globalThis.postMessage('ready')
    return
  }
  if (ctl === null || !msg.buffers) return
  const gen = ackBuffers(ctl, index, msg.version)
  // a newer set of buffers is the next message: take that one
  if (gen < 0) return
  if (helperLoop(ctl, msg.buffers, index, runRows, gen, msg.version) === 'quit') close()
}

/** close this thread (a Web Worker closes itself; a worker_threads Worker ends with its port) */
function close() {
  if (port) port.close()
  /** @type {any} */ else globalThis.close?.()
}

/** @type {any} */
let port = null
if (typeof (/** @type {any} */ (globalThis).WorkerGlobalScope) !== 'undefined') {
  /** @type {any} */
  globalThis.onmessage = (/** @type {MessageEvent} */ e) => onMessage(e.data)
} else {
  const wt = await import(/* @vite-ignore */ ['node', 'worker_threads'].join(':'))
  port = wt.parentPort
  port.on('message', onMessage)
}
