// An x–y plot on a plain canvas for the Nyquist diagram and the root plane, where curves are
// not functions of x: polylines and markers, an optional background painter (stability and
// precision fields), hover read-out of the nearest point, drag-to-zoom, Shift-drag to pan, with a reset, legend
// toggles, PNG and CSV export. Only drawing is done here; every plotted number is the core's.
import { el } from '../dom';
import { formatNumber } from '../format';
import { csv, downloadPng, downloadText } from './export';

/** One polyline or marker set. */
export interface XySeries {
  label: string;
  x: ArrayLike<number>;
  y: ArrayLike<number>;
  color: string;
  /** `line` joins the points; `cross` and `circle` mark them (poles, zeros). */
  style: 'line' | 'cross' | 'circle';
  dashed?: boolean;
}

/** The plot's view box in data units. */
export interface Box {
  x0: number;
  x1: number;
  y0: number;
  y1: number;
}

/** Paints behind the series (in data coordinates via `toPx`). */
export type Background = (ctx: CanvasRenderingContext2D, box: Box, toPx: (x: number, y: number) => [number, number]) => void;

/** A mounted x–y plot. */
export interface XyPlot {
  readonly element: HTMLElement;
  setSeries(series: readonly XySeries[], background?: Background): void;
}

const PAD = { left: 58, right: 12, top: 10, bottom: 40 };

/** Rounded tick step for a span. */
function tickStep(span: number): number {
  const raw = span / 6;
  const mag = 10 ** Math.floor(Math.log10(raw));
  const f = raw / mag;
  return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * mag;
}

/** Create an x–y plot with axis labels. */
export function createXyPlot(name: string, xLabel: string, yLabel: string, height = 320): XyPlot {
  const canvas = el('canvas', { class: 'xy-canvas', role: 'img', 'aria-label': `${yLabel} against ${xLabel}` });
  const readout = el('output', { class: 'readout', 'aria-live': 'off' }, ' ');
  const legend = el('div', { class: 'legend' });
  const reset = el('button', { type: 'button', class: 'small' }, 'Reset zoom');
  const png = el('button', { type: 'button', class: 'small' }, 'PNG');
  const csvButton = el('button', { type: 'button', class: 'small' }, 'CSV');
  const element = el('div', { class: 'chart', 'data-chart': name }, el('div', { class: 'chart-tools' }, reset, png, csvButton), canvas, legend, readout);
  let series: readonly XySeries[] = [];
  let paintBackground: Background | undefined;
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
    return { x0: x0 - px, x1: x1 + px, y0: y0 - py, y1: y1 + py };
  };

  const draw = (): void => {
    const width = Math.max(240, Math.floor(element.clientWidth || 480));
    const ratio = window.devicePixelRatio || 1;
    if (canvas.width !== Math.round(width * ratio) || canvas.height !== Math.round(height * ratio)) {
      canvas.width = Math.round(width * ratio);
      canvas.height = Math.round(height * ratio);
      canvas.style.width = `${width}px`;
      canvas.style.height = `${height}px`;
    }
    const ctx = canvas.getContext('2d');
    if (!ctx) return;
    ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    const ink = getComputedStyle(element).color || '#1b1b1b';
    ctx.clearRect(0, 0, width, height);
    const box = zoom ?? auto();
    const w = width - PAD.left - PAD.right;
    const h = height - PAD.top - PAD.bottom;
    const toPx = (x: number, y: number): [number, number] => [
      PAD.left + ((x - box.x0) / (box.x1 - box.x0)) * w,
      PAD.top + (1 - (y - box.y0) / (box.y1 - box.y0)) * h,
    ];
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
    for (let x = Math.ceil(box.x0 / sx) * sx; x <= box.x1; x += sx) {
      const [px] = toPx(x, 0);
      ctx.beginPath(); ctx.moveTo(px, PAD.top); ctx.lineTo(px, PAD.top + h); ctx.stroke();
    }
    for (let y = Math.ceil(box.y0 / sy) * sy; y <= box.y1; y += sy) {
      const [, py] = toPx(0, y);
      ctx.beginPath(); ctx.moveTo(PAD.left, py); ctx.lineTo(PAD.left + w, py); ctx.stroke();
    }
    ctx.strokeStyle = 'rgba(128,128,128,0.8)';
    const [ox, oy] = toPx(0, 0);
    ctx.beginPath(); ctx.moveTo(ox, PAD.top); ctx.lineTo(ox, PAD.top + h); ctx.moveTo(PAD.left, oy); ctx.lineTo(PAD.left + w, oy); ctx.stroke();
    for (const s of series) {
      if (hidden.has(s.label)) continue;
      ctx.strokeStyle = s.color;
      ctx.lineWidth = s.style === 'line' ? 2 : 1.8;
      ctx.setLineDash(s.dashed ? [6, 4] : []);
      if (s.style === 'line') {
        ctx.beginPath();
        let pen = false;
        for (let i = 0; i < s.x.length; i++) {
          const x = s.x[i] ?? NaN;
          const y = s.y[i] ?? NaN;
          if (!Number.isFinite(x) || !Number.isFinite(y)) { pen = false; continue; }
          const [px, py] = toPx(x, y);
          if (pen) ctx.lineTo(px, py); else ctx.moveTo(px, py);
          pen = true;
        }
        ctx.stroke();
      } else {
        ctx.setLineDash([]);
        for (let i = 0; i < s.x.length; i++) {
          const [px, py] = toPx(s.x[i] ?? NaN, s.y[i] ?? NaN);
          ctx.beginPath();
          if (s.style === 'cross') {
            ctx.moveTo(px - 5, py - 5); ctx.lineTo(px + 5, py + 5); ctx.moveTo(px + 5, py - 5); ctx.lineTo(px - 5, py + 5);
          } else {
            ctx.arc(px, py, 5, 0, 2 * Math.PI);
          }
          ctx.stroke();
        }
      }
    }
    ctx.restore();
    if (drag) {
      ctx.fillStyle = 'rgba(0,114,178,0.15)';
      ctx.fillRect(Math.min(drag.x, drag.x2), Math.min(drag.y, drag.y2), Math.abs(drag.x2 - drag.x), Math.abs(drag.y2 - drag.y));
    }
    // Tick labels and axis labels.
    ctx.fillStyle = ink;
    ctx.font = '12px system-ui, sans-serif';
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
    ctx.strokeStyle = 'rgba(128,128,128,0.8)';
    ctx.strokeRect(PAD.left, PAD.top, w, h);
  };

  const fromPx = (px: number, py: number): [number, number] => {
    const box = zoom ?? auto();
    const width = canvas.clientWidth;
    const w = width - PAD.left - PAD.right;
    const h = height - PAD.top - PAD.bottom;
    return [box.x0 + ((px - PAD.left) / w) * (box.x1 - box.x0), box.y0 + (1 - (py - PAD.top) / h) * (box.y1 - box.y0)];
  };

  canvas.addEventListener('mousedown', (e) => {
    if (e.shiftKey) pan = { box: zoom ?? auto(), x: e.offsetX, y: e.offsetY };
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
    let best: { d: number; text: string } | null = null;
    const box = zoom ?? auto();
    const sxPx = (canvas.clientWidth - PAD.left - PAD.right) / (box.x1 - box.x0);
    const syPx = (height - PAD.top - PAD.bottom) / (box.y1 - box.y0);
    const [cx, cy] = fromPx(mx, my);
    for (const s of series) {
      if (hidden.has(s.label)) continue;
      for (let i = 0; i < s.x.length; i++) {
        const dx = ((s.x[i] ?? NaN) - cx) * sxPx;
        const dy = ((s.y[i] ?? NaN) - cy) * syPx;
        const d = dx * dx + dy * dy;
        if (Number.isFinite(d) && (best === null || d < best.d)) {
          best = { d, text: `${s.label}: (${formatNumber(s.x[i] ?? NaN)}, ${formatNumber(s.y[i] ?? NaN)})` };
        }
      }
    }
    readout.textContent = best && best.d < 400 ? best.text : `(${formatNumber(cx, '', 3)}, ${formatNumber(cy, '', 3)})`;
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
  png.addEventListener('click', () => downloadPng(`${name}.png`, canvas));
  csvButton.addEventListener('click', () => {
    const rows: (string | number)[][] = [];
    for (const s of series) for (let i = 0; i < s.x.length; i++) rows.push([s.label, s.x[i] ?? NaN, s.y[i] ?? NaN]);
    downloadText(`${name}.csv`, csv(['series', xLabel, yLabel], rows), 'text/csv');
  });
  new ResizeObserver(() => draw()).observe(element);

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

  return {
    element,
    setSeries: (next, background) => {
      series = next;
      paintBackground = background;
      renderLegend();
      draw();
    },
  };
}
