// The instrument's controller: one frame request per animation frame (`core.frame`, the only
// call into WebAssembly while a slider moves), the views the core defers sent to the worker with
// the same request, the background families (sweep, influence, locus) and the comparison with a
// measured record after a pause, and the pinned reference. It owns what is drawn; the views
// only draw it.
import type { Catalogue, Core, DisplayUnits, FigureTable, Frame, FrameRequest, FrameView, LocusResult, SweepResult } from '../core';
import { errorMessage } from '../core';
import { t } from '../i18n';
import type { DesignState, PanelState } from '../panelState';
import { markFirstFigures, whenFirstFigures } from '../platform/firstFigures';
import type { figuresView } from './figuresView';
import { FRAME_VIEWS, panelFrameRequest } from './panelRequest';
import type { Count, JobClient } from './jobs';
import type { DesignCurves, MotionCurves, plotsView, RecordCurves } from './plotsView';
import { inOneLayout } from '../plots/autosize';
import type { MarkPlacement } from '../plots/timeMarks';
import { lastFrameParts, partTimer } from './frameParts';
import { paintThenWrite, setText } from '../plots/domWrites';
import { profileOf } from './profiles';
import type { ProgressOf, SweepView } from './sweepView';

/** A pinned reference is drawn, not tabulated. */
const REFERENCE_VIEWS: FrameView[] = ['time', 'bode', 'nyquist', 'roots'];
/** Pause (ms) after the last edit before the background families run. */
const PAUSE_MS = 120;
/** Delay (ms) before the figures are announced to a screen reader. */
const ANNOUNCE_MS = 600;
/** Shortest time (ms) from one figures request to the worker to the next while a slider moves. */
const FIGURES_PERIOD_MS = 66;

const motionOf = (t: NonNullable<Frame['time']>): MotionCurves => ({ t: t.t, z: t.displacement, v: t.velocity, a: t.acceleration });
const NO_CURVES: DesignCurves = { motion: null, bode: null, nyquist: null, poles: [], zeros: [], zetaMin: null };

/** The curves of a frame; a time view the core deferred keeps `previous` (the last nonlinear
 *  simulation) until the worker answers. */
function curvesOf(f: Frame, previous: MotionCurves | null): DesignCurves {
  return {
    motion: f.time ? motionOf(f.time) : previous,
    bode: f.bode,
    nyquist: f.nyquist?.response ?? null,
    poles: f.roots?.poles ?? [],
    zeros: f.roots?.zeros ?? [],
    zetaMin: f.roots?.zeta_min ?? null,
    modes: f.roots?.modes ?? [],
    stability: f.roots ? { verdict: f.stability, unstable: f.roots.unstable_poles } : null,
    frequency: f.bode_marks?.shown ?? null,
    loopFrequency: f.bode_marks?.loop_tf ?? null,
  };
}

/** What the controller needs from the panel. */
export interface FrameLoopContext {
  core: Core;
  catalogue: Catalogue;
  jobs: JobClient;
  state: () => PanelState;
  plots: ReturnType<typeof plotsView>;
  figures: ReturnType<typeof figuresView>;
  status: HTMLElement;
  announce: HTMLElement;
  sweeps: () => SweepView | undefined;
  /** Whether the swept family is overlaid. */
  familyOn: () => boolean;
  /** After every frame (the panel's change listeners). */
  notify: () => void;
  /** The measured record, once its view is mounted. */
  record: () => RecordHook | null;
}

/** What the controller asks of a measured record (www/src/measured/measuredPanel.ts). */
export interface RecordHook {
  /** The record on the time plots, or null. */
  overlay(): RecordCurves | null;
  /** The horizon that shows the whole record (s), or null. */
  horizon(): number | null;
  /** The design paused after an edit: compare it again. */
  designChanged(): void;
}

/** The controller's entry points. */
export interface FrameLoop {
  /** After every user edit: a frame in the next animation frame; background work after a pause. */
  changed(heavy?: boolean): void;
  /** Recompute the pinned reference (or drop it). */
  reference(): void;
  /** Forget what the previous design drew (model switch, new state). */
  reset(): void;
  /** The frame request of the present design (null: a design the state cannot express, e.g. text
   *  that is not coefficients). */
  request(): FrameRequest | null;
  /** Redraw with the latest record overlay (a new frame when its horizon changed). */
  recordChanged(): void;
  /** Hear each frame's outcome: the core's message, or null when it drew (a form that shows
   *  the message next to the field it names); null: nobody listens. */
  onOutcome(listener: ((message: string | null) => void) | null): void;
}

/** Start the controller. */
export function createFrameLoop(ctx: FrameLoopContext): FrameLoop {
  const { core, catalogue, jobs, plots, figures, status } = ctx;
  let live: DesignCurves = NO_CURVES;
  let reference: DesignCurves | null = null;
  let family: SweepResult | null = null;
  let locus: LocusResult | null = null;
  let units: DisplayUnits | null = null;
  /** The last frame's request and the views the core left to the worker. */
  let asked: { request: FrameRequest; deferred: FrameView[] } | null = null;
  let frame = 0;
  let announceTimer = 0;
  let jobTimer = 0;

  /** The core's frame of a design: one call into WebAssembly. */
  const requestOf = (d: DesignState, views: FrameView[]): FrameRequest => panelFrameRequest(catalogue, ctx.state(), d, views, ctx.record()?.horizon());
  /** The core's frame of `d`; `into`, a frame nothing reads any more, has its arrays rewritten
   *  where they fit instead of new ones allocated. */
  const frameOf = (d: DesignState, views: FrameView[], into: Frame | null = null): { request: FrameRequest; frame: Frame } => {
    const request = requestOf(d, views);
    const lap = partTimer();
    const frame = core.frame(request, into);
    lap('core');
    return { request, frame };
  };
  /** The live frames on screen and before it: the next live frame is written into the one
   *  before (its curves were replaced on every plot by the one on screen). */
  let onScreen: Frame | null = null;
  let beforeIt: Frame | null = null;
  /** The horizon the last frame was asked with. */
  let horizon: number | null | undefined;
  let outcome: ((message: string | null) => void) | null = null;

  const redraw = (): void => {
    const overlay = ctx.familyOn() && family ? { result: family } : null;
    plots.draw(live, reference, overlay, locus, units?.length ?? '', ctx.record()?.overlay() ?? null);
  };

  /** Where the figures sit on the time plots: on a step's response from its start, in the
   *  frame's display units; nowhere for other commands or a simulated (nonlinear) response,
   *  which the record of the linear design does not describe. */
  const markPlacement = (): MarkPlacement | null => {
    const s = ctx.state();
    const { kind, base, t_start } = s.command;
    if (kind !== 'step' || base !== 0 || profileOf(catalogue, s.model).nonlinear) return null;
    return { t0: t_start, factor: units?.length_factor ?? 1, riseDefinitions: catalogue.figures.response_time };
  };

  /** Whether figures were drawn on this page yet (the first ones are computed on the page). */
  let figuresShown = false;
  /** The newest figures from the worker, shown in the next animation frame: by that frame's
   *  recompute when the design changed meanwhile (its plots paint the new marks, and the figures
   *  are written after them), else on their own. */
  let heldFigures: FigureTable | null = null;
  /** The figures' text (strip, table, announcement); their marks are set before the plots paint.
   *  Always called from an animation frame's callback (see markFirstFigures). */
  const writeFigures = (table: FigureTable): void => {
    figuresShown = true;
    figures.update(table);
    markFirstFigures(true);
    announced = { table, at: performance.now() };
    if (announceTimer === 0) announceTimer = window.setTimeout(announce, ANNOUNCE_MS);
  };
  /** The figures ANNOUNCE_MS after the last new ones (one timer while they keep coming, not one
   *  per frame). */
  let announced: { table: FigureTable; at: number } | null = null;
  const announce = (): void => {
    const wait = (announced?.at ?? 0) + ANNOUNCE_MS - performance.now();
    if (wait > 0) {
      announceTimer = window.setTimeout(announce, wait);
      return;
    }
    announceTimer = 0;
    if (announced) ctx.announce.textContent = t('status.figures', { message: figures.summary(announced.table) });
  };
  const showFigures = (table: FigureTable): void => {
    heldFigures = table;
    schedule();
  };

  /** The figures of the design, deferred by the core. A nonlinear design's figures are read on
   *  its simulation: both come from one worker job after a pause (`simulate`; at once for the
   *  page's first figures). A linear design's first figures are computed on the page (the
   *  worker's start, ≈ 120 ms on a cold load, would otherwise delay them: README, "Weight and
   *  load time"); later ones come from the worker (dense grids, ≈ 11 ms), for the same request,
   *  asked after the frame (posting a job wakes the worker's thread, which on a busy machine can
   *  take the page's core inside the frame); stale answers are dropped. */
  const askFigures = (request: FrameRequest, views: FrameView[]): void => {
    if (request.nonlinear) {
      if (!figuresShown) simulate();
      return;
    }
    if (views.length === 0) return;
    if (!figuresShown) {
      try {
        const table = core.frame({ ...request, views, interactive: false }).figures;
        if (table) {
          plots.setFigures(table.figures, markPlacement(), true);
          writeFigures(table);
        }
      } catch (err) {
        setText(status, t('status.figures', { message: errorMessage(err) }));
      }
      return;
    }
    figuresAsked = { ...request, views, interactive: false };
    if (figuresBusy) return;
    figuresBusy = true;
    window.setTimeout(postFigures, 0);
  };
  /** The figures request to post (the newest design's; older ones are dropped unsent). */
  let figuresAsked: FrameRequest | null = null;
  /** Whether a figures job is running or the worker resting after one. */
  let figuresBusy = false;
  /** Post the newest figures request, if any. While a slider moves the worker's figures
   *  (≈ 10 ms a design) would keep a core busy without a break: after each answer the worker
   *  rests as long as the answer took before the next request goes, which leaves the CPU half
   *  the time to the page's frames and the compositor on a two-core machine; and a request goes
   *  at most every FIGURES_PERIOD_MS. Each new table repaints the time plots' marks and rewrites
   *  the figures' text in the next frame (≈ 0.3 ms of a frame's 2–3 ms in Chromium, session 8):
   *  ≈ 15 new tables a second are as many as a reader can follow, where ≈ 40 came on two quiet
   *  cores, and the frames between them leave the marks layer as it is (plots/curveLayer.ts). */
  const postFigures = (): void => {
    const job = figuresAsked;
    figuresAsked = null;
    if (!job) {
      figuresBusy = false;
      return;
    }
    const posted = performance.now();
    jobs.run('figures', job)
      .then(
        (w) => { if (w.figures) showFigures(w.figures); },
        (err: unknown) => { status.textContent = t('status.figures', { message: errorMessage(err) }); },
      )
      .finally(() => {
        const took = performance.now() - posted;
        window.setTimeout(postFigures, Math.max(took, FIGURES_PERIOD_MS - took));
      });
  };

  /** Whether the plots were built yet (by the first frame). */
  let built = false;
  /** One frame: the core's frame of the design, every view painted, then the text written. */
  const compute = (): void => {
    // Marked for the e2e and benchmark frame-time reports (performance.getEntriesByName('panel-frame')).
    const started = performance.now();
    let painted = started;
    const drawFrame = (): void => {
      try {
        horizon = ctx.record()?.horizon();
        const { request, frame: f } = frameOf(ctx.state(), FRAME_VIEWS, beforeIt);
        [beforeIt, onScreen] = [onScreen, f];
        asked = { request, deferred: f.deferred };
        units = f.units;
        live = curvesOf(f, profileOf(catalogue, ctx.state().model).nonlinear ? live.motion : null);
        setText(status, '');
        outcome?.(null);
        // The worker's newest figures: their marks painted with the curves, their text after.
        const table = heldFigures;
        heldFigures = null;
        if (table) plots.setFigures(table.figures, markPlacement(), false);
        redraw();
        painted = performance.now();
        if (table) writeFigures(table);
        // A deferred simulation waits for a pause.
        askFigures(request, f.deferred.filter((v) => v !== 'time'));
      } catch (err) {
        // The last good frame stays drawn.
        setText(status, errorMessage(err));
        outcome?.(errorMessage(err));
      }
    };
    // Later frames write their text after every plot is painted. The first frame builds every
    // plot: their sizes are read in one layout, after the frame's other changes to the page (the
    // figures, the captions, written at once), so none is resized straight after.
    if (built) paintThenWrite(drawFrame);
    else {
      built = true;
      inOneLayout(drawFrame);
    }
    lastFrameParts.text = performance.now() - painted;
    performance.measure('panel-frame', { start: started });
    ctx.notify();
  };

  /** What the next animation frame does: a recompute when the design changed, else the held
   *  figures alone (their marks on the time plots, their text). */
  let changedSince = false;
  const tick = (): void => {
    frame = 0;
    if (changedSince) {
      changedSince = false;
      compute();
      // Figures the recompute could not take (the design it was asked for was refused).
      if (heldFigures) schedule();
      return;
    }
    const table = heldFigures;
    heldFigures = null;
    if (table) paintThenWrite(() => { plots.setFigures(table.figures, markPlacement(), true); writeFigures(table); });
  };
  const schedule = (): void => {
    if (frame === 0) frame = requestAnimationFrame(tick);
  };

  /** The request whose deferred nonlinear views were last sent (not sent twice). */
  let simulatedFor: FrameRequest | null = null;
  /** A nonlinear design's deferred views (the simulation and the figures read on it) for the
   *  last frame's request, as one worker job: the core runs one horizon search for both
   *  (docs/frame.md). */
  const simulate = (): void => {
    if (!asked?.deferred.includes('time') || asked.request === simulatedFor) return;
    simulatedFor = asked.request;
    jobs.run('simulate', { ...asked.request, views: asked.deferred, interactive: false }).then(
      (w) => {
        if (!asked?.request.nonlinear) return; // a linear design since: its own figures stand
        if (w.time) {
          live = { ...live, motion: motionOf(w.time) };
          redraw();
        }
        if (w.figures) showFigures(w.figures);
      },
      (err: unknown) => { status.textContent = t('status.simulation', { message: errorMessage(err) }); },
    );
  };

  /** Sweep family, influence table and parametric locus of the first swept parameter, each of
   *  the design on screen: the frame request of the present design with the swept key (a bare
   *  key is the plant's), every member computed by the core as its frame (docs/frame.md). */
  const families = (): void => {
    const s = ctx.state();
    const sweeps = ctx.sweeps();
    const entries = s.sweep.filter((e) => e.key !== '' && e.values.length > 0);
    const first = entries[0];
    if (!(s.views.includes('sweep') || ctx.familyOn()) || !first) return;
    let frame: FrameRequest;
    try {
      frame = requestOf(s, FRAME_VIEWS);
    } catch {
      return; // a design the state cannot express: the frame's message is on screen
    }
    const shown = (what: ProgressOf) => (p: Count): void => sweeps?.showProgress(what, p);
    // The family's plots need no figures (the costliest view of a member).
    const plotted: FrameView[] = ['time', 'bode', 'nyquist', 'roots'];
    jobs.run('sweep', { frame: { ...frame, views: plotted }, parameter: first.key, values: { kind: 'list', values: first.values } }, shown('sweep')).then(
      (r) => { family = r; redraw(); },
      (err: unknown) => { family = null; sweeps?.showError(t('status.sweep', { message: errorMessage(err) })); redraw(); },
    );
    jobs.run('influence', { frame, sweeps: entries.map((e) => ({ key: e.key, base: e.values[0] ?? 0, values: e.values })) }, shown('influence')).then(
      (t) => sweeps?.showTable(t),
      (err: unknown) => sweeps?.showError(t('status.influence', { message: errorMessage(err) })),
    );
    if (new Set(first.values).size < 2) return; // a locus needs a range
    const field = live.zetaMin === null ? {} : { field: { zeta_min: live.zetaMin } };
    // Traced through the swept values' range at the core's density.
    jobs.run('locus', { frame, parameter: first.key, values: { kind: 'span', values: first.values }, ...field }, shown('locus')).then(
      (l) => { locus = l; redraw(); },
      (err: unknown) => { locus = null; sweeps?.showError(t('status.locus', { message: errorMessage(err) })); redraw(); },
    );
  };

  /** The work after a pause. Before the page's first figures are painted it waits for them:
   *  the worker's start and its answers would compete with the first paint. */
  let painted = false;
  let waiting = false;
  const background = (): void => {
    waiting = !painted;
    if (waiting) return;
    simulate();
    families();
    ctx.record()?.designChanged();
  };
  whenFirstFigures(() => {
    painted = true;
    if (waiting) background();
  });

  return {
    changed: (heavy = true) => {
      changedSince = true;
      schedule();
      if (!heavy) return;
      window.clearTimeout(jobTimer);
      jobTimer = window.setTimeout(background, PAUSE_MS);
    },
    request: () => {
      try {
        return requestOf(ctx.state(), FRAME_VIEWS);
      } catch {
        return null;
      }
    },
    onOutcome: (listener) => { outcome = listener; },
    recordChanged: () => {
      if (ctx.record()?.horizon() === horizon) redraw();
      else {
        // The record's span is the new horizon: a new frame and the deferred simulation, without
        // comparing again (the comparison does not depend on the horizon).
        changedSince = true;
        schedule();
        window.setTimeout(simulate, PAUSE_MS);
      }
    },
    reference: () => {
      const pinned = ctx.state().reference;
      try {
        reference = pinned ? curvesOf(frameOf(pinned, REFERENCE_VIEWS).frame, null) : null;
      } catch (err) {
        reference = null;
        status.textContent = t('status.reference', { message: errorMessage(err) });
      }
    },
    reset: () => {
      live = NO_CURVES;
      family = null;
      locus = null;
    },
  };
}
