// Downloading and compiling a WebAssembly module in one go (streaming compilation), shared by
// the page's early start (boot.ts) and the door to the modules (coreModule.ts).

declare global {
  /** The first screen's module, compiling since boot.ts started it ahead of the page's other
   *  scripts; coreModule.ts takes it (once), leaving `null`: a boot.ts that runs only after the
   *  page's scripts asked for the core (an `async` script can) then neither downloads nor
   *  compiles the module a second time. Absent where boot.ts did not run (a host page of the
   *  custom element, a worker, the standalone file). */
  var servodynEarlyCore: Promise<WebAssembly.Module> | null | undefined;
  /** The frames boot.ts's warm-up computed, each with its request as JSON: the page's first
   *  calls take them when they ask the very same requests (core.ts); absent once taken or
   *  dropped, or where there was no warm-up. */
  var servodynWarmFrames: { request: string; frame: unknown }[] | undefined;
}

/** The first screen's module (Vite emits the file with a content hash; relative to this bundle). */
export const CORE_URL = new URL('../pkg/servodyn_bg.wasm', import.meta.url);

/** Download and compile the module at `url`. Streams when the host serves `application/wasm`
 *  (every common static host does); otherwise compiles the downloaded bytes. */
export async function compileWasm(url: URL): Promise<WebAssembly.Module> {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url.pathname}: HTTP ${response.status}`);
  if (response.headers.get('Content-Type')?.startsWith('application/wasm')) return WebAssembly.compileStreaming(response);
  return WebAssembly.compile(await response.arrayBuffer());
}
