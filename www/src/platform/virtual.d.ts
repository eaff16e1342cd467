// Modules made up at build time by the Vite plugins of www/vite.standalone.config.ts.
declare module 'virtual:servodyn-wasm' {
  /** The core's WebAssembly module (www/pkg/servodyn_bg.wasm), base64-encoded. */
  export const WASM_BASE64: string;
}
