// Web Workers for the custom element on a page of another origin. Browsers refuse to start a
// worker from a script of another origin, and the panel's worker script lives beside this
// module (servodyn's origin), not beside the host page. So, only when this module was loaded
// from another origin than the page, the page's `Worker` constructor is wrapped: a module worker
// whose script is on another http(s) origin is started from a same-origin blob: module that
// imports it (the import is an ordinary CORS module fetch). Every other call is unchanged.
// The host page's CSP must then allow `worker-src blob:` (docs/embedding.md).

let installed = false;

/** Install the wrapper if this module is cross-origin to the page (once). */
export function allowCrossOriginModuleWorkers(): void {
  if (installed || new URL(import.meta.url).origin === location.origin) return;
  installed = true;
  const Native = globalThis.Worker;
  class CrossOriginWorker extends Native {
    constructor(url: string | URL, options?: WorkerOptions) {
      const target = new URL(url, document.baseURI);
      const foreign = target.origin !== location.origin && /^https?:$/.test(target.protocol);
      if (!foreign || options?.type !== 'module') {
        super(url, options);
        return;
      }
      const shim = new Blob([`import ${JSON.stringify(target.href)};\n`], { type: 'text/javascript' });
      super(URL.createObjectURL(shim), options);
    }
  }
  globalThis.Worker = CrossOriginWorker;
}
