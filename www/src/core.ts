// The one door from the UI to the Rust core: compiles the WebAssembly modules once per page and
// hands out their exported functions. The types (Catalogue, ParamSpec, LawKind, ...) are
// generated from the Rust types by tsify (see crate/src/bindings/mod.rs) and emitted by
// wasm-bindgen into www/pkg/servodyn.d.ts; import them from here, never from ../pkg.
// Every call through the door is counted (`coreCalls`), so the benchmark page can show that an
// animation frame crosses into WebAssembly once.
//
// Loading: the page compiles the module while it downloads (coreModule.ts, streaming
// compilation) and instantiates it; the Web Workers (instrument/jobs.ts) are sent that compiled
// `WebAssembly.Module` and only instantiate it (`instantiateCore`), so the module's bytes cross
// the network and the compiler once, however many workers run. The second, full module (`lab`:
// CSV import, measured data, fit, optimiser) is compiled the same way, once, when it is first
// needed.
import init, * as wasm from '../pkg/servodyn.js';

import type { Frame, FrameRequest } from '../pkg/servodyn.js';
import { compileCoreModule, type CoreKind } from './coreModule';
import type { LabCore } from './labCore';

export type { ImportOptions, LabCore, TableSummary } from './labCore';
export type { CoreKind } from './coreModule';

export type * from '../pkg/servodyn.js';

/** The core's exported functions (everything but the loader). */
export type Core = Omit<typeof wasm, 'default' | 'initSync'>;

const compiling = new Map<CoreKind, Promise<WebAssembly.Module>>();
let instantiated: Promise<unknown> | undefined;
let instantiating: Promise<Core> | undefined;
let calls = 0;
/** The full module's `frame` once it is instantiated on this page (startLabCore). */
let fullFrame: Core['frame'] | undefined;

/** Calls into the WebAssembly module made through this door on this thread so far. */
export function coreCalls(): number {
  return calls;
}

/** `f`, its calls counted. */
function countedCall(f: (...a: unknown[]) => unknown): (...a: unknown[]) => unknown {
  return (...args) => { calls += 1; return f(...args); };
}

/** The module's exports with every plain function counted (classes pass through unchanged:
 *  wrapping them would break `new`). */
function counted(module: typeof wasm): Core {
  const door: Record<string, unknown> = {};
  for (const [name, value] of Object.entries(module)) {
    if (name === 'default' || name === 'initSync') continue;
    const isClass = typeof value === 'function' && Function.prototype.toString.call(value).startsWith('class');
    door[name] = typeof value === 'function' && !isClass ? countedCall(value as (...a: unknown[]) => unknown) : value;
  }
  return door as Core;
}

/** A compiled WebAssembly module (each compiled once per page; what the workers are started with).
 *  Marks `servodyn:core-compiled` / `servodyn:lab-compiled` when done (scripts/bench-load.mjs
 *  reads them to say where the load time goes). */
export function compiledCore(kind: CoreKind = 'core'): Promise<WebAssembly.Module> {
  let module = compiling.get(kind);
  if (!module) {
    // A failed download is not kept: the next call tries again (say, once the network is back).
    module = compileCoreModule(kind).then(
      (compiled) => {
        performance.mark(`servodyn:${kind}-compiled`);
        return compiled;
      },
      (err: unknown) => {
        compiling.delete(kind);
        throw err;
      },
    );
    compiling.set(kind, module);
  }
  return module;
}

/** Instantiate the core from an already compiled `module` (once per realm), without handing out
 *  its functions: the worker imports the few it calls by name (below), so that its bundle keeps
 *  only their glue. */
export function instantiateCore(module: WebAssembly.Module): Promise<void> {
  instantiated ??= init({ module_or_path: module });
  return instantiated.then(() => undefined);
}

/** The function the worker calls on the first screen's core (after `instantiateCore`): the
 *  deferred views of a frame. */
export { frame } from '../pkg/servodyn.js';

/** Which module answers the page's frames: the first screen's until the full one is
 *  instantiated on the page (startLabCore). */
export function frameModule(): CoreKind {
  return fullFrame ? 'lab' : 'core';
}

/** The frame boot.ts's warm-up computed for `request`, when the page's calls so far asked
 *  exactly its requests, in its order (the page's first frame, then its figures; the same
 *  instance answered them: the same numbers); the first other request drops them. Marks
 *  `servodyn:warm-frame-taken` for each taken (scripts/bench-load.mjs counts them). */
function warmFrame(request: FrameRequest): Frame | undefined {
  const next = globalThis.servodynWarmFrames?.shift();
  if (next?.request === JSON.stringify(request)) {
    performance.mark('servodyn:warm-frame-taken');
    return next.frame as Frame;
  }
  globalThis.servodynWarmFrames = undefined;
  return undefined;
}

/** Instantiate the core from an already compiled `module` (once per realm); its functions,
 *  counted. (The catalogue is not among them: the build writes it, state/catalogue.ts.)
 *  Marks `servodyn:core-ready` when done. */
export function startCore(module: WebAssembly.Module): Promise<Core> {
  instantiating ??= instantiateCore(module).then(() => {
    performance.mark('servodyn:core-ready');
    const door = counted(wasm);
    const frame: Core['frame'] = (request, into) => warmFrame(request) ?? (fullFrame ?? wasm.frame)(request, into);
    return { ...door, frame: countedCall(frame as (...a: unknown[]) => unknown) as Core['frame'] };
  });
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
 *  labCore.ts, is fetched only now). From then on the page's core answers `frame` with the full
 *  module's: the same Rust code, compiled for speed (opt-level 3) where the first screen's module
 *  is compiled for size (opt-level "z", about twice as slow a frame; README, "The instrument's
 *  frame"). The full module is on the page once the first figures are (platform/app.ts), so a
 *  slider dragged after the load's first seconds is drawn from it. */
export async function startLabCore(module: WebAssembly.Module): Promise<LabCore> {
  const lab = await (await import('./labCore')).startLabCore(module);
  fullFrame = lab.frame as unknown as Core['frame'];
  return lab;
}

/** The message of an error thrown by the core (a JS `Error` carrying the core's text). */
export function errorMessage(err: unknown): string {
  return err instanceof Error ? err.message : String(err);
}
