// Shared look of every plot: a colour-blind-safe palette (Okabe & Ito, 2008) and axis styling.
import type uPlot from 'uplot';

import { formatNumber, localDecimal } from '../format';

/** Okabe–Ito colours, distinguishable with the common colour-vision deficiencies. */
export const PALETTE = {
  blue: '#0072B2',
  vermillion: '#D55E00',
  green: '#009E73',
  purple: '#CC79A7',
  grey: '#7f7f7f',
} as const;

/** Tick labels in the UI's language (uPlot's own follow the browser's): its decimal separator,
 *  no digit grouping, the shortest text of each tick value; none where the axis filters a tick
 *  out (the minor ticks of a log axis: null draws nothing, an empty text is still drawn). */
export const tickValues: uPlot.Axis.Values = (_u, splits) =>
  splits.map((v) => (v === null || v === undefined ? null : localDecimal(String(Number(v.toPrecision(12)))).replace('-', '−')));

/**
 * The instrument's series colours in each theme, in order: the live design, the pinned
 * reference, marks (−1, margins), then the swept family's members. Each has ≥ 3:1 contrast on
 * its theme's plot background and any two are ≥ 13 ΔE (CIE76) apart under simulated
 * protanopia, deuteranopia and tritanopia (Machado et al. 2009), checked by
 * tests/e2e/access.mjs; the reference is also dashed and the live curve drawn thicker.
 */
export const SERIES_COLOURS = {
  light: ['#0072B2', '#6E6E6E', '#D55E00', '#CC79A7', '#762A83', '#332288', '#117733', '#000000'],
  dark: ['#56B4E9', '#A0A0A0', '#D55E00', '#0072B2', '#E69F00', '#F0E442', '#FFFFFF', '#BB5566'],
} as const;

/** Whether the system's colour scheme is dark, kept until the system changes it (making and
 *  evaluating the query in every frame costs each time). */
let systemDark: boolean | null = null;

/** The colour themes a state may choose (`auto`: the system's). */
export const THEMES = ['auto', 'light', 'dark'] as const;
export type ThemeChoice = (typeof THEMES)[number];

/** The state's theme, as last applied (`chooseTheme`): kept here so that a frame does not read
 *  it back from the document (a dataset read is a DOM call, several a frame). */
let chosen: ThemeChoice = 'auto';

/** Follow the state's colour theme: `data-theme` on the root element, which the style sheets
 *  read, and the plots' colours. */
export function chooseTheme(theme: ThemeChoice): void {
  chosen = theme;
  if (theme === 'auto') delete document.documentElement.dataset['theme'];
  else document.documentElement.dataset['theme'] = theme;
}

/** The state's theme, as last applied. */
export function chosenTheme(): ThemeChoice {
  return chosen;
}

/** The theme in force: the state's, else the system's. */
function darkTheme(): boolean {
  if (chosen !== 'auto') return chosen === 'dark';
  if (systemDark === null) {
    const query = matchMedia('(prefers-color-scheme: dark)');
    query.addEventListener('change', (e) => { systemDark = e.matches; });
    systemDark = query.matches;
  }
  return systemDark;
}

/** The series colours of the theme in force (the state's, else the system's). */
export function seriesColours(): { live: string; reference: string; mark: string; family: readonly string[] } {
  const [live, reference, mark, ...family] = SERIES_COLOURS[darkTheme() ? 'dark' : 'light'];
  return { live, reference, mark, family };
}

/** The text colour of `element` in the theme in force, read from the style sheet once per theme
 *  (canvas text cannot use CSS variables, and reading a computed style in every frame forces
 *  the browser to recompute the page's styles there). */
const inks = new WeakMap<Element, { dark: boolean; ink: string }>();
export function inkOf(element: Element): string {
  const dark = darkTheme();
  const known = inks.get(element);
  if (known?.dark === dark) return known.ink;
  const ink = getComputedStyle(element).color || '#1b1b1b';
  // An element not yet in the document has no colour of its own: read it again next time.
  if (element.isConnected) inks.set(element, { dark, ink });
  return ink;
}

/** The font last set on each canvas context through `useFont`, and its canvas' size then (a
 *  canvas resized has its context's state reset). */
const fonts = new WeakMap<CanvasRenderingContext2D, { font: string; width: number; height: number }>();

/** Set `ctx`'s font unless it is already `font`. In Chromium setting a canvas font, and reading
 *  it, first brings the page's styles up to date: in a frame after a slider's input event that is
 *  a style recalculation inside the frame (≈ 20–35 µs, session 8), and the browser recalculates
 *  again for the text the frame writes after its plots. So the font in force is remembered here,
 *  not asked of the context. Call it outside `save()`…`restore()` (a restore would bring an
 *  earlier font back unseen), on a context whose font is set only through it. */
export function useFont(ctx: CanvasRenderingContext2D, font: string): void {
  const { width, height } = ctx.canvas;
  const known = fonts.get(ctx);
  if (known && known.font === font && known.width === width && known.height === height) return;
  ctx.font = font;
  fonts.set(ctx, { font, width, height });
}

/** Forget the font of `canvas`' 2D context: its size was just set, which resets the context. */
export function resetFont(canvas: HTMLCanvasElement): void {
  const ctx = canvas.getContext('2d');
  if (ctx) fonts.delete(ctx);
}

/** uPlot's hover read-out of a value, in the UI's language (uPlot's own follows the browser's). */
export const hoverValue = (_u: uPlot, v: number | null): string => (v === null ? '--' : formatNumber(v));

/** Axis with a label (null: none, nothing drawn) and a light grid. */
export function axis(label: string | null, extra: Partial<uPlot.Axis> = {}): uPlot.Axis {
  return {
    ...(label === null ? {} : { label }),
    values: tickValues,
    labelSize: 20,
    size: 56,
    grid: { stroke: '#e4e4e4', width: 1 },
    ticks: { stroke: '#c8c8c8', width: 1 },
    ...extra,
  };
}

/** Height of one plot panel in CSS pixels. */
export const PLOT_HEIGHT = 260;

/** The 1–2–5 step (1, 2, 5 × 10ᵏ) nearest above `x` > 0. */
function stepAbove(x: number): number {
  const base = 10 ** Math.floor(Math.log10(x));
  const m = x / base;
  return (m <= 1 ? 1 : m <= 2 ? 2 : m <= 5 ? 5 : 10) * base;
}

/** Steps of a y axis over the data's span (about five gaps between ticks). */
const Y_GAPS = 5;

/** Least share of the y range the data's span must fill for a chart to keep its range. */
const MIN_FILL = 0.5;

/**
 * A line chart's y range: the data's span with 5 % room on each side, its ends rounded out to a
 * multiple of the 1–2–5 step of a fifth of the span, and kept at zero where the data does not
 * cross it (a response from rest starts on the axis). The ends sit on steps, so a curve whose
 * extremes move a little while a slider is dragged keeps its axes, and a frame repaints only
 * its curves (curveLayer.ts `keepsScales`). The range shown stays while the data lies inside it
 * and fills at least half of it (as an oscilloscope's autoscale holds still): a peak that
 * shrinks or grows a little over a drag moves the curve, not the axes under it.
 */
export const niceRange: uPlot.Range.Function = (u, min, max, key) => {
  if (!Number.isFinite(min) || !Number.isFinite(max)) return [min, max];
  const shown = u.scales[key];
  const [lo0, hi0] = [shown?.min, shown?.max];
  if (typeof lo0 === 'number' && typeof hi0 === 'number' && hi0 > lo0 && min >= lo0 && max <= hi0 && (max - min) >= MIN_FILL * (hi0 - lo0)) {
    return [lo0, hi0];
  }
  const span = max - min || Math.abs(max) || 1;
  const step = stepAbove(span / Y_GAPS);
  const room = span * 0.05;
  // Whole steps: the same step and count give the same bits, so equal ranges compare equal.
  let lo = Math.floor((min - room) / step) * step;
  let hi = Math.ceil((max + room) / step) * step;
  if (min >= 0 && lo < 0) lo = 0;
  if (max <= 0 && hi > 0) hi = 0;
  return [lo, hi];
};
