// Declarations for untyped third-party modules the project uses (only what it calls).

declare module 'poly-decomp' {
  type Polygon = number[][]
  const decomp: {
    makeCCW(polygon: Polygon): boolean
    quickDecomp(polygon: Polygon): Polygon[]
    removeCollinearPoints(polygon: Polygon, precision?: number): number
  }
  export default decomp
}
