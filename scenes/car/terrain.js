/**
 * The car scene's course: a polyline of hills between two steep end walls, as the points of one
 * chain (left to right, solid below). Heights in metres, +y down (a hill is a negative y).
 */

/** the course runs from X0 to X1, m */
export const X0 = -40
export const X1 = 40
/** one chain vertex every SPACING metres */
const SPACING = 0.5

/**
 * Ground height at x (m, +y down): flat at the start, then bumps, a long hill and a dip, rising
 * steeply into a wall at each end.
 * @param {number} x @param {number} hills the hills' height scale (1: as designed)
 */
export function groundY(x, hills) {
  let y = 0
  // bumps, then a hill 3 m high and 16 m long, then a dip
  if (x > -24 && x < -12) y -= 0.35 * Math.sin(((x + 24) / 12) * 6 * Math.PI) ** 2
  if (x > -6 && x < 10) y -= 3 * Math.sin(((x + 6) / 16) * Math.PI) ** 2
  if (x > 16 && x < 28) y += 1.5 * Math.sin(((x - 16) / 12) * Math.PI) ** 2
  y *= hills
  // the end walls: a quarter-pipe 6 m high over the last 4 m at each end
  const wall = (/** @type {number} */ d) => (d < 4 ? -6 * (1 - d / 4) ** 2 : 0)
  return y + wall(x - X0) + wall(X1 - x)
}

/**
 * The chain's points, left to right.
 * @param {number} hills
 * @returns {{ x: number, y: number }[]}
 */
export function coursePoints(hills) {
  const n = Math.round((X1 - X0) / SPACING)
  const pts = []
  for (let i = 0; i <= n; i++) {
    const x = X0 + i * SPACING
    pts.push({ x, y: groundY(x, hills) })
  }
  return pts
}
