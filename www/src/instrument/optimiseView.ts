// The "Optimise" section of the control column: pick the law's gains and the model's
// constructive parameters (bounds pre-filled from the core's metadata ranges), an objective and
// constraints, run the core's optimiser in a worker with a progress bar, a live best value, a
// Cancel button and a convergence plot (log y), then read the result table and Apply or
// Discard. "Tune" asks the core for a PID/PD2 start from a crossover and a phase margin.
import uPlot from 'uplot';

import type { Catalogue, Objective, TuningRequest } from '../core';
import { errorMessage, loadLabCore } from '../core';
import { el } from '../dom';
import { formatNumber } from '../format';
import { t } from '../i18n';
import '../i18n/en-optimise';
import type { PanelState } from '../panelState';
import { axis, PALETTE } from '../plots/theme';
import { loopRequest, plantParameters, setDesignValue } from './design';
import { Cancelled, createJobClient } from './jobs';
import type { Constraint, LoopMetrics, OptimiseRequest, OptimiseResult } from './optimise';
import { profileOf } from './profiles';

/** What the section needs from the panel. */
export interface OptimiseContext {
  catalogue: Catalogue;
  /** The live state (edited in place on Apply or Tune). */
  state: () => PanelState;
  /** Rebuild the controls and recompute after values were written. */
  applied: () => void;
}

/** The section: `refresh()` re-lists the parameters after a change of model or law. */
export interface OptimiseView {
  readonly element: HTMLElement;
  refresh(): void;
}

/** An objective without a target (the core's `optimiser.objectives`). */
type PlainObjective = Exclude<Objective, { kind: 'target' }>['kind'];
/** A constraint bounding a figure by a value (every kind but the precision field). */
type LimitConstraint = Exclude<Constraint, { kind: 'field' }>['kind'];
/** A figure of the loop metrics a constraint bounds (a number or a yes/no, not the poles). */
type BoundFigure = { [K in keyof LoopMetrics]: LoopMetrics[K] extends number | boolean | null ? K : never }[keyof LoopMetrics];

const fmt = (v: number | null | boolean | undefined): string =>
  typeof v === 'boolean' ? (v ? t('common.yes') : t('common.no')) : v === null || v === undefined || !Number.isFinite(v) ? '—' : formatNumber(v);

/** Mount the section. */
export function optimiseView(ctx: OptimiseContext): OptimiseView {
  const optimiser = createJobClient(undefined, 'lab');
  // Every start (objectives, example limits, iterations, gain ranges, tuning targets) is the core's.
  const starts = ctx.catalogue.optimiser;
  const paramList = el('div', { class: 'opt-params', id: 'opt-params' });
  const objective = el('select', { id: 'opt-objective' }, ...starts.objectives.map((k) => el('option', { value: k }, t(`optimise.objective.${k as PlainObjective}`))));
  const maxIter = el('input', { type: 'number', id: 'opt-max-iter', value: starts.max_iterations, min: 1, step: 1, class: 'num' });
  const constraintRows = starts.constraints.map((c) => {
    const on = el('input', { type: 'checkbox', id: `opt-c-${c.kind}` });
    const value = el('input', { type: 'number', id: `opt-c-${c.kind}-value`, value: c.limit, step: 'any', class: 'num', 'aria-label': t('optimise.limit', { constraint: t(`optimise.constraint.${c.kind as Constraint['kind']}`) }) });
    return { spec: c, on, value, row: el('div', { class: 'inline-field' }, on, el('label', { for: `opt-c-${c.kind}` }, ` ${t(`optimise.constraint.${c.kind as Constraint['kind']}`)}`), value, el('span', { class: 'unit' }, c.unit)) };
  });
  const run = el('button', { type: 'button', id: 'opt-run' }, t('optimise.run'));
  const cancel = el('button', { type: 'button', id: 'opt-cancel', disabled: true }, t('optimise.cancel'));
  const progress = el('progress', { id: 'opt-progress', max: 100, value: 0 });
  const live = el('p', { class: 'hint', id: 'opt-status', 'aria-live': 'polite' });
  const plotBox = el('div', { class: 'plot opt-plot', id: 'opt-convergence', role: 'img', 'aria-label': t('optimise.plot') });
  const table = el('table', { class: 'fig-table', id: 'opt-result' });
  const apply = el('button', { type: 'button', id: 'opt-apply', disabled: true }, t('common.apply'));
  const discard = el('button', { type: 'button', id: 'opt-discard', disabled: true }, t('optimise.discard'));
  const crossover = el('input', { type: 'number', id: 'tune-crossover', value: starts.tuning_crossover, step: 'any', class: 'num' });
  const margin = el('input', { type: 'number', id: 'tune-margin', value: starts.tuning_phase_margin, step: 'any', class: 'num' });
  const tune = el('button', { type: 'button', id: 'opt-tune' }, t('optimise.tune'));
  const tuneStatus = el('p', { class: 'hint', id: 'tune-status', 'aria-live': 'polite' });
  let chart: uPlot | undefined;
  let result: OptimiseResult | null = null;
  let boxes: { key: string; on: HTMLInputElement; lower: HTMLInputElement; upper: HTMLInputElement; start: number }[] = [];

  const refresh = (): void => {
    const s = ctx.state();
    const law = ctx.catalogue.laws.find((l) => l.law === s.controller.law);
    const gains = (law?.params ?? []).map((spec) => {
      const range = starts.gains.find((g) => g.law === s.controller.law && g.key === spec.key);
      return { key: `controller.${spec.key}`, lower: range?.lower ?? spec.min, upper: range?.upper ?? spec.max, start: s.controller.gains[spec.key] ?? spec.default };
    });
    const plant = plantParameters(s, profileOf(ctx.catalogue, s.model), ctx.catalogue)
      .filter((p) => p.spec.kind === 'constructive')
      .map((p) => ({ key: p.key, lower: p.spec.min, upper: p.spec.max, start: p.value }));
    boxes = [...gains, ...plant].map(({ key, lower, upper, start }) => {
      const id = `opt-p-${key.replace(/\./g, '-')}`;
      return {
        key, start,
        on: el('input', { type: 'checkbox', id }),
        lower: el('input', { type: 'number', id: `${id}-lower`, value: lower, step: 'any', class: 'num', 'aria-label': t('optimise.lower', { key }) }),
        upper: el('input', { type: 'number', id: `${id}-upper`, value: upper, step: 'any', class: 'num', 'aria-label': t('optimise.upper', { key }) }),
      };
    });
    paramList.replaceChildren(...(boxes.length === 0
      ? [el('p', { class: 'hint' }, t('optimise.nothing'))]
      : boxes.map((b) => el('div', { class: 'inline-field opt-param' }, b.on, el('label', { for: b.on.id }, ` ${b.key}`), b.lower, el('span', {}, '…'), b.upper))));
    const tunable = s.controller.law === 'pid' || s.controller.law === 'pd2';
    tune.disabled = !tunable;
    tune.title = tunable ? t('optimise.tuneTitle') : t('optimise.tuneNeeds');
  };

  const drawHistory = (history: readonly number[]): void => {
    const x = history.map((_, i) => i + 1);
    const y = history.map((v) => (v > 0 && Number.isFinite(v) ? v : null));
    if (!chart) {
      const ink = getComputedStyle(plotBox).color || '#1b1b1b';
      chart = new uPlot({
        width: Math.max(plotBox.clientWidth, 240), height: 180,
        scales: { x: { time: false }, y: { distr: 3, log: 10 } },
        series: [{ label: t('optimise.iteration') }, { label: t('optimise.best'), stroke: PALETTE.blue, width: 2, points: { show: false } }],
        axes: [axis(t('optimise.iteration'), { stroke: ink }), axis(t('optimise.bestLog'), { stroke: ink })],
        legend: { show: true },
      }, [x, y], plotBox);
    } else {
      chart.setData([x, y]);
    }
  };

  const objectiveOf = (m: LoopMetrics): number | null => {
    const k = objective.value as PlainObjective;
    return m[k];
  };

  const showResult = (r: OptimiseResult): void => {
    const head = el('tr', {}, el('th', {}, ''), el('th', {}, t('optimise.before')), el('th', {}, t('optimise.after')), el('th', {}, ''));
    const params = r.keys.map((k, i) => el('tr', { 'data-key': k }, el('td', {}, k), el('td', {}, fmt(r.before.x[i])), el('td', { class: 'value' }, fmt(r.x[i])), el('td', {}, '')));
    const obj = el('tr', { 'data-row': 'objective' }, el('td', {}, t('optimise.objectiveRow', { objective: t(`optimise.objective.${objective.value as PlainObjective}`) })),
      el('td', {}, fmt(objectiveOf(r.before.metrics))), el('td', { class: 'value' }, fmt(objectiveOf(r.after.metrics))), el('td', {}, ''));
    const used = constraintRows.filter((c) => c.on.checked);
    const cons = r.constraints.map((c, i) => {
      const row = used[i];
      const figure = (row?.spec.figure ?? 'overshoot') as BoundFigure;
      return el('tr', { 'data-row': 'constraint', 'data-holds': String(c.holds) },
        el('td', {}, row ? `${t(`optimise.constraint.${row.spec.kind as Constraint['kind']}`)} ${formatNumber(Number(row.value.value), row.spec.unit)}` : t('optimise.constraintN', { n: String(i + 1) })),
        el('td', {}, fmt(r.before.metrics[figure])), el('td', { class: 'value' }, fmt(r.after.metrics[figure])),
        el('td', { class: c.holds ? 'holds' : 'violated' }, c.holds ? '✓' : '✗'));
    });
    table.replaceChildren(head, ...params, obj, ...cons);
    live.textContent = t(r.feasible ? 'optimise.doneFeasible' : 'optimise.doneViolated', { termination: t(`optimise.termination.${r.termination}`), iterations: String(r.iterations), evaluations: String(r.evaluations) });
    drawHistory(r.history);
  };

  const finish = (): void => {
    run.disabled = false;
    cancel.disabled = true;
    apply.disabled = result === null;
    discard.disabled = result === null;
  };

  run.addEventListener('click', () => {
    const chosen = boxes.filter((b) => b.on.checked);
    if (chosen.length === 0) { live.textContent = t('optimise.tick'); return; }
    let request: OptimiseRequest;
    try {
      const constraints: Constraint[] = constraintRows.filter((c) => c.on.checked).map((c) =>
        c.spec.kind === 'field' ? { kind: 'field', field: { zeta_min: Number(c.value.value) } } : { kind: c.spec.kind as LimitConstraint, value: Number(c.value.value) });
      const iterations = Math.max(1, Math.round(Number(maxIter.value) || starts.max_iterations));
      request = {
        design: { ...loopRequest(ctx.state(), profileOf(ctx.catalogue, ctx.state().model)), structure: 'closed' },
        parameters: chosen.map((b) => {
          const lower = Number(b.lower.value);
          const upper = Number(b.upper.value);
          return { key: b.key, lower, upper, start: Math.min(Math.max(b.start, lower), upper) };
        }),
        objective: { kind: objective.value as PlainObjective },
        constraints,
        options: { max_iterations: iterations },
      };
      progress.max = iterations;
    } catch (err) {
      live.textContent = errorMessage(err);
      return;
    }
    result = null;
    table.replaceChildren();
    progress.value = 0;
    run.disabled = true;
    cancel.disabled = false;
    apply.disabled = true;
    discard.disabled = true;
    live.textContent = t('optimise.running');
    const history: number[] = [];
    drawHistory(history);
    optimiser.run('optimise', request, (step) => {
      progress.value = Math.min(step.iteration, progress.max);
      history.push(step.best_value);
      drawHistory(history);
      live.textContent = t('optimise.progress', { iteration: String(step.iteration), max: String(progress.max), evaluations: String(step.evaluations), best: fmt(step.best_value) });
    }).then(
      (r) => { result = r; progress.value = progress.max; showResult(r); finish(); },
      (err: unknown) => { live.textContent = err instanceof Cancelled ? t('optimise.cancelled') : t('optimise.failed', { message: errorMessage(err) }); finish(); },
    );
  });
  cancel.addEventListener('click', () => optimiser.cancel());
  apply.addEventListener('click', () => {
    if (!result) return;
    const s = ctx.state();
    result.keys.forEach((key, i) => {
      const v = result?.x[i];
      if (v !== undefined) setDesignValue(s, key, v);
    });
    s.loop = 'closed';
    live.textContent = t('optimise.applied');
    result = null;
    finish();
    ctx.applied();
  });
  discard.addEventListener('click', () => { result = null; table.replaceChildren(); live.textContent = t('optimise.discarded'); finish(); });
  tune.addEventListener('click', () => {
    const s = ctx.state();
    // The tuning rule runs on the full module (fetched now if the page has not yet: README,
    // "Weight and load time").
    loadLabCore().then((lab) => {
      const plant = loopRequest(s, profileOf(ctx.catalogue, s.model)).plant;
      // A law the tuning rule does not cover is answered by the core's message.
      const c = lab.tuneController({ plant, law: s.controller.law as TuningRequest['law'], crossover: Number(crossover.value), phase_margin: Number(margin.value) });
      const gains = c.params ?? {};
      s.controller.gains = { ...gains };
      s.loop = 'closed';
      tuneStatus.textContent = t('optimise.tuned', { gains: Object.entries(gains).map(([k, v]) => `${k} = ${fmt(v)}`).join('; ') });
      ctx.applied();
    }).catch((err: unknown) => {
      tuneStatus.textContent = t('optimise.tuneFailed', { message: errorMessage(err) });
    });
  });

  refresh();
  const element = el('div', { class: 'optimise', id: 'optimise' },
    el('div', { class: 'inline-field' }, el('label', { for: 'tune-crossover' }, t('optimise.crossover')), crossover, el('span', { class: 'unit' }, 'rad/s')),
    el('div', { class: 'inline-field' }, el('label', { for: 'tune-margin' }, t('optimise.phaseMargin')), margin, el('span', { class: 'unit' }, '°'), tune),
    tuneStatus,
    el('h3', {}, t('optimise.parameters')), paramList,
    el('div', { class: 'inline-field' }, el('label', { for: 'opt-objective' }, t('optimise.minimise')), objective),
    el('h3', {}, t('optimise.constraints')), ...constraintRows.map((c) => c.row),
    el('div', { class: 'inline-field' }, el('label', { for: 'opt-max-iter' }, t('optimise.maxIterations')), maxIter),
    el('div', {}, run, ' ', cancel), progress, live, plotBox, table, el('div', {}, apply, ' ', discard),
    el('p', { class: 'hint' }, t('optimise.hint')));
  return { element, refresh };
}
