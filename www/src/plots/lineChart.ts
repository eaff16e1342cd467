// A line chart on uPlot for time and frequency plots: several curves (the live design, a
// swept family, a dashed pinned reference), hover read-out in the legend, click-to-toggle
// legend entries, drag-zoom and Shift-drag pan of the x axis with a reset (double-click resets
// too), PNG and CSV export in a small menu per plot.
// The chart is rebuilt only when the set of curves changes; a frame only calls setData. uPlot
// draws the axes and grid; the curves and marks are on a layer above (curveLayer.ts), and a frame
// that keeps the scales paints that layer alone.
import uPlot from 'uplot';

import { el } from '../dom';
import { t } from '../i18n';
import { heightOf, whenSized, widthOf } from './autosize';
import { setAttr } from './domWrites';
import { csv, downloadPng, downloadText } from './export';
import { curveLayer, keepsScales, noPath, type CurveLayer, type Marks, type Overlay } from './curveLayer';
import { joinCurves } from './join';
import { plotMenu } from './menu';
import { axis, chosenTheme, hoverValue, niceRange, PLOT_HEIGHT } from './theme';

/** One curve: samples `y` at `x`, its label, colour and style. */
export interface Curve {
  label: string;
  x: ArrayLike<number>;
  y: ArrayLike<number>;
  color: string;
  dashed?: boolean;
  width?: number;
}

/** Options of a chart. */
export interface ChartOptions {
  /** File-name stem of exports. */
  name: string;
  xLabel: string;
  yLabel: string;
  logX?: boolean;
  /** Cursor sync key shared by stacked charts. */
  sync?: string;
  height?: number;
  /** Horizontal reference line (e.g. 0 dB, −180°). */
  reference?: number;
  /** Grid lines of the x axis without its numbers and label: a chart stacked above another
   *  with the same x axis (the bottom one carries them). */
  bareX?: boolean;
}

/** A mounted chart. */
export interface LineChart {
  readonly element: HTMLElement;
  setCurves(curves: readonly Curve[]): void;
  setLabels(xLabel: string, yLabel: string): void;
  /** Paint `overlay` over the curves on every draw (marks such as margins); null: none. */
  setOverlay(overlay: Overlay | null): void;
  /** Marks on a layer of their own, painted again only when they or the scales change (the
   *  time plots' figures); null: none. */
  setMarks(marks: Marks | null): void;
  /** The text alternative's second part: the key numbers of what is drawn (after "y against x"). */
  setDescription(text: string): void;
  /** Paint the curves and marks again (after an overlay changed without new data). */
  redraw(): void;
}

const GRID = 'rgba(128,128,128,0.25)';

/** Create a chart (toolbar + plot) whose element the caller places. */
export function createLineChart(options: ChartOptions): LineChart {
  const box = el('div', { class: 'plot', role: 'img', 'aria-label': t('plot.against', { x: options.xLabel, y: options.yLabel }) });
  const reset = el('button', { type: 'button', class: 'small', title: t('plot.resetTitle') }, t('plot.reset'));
  const png = el('button', { type: 'button', class: 'small' }, 'PNG');
  const csvButton = el('button', { type: 'button', class: 'small' }, 'CSV');
  const element = el('div', { class: options.bareX ? 'chart' : 'chart x-axis', 'data-chart': options.name }, plotMenu(options.name, reset, png, csvButton), box);
  let chart: uPlot | undefined;
  /** The curves layer of `chart`, made at its first draw. */
  let layer: CurveLayer | null = null;
  let signature = '';
  let labels = { x: options.xLabel, y: options.yLabel };
  let current: readonly Curve[] = [];
  let data: uPlot.AlignedData = [[]];
  let overlay: Overlay | null = null;
  let marks: Marks | null = null;
  let description = '';
  const reference = options.reference;
  const referenceLine: Overlay | null = reference === undefined ? null : (c, ctx) => drawReference(c, ctx, reference);
  const label = (): void => {
    const what = t('plot.against', { x: labels.x, y: labels.y });
    setAttr(box, 'aria-label', description ? `${what}. ${description}` : what);
  };

  /** The plot's size (CSS px) now. */
  const sizeOf = (): { width: number; height: number } => ({ width: widthOf(box), height: heightOf(box, options.height ?? PLOT_HEIGHT) });

  /** Build the chart at `size` (read beforehand: see `whenSized`). */
  const build = (curves: readonly Curve[], size: { width: number; height: number }): void => {
    chart?.destroy();
    layer = null;
    // Canvas text cannot use CSS variables: read the theme's ink colour at build time (a theme
    // change alters the signature below, so the chart is rebuilt in the new colours).
    const ink = getComputedStyle(element).color || '#1b1b1b';
    const series: uPlot.Series[] = [
      { label: labels.x, value: hoverValue },
      ...curves.map((c) => ({
        label: c.label,
        value: hoverValue,
        stroke: c.color,
        width: c.width ?? (c.dashed ? 1.5 : 2),
        ...(c.dashed ? { dash: [6, 4] } : {}),
        points: { show: false },
        spanGaps: true,
        // Stroked on the curves layer (curveLayer.ts), not on uPlot's canvas.
        paths: noPath,
      })),
    ];
    const opts: uPlot.Options = {
      width: size.width,
      height: size.height,
      scales: { x: options.logX ? { time: false, distr: 3, log: 10 } : { time: false }, y: { range: niceRange } },
      series,
      axes: [
        options.bareX
          ? axis(null, { grid: { stroke: GRID, width: 1 }, stroke: ink, size: 6, labelSize: 0, values: (_u, splits) => splits.map(() => null) })
          : axis(labels.x, { grid: { stroke: GRID, width: 1 }, stroke: ink, size: 34, labelSize: 16, labelGap: 0 }),
        axis(labels.y, { grid: { stroke: GRID, width: 1 }, stroke: ink }),
      ],
      cursor: { drag: { x: true, y: false }, ...(options.sync ? { sync: { key: options.sync } } : {}) },
      legend: { show: true, live: true },
      hooks: {
        // After every redraw of uPlot's canvas (new scales, size, zoom, a series shown or hidden).
        draw: [(u: uPlot) => paintCurves(u)],
      },
    };
    chart = new uPlot(opts, data, box);
  };

  /** Paint the layers of `u`: the curves, the reference line and the overlay; the marks. */
  const paintCurves = (u: uPlot): void => {
    layer ??= curveLayer(u);
    layer.paint(u, [...(referenceLine ? [referenceLine] : []), ...(overlay ? [overlay] : [])], marks);
  };

  const setCurves = (curves: readonly Curve[]): void => {
    current = curves;
    const sig = curves.map((c) => `${c.label}|${c.color}|${c.dashed ? 1 : 0}`).join(';') + `|${labels.x}|${labels.y}|${chosenTheme()}`;
    const first = curves[0];
    const shared = first !== undefined && curves.every((c) => c.x === first.x);
    data =
      first === undefined
        ? [[]]
        : shared
          ? [first.x as uPlot.AlignedData[0], ...curves.map((c) => c.y as uPlot.AlignedData[1])]
          : joinCurves(curves.map((c) => [c.x, c.y]));
    if (sig !== signature || chart === undefined) {
      signature = sig;
      whenSized(sizeOf, (size) => build(curves, size));
    } else {
      // Drawn now, inside the caller's frame (uPlot otherwise draws in a microtask after it,
      // where the frame's recompute + redraw measure would not see it).
      const c = chart;
      // With no cursor on the plot the legend reads "--" already: its update would write every
      // value cell again (a DOM mutation, and the layout after it, in every frame).
      const idle = c.cursor.idx === null || c.cursor.idx === undefined;
      if (idle && keepsScales(c, data)) {
        // The axes stay as drawn: uPlot takes the data (for its cursor and legend) without a
        // redraw, and only the curves layer is painted.
        c.setData(data, false);
        paintCurves(c);
        return;
      }
      if (idle) c.legend.live = false;
      c.batch(() => c.setData(data));
      if (idle) c.legend.live = true;
    }
  };

  reset.addEventListener('click', () => chart?.setData(data, true));
  // Shift-drag pans the x axis (in decades on a log axis); the capture listener on the box keeps
  // the drag from reaching uPlot's zoom selection.
  box.title = t('plot.hint');
  box.addEventListener('mousedown', (e) => {
    const u = chart;
    const scale = u?.scales['x'];
    if (!e.shiftKey || !u || scale?.min === undefined || scale.max === undefined || scale.min === null || scale.max === null) return;
    e.stopPropagation();
    e.preventDefault();
    const log = options.logX === true;
    const to = (v: number): number => (log ? Math.log10(v) : v);
    const from = (v: number): number => (log ? 10 ** v : v);
    const [lo, hi] = [to(scale.min), to(scale.max)];
    const startX = e.clientX;
    const move = (m: MouseEvent): void => {
      const shift = ((m.clientX - startX) / Math.max(u.over.clientWidth, 1)) * (hi - lo);
      u.setScale('x', { min: from(lo - shift), max: from(hi - shift) });
    };
    const up = (): void => {
      window.removeEventListener('mousemove', move);
      window.removeEventListener('mouseup', up);
    };
    window.addEventListener('mousemove', move);
    window.addEventListener('mouseup', up);
  }, { capture: true });
  png.addEventListener('click', () => {
    if (chart && layer) downloadPng(`${options.name}.png`, layer.composed(chart));
  });
  csvButton.addEventListener('click', () => {
    const x = data[0] as ArrayLike<number>;
    const rows = Array.from({ length: x.length }, (_, i) => data.map((col) => (col as ArrayLike<number | null>)[i] ?? null));
    downloadText(`${options.name}.csv`, csv([labels.x, ...current.map((c) => c.label)], rows), 'text/csv');
  });
  new ResizeObserver(() => {
    if (!chart) return;
    const { width, height } = sizeOf();
    if (width !== chart.width || height !== chart.height) chart.setSize({ width, height });
  }).observe(box);

  return {
    element,
    setCurves,
    setOverlay: (next) => {
      overlay = next;
    },
    setMarks: (next) => {
      marks = next;
    },
    // The marks are on the curves layer: uPlot's axes stay as drawn.
    redraw: () => { if (chart) paintCurves(chart); },
    setLabels: (x, y) => {
      labels = { x, y };
      label();
      setCurves(current);
    },
    setDescription: (text) => {
      if (text === description) return;
      description = text;
      label();
    },
  };
}

/** Dashed horizontal line at `value` when it lies inside the plotted range. */
function drawReference(u: uPlot, ctx: CanvasRenderingContext2D, value: number): void {
  const { min, max } = u.scales['y'] ?? {};
  if (min === undefined || max === undefined || value < min || value > max) return;
  const y = u.valToPos(value, 'y', true);
  const { bbox } = u;
  ctx.save();
  ctx.strokeStyle = '#7f7f7f';
  ctx.lineWidth = 1;
  ctx.setLineDash([6, 4]);
  ctx.beginPath();
  ctx.moveTo(bbox.left, y);
  ctx.lineTo(bbox.left + bbox.width, y);
  ctx.stroke();
  ctx.restore();
}
