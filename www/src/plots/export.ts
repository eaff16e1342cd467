// Downloads of plots and tables: PNG from a canvas, CSV / Markdown / LaTeX as text Blobs, and
// the whole panel composed as one PNG or SVG for a report.
import { el } from '../dom';
import { t } from '../i18n';

/** Offer `blob` as a download named `name`. */
export function download(name: string, blob: Blob): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/** Download a canvas as PNG. */
export function downloadPng(name: string, canvas: HTMLCanvasElement): void {
  const a = document.createElement('a');
  a.href = canvas.toDataURL('image/png');
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
}

/** Quote a CSV field when it needs it. */
function csvField(value: string): string {
  return /[",\n]/.test(value) ? `"${value.replaceAll('"', '""')}"` : value;
}

/** CSV text of a header and rows (numbers written in full precision, empty for gaps). */
export function csv(header: readonly string[], rows: readonly (readonly (string | number | null | undefined)[])[]): string {
  const line = (cells: readonly (string | number | null | undefined)[]): string =>
    cells.map((c) => (c === null || c === undefined ? '' : csvField(String(c)))).join(',');
  return [line(header), ...rows.map(line)].join('\n') + '\n';
}

/** Download text with a MIME type. */
export function downloadText(name: string, text: string, type: string): void {
  download(name, new Blob([text], { type }));
}

/** What a whole-panel export draws: the plot views under `root`, the figures strip above. */
export interface PanelSource {
  root: HTMLElement;
  strip: HTMLElement;
}

/** One piece of the composed panel, in CSS px from the composition's top left. */
type Piece =
  | { kind: 'canvas'; canvas: HTMLCanvasElement; x: number; y: number; w: number; h: number }
  | { kind: 'text'; text: string; x: number; y: number; h: number; font: string; color: string }
  | { kind: 'box'; x: number; y: number; w: number; h: number; color: string };

/** Texts that belong in the picture: view titles, captions, legends, the key figures. */
const TEXT = '.view-head h2, .chart-caption, .u-legend .u-series, .legend-item, .note, .key-figure';

const drawn = (e: Element): boolean => e.getClientRects().length > 0 && !e.closest('[hidden]');

/** The panel as laid out on screen: every drawn canvas, text and view frame where it is. */
function pieces(src: PanelSource): { pieces: Piece[]; width: number; height: number; background: string } {
  const parts = [src.strip, src.root].filter(drawn);
  const rects = parts.map((p) => p.getBoundingClientRect());
  const left = Math.min(...rects.map((r) => r.left));
  const top = Math.min(...rects.map((r) => r.top));
  const width = Math.max(...rects.map((r) => r.right)) - left;
  const height = Math.max(...rects.map((r) => r.bottom)) - top;
  const at = (e: Element): DOMRect => e.getBoundingClientRect();
  const out: Piece[] = [];
  const line = getComputedStyle(src.root).getPropertyValue('--line').trim() || '#d9d9d9';
  for (const view of src.root.querySelectorAll('.view')) {
    if (!drawn(view)) continue;
    const r = at(view);
    out.push({ kind: 'box', x: r.left - left, y: r.top - top, w: r.width, h: r.height, color: line });
  }
  for (const canvas of src.root.querySelectorAll('canvas')) {
    if (!drawn(canvas)) continue;
    const r = at(canvas);
    out.push({ kind: 'canvas', canvas, x: r.left - left, y: r.top - top, w: r.width, h: r.height });
  }
  for (const part of parts) {
    for (const e of part.querySelectorAll(TEXT)) {
      const text = (e as HTMLElement).innerText.replace(/\s+/g, ' ').trim();
      if (!drawn(e) || text === '') continue;
      const r = at(e);
      const style = getComputedStyle(e);
      out.push({ kind: 'text', text, x: r.left - left + 2, y: r.top - top, h: r.height, font: `${style.fontWeight} ${style.fontSize} ${style.fontFamily}`, color: style.color });
    }
  }
  const page = getComputedStyle(src.root).getPropertyValue('--panel').trim() || '#ffffff';
  return { pieces: out, width: Math.ceil(width), height: Math.ceil(height), background: page };
}

/** The panel composed on one canvas at the screen's pixel ratio (titles, plots, figures). */
export function composePanel(src: PanelSource): HTMLCanvasElement {
  const { pieces: list, width, height, background } = pieces(src);
  const ratio = window.devicePixelRatio || 1;
  const canvas = document.createElement('canvas');
  canvas.width = Math.round(width * ratio);
  canvas.height = Math.round(height * ratio);
  const ctx = canvas.getContext('2d');
  if (!ctx) return canvas;
  ctx.scale(ratio, ratio);
  ctx.fillStyle = background;
  ctx.fillRect(0, 0, width, height);
  ctx.textBaseline = 'middle';
  for (const p of list) {
    if (p.kind === 'box') {
      ctx.strokeStyle = p.color;
      ctx.strokeRect(p.x + 0.5, p.y + 0.5, p.w - 1, p.h - 1);
    } else if (p.kind === 'canvas') {
      ctx.drawImage(p.canvas, p.x, p.y, p.w, p.h);
    } else {
      ctx.font = p.font;
      ctx.fillStyle = p.color;
      ctx.fillText(p.text, p.x, p.y + p.h / 2);
    }
  }
  return canvas;
}

const escapeXml = (text: string): string => text.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

/** The panel as an SVG document: the texts and frames as vector text and lines, each plot's
 *  canvas as an embedded PNG image where it is on screen. */
export function panelSvg(src: PanelSource): string {
  const { pieces: list, width, height, background } = pieces(src);
  const body = list.map((p) => {
    if (p.kind === 'box') return `<rect x="${p.x + 0.5}" y="${p.y + 0.5}" width="${p.w - 1}" height="${p.h - 1}" fill="none" stroke="${escapeXml(p.color)}"/>`;
    if (p.kind === 'canvas') return `<image x="${p.x}" y="${p.y}" width="${p.w}" height="${p.h}" href="${p.canvas.toDataURL('image/png')}"/>`;
    return `<text x="${p.x}" y="${p.y + p.h / 2}" dominant-baseline="middle" style="font:${escapeXml(p.font)}" fill="${escapeXml(p.color)}">${escapeXml(p.text)}</text>`;
  });
  return [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${height}" viewBox="0 0 ${width} ${height}">`,
    `<rect width="100%" height="100%" fill="${escapeXml(background)}"/>`, ...body, '</svg>', '',
  ].join('\n');
}

/** The toolbar's export menu: the whole panel as one PNG or SVG, for a report. */
export function exportMenu(name: string, source: () => PanelSource): HTMLElement {
  const png = el('button', { type: 'button', class: 'small', id: `export-${name}-png` }, t('export.png'));
  const svg = el('button', { type: 'button', class: 'small', id: `export-${name}-svg` }, t('export.svg'));
  png.addEventListener('click', () => downloadPng(`servodyn-${name}.png`, composePanel(source())));
  svg.addEventListener('click', () => downloadText(`servodyn-${name}.svg`, panelSvg(source()), 'image/svg+xml'));
  const menu = el('details', { class: 'toolbar-menu', id: `export-${name}` }, el('summary', {}, `${t('export.menu')} ▾`), el('div', { class: 'menu-items' }, png, svg));
  menu.addEventListener('click', (e) => { if ((e.target as HTMLElement).tagName === 'BUTTON') menu.removeAttribute('open'); });
  return menu;
}
