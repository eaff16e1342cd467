// The one door from the UI to the Rust core: compiles the WebAssembly modules once per page and
// hands out their exported functions. The types (Catalogue, ParamSpec, LawKind, ...) are
// generated from the Rust types by tsify (see crate/src/bindings/typescript.rs) and emitted by
// wasm-bindgen into www/pkg/servodyn.d.ts; import them from here, never from ../pkg.
//
// Loading: the page compiles the module while it downloads (coreModule.ts, streaming
// compilation) and instantiates it; the Web Workers (instrument/jobs.ts) are sent that compiled
// `WebAssembly.Module` and only instantiate it (`startCore`), so the module's bytes cross the
// network and the compiler once, however many workers run. The second, full module (`lab`:
// CSV import, fit, optimiser) is compiled the same way, once, when a worker first needs it.
import init, * as wasm from '../pkg/servodyn.js';

import { compileCoreModule, type CoreKind } from './coreModule';
import type { LabCore } from './labCore';

export type { LabCore } from './labCore';

export type * from '../pkg/servodyn.js';

/** The core's exported functions (everything but the loader). */
export type Core = Omit<typeof wasm, 'default' | 'initSync'>;

export type { CoreKind } from './coreModule';

const compiling = new Map<CoreKind, Promise<WebAssembly.Module>>();
let instantiating: Promise<Core> | undefined;

/** A compiled WebAssembly module (each compiled once per page; what the workers are started with). */
export function compiledCore(kind: CoreKind = 'core'): Promise<WebAssembly.Module> {
  let module = compiling.get(kind);
  if (!module) {
    // A failed download is not kept: the next call tries again (say, once the network is back).
    module = compileCoreModule(kind).catch((err: unknown) => {
      compiling.delete(kind);
      throw err;
    });
    compiling.set(kind, module);
  }
  return module;
}

let instantiated: Promise<unknown> | undefined;

/** Instantiate the core from an already compiled `module` (once per realm), without handing out
 *  its functions: the worker imports the few it calls by name (below), so that its bundle keeps
 *  only their glue. */
export function instantiateCore(module: WebAssembly.Module): Promise<void> {
  instantiated ??= init({ module_or_path: module });
  return instantiated.then(() => undefined);
}

/** The functions the worker calls on the first screen's core (after `instantiateCore`). */
export { figures, influence, locus, simulate, sweep } from '../pkg/servodyn.js';

/** Instantiate the core from an already compiled `module` (once per realm). */
export function startCore(module: WebAssembly.Module): Promise<Core> {
  instantiating ??= instantiateCore(module).then(() => wasm);
  return instantiating;
}

/** Compile (once) and instantiate (once) the core on the page; resolves to its functions. */
export function loadCore(): Promise<Core> {
  return instantiating ?? compiledCore('core').then(startCore);
}

/** Compile (once) and instantiate (once) the full core on the page, its glue fetched only now:
 *  for the measured-data view, mounted once the first figures are on screen. */
export async function loadLabCore(): Promise<LabCore> {
  return startLabCore(await compiledCore('lab'));
}

/** Instantiate the full core from an already compiled `module` (once per realm; its glue,
 *  labCore.ts, is fetched only now). */
export async function startLabCore(module: WebAssembly.Module): Promise<LabCore> {
  return (await import('./labCore')).startLabCore(module);
}

/** The message of an error thrown by the core (a JS `Error` carrying the core's text). */
export function errorMessage(err: unknown): string {
  return err instanceof Error ? err.message : String(err);
}
