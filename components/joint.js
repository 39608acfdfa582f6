/**
 * Springs and joints are entities of their own that name two bodies.
 *
 * Spring (force element, the seed's rope): force on a from b
 *   F = −k·(|x_a − x_b| − restLength)·n − damping·((v_a − v_b)·n)·n,   n = (x_a − x_b)/|x_a − x_b|
 * and the opposite force on b (Newton's third law, so momentum is conserved).
 *
 * | field      | unit  | written by | read by |
 * |------------|-------|------------|---------|
 * | a, b       | entity ids of the two bodies | spawnSpring | applySpringForces, integrateParticles, render |
 * | k          | N/m   | spawnSpring | same |
 * | restLength | m     | spawnSpring | same |
 * | damping    | N·s/m | spawnSpring | same (the seed's inner friction p) |
 */

/** @param {number} capacity */
export function createJointComponents(capacity) {
  return {
    Spring: {
      a: new Int32Array(capacity),
      b: new Int32Array(capacity),
      k: new Float64Array(capacity),
      restLength: new Float64Array(capacity),
      damping: new Float64Array(capacity),
    },
  }
}
