// Where the compiled core comes from: the module files beside the bundle, compiled while they
// download (WebAssembly.compileStreaming). Two modules (scripts/build-wasm.sh): `core`, what the
// first screen needs, and `lab`, the full module with CSV import, the fit and the optimiser,
// whose URL sits in a chunk of its own (labModule.ts) so that nothing of it loads before it is
// asked for. The single-file build (www/vite.standalone.config.ts) replaces this module with
// one that decompresses the full module from inside the page.

/** Which module: the first screen's, or the full one. */
export type CoreKind = 'core' | 'lab';

/** The first screen's module (Vite emits the file with a content hash; relative to this bundle). */
const CORE_URL = new URL('../pkg/servodyn_bg.wasm', import.meta.url);

/** Download and compile a module. Streams when the host serves `application/wasm` (every
 *  common static host does); otherwise compiles the downloaded bytes. */
export async function compileCoreModule(kind: CoreKind): Promise<WebAssembly.Module> {
  const url = kind === 'core' ? CORE_URL : (await import('./labModule')).LAB_URL;
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url.pathname}: HTTP ${response.status}`);
  if (response.headers.get('Content-Type')?.startsWith('application/wasm')) return WebAssembly.compileStreaming(response);
  return WebAssembly.compile(await response.arrayBuffer());
}
