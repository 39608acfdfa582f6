/**
 * playContactSounds (browser only, WebAudio): a short click/thud for contact-begin events.
 *
 * Reads world.events.begin = { count, a, b, impulse, speed } (rewritten every step by the
 * physics side; absent in scenes without contacts, then this does nothing). Each step plays at
 * most one sound, for the hardest hit of that step, and a token bucket (REFILL per second,
 * BURST deep) keeps a pile-up from turning into noise. Volume grows with the logarithm of the
 * normal impulse (N·s), since loudness is perceived logarithmically; harder hits also sound
 * lower (a thud), light ones higher (a click).
 *
 * Game sounds: a scene pushes cue names ('coin', 'score', 'win', 'lose', 'hit') onto the array
 * world.resources.soundCues (it makes the array and empties it at the start of its own step, so
 * headless runs keep it short); each step this system plays them, a short tone figure each, and
 * empties the array.
 *
 * Muted by default; the AudioContext is created on the first unmute (browsers only start audio
 * after a user gesture). The app passes this system as an extraSystem, so it never runs headless.
 */
import { defineSystem, Phase } from '../pipeline.js'

const REFILL = 12
const BURST = 4
/** impulses below this make no sound, N·s */
const MIN_IMPULSE = 0.02

/**
 * Shared audio state (the same object across scene reloads).
 * @typedef {object} AudioState
 * @property {boolean} muted
 * @property {AudioContext | null} ctx   created on the first unmute
 * @property {AudioBuffer | null} noise  a 40 ms noise burst, made once (seeded, no Math.random)
 * @property {number} tokens
 * @property {number} lastTime  AudioContext time of the last refill, s
 * @property {number} played    sounds started (tests read it)
 */

/**
 * @returns {AudioState}
 */
export function createAudioState() {
  return { muted: true, ctx: null, noise: null, tokens: BURST, lastTime: 0, played: 0 }
}

/**
 * Unmute or mute. Unmuting creates (or resumes) the AudioContext; call it from a user gesture.
 * @param {AudioState} audio
 * @param {boolean} muted
 */
export function setMuted(audio, muted) {
  audio.muted = muted
  if (muted) return
  if (!audio.ctx && typeof AudioContext !== 'undefined') {
    audio.ctx = new AudioContext()
    const n = Math.floor(audio.ctx.sampleRate * 0.04)
    const buf = audio.ctx.createBuffer(1, n, audio.ctx.sampleRate)
    const d = buf.getChannelData(0)
    // xorshift32 noise with a decaying envelope (deterministic: no Math.random in the project)
    let s = 0x9e3779b9
    for (let i = 0; i < n; i++) {
      s ^= s << 13
      s ^= s >>> 17
      s ^= s << 5
      d[i] = ((s >>> 0) / 0xffffffff - 0.5) * 2 * Math.exp((-6 * i) / n)
    }
    audio.noise = buf
  }
  if (audio.ctx && audio.ctx.state === 'suspended') audio.ctx.resume()
}

/**
 * Loudness 0..0.6 from a normal impulse.
 * @param {number} impulse N·s
 * @returns {number}
 */
export function impulseGain(impulse) {
  if (!(impulse > MIN_IMPULSE)) return 0
  return Math.min(0.6, 0.25 * Math.log10(1 + 10 * impulse))
}

/**
 * @param {AudioState} audio
 * @returns {import('../pipeline.js').System}
 */
export function createPlayContactSounds(audio) {
  return defineSystem({
    name: 'playContactSounds',
    phase: Phase.Events,
    run(world) {
      const cues = /** @type {string[] | undefined} */ (world.resources.soundCues)
      if (cues && cues.length > 0) {
        if (!audio.muted && audio.ctx) for (const cue of cues) playCue(audio, audio.ctx, cue)
        cues.length = 0
      }
      if (audio.muted || !audio.ctx) return
      const begin = world.events?.begin
      if (!begin || begin.count === 0) return
      let best = 0
      for (let i = 0; i < begin.count; i++) if (begin.impulse[i] > best) best = begin.impulse[i]
      const gain = impulseGain(best)
      if (gain === 0) return
      const ctx = audio.ctx
      const now = ctx.currentTime
      audio.tokens = Math.min(BURST, audio.tokens + (now - audio.lastTime) * REFILL)
      audio.lastTime = now
      if (audio.tokens < 1) return
      audio.tokens -= 1
      playHit(audio, ctx, gain, best, now)
    },
  })
}

/**
 * A thud (sine dropping in pitch) plus a click (band-passed noise), both decaying in ~0.12 s.
 * @param {AudioState} audio @param {AudioContext} ctx @param {number} gain @param {number} impulse @param {number} t
 */
function playHit(audio, ctx, gain, impulse, t) {
  const out = ctx.createGain()
  out.gain.setValueAtTime(gain, t)
  out.gain.exponentialRampToValueAtTime(0.001, t + 0.14)
  out.connect(ctx.destination)
  const osc = ctx.createOscillator()
  const f0 = 110 + 700 / (1 + 4 * impulse)
  osc.frequency.setValueAtTime(f0, t)
  osc.frequency.exponentialRampToValueAtTime(f0 * 0.45, t + 0.12)
  osc.connect(out)
  osc.start(t)
  osc.stop(t + 0.15)
  if (audio.noise) {
    const src = ctx.createBufferSource()
    src.buffer = audio.noise
    const bp = ctx.createBiquadFilter()
    bp.type = 'bandpass'
    bp.frequency.value = 1800 + 2500 / (1 + impulse)
    const ng = ctx.createGain()
    ng.gain.value = 0.5
    src.connect(bp)
    bp.connect(ng)
    ng.connect(out)
    src.start(t)
  }
  audio.played++
}

/** a game cue: notes (Hz) played one after the other, each `step` s long */
const CUES = /** @type {Record<string, { notes: number[], step: number, type: OscillatorType }>} */ ({
  coin: { notes: [988, 1319], step: 0.07, type: 'square' },
  score: { notes: [660, 880, 1100], step: 0.06, type: 'triangle' },
  win: { notes: [523, 659, 784, 1047], step: 0.12, type: 'triangle' },
  lose: { notes: [392, 330, 262], step: 0.16, type: 'sawtooth' },
  hit: { notes: [180], step: 0.1, type: 'sine' },
})

/**
 * @param {AudioState} audio @param {AudioContext} ctx @param {string} name a key of CUES (others are ignored)
 */
function playCue(audio, ctx, name) {
  const cue = CUES[name]
  if (!cue) return
  const t0 = ctx.currentTime
  for (let i = 0; i < cue.notes.length; i++) {
    const t = t0 + i * cue.step
    const g = ctx.createGain()
    g.gain.setValueAtTime(0.18, t)
    g.gain.exponentialRampToValueAtTime(0.001, t + cue.step * 1.6)
    g.connect(ctx.destination)
    const osc = ctx.createOscillator()
    osc.type = cue.type
    osc.frequency.setValueAtTime(cue.notes[i], t)
    osc.connect(g)
    osc.start(t)
    osc.stop(t + cue.step * 1.7)
  }
  audio.played++
}
