import { expect, it } from 'vitest'
import * as collide from '../src/collide/index.js'

it('src/collide/index.js exports exactly this list (change it deliberately)', () => {
  expect(Object.keys(collide).sort()).toEqual(
    [
      'aabbOverlap',
      'capsuleAABB',
      'circleAABB',
      'collideCapsuleCircle',
      'collideCapsulePolygon',
      'collideCapsules',
      'collideCircles',
      'collidePolygonCircle',
      'collidePolygons',
      'createManifold',
      'ID_EDGE',
      'LINEAR_SLOP',
      'M_COUNT',
      'M_NX',
      'M_NY',
      'M_POINT_STRIDE',
      'M_POINTS',
      'MANIFOLD_SIZE',
      'P_AAX',
      'P_AAY',
      'P_ABX',
      'P_ABY',
      'P_ID',
      'P_SEP',
      'polygonAABB',
      'REFERENCE_FACE_TOLERANCE',
      'VERTEX_CONTACT_MIN_SEPARATION',
    ].sort(),
  )
  expect([collide.M_COUNT, collide.M_NX, collide.M_NY, collide.M_POINTS, collide.M_POINT_STRIDE]).toEqual([
    0, 1, 2, 3, 6,
  ])
})
