/**
 * What a preSolve hook changed of the contact it was asked about (setContactFriction,
 * setContactRestitution, setContactTangentSpeed in src/contacts.js): world.contactEdit, one
 * Float64Array reused for every contact (no allocation), read and cleared by the narrow phase
 * right after the hooks kept the contact (src/collision/manifolds.js). Its slots:
 * - EDIT_MASK: the bits (EDIT_FRICTION, EDIT_RESTITUTION, EDIT_TANGENT_SPEED) of the fields set;
 * - EDIT_ACTIVE: 1 while the hooks of one contact run (the setters throw outside);
 * - the values set.
 * Nothing of it outlives the contact: every step writes the materials' values into each manifold
 * first, so a hook's change holds for that step only, and a kept manifold (manifold reuse,
 * warm starting) never carries a previous step's.
 */

export const EDIT_MASK = 0
export const EDIT_ACTIVE = 1
export const EDIT_FRICTION_VALUE = 2
export const EDIT_RESTITUTION_VALUE = 3
export const EDIT_TANGENT_SPEED_VALUE = 4
export const EDIT_SLOTS = 5

export const EDIT_FRICTION = 1
export const EDIT_RESTITUTION = 2
export const EDIT_TANGENT_SPEED = 4

/** A fresh edit buffer (world.contactEdit). */
export function createContactEdit() {
  return new Float64Array(EDIT_SLOTS)
}

/**
 * Forget the edit (all slots 0, as a fresh world's). Slot by slot: TypedArray fill is a builtin
 * call that allocated here, about 47 B for every contact a hook changed (a 210-box pyramid).
 * @param {Float64Array} edit
 */
export function clearContactEdit(edit) {
  edit[EDIT_MASK] = 0
  edit[EDIT_ACTIVE] = 0
  edit[EDIT_FRICTION_VALUE] = 0
  edit[EDIT_RESTITUTION_VALUE] = 0
  edit[EDIT_TANGENT_SPEED_VALUE] = 0
}
