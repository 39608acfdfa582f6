/**
 * bitphys/worker: a world stepped in a Web Worker (worker_threads in Node), driven from the main
 * thread (docs/architecture.md, "Physics in a Worker"; the README's "Physics in a Worker").
 * Every export is named here; test/api.test.js pins the list.
 */
export { createWorkerWorld } from './client.js'
export { createMirror } from './mirror.js'
export { hostWorld } from './host.js'
export { CALLABLE, POSE_FIELDS } from './protocol.js'

/** @typedef {import('./client.js').WorkerWorld} WorkerWorld */
/** @typedef {import('./client.js').WorkerWorldOptions} WorkerWorldOptions */
/** @typedef {import('./client.js').WorkerError} WorkerError */
/** @typedef {import('./client.js').Poses} Poses */
/** @typedef {import('./client.js').StepEvents} StepEvents */
/** @typedef {import('./mirror.js').Mirror} Mirror */
/** @typedef {import('./host.js').HostOptions} HostOptions */
