// The typed transfer function of the instrument (the "Transfer function" model): numerator,
// denominator (coefficients, highest power first) and dead time as the user types them (the
// state keeps the text), with the typeset G(s) and the core's message under the field it names.
import { parseCoefficients, polynomialText } from '../coefficients';
import { el } from '../dom';
import { t, type MessageKey } from '../i18n';
import type { TfText } from '../panelState';

/** Field names as the core spells them in its error messages. */
type Field = 'num' | 'den' | 'delay';

/** The form: emits every edit as the typed text; shows errors next to the right field. */
export interface TransferFunctionForm {
  readonly element: HTMLElement;
  /** Show the core's message next to the field it names (or under the form). */
  showError(message: string): void;
  clearError(): void;
}

const LABELS: Record<Field, { label: MessageKey; hint: MessageKey }> = {
  num: { label: 'tf.numerator', hint: 'tf.coefficientsHint' },
  den: { label: 'tf.denominator', hint: 'tf.coefficientsHint' },
  delay: { label: 'tf.delay', hint: 'tf.delayHint' },
};

/** Build the form; `onChange` runs after every edit. */
export function createTransferFunctionForm(initial: TfText, onChange: (tf: TfText) => void): TransferFunctionForm {
  const inputs = {} as Record<Field, HTMLInputElement>;
  const errors = {} as Record<Field, HTMLElement>;
  const fields = (Object.keys(LABELS) as Field[]).map((field) => {
    const id = `tf-${field}`;
    inputs[field] = el('input', {
      id,
      name: field,
      type: 'text',
      value: initial[field] ?? '',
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

  const value = (): TfText => ({
    num: inputs.num.value,
    den: inputs.den.value,
    ...(inputs.delay.value.trim() === '' ? {} : { delay: inputs.delay.value }),
  });

  const typeset = (): void => {
    const num = parseCoefficients(inputs.num.value);
    const den = parseCoefficients(inputs.den.value);
    const delay = Number(inputs.delay.value.trim() || '0');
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
  return { element, showError, clearError };
}
