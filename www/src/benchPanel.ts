// The instrument's frame on the benchmark page: the panel is mounted on the pneumatic motor
// under a PID loop, a parameter slider moves by one input event per animation frame, and each
// frame's recompute + redraw (the panel's `panel-frame` measure) and its calls into WebAssembly
// (`coreCalls`) are recorded. Target: one call per frame, median ≤ 1.0 ms.
// The app's styles, so the panel lays out and draws as it does on the instrument's page.
import 'uplot/dist/uPlot.min.css';
import './styles.css';
import { frameFloor, type FrameFloor, type PlotSize } from './bench/floor';
import { median, nextFrame } from './bench/stats';
import { coreCalls, frame as firstScreenFrame, frameModule, loadCore, type CoreKind, type Frame, type FrameRequest } from './core';
import { catalogue } from './state/catalogue';
import { lastFrameParts, type FrameParts } from './instrument/frameParts';
import { FRAME_VIEWS, panelFrameRequest } from './instrument/panelRequest';
import { mountPanel } from './panel';

/** Recompute + redraw of one frame while a slider moves. */
export interface PanelFrameResult {
  name: string;
  /** Median, smallest and largest recompute + redraw (ms). */
  median_ms: number;
  min_ms: number;
  max_ms: number;
  frames: number;
  /** Calls into WebAssembly per frame (median and largest over the frames). */
  wasm_calls_per_frame: number;
  max_wasm_calls_per_frame: number;
  /** Median of the frame's one core call alone (ms): the last design's request, sent again. */
  core_median_ms: number;
  /** Median of the core call alone over the designs the drag went through (ms), one call each
   *  with no drawing in between. */
  core_dragged_median_ms: number;
  /** Median of the same request sent alone once per animation frame, nothing drawn (ms): the
   *  call as the frame makes it, after the browser's rendering and an idle wait, but without
   *  the frame's drawing. */
  core_spaced_median_ms: number;
  /** The module that answered the frames: the full one (opt-level 3) once it is on the page,
   *  as on the instrument after its first figures; `core` is the first screen's (opt-level z). */
  frame_module: CoreKind;
  /** Whether both modules answer the last request with the same frame, number for number. */
  frame_modules_agree: boolean;
  /** Median of each part inside the frames (ms): the core call and each plot view's redraw. */
  parts_median_ms: FrameParts;
  /** Animation frames per second over the counted frames (one slider input in each). */
  fps: number;
  /** Plot views drawn inside the panel's box at a non-trivial size while the slider moved
   *  (the front panel's four: time, Bode, Nyquist, root plane). */
  views_visible: number;
  /** What the drag's frames cost this machine to draw with nothing of the instrument around
   *  them (bench/floor.ts): with `core_spaced_median_ms`, the floor of a frame here. */
  floor: FrameFloor;
}

/** The panel's box: the front panel of a 1366 × 768 screen. */
const BOX = { width: 1366, height: 768 };

/** Smallest plot area (CSS px) counted as visible: the layout test's (tests/e2e/layout.mjs). */
const MIN_PLOT = { width: 300, height: 60 };

/** Plot views of `root` whose plots all lie inside its box with at least MIN_PLOT each. */
function visibleViews(root: HTMLElement): number {
  const box = root.getBoundingClientRect();
  const inside = (r: DOMRect): boolean => r.left >= box.left - 1 && r.right <= box.right + 1 && r.top >= box.top - 1 && r.bottom <= box.bottom + 1;
  return [...root.querySelectorAll<HTMLElement>('.plot-grid > .view')].filter((view) => {
    const plots = [...view.querySelectorAll('.u-over, canvas.xy-canvas')].map((p) => p.getBoundingClientRect());
    return plots.length > 0 && plots.every((r) => inside(r) && r.width >= MIN_PLOT.width && r.height >= MIN_PLOT.height);
  }).length;
}

/** Sizes (CSS px) of the panel's plots in the order the floor draws them: its five line charts
 *  (z, ż, z̈, |G|, ∠G) and its Nyquist plot. */
function plotSizes(root: HTMLElement): PlotSize[] {
  const size = (e: Element): PlotSize => {
    const r = e.getBoundingClientRect();
    return { width: Math.round(r.width), height: Math.round(r.height) };
  };
  const nyquist = root.querySelector('.plot-grid > .view canvas.xy-canvas');
  return [...[...root.querySelectorAll('.uplot')].slice(0, 5).map(size), ...(nyquist ? [size(nyquist)] : [])];
}

/** Move `slider` to the drag's `k`-th position (the area over its range, back and forth). */
function dragTo(slider: HTMLInputElement, k: number): void {
  slider.value = String(300 + 400 * Math.abs(Math.sin(k / 10)));
  slider.dispatchEvent(new Event('input'));
}

/** Frames moved before the measured ones. */
const WARM_UP_FRAMES = 30;

/** Animation frames with one lone core call each (`core_spaced_median_ms`). */
const SPACED_CALLS = 60;

/** Designs of the drag the floor draws in turn: more than one period of `dragTo` (≈ 31 frames). */
const FLOOR_DESIGNS = 40;

/** Mount the panel below the results in a 1366 × 768 box laid out as the instrument's page (all
 *  four plot views on screen), wait for its first frame, then drag the area slider over
 *  `frames` animation frames. */
export async function benchPanelFrame(frames: number): Promise<PanelFrameResult> {
  const root = document.createElement('div');
  root.className = 'one-screen';
  root.style.cssText = `width:${BOX.width}px;height:${BOX.height}px`;
  document.body.append(root);
  const panel = mountPanel(root, {
    model: 'lpm',
    controller: { law: 'pid', gains: {}, damper: 0, lossFlow: 0 },
    loop: 'closed',
  });
  let slider: HTMLInputElement | null = null;
  while (!slider || performance.getEntriesByName('panel-frame').length === 0) {
    await nextFrame();
    slider = root.querySelector<HTMLInputElement>('input[type="range"][data-key="A"]');
  }
  const times: number[] = [];
  const calls: number[] = [];
  const parts: FrameParts[] = [];
  let started = 0;
  let visible = 0;
  // The first frames warm the engine up (tiering the WebAssembly and the drawing code); they
  // are not counted.
  for (let k = -WARM_UP_FRAMES; k < frames; k++) {
    if (k === 0) started = performance.now();
    if (k === frames >> 1) visible = visibleViews(root);
    performance.clearMeasures('panel-frame');
    dragTo(slider, k);
    const before = coreCalls();
    await nextFrame();
    // The panel recomputes in the animation frame after the input; the measure is there now.
    const measured = performance.getEntriesByName('panel-frame');
    if (k >= 0) calls.push(coreCalls() - before);
    const last = measured[measured.length - 1];
    if (k >= 0 && last) {
      times.push(last.duration);
      parts.push({ ...lastFrameParts });
    }
  }
  const fps = frames / ((performance.now() - started) / 1000);
  const core = await loadCore();
  /** The frame request of the panel's design now, as the panel asks it. */
  const requestNow = (): FrameRequest => {
    const s = panel.getState();
    return panelFrameRequest(catalogue, s, s, FRAME_VIEWS);
  };
  /** The frames of the drag's first FLOOR_DESIGNS designs (sent alone), drawn again for the floor. */
  const draggedFrames: Frame[] = [];
  /** One `core.frame` call's time (ms); `keep`: the frame goes to draggedFrames. */
  const timed = (request: FrameRequest, keep = false): number => {
    const start = performance.now();
    const frame = core.frame(request);
    const time = performance.now() - start;
    if (keep && draggedFrames.length < FLOOR_DESIGNS) draggedFrames.push(frame);
    return time;
  };
  const request = requestNow();
  const alone = times.map(() => timed(request));
  const spaced: number[] = [];
  for (let k = 0; k < SPACED_CALLS; k++) {
    await nextFrame();
    spaced.push(timed(request));
  }
  // The designs the drag went through, each sent alone (no drawing in between): the slider
  // moved without waiting for a frame, the panel's state read back, one call timed.
  const dragged = times.map((_, k) => {
    dragTo(slider, k);
    return timed(requestNow(), true);
  });
  // The same request answered by the first screen's module and by the module answering frames.
  const agree = JSON.stringify(firstScreenFrame(request)) === JSON.stringify(core.frame(request));
  const sizes = plotSizes(root);
  root.remove();
  const floor = await frameFloor(draggedFrames, sizes);
  const partMedian = (k: keyof FrameParts): number => median(parts.map((p) => p[k]));
  return {
    name: 'panel_frame_lpm_pid_slider',
    median_ms: median(times),
    min_ms: Math.min(...times),
    max_ms: Math.max(...times),
    frames: times.length,
    wasm_calls_per_frame: median(calls),
    max_wasm_calls_per_frame: Math.max(...calls),
    core_median_ms: median(alone),
    core_dragged_median_ms: median(dragged),
    core_spaced_median_ms: median(spaced),
    frame_module: frameModule(),
    frame_modules_agree: agree,
    parts_median_ms: { core: partMedian('core'), time: partMedian('time'), bode: partMedian('bode'), nyquist: partMedian('nyquist'), roots: partMedian('roots'), text: partMedian('text') },
    fps,
    views_visible: visible,
    floor,
  };
}
