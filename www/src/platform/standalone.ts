// Entry of the single-file build (servodyn-standalone.html, works from file://): instantiate the
// WebAssembly core from the bytes inlined into this script, then run the ordinary page entry,
// whose `loadCore()` finds the module already initialised and fetches nothing.
import init from '../../pkg/servodyn.js';
import { WASM_BASE64 } from 'virtual:servodyn-wasm';

const bytes = Uint8Array.from(atob(WASM_BASE64), (c) => c.charCodeAt(0));
await init({ module_or_path: bytes });
await import('../main');
