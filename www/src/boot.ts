// The first script a page that draws the instrument runs (www/vite.config.ts puts it, `async`,
// ahead of the page's own): it starts compiling the first screen's WebAssembly module as the
// module downloads, instead of once every script of the page has downloaded and run (README,
// "Weight and load time"). coreModule.ts takes the compilation it started. Once the module is
// compiled, if the page's scripts have not taken it yet (they usually are still downloading),
// it starts the core and warms it up: a browser compiles a WebAssembly function at its first
// call, on the calling thread, so the first frame's functions are compiled while the main
// thread would wait for the scripts, not in the page's first frame. The page's door (core.ts)
// then finds the core started.
import init, { frame } from '../pkg/servodyn.js';
import warmUp from 'virtual:servodyn-warm-up';

import { compileWasm, CORE_URL } from './compileWasm';

if (globalThis.servodynEarlyCore === undefined) {
  const compiling = compileWasm(CORE_URL);
  // A failure is the taker's to report (it then compiles again); unhandled until taken, it
  // would be a console error on a page that has not asked yet.
  compiling.catch(() => undefined);
  globalThis.servodynEarlyCore = compiling;
  // The page's first number formatting starts the engine's internationalisation library (in
  // Chromium ≈ 20 ms on the main thread, once per page: uPlot's module makes a NumberFormat and
  // a DateTimeFormat as it loads, the panel then asks for the language's decimal separator).
  // Started here, while the main thread waits for the page's scripts and the module, it is off
  // the first figures' path.
  new Intl.NumberFormat(navigator.language).format(1.5);
  new Intl.DateTimeFormat().resolvedOptions();
  // The warm-up's answers are kept for the page's first frame, which takes them when it asks
  // the same requests (core.ts, `warmFrame`); its errors are dropped (the page asks again).
  const untaken = (): boolean => globalThis.servodynEarlyCore === compiling;
  compiling
    .then(async (module) => {
      if (!untaken()) return;
      await init({ module_or_path: module });
      if (!untaken()) return;
      // The two calls the page's first frame makes for the default design (instrument/warmUp.ts,
      // evaluated at build time): the frame, then the figure table it deferred. They compile
      // the core's functions the first frame runs ahead of it, and their answers are the first
      // frame's when it asks exactly these requests (a design restored from a link or the
      // autosave asks others, and computes its own).
      globalThis.servodynWarmFrames = warmUp.map((request) => ({ request: JSON.stringify(request), frame: frame(request) }));
      // Read by scripts/bench-load.mjs (`core_warmed`, `warmed_loads`).
      performance.mark('servodyn:core-warmed');
    })
    .catch(() => undefined);
}
