// The full core, for what the first screen does not need (CSV import, measured data and the
// fit, the optimiser): the same functions as core.ts's plus those, from the second module
// (scripts/build-wasm.sh), compiled once per page (core.ts) and instantiated where it is used:
// the workers that run those jobs, and the page's measured-data view (core.ts's loadLabCore).
import init, * as lab from '../pkg-lab/servodyn.js';

/** The options of a CSV import and what the page sees of a table the worker keeps (declared by
 *  the full module only). */
export type { ImportOptions, TableSummary } from '../pkg-lab/servodyn.js';

/** The full module's exported functions. */
export type LabCore = Omit<typeof lab, 'default' | 'initSync'>;

let instantiating: Promise<LabCore> | undefined;

/** Instantiate the full core from the compiled `module` (once per realm). */
export function startLabCore(module: WebAssembly.Module): Promise<LabCore> {
  instantiating ??= init({ module_or_path: module }).then(() => lab);
  return instantiating;
}

