/**
 * Narrow-phase dispatch: one entry per (shape A, shape B) type pair, A having the higher type
 * (chain segment 4 > capsule 3 > polygon 2 > circle 1, the canonical order detectContacts puts
 * every pair in; two chain segments never pair: chains are static),
 * each feeding the pure kernel of src/collide/ from the component arrays. The kernels write
 * the manifold layout of src/collide/manifold.js into `out` and return the point count.
 */
import { SHAPE_CAPSULE, SHAPE_CHAIN_SEGMENT, SHAPE_CIRCLE, SHAPE_POLYGON } from '../../components/shape.js'
import {
  collideCapsuleCircleBlock,
  collideCapsulePolygonBlock,
  collideCapsulesBlock,
} from '../collide/capsules.js'
import {
  collideChainCapsuleBlock,
  collideChainCircleBlock,
  collideChainPolygonBlock,
} from '../collide/chain.js'
import { collideCircles } from '../collide/circles.js'
import { K_AX, K_BX, K_BY, K_G1X, K_MARGIN, K_RA, K_RB } from '../collide/manifold.js'
import { collidePolygonCircleBlock } from '../collide/polygon-circle.js'
import { collidePolygonsBlock } from '../collide/polygons.js'

/**
 * What a kernel call reads: poses (cos/sin cached by detection for non-circles) and shapes, and
 * the pair block the entries copy them into (src/collide/manifold.js: no double crosses a call
 * into a kernel, so none is boxed; issue 14).
 * @typedef {object} NarrowContext
 * @property {Float64Array} px @property {Float64Array} py
 * @property {Float64Array} cos @property {Float64Array} sin
 * @property {Float64Array} radius  Circle.radius
 * @property {Float64Array | Uint32Array | Int32Array} pstart  Polygon.start
 * @property {Float64Array | Uint32Array | Int32Array | Uint8Array} pcount  Polygon.count
 * @property {Float64Array} k1x @property {Float64Array} k1y @property {Float64Array} k2x
 * @property {Float64Array} k2y @property {Float64Array} krad  Capsule segment and radius
 * @property {Float64Array} g1x @property {Float64Array} g1y @property {Float64Array} g2x
 * @property {Float64Array} g2y  ChainSegment ghost vertices
 * @property {Float64Array} verts @property {Float64Array} norms  the polygon vertex pool
 * @property {Float64Array} block  pair block (createPairBlock), the margin already in K_MARGIN
 */

/**
 * @typedef {(x: NarrowContext, a: number, b: number, out: Float64Array) => number} PairKernel
 */

/**
 * Pose of non-circle e into the block at slot o (x, y, cos, sin).
 * @param {NarrowContext} x @param {Float64Array} k @param {number} o @param {number} e
 */
function writePose(x, k, o, e) {
  k[o] = x.px[e]
  k[o + 1] = x.py[e]
  k[o + 2] = x.cos[e]
  k[o + 3] = x.sin[e]
}

/**
 * Capsule e's core and radius into the block from slot o (radius, p1x, p1y, p2x, p2y).
 * @param {NarrowContext} x @param {Float64Array} k @param {number} o @param {number} e
 */
function writeCapsule(x, k, o, e) {
  k[o] = x.krad[e]
  k[o + 1] = x.k1x[e]
  k[o + 2] = x.k1y[e]
  k[o + 3] = x.k2x[e]
  k[o + 4] = x.k2y[e]
}

/**
 * Chain segment e's endpoints and ghost vertices into the block (its radius is 0).
 * @param {NarrowContext} x @param {Float64Array} k @param {number} e
 */
function writeChain(x, k, e) {
  writeCapsule(x, k, K_RA, e)
  k[K_G1X] = x.g1x[e]
  k[K_G1X + 1] = x.g1y[e]
  k[K_G1X + 2] = x.g2x[e]
  k[K_G1X + 3] = x.g2y[e]
}

/**
 * Circle–circle, the margin in x.block[K_MARGIN]. Exported for detection's direct call (the
 * common pair of particle-like scenes; a call through the kernel table is polymorphic and never
 * inlined there).
 * @type {PairKernel}
 */
export function circleCircle(x, a, b, out) {
  // small enough for V8 to inline here, so its scalar arguments are never boxed
  return collideCircles(x.px[a], x.py[a], x.radius[a], x.px[b], x.py[b], x.radius[b], x.block[K_MARGIN], out)
}

/** @type {PairKernel} */
function polygonCircle(x, a, b, out) {
  const k = x.block
  writePose(x, k, K_AX, a)
  k[K_BX] = x.px[b]
  k[K_BY] = x.py[b]
  k[K_RB] = x.radius[b]
  return collidePolygonCircleBlock(k, x.verts, x.norms, x.pstart[a], x.pcount[a], out)
}

/** @type {PairKernel} */
function polygonPolygon(x, a, b, out) {
  const k = x.block
  writePose(x, k, K_AX, a)
  writePose(x, k, K_BX, b)
  return collidePolygonsBlock(k, x.verts, x.norms, x.pstart[a], x.pcount[a], x.pstart[b], x.pcount[b], out)
}

/** @type {PairKernel} */
function capsuleCircle(x, a, b, out) {
  const k = x.block
  writePose(x, k, K_AX, a)
  writeCapsule(x, k, K_RA, a)
  k[K_BX] = x.px[b]
  k[K_BY] = x.py[b]
  k[K_RB] = x.radius[b]
  return collideCapsuleCircleBlock(k, out)
}

/** @type {PairKernel} */
function capsulePolygon(x, a, b, out) {
  const k = x.block
  writePose(x, k, K_AX, a)
  writeCapsule(x, k, K_RA, a)
  writePose(x, k, K_BX, b)
  return collideCapsulePolygonBlock(k, x.verts, x.norms, x.pstart[b], x.pcount[b], out)
}

/** @type {PairKernel} */
function capsuleCapsule(x, a, b, out) {
  const k = x.block
  writePose(x, k, K_AX, a)
  writeCapsule(x, k, K_RA, a)
  writePose(x, k, K_BX, b)
  writeCapsule(x, k, K_RB, b)
  return collideCapsulesBlock(k, out)
}

/** @type {PairKernel} */
function chainCircle(x, a, b, out) {
  const k = x.block
  writePose(x, k, K_AX, a)
  writeChain(x, k, a)
  k[K_BX] = x.px[b]
  k[K_BY] = x.py[b]
  k[K_RB] = x.radius[b]
  return collideChainCircleBlock(k, out)
}

/** @type {PairKernel} */
function chainPolygon(x, a, b, out) {
  const k = x.block
  writePose(x, k, K_AX, a)
  writeChain(x, k, a)
  writePose(x, k, K_BX, b)
  return collideChainPolygonBlock(k, x.verts, x.norms, x.pstart[b], x.pcount[b], out)
}

/** @type {PairKernel} */
function chainCapsule(x, a, b, out) {
  const k = x.block
  writePose(x, k, K_AX, a)
  writeChain(x, k, a)
  writePose(x, k, K_BX, b)
  writeCapsule(x, k, K_RB, b)
  return collideChainCapsuleBlock(k, out)
}

/** two chain segments (both static: never a candidate pair) */
function none() {
  return 0
}

/** @type {PairKernel} */
function unordered() {
  throw new Error('collidePair: shape A must have the higher shape type (detectContacts orders every pair)')
}

/** Shape types run 1..4, so the table is 5 × 5 indexed by 5·typeA + typeB. */
const KERNELS = /** @type {readonly PairKernel[]} */ (
  Object.freeze(
    Array.from({ length: 25 }, (_, i) => {
      const ta = Math.floor(i / 5),
        tb = i % 5
      if (ta === SHAPE_CIRCLE && tb === SHAPE_CIRCLE) return circleCircle
      if (ta === SHAPE_POLYGON && tb === SHAPE_CIRCLE) return polygonCircle
      if (ta === SHAPE_POLYGON && tb === SHAPE_POLYGON) return polygonPolygon
      if (ta === SHAPE_CAPSULE && tb === SHAPE_CIRCLE) return capsuleCircle
      if (ta === SHAPE_CAPSULE && tb === SHAPE_POLYGON) return capsulePolygon
      if (ta === SHAPE_CAPSULE && tb === SHAPE_CAPSULE) return capsuleCapsule
      if (ta === SHAPE_CHAIN_SEGMENT && tb === SHAPE_CIRCLE) return chainCircle
      if (ta === SHAPE_CHAIN_SEGMENT && tb === SHAPE_POLYGON) return chainPolygon
      if (ta === SHAPE_CHAIN_SEGMENT && tb === SHAPE_CAPSULE) return chainCapsule
      if (ta === SHAPE_CHAIN_SEGMENT && tb === SHAPE_CHAIN_SEGMENT) return none
      return unordered
    }),
  )
)

/**
 * Collide the pair (a, b) of shape types (ta ≥ tb) into `out`.
 * @param {NarrowContext} x @param {number} a @param {number} b @param {number} ta @param {number} tb
 * @param {number} margin contact margin, m (speculative distance plus the swept motion)
 * @param {Float64Array} out manifold
 * @returns {number} point count
 */
export function collidePair(x, a, b, ta, tb, margin, out) {
  // small, so inlined into its callers: the margin goes into the block, never boxed
  x.block[K_MARGIN] = margin
  return KERNELS[5 * ta + tb](x, a, b, out)
}

/**
 * collidePair with the margin already in x.block[K_MARGIN]: only integers and references cross
 * the call, so nothing is boxed even where a large caller (detection's narrow phase) has run out
 * of inlining budget (there a circle pair's seven doubles were boxed: 17 KB a step on a pile).
 * @param {NarrowContext} x @param {number} a @param {number} b @param {number} ta @param {number} tb
 * @param {Float64Array} out manifold
 * @returns {number} point count
 */
export function collideShapes(x, a, b, ta, tb, out) {
  return KERNELS[5 * ta + tb](x, a, b, out)
}
