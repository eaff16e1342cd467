// The floor of a frame on this machine: what the drag's own frames cost to draw with nothing of
// the instrument around them, measured on the benchmark page right after the drag (benchPanel.ts),
// so that the frame's median can be read against what this machine and the charting library
// do at best. Two floors, each the median over animation frames of one redraw of every plot
// with the next frame's samples:
// - bare uPlot: one chart per plot of the panel, at the panel's sizes, no legend, no marks, no
//   text, updated as the library's own examples do (`setData`, the scales fitted again);
// - bare canvas: one canvas per plot, cleared, every sample mapped to pixels (the scales from
//   the samples' extent) and stroked as one polyline: no axis, no grid, no decimation.
// The core's part of the floor is `core_spaced_median_ms` (benchPanel.ts): the frame's request
// alone once per animation frame, nothing drawn. And a probe of why work costs more once per
// frame than in a loop: the same random reads of memory timed back to back and once per
// animation frame (between frames the caches lose what the last frame read).
import uPlot from 'uplot';
import type { Frame } from '../core';
import { median, nextFrame } from './stats';

/** What one redraw of the drag's frames costs with nothing of the instrument around it. */
export interface FrameFloor {
  /** Median per animation frame (ms): every plot redrawn by a bare uPlot chart. */
  uplot_redraw_ms: number;
  /** Median per animation frame (ms): every plot cleared and stroked on a bare canvas. */
  canvas_stroke_ms: number;
  /** Plots drawn per frame (the panel's line charts and its Nyquist curve). */
  plots: number;
  /** Samples drawn per frame (all plots together). */
  samples: number;
  /** Animation frames timed for each floor. */
  frames: number;
  /** PROBE_READS random reads of a 1 MiB array (ms): back to back (the mean of a loop's passes)
   *  and once per animation frame (the median). */
  memory_probe: { back_to_back_ms: number; per_frame_ms: number };
}

/** One plot of a frame: x and y samples, on a logarithmic x axis or not; `xy`: a curve in
 *  the plane (x not increasing), as the Nyquist plot's. */
interface Series {
  x: Float64Array;
  y: Float64Array;
  logX: boolean;
  xy: boolean;
}

/** Plot area (CSS px). */
export interface PlotSize {
  width: number;
  height: number;
}

/** Animation frames timed for each floor. */
const FLOOR_FRAMES = 120;

/** Frames drawn before the timed ones (the engine's warm-up). */
const FLOOR_WARM_UP = 30;

/** The plots a frame draws on the front panel: z, ż, z̈ against t, |G| (dB) and phase against
 *  ω, and the Nyquist curve (Im against Re). */
function seriesOf(frame: Frame): Series[] {
  const out: Series[] = [];
  const t = frame.time;
  if (t) {
    for (const y of [t.displacement, t.velocity, t.acceleration]) if (y) out.push({ x: t.t, y, logX: false, xy: false });
  }
  const b = frame.bode;
  if (b) out.push({ x: b.w, y: b.mag_db, logX: true, xy: false }, { x: b.w, y: b.phase_deg, logX: true, xy: false });
  const n = frame.nyquist;
  if (n) out.push({ x: n.response.re, y: n.response.im, logX: false, xy: true });
  return out;
}

/** Median over FLOOR_FRAMES animation frames of `draw(k)` (the k-th frame's redraw), timed to
 *  the end of the microtasks it queued (uPlot redraws in one). */
async function timedFrames(draw: (k: number) => void): Promise<number> {
  const times: number[] = [];
  for (let k = -FLOOR_WARM_UP; k < FLOOR_FRAMES; k++) {
    await nextFrame();
    const start = performance.now();
    draw(k + FLOOR_WARM_UP);
    await new Promise<void>((resolve) => queueMicrotask(resolve));
    if (k >= 0) times.push(performance.now() - start);
  }
  return median(times);
}

/** Bare uPlot charts of `sizes`, redrawn with each frame's plots in turn. */
async function uplotFloor(host: HTMLElement, plots: Series[][], sizes: PlotSize[]): Promise<number> {
  const first = plots[0] ?? [];
  const charts = first.map((s, i) => {
    const size = sizes[i] ?? { width: 400, height: 150 };
    const el = document.createElement('div');
    host.append(el);
    return s.xy
      ? new uPlot(
          { mode: 2, ...size, legend: { show: false }, scales: { x: { time: false }, y: {} }, series: [{}, { stroke: '#d62728', paths: (uPlot.paths.linear as () => uPlot.Series.PathBuilder)() }] },
          [null, [s.x, s.y]] as unknown as uPlot.AlignedData,
          el,
        )
      : new uPlot(
          { ...size, legend: { show: false }, scales: { x: { time: false, distr: s.logX ? 3 : 1 } }, series: [{}, { stroke: '#1f77b4', width: 1.5 }] },
          [s.x, s.y],
          el,
        );
  });
  const time = await timedFrames((k) => {
    const frame = plots[k % plots.length] ?? first;
    charts.forEach((chart, i) => {
      const s = frame[i];
      if (!s) return;
      chart.setData((s.xy ? [null, [s.x, s.y]] : [s.x, s.y]) as uPlot.AlignedData);
    });
  });
  charts.forEach((chart) => chart.destroy());
  return time;
}

/** Extent of the finite samples of `v` (`log`: of log10 v). */
function extent(v: Float64Array, log: boolean): [number, number] {
  let lo = Infinity;
  let hi = -Infinity;
  for (let i = 0; i < v.length; i++) {
    const x = log ? Math.log10(v[i] as number) : (v[i] as number);
    if (!Number.isFinite(x)) continue;
    if (x < lo) lo = x;
    if (x > hi) hi = x;
  }
  if (!(hi >= lo)) return [0, 1];
  return hi > lo ? [lo, hi] : [lo - 1, lo + 1];
}

/** Bare canvases of `sizes`, each cleared and stroked with its plot of each frame in turn. */
async function canvasFloor(host: HTMLElement, plots: Series[][], sizes: PlotSize[]): Promise<number> {
  const dpr = devicePixelRatio;
  const first = plots[0] ?? [];
  const contexts = first.map((_, i) => {
    const size = sizes[i] ?? { width: 400, height: 150 };
    const canvas = document.createElement('canvas');
    canvas.width = Math.round(size.width * dpr);
    canvas.height = Math.round(size.height * dpr);
    canvas.style.cssText = `width:${size.width}px;height:${size.height}px;display:block`;
    host.append(canvas);
    return canvas.getContext('2d') as CanvasRenderingContext2D;
  });
  return timedFrames((k) => {
    const frame = plots[k % plots.length] ?? first;
    contexts.forEach((ctx, i) => {
      const s = frame[i];
      if (!s) return;
      const { width, height } = ctx.canvas;
      const [x0, x1] = extent(s.x, s.logX);
      const [y0, y1] = extent(s.y, false);
      const sx = width / (x1 - x0);
      const sy = height / (y1 - y0);
      ctx.clearRect(0, 0, width, height);
      ctx.beginPath();
      for (let j = 0; j < s.x.length; j++) {
        const x = s.logX ? Math.log10(s.x[j] as number) : (s.x[j] as number);
        const px = (x - x0) * sx;
        const py = height - ((s.y[j] as number) - y0) * sy;
        if (!Number.isFinite(px) || !Number.isFinite(py)) continue;
        if (j === 0) ctx.moveTo(px, py);
        else ctx.lineTo(px, py);
      }
      ctx.strokeStyle = '#1f77b4';
      ctx.lineWidth = 1.5 * dpr;
      ctx.stroke();
    });
  });
}

/** Random reads of the memory probe (cache lines of its 1 MiB array, once hot in a loop). */
const PROBE_READS = 20_000;

/** The memory probe: the same reads timed in a loop and once per animation frame. */
async function memoryProbe(): Promise<FrameFloor['memory_probe']> {
  const values = new Float64Array(1 << 17).map((_, i) => i);
  const at = Uint32Array.from({ length: PROBE_READS }, (_, i) => (i * 40503 + 17) % values.length);
  let sink = 0;
  const read = (): number => {
    const start = performance.now();
    let sum = 0;
    for (let i = 0; i < at.length; i++) sum += values[at[i] as number] as number;
    const time = performance.now() - start;
    sink += sum;
    return time;
  };
  for (let k = 0; k < FLOOR_WARM_UP; k++) read();
  // Back to back, the mean of FLOOR_FRAMES passes timed together: one pass is below the timer's
  // resolution on a page that is not cross-origin isolated (0.1 ms).
  const start = performance.now();
  for (let k = 0; k < FLOOR_FRAMES; k++) read();
  const loop = (performance.now() - start) / FLOOR_FRAMES;
  const spaced: number[] = [];
  for (let k = 0; k < FLOOR_FRAMES; k++) {
    await nextFrame();
    spaced.push(read());
  }
  if (sink < 0) throw new Error('unreachable: the probe reads non-negative values');
  return { back_to_back_ms: loop, per_frame_ms: median(spaced) };
}

/** The floors of redrawing `frames` (a drag's frames, drawn in turn) at the panel's plot
 *  `sizes` (in the order of seriesOf's plots). */
export async function frameFloor(frames: Frame[], sizes: PlotSize[]): Promise<FrameFloor> {
  const plots = frames.map(seriesOf);
  const host = document.createElement('div');
  host.style.cssText = 'display:flex;flex-wrap:wrap;gap:4px';
  document.body.append(host);
  const uplot_redraw_ms = await uplotFloor(host, plots, sizes);
  host.replaceChildren();
  const canvas_stroke_ms = await canvasFloor(host, plots, sizes);
  host.remove();
  const first = plots[0] ?? [];
  return {
    uplot_redraw_ms,
    canvas_stroke_ms,
    plots: first.length,
    samples: first.reduce((n, s) => n + s.x.length, 0),
    frames: FLOOR_FRAMES,
    memory_probe: await memoryProbe(),
  };
}
