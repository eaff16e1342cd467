// An x–y plot on a plain canvas for the Nyquist diagram and the root plane, where curves are
// not functions of x: polylines (dashed in parts, with arrows for the direction of travel) and
// markers, background and foreground painters (stability and precision fields, grids, labels),
// an optional equal scale on both axes (angles true), hover read-out of the nearest point (or
// the series' own text for it), drag-to-zoom, Shift-drag to pan, and a small menu with reset,
// PNG and CSV export. Only drawing is done here; every plotted number is the core's.
// Two canvases: the grid layer (background, grid, axes, tick numbers and axis labels) is painted
// again only when the view box, the size, the ink or the background changes; the canvas above
// it holds the series, the foreground marks and the frame, painted in every draw.
import { el } from '../dom';
import { t } from '../i18n';
import { formatNumber } from '../format';
import { heightOf, whenSized } from './autosize';
import { throttled } from './describe';
import { afterPaint, setAttr, setText } from './domWrites';
import { csv, downloadPng, downloadText, flatten } from './export';
import { plotMenu } from './menu';
import { inkOf, resetFont, useFont } from './theme';

/** One polyline or marker set. */
export interface XySeries {
  label: string;
  x: ArrayLike<number>;
  y: ArrayLike<number>;
  color: string;
  /** `line` joins the points; `cross` and `circle` mark them (poles, zeros). */
  style: 'line' | 'cross' | 'circle';
  dashed?: boolean;
  /** Per point: the segments touching a `true` point are dashed (e.g. compressed magnitudes). */
  dashedAt?: ArrayLike<boolean>;
  /** Arrowheads at this many equal arc-length steps along a line, pointing along travel. */
  arrows?: number;
  /** Hover text of point `i` (replaces the plain coordinates). */
  info?: (i: number) => string;
}

/** The plot's view box in data units. */
export interface Box {
  x0: number;
  x1: number;
  y0: number;
  y1: number;
}

/** Paints behind the series, or over them as a foreground (in data coordinates via `toPx`). A
 *  foreground draws its text in XY_FONT, which the plot sets; a painter that sets another font
 *  does so inside its own `save()`…`restore()`. */
export type Background = (ctx: CanvasRenderingContext2D, box: Box, toPx: (x: number, y: number) => [number, number]) => void;

/** What a frame adds to its series: the core's default view, a painter on top, a caption. */
export interface XyExtras {
  /** Default view box (data units) instead of the one fitted to the series. */
  view?: Box;
  /** Paints over the series (labels, markers). */
  foreground?: Background;
  /** A line of text under the plot (also the end of the canvas' text alternative). */
  caption?: string;
  /** Key numbers for the text alternative only (not shown), after the caption. */
  description?: string;
  /** What the background painter draws besides the view box (the grid layer is painted again
   *  when it changes); absent: the background depends on the box alone. */
  backgroundKey?: string;
}

/** Options of an x–y plot. */
export interface XyOptions {
  /** Same data units per pixel on both axes (circles round, angles true). */
  equalAspect?: boolean;
  /** Extra items of the plot menu (e.g. a labelled checkbox for a grid). */
  tools?: HTMLElement[];
}

/** A mounted x–y plot. `element.dataset.view` holds the drawn box and plot-area size (px). */
export interface XyPlot {
  readonly element: HTMLElement;
  setSeries(series: readonly XySeries[], background?: Background, extras?: XyExtras): void;
  /** Draw again, the grid layer too (after a view toggle). */
  redraw(): void;
}

const PAD = { left: 58, right: 12, top: 10, bottom: 40 };
/** The plot's text font (tick numbers, axis labels), in force when the foreground paints. */
export const XY_FONT = '12px system-ui, sans-serif';
/** Distance (CSS px) within which a marked point (a pole, a zero) is read rather than a nearer
 *  point of a line. */
const MARKED_PX = 8;

/** Rounded tick step for a span. */
function tickStep(span: number): number {
  const raw = span / 6;
  const mag = 10 ** Math.floor(Math.log10(raw));
  const f = raw / mag;
  return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * mag;
}

/** Create an x–y plot with axis labels. */
export function createXyPlot(name: string, xLabel: string, yLabel: string, fallbackHeight = 320, options: XyOptions = {}): XyPlot {
  const alt = t('plot.against', { x: xLabel, y: yLabel });
  const canvas = el('canvas', { class: 'xy-canvas', role: 'img', 'aria-label': alt, style: 'position:relative' });
  const gridCanvas = el('canvas', { class: 'xy-grid', 'aria-hidden': 'true', style: 'position:absolute;left:0;top:0;pointer-events:none' });
  const caption = el('p', { class: 'chart-caption', 'aria-live': 'polite' });
  const readout = el('output', { class: 'readout', 'aria-live': 'off' }, ' ');
  const legend = el('div', { class: 'legend' });
  const reset = el('button', { type: 'button', class: 'small', title: t('plot.resetTitle') }, t('plot.reset'));
  const png = el('button', { type: 'button', class: 'small' }, 'PNG');
  const csvButton = el('button', { type: 'button', class: 'small' }, 'CSV');
  const element = el('div', { class: 'chart', 'data-chart': name }, plotMenu(name, reset, png, csvButton, ...(options.tools ?? [])), el('div', { class: 'xy-layers', style: 'position:relative' }, gridCanvas, canvas), caption, legend, readout);
  /** Canvas height (CSS px) of the last draw. */
  let height = fallbackHeight;
  /** Canvas size (CSS px), measured when the layout changes (ResizeObserver), not in every
   *  draw: reading it after the frame's DOM writes would force a layout inside the frame. */
  let size: { width: number; height: number } | null = null;
  let context: CanvasRenderingContext2D | null = null;
  let gridContext: CanvasRenderingContext2D | null = null;
  /** What the grid layer shows (box, size, ratio, ink, background); '' before its first paint. */
  let gridDrawn = '';
  let series: readonly XySeries[] = [];
  let paintBackground: Background | undefined;
  let extras: XyExtras = {};
  const hidden = new Set<string>();
  let zoom: Box | null = null;
  let drag: { x: number; y: number; x2: number; y2: number } | null = null;
  /** A Shift-drag pan: the view box and the pointer where it started. */
  let pan: { box: Box; x: number; y: number } | null = null;

  const auto = (): Box => {
    let [x0, x1, y0, y1] = [Infinity, -Infinity, Infinity, -Infinity];
    for (const s of series) {
      if (hidden.has(s.label)) continue;
      for (let i = 0; i < s.x.length; i++) {
        const x = s.x[i] ?? NaN;
        const y = s.y[i] ?? NaN;
        if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
        x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
      }
    }
    if (!Number.isFinite(x0)) return { x0: -1, x1: 1, y0: -1, y1: 1 };
    const px = (x1 - x0 || Math.abs(x0) || 1) * 0.08;
    const py = (y1 - y0 || Math.abs(y0) || 1) * 0.08;
    // Out to the next grid line on each side: while a slider moves the points, the axes hold
    // still until a point crosses a grid line (the points move, not the axes; and the grid
    // layer is not painted again).
    const sx = tickStep(x1 - x0 + 2 * px);
    const sy = tickStep(y1 - y0 + 2 * py);
    return { x0: Math.floor((x0 - px) / sx) * sx, x1: Math.ceil((x1 + px) / sx) * sx, y0: Math.floor((y0 - py) / sy) * sy, y1: Math.ceil((y1 + py) / sy) * sy };
  };

  const measure = (): { width: number; height: number } => ({
    // The cell's height where the layout fixes it (less the caption, legend and read-out).
    height: heightOf(element, fallbackHeight, caption.offsetHeight + legend.offsetHeight + readout.offsetHeight),
    width: Math.max(240, Math.floor(element.clientWidth || 480)),
  });

  const area = (): { w: number; h: number } => {
    size ??= measure();
    return { w: size.width - PAD.left - PAD.right, h: size.height - PAD.top - PAD.bottom };
  };
  /** The drawn box: the zoom, else the core's view, else the fitted one; with an equal scale the
   *  axis with fewer units per pixel is widened about its centre. */
  const viewBox = (): Box => {
    const box = zoom ?? extras.view ?? auto();
    if (!options.equalAspect) return box;
    const { w, h } = area();
    const u = Math.max((box.x1 - box.x0) / w, (box.y1 - box.y0) / h);
    const [cx, cy] = [(box.x0 + box.x1) / 2, (box.y0 + box.y1) / 2];
    return { x0: cx - (u * w) / 2, x1: cx + (u * w) / 2, y0: cy - (u * h) / 2, y1: cy + (u * h) / 2 };
  };

  /** Size `c` to `width` × `height` CSS px at `ratio`; whether it was resized (and cleared). */
  const fit = (c: HTMLCanvasElement, width: number, height: number, ratio: number): boolean => {
    if (c.width === Math.round(width * ratio) && c.height === Math.round(height * ratio)) return false;
    c.width = Math.round(width * ratio);
    c.height = Math.round(height * ratio);
    c.style.width = `${width}px`;
    c.style.height = `${height}px`;
    resetFont(c);
    return true;
  };

  /** The grid layer: background, grid, axes through the origin, tick numbers, axis labels. */
  const drawGrid = (ctx: CanvasRenderingContext2D, box: Box, toPx: (x: number, y: number) => [number, number], width: number, height: number, ink: string): void => {
    const w = width - PAD.left - PAD.right;
    const h = height - PAD.top - PAD.bottom;
    ctx.clearRect(0, 0, width, height);
    ctx.save();
    ctx.beginPath();
    ctx.rect(PAD.left, PAD.top, w, h);
    ctx.clip();
    paintBackground?.(ctx, box, toPx);
    // Grid and axes through the origin.
    ctx.strokeStyle = 'rgba(128,128,128,0.25)';
    ctx.lineWidth = 1;
    const sx = tickStep(box.x1 - box.x0);
    const sy = tickStep(box.y1 - box.y0);
    // One path of vertical lines and one of horizontal ones (a crossing is painted by both, as
    // when each line was stroked on its own).
    ctx.beginPath();
    for (let x = Math.ceil(box.x0 / sx) * sx; x <= box.x1; x += sx) {
      const [px] = toPx(x, 0);
      ctx.moveTo(px, PAD.top); ctx.lineTo(px, PAD.top + h);
    }
    ctx.stroke();
    ctx.beginPath();
    for (let y = Math.ceil(box.y0 / sy) * sy; y <= box.y1; y += sy) {
      const [, py] = toPx(0, y);
      ctx.moveTo(PAD.left, py); ctx.lineTo(PAD.left + w, py);
    }
    ctx.stroke();
    ctx.strokeStyle = 'rgba(128,128,128,0.8)';
    const [ox, oy] = toPx(0, 0);
    ctx.beginPath(); ctx.moveTo(ox, PAD.top); ctx.lineTo(ox, PAD.top + h); ctx.moveTo(PAD.left, oy); ctx.lineTo(PAD.left + w, oy); ctx.stroke();
    ctx.restore();
    // Tick labels and axis labels (outside the plot area: the series never cover them).
    ctx.fillStyle = ink;
    useFont(ctx, XY_FONT);
    ctx.textAlign = 'center';
    for (let x = Math.ceil(box.x0 / sx) * sx; x <= box.x1; x += sx) ctx.fillText(formatNumber(Math.abs(x) < sx / 1e6 ? 0 : x, '', 3), toPx(x, 0)[0], PAD.top + h + 14);
    ctx.fillText(xLabel, PAD.left + w / 2, height - 6);
    ctx.textAlign = 'right';
    for (let y = Math.ceil(box.y0 / sy) * sy; y <= box.y1; y += sy) ctx.fillText(formatNumber(Math.abs(y) < sy / 1e6 ? 0 : y, '', 3), PAD.left - 4, toPx(0, y)[1] + 4);
    ctx.save();
    ctx.translate(12, PAD.top + h / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.textAlign = 'center';
    ctx.fillText(yLabel, 0, 0);
    ctx.restore();
  };

  const draw = (): void => {
    size ??= measure();
    height = size.height;
    const width = size.width;
    const ratio = window.devicePixelRatio || 1;
    fit(canvas, width, height, ratio);
    const regrid = fit(gridCanvas, width, height, ratio);
    const ctx = context ??= canvas.getContext('2d');
    const under = gridContext ??= gridCanvas.getContext('2d');
    if (!ctx || !under) return;
    ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    const ink = inkOf(element);
    ctx.clearRect(0, 0, width, height);
    const box = viewBox();
    const w = width - PAD.left - PAD.right;
    const h = height - PAD.top - PAD.bottom;
    setAttr(element, 'data-view', JSON.stringify({ ...box, width: w, height: h }));
    const toPx = (x: number, y: number): [number, number] => [
      PAD.left + ((x - box.x0) / (box.x1 - box.x0)) * w,
      PAD.top + (1 - (y - box.y0) / (box.y1 - box.y0)) * h,
    ];
    const shown = `${box.x0} ${box.x1} ${box.y0} ${box.y1} ${width} ${height} ${ratio} ${ink} ${paintBackground ? (extras.backgroundKey ?? '') : '-'}`;
    if (regrid || shown !== gridDrawn) {
      gridDrawn = shown;
      under.setTransform(ratio, 0, 0, ratio, 0, 0);
      drawGrid(under, box, toPx, width, height, ink);
    }
    // The foreground's text font (set once: see useFont).
    useFont(ctx, XY_FONT);
    ctx.save();
    ctx.beginPath();
    ctx.rect(PAD.left, PAD.top, w, h);
    ctx.clip();
    for (const s of series) {
      if (hidden.has(s.label)) continue;
      ctx.strokeStyle = s.color;
      ctx.lineWidth = s.style === 'line' ? 2 : 1.8;
      ctx.setLineDash(s.dashed ? [6, 4] : []);
      if (s.style === 'line') {
        drawLine(ctx, s, toPx);
      } else {
        // Every marker of the series in one path (opaque strokes: the same pixels).
        ctx.setLineDash([]);
        ctx.beginPath();
        for (let i = 0; i < s.x.length; i++) {
          const [px, py] = toPx(s.x[i] ?? NaN, s.y[i] ?? NaN);
          if (s.style === 'cross') {
            ctx.moveTo(px - 5, py - 5); ctx.lineTo(px + 5, py + 5); ctx.moveTo(px + 5, py - 5); ctx.lineTo(px - 5, py + 5);
          } else {
            ctx.moveTo(px + 5, py);
            ctx.arc(px, py, 5, 0, 2 * Math.PI);
          }
        }
        ctx.stroke();
      }
    }
    extras.foreground?.(ctx, box, toPx);
    ctx.restore();
    if (drag) {
      ctx.fillStyle = 'rgba(0,114,178,0.15)';
      ctx.fillRect(Math.min(drag.x, drag.x2), Math.min(drag.y, drag.y2), Math.abs(drag.x2 - drag.x), Math.abs(drag.y2 - drag.y));
    }
    ctx.strokeStyle = 'rgba(128,128,128,0.8)';
    ctx.lineWidth = 1;
    ctx.strokeRect(PAD.left, PAD.top, w, h);
  };

  const fromPx = (px: number, py: number): [number, number] => {
    const box = viewBox();
    const { w, h } = area();
    return [box.x0 + ((px - PAD.left) / w) * (box.x1 - box.x0), box.y0 + (1 - (py - PAD.top) / h) * (box.y1 - box.y0)];
  };

  canvas.addEventListener('mousedown', (e) => {
    if (e.shiftKey) pan = { box: viewBox(), x: e.offsetX, y: e.offsetY };
    else drag = { x: e.offsetX, y: e.offsetY, x2: e.offsetX, y2: e.offsetY };
  });
  canvas.addEventListener('mousemove', (e) => {
    if (pan) {
      const { box } = pan;
      const dx = ((e.offsetX - pan.x) / (canvas.clientWidth - PAD.left - PAD.right)) * (box.x1 - box.x0);
      const dy = ((e.offsetY - pan.y) / (height - PAD.top - PAD.bottom)) * (box.y1 - box.y0);
      zoom = { x0: box.x0 - dx, x1: box.x1 - dx, y0: box.y0 + dy, y1: box.y1 + dy };
      draw();
      return;
    }
    if (drag) {
      drag.x2 = e.offsetX;
      drag.y2 = e.offsetY;
      draw();
      return;
    }
    const [mx, my] = [e.offsetX, e.offsetY];
    type Near = { d: number; s: XySeries; i: number };
    let best: Near | null = null;
    // A marked point (a pole, a zero: not a line) within MARKED_PX wins over a curve point
    // nearer still: a locus branch passes through the poles it traces.
    let marked: Near | null = null;
    const box = viewBox();
    const sxPx = (canvas.clientWidth - PAD.left - PAD.right) / (box.x1 - box.x0);
    const syPx = (height - PAD.top - PAD.bottom) / (box.y1 - box.y0);
    const [cx, cy] = fromPx(mx, my);
    for (const s of series) {
      if (hidden.has(s.label)) continue;
      for (let i = 0; i < s.x.length; i++) {
        const dx = ((s.x[i] ?? NaN) - cx) * sxPx;
        const dy = ((s.y[i] ?? NaN) - cy) * syPx;
        const d = dx * dx + dy * dy;
        if (!Number.isFinite(d)) continue;
        if (best === null || d < best.d) best = { d, s, i };
        if (s.style !== 'line' && (marked === null || d < marked.d)) marked = { d, s, i };
      }
    }
    if (marked && marked.d < MARKED_PX * MARKED_PX) best = marked;
    readout.textContent = best && best.d < 400
      ? (best.s.info?.(best.i) ?? `${best.s.label}: (${formatNumber(best.s.x[best.i] ?? NaN)}, ${formatNumber(best.s.y[best.i] ?? NaN)})`)
      : `(${formatNumber(cx, '', 3)}, ${formatNumber(cy, '', 3)})`;
  });
  const finish = (): void => {
    pan = null;
    if (!drag) return;
    const { x, y, x2, y2 } = drag;
    drag = null;
    if (Math.abs(x2 - x) > 5 && Math.abs(y2 - y) > 5) {
      const [ax, ay] = fromPx(Math.min(x, x2), Math.max(y, y2));
      const [bx, by] = fromPx(Math.max(x, x2), Math.min(y, y2));
      zoom = { x0: ax, x1: bx, y0: ay, y1: by };
    }
    draw();
  };
  canvas.addEventListener('mouseup', finish);
  canvas.addEventListener('mouseleave', finish);
  canvas.addEventListener('dblclick', () => { zoom = null; draw(); });
  reset.addEventListener('click', () => { zoom = null; draw(); });
  png.addEventListener('click', () => downloadPng(`${name}.png`, flatten([gridCanvas, canvas])));
  csvButton.addEventListener('click', () => {
    const rows: (string | number)[][] = [];
    for (const s of series) for (let i = 0; i < s.x.length; i++) rows.push([s.label, s.x[i] ?? NaN, s.y[i] ?? NaN]);
    downloadText(`${name}.csv`, csv(['series', xLabel, yLabel], rows), 'text/csv');
  });
  // The plot's cell, and what shares it (a caption that wraps onto another line).
  // (Its first call, as observing starts, finds the size the first draw used: nothing to redraw.)
  const resized = new ResizeObserver(() => {
    const next = measure();
    if (size && next.width === size.width && next.height === size.height) return;
    size = next;
    draw();
  });
  [element, caption, legend, readout].forEach((e) => resized.observe(e));

  const renderLegend = (): void => {
    const sig = series.map((s) => s.label).join('\u0000');
    if (legend.dataset['sig'] === sig) return;
    legend.dataset['sig'] = sig;
    legend.replaceChildren(
      ...series.map((s) => {
        const button = el('button', { type: 'button', class: 'legend-item', 'aria-pressed': String(!hidden.has(s.label)) },
          el('span', { class: 'swatch', style: `border-color:${s.color};${s.dashed ? 'border-style:dashed' : ''}` }), s.label);
        button.addEventListener('click', () => {
          if (hidden.has(s.label)) hidden.delete(s.label); else hidden.add(s.label);
          button.setAttribute('aria-pressed', String(!hidden.has(s.label)));
          draw();
        });
        return button;
      }),
    );
  };

  /** The canvas' text alternative from the latest caption and description, rewritten at most
   *  every DESCRIBE_MS while a slider moves (describe.ts). */
  const describe = throttled(() => setAttr(canvas, 'aria-label', [alt, extras.caption, extras.description].filter((s) => s).join('. ')));

  return {
    element,
    setSeries: (next, background, more = {}) => {
      series = next;
      paintBackground = background;
      extras = more;
      whenSized(() => (size ??= measure()), draw);
      setText(caption, more.caption ?? '');
      describe();
      afterPaint(renderLegend);
    },
    // A view toggle (the root plane's s-grid) changes the background: the grid layer too.
    redraw: () => {
      gridDrawn = '';
      draw();
    },
  };
}

/** Distance (CSS px) under which a polyline's next point is not drawn. */
const HALF_PIXEL = 0.5;

/** Screen points of a polyline, reused from draw to draw (NaN: a gap). */
let screen = { x: new Float64Array(0), y: new Float64Array(0), length: new Float64Array(0) };

/** Stroke a polyline: gaps at non-finite points, dashed segments where `dashedAt` says, and
 *  `arrows` arrowheads at equal steps of its length on screen. */
function drawLine(ctx: CanvasRenderingContext2D, s: XySeries, toPx: (x: number, y: number) => [number, number]): void {
  const n = s.x.length;
  if (screen.x.length < n) screen = { x: new Float64Array(n), y: new Float64Array(n), length: new Float64Array(n) };
  const { x: px, y: py, length } = screen;
  // The view's map is affine: two points give it, so the samples need no call (nor array) each.
  const [ox, oy] = toPx(0, 0);
  const [ux, uy] = toPx(1, 1);
  const [kx, ky] = [ux - ox, uy - oy];
  // Screen points and the length along them (a gap adds none), in one pass.
  const xs = s.x;
  const ys = s.y;
  let along = 0;
  for (let i = 0; i < n; i++) {
    const x = xs[i] ?? NaN;
    const y = ys[i] ?? NaN;
    const finite = Number.isFinite(x) && Number.isFinite(y);
    const X = finite ? ox + kx * x : NaN;
    const Y = finite ? oy + ky * y : NaN;
    px[i] = X;
    py[i] = Y;
    if (i > 0) {
      const dx = X - (px[i - 1] as number);
      const dy = Y - (py[i - 1] as number);
      const step = dx * dx + dy * dy;
      // NaN where either end is a gap.
      if (step === step) along += Math.sqrt(step);
    }
    length[i] = along;
  }
  const gap = (i: number): boolean => Number.isNaN(px[i] as number);
  const all = s.dashed === true;
  const dashedAt = s.dashedAt;
  const dashedSegment = (i: number): boolean => all || dashedAt?.[i] === true || dashedAt?.[i - 1] === true;
  // Runs of segments with the same dash, each stroked once.
  let i = 1;
  while (i < n) {
    if (gap(i - 1) || gap(i)) { i++; continue; }
    const dashed = dashedSegment(i);
    ctx.setLineDash(dashed ? [6, 4] : []);
    ctx.beginPath();
    let lx = px[i - 1] as number;
    let ly = py[i - 1] as number;
    ctx.moveTo(lx, ly);
    while (i < n && !gap(i) && !gap(i - 1) && dashedSegment(i) === dashed) {
      const x = px[i] as number;
      const y = py[i] as number;
      i++;
      // A point within half a pixel of the last one drawn adds nothing to see (the contour is
      // dense where it winds near the origin); a run's last point is always drawn.
      const last = !(i < n && !gap(i) && dashedSegment(i) === dashed);
      if (!last && Math.abs(x - lx) < HALF_PIXEL && Math.abs(y - ly) < HALF_PIXEL) continue;
      ctx.lineTo(x, y);
      lx = x;
      ly = y;
    }
    ctx.stroke();
  }
  ctx.setLineDash([]);
  const arrows = s.arrows ?? 0;
  if (arrows <= 0 || n === 0) return;
  const total = length[n - 1] as number;
  if (total < 40) return;
  ctx.fillStyle = s.color;
  let k = 1;
  for (let j = 1; j <= arrows; j++) {
    const at = (total * j) / (arrows + 1);
    while (k < n - 1 && (length[k] as number) < at) k++;
    if (gap(k - 1) || gap(k)) continue;
    const [ax, ay, bx, by] = [px[k - 1] as number, py[k - 1] as number, px[k] as number, py[k] as number];
    if (bx === ax && by === ay) continue;
    const angle = Math.atan2(by - ay, bx - ax);
    const t = (at - (length[k - 1] as number)) / Math.max((length[k] as number) - (length[k - 1] as number), 1e-9);
    const [x, y] = [ax + t * (bx - ax), ay + t * (by - ay)];
    ctx.beginPath();
    ctx.moveTo(x + 7 * Math.cos(angle), y + 7 * Math.sin(angle));
    ctx.lineTo(x - 5 * Math.cos(angle) - 5 * Math.sin(angle), y - 5 * Math.sin(angle) + 5 * Math.cos(angle));
    ctx.lineTo(x - 5 * Math.cos(angle) + 5 * Math.sin(angle), y - 5 * Math.sin(angle) - 5 * Math.cos(angle));
    ctx.closePath();
    ctx.fill();
  }
}
