/**
 * Convex polygon geometry for spawning: mass properties, validation, normals, common shapes and
 * convex hulls. This runs once per body at spawn time, so it may allocate; the per-step collision
 * kernels in `src/collide/` only read the vertex and normal pools these functions help fill.
 *
 * Points are flat arrays `[x0, y0, x1, y1, ...]` (plain arrays or Float64Array) in metres.
 * Winding convention: positive shoelace area Σ(x_i·y_{i+1} − x_{i+1}·y_i)/2 > 0. That is
 * counter-clockwise in maths axes (y up) and looks clockwise on a y-down screen; it is the
 * same convention as Box2D, so the outward normal of edge e = v_{k+1} − v_k is (e.y, −e.x)/|e|.
 */

/** Largest vertex count a polygon may have (the collision kernels size their loops by it). */
export const MAX_POLYGON_VERTICES = 16

/**
 * Relative tolerance for "these two points coincide" and "these three points are collinear".
 * Float64 rounding of coordinates is ~1e-16 of their magnitude; 1e-10 leaves six orders of
 * headroom while still rejecting shapes that are degenerate in any physical sense.
 */
const GEOMETRY_TOLERANCE = 1e-10

/**
 * @param {ArrayLike<number>} points flat [x0, y0, ...]
 * @returns {number} signed shoelace area (> 0 for this engine's winding)
 */
export function polygonArea(points) {
  const n = points.length >> 1
  // Shift to vertex 0 so that a polygon far from the origin keeps its precision.
  const ox = points[0]
  const oy = points[1]
  let twice = 0
  for (let i = 1; i + 1 < n; i++) {
    const x1 = points[2 * i] - ox
    const y1 = points[2 * i + 1] - oy
    const x2 = points[2 * i + 2] - ox
    const y2 = points[2 * i + 3] - oy
    twice += x1 * y2 - x2 * y1
  }
  return twice / 2
}

/**
 * Area centroid (not the vertex average): Σ over the fan triangles (v0, v_i, v_{i+1}) of
 * triangle area × triangle centroid, divided by the total area.
 * @param {ArrayLike<number>} points flat [x0, y0, ...], either winding, non-zero area
 * @returns {{x: number, y: number}}
 */
export function polygonCentroid(points) {
  const n = points.length >> 1
  const ox = points[0]
  const oy = points[1]
  let twice = 0
  let cx = 0
  let cy = 0
  for (let i = 1; i + 1 < n; i++) {
    const x1 = points[2 * i] - ox
    const y1 = points[2 * i + 1] - oy
    const x2 = points[2 * i + 2] - ox
    const y2 = points[2 * i + 3] - oy
    const cross = x1 * y2 - x2 * y1
    twice += cross
    // triangle (0, v1, v2): centroid (v1 + v2)/3, area cross/2
    cx += cross * (x1 + x2)
    cy += cross * (y1 + y2)
  }
  // Σ (cross/2)·(v1+v2)/3 / (twice/2) = Σ cross·(v1+v2) / (3·twice)
  return { x: ox + cx / (3 * twice), y: oy + cy / (3 * twice) }
}

/**
 * Second moment of area about the centroid (polar, ∫ r² dA), so a body's rotational inertia is
 * density × this. For each fan triangle (centroid, v_i, v_{i+1}) with edge vectors a, b from the
 * centroid, ∫ r² dA = (cross(a, b)/12)·(a·a + a·b + b·b); summing them is exact for any simple
 * polygon (docs/physics.md: triangles about the centroid, no parallel-axis shift needed because the
 * fan apex is the centroid itself).
 * @param {ArrayLike<number>} points flat [x0, y0, ...], either winding
 * @returns {number} m⁴, always ≥ 0
 */
export function polygonInertia(points) {
  const n = points.length >> 1
  const c = polygonCentroid(points)
  let sum = 0
  for (let i = 0; i < n; i++) {
    const j = i + 1 < n ? i + 1 : 0
    const ax = points[2 * i] - c.x
    const ay = points[2 * i + 1] - c.y
    const bx = points[2 * j] - c.x
    const by = points[2 * j + 1] - c.y
    const cross = ax * by - bx * ay
    sum += (cross / 12) * (ax * ax + ax * bx + bx * bx + ay * ay + ay * by + by * by)
  }
  // The clockwise-in-maths winding makes every cross negative; the magnitude is the same.
  return Math.abs(sum)
}

/**
 * Check that `points` is a usable convex polygon and return a copy in the engine's winding
 * (positive shoelace area; a negative-area input is reversed, keeping vertex 0 first).
 * Throws an Error naming `where`, the field and the offending value.
 * @param {ArrayLike<number>} points flat [x0, y0, ...]
 * @param {string} [where] caller name used as the message prefix, e.g. 'spawnPolygon'
 * @returns {number[]} validated points, positive winding
 */
export function validatePolygon(points, where = 'validatePolygon') {
  if (points == null || typeof points.length !== 'number') {
    throw new Error(`${where}: vertices must be a flat [x0, y0, x1, y1, ...] array, got ${points}`)
  }
  if (points.length % 2 !== 0) {
    throw new Error(
      `${where}: vertices must be a flat [x0, y0, x1, y1, ...] array of even length, got length ${points.length}`,
    )
  }
  const n = points.length >> 1
  if (n < 3 || n > MAX_POLYGON_VERTICES) {
    throw new Error(`${where}: vertices must have 3..${MAX_POLYGON_VERTICES} points, got ${n}`)
  }
  let minX = Infinity
  let minY = Infinity
  let maxX = -Infinity
  let maxY = -Infinity
  for (let i = 0; i < n; i++) {
    const x = points[2 * i]
    const y = points[2 * i + 1]
    if (typeof x !== 'number' || typeof y !== 'number' || !Number.isFinite(x) || !Number.isFinite(y)) {
      const what = Number.isNaN(x) || Number.isNaN(y) ? 'NaN' : 'not a finite number'
      throw new Error(`${where}: vertex ${i} is ${what} (${x}, ${y})`)
    }
    if (x < minX) minX = x
    if (x > maxX) maxX = x
    if (y < minY) minY = y
    if (y > maxY) maxY = y
  }
  // Length scale of the shape: tolerances are relative to it so that a 1 mm gem and a 100 m
  // platform are judged alike.
  const scale = Math.max(maxX - minX, maxY - minY)
  const tol = GEOMETRY_TOLERANCE * scale
  for (let i = 0; i < n; i++) {
    for (let j = i + 1; j < n; j++) {
      const dx = points[2 * j] - points[2 * i]
      const dy = points[2 * j + 1] - points[2 * i + 1]
      if (Math.hypot(dx, dy) <= tol) {
        throw new Error(
          `${where}: vertices ${i} and ${j} are duplicates (${points[2 * i]}, ${points[2 * i + 1]})`,
        )
      }
    }
  }
  const area = polygonArea(points)
  if (!(Math.abs(area) > tol * scale)) {
    throw new Error(`${where}: polygon is degenerate (area ${area})`)
  }
  const sign = area > 0 ? 1 : -1
  // Convexity: every turn has the sign of the area; the turning angles must add up to one full
  // turn (a pentagram turns the same way at every vertex but winds twice).
  let turning = 0
  for (let i = 0; i < n; i++) {
    const h = i === 0 ? n - 1 : i - 1
    const j = i + 1 < n ? i + 1 : 0
    const e1x = points[2 * i] - points[2 * h]
    const e1y = points[2 * i + 1] - points[2 * h + 1]
    const e2x = points[2 * j] - points[2 * i]
    const e2y = points[2 * j + 1] - points[2 * i + 1]
    const cross = e1x * e2y - e1y * e2x
    const dot = e1x * e2x + e1y * e2y
    const lengths = Math.hypot(e1x, e1y) * Math.hypot(e2x, e2y)
    if (Math.abs(cross) <= GEOMETRY_TOLERANCE * lengths) {
      throw new Error(
        `${where}: vertices ${h}, ${i}, ${j} are collinear (${points[2 * i]}, ${points[2 * i + 1]})`,
      )
    }
    if (cross * sign < 0) {
      throw new Error(
        `${where}: polygon is not convex at vertex ${i} (${points[2 * i]}, ${points[2 * i + 1]})`,
      )
    }
    turning += Math.atan2(cross * sign, dot)
  }
  if (turning > 2 * Math.PI + 1e-6) {
    throw new Error(
      `${where}: polygon is self-intersecting (winds ${Math.round(turning / (2 * Math.PI))} times)`,
    )
  }
  const result = new Array(2 * n)
  for (let i = 0; i < n; i++) {
    // reversal keeps vertex 0 in place: [v0, v_{n-1}, ..., v1]
    const k = sign > 0 ? i : (n - i) % n
    result[2 * i] = points[2 * k]
    result[2 * i + 1] = points[2 * k + 1]
  }
  return result
}

/**
 * Move a polygon so that its area centroid is the origin (bodies store vertices relative to the
 * centre of mass).
 * @param {ArrayLike<number>} points flat [x0, y0, ...]
 * @returns {{points: number[], centroid: {x: number, y: number}}} shifted copy and the old centroid
 */
export function recenterPolygon(points) {
  const centroid = polygonCentroid(points)
  const n = points.length >> 1
  const shifted = new Array(2 * n)
  for (let i = 0; i < n; i++) {
    shifted[2 * i] = points[2 * i] - centroid.x
    shifted[2 * i + 1] = points[2 * i + 1] - centroid.y
  }
  return { points: shifted, centroid }
}

/**
 * Outward unit normals, normal k for edge k → k+1: (e.y, −e.x)/|e| for the positive winding.
 * @param {ArrayLike<number>} points flat [x0, y0, ...] in the engine's winding
 * @returns {number[]} flat [nx0, ny0, ...]
 */
export function polygonNormals(points) {
  const n = points.length >> 1
  const normals = new Array(2 * n)
  for (let i = 0; i < n; i++) {
    const j = i + 1 < n ? i + 1 : 0
    const ex = points[2 * j] - points[2 * i]
    const ey = points[2 * j + 1] - points[2 * i + 1]
    const len = Math.hypot(ex, ey)
    // + 0 turns −0 into 0, so axis-aligned normals compare and print cleanly
    normals[2 * i] = ey / len + 0
    normals[2 * i + 1] = -ex / len + 0
  }
  return normals
}

/**
 * Axis-aligned box centred on the origin. Normals come out exactly (0,−1), (1,0), (0,1), (−1,0),
 * which lets collidePolygons use its two-axis box path.
 * @param {number} halfWidth metres, > 0
 * @param {number} halfHeight metres, > 0
 * @returns {number[]} 4 vertices, positive winding, starting at the top-left (−hw, −hh)
 */
export function makeBox(halfWidth, halfHeight) {
  if (!(halfWidth > 0) || !Number.isFinite(halfWidth)) {
    throw new Error(`makeBox: halfWidth must be a finite number > 0, got ${halfWidth}`)
  }
  if (!(halfHeight > 0) || !Number.isFinite(halfHeight)) {
    throw new Error(`makeBox: halfHeight must be a finite number > 0, got ${halfHeight}`)
  }
  return [-halfWidth, -halfHeight, halfWidth, -halfHeight, halfWidth, halfHeight, -halfWidth, halfHeight]
}

/**
 * Regular n-gon inscribed in a circle of `radius` about the origin; vertex k at angle
 * rotation + 2πk/n (radians, positive = clockwise on screen), which is the positive winding.
 * @param {number} n vertex count, integer 3..MAX_POLYGON_VERTICES
 * @param {number} radius circumradius in metres, > 0
 * @param {number} [rotation] radians
 * @returns {number[]} flat [x0, y0, ...]
 */
export function makeRegularPolygon(n, radius, rotation = 0) {
  if (!Number.isInteger(n) || n < 3 || n > MAX_POLYGON_VERTICES) {
    throw new Error(`makeRegularPolygon: n must be an integer 3..${MAX_POLYGON_VERTICES}, got ${n}`)
  }
  if (!(radius > 0) || !Number.isFinite(radius)) {
    throw new Error(`makeRegularPolygon: radius must be a finite number > 0, got ${radius}`)
  }
  if (!Number.isFinite(rotation)) {
    throw new Error(`makeRegularPolygon: rotation must be finite, got ${rotation}`)
  }
  const points = new Array(2 * n)
  for (let k = 0; k < n; k++) {
    const a = rotation + (2 * Math.PI * k) / n
    points[2 * k] = radius * Math.cos(a)
    points[2 * k + 1] = radius * Math.sin(a)
  }
  return points
}

/**
 * Convex hull by Andrew's monotone chain (sort by x then y, build lower and upper chains,
 * popping any non-left turn), O(n log n). Collinear and duplicate points are dropped, so the
 * result is strictly convex. With the engine's axes the chain comes out in the positive winding.
 * May return fewer than 3 points when the input is degenerate; validate the result before use.
 * @param {ArrayLike<number>} points flat [x0, y0, ...], any order
 * @returns {number[]} hull vertices, flat, positive winding
 */
export function convexHull(points) {
  const n = points.length >> 1
  /** @type {number[]} */
  const order = []
  for (let i = 0; i < n; i++) order.push(i)
  order.sort((i, j) => points[2 * i] - points[2 * j] || points[2 * i + 1] - points[2 * j + 1])
  /** @type {number[]} */
  const hull = []
  // cross of (b − a) × (c − a) for hull entries a, b and candidate c
  const turn = (/** @type {number} */ a, /** @type {number} */ b, /** @type {number} */ c) =>
    (points[2 * b] - points[2 * a]) * (points[2 * c + 1] - points[2 * a + 1]) -
    (points[2 * b + 1] - points[2 * a + 1]) * (points[2 * c] - points[2 * a])
  for (let k = 0; k < n; k++) {
    const i = order[k]
    while (hull.length >= 2 && turn(hull[hull.length - 2], hull[hull.length - 1], i) <= 0) hull.pop()
    hull.push(i)
  }
  const lowerSize = hull.length + 1
  for (let k = n - 2; k >= 0; k--) {
    const i = order[k]
    while (hull.length >= lowerSize && turn(hull[hull.length - 2], hull[hull.length - 1], i) <= 0) hull.pop()
    hull.push(i)
  }
  hull.pop() // the last point repeats the first
  /** @type {number[]} */
  const result = []
  for (const i of hull) result.push(points[2 * i], points[2 * i + 1])
  return result
}
