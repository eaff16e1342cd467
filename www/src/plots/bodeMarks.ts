// Marks on the Bode diagram, as MATLAB's `margin` plot draws them: at each phase crossover the
// gain margin as a segment from the magnitude curve up to 0 dB, at each gain crossover the
// phase margin as a segment from −180° to the phase curve, each labelled with its value and
// frequency; the −3 dB bandwidth and the resonance peak on the magnitude. Values from the
// core's FrequencyFigures record; only the drawing is here.
import type uPlot from 'uplot';

import type { FrequencyFigures } from '../core';
import { formatNumber } from '../format';
import { t } from '../i18n';
import type { Overlay } from './curveLayer';
import { useFont } from './theme';

const MARK = '#D55E00';

/** Where (ω, y) falls on the plot in canvas pixels, or null outside the scales. */
function at(u: uPlot, w: number, y: number): [number, number] | null {
  const xs = u.scales['x'];
  const ys = u.scales['y'];
  if (!xs || !ys || xs.min == null || xs.max == null || ys.min == null || ys.max == null) return null;
  if (!(w >= xs.min && w <= xs.max)) return null;
  const yc = Math.min(Math.max(y, ys.min), ys.max);
  return [u.valToPos(w, 'x', true), u.valToPos(yc, 'y', true)];
}

/** Paint `marks` in the marks' colour, line width and font (set once for all of them). */
function painted(ctx: CanvasRenderingContext2D, marks: () => void): void {
  const ratio = window.devicePixelRatio || 1;
  useFont(ctx, `${12 * ratio}px system-ui, sans-serif`);
  ctx.save();
  ctx.strokeStyle = MARK;
  ctx.fillStyle = MARK;
  ctx.lineWidth = 1.5 * ratio;
  marks();
  ctx.restore();
}

/** A mark at ω = `w` from `from` to `to` (a dot at `from` unless dashed) and its label; inside
 *  `painted`. */
function segment(u: uPlot, ctx: CanvasRenderingContext2D, w: number, from: number, to: number, label: string, dashed = false): void {
  const a = at(u, w, from);
  const b = at(u, w, to);
  if (!a || !b) return;
  const ratio = window.devicePixelRatio || 1;
  ctx.setLineDash(dashed ? [4 * ratio, 3 * ratio] : []);
  ctx.beginPath();
  ctx.moveTo(a[0], a[1]);
  ctx.lineTo(b[0], b[1]);
  ctx.stroke();
  ctx.setLineDash([]);
  if (!dashed) {
    ctx.beginPath();
    ctx.arc(a[0], a[1], 3 * ratio, 0, 2 * Math.PI);
    ctx.fill();
  }
  const right = a[0] > u.bbox.left + u.bbox.width * 0.7;
  ctx.textAlign = right ? 'right' : 'left';
  ctx.fillText(label, a[0] + (right ? -5 : 5) * ratio, (a[1] + b[1]) / 2);
}

/** Gain margins, bandwidth and resonance on the magnitude plot (dB). */
export function magnitudeMarks(f: FrequencyFigures, margins: boolean): Overlay {
  return (u, ctx) => painted(ctx, () => {
    if (margins) {
      for (const c of f.margins.phase_crossings) {
        const db = 20 * Math.log10(c.margin);
        segment(u, ctx, c.frequency, -db, 0, t('bode.markAt', { mark: `GM = ${formatNumber(db, 'dB', 3)}`, frequency: formatNumber(c.frequency, 'rad/s', 3) }));
      }
      for (const c of f.margins.gain_crossings) segment(u, ctx, c.frequency, 0, 0, `ω_c = ${formatNumber(c.frequency, 'rad/s', 3)}`);
    }
    if (f.bandwidth !== null) {
      const xs = u.scales['x'];
      const ys = u.scales['y'];
      if (xs?.min != null && ys?.min != null) segment(u, ctx, f.bandwidth, ys.min, ys.max ?? ys.min, `ω_b = ${formatNumber(f.bandwidth, 'rad/s', 3)}`, true);
    }
    if (f.resonance) segment(u, ctx, f.resonance.frequency, f.resonance.peak_db, f.resonance.peak_db, t('bode.markAt', { mark: `M_r = ${formatNumber(f.resonance.peak_db, 'dB', 3)}`, frequency: formatNumber(f.resonance.frequency, 'rad/s', 3) }));
  });
}

/** Phase margins on the phase plot (degrees): segments from −180° to −180° + PM. */
export function phaseMarks(f: FrequencyFigures): Overlay {
  return (u, ctx) => painted(ctx, () => {
    for (const c of f.margins.gain_crossings) segment(u, ctx, c.frequency, -180 + c.margin, -180, t('bode.markAt', { mark: `PM = ${formatNumber(c.margin, '°', 3)}`, frequency: formatNumber(c.frequency, 'rad/s', 3) }));
    for (const c of f.margins.phase_crossings) segment(u, ctx, c.frequency, -180, -180, `ω₁₈₀ = ${formatNumber(c.frequency, 'rad/s', 3)}`);
  });
}

/** One line for the text alternative and the caption. */
export function bodeCaption(f: FrequencyFigures, margins: boolean, loopMargins: string | null): string {
  const m = f.margins;
  const parts: string[] = [];
  if (margins) {
    parts.push(t('bode.gainMargin', { value: m.gain_margin_db === null ? t('bode.noPhaseCrossover') : formatNumber(m.gain_margin_db, 'dB', 3) }));
    parts.push(t('bode.phaseMargin', { value: m.phase_margin === null ? t('bode.noGainCrossover') : formatNumber(m.phase_margin, '°', 3) }));
  } else if (loopMargins) {
    parts.push(loopMargins);
  }
  if (f.bandwidth !== null) parts.push(t('bode.bandwidth', { value: formatNumber(f.bandwidth, 'rad/s', 3) }));
  if (f.resonance) parts.push(t('bode.resonance', { peak: formatNumber(f.resonance.peak_db, 'dB', 3), frequency: formatNumber(f.resonance.frequency, 'rad/s', 3) }));
  return parts.length > 0 ? t('bode.caption', { parts: parts.join('; ') }) : '';
}
