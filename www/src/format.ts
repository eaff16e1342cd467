// Number formatting for what people read: engineering-friendly significant digits, explicit
// symbols for values the core reports as absent (null) or infinite, the decimal separator of the
// language in force (a comma in Romanian), no digit grouping. Machine formats (CSV, links,
// project files) never go through here: they write numbers as JavaScript does (dot, no grouping).
import { decimalSeparator } from './i18n';

/** Format `value` with `digits` significant digits and an optional unit; null gives "—". */
export function formatNumber(value: number | null | undefined, unit = '', digits = 4): string {
  if (value === null || value === undefined) return '—';
  if (value === Infinity) return '∞';
  if (value === -Infinity) return '−∞';
  const abs = Math.abs(value);
  const text =
    abs !== 0 && (abs < 1e-3 || abs >= 1e6)
      ? value.toExponential(digits - 1)
      : Number(value.toPrecision(digits)).toString();
  const signed = localDecimal(text.replace('-', '−'));
  if (!unit) return signed;
  return unit === '°' ? `${signed}°` : `${signed} ${unit}`; // SI: a space before units, none before °
}

/** `text` (a number as JavaScript writes it) with the language's decimal separator. */
export function localDecimal(text: string): string {
  const separator = decimalSeparator();
  return separator === '.' ? text : text.replace('.', separator);
}

/** Format a complex number given as `[re, im]`. */
export function formatComplex([re, im]: readonly [number, number], digits = 4): string {
  if (im === 0) return formatNumber(re, '', digits);
  const sign = im < 0 ? '−' : '+';
  return `${formatNumber(re, '', digits)} ${sign} ${formatNumber(Math.abs(im), '', digits)}j`;
}
