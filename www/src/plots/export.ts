// Downloads of plots and tables: PNG from a canvas, CSV / Markdown / LaTeX as text Blobs.

/** Offer `blob` as a download named `name`. */
export function download(name: string, blob: Blob): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/** Download a canvas as PNG. */
export function downloadPng(name: string, canvas: HTMLCanvasElement): void {
  const a = document.createElement('a');
  a.href = canvas.toDataURL('image/png');
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
}

/** Quote a CSV field when it needs it. */
function csvField(value: string): string {
  return /[",\n]/.test(value) ? `"${value.replaceAll('"', '""')}"` : value;
}

/** CSV text of a header and rows (numbers written in full precision, empty for gaps). */
export function csv(header: readonly string[], rows: readonly (readonly (string | number | null | undefined)[])[]): string {
  const line = (cells: readonly (string | number | null | undefined)[]): string =>
    cells.map((c) => (c === null || c === undefined ? '' : csvField(String(c)))).join(',');
  return [line(header), ...rows.map(line)].join('\n') + '\n';
}

/** Download text with a MIME type. */
export function downloadText(name: string, text: string, type: string): void {
  download(name, new Blob([text], { type }));
}
