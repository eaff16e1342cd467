// Text alternatives of the plots (a screen reader cannot read a canvas): what a plot shows and
// its key numbers in one sentence, kept in the plot's `aria-label`, rewritten at most every
// DESCRIBE_MS while a slider moves, so assistive tools are not flooded.
import { formatNumber } from '../format';
import type { Stability } from '../core';
import { t } from '../i18n';

/** Least time (ms) between two rewrites of a plot's description. */
export const DESCRIBE_MS = 500;

/** `run` at most every `ms`: a call inside the wait is run once at its end (the last one wins). */
export function throttled(run: () => void, ms = DESCRIBE_MS): () => void {
  let last = -Infinity;
  let timer: ReturnType<typeof setTimeout> | undefined;
  return () => {
    const wait = last + ms - performance.now();
    if (wait <= 0) {
      last = performance.now();
      run();
    } else if (timer === undefined) {
      timer = setTimeout(() => {
        timer = undefined;
        last = performance.now();
        run();
      }, wait);
    }
  };
}

/** Smallest and largest finite value of `values`, or null when there is none. */
function extent(values: ArrayLike<number>): [number, number] | null {
  let lo = Infinity;
  let hi = -Infinity;
  for (let i = 0; i < values.length; i++) {
    const v = values[i] ?? NaN;
    if (Number.isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
  }
  return lo <= hi ? [lo, hi] : null;
}

/** One sentence on a curve: its x span, its y range and its last value (units given). */
export function curveSummary(
  x: ArrayLike<number>, y: ArrayLike<number>, xName: string, yName: string, xUnit: string, yUnit: string,
): string {
  const xs = extent(x);
  const ys = extent(y);
  if (!xs || !ys) return t('describe.empty');
  return t('describe.curve', {
    x: xName, x0: formatNumber(xs[0]), x1: formatNumber(xs[1], xUnit),
    y: yName, y0: formatNumber(ys[0]), y1: formatNumber(ys[1], yUnit),
    last: formatNumber(y[y.length - 1] ?? null, yUnit),
  });
}

/** The root plane in one sentence: how many poles and zeros, and the core's stability verdict
 *  (with the number of poles right of the axis); without a verdict, the counts alone. */
export function rootsSummary(poles: number, zeros: number, stability: { verdict: Stability; unstable: number } | null): string {
  const verdict = stability === null ? '' : stability.verdict === 'unstable' ? t('describe.unstable', { n: String(stability.unstable) }) : t(`describe.${stability.verdict}`);
  return t('describe.roots', { poles: String(poles), zeros: String(zeros), verdict });
}
