// The first page: a transfer function typed in, its step response, Bode diagram, figures and
// poles. Every number comes from the core; on bad input the last good result stays on screen.
import type { Core, System } from '../core';
import { errorMessage } from '../core';
import { el } from '../dom';
import { t } from '../i18n';
import { formatComplex } from '../format';
import { createBodePlot } from '../plots/bodePlot';
import { createTimePlot } from '../plots/timePlot';
import { createFigures } from './figures';
import { createTransferFunctionForm } from './transferFunctionForm';

/** Example shown on first load: a lightly damped second-order lag with a small dead time. */
const DEFAULTS = { num: '4', den: '1 1.2 4', delay: '0.1' };

/** Mount the page into `root`, computing with `core`. */
export function mountTransferFunctionPage(root: HTMLElement, core: Core): void {
  const figures = createFigures();
  const poles = el('p', { class: 'poles', 'aria-live': 'polite' });
  const stepBox = el('div', { class: 'plot', id: 'step-plot' });
  const magBox = el('div', { class: 'plot', id: 'bode-magnitude' });
  const phaseBox = el('div', { class: 'plot', id: 'bode-phase' });

  const compute = (system: System): void => {
    try {
      // Compute everything first: a failure anywhere leaves the previous result untouched.
      const step = core.step(system);
      const bode = core.bode(system);
      const info = core.stepInfo(system);
      const margins = core.margins(system);
      const p = core.poles(system);
      form.clearError();
      stepPlot.update(step.t, step.y);
      bodePlot.update(bode.w, bode.mag_db, bode.phase_deg);
      figures.update(info, margins);
      poles.textContent = t('tf.poles', { poles: p.length === 0 ? t('tf.none') : p.map((z) => formatComplex(z)).join('; ') });
    } catch (err) {
      form.showError(errorMessage(err));
    }
  };

  const form = createTransferFunctionForm(DEFAULTS, compute);
  root.replaceChildren(
    el('section', { class: 'panel input-panel', 'aria-label': t('tf.system') }, el('h2', {}, t('tf.system')), form.element, poles),
    el(
      'section',
      { class: 'panel plots-panel', 'aria-label': t('tf.plots') },
      el('h2', {}, t('tf.stepPlot')),
      stepBox,
      el('h2', {}, t('tf.bodePlot')),
      magBox,
      phaseBox,
    ),
    el('section', { class: 'panel', 'aria-label': t('view.figures') }, el('h2', {}, t('view.figures')), figures.element),
  );
  const stepPlot = createTimePlot(stepBox, 'y(t)', t('tf.output'));
  const bodePlot = createBodePlot(magBox, phaseBox);
  compute(form.value());
}
