// Shared look of every plot: a colour-blind-safe palette (Okabe & Ito, 2008) and axis styling.
import type uPlot from 'uplot';

/** Okabe–Ito colours, distinguishable with the common colour-vision deficiencies. */
export const PALETTE = {
  blue: '#0072B2',
  vermillion: '#D55E00',
  green: '#009E73',
  purple: '#CC79A7',
  grey: '#7f7f7f',
} as const;

/** Axis with a label and a light grid. */
export function axis(label: string, extra: Partial<uPlot.Axis> = {}): uPlot.Axis {
  return {
    label,
    labelSize: 20,
    size: 56,
    grid: { stroke: '#e4e4e4', width: 1 },
    ticks: { stroke: '#c8c8c8', width: 1 },
    ...extra,
  };
}

/** Height of one plot panel in CSS pixels. */
export const PLOT_HEIGHT = 260;
