// Keep a uPlot chart as wide as its container.
import type uPlot from 'uplot';

/** Width available inside `container` for a chart (at least 240 px). */
export function widthOf(container: HTMLElement): number {
  return Math.max(240, Math.floor(container.clientWidth));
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
