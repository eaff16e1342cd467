// Where the compiled core comes from: the module file beside the bundle, compiled while it
// downloads (WebAssembly.compileStreaming). The single-file build (www/vite.standalone.config.ts)
// replaces this module with one that decompresses the module's bytes from inside the page.

/** The module's URL (Vite emits the file with a content hash; relative to this bundle). */
const CORE_URL = new URL('../pkg/servodyn_bg.wasm', import.meta.url);

/** Download and compile the core. Streams when the host serves `application/wasm` (every
 *  common static host does); otherwise compiles the downloaded bytes. */
export async function compileCoreModule(): Promise<WebAssembly.Module> {
  const response = await fetch(CORE_URL);
  if (!response.ok) throw new Error(`${CORE_URL.pathname}: HTTP ${response.status}`);
  if (response.headers.get('Content-Type')?.startsWith('application/wasm')) return WebAssembly.compileStreaming(response);
  return WebAssembly.compile(await response.arrayBuffer());
}
