/**
 * Narrow-phase dispatch: one entry per (shape A, shape B) type pair, A having the higher type
 * (capsule 3 > polygon 2 > circle 1, the canonical order detectContacts puts every pair in),
 * each feeding the pure kernel of src/collide/ from the component arrays. The kernels write
 * the manifold layout of src/collide/manifold.js into `out` and return the point count.
 */
import { SHAPE_CAPSULE, SHAPE_CIRCLE, SHAPE_POLYGON } from '../../components/shape.js'
import { collideCapsuleCircle, collideCapsulePolygon, collideCapsules } from '../collide/capsules.js'
import { collideCircles } from '../collide/circles.js'
import { collidePolygonCircle } from '../collide/polygon-circle.js'
import { collidePolygons } from '../collide/polygons.js'

/**
 * What a kernel call reads: poses (cos/sin cached by detection for non-circles) and shapes.
 * @typedef {object} NarrowContext
 * @property {Float64Array} px @property {Float64Array} py
 * @property {Float64Array} cos @property {Float64Array} sin
 * @property {Float64Array} radius  Circle.radius
 * @property {Float64Array | Uint32Array | Int32Array} pstart  Polygon.start
 * @property {Float64Array | Uint32Array | Int32Array | Uint8Array} pcount  Polygon.count
 * @property {Float64Array} k1x @property {Float64Array} k1y @property {Float64Array} k2x
 * @property {Float64Array} k2y @property {Float64Array} krad  Capsule segment and radius
 * @property {Float64Array} verts @property {Float64Array} norms  the polygon vertex pool
 */

/**
 * @typedef {(x: NarrowContext, a: number, b: number, margin: number, out: Float64Array) => number} PairKernel
 */

/** @type {PairKernel} */
function circleCircle(x, a, b, margin, out) {
  return collideCircles(x.px[a], x.py[a], x.radius[a], x.px[b], x.py[b], x.radius[b], margin, out)
}

/** @type {PairKernel} */
function polygonCircle(x, a, b, margin, out) {
  return collidePolygonCircle(
    x.px[a],
    x.py[a],
    x.cos[a],
    x.sin[a],
    x.verts,
    x.norms,
    x.pstart[a],
    x.pcount[a],
    x.px[b],
    x.py[b],
    x.radius[b],
    margin,
    out,
  )
}

/** @type {PairKernel} */
function polygonPolygon(x, a, b, margin, out) {
  return collidePolygons(
    x.px[a],
    x.py[a],
    x.cos[a],
    x.sin[a],
    x.pstart[a],
    x.pcount[a],
    x.px[b],
    x.py[b],
    x.cos[b],
    x.sin[b],
    x.pstart[b],
    x.pcount[b],
    x.verts,
    x.norms,
    margin,
    out,
  )
}

/** @type {PairKernel} */
function capsuleCircle(x, a, b, margin, out) {
  return collideCapsuleCircle(
    x.px[a],
    x.py[a],
    x.cos[a],
    x.sin[a],
    x.k1x[a],
    x.k1y[a],
    x.k2x[a],
    x.k2y[a],
    x.krad[a],
    x.px[b],
    x.py[b],
    x.radius[b],
    margin,
    out,
  )
}

/** @type {PairKernel} */
function capsulePolygon(x, a, b, margin, out) {
  return collideCapsulePolygon(
    x.px[a],
    x.py[a],
    x.cos[a],
    x.sin[a],
    x.k1x[a],
    x.k1y[a],
    x.k2x[a],
    x.k2y[a],
    x.krad[a],
    x.px[b],
    x.py[b],
    x.cos[b],
    x.sin[b],
    x.pstart[b],
    x.pcount[b],
    x.verts,
    x.norms,
    margin,
    out,
  )
}

/** @type {PairKernel} */
function capsuleCapsule(x, a, b, margin, out) {
  return collideCapsules(
    x.px[a],
    x.py[a],
    x.cos[a],
    x.sin[a],
    x.k1x[a],
    x.k1y[a],
    x.k2x[a],
    x.k2y[a],
    x.krad[a],
    x.px[b],
    x.py[b],
    x.cos[b],
    x.sin[b],
    x.k1x[b],
    x.k1y[b],
    x.k2x[b],
    x.k2y[b],
    x.krad[b],
    margin,
    out,
  )
}

/** @type {PairKernel} */
function unordered() {
  throw new Error('collidePair: shape A must have the higher shape type (detectContacts orders every pair)')
}

/** Shape types run 1..3, so the table is 4 × 4 indexed by 4·typeA + typeB. */
const KERNELS = /** @type {readonly PairKernel[]} */ (
  Object.freeze(
    Array.from({ length: 16 }, (_, i) => {
      const ta = i >> 2,
        tb = i & 3
      if (ta === SHAPE_CIRCLE && tb === SHAPE_CIRCLE) return circleCircle
      if (ta === SHAPE_POLYGON && tb === SHAPE_CIRCLE) return polygonCircle
      if (ta === SHAPE_POLYGON && tb === SHAPE_POLYGON) return polygonPolygon
      if (ta === SHAPE_CAPSULE && tb === SHAPE_CIRCLE) return capsuleCircle
      if (ta === SHAPE_CAPSULE && tb === SHAPE_POLYGON) return capsulePolygon
      if (ta === SHAPE_CAPSULE && tb === SHAPE_CAPSULE) return capsuleCapsule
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
  return KERNELS[4 * ta + tb](x, a, b, margin, out)
}
