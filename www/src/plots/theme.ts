// Shared look of every plot: a colour-blind-safe palette (Okabe & Ito, 2008) and axis styling.
import type uPlot from 'uplot';

import { localDecimal } from '../format';

/** Okabe–Ito colours, distinguishable with the common colour-vision deficiencies. */
export const PALETTE = {
  blue: '#0072B2',
  vermillion: '#D55E00',
  green: '#009E73',
  purple: '#CC79A7',
  grey: '#7f7f7f',
} as const;

/** Tick labels in the UI's language (uPlot's own follow the browser's): its decimal separator,
 *  no digit grouping, the shortest text of each tick value. */
export const tickValues: uPlot.Axis.Values = (_u, splits) =>
  splits.map((v) => (v === null || v === undefined ? '' : localDecimal(String(Number(v.toPrecision(12)))).replace('-', '−')));

/** Axis with a label and a light grid. */
export function axis(label: string, extra: Partial<uPlot.Axis> = {}): uPlot.Axis {
  return {
    label,
    values: tickValues,
    labelSize: 20,
    size: 56,
    grid: { stroke: '#e4e4e4', width: 1 },
    ticks: { stroke: '#c8c8c8', width: 1 },
    ...extra,
  };
}

/** Height of one plot panel in CSS pixels. */
export const PLOT_HEIGHT = 260;
