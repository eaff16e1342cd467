// How a Nyquist response is drawn (python-control's nyquist_plot conventions): the core's
// compressed curve, solid where it is G itself and dashed where large magnitudes are blended
// onto the circle of radius M or the contour runs on an indentation; the mirror image (ω < 0)
// lighter; arrows for the direction of travel; −1, the unit circle, the nearest approach to −1
// and the criterion's verdict N, P, Z = N + P. Every number is the core's.
import type { NyquistResponseArrays as NyquistResponse } from '../core';
import { formatNumber } from '../format';
import { t } from '../i18n';
import { XY_FONT, type Background, type Box, type XySeries } from './xyPlot';

/** Arrowheads on each half of the curve. */
const ARROWS = 3;

/** The curve for ω ≥ 0 and its mirror image for ω ≤ 0, as the core compressed them. */
export function nyquistSeries(r: NyquistResponse, label: string, color: string, reference = false): XySeries[] {
  const { re, im, compressed } = r.curve;
  const n = re.length;
  const back = (k: number): number => n - 1 - k;
  const info = (k: number): string =>
    t(compressed[k] ? 'nyquist.readoutCompressed' : 'nyquist.readout', {
      label, s: `${formatNumber(r.s_re[k] ?? NaN, '', 3)} + ${formatNumber(r.s_im[k] ?? NaN, '', 4)}j`,
      value: `${formatNumber(r.re[k] ?? NaN)} ${(r.im[k] ?? 0) < 0 ? '−' : '+'} ${formatNumber(Math.abs(r.im[k] ?? 0))}j`,
    });
  // The mirror image, traced from ω = −∞ to 0: the curve backwards, conjugated.
  const { x, y, dashedAt } = mirrorOf(re);
  for (let k = 0; k < n; k++) {
    const j = back(k);
    x[k] = re[j] ?? NaN;
    y[k] = -(im[j] ?? NaN);
    dashedAt[k] = compressed[j] ?? false;
  }
  return [
    { label, x: re, y: im, color, style: 'line', dashedAt: compressed, arrows: ARROWS, info, ...(reference ? { dashed: true } : {}) },
    { label: `${label} (ω < 0)`, x, y, color: `${color}99`, style: 'line', dashedAt, arrows: reference ? 0 : ARROWS, ...(reference ? { dashed: true } : {}) },
  ];
}

/** The mirror image's arrays, one set per curve array drawn (a slider's frames refill the same
 *  two curves' arrays: core `frame`'s `into`), rewritten in each frame rather than allocated. */
const mirrors = new WeakMap<ArrayLike<number>, { x: Float64Array; y: Float64Array; dashedAt: boolean[] }>();
function mirrorOf(re: ArrayLike<number>): { x: Float64Array; y: Float64Array; dashedAt: boolean[] } {
  let m = mirrors.get(re);
  if (!m || m.x.length !== re.length) {
    m = { x: new Float64Array(re.length), y: new Float64Array(re.length), dashedAt: new Array<boolean>(re.length) };
    mirrors.set(re, m);
  }
  return m;
}

/** The default view: the circle of radius M the core compressed the curve into. */
export function nyquistView(r: NyquistResponse): Box {
  const m = 1.08 * r.curve.max_magnitude;
  return { x0: -m, x1: m, y0: -m, y1: m };
}

/** The criterion in one sentence, for the loop `L` under unit negative feedback. */
export function nyquistVerdict(r: NyquistResponse, of = 'L'): string {
  const { encirclements: n, open_loop_rhp_poles: p, closed_loop_rhp_poles: z } = r.criterion;
  const verdict = z === 0 ? t('nyquist.stable') : t(z === 1 ? 'nyquist.unstable.one' : 'nyquist.unstable.other', { z: String(z) });
  const closest = r.closest
    ? t('nyquist.closest', { of, distance: formatNumber(r.closest.distance, '', 3), frequency: formatNumber(r.closest.frequency, 'rad/s', 3) })
    : '';
  return t('nyquist.verdict', {
    encircled: t(Math.abs(n) === 1 ? 'nyquist.n.one' : 'nyquist.n.other', { n: String(n) }),
    open: t(p === 1 ? 'nyquist.p.one' : 'nyquist.p.other', { p: String(p) }),
    z: String(z), verdict, closest, of,
    beyond: formatNumber(0.85 * r.curve.max_magnitude, '', 3), radius: formatNumber(r.curve.max_magnitude, '', 3),
  });
}

/** Painted under the grid (the plot's background, repainted only when `nyquistFieldKey`
 *  changes): the unit circle, the circle of radius M the curve is compressed into, and the
 *  criterion's verdict N, P, Z = N + P. */
export function nyquistField(r: NyquistResponse, ink: string): Background {
  return (ctx, box, toPx) => {
    const [ox, oy] = toPx(0, 0);
    const [ux] = toPx(1, 0);
    const [mx] = toPx(r.curve.max_magnitude, 0);
    ctx.save();
    ctx.lineWidth = 1;
    ctx.strokeStyle = 'rgba(128,128,128,0.7)';
    ctx.setLineDash([3, 3]);
    ctx.beginPath();
    ctx.arc(ox, oy, Math.abs(ux - ox), 0, 2 * Math.PI);
    ctx.stroke();
    ctx.strokeStyle = 'rgba(128,128,128,0.35)';
    ctx.beginPath();
    ctx.arc(ox, oy, Math.abs(mx - ox), 0, 2 * Math.PI);
    ctx.stroke();
    ctx.setLineDash([]);
    const { encirclements: n, open_loop_rhp_poles: p, closed_loop_rhp_poles: z } = r.criterion;
    ctx.fillStyle = ink;
    ctx.textAlign = 'left';
    ctx.font = `bold ${XY_FONT}`;
    const [left, top] = toPx(box.x0, box.y1);
    ctx.fillText(`N = ${n}, P = ${p}, Z = N + P = ${z}: ${z === 0 ? t('nyquist.short.stable') : t('nyquist.short.unstable')}`, left + 8, top + 18);
    ctx.restore();
  };
}

/** What `nyquistField` paints besides the view box: xyPlot's `backgroundKey`. */
export function nyquistFieldKey(r: NyquistResponse): string {
  const { encirclements: n, open_loop_rhp_poles: p, closed_loop_rhp_poles: z } = r.criterion;
  return `${r.curve.max_magnitude} ${n} ${p} ${z}`;
}

/** Painted over the curves, in the plot's font (`XY_FONT`, which the plot sets): the nearest
 *  approach to −1 as a segment from −1 with its distance, and −1 itself. */
export function nyquistMarks(r: NyquistResponse, ink: string): Background {
  return (ctx, _box, toPx) => {
    ctx.save();
    ctx.lineWidth = 1;
    const c = r.closest;
    const [cx, cy] = c ? toPx(r.curve.re[c.index] ?? NaN, r.curve.im[c.index] ?? NaN) : [NaN, NaN];
    const [qx, qy] = toPx(-1, 0);
    ctx.fillStyle = ink;
    if (c && Number.isFinite(cx) && Number.isFinite(cy)) {
      ctx.strokeStyle = ink;
      ctx.beginPath();
      ctx.moveTo(qx, qy);
      ctx.lineTo(cx, cy);
      ctx.stroke();
      ctx.beginPath();
      ctx.arc(cx, cy, 3.5, 0, 2 * Math.PI);
      ctx.fill();
      ctx.textAlign = 'left';
      ctx.fillText(`min |1 + L| = ${formatNumber(c.distance, '', 3)}`, (qx + cx) / 2 + 6, (qy + cy) / 2 - 6);
    }
    ctx.textAlign = 'right';
    ctx.fillText('−1', qx - 7, qy - 7);
    ctx.restore();
  };
}

/** The verdict and the drawn nearest approach as JSON, kept on the plot element
 *  (`data-nyquist`) for tests and assistive tools. */
export function nyquistSummary(r: NyquistResponse): string {
  const c = r.closest;
  return JSON.stringify({
    criterion: r.criterion,
    max_magnitude: r.curve.max_magnitude,
    closest: c ? { re: r.curve.re[c.index], im: r.curve.im[c.index], distance: c.distance, frequency: c.frequency } : null,
  });
}
