/**
 * World-space axis-aligned bounding boxes of the shapes, for the broad phase. Each writes
 * minX, minY, maxX, maxY into out[o..o+3]. Pure, no allocation. Inflate by the speculative
 * margin at the call site if the broad phase must catch near misses.
 */

/**
 * @param {number} x circle centre (world)
 * @param {number} y
 * @param {number} r radius, ≥ 0
 * @param {Float64Array | number[]} out destination
 * @param {number} o offset of minX
 * @returns {void}
 */
export function circleAABB(x, y, r, out, o) {
  out[o] = x - r
  out[o + 1] = y - r
  out[o + 2] = x + r
  out[o + 3] = y + r
}

/**
 * Exact box of the rotated polygon: min/max over its world vertices.
 * @param {number} x body centre of mass (world)
 * @param {number} y
 * @param {number} c cos of the body angle
 * @param {number} s sin of the body angle
 * @param {Float64Array} verts vertex pool (local)
 * @param {number} off first vertex index
 * @param {number} count vertex count
 * @param {Float64Array | number[]} out destination
 * @param {number} o offset of minX
 * @returns {void}
 */
export function polygonAABB(x, y, c, s, verts, off, count, out, o) {
  let minX = Infinity
  let minY = Infinity
  let maxX = -Infinity
  let maxY = -Infinity
  const end = 2 * (off + count)
  for (let k = 2 * off; k < end; k += 2) {
    const lx = verts[k]
    const ly = verts[k + 1]
    const wx = c * lx - s * ly
    const wy = s * lx + c * ly
    if (wx < minX) minX = wx
    if (wx > maxX) maxX = wx
    if (wy < minY) minY = wy
    if (wy > maxY) maxY = wy
  }
  out[o] = x + minX
  out[o + 1] = y + minY
  out[o + 2] = x + maxX
  out[o + 3] = y + maxY
}

/**
 * Exact box of a capsule: the box of its two world endpoints grown by the radius (a capsule is
 * the Minkowski sum of its core and a disc, and so is its box).
 * @param {number} x body centre of mass (world)
 * @param {number} y
 * @param {number} c cos of the body angle
 * @param {number} s sin of the body angle
 * @param {number} p1x core endpoint 1 (local)
 * @param {number} p1y
 * @param {number} p2x core endpoint 2 (local)
 * @param {number} p2y
 * @param {number} r radius, ≥ 0
 * @param {Float64Array | number[]} out destination
 * @param {number} o offset of minX
 * @returns {void}
 */
export function capsuleAABB(x, y, c, s, p1x, p1y, p2x, p2y, r, out, o) {
  const ax = c * p1x - s * p1y
  const ay = s * p1x + c * p1y
  const bx = c * p2x - s * p2y
  const by = s * p2x + c * p2y
  out[o] = x + Math.min(ax, bx) - r
  out[o + 1] = y + Math.min(ay, by) - r
  out[o + 2] = x + Math.max(ax, bx) + r
  out[o + 3] = y + Math.max(ay, by) + r
}

/**
 * Closed-interval overlap test: boxes that merely touch overlap (a touching pair must reach the
 * narrow phase, which decides with the speculative margin).
 * @param {Float64Array | number[]} a first box array
 * @param {number} ao offset of its minX
 * @param {Float64Array | number[]} b second box array
 * @param {number} bo offset of its minX
 * @returns {boolean}
 */
export function aabbOverlap(a, ao, b, bo) {
  return a[ao] <= b[bo + 2] && b[bo] <= a[ao + 2] && a[ao + 1] <= b[bo + 3] && b[bo + 1] <= a[ao + 3]
}
