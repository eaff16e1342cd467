// uPlot charts of the measured-data view: several series over one x axis (overlay of measured
// and simulated, residual, convergence of a fit), styled like www/src/plots/.
import uPlot from 'uplot';


import { t } from '../i18n';
import '../i18n/en-measured';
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

// Labels are read when a plot is built (getters), so they follow the language in force.
export const MEASURED: SeriesSpec = { get label() { return t('series.measuredRecord'); }, color: PALETTE.grey };
export const SIMULATED: SeriesSpec = { get label() { return t('series.simulated'); }, color: PALETTE.vermillion };
export const START: SeriesSpec = { get label() { return t('series.start'); }, color: PALETTE.vermillion };
export const FITTED: SeriesSpec = { get label() { return t('series.fitted'); }, color: PALETTE.green };
export const RESIDUAL: SeriesSpec = { get label() { return t('series.residual'); }, color: PALETTE.blue };
export const COST: SeriesSpec = { get label() { return t('fit.cost'); }, color: PALETTE.purple };

/** A measured characteristic's name in the language in force. */
export const characteristicName = (c: string): string =>
  ({ displacement: t('characteristic.displacement'), velocity: t('characteristic.velocity'), acceleration: t('characteristic.acceleration'), input: t('characteristic.input') })[c] ?? c;
