/**
 * Character: a dynamic box with fixed rotation walked and jumped by the controlCharacters system
 * (systems/control-characters.js). Settings are written by spawnCharacter (src/character.js);
 * the input by setCharacterInput (game code, once per step); the state by the system.
 *
 * | field          | meaning                                                    | written by | read by |
 * |----------------|------------------------------------------------------------|------------|---------|
 * | maxSpeed       | walking speed along the ground, m/s                         | spawn      | system |
 * | accel          | ground acceleration towards that speed, m/s²               | spawn      | system |
 * | airAccel       | the same in the air (air control), m/s²                    | spawn      | system |
 * | jumpHeight     | apex height of a jump, m (take-off speed √(2·g·height))    | spawn      | system |
 * | maxSlope       | steepest walkable ground, rad (steeper: it slides)         | spawn      | system |
 * | maxStep        | highest step climbed while walking, m                      | spawn      | system |
 * | coyoteTime     | a jump still counts this long after leaving ground, s      | spawn      | system |
 * | jumpBuffer     | a jump pressed this long before landing still counts, s    | spawn      | system |
 * | halfWidth/Height | the box, m (for the step shape casts)                    | spawn      | system |
 * | move           | input: −1 (left) … 1 (right)                               | setCharacterInput | system |
 * | jumpPending    | input buffer: seconds a jump request stays valid           | setCharacterInput, system | system |
 * | airTime        | seconds since it last stood on walkable ground             | system     | system, games |
 * | sinceJump      | seconds since the last take-off                            | system     | system, games |
 * | grounded       | 1 when standing on walkable ground this step               | system     | games |
 * | ground         | the body stood on (0: none)                                | system     | games |
 * | groundVx/Vy    | that ground's velocity at the contact, m/s                 | system     | system, games |
 * | jumps          | take-offs so far                                           | system     | games, tests |
 */

/** @param {number} capacity */
export function createCharacterComponents(capacity) {
  const f = () => new Float64Array(capacity)
  return {
    Character: {
      maxSpeed: f(),
      accel: f(),
      airAccel: f(),
      jumpHeight: f(),
      maxSlope: f(),
      maxStep: f(),
      coyoteTime: f(),
      jumpBuffer: f(),
      halfWidth: f(),
      halfHeight: f(),
      move: f(),
      jumpPending: f(),
      airTime: f(),
      sinceJump: f(),
      grounded: new Uint8Array(capacity),
      ground: new Int32Array(capacity),
      groundVx: f(),
      groundVy: f(),
      jumps: new Uint32Array(capacity),
    },
  }
}
