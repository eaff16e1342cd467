// The transfer-function entry: numerator, denominator (coefficients, highest power first) and
// dead time, with the typeset G(s) and an error line under each field.
import { parseCoefficients, polynomialText } from '../coefficients';
import type { System, TfSpec } from '../core';
import { el } from '../dom';
import { t, type MessageKey } from '../i18n';

/** Field names as the core spells them in its error messages. */
type Field = 'num' | 'den' | 'delay';

/** The form: emits every edit as a system description; shows errors next to the right field. */
export interface TransferFunctionForm {
  readonly element: HTMLElement;
  /** The description currently typed. */
  value(): { tf: Required<TfSpec> };
  /** Show the core's message next to the field it names (or under the form). */
  showError(message: string): void;
  clearError(): void;
}

/** Starting values of the fields. */
export interface FormDefaults {
  num: string;
  den: string;
  delay: string;
}

const LABELS: Record<Field, { label: MessageKey; hint: MessageKey }> = {
  num: { label: 'tf.numerator', hint: 'tf.coefficientsHint' },
  den: { label: 'tf.denominator', hint: 'tf.coefficientsHint' },
  delay: { label: 'tf.delay', hint: 'tf.delayHint' },
};

/** Build the form; `onChange` runs after every edit. */
export function createTransferFunctionForm(
  defaults: FormDefaults,
  onChange: (system: System) => void,
): TransferFunctionForm {
  const inputs = {} as Record<Field, HTMLInputElement>;
  const errors = {} as Record<Field, HTMLElement>;
  const fields = (Object.keys(LABELS) as Field[]).map((field) => {
    const id = `tf-${field}`;
    inputs[field] = el('input', {
      id,
      name: field,
      type: 'text',
      value: defaults[field],
      spellcheck: 'false',
      autocomplete: 'off',
      'aria-describedby': `${id}-hint ${id}-error`,
    });
    errors[field] = el('p', { class: 'field-error', id: `${id}-error`, role: 'alert' });
    return el(
      'div',
      { class: 'field' },
      el('label', { for: id }, t(LABELS[field].label)),
      inputs[field],
      el('p', { class: 'hint', id: `${id}-hint` }, t(LABELS[field].hint)),
      errors[field],
    );
  });
  const formula = el('output', { class: 'formula', 'aria-live': 'polite' });
  const general = el('p', { class: 'field-error', role: 'alert' });
  const element = el('form', { class: 'tf-form', 'aria-label': t('tf.form') }, ...fields, formula, general);

  const value = (): { tf: Required<TfSpec> } => ({
    tf: {
      num: parseCoefficients(inputs.num.value),
      den: parseCoefficients(inputs.den.value),
      delay: Number(inputs.delay.value.trim() === '' ? '0' : inputs.delay.value),
    },
  });

  const typeset = (): void => {
    const { num, den, delay } = value().tf;
    const dead = delay > 0 ? ` · e^(−${delay}s)` : '';
    formula.replaceChildren(
      'G(s) = ',
      el(
        'span',
        { class: 'fraction' },
        el('span', { class: 'numerator' }, polynomialText(num)),
        el('span', { class: 'denominator' }, polynomialText(den)),
      ),
      dead,
    );
  };

  const clearError = (): void => {
    for (const field of Object.keys(errors) as Field[]) {
      errors[field].textContent = '';
      inputs[field].removeAttribute('aria-invalid');
    }
    general.textContent = '';
  };

  const showError = (message: string): void => {
    clearError();
    // The core names the field by its path: `num[1] …`, or `invalid description: tf.num[1]: …`.
    const field = /(?:^|[\s.])(num|den|delay)\b/.exec(message)?.[1] as Field | undefined;
    if (field) {
      errors[field].textContent = message;
      inputs[field].setAttribute('aria-invalid', 'true');
    } else {
      general.textContent = message;
    }
  };

  element.addEventListener('submit', (event) => event.preventDefault());
  element.addEventListener('input', () => {
    typeset();
    onChange(value());
  });
  typeset();
  return { element, value, showError, clearError };
}
