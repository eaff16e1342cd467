// Number formatting for figures: engineering-friendly significant digits, explicit symbols for
// values the core reports as absent (null) or infinite.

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
  const signed = text.replace('-', '−');
  if (!unit) return signed;
  return unit === '°' ? `${signed}°` : `${signed} ${unit}`; // SI: a space before units, none before °
}

/** Format a complex number given as `[re, im]`. */
export function formatComplex([re, im]: readonly [number, number], digits = 4): string {
  if (im === 0) return formatNumber(re, '', digits);
  const sign = im < 0 ? '−' : '+';
  return `${formatNumber(re, '', digits)} ${sign} ${formatNumber(Math.abs(im), '', digits)}j`;
}
