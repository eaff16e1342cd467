// The figures drawn on the time plots where they are read: the rise band (10 %–90 % of the
// steady state, or the bounds of a rise-time definition), the settling band ±band around the
// steady state with t_s, the response time t_r and the overshoot peak (a_max on the
// acceleration). Every number is the core's figures record (crate/src/analysis/figures.rs);
// this file only places it: the record's times are from the step, so they are shifted by the
// step's start, and its values are in internal units, so they take the frame's display factor.
import type uPlot from 'uplot';

import type { CharacteristicFigures, FigureValue, Figures, ResponseTimeInfo } from '../core';
import { formatNumber } from '../format';
import { t } from '../i18n';
import type { Marks } from './curveLayer';
import { PALETTE, useFont } from './theme';

/** Where the record's figures sit on the plots. */
export interface MarkPlacement {
  /** Start time (s) of the step the figures describe. */
  t0: number;
  /** Internal → display factor of the plotted values (the frame's `length_factor`). */
  factor: number;
  /** The core's definitions of t_r (`catalogue().figures.response_time`): the rise band's
   *  bounds when t_r is not itself a rise time. */
  riseDefinitions: readonly ResponseTimeInfo[];
}

const value = (v: FigureValue): number | null => (v.status === 'defined' && Number.isFinite(v.value) ? v.value : null);

/** The rise band's bounds (fractions of the steady state): the definition's when t_r is a rise
 *  time, else the catalogue's defaults of the rise definition. */
function riseBounds(figures: Figures, place: MarkPlacement): [number, number] | null {
  const def = figures.definitions.response_time;
  if (def.kind === 'rise') return [def.low, def.high];
  const params = place.riseDefinitions.find((d) => d.kind === 'rise')?.params ?? [];
  const low = params.find((p) => p.key === 'low')?.default;
  const high = params.find((p) => p.key === 'high')?.default;
  return low === undefined || high === undefined ? null : [low, high];
}

/** The marks of `c` (one characteristic) on its plot; null when it has nothing to mark. They
 *  depend on the figures and the plot's scales, and an extreme's mark on the sign of the live
 *  curve where it sits (`key`). */
export function characteristicMarks(figures: Figures, c: CharacteristicFigures, place: MarkPlacement, primary: boolean): Marks | null {
  const yInf = value(c.steady_state);
  const peak = value(c.peak);
  const peakTime = value(c.peak_time);
  const tr = value(c.response_time);
  const ts = value(c.settling_time);
  const overshoot = value(c.overshoot);
  const settles = yInf !== null && yInf !== 0;
  // Where the response does not settle only the acceleration's peak (a_max) is a figure to read.
  const extreme = !settles && c.characteristic === 'acceleration';
  if (!settles && (!extreme || peak === null || peakTime === null)) return null;
  const band = figures.definitions.settling_band;
  const rise = riseBounds(figures, place);
  const f = place.factor;
  const paint = (u: uPlot, ctx: CanvasRenderingContext2D): void => {
    const { bbox } = u;
    const px = (t: number): number => u.valToPos(place.t0 + t, 'x', true);
    const py = (y: number): number => u.valToPos(y * f, 'y', true);
    const ratio = window.devicePixelRatio || 1;
    const font = `${Math.round(11 * ratio)}px system-ui, sans-serif`;
    const left = bbox.left;
    const right = bbox.left + bbox.width;
    useFont(ctx, font);
    ctx.save();
    ctx.beginPath();
    ctx.rect(bbox.left, bbox.top, bbox.width, bbox.height);
    ctx.clip();
    ctx.textAlign = 'left';
    ctx.textBaseline = 'alphabetic';
    ctx.lineWidth = ratio;
    /** A label right of `x`, moved left where it would leave the plot. */
    const label = (text: string, x: number, y: number, color: string): void => {
      ctx.fillStyle = color;
      ctx.fillText(text, Math.min(x + 3 * ratio, right - widthOf(ctx, font, text) - 2 * ratio), y);
    };
    if (settles) {
      // Rise band: a light strip between the two fractions of the steady state.
      if (rise) {
        const [a, b] = [py(rise[0] * yInf), py(rise[1] * yInf)];
        ctx.fillStyle = 'rgba(0,158,115,0.10)';
        ctx.fillRect(left, Math.min(a, b), bbox.width, Math.abs(b - a));
        label(t('marks.riseBand', { low: String(Math.round(rise[0] * 100)), high: String(Math.round(rise[1] * 100)) }), left, Math.min(a, b) + 12 * ratio, PALETTE.green);
      }
      // Settling band: dashed lines at y∞·(1 ± band), from t_s on when it exists.
      const from = ts === null ? left : Math.max(left, px(ts));
      ctx.strokeStyle = PALETTE.purple;
      ctx.setLineDash([4 * ratio, 3 * ratio]);
      for (const k of [1 - band, 1 + band]) {
        const y = py(k * yInf);
        ctx.beginPath();
        ctx.moveTo(from, y);
        ctx.lineTo(right, y);
        ctx.stroke();
      }
      ctx.setLineDash([]);
      const vertical = (t: number, text: string, color: string, row: number): void => {
        const x = px(t);
        ctx.strokeStyle = color;
        ctx.beginPath();
        ctx.moveTo(x, bbox.top);
        ctx.lineTo(x, bbox.top + bbox.height);
        ctx.stroke();
        // At the foot of the plot, where a step response has long left (the peak is at the top).
        label(text, x, bbox.top + bbox.height - (4 + 12 * row) * ratio, color);
      };
      if (ts !== null) vertical(ts, `t_s ${formatNumber(ts, 's', 3)} (±${formatNumber(Math.round(band * 1000) / 10)} %)`, PALETTE.purple, 1);
      if (tr !== null && primary) vertical(tr, `t_r ${formatNumber(tr, 's', 3)}`, PALETTE.vermillion, 0);
    }
    // The peak: the overshoot where the response settles, a_max-like extremes elsewhere.
    if (peak !== null && peakTime !== null && (extreme || (settles && overshoot !== null && overshoot > 0))) {
      const sign = settles ? Math.sign(yInf) : signAt(u, place.t0 + peakTime);
      const [x, y] = [px(peakTime), py(sign * peak)];
      ctx.fillStyle = PALETTE.vermillion;
      ctx.beginPath();
      ctx.arc(x, y, 3.5 * ratio, 0, 2 * Math.PI);
      ctx.fill();
      const text = extreme ? `a_max ${formatNumber(peak * f, '', 3)}` : t('marks.overshoot', { value: formatNumber(overshoot ?? 0, '%', 3) });
      label(text, x + 3 * ratio, y + (y < bbox.top + 20 * ratio ? 12 : -5) * ratio, PALETTE.vermillion);
    }
    ctx.restore();
  };
  return extreme && peakTime !== null ? { paint, key: (u) => String(signAt(u, place.t0 + peakTime)) } : { paint };
}

/** Widths (px) of the labels drawn, by font and text with its digits as 0: measuring a text
 *  costs more than drawing it (Chromium computes its glyphs' bounds), and while a slider moves a
 *  label keeps its words and changes its digits, which the UI's fonts draw at one width. */
const widths = new Map<string, number>();
const MAX_WIDTHS = 256;
function widthOf(ctx: CanvasRenderingContext2D, font: string, text: string): number {
  const key = `${font}\u0000${text.replace(/[0-9]/g, '0')}`;
  let width = widths.get(key);
  if (width === undefined) {
    if (widths.size >= MAX_WIDTHS) widths.clear();
    width = ctx.measureText(text).width;
    widths.set(key, width);
  }
  return width;
}

/** Sign of the live curve (the last series) at the sample nearest `t`: the record gives |y|. */
function signAt(u: uPlot, t: number): number {
  const xs = u.data[0] as ArrayLike<number>;
  const ys = u.data[u.data.length - 1] as ArrayLike<number | null | undefined>;
  let [lo, hi] = [0, xs.length - 1];
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if ((xs[mid] ?? 0) < t) lo = mid; else hi = mid;
  }
  const i = Math.abs((xs[lo] ?? 0) - t) <= Math.abs((xs[hi] ?? 0) - t) ? lo : hi;
  return (ys[i] ?? 0) < 0 ? -1 : 1;
}
