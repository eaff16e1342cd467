// Sweeps and influence: the swept parameters and their values (default: the study's), the
// family shown in the plots, and the influence-coefficient table C = R_PCD/R_PCF with row and
// column maxima highlighted, the plain-language reading, and CSV / Markdown / LaTeX export.
import type { InfluenceTable } from '../core';
import { el } from '../dom';
import { formatNumber } from '../format';
import { t as tr } from '../i18n';
import '../i18n/en-sweep';
import { csv, downloadText } from '../plots/export';
import type { SweepEntry } from '../panelState';
import type { Count } from './jobs';

/** The background jobs whose progress the view shows. */
export type ProgressOf = 'sweep' | 'influence' | 'locus';

/** The sweep controls and table. */
export interface SweepView {
  readonly element: HTMLElement;
  showTable(t: InfluenceTable): void;
  showError(message: string): void;
  setBusy(busy: boolean): void;
  /** A background job's progress, until not busy. */
  showProgress(what: ProgressOf, p: Count): void;
}

const cellText = (c: InfluenceTable['rows'][number]['overall'][number]): string =>
  c.c === null ? '—' : formatNumber(c.c, '', 3);

function markdown(t: InfluenceTable): string {
  const head = `| ${tr('sweep.parameter')} | ${t.symbols.join(' | ')} |\n|---|${t.symbols.map(() => '---:').join('|')}|\n`;
  const rows = t.rows.map((r, i) =>
    `| ${r.key} | ${r.overall.map((c, j) => {
      const text = cellText(c);
      return r.row_max === j || t.column_max[j] === i ? `**${text}**` : text;
    }).join(' | ')} |`).join('\n');
  return `${head}${rows}\n\n${t.reading.map((s) => `- ${s}`).join('\n')}\n`;
}

function latex(t: InfluenceTable): string {
  const esc = (s: string): string => s.replace(/_/g, '\\_').replace('ν', '$\\nu$').replace('ζ', '$\\zeta$').replace('ω', '$\\omega$');
  const rows = t.rows.map((r, i) =>
    `${esc(r.key)} & ${r.overall.map((c, j) => {
      const text = cellText(c).replace('−', '-').replace(',', '{,}');
      return r.row_max === j || t.column_max[j] === i ? `\\textbf{${text}}` : text;
    }).join(' & ')} \\\\`).join('\n');
  return `\\begin{tabular}{l${'r'.repeat(t.symbols.length)}}\n\\hline\n${tr('sweep.parameter')} & ${t.symbols.map(esc).join(' & ')} \\\\\n\\hline\n${rows}\n\\hline\n\\end{tabular}\n`;
}

/** Build the view for `entries` (edited in place); `changed()` after each edit. */
export function sweepView(entries: SweepEntry[], families: { on: boolean }, changed: () => void): SweepView {
  const status = el('p', { class: 'note', role: 'status' });
  const progress = el('progress', { id: 'sweep-progress', max: 1, value: 0, hidden: true, 'aria-label': tr('sweep.progressLabel') });
  const error = el('p', { class: 'field-error', role: 'alert' });
  const table = el('div', { class: 'influence', 'aria-live': 'polite' });
  const reading = el('ul', { class: 'reading' });
  let last: InfluenceTable | null = null;

  const rows = el('div', { class: 'sweep-entries' });
  const render = (): void => {
    rows.replaceChildren(...entries.map((e, i) => {
      const key = el('input', { type: 'text', value: e.key, 'aria-label': tr('sweep.key', { n: String(i + 1) }), class: 'key', size: 6 });
      const values = el('input', { type: 'text', value: e.values.join(', '), 'aria-label': tr('sweep.values', { key: e.key }), class: 'values' });
      const family = el('input', { type: 'radio', name: 'family', checked: i === 0, 'aria-label': tr('sweep.showFamily', { key: e.key }) });
      const remove = el('button', { type: 'button', class: 'small', 'aria-label': tr('sweep.remove', { key: e.key }) }, '✕');
      key.addEventListener('change', () => { e.key = key.value.trim(); changed(); });
      values.addEventListener('change', () => {
        e.values = values.value.split(/[\s,;]+/).filter((s) => s !== '').map((s) => Number(s.replace('−', '-')));
        changed();
      });
      family.addEventListener('change', () => {
        entries.splice(i, 1);
        entries.unshift(e);
        render();
        changed();
      });
      remove.addEventListener('click', () => { entries.splice(i, 1); render(); changed(); });
      return el('div', { class: 'sweep-entry' }, el('label', {}, family, ` ${tr('sweep.family')}`), key, values, remove);
    }));
  };
  render();
  const addButton = el('button', { type: 'button', class: 'small' }, tr('sweep.add'));
  addButton.addEventListener('click', () => { entries.push({ key: '', values: [] }); render(); });
  const toggle = el('input', { type: 'checkbox', id: 'sweep-on', checked: families.on });
  toggle.addEventListener('change', () => { families.on = toggle.checked; changed(); });

  const exportButton = (label: string, make: (t: InfluenceTable) => [string, string, string]): HTMLElement => {
    const b = el('button', { type: 'button', class: 'small' }, label);
    b.addEventListener('click', () => { if (last) downloadText(...make(last)); });
    return b;
  };
  const exports = el('div', { class: 'chart-tools' },
    exportButton('CSV', (t) => ['influence.csv', csv(['parameter', ...t.symbols], t.rows.map((r) => [r.key, ...r.overall.map((c) => c.c)])), 'text/csv']),
    exportButton('Markdown', (t) => ['influence.md', markdown(t), 'text/markdown']),
    exportButton('LaTeX', (t) => ['influence.tex', latex(t), 'application/x-tex']));

  return {
    element: el('div', { class: 'sweep-view' },
      el('div', { class: 'inline-field' }, toggle, el('label', { for: 'sweep-on' }, tr('sweep.overlay'))),
      rows, addButton,
      el('p', { class: 'hint' }, tr('sweep.keysHint')),
      error, progress, status, el('h3', {}, tr('sweep.influence')),
      el('p', { class: 'hint' }, tr('sweep.influenceHint')),
      exports, table, reading),
    showTable: (t) => {
      last = t;
      error.textContent = '';
      table.replaceChildren(el('table', { class: 'influence-table' },
        el('thead', {}, el('tr', {}, el('th', { scope: 'col' }, tr('sweep.parameter')), ...t.symbols.map((s) => el('th', { scope: 'col' }, s)))),
        el('tbody', {}, ...t.rows.map((r, i) => el('tr', {}, el('th', { scope: 'row' }, `${r.key} (${r.values.map((v) => formatNumber(v)).join(' → ')})`),
          ...r.overall.map((c, j) => el('td', {
            class: [r.row_max === j ? 'row-max' : '', t.column_max[j] === i ? 'col-max' : ''].join(' ').trim(),
            title: c.undefined_reason ?? `R_PCF ${formatNumber(c.r_pcf)}, R_PCD ${formatNumber(c.r_pcd)}`,
          }, cellText(c))))))));
      reading.replaceChildren(...t.reading.map((s) => el('li', {}, s)));
    },
    showError: (m) => { error.textContent = m; },
    setBusy: (busy) => {
      status.textContent = busy ? tr('sweep.busy') : '';
      progress.hidden = !busy;
      if (!busy) progress.value = 0;
    },
    showProgress: (what, { done, total }) => {
      progress.hidden = false;
      progress.max = total;
      progress.value = done;
      status.textContent = tr(`status.${what}`, { message: tr('sweep.progress', { done: String(done), total: String(total) }) });
    },
  };
}
