// A line chart in layers: uPlot's own canvas holds what changes only with the scales, the
// size, the theme or the language (axes, grid, ticks and their numbers, axis labels); a canvas
// above it holds the curves and the marks painted with them, which change in every frame of a
// drag; a third, above both, holds marks that change only with their own inputs (the time
// plots' figures, which the worker answers a few times a second while a slider moves): it is
// painted again only when they or the scales change. A frame whose data keeps the scales uPlot
// would choose paints the curves layer alone: the ≈ 70 tick and label texts of a redraw (canvas
// text is the costliest thing a plot draws) and the grid are left as they are, and so are the
// figures' marks (their bands, lines and labels cost ≈ 0.3 ms a frame in Chromium, the time
// plots' largest part, session 8). The curves are stroked as uPlot strokes a series (its line
// width at the device pixel ratio, half-pixel alignment, clip to the plot area; uPlot.esm.js
// `drawPath`), with the same path (linePath.ts), so a layered frame paints what a full redraw
// paints.
import uPlot from 'uplot';

import { flatten } from './export';
import { linePath } from './linePath';
import { resetFont } from './theme';

/** Paints on a layer of a drawn chart (canvas pixels, via `u.valToPos(…, true)`). */
export type Overlay = (u: uPlot, ctx: CanvasRenderingContext2D) => void;

/** Marks that depend on their own inputs, the chart's scales and size, and what `key` says of
 *  the chart's data (e.g. the sign of a curve where a mark sits; absent: nothing). A new Marks
 *  object means new inputs. */
export interface Marks {
  paint: Overlay;
  key?: (u: uPlot) => string;
}

/** The layers of chart `u` above uPlot's canvas (under its cursor and selection). */
export interface CurveLayer {
  /** Clear the curves layer and paint every shown series, then `overlays` in order; paint
   *  `marks` on the marks layer unless it already shows them at these scales. */
  paint(u: uPlot, overlays: readonly Overlay[], marks: Marks | null): void;
  /** The layers composed over uPlot's canvas (a PNG export of the chart as seen). */
  composed(u: uPlot): HTMLCanvasElement;
}

/** A canvas over the whole chart, after `before` (not under the pointer, hidden from readers). */
function layerCanvas(className: string, before: Element): HTMLCanvasElement {
  const canvas = document.createElement('canvas');
  canvas.className = className;
  canvas.setAttribute('aria-hidden', 'true');
  canvas.style.cssText = 'position:absolute;left:0;top:0;width:100%;height:100%;pointer-events:none';
  before.after(canvas);
  return canvas;
}

/** Size `canvas` as uPlot's `like` (device px); whether it was resized (which clears it and
 *  resets its context). */
function sized(canvas: HTMLCanvasElement, like: HTMLCanvasElement): boolean {
  if (canvas.width === like.width && canvas.height === like.height) return false;
  canvas.width = like.width;
  canvas.height = like.height;
  resetFont(canvas);
  return true;
}

/** What marks depend on in chart `u` besides themselves: its scales, plot area and size. */
function scalesOf(u: uPlot): string {
  const [x, y] = [u.scales['x'], u.scales['y']];
  const { left, top, width, height } = u.bbox;
  return `${x?.min} ${x?.max} ${y?.min} ${y?.max} ${left} ${top} ${width} ${height}`;
}

/** Create the layers of `u` (call once the chart is built); the marks layer is made when marks
 *  are first painted. */
export function curveLayer(u: uPlot): CurveLayer {
  const canvas = layerCanvas('u-curves', u.ctx.canvas);
  const ctx = canvas.getContext('2d');
  let marksCanvas: HTMLCanvasElement | null = null;
  /** The marks on the marks layer and what they were painted at. */
  let shown: { marks: Marks | null; at: string } = { marks: null, at: '' };
  const paintMarks = (chart: uPlot, marks: Marks | null): void => {
    if (!marks && !marksCanvas) return;
    marksCanvas ??= layerCanvas('u-marks', canvas);
    const resized = sized(marksCanvas, chart.ctx.canvas);
    const at = marks ? `${scalesOf(chart)} ${marks.key?.(chart) ?? ''}` : '';
    if (!resized && marks === shown.marks && at === shown.at) return;
    shown = { marks, at };
    const mctx = marksCanvas.getContext('2d');
    if (!mctx) return;
    if (!resized) mctx.clearRect(0, 0, marksCanvas.width, marksCanvas.height);
    marks?.paint(chart, mctx);
  };
  return {
    paint: (chart, overlays, marks) => {
      if (!ctx) return;
      if (!sized(canvas, chart.ctx.canvas)) ctx.clearRect(0, 0, canvas.width, canvas.height);
      for (let i = 1; i < chart.series.length; i++) if (chart.series[i]?.show) strokeSeries(chart, ctx, i);
      overlays.forEach((overlay) => overlay(chart, ctx));
      paintMarks(chart, marks);
    },
    composed: (chart) => flatten([chart.ctx.canvas, canvas, ...(marksCanvas ? [marksCanvas] : [])]),
  };
}

/** Stroke series `i` of `u` on `ctx` as uPlot's `drawPath` strokes a line series: width at the
 *  pixel ratio (rounded to 0.001 px), shifted by half a pixel for an odd width, clipped to the
 *  plot area grown by half the width, round joins and butt caps. */
function strokeSeries(u: uPlot, ctx: CanvasRenderingContext2D, i: number): void {
  const s = u.series[i];
  const ys = u.data[i];
  if (!s || !ys || ys.length === 0) return;
  const ratio = uPlot.pxRatio;
  const width = Math.round((s.width ?? 1) * ratio * 1000) / 1000;
  if (!(width > 0)) return;
  const paths = linePath(u, i, 0, ys.length - 1);
  if (!paths?.stroke) return;
  const offset = (width % 2) / 2;
  const { left, top, width: w, height: h } = u.bbox;
  const clip = new Path2D();
  clip.rect(left - width / 2, top - width / 2, w + width, h + width);
  ctx.save();
  if (offset > 0) ctx.translate(offset, offset);
  ctx.clip(clip);
  ctx.strokeStyle = typeof s.stroke === 'function' ? String(s.stroke(u, i)) : String(s.stroke ?? '#000');
  ctx.lineWidth = width;
  ctx.lineJoin = 'round';
  ctx.lineCap = 'butt';
  ctx.setLineDash(s.dash ?? []);
  ctx.stroke(paths.stroke as Path2D);
  ctx.restore();
}

/** A path builder that draws nothing: the series' curves are the layer's. */
export const noPath: uPlot.Series.PathBuilder = () => null;

/**
 * Whether new `data` keeps the scales uPlot shows now, as uPlot's auto-ranging would set them
 * (uPlot.esm.js `autoScaleX`, `setScales`): x from the first to the last sample through the x
 * scale's range function, y from the least to the greatest value of the shown series (nulls
 * skipped) through the y scale's. False where the ranging would take another path (a single x,
 * no y value, a zoomed or panned view, which the new data resets).
 */
export function keepsScales(u: uPlot, data: uPlot.AlignedData): boolean {
  const xs = data[0] as ArrayLike<number>;
  const n = xs.length;
  const [sx, sy] = [u.scales['x'], u.scales['y']];
  if (n < 2 || !sx || !sy || typeof sx.range !== 'function' || typeof sy.range !== 'function') return false;
  const [x0, x1] = [xs[0] as number, xs[n - 1] as number];
  if (!(x1 > x0)) return false;
  const [rx0, rx1] = sx.range(u, x0, x1, 'x');
  if (rx0 !== sx.min || rx1 !== sx.max) return false;
  let [lo, hi] = [Infinity, -Infinity];
  for (let i = 1; i < data.length; i++) {
    if (!u.series[i]?.show) continue;
    const ys = data[i] as ArrayLike<number | null | undefined>;
    for (let k = 0; k < ys.length; k++) {
      const y = ys[k];
      if (y === null || y === undefined) continue;
      if (y < lo) lo = y;
      if (y > hi) hi = y;
    }
  }
  if (!(hi >= lo)) return false;
  const [ry0, ry1] = sy.range(u, lo, hi, 'y');
  return ry0 === sy.min && ry1 === sy.max;
}
