// The one door from the UI to the Rust core: loads the WebAssembly module once and hands out its
// exported functions. The types (Catalogue, ParamSpec, LawKind, ...) are generated from the Rust
// types by tsify (see crate/src/bindings/mod.rs) and emitted by wasm-bindgen into
// www/pkg/servodyn.d.ts; import them from here, never from ../pkg.
// Every call through the door is counted (`coreCalls`), so the benchmark page can show that an
// animation frame crosses into WebAssembly once.
import init, * as wasm from '../pkg/servodyn.js';

export type * from '../pkg/servodyn.js';

/** The core's exported functions (everything but the loader). */
export type Core = Omit<typeof wasm, 'default' | 'initSync'>;

let loading: Promise<Core> | undefined;
let calls = 0;

/** Calls into the WebAssembly module made through this door on this thread so far. */
export function coreCalls(): number {
  return calls;
}

/** The module's exports with every plain function counted (classes pass through unchanged:
 *  wrapping them would break `new`). */
function counted(module: typeof wasm): Core {
  const door: Record<string, unknown> = {};
  for (const [name, value] of Object.entries(module)) {
    if (name === 'default' || name === 'initSync') continue;
    const isClass = typeof value === 'function' && Function.prototype.toString.call(value).startsWith('class');
    door[name] = typeof value === 'function' && !isClass
      ? (...args: unknown[]): unknown => { calls += 1; return (value as (...a: unknown[]) => unknown)(...args); }
      : value;
  }
  return door as Core;
}

/** Fetch and instantiate the WebAssembly module (once); resolves to its functions. */
export function loadCore(): Promise<Core> {
  loading ??= init().then(() => counted(wasm));
  return loading;
}

/** The message of an error thrown by the core (a JS `Error` carrying the core's text). */
export function errorMessage(err: unknown): string {
  return err instanceof Error ? err.message : String(err);
}
