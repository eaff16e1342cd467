// The path uPlot strokes for a curve y(x), without the vertices the drawn line does not need.
// uPlot's own linear path (`uPlot.paths.linear`) puts a vertex at every sample, at whole device
// pixels, unless there are four samples per pixel: the instrument's 1001-sample time responses
// and 500-point Bode curves on plots about 400 px wide give a `lineTo` per sample and a stroke
// of as many segments, redrawn in every frame of a drag. This builder takes the same vertices
// (every sample at whole device pixels) and leaves out each one that lies within
// `TOLERANCE_PX` of the segment drawn past it (the sleeve method of Zhao & Saalfeld, 1997,
// for a curve whose x increases: the slopes of the lines from the last drawn vertex that pass
// within the tolerance of every skipped sample). The cursor, the legend and the exports read
// the samples themselves, not this path.
import type uPlot from 'uplot';

/** How far (device px) a skipped sample may lie from the drawn line, measured vertically (the
 *  distance to the line is at most that). */
export const TOLERANCE_PX = 0.25;

/** A scale's map v ↦ pixel as `offset + slope · v`, v taken as log10 v on a log scale (uPlot's
 *  distribution 3): numbers, not a closure, so the selection loop below stays monomorphic. */
interface ScaleMap { offset: number; slope: number; log: boolean }

function scaleMap(u: uPlot, key: string): ScaleMap | null {
  const scale = u.scales[key];
  const [min, max] = [scale?.min, scale?.max];
  if (!scale || min === null || min === undefined || max === null || max === undefined || !(max > min)) return null;
  const [p0, p1] = [u.valToPos(min, key, true), u.valToPos(max, key, true)];
  const log = scale.distr === 3;
  const [v0, v1] = log ? [Math.log10(min), Math.log10(max)] : [min, max];
  const slope = (p1 - p0) / (v1 - v0);
  return { offset: p0 - v0 * slope, slope, log };
}

/** The vertices kept (device px), reused from path to path: they are gathered first and the
 *  path built after in one tight loop, twice as fast in Chromium as calling the path's
 *  `lineTo` from inside the selection loop. */
let kept = { x: new Float64Array(0), y: new Float64Array(0) };

/** uPlot path builder of a curve whose x increases (gaps joined, as `spanGaps` does). */
export const linePath: uPlot.Series.PathBuilder = (u, seriesIdx, idx0, idx1) => {
  const xs = u.data[0] as ArrayLike<number>;
  const ys = u.data[seriesIdx] as ArrayLike<number | null | undefined>;
  const mx = scaleMap(u, 'x');
  const my = scaleMap(u, u.series[seriesIdx]?.scale ?? 'y');
  const stroke = new Path2D();
  const paths: uPlot.Series.Paths = { stroke, fill: null, clip: null, band: null, flags: 1 };
  if (!mx || !my) return paths;
  if (kept.x.length < idx1 - idx0 + 1) kept = { x: new Float64Array(idx1 - idx0 + 1), y: new Float64Array(idx1 - idx0 + 1) };
  const { x: vx, y: vy } = kept;
  let n = 0;
  // The last drawn vertex (anchor), the sample that may be drawn next (candidate), and the
  // window of slopes from the anchor that pass within the tolerance of every sample since.
  // (Plain assignments: destructuring temporaries cost several times the loop's own work in
  // Node; no difference was measured in Chromium.)
  let ax = NaN;
  let ay = NaN;
  let cx = NaN;
  let cy = NaN;
  let lo = -Infinity;
  let hi = Infinity;
  // The maps' numbers and the tolerance in locals: read from their objects in the loop they
  // are loaded again at every sample (≈ 10 % of the loop in Node, session 9).
  const xOffset = mx.offset;
  const xSlope = mx.slope;
  const xLog = mx.log;
  const yOffset = my.offset;
  const ySlope = my.slope;
  const yLog = my.log;
  const tolerance = TOLERANCE_PX;
  for (let i = idx0; i <= idx1; i++) {
    const yv = ys[i];
    const xv = xs[i];
    if (yv === null || yv === undefined || !Number.isFinite(yv) || xv === undefined || !Number.isFinite(xv)) continue;
    const x = Math.round(xOffset + (xLog ? Math.log10(xv) : xv) * xSlope);
    const y = Math.round(yOffset + (yLog ? Math.log10(yv) : yv) * ySlope);
    if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
    if (Number.isNaN(ax)) {
      vx[n] = x; vy[n++] = y;
      ax = x; ay = y; cx = NaN; cy = NaN; lo = -Infinity; hi = Infinity;
      continue;
    }
    if (x === cx && y === cy) continue;
    let dx = x - ax;
    const slope = (y - ay) / dx;
    if (dx > 0 && slope >= lo && slope <= hi) {
      // Drawing the anchor → this sample passes every skipped one: it is the new candidate.
      lo = Math.max(lo, (y - tolerance - ay) / dx);
      hi = Math.min(hi, (y + tolerance - ay) / dx);
      cx = x; cy = y;
      continue;
    }
    // It would not: the candidate is drawn and becomes the anchor.
    if (!Number.isNaN(cx)) {
      vx[n] = cx; vy[n++] = cy;
      ax = cx; ay = cy; cx = NaN; cy = NaN; lo = -Infinity; hi = Infinity;
      dx = x - ax;
    }
    if (dx > 0) {
      lo = (y - tolerance - ay) / dx;
      hi = (y + tolerance - ay) / dx;
      cx = x; cy = y;
    } else if (x !== ax || y !== ay) {
      // A step within one pixel column (or back): drawn as it comes.
      vx[n] = x; vy[n++] = y;
      ax = x; ay = y; cx = NaN; cy = NaN; lo = -Infinity; hi = Infinity;
    }
  }
  if (!Number.isNaN(cx)) { vx[n] = cx; vy[n++] = cy; }
  if (n > 0) stroke.moveTo(vx[0] as number, vy[0] as number);
  for (let k = 1; k < n; k++) stroke.lineTo(vx[k] as number, vy[k] as number);
  return paths;
};
