/**
 * The worker module createWorkerWorld starts when it is given none: it serves one world and
 * imports the scene module by its specifier (src/worker/host.js).
 */
import { hostWorld } from './host.js'

await hostWorld()
