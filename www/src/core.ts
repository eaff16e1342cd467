// The one door from the UI to the Rust core: loads the WebAssembly module once and hands out its
// exported functions. The types (Catalogue, ParamSpec, LawKind, ...) are generated from the Rust
// types by tsify (see crate/src/bindings/typescript.rs) and emitted by wasm-bindgen into
// www/pkg/servodyn.d.ts; import them from here, never from ../pkg.
import init, * as wasm from '../pkg/servodyn.js';

export type * from '../pkg/servodyn.js';

/** The core's exported functions (everything but the loader). */
export type Core = Omit<typeof wasm, 'default' | 'initSync'>;

let loading: Promise<Core> | undefined;

/** Fetch and instantiate the WebAssembly module (once); resolves to its functions. */
export function loadCore(): Promise<Core> {
  loading ??= init().then(() => wasm);
  return loading;
}

/** The message of an error thrown by the core (a JS `Error` carrying the core's text). */
export function errorMessage(err: unknown): string {
  return err instanceof Error ? err.message : String(err);
}
