// The moment a visitor first sees the instrument working: the first plots and figures are on
// screen. It is marked as `performance.mark('servodyn:first-figures')` (read by the load
// benchmark, scripts/bench-load.mjs, and by any tool), and what is not needed for the first
// screen waits for it: the panel's background jobs (the worker's start) for the mark itself;
// the code of closed drawers, the full module and the service worker's app-shell cache for the
// mark and an idle moment.

/** Name of the performance mark. */
export const FIRST_FIGURES = 'servodyn:first-figures';

/** Longest wait for the mark before idle work starts anyway (a page without figures), ms. */
const MARK_TIMEOUT_MS = 5000;

let marked = false;

/** Mark the first plots and figures as painted (once per page): called when the first figures
 *  are in the DOM, the mark is set in the next animation frame, just before that frame paints. */
export function markFirstFigures(): void {
  if (marked) return;
  marked = true;
  requestAnimationFrame(() => performance.mark(FIRST_FIGURES));
}

/** Run `work` once the first figures are marked (or MARK_TIMEOUT_MS passed) and the page is idle. */
export function afterFirstFigures(work: () => void): void {
  whenFirstFigures(() => {
    if ('requestIdleCallback' in window) requestIdleCallback(work, { timeout: 2000 });
    else setTimeout(work, 200);
  });
}

/** Run `work` as soon as the first figures are marked (or MARK_TIMEOUT_MS passed). */
export function whenFirstFigures(work: () => void): void {
  if (performance.getEntriesByName(FIRST_FIGURES).length > 0) {
    work();
    return;
  }
  let done = false;
  const once = (): void => {
    if (done) return;
    done = true;
    observer.disconnect();
    clearTimeout(timer);
    work();
  };
  const observer = new PerformanceObserver((list) => {
    if (list.getEntriesByName(FIRST_FIGURES).length > 0) once();
  });
  observer.observe({ type: 'mark' });
  const timer = setTimeout(once, MARK_TIMEOUT_MS);
}
