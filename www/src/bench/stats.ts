// What the benchmark page's timings share: the median of a list and the wait for the next
// animation frame.

/** Median of a non-empty list. */
export function median(values: number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? (sorted[mid] as number) : ((sorted[mid - 1] as number) + (sorted[mid] as number)) / 2;
}

/** Resolves at the next animation frame's callbacks (with their time stamp, ms). */
export const nextFrame = (): Promise<number> => new Promise((resolve) => requestAnimationFrame(resolve));
