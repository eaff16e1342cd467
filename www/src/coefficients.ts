// Text ⇄ polynomial coefficients for the transfer-function fields. Parsing only splits the text:
// anything that is not a number becomes NaN and is reported by the core, whose message names
// the field and index (one source of truth for validation).

/** Split "1, 2.5 1e-3" (commas and/or spaces) into numbers, highest power first. */
export function parseCoefficients(text: string): number[] {
  return text
    .split(/[\s,;]+/)
    .filter((token) => token !== '')
    .map((token) => Number(token.replace('−', '-')));
}

/** Typeset coefficients (highest power first) as a polynomial in s, e.g. "2s² + 3s + 1". */
export function polynomialText(coeffs: readonly number[]): string {
  const n = coeffs.length - 1;
  const terms: string[] = [];
  coeffs.forEach((c, i) => {
    if (c === 0) return;
    const power = n - i;
    const magnitude = Math.abs(c);
    const showMagnitude = magnitude !== 1 || power === 0;
    const variable = power === 0 ? '' : power === 1 ? 's' : `s${superscript(power)}`;
    const body = `${showMagnitude ? String(magnitude) : ''}${variable}`;
    const sign = c < 0 ? '−' : '+';
    terms.push(terms.length === 0 ? (c < 0 ? `−${body}` : body) : `${sign} ${body}`);
  });
  return terms.length === 0 ? '0' : terms.join(' ');
}

const SUPERSCRIPT_DIGITS = '⁰¹²³⁴⁵⁶⁷⁸⁹';

function superscript(n: number): string {
  return [...String(n)].map((d) => SUPERSCRIPT_DIGITS[Number(d)] ?? d).join('');
}
