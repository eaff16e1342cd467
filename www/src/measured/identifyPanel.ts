// "Identify": choose LPM parameters with start and bounds and the characteristics to match,
// run the least-squares fit in the worker (progress bar, cancel), then show the convergence of
// the cost, the fitted values ± standard errors and the figures before/after; apply or discard.
import type { Characteristic, ParamSpec, FitProblem, FitReport } from '../core';
import { el } from '../dom';
import { t } from '../i18n';
import { formatNumber } from '../format';
import type { FitStep } from '../instrument/jobs';
import { COST, createMultiPlot, FITTED, MEASURED, START, type MultiPlot } from './plots';
import { errorHead } from './comparison';
import type { SimulationSetup } from './setup';

/** The study's fitted parameters of the pneumatic motor. */
const FITTABLE = ['A', 'm', 'b_m', 'a_m', 'V'];

/** What the panel asks of the view. */
export interface IdentifyHost {
  /** The current setup and the characteristics the record has, or why a fit cannot run. */
  current(): { setup: SimulationSetup; characteristics: Characteristic[] } | string;
  /** Run the fit in the worker. */
  run(problem: FitProblem, onProgress: (step: FitStep) => void): Promise<FitReport>;
  cancel(): void;
  /** Set the fitted values into the setup and recompute. */
  apply(values: Record<string, number>): void;
}

/** The panel. */
export interface IdentifyPanel {
  element: HTMLElement;
  /** Offer the characteristics of a new record; a shown result is discarded. */
  reset(characteristics: Characteristic[], setup: SimulationSetup): void;
}

/** Create the panel for the LPM specs (starts default to the current values, bounds to the ranges). */
export function createIdentifyPanel(specs: readonly ParamSpec[], host: IdentifyHost): IdentifyPanel {
  const fittable = specs.filter((s) => FITTABLE.includes(s.key));
  const rows = fittable.map((s) => ({
    spec: s,
    use: el('input', { type: 'checkbox', id: `fit-use-${s.key}`, checked: s.key === 'm' || s.key === 'b_m' }),
    start: el('input', { type: 'number', step: 'any', id: `fit-start-${s.key}`, value: String(s.default), 'aria-label': t('fit.start', { key: s.key }) }),
    lower: el('input', { type: 'number', step: 'any', id: `fit-lower-${s.key}`, value: String(s.min), 'aria-label': t('optimise.lower', { key: s.key }) }),
    upper: el('input', { type: 'number', step: 'any', id: `fit-upper-${s.key}`, value: String(s.max), 'aria-label': t('optimise.upper', { key: s.key }) }),
  }));
  const targets = el('div', { class: 'fit-targets' });
  const runButton = el('button', { type: 'button', id: 'fit-run' }, 'Identify');
  const cancelButton = el('button', { type: 'button', id: 'fit-cancel', disabled: true }, 'Cancel');
  const progress = el('progress', { id: 'fit-progress', max: 1, value: 0 });
  const status = el('p', { class: 'status', id: 'fit-status', 'aria-live': 'polite' });
  const result = el('div', { class: 'fit-result', id: 'fit-result', hidden: true });
  const element = el(
    'div',
    { class: 'identify' },
    el(
      'table',
      { class: 'figures fit-params' },
      el('thead', {}, el('tr', {}, ...['fit', 'parameter', 'start', 'lower', 'upper'].map((h) => el('th', {}, h)))),
      el(
        'tbody',
        {},
        ...rows.map((r) =>
          el('tr', {}, el('td', {}, r.use), el('th', {}, el('label', { for: r.use.id }, `${r.spec.symbol} — ${r.spec.name}`)), el('td', {}, r.start), el('td', {}, r.lower), el('td', {}, r.upper)),
        ),
      ),
    ),
    targets,
    el('div', { class: 'actions' }, runButton, cancelButton, progress),
    status,
    result,
  );
  let charts: MultiPlot[] = [];
  const clearResult = (): void => {
    charts.forEach((c) => c.destroy());
    charts = [];
    result.replaceChildren();
    result.hidden = true;
  };

  runButton.addEventListener('click', () => {
    const current = host.current();
    if (typeof current === 'string') {
      status.textContent = current;
      return;
    }
    const chosen = rows.filter((r) => r.use.checked);
    const fit = current.characteristics.filter((c) => (targets.querySelector(`#fit-target-${c}`) as HTMLInputElement | null)?.checked);
    const parameters = chosen.map((r) => ({ key: r.spec.key, start: Number(r.start.value), lower: Number(r.lower.value), upper: Number(r.upper.value) }));
    const problem: FitProblem = {
      system: { model: 'lpm', params: current.setup.params },
      parameters,
      input: { signal: current.setup.signal },
      fit,
    };
    const budget = 100 * Math.max(1, parameters.length);
    clearResult();
    progress.max = budget;
    progress.value = 0;
    runButton.disabled = true;
    cancelButton.disabled = false;
    status.textContent = 'fitting…';
    let last: FitStep | undefined;
    host
      .run(problem, (step) => {
        last = step;
        progress.value = Math.min(step.evaluations, budget);
        status.textContent = `iteration ${step.iteration}, cost ${formatNumber(step.best_value)}`;
      })
      .then(
        (report) => {
          progress.value = budget;
          status.textContent = `${report.converged ? 'converged' : 'stopped'} (${report.termination}) after ${report.iterations} iterations, ${report.evaluations} evaluations`;
          showResult(report);
        },
        (err: unknown) => {
          const cancelled = err instanceof Error && err.message === 'cancelled';
          const best = last ? ` at iteration ${last.iteration}; best so far: ${parameters.map((p, k) => `${p.key} = ${formatNumber(last?.best_x[k])}`).join(', ')}` : '';
          status.textContent = cancelled ? `cancelled${best}` : `the fit failed: ${err instanceof Error ? err.message : String(err)}`;
        },
      )
      .finally(() => {
        runButton.disabled = false;
        cancelButton.disabled = true;
      });
  });
  cancelButton.addEventListener('click', () => host.cancel());

  const showResult = (report: FitReport): void => {
    const values = el(
      'table',
      { class: 'figures', id: 'fit-values' },
      el('caption', {}, 'Fitted values (± standard error from the Jacobian at the optimum)'),
      el('thead', {}, el('tr', {}, ...['parameter', 'start', 'fitted', '± s.e.', 'bounds', ''].map((h) => el('th', {}, h)))),
      el(
        'tbody',
        {},
        ...report.parameters.map((p) =>
          el(
            'tr',
            { 'data-key': p.key },
            el('th', {}, p.key),
            el('td', { class: 'value' }, formatNumber(p.start)),
            el('td', { class: 'value fitted' }, formatNumber(p.value, '', 5)),
            el('td', { class: 'value' }, formatNumber(p.standard_error, '', 2)),
            el('td', {}, `${formatNumber(p.lower)} … ${formatNumber(p.upper)}`),
            el('td', {}, p.at_bound ? 'at a bound' : ''),
          ),
        ),
      ),
    );
    const beforeAfter = el('table', { class: 'figures', id: 'fit-figures' }, el('caption', {}, 'Figures before → after'), errorHead());
    const body = el('tbody', {});
    for (const c of report.characteristics) {
      for (const [when, f] of [['before', c.before], ['after', c.after]] as const) {
        body.append(
          el(
            'tr',
            {},
            el('th', {}, `${c.characteristic} (${when})`),
            el('td', { class: 'value' }, formatNumber(f.fit_percent, '%')),
            el('td', { class: 'value' }, formatNumber(f.max_error_percent, '%')),
            el('td', { class: 'value' }, formatNumber(f.rmse)),
            el('td', { class: 'value' }, formatNumber(f.relative_error_percent, '%')),
            el('td', { class: f.passes ? 'verdict pass' : 'verdict fail' }, f.passes ? 'PASS' : 'FAIL'),
          ),
        );
      }
    }
    beforeAfter.append(body);
    const notes = el('ul', { class: 'notes' }, ...report.notes.map((n) => el('li', {}, n)));
    if (report.standard_errors.status === 'undefined') notes.append(el('li', {}, `standard errors: ${report.standard_errors.reason}`));
    const convergenceBox = el('div', { class: 'plot', id: 'fit-convergence' });
    const apply = el('button', { type: 'button', id: 'fit-apply' }, 'Apply fitted values');
    const discard = el('button', { type: 'button', id: 'fit-discard' }, 'Discard');
    result.replaceChildren(values, beforeAfter, notes, el('h3', {}, 'Convergence'), convergenceBox);
    const cost = createMultiPlot(convergenceBox, 'iteration', 'cost ½‖r‖²', [COST], report.history.every((v) => v > 0));
    cost.update(report.history.map((_, k) => k), [report.history]);
    charts.push(cost);
    for (const c of report.characteristics) {
      const box = el('div', { class: 'plot', id: `fit-curves-${c.characteristic}` });
      result.append(el('h3', {}, `${c.characteristic}: start and fitted`), box);
      const chart = createMultiPlot(box, 't (s)', c.characteristic, [MEASURED, START, FITTED]);
      chart.update(c.t, [c.measured, c.initial, c.fitted]);
      charts.push(chart);
    }
    result.append(el('div', { class: 'actions' }, apply, discard));
    result.hidden = false;
    apply.addEventListener('click', () => {
      host.apply(Object.fromEntries(report.parameters.map((p) => [p.key, p.value])));
      clearResult();
      status.textContent = 'fitted values applied';
    });
    discard.addEventListener('click', () => {
      clearResult();
      status.textContent = 'fit discarded';
    });
  };

  return {
    element,
    reset(characteristics, setup) {
      clearResult();
      status.textContent = setup.model === 'lpm' ? '' : 'Identification here fits the pneumatic motor’s parameters; this record is compared with the hydraulic model only.';
      runButton.disabled = setup.model !== 'lpm';
      for (const r of rows) r.start.value = String(setup.params[r.spec.key] ?? r.spec.default);
      targets.replaceChildren(
        el('span', {}, 'match: '),
        ...characteristics.map((c) =>
          el('label', {}, el('input', { type: 'checkbox', id: `fit-target-${c}`, checked: c === (characteristics.includes('velocity') ? 'velocity' : characteristics[0]) }), ` ${c}`),
        ),
      );
    },
  };
}
