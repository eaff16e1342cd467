// The instrument's curve path (www/src/plots/linePath.ts) against uPlot's own linear path, for
// tests/e2e/plots.mjs: each test curve drawn both ways on charts of the instrument's size, then
// the two canvases compared pixel by pixel, and the vertices of each path counted. And the
// layered chart (www/src/plots/curveLayer.ts: uPlot's canvas with the axes, the curves on a
// layer above) against uPlot drawing the same curves on its own canvas; and when the marks
// layer paints its marks again. Not part of the site.
import uPlot from 'uplot';

import { curveLayer, noPath, type Marks } from '../../../www/src/plots/curveLayer';
import { flatten } from '../../../www/src/plots/export';
import { linePath } from '../../../www/src/plots/linePath';

/** A test curve: samples, and whether x is on a log scale. */
interface TestCurve { name: string; x: Float64Array; y: Float64Array; log?: boolean }

const N = 1001;
const t = Float64Array.from({ length: N }, (_, i) => (i * 420) / (N - 1));
const w = Float64Array.from({ length: 500 }, (_, i) => 10 ** (-3 + (5 * i) / 499));
const CURVES: TestCurve[] = [
  { name: 'step response', x: t, y: t.map((s) => 50 * (1 - Math.exp(-s / 60))) },
  { name: 'damped oscillation', x: t, y: t.map((s) => Math.exp(-s / 120) * Math.sin(s / 9)) },
  { name: 'spike at the start', x: t, y: t.map((s, i) => (i === 0 ? -0.7 : -0.7 * Math.exp(-s / 0.8))) },
  { name: 'Bode magnitude', x: w, y: w.map((f) => -20 * Math.log10(Math.hypot(1, f / 0.02)) - 40 * Math.log10(Math.hypot(1, f / 25))), log: true },
];

/** Draw `c` with `paths` (undefined: uPlot's own) on a 420 × 110 chart; its pixels' alpha and
 *  the path's vertices. */
function draw(c: TestCurve, paths: uPlot.Series.PathBuilder | undefined): { alpha: Uint8ClampedArray; vertices: number } {
  const box = document.createElement('div');
  document.body.append(box);
  const u = new uPlot({
    width: 420, height: 110, scales: { x: c.log ? { time: false, distr: 3, log: 10 } : { time: false } },
    axes: [{ show: false }, { show: false }], legend: { show: false }, cursor: { show: false },
    series: [{}, { stroke: '#000', width: 2, points: { show: false }, spanGaps: true, ...(paths ? { paths } : {}) }],
  }, [c.x, c.y], box);
  // Drawn now (as the instrument's charts draw in a frame), its path's vertices counted.
  let vertices = 0;
  const lineTo = Path2D.prototype.lineTo;
  Path2D.prototype.lineTo = function (this: Path2D, x: number, y: number) { vertices += 1; lineTo.call(this, x, y); };
  u.batch(() => u.setData([c.x, c.y]));
  Path2D.prototype.lineTo = lineTo;
  const { width, height } = u.ctx.canvas;
  const rgba = u.ctx.getImageData(0, 0, width, height).data;
  const alpha = new Uint8ClampedArray(width * height);
  for (let i = 0; i < alpha.length; i++) alpha[i] = rgba[4 * i + 3] ?? 0;
  u.destroy();
  box.remove();
  return { alpha, vertices };
}

/** Per curve: painted pixels of uPlot's own path, pixels whose coverage differs by more than
 *  `levels` (of 255), the largest difference, and both paths' vertices. */
function compare(levels: number): { name: string; painted: number; differing: number; largest: number; vertices: number; ownVertices: number }[] {
  return CURVES.map((c) => {
    const own = draw(c, undefined);
    const ours = draw(c, linePath);
    let [painted, differing, largest] = [0, 0, 0];
    for (let i = 0; i < own.alpha.length; i++) {
      const [a, b] = [own.alpha[i] ?? 0, ours.alpha[i] ?? 0];
      if (a > 0) painted += 1;
      const d = Math.abs(a - b);
      if (d > levels) differing += 1;
      largest = Math.max(largest, d);
    }
    return { name: c.name, painted, differing, largest, vertices: ours.vertices, ownVertices: own.vertices };
  });
}

/** A chart of the instrument's make with every test curve of one kind (linear or log x: the
 *  three time curves, the family member dashed; the Bode curve), its axes and grid drawn by
 *  uPlot, the curves by `paths` on uPlot's canvas, or (`layered`) on the curves layer; the
 *  chart's picture as RGBA. */
function chart(log: boolean, layered: boolean): Uint8ClampedArray {
  const curves = CURVES.filter((c) => (c.log ?? false) === log);
  const box = document.createElement('div');
  document.body.append(box);
  const first = curves[0] as TestCurve;
  const series: uPlot.Series[] = [{}, ...curves.map((_c, i) => ({
    stroke: ['#0072B2', '#6E6E6E', '#D55E00'][i % 3] ?? '#000', width: i === 1 ? 1.5 : 2, ...(i === 1 ? { dash: [6, 4] } : {}),
    points: { show: false }, spanGaps: true, paths: layered ? noPath : linePath,
  }))];
  const u = new uPlot({
    width: 420, height: 180, scales: { x: log ? { time: false, distr: 3, log: 10 } : { time: false } },
    axes: [{ grid: { stroke: 'rgba(128,128,128,0.25)', width: 1 } }, { grid: { stroke: 'rgba(128,128,128,0.25)', width: 1 } }],
    legend: { show: false }, cursor: { show: false }, series,
  }, undefined, box);
  const layer = layered ? curveLayer(u) : null;
  if (layer) u.hooks.draw = [(c) => layer.paint(c, [], null)];
  const data: uPlot.AlignedData = [first.x, ...curves.map((c) => c.y)];
  u.batch(() => u.setData(data));
  const picture = layer ? layer.composed(u) : flatten([u.ctx.canvas]);
  const rgba = picture.getContext('2d')?.getImageData(0, 0, picture.width, picture.height).data ?? new Uint8ClampedArray();
  u.destroy();
  box.remove();
  return rgba;
}

/** Per kind of x axis: pixels of the layered chart that differ from uPlot's own drawing by more
 *  than `levels` (of 255) in a channel, of how many painted, and the largest difference. */
function compareLayers(levels: number): { name: string; painted: number; differing: number; largest: number }[] {
  return [false, true].map((log) => {
    const [own, layered] = [chart(log, false), chart(log, true)];
    let [painted, differing, largest] = [0, 0, 0];
    for (let i = 0; i < own.length; i += 4) {
      if ((own[i + 3] ?? 0) > 0) painted += 1;
      let d = 0;
      for (let k = 0; k < 4; k++) d = Math.max(d, Math.abs((own[i + k] ?? 0) - (layered[i + k] ?? 0)));
      if (d > levels) differing += 1;
      largest = Math.max(largest, d);
    }
    return { name: log ? 'Bode curve (log x)' : 'time curves', painted, differing, largest };
  });
}

/** A chart's marks layer over a sequence of paints: after each step, how many times the marks
 *  were painted in all and whether the marks layer shows any pixel. */
function marksPaints(): { step: string; paints: number; shown: boolean }[] {
  const box = document.createElement('div');
  document.body.append(box);
  const c = CURVES[0] as TestCurve;
  const u = new uPlot({
    width: 420, height: 180, scales: { x: { time: false } }, axes: [{}, {}], legend: { show: false }, cursor: { show: false },
    series: [{}, { stroke: '#0072B2', width: 2, points: { show: false }, spanGaps: true, paths: noPath }],
  }, undefined, box);
  const layer = curveLayer(u);
  let paints = 0;
  let sign = '+';
  const marksOf = (keyed: boolean): Marks => ({
    paint: (chart, ctx) => {
      paints += 1;
      ctx.fillStyle = '#D55E00';
      ctx.fillRect(chart.bbox.left, chart.bbox.top, 20, 20);
    },
    ...(keyed ? { key: () => sign } : {}),
  });
  let marks: Marks | null = marksOf(false);
  u.hooks.draw = [(chart) => layer.paint(chart, [], marks)];
  const steps: { step: string; paints: number; shown: boolean }[] = [];
  const record = (step: string): void => {
    const canvas = box.querySelector<HTMLCanvasElement>('canvas.u-marks');
    const rgba = canvas?.getContext('2d')?.getImageData(0, 0, canvas.width, canvas.height).data ?? new Uint8ClampedArray();
    steps.push({ step, paints, shown: rgba.some((v, i) => i % 4 === 3 && v > 0) });
  };
  u.batch(() => u.setData([c.x, c.y]));
  record('first draw');
  layer.paint(u, [], marks);
  record('the same marks at the same scales');
  marks = marksOf(true);
  layer.paint(u, [], marks);
  record('new marks');
  u.batch(() => u.setScale('x', { min: 10, max: 200 }));
  record('new scales');
  layer.paint(u, [], marks);
  record('the same again');
  sign = '-';
  layer.paint(u, [], marks);
  record('what the key reads of the data changed');
  marks = null;
  layer.paint(u, [], marks);
  record('no marks');
  u.destroy();
  box.remove();
  return steps;
}

declare global {
  interface Window { compareLinePath: typeof compare; compareLayers: typeof compareLayers; marksPaints: typeof marksPaints }
}
window.compareLinePath = compare;
window.compareLayers = compareLayers;
window.marksPaints = marksPaints;
