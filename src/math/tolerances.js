/**
 * Length tolerances shared by the collision kernels and the world settings, written once.
 *
 * LINEAR_SLOP (Box2D's 5 mm): the penetration the solver tolerates at rest (the default of
 * settings.linearSlop); the kernels use it as their yardstick for "nearly as good" decisions.
 */
export const LINEAR_SLOP = 0.005
