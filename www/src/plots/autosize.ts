// Keep a plot as wide as its container, and as tall as its cell where the layout asks for it.
import type uPlot from 'uplot';

/** Width available inside `container` for a chart (at least 240 px). */
export function widthOf(container: HTMLElement): number {
  return Math.max(240, Math.floor(container.clientWidth));
}

/** Smallest plot height (CSS px) a fitted plot is given, however small its cell. */
const MIN_FIT_HEIGHT = 60;

/**
 * Height for a plot in `box`: the box's own height when the style sheet sets `--plot-fit: 1` on
 * it or an ancestor (the front panel's grid cells, whose height the layout fixes), less `other`
 * px taken by what sits beside the plot in the box; else `fallback` (a plot keeps its height
 * where the page scrolls: phone, embedded, stacked).
 */
export function heightOf(box: HTMLElement, fallback: number, other = 0): number {
  if (getComputedStyle(box).getPropertyValue('--plot-fit').trim() !== '1') return fallback;
  return Math.max(MIN_FIT_HEIGHT, Math.floor(box.clientHeight - other));
}

/** Resize `chart` whenever `container` changes width; returns a function that stops it. */
export function autosize(chart: uPlot, container: HTMLElement): () => void {
  const observer = new ResizeObserver(() => {
    const width = widthOf(container);
    if (width !== chart.width) chart.setSize({ width, height: chart.height });
  });
  observer.observe(container);
  return () => observer.disconnect();
}
