// "Identify": choose parameters of the instrument's design (the drive's, or a block chain's)
// with bounds and the characteristics to match; the least-squares fit starts from the design's
// present values and runs in the worker on the kept record (progress, cancel); then the cost's
// convergence, the fitted values ± standard errors, the figures before/after and the start and
// fitted curves; apply (the instrument takes the values) or discard.
import type { Characteristic, DesignFitProblem, FitReport, InputSignal, LoopRequest } from '../core';
import { el } from '../dom';
import { t } from '../i18n';
import '../i18n/en-measured';
import { characteristicName } from './plots';
import { formatNumber } from '../format';
import type { DesignParameter } from '../instrument/design';
import type { FitStep } from '../instrument/jobs';
import { COST, createMultiPlot, FITTED, MEASURED, START, type MultiPlot } from './plots';
import { errorHead, errorCells } from './comparison';

/** What the panel asks of the instrument. */
export interface IdentifyHost {
  /** The design's plant parameters (keys, specs, present values). */
  parameters(): DesignParameter[];
  /** The design, its command and how its time view is simulated, or why no fit can run. */
  problem(): { design: LoopRequest; command: InputSignal; nonlinear: boolean } | string;
  /** Run the fit in the worker. */
  run(problem: DesignFitProblem, onProgress: (step: FitStep) => void): Promise<FitReport>;
  cancel(): void;
  /** The instrument takes the fitted values. */
  apply(values: { key: string; value: number }[]): void;
}

/** The panel. */
export interface IdentifyPanel {
  element: HTMLElement;
  /** Offer the characteristics the record has (and the design's present parameters). */
  offer(characteristics: Characteristic[]): void;
}

interface Row { p: DesignParameter; use: HTMLInputElement; lower: HTMLInputElement; upper: HTMLInputElement; start: HTMLElement }

const idOf = (key: string): string => key.replace(/\./g, '-');

/** Create the panel; rows follow the design's parameters (bounds default to their ranges). */
export function createIdentifyPanel(host: IdentifyHost): IdentifyPanel {
  const body = el('tbody', {});
  const targets = el('div', { class: 'fit-targets' });
  const runButton = el('button', { type: 'button', id: 'fit-run' }, t('fit.run'));
  const cancelButton = el('button', { type: 'button', id: 'fit-cancel', disabled: true }, t('optimise.cancel'));
  const progress = el('progress', { id: 'fit-progress', max: 1, value: 0 });
  const status = el('p', { class: 'status', id: 'fit-status', 'aria-live': 'polite' });
  const result = el('div', { class: 'fit-result', id: 'fit-result', hidden: true });
  const element = el('div', { class: 'identify' },
    el('table', { class: 'figures fit-params' },
      el('thead', {}, el('tr', {}, ...(['fit.colFit', 'fit.colParameter', 'fit.colStart', 'fit.colLower', 'fit.colUpper'] as const).map((h) => el('th', {}, t(h))))), body),
    targets, el('div', { class: 'actions' }, runButton, cancelButton, progress), status, result);
  let rows: Row[] = [];
  let charts: MultiPlot[] = [];

  /** Rows for the design's parameters: kept (with the user's choices) while the keys stay. */
  const syncRows = (): void => {
    const params = host.parameters();
    if (params.map((p) => p.key).join() !== rows.map((r) => r.p.key).join()) {
      rows = params.map((p) => ({
        p,
        use: el('input', { type: 'checkbox', id: `fit-use-${idOf(p.key)}` }),
        lower: el('input', { type: 'number', step: 'any', id: `fit-lower-${idOf(p.key)}`, value: String(p.spec.min), 'aria-label': t('optimise.lower', { key: p.key }) }),
        upper: el('input', { type: 'number', step: 'any', id: `fit-upper-${idOf(p.key)}`, value: String(p.spec.max), 'aria-label': t('optimise.upper', { key: p.key }) }),
        start: el('td', { class: 'value', id: `fit-start-${idOf(p.key)}` }),
      }));
      body.replaceChildren(...(rows.length === 0
        ? [el('tr', {}, el('td', { colspan: 5, class: 'note' }, t('fit.none')))]
        : rows.map((r) => el('tr', {}, el('td', {}, r.use), el('th', {}, el('label', { for: r.use.id }, `${r.p.label} — ${r.p.spec.name}`)), r.start, el('td', {}, r.lower), el('td', {}, r.upper)))));
    }
    rows.forEach((r, k) => {
      const p = params[k];
      if (!p) return;
      r.p = p;
      r.start.textContent = formatNumber(p.value, '', 5);
    });
  };

  const clearResult = (): void => {
    charts.forEach((c) => c.destroy());
    charts = [];
    result.replaceChildren();
    result.hidden = true;
  };

  runButton.addEventListener('click', () => {
    syncRows();
    const base = host.problem();
    if (typeof base === 'string') { status.textContent = base; return; }
    const chosen = rows.filter((r) => r.use.checked);
    const fit = [...targets.querySelectorAll<HTMLInputElement>('input:checked')].map((i) => i.value as Characteristic);
    if (chosen.length === 0 || fit.length === 0) { status.textContent = t('fit.tick'); return; }
    const parameters = chosen.map((r) => ({ key: r.p.key, start: r.p.value, lower: Number(r.lower.value), upper: Number(r.upper.value) }));
    clearResult();
    progress.removeAttribute('value'); // indeterminate: the core decides when the fit stops
    runButton.disabled = true;
    cancelButton.disabled = false;
    status.textContent = t('fit.fitting');
    let last: FitStep | undefined;
    host.run({ ...base, parameters, fit }, (step) => {
      last = step;
      status.textContent = t('fit.progress', { iteration: String(step.iteration), evaluations: String(step.evaluations), cost: formatNumber(step.best_value) });
    }).then(
      (report) => {
        status.textContent = `${report.converged ? 'converged' : 'stopped'} (${report.termination}) after ${report.iterations} iterations, ${report.evaluations} evaluations`;
        showResult(report);
      },
      (err: unknown) => {
        const cancelled = err instanceof Error && err.message === 'cancelled';
        const best = last ? t('fit.bestSoFar', { iteration: String(last.iteration), values: parameters.map((p, k) => `${p.key} = ${formatNumber(last?.best_x[k])}`).join('; ') }) : '';
        status.textContent = cancelled ? `${t('optimise.cancelled')}${best}` : t('fit.failed', { message: err instanceof Error ? err.message : String(err) });
      },
    ).finally(() => {
      progress.value = 1;
      runButton.disabled = false;
      cancelButton.disabled = true;
    });
  });
  cancelButton.addEventListener('click', () => host.cancel());

  const showResult = (report: FitReport): void => {
    const values = el('table', { class: 'figures', id: 'fit-values' },
      el('caption', {}, t('fit.values')),
      el('thead', {}, el('tr', {}, ...['parameter', 'start', 'fitted', '± s.e.', 'bounds', ''].map((h) => el('th', {}, h)))),
      el('tbody', {}, ...report.parameters.map((p) => el('tr', { 'data-key': p.key },
        el('th', {}, p.key), el('td', { class: 'value' }, formatNumber(p.start)), el('td', { class: 'value fitted' }, formatNumber(p.value, '', 5)),
        el('td', { class: 'value' }, formatNumber(p.standard_error, '', 2)), el('td', {}, `${formatNumber(p.lower)} … ${formatNumber(p.upper)}`),
        el('td', {}, p.at_bound ? t('fit.atBound') : '')))));
    const beforeAfter = el('table', { class: 'figures', id: 'fit-figures' }, el('caption', {}, t('fit.beforeAfter')), errorHead(),
      el('tbody', {}, ...report.characteristics.flatMap((c) => (
        [['optimise.before', c.before], ['optimise.after', c.after]] as const).map(([when, f]) => el('tr', {}, el('th', {}, `${characteristicName(c.characteristic)} (${t(when)})`), ...errorCells(f))))));
    const notes = el('ul', { class: 'notes' }, ...report.notes.map((n) => el('li', {}, n)));
    if (report.standard_errors.status === 'undefined') notes.append(el('li', {}, t('fit.standardErrors', { reason: report.standard_errors.reason })));
    const convergenceBox = el('div', { class: 'plot', id: 'fit-convergence' });
    const apply = el('button', { type: 'button', id: 'fit-apply' }, t('fit.apply'));
    const discard = el('button', { type: 'button', id: 'fit-discard' }, t('optimise.discard'));
    result.replaceChildren(values, beforeAfter, notes, el('h3', {}, t('fit.convergence')), convergenceBox);
    const cost = createMultiPlot(convergenceBox, t('optimise.iteration'), t('fit.cost'), [COST], report.history.every((v) => v > 0));
    cost.update(report.history.map((_, k) => k), [report.history]);
    charts.push(cost);
    for (const c of report.characteristics) {
      const box = el('div', { class: 'plot', id: `fit-curves-${c.characteristic}` });
      result.append(el('h3', {}, t('fit.curves', { characteristic: characteristicName(c.characteristic) })), box);
      const chart = createMultiPlot(box, 't (s)', characteristicName(c.characteristic), [MEASURED, START, FITTED]);
      chart.update(c.t, [c.measured, c.initial, c.fitted]);
      charts.push(chart);
    }
    result.append(el('div', { class: 'actions' }, apply, discard));
    result.hidden = false;
    apply.addEventListener('click', () => {
      host.apply(report.parameters.map((p) => ({ key: p.key, value: p.value })));
      clearResult();
      status.textContent = t('fit.applied');
    });
    discard.addEventListener('click', () => { clearResult(); status.textContent = t('fit.discarded'); });
  };

  return {
    element,
    offer(characteristics) {
      syncRows();
      const offered = [...targets.querySelectorAll<HTMLInputElement>('input')].map((i) => i.value);
      if (offered.join() === characteristics.join()) return;
      const preferred = characteristics.includes('velocity') ? 'velocity' : characteristics[0];
      targets.replaceChildren(el('span', {}, `${t('fit.match')} `), ...characteristics.map((c) =>
        el('label', {}, el('input', { type: 'checkbox', id: `fit-target-${c}`, value: c, checked: c === preferred }), ` ${characteristicName(c)}`)));
    },
  };
}
