// A time-response plot (output against time), e.g. the step response.
import uPlot from 'uplot';

import { t } from '../i18n';
import { autosize, widthOf } from './autosize';
import { axis, hoverValue, PALETTE, PLOT_HEIGHT } from './theme';

/** A live time plot: call `update` with new samples, the axes rescale. */
export interface TimePlot {
  update(t: Float64Array, y: Float64Array): void;
  destroy(): void;
}

/** Create a time plot inside `container` with a series named `seriesLabel` and a y-axis label. */
export function createTimePlot(container: HTMLElement, seriesLabel: string, yLabel: string): TimePlot {
  const options: uPlot.Options = {
    width: widthOf(container),
    height: PLOT_HEIGHT,
    scales: { x: { time: false } },
    series: [
      { label: 't (s)', value: hoverValue },
      { label: seriesLabel, value: hoverValue, stroke: PALETTE.blue, width: 2, points: { show: false } },
    ],
    axes: [axis(t('tf.time')), axis(yLabel)],
    legend: { show: true },
  };
  const chart = new uPlot(options, [[], []], container);
  const stop = autosize(chart, container);
  return {
    update: (t, y) => chart.setData([t, y]),
    destroy: () => {
      stop();
      chart.destroy();
    },
  };
}
