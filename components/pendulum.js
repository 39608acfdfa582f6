/**
 * The angle-space pendulum: a point bob on a massless rod of length L hinged at a pivot.
 * θ is measured from the downward vertical (+y), positive towards +x, so the bob sits at
 * x = pivotX + L·sin θ, y = pivotY + L·cos θ and obeys θ'' = −(g/L)·sin θ (g = |gravity|).
 *
 * | field          | unit  | written by                  | read by |
 * |----------------|-------|-----------------------------|---------|
 * | pivotX, pivotY | m     | spawn                       | pendulumMotion, render |
 * | length         | m     | spawn                       | pendulumMotion |
 * | theta          | rad   | spawn, pendulumMotion       | metrics, render |
 * | omega          | rad/s | spawn, pendulumMotion       | metrics |
 *
 * The bob's Position is written from θ by pendulumMotion, so the renderer and the contact
 * system see an ordinary body.
 */

/** @param {number} capacity */
export function createPendulumComponents(capacity) {
  return {
    Pendulum: {
      pivotX: new Float64Array(capacity),
      pivotY: new Float64Array(capacity),
      length: new Float64Array(capacity),
      theta: new Float64Array(capacity),
      omega: new Float64Array(capacity),
    },
  }
}
