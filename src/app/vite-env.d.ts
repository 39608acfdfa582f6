// The gallery is built by Vite: import.meta.glob (the scene sources for "view source") and
// import.meta.env come from Vite's client types.
/// <reference types="vite/client" />
