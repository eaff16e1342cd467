// uPlot charts of the measured-data view: several series over one x axis (overlay of measured
// and simulated, residual, convergence of a fit), styled like www/src/plots/.
import uPlot from 'uplot';

import { autosize, widthOf } from '../plots/autosize';
import { axis, PALETTE, PLOT_HEIGHT } from '../plots/theme';

/** One plotted series. */
export interface SeriesSpec {
  label: string;
  color: string;
  dash?: number[];
}

/** A chart whose data are replaced whole. */
export interface MultiPlot {
  update(x: ArrayLike<number>, ys: ArrayLike<number>[]): void;
  destroy(): void;
}

/** Create a chart in `container` with the x label, y label and series; `logY` for a cost. */
export function createMultiPlot(
  container: HTMLElement,
  xLabel: string,
  yLabel: string,
  series: SeriesSpec[],
  logY = false,
): MultiPlot {
  const options: uPlot.Options = {
    width: widthOf(container),
    height: PLOT_HEIGHT,
    scales: { x: { time: false }, ...(logY ? { y: { distr: 3 } } : {}) },
    series: [
      { label: xLabel },
      ...series.map((s) => ({ label: s.label, stroke: s.color, width: 1.5, points: { show: false }, ...(s.dash ? { dash: s.dash } : {}) })),
    ],
    axes: [axis(xLabel), axis(yLabel)],
    legend: { show: true },
  };
  const chart = new uPlot(options, [[], ...series.map(() => [])], container);
  const stop = autosize(chart, container);
  return {
    update: (x, ys) => chart.setData([x as number[], ...(ys as number[][])]),
    destroy: () => {
      stop();
      chart.destroy();
    },
  };
}

export const MEASURED: SeriesSpec = { label: 'measured', color: PALETTE.grey };
export const SIMULATED: SeriesSpec = { label: 'simulated', color: PALETTE.vermillion };
export const START: SeriesSpec = { label: 'start values', color: PALETTE.vermillion };
export const FITTED: SeriesSpec = { label: 'fitted', color: PALETTE.green };
export const RESIDUAL: SeriesSpec = { label: 'residual measured − simulated', color: PALETTE.blue };
export const COST: SeriesSpec = { label: 'cost ½‖r‖²', color: PALETTE.purple };
