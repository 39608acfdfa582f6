// matter-js ships no declarations; the bench adapter uses it untyped (a peer, not our API).
declare module 'matter-js' {
  // biome-ignore lint/suspicious/noExplicitAny: matter-js ships no declarations
  const Matter: any
  export default Matter
}
