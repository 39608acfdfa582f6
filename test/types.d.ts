// Minimal types for the untyped third-party modules the tests use (there is no @types/pngjs).
// Only what test/e2e/harness.js needs.

declare module 'pngjs' {
  export class PNG {
    /** px */
    width: number
    /** px */
    height: number
    /** RGBA, 4 bytes a pixel, row by row from the top */
    data: Buffer
    static sync: {
      /** Decode a whole PNG file held in memory. */
      read(buffer: Buffer): PNG
    }
  }
}
