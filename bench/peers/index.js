/**
 * Every engine the bench compares, bitphys first. Each adapter builds a bench/lib/scenes.js
 * description and steps it at the same dt.
 */
import { bitphys } from './bitphys.js'
import { matter } from './matter.js'
import { p2Adapter } from './p2.js'
import { planckAdapter } from './planck.js'
import { rapier, rapierSimd } from './rapier.js'

/** @type {readonly import('./bitphys.js').EngineAdapter[]} */
export const ENGINES = Object.freeze([bitphys, rapierSimd, rapier, planckAdapter, matter, p2Adapter])

/** Initialise every adapter (Rapier loads its WebAssembly). */
export async function initEngines() {
  for (const e of ENGINES) await e.init()
}
