// Bode diagram: magnitude (dB) over phase (degrees), logarithmic frequency axis shared by both,
// cursors synchronised so a hover reads both at the same ω. Dashed lines mark 0 dB and −180°,
// where the gain and phase crossovers of the margins are read.
import uPlot from 'uplot';

import { t } from '../i18n';
import { autosize, widthOf } from './autosize';
import { axis, hoverValue, PALETTE, PLOT_HEIGHT } from './theme';

/** A live Bode diagram: call `update` with ω (rad/s), |G| in dB and ∠G in degrees. */
export interface BodePlot {
  update(w: Float64Array, magDb: Float64Array, phaseDeg: Float64Array): void;
  destroy(): void;
}

let nextSyncKey = 0;

/** Create the two stacked Bode panels inside `magContainer` and `phaseContainer`. */
export function createBodePlot(magContainer: HTMLElement, phaseContainer: HTMLElement): BodePlot {
  const sync = `bode-${nextSyncKey++}`;
  const panel = (container: HTMLElement, label: string, yLabel: string, color: string, reference: number): uPlot => {
    const options: uPlot.Options = {
      width: widthOf(container),
      height: PLOT_HEIGHT,
      scales: { x: { time: false, distr: 3, log: 10 } },
      series: [
        { label: 'ω (rad/s)', value: hoverValue },
        { label, value: hoverValue, stroke: color, width: 2, points: { show: false } },
      ],
      axes: [axis(t('tf.frequency')), axis(yLabel)],
      cursor: { sync: { key: sync } },
      hooks: { draw: [(u) => drawReference(u, reference)] },
    };
    return new uPlot(options, [[], []], container);
  };
  const mag = panel(magContainer, '|G(jω)| (dB)', t('tf.magnitude'), PALETTE.blue, 0);
  const phase = panel(phaseContainer, '∠G(jω) (°)', t('tf.phase'), PALETTE.vermillion, -180);
  const stops = [autosize(mag, magContainer), autosize(phase, phaseContainer)];
  return {
    update: (w, magDb, phaseDeg) => {
      mag.setData([w, magDb]);
      phase.setData([w, phaseDeg]);
    },
    destroy: () => {
      stops.forEach((stop) => stop());
      mag.destroy();
      phase.destroy();
    },
  };
}

/** Dashed horizontal line at `value` (y units) when it lies inside the plotted range. */
function drawReference(u: uPlot, value: number): void {
  const { min, max } = u.scales['y'] ?? {};
  if (min === undefined || max === undefined || value < min || value > max) return;
  const y = u.valToPos(value, 'y', true);
  const { ctx, bbox } = u;
  ctx.save();
  ctx.strokeStyle = PALETTE.grey;
  ctx.lineWidth = 1;
  ctx.setLineDash([6, 4]);
  ctx.beginPath();
  ctx.moveTo(bbox.left, y);
  ctx.lineTo(bbox.left + bbox.width, y);
  ctx.stroke();
  ctx.restore();
}
