// The instrument restricted as the exercise says: locked parameters and controls are shown
// disabled, hidden ones are not shown, tools the exercise does not allow are removed. Applied to
// the panel's controls whenever the panel rebuilds them. This is presentation only: the core
// refuses any design that leaves the exercise (Exercise.evaluate), so nothing here is trusted.
import type { Access, ExerciseSummary } from '../core';
import { formatNumber } from '../format';
import { t } from '../i18n';
import '../i18n/en-exercise';

/** The design key of a slider's range input id: `p-A` → `plant.A`, `c-K_P` →
 *  `controller.K_P`, `b1-T` → `plant.b1.T`. */
function designKey(id: string): string | null {
  const m = /^(p|c|b\d+)-(.+)$/.exec(id);
  if (!m) return null;
  const [, prefix, key] = m;
  if (prefix === 'p') return `plant.${key}`;
  if (prefix === 'c') return `controller.${key}`;
  return `plant.${prefix}.${key}`;
}

function lock(node: Element): void {
  node.querySelectorAll('input, select, button, textarea').forEach((c) => c.setAttribute('disabled', ''));
  node.classList.add('exercise-locked');
}

function hide(node: Element | null | undefined): void {
  if (!(node instanceof HTMLElement)) return;
  node.hidden = true;
  node.style.display = 'none'; // some of the panel's blocks set their own display
}

/** Apply a control's access to the field holding `selector`. */
function control(root: ParentNode, selector: string, access: Access): void {
  const input = root.querySelector(selector);
  const field = input?.closest('.inline-field, .field, label') ?? input;
  if (!input || !field) return;
  if (access === 'hidden') hide(field);
  else if (access === 'locked') input.setAttribute('disabled', '');
}

/** Restrict the panel's controls under `root` to what `exercise` allows. */
export function restrict(root: ParentNode, exercise: ExerciseSummary): void {
  const free = new Set(exercise.parameters.map((p) => p.key));
  const hidden = new Set(exercise.hidden);
  root.querySelectorAll<HTMLElement>('.slider').forEach((slider) => {
    const range = slider.querySelector('input[type="range"]');
    const key = range ? designKey(range.id) : null;
    if (!key) return;
    const lawSwitched = key.startsWith('controller.') && exercise.controls.law === 'free';
    if (hidden.has(key)) hide(slider);
    else if (!free.has(key) && !lawSwitched) lock(slider);
    const range_ = exercise.parameters.find((p) => p.key === key);
    if (range_ && !slider.querySelector('.exercise-range')) {
      const note = document.createElement('p');
      note.className = 'hint exercise-range';
      note.textContent = t('exercise.range', { lower: formatNumber(range_.lower), upper: formatNumber(range_.upper) });
      slider.append(note);
    }
  });
  // The drive is the exercise's: the model and the LHMPD's operating current are part of it.
  root.querySelector('#model')?.setAttribute('disabled', '');
  root.querySelector('#current')?.setAttribute('disabled', '');
  const law = root.querySelector<HTMLSelectElement>('#control-law');
  const laws: readonly string[] = exercise.controls.laws;
  if (law && exercise.controls.law === 'free' && laws.length > 0) {
    for (const option of law.options) option.hidden = !laws.includes(option.value);
  }
  control(root, '#control-law', exercise.controls.law);
  control(root, '#control-loop', exercise.controls.structure);
  control(root, '#control-placement', exercise.controls.placement);
  control(root, '#control-damper', exercise.controls.damper);
  if (!exercise.tools.includes('loss_flow')) root.querySelectorAll('.lossflow').forEach(hide);
  // Optimisation is a drawer of the panel (its tab and its section).
  if (!exercise.tools.includes('optimise')) [root.querySelector('#drawer-tab-optimise'), root.querySelector('[data-drawer="optimise"]')].forEach(hide);
  // The chain's structure (block kinds, paths, adding and removing) is the exercise's.
  root.querySelectorAll('section[data-section="chain"] select, section[data-section="chain"] button:not(.reset)')
    .forEach((c) => c.setAttribute('disabled', ''));
  root.querySelectorAll('.view-toggles, #views-menu').forEach(hide);
}
