// The full module's URL, in a chunk of its own that coreModule.ts imports on first use.

/** The full module (CSV import, fit, optimiser and everything the first screen's has). */
export const LAB_URL = new URL('../pkg-lab/servodyn_bg.wasm', import.meta.url);
