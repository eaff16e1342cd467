// The plots of the instrument: displacement, velocity and acceleration stacked on a shared time
// axis; Bode magnitude and phase on a shared log-frequency axis; Nyquist; the root plane with
// the stability field, the precision field and traced locus branches. Each plot overlays the
// live design, the swept family and the pinned reference (dashed); the time plots also a
// measured record (grey, www/src/measured/).
import type { ComplexPair, FigureValue, Figures, FrequencyFigures, FrequencyResponseArrays, LocusResult, NyquistResponseArrays, PoleMode, Stability, SweepResult } from '../core';
import { el } from '../dom';
import { formatNumber } from '../format';
import { t } from '../i18n';
import { curveSummary, rootsSummary, throttled } from '../plots/describe';
import { bodeCaption as bodeCaptionText, magnitudeMarks, phaseMarks } from '../plots/bodeMarks';
import { createLineChart, type Curve } from '../plots/lineChart';
import { nyquistField, nyquistFieldKey, nyquistMarks, nyquistSeries, nyquistSummary, nyquistVerdict, nyquistView } from '../plots/nyquistPlot';
import { poleReadout, sgrid, sgridToggle } from '../plots/rootPlane';
import { inkOf, seriesColours } from '../plots/theme';
import type { MarkPlacement } from '../plots/timeMarks';
import { partTimer } from './frameParts';
import { afterPaint, paintThenWrite, setAttr, setText } from '../plots/domWrites';

/** The marks' drawing code, fetched with the first figures to mark (not on the first screen). */
let timeMarks: typeof import('../plots/timeMarks') | 'loading' | null = null;
import { createXyPlot, type Background, type XySeries } from '../plots/xyPlot';


/** Time samples of the three characteristics (display units). */
export interface MotionCurves {
  t: ArrayLike<number>;
  z: ArrayLike<number>;
  v?: ArrayLike<number> | undefined;
  a?: ArrayLike<number> | undefined;
}

/** Everything drawn for one design. */
export interface DesignCurves {
  motion: MotionCurves | null;
  bode: FrequencyResponseArrays | null;
  nyquist: NyquistResponseArrays | null;
  poles: ComplexPair[];
  zeros: ComplexPair[];
  /** ζ_min of the precision field the core draws on the root plane (null: none). */
  zetaMin: number | null;
  /** The modes of `poles` (ζ, ω_n, τ), read out on hover; absent: coordinates only. */
  modes?: PoleMode[];
  /** The core's verdict on `poles` and how many lie right of the axis by its rule (the root
   *  plane's text alternative); null: no roots view. */
  stability?: { verdict: Stability; unstable: number } | null;
  /** Margins, bandwidth and resonance of the system the Bode plot shows (marked on it). */
  frequency?: FrequencyFigures | null;
  /** Those of the loop transfer function L when the Bode plot shows a closed loop: L's margins
   *  are stated under the plot (they belong to L's curve, not to the one drawn). */
  loopFrequency?: FrequencyFigures | null;
}

/** A measured record on the time plots (display units; a channel the record lacks is absent). */
export interface RecordCurves {
  t: ArrayLike<number>;
  z?: ArrayLike<number> | undefined;
  v?: ArrayLike<number> | undefined;
  a?: ArrayLike<number> | undefined;
}

/** A family to overlay (its time responses in the frame's display units, from the core). */
export interface Family {
  result: SweepResult;
}

const familyLabel = (r: SweepResult, v: number): string => `${r.parameter} = ${formatNumber(v)}`;

/** Build every plot; `draw` updates them (cheap: setData on unchanged curve sets). */
export function plotsView(): {
  time: HTMLElement; bode: HTMLElement; nyquist: HTMLElement; roots: HTMLElement; intervals: HTMLElement;
  draw(live: DesignCurves, reference: DesignCurves | null, family: Family | null, locus: LocusResult | null, lengthUnit: string, record?: RecordCurves | null): void;
  /** The core's figures to mark on the time plots and where (null: nothing to mark, e.g. a
   *  command that is not a step); `paint`: paint the time plots again now (false: a draw in the
   *  same frame paints them). */
  setFigures(figures: Figures | null, place: MarkPlacement | null, paint: boolean): void;
  /** Show or hide the time plots' marks. */
  setMarks(on: boolean): void;
} {
  const z = createLineChart({ name: 'displacement', xLabel: 't (s)', yLabel: 'z (cm)', sync: 'time', height: 180, bareX: true });
  const v = createLineChart({ name: 'velocity', xLabel: 't (s)', yLabel: 'ż (cm/s)', sync: 'time', height: 180, bareX: true });
  const a = createLineChart({ name: 'acceleration', xLabel: 't (s)', yLabel: 'z̈ (cm/s²)', sync: 'time', height: 200 });
  const mag = createLineChart({ name: 'bode-magnitude', xLabel: 'ω (rad/s)', yLabel: '|G| (dB)', logX: true, sync: 'bode', reference: 0, bareX: true });
  const phase = createLineChart({ name: 'bode-phase', xLabel: 'ω (rad/s)', yLabel: '∠G (°)', logX: true, sync: 'bode', reference: -180 });
  const nyq = createXyPlot('nyquist', 'Re L(jω)', 'Im L(jω)', 320, { equalAspect: true });
  const grid = sgridToggle(() => roots.redraw());
  const roots = createXyPlot('root-plane', 'Re s (1/s)', 'Im s (rad/s)', 320, { equalAspect: true, tools: [grid.element] });
  const intervals = el('p', { class: 'note', 'aria-live': 'polite' });
  const bodeCaption = el('p', { class: 'chart-caption', 'data-caption': 'bode' });
  let unit = 'cm';
  /** The Bode caption's text (also the Bode plots' text alternative). */
  let captionText = '';
  // The text alternatives of the time and Bode plots, rewritten at most every DESCRIBE_MS.
  let described: DesignCurves | null = null;
  const describe = throttled(() => {
    const m = described?.motion;
    const sentence = (y: ArrayLike<number> | undefined, symbol: string, suffix: string): string =>
      m && y ? curveSummary(m.t, y, 't', symbol, 's', unit ? `${unit}${suffix}` : '') : t('describe.empty');
    z.setDescription(sentence(m?.z, 'z', ''));
    v.setDescription(sentence(m?.v, 'ż', '/s'));
    a.setDescription(sentence(m?.a, 'z̈', '/s²'));
    mag.setDescription(captionText);
    phase.setDescription(captionText);
  });
  const marks = { on: true, figures: null as Figures | null, place: null as MarkPlacement | null, pending: false };
  /** Paint new marks in the next animation frame unless a frame's draw paints them first (the
   *  marks switched on or off, their code loaded; one paint per frame, not two). */
  const paintMarks = (): void => {
    marks.pending = true;
    requestAnimationFrame(() => {
      if (!marks.pending) return;
      marks.pending = false;
      [z, v, a].forEach((c) => c.redraw());
    });
  };
  /** Each time plot marks its own characteristic's figures (t_r on the primary one only). */
  const mark = (): void => {
    if (timeMarks === null || timeMarks === 'loading') {
      if (timeMarks === null && marks.figures) {
        timeMarks = 'loading';
        void import('../plots/timeMarks').then((m) => { timeMarks = m; mark(); paintMarks(); });
      }
      return;
    }
    const { characteristicMarks } = timeMarks;
    const charts = { displacement: z, velocity: v, acceleration: a };
    (Object.keys(charts) as (keyof typeof charts)[]).forEach((key) => {
      const { figures, place } = marks;
      const c = figures?.characteristics.find((x) => x.characteristic === key);
      const overlay = marks.on && figures && place && c ? characteristicMarks(figures, c, place, figures.primary === key) : null;
      charts[key].setMarks(overlay);
      // What is marked, for tests and tools: the record's own numbers and the step's start.
      const element = charts[key].element;
      if (overlay && c && place) {
        const at = (v: FigureValue): number | null => (v.status === 'defined' ? v.value : null);
        setAttr(element, 'data-marks', JSON.stringify({ t0: place.t0, response_time: at(c.response_time), settling_time: at(c.settling_time), peak_time: at(c.peak_time), overshoot: at(c.overshoot) }));
      } else afterPaint(() => element.removeAttribute('data-marks'));
    });
  };

  const draw = (live: DesignCurves, reference: DesignCurves | null, family: Family | null, locus: LocusResult | null, lengthUnit: string, record: RecordCurves | null = null): void =>
    paintThenWrite(() => paint(live, reference, family, locus, lengthUnit, record));
  const paint = (live: DesignCurves, reference: DesignCurves | null, family: Family | null, locus: LocusResult | null, lengthUnit: string, record: RecordCurves | null): void => {
    const lap = partTimer();
    const { live: LIVE, reference: REFERENCE, mark: MARK, family: FAMILY } = seriesColours();
    if (lengthUnit !== unit) {
      unit = lengthUnit;
      const label = (symbol: string, suffix: string): string => (unit ? `${symbol} (${unit}${suffix})` : symbol);
      z.setLabels('t (s)', label('z', ''));
      v.setLabels('t (s)', label('ż', '/s'));
      a.setLabels('t (s)', label('z̈', '/s²'));
    }
    const time = (pick: (m: RecordCurves) => ArrayLike<number> | undefined, k: number, label: string): Curve[] => {
      // Record, family, then reference, then the live design last, so it is drawn on top.
      const curves: Curve[] = [];
      const measured = record ? pick(record) : undefined;
      if (record && measured) curves.push({ label: t('series.measured', { label }), x: record.t, y: measured, color: REFERENCE, width: 1.5 });
      const m = live.motion;
      const y = m ? pick(m) : undefined;
      family?.result.members.forEach((member, i) => {
        const r = member.responses[k];
        if (r) curves.push({ label: familyLabel(family.result, member.value), x: r.t, y: r.y, color: FAMILY[i % FAMILY.length] ?? LIVE, width: 1.5 });
      });
      const rm = reference?.motion;
      const ry = rm ? pick(rm) : undefined;
      if (rm && ry) curves.push({ label: t('series.reference', { label }), x: rm.t, y: ry, color: REFERENCE, dashed: true });
      if (m && y) curves.push({ label, x: m.t, y, color: LIVE });
      return curves;
    };
    marks.pending = false; // the curves' draw below paints the marks too
    z.setCurves(time((m) => m.z, 0, 'z'));
    v.setCurves(time((m) => m.v, 1, 'ż'));
    a.setCurves(time((m) => m.a, 2, 'z̈'));
    lap('time');

    const freq = (pick: (f: { w: ArrayLike<number>; mag_db: ArrayLike<number>; phase_deg: ArrayLike<number> }) => ArrayLike<number>, label: string): Curve[] => {
      const curves: Curve[] = [];
      family?.result.members.forEach((member, i) =>
        curves.push({ label: familyLabel(family.result, member.value), x: member.frequency.w, y: pick(member.frequency), color: FAMILY[i % FAMILY.length] ?? LIVE, width: 1.5 }));
      if (reference?.bode) curves.push({ label: t('series.reference', { label }), x: reference.bode.w, y: pick(reference.bode), color: REFERENCE, dashed: true });
      if (live.bode) curves.push({ label, x: live.bode.w, y: pick(live.bode), color: LIVE });
      return curves;
    };
    const frequencyMarks = live.frequency;
    const shownIsLoop = live.loopFrequency === undefined || live.loopFrequency === null;
    mag.setOverlay(frequencyMarks ? magnitudeMarks(frequencyMarks, shownIsLoop) : null);
    phase.setOverlay(frequencyMarks && shownIsLoop ? phaseMarks(frequencyMarks) : null);
    const loopText = live.loopFrequency
      ? t('bode.loopMargins', { gain: formatNumber(live.loopFrequency.margins.gain_margin_db, 'dB', 3), phase: formatNumber(live.loopFrequency.margins.phase_margin, '°', 3) })
      : null;
    captionText = frequencyMarks ? bodeCaptionText(frequencyMarks, shownIsLoop, loopText) : '';
    setText(bodeCaption, captionText);
    mag.setCurves(freq((f) => f.mag_db, '|G| dB'));
    phase.setCurves(freq((f) => f.phase_deg, '∠G °'));
    lap('bode');

    const nyqSeries: XySeries[] = [];
    // A frame's family carries each member's curve as the frame draws it (of L for a loop).
    family?.result.members.forEach((member, i) => {
      const curve = member.nyquist ?? member.frequency;
      nyqSeries.push({ label: familyLabel(family.result, member.value), x: curve.re, y: curve.im, color: FAMILY[i % FAMILY.length] ?? LIVE, style: 'line' });
    });
    if (reference?.nyquist) nyqSeries.push(...nyquistSeries(reference.nyquist, t('series.reference.nyquist'), REFERENCE, true));
    if (live.nyquist) nyqSeries.push(...nyquistSeries(live.nyquist, 'L(jω)', LIVE));
    nyqSeries.push({ label: '−1', x: [-1], y: [0], color: MARK, style: 'cross' });
    const ink = inkOf(nyq.element);
    nyq.setSeries(nyqSeries, live.nyquist ? nyquistField(live.nyquist, ink) : undefined, live.nyquist
      ? { view: nyquistView(live.nyquist), foreground: nyquistMarks(live.nyquist, ink), caption: nyquistVerdict(live.nyquist), backgroundKey: nyquistFieldKey(live.nyquist) }
      : {});
    if (live.nyquist) setAttr(nyq.element, 'data-nyquist', nyquistSummary(live.nyquist));
    lap('nyquist');

    const rootSeries: XySeries[] = [];
    locus?.locus.branches.forEach((branch, i) =>
      rootSeries.push({ label: t('series.branch', { n: String(i + 1), parameter: locus.locus.parameter }), x: branch.map((p) => p[0]), y: branch.map((p) => p[1]), color: FAMILY[i % FAMILY.length] ?? LIVE, style: 'line' }));
    family?.result.members.forEach((member, i) =>
      rootSeries.push({ label: t('series.familyPoles', { member: familyLabel(family.result, member.value) }), x: member.poles.map((p) => p[0]), y: member.poles.map((p) => p[1]), color: FAMILY[i % FAMILY.length] ?? LIVE, style: 'cross' }));
    if (reference) rootSeries.push({ label: t('series.referencePoles'), x: reference.poles.map((p) => p[0]), y: reference.poles.map((p) => p[1]), color: REFERENCE, style: 'cross' });
    const modes = live.modes;
    rootSeries.push({ label: t('series.poles'), x: live.poles.map((p) => p[0]), y: live.poles.map((p) => p[1]), color: LIVE, style: 'cross', ...(modes ? { info: (i: number) => poleReadout(modes[i]) } : {}) });
    if (live.zeros.length > 0) rootSeries.push({ label: t('series.zeros'), x: live.zeros.map((p) => p[0]), y: live.zeros.map((p) => p[1]), color: LIVE, style: 'circle' });
    const zeta = live.zetaMin;
    const field = fields(zeta);
    roots.setSeries(rootSeries, (ctx, box, toPx) => {
      field(ctx, box, toPx);
      if (grid.on()) sgrid(ctx, box, toPx);
    }, { description: rootsSummary(live.poles.length, live.zeros.length, live.stability ?? null), backgroundKey: `${zeta} ${grid.on()}` });
    setText(intervals, locus?.intervals
      ? locus.intervals.length === 0
        ? t('roots.intervalsNone', { parameter: locus.locus.parameter, zeta: formatNumber(zeta) })
        : t('roots.intervals', { parameter: locus.locus.parameter, zeta: formatNumber(zeta), intervals: locus.intervals.map((iv) => `[${formatNumber(iv.from)}; ${formatNumber(iv.to)}]`).join(', ') })
      : '');
    lap('roots');
    described = live;
    describe();
  };

  return {
    time: el('div', { class: 'stack' }, z.element, v.element, a.element),
    bode: el('div', { class: 'stack' }, mag.element, phase.element, bodeCaption),
    nyquist: nyq.element,
    roots: roots.element,
    intervals,
    draw,
    setFigures: (figures, place, paint) => {
      marks.figures = figures;
      marks.place = place;
      mark();
      if (paint) [z, v, a].forEach((c) => c.redraw());
    },
    setMarks: (on) => { marks.on = on; mark(); paintMarks(); },
  };
}

/** Shades the stability field (Re s < 0) and the precision field (damping ζ ≥ ζ_min: the
 *  sector within ±acos ζ_min of the negative real axis; ζ_min from the core's frame). */
function fields(zetaMin: number | null): Background {
  return (ctx, box, toPx) => {
    const [x0, y0] = toPx(Math.min(box.x0, 0), box.y1);
    const [x1, y1] = toPx(Math.min(0, box.x1), box.y0);
    ctx.fillStyle = 'rgba(0,158,115,0.08)';
    ctx.fillRect(x0, y0, x1 - x0, y1 - y0);
    if (zetaMin === null) return;
    // Sector: the rays at angle π ± acos ζ from the origin, drawn to far beyond the view.
    const far = 10 * Math.max(Math.abs(box.x0), Math.abs(box.x1), Math.abs(box.y0), Math.abs(box.y1), 1);
    const slope = Math.tan(Math.acos(zetaMin));
    const [ox, oy] = toPx(0, 0);
    const [ax, ay] = toPx(-far, far * slope);
    const [bx, by] = toPx(-far, -far * slope);
    ctx.fillStyle = 'rgba(0,114,178,0.10)';
    ctx.beginPath();
    ctx.moveTo(ox, oy);
    ctx.lineTo(ax, ay);
    ctx.lineTo(bx, by);
    ctx.closePath();
    ctx.fill();
  };
}
