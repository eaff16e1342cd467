// Drawing helpers of the root plane: MATLAB's sgrid (lines of constant damping ratio ζ through
// the origin and circles of constant natural frequency ω_n), switched from the plot menu.
import { el } from '../dom';
import { formatNumber } from '../format';
import { t } from '../i18n';
import type { PoleMode } from '../core';
import type { Background } from './xyPlot';

/** Damping ratios of the grid's rays, as MATLAB's sgrid draws them. */
const GRID_ZETAS = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9];

/** A labelled checkbox for the plot menu; `changed` is called on every toggle. */
export function sgridToggle(changed: () => void): { element: HTMLElement; on(): boolean } {
  const box = el('input', { type: 'checkbox', class: 'sgrid-toggle' });
  box.addEventListener('change', changed);
  return { element: el('label', { class: 'menu-check' }, box, ` ${t('roots.grid')}`), on: () => box.checked };
}

/** Rounded step for about five circles over `span`. */
function circleStep(span: number): number {
  const raw = span / 5;
  const mag = 10 ** Math.floor(Math.log10(raw));
  const f = raw / mag;
  return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * mag;
}

/** The grid in the left half plane: ζ rays at angle π ∓ acos ζ, ω_n half circles, labelled. */
export const sgrid: Background = (ctx, box, toPx) => {
  const reach = Math.max(Math.abs(box.x0), Math.abs(box.x1), Math.abs(box.y0), Math.abs(box.y1));
  if (!(reach > 0) || box.x0 >= 0) return;
  const [ox, oy] = toPx(0, 0);
  const [ux] = toPx(1, 0);
  const pxPerUnit = Math.abs(ux - ox);
  ctx.save();
  ctx.strokeStyle = 'rgba(128,128,128,0.45)';
  ctx.fillStyle = 'rgba(128,128,128,0.95)';
  ctx.lineWidth = 1;
  ctx.setLineDash([2, 3]);
  ctx.font = '11px system-ui, sans-serif';
  const far = 2 * reach;
  // Labels closer than this to the previous one are left out (rays crowd near ζ = 0).
  let lastLabel: [number, number] | null = null;
  for (const zeta of GRID_ZETAS) {
    const angle = Math.acos(zeta);
    for (const sign of [1, -1]) {
      const [ex, ey] = toPx(-far * Math.cos(angle), sign * far * Math.sin(angle));
      ctx.beginPath();
      ctx.moveTo(ox, oy);
      ctx.lineTo(ex, ey);
      ctx.stroke();
    }
    // Label where the upper ray leaves the view (or at 90 % of the reach).
    const r = 0.9 * Math.min(Math.abs(box.x0) / Math.max(Math.cos(angle), 1e-9), Math.abs(box.y1) / Math.max(Math.sin(angle), 1e-9), reach);
    const [lx, ly] = toPx(-r * Math.cos(angle), r * Math.sin(angle));
    if (lastLabel && Math.hypot(lx - lastLabel[0], ly - lastLabel[1]) < 34) continue;
    ctx.fillText(`ζ ${formatNumber(zeta)}`, lx + 2, ly - 2);
    lastLabel = [lx, ly];
  }
  const step = circleStep(reach);
  for (let wn = step; wn <= 1.5 * reach; wn += step) {
    ctx.beginPath();
    ctx.arc(ox, oy, wn * pxPerUnit, Math.PI / 2, (3 * Math.PI) / 2);
    ctx.stroke();
    const [lx, ly] = toPx(-wn, 0);
    ctx.fillText(formatNumber(wn, '', 3), lx + 2, ly + 12);
  }
  ctx.restore();
};

/** Hover text of a pole: its value and the core's ζ, ω_n, τ. */
export function poleReadout(m: PoleMode | undefined): string {
  if (!m) return '';
  const p = `${formatNumber(m.re, '', 4)} ${m.im < 0 ? '−' : '+'} ${formatNumber(Math.abs(m.im), '', 4)}j`;
  const tau = m.time_constant === null ? t('roots.noDecay') : `τ = ${formatNumber(m.time_constant, 's', 3)}`;
  return t('roots.pole', { pole: p, zeta: formatNumber(m.damping_ratio, '', 3), wn: formatNumber(m.natural_frequency, 'rad/s', 4), tau });
}
