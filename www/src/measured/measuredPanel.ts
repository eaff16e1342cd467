// The instrument's measured record (issue 7, folded into the instrument by issue 10): import a
// CSV/TSV record (file picker, drag and drop, or a SYNTHETIC example) into the background worker,
// which keeps its table; map its columns, shift and trim it; the record is overlaid on the
// instrument's own time plots, compared with the instrument's current design (error figures and
// dynamic figures from the core, after every pause of the design), and the identification fits
// parameters of that design (drive or block chain), which the instrument then takes. The page
// holds only the summary and the decimated overlay. A failed import or computation shows the
// core's message and leaves everything the user had in place.
// Its styles (measured.css) come with this module and are applied as a constructed sheet
// (lazyStyles.ts), which a host page's strict CSP allows.
import css from './measured.css?inline';

import type { Catalogue, DesignComparison, FrameRequest, TableSummary } from '../core';
import { errorMessage } from '../core';
import { el } from '../dom';
import { formatNumber } from '../format';
import { adoptStyles } from '../lazyStyles';
import { coreText, t } from '../i18n';
import '../i18n/en-measured';
import { plantParameters, setDesignValue } from '../instrument/design';
import type { RecordHook } from '../instrument/frameLoop';
import { Cancelled, createJobClient, NO_RECORD } from '../instrument/jobs';
import { profileOf } from '../instrument/profiles';
import type { PanelState } from '../panelState';
import { createComparisonView } from './comparison';
import { EXAMPLES, fetchExample, type Example } from './examples';
import { createIdentifyPanel } from './identifyPanel';
import { createMappingForm } from './mappingForm';

/** What the measured record needs from the instrument. */
export interface MeasuredHost {
  catalogue: Catalogue;
  /** The live state (edited in place by `applyDesign`'s callers). */
  state: () => PanelState;
  /** The frame request of the present design (what the comparison and the fit start from). */
  request: () => FrameRequest | null;
  /** After the state was edited: `structural` when the model changed (controls rebuilt). */
  applied: (structural: boolean) => void;
  /** The overlay or the comparison changed: redraw the plots. */
  redraw: () => void;
}

/** The kept record's summary, the file it came from (imported again if the worker restarts). */
interface Kept {
  summary: TableSummary;
  file: Blob;
  name: string;
}

/** Fill `root` (a section of the instrument) with the record's controls. */
export function mountMeasuredPanel(root: HTMLElement, host: MeasuredHost): RecordHook {
  adoptStyles(root, css);
  const worker = createJobClient(undefined, 'lab');
  let kept: Kept | null = null;
  let comparison: DesignComparison | null = null;

  const fileInput = el('input', { type: 'file', id: 'measured-file', accept: '.csv,.tsv,.txt,text/csv,text/tab-separated-values,text/plain', 'aria-label': t('measured.file') });
  const drop = el('div', { class: 'drop-zone', id: 'measured-drop' }, `${t('measured.drop')} `, fileInput);
  const exampleSelect = el('select', { id: 'example-select', 'aria-label': t('measured.example') },
    ...EXAMPLES.map((e, k) => el('option', { value: String(k) }, `${t(e.label)} (${e.file})`)));
  const exampleButton = el('button', { type: 'button', id: 'example-load' }, t('measured.loadExample'));
  const importProgress = el('progress', { id: 'import-progress', max: 1, value: 0 });
  const importStatus = el('p', { class: 'status', id: 'import-status', 'aria-live': 'polite' });
  const importError = el('p', { class: 'field-error', id: 'import-error', role: 'alert' });
  const computeError = el('p', { class: 'field-error', id: 'compute-error', role: 'alert' });
  const compared = createComparisonView();

  /** Import `file` into the worker; resolves with its summary (the previous record stays on failure). */
  const importFile = async (file: Blob, name: string): Promise<TableSummary> => {
    importStatus.textContent = t('measured.importing', { name });
    importProgress.value = 0;
    const imported = await worker.run('import', { file, options: {} }, (p) => {
      importProgress.value = p.total > 0 ? p.bytes / p.total : 0;
      importStatus.textContent = t('measured.importProgress', { name, done: formatNumber(p.bytes / 1e6, 'MB', 3), total: formatNumber(p.total / 1e6, 'MB', 3), rows: String(p.rows) });
    });
    importProgress.value = 1;
    const { summary } = imported;
    const d = summary.dialect;
    const delimiter = d.delimiter === '\t' ? t('measured.tab') : `'${d.delimiter}'`;
    importStatus.textContent = t('measured.imported', {
      name, rows: String(summary.rows), columns: String(summary.columns.length), separator: delimiter,
      comma: d.decimal_comma ? t('measured.decimalComma') : '', headers: String(d.header_rows), ms: formatNumber(imported.ms, 'ms', 3),
    });
    importStatus.dataset['rows'] = String(summary.rows);
    importStatus.dataset['ms'] = String(imported.ms);
    return summary;
  };

  /** Run a job on the kept record; a worker that lost it (cancelled, restarted) gets the file again. */
  const onRecord = async <T>(job: () => Promise<T>): Promise<T> => {
    try {
      return await job();
    } catch (err) {
      if (!kept || errorMessage(err) !== NO_RECORD) throw err;
      await importFile(kept.file, kept.name);
      return job();
    }
  };

  const compare = (): void => {
    const request = host.request();
    if (!kept || !request) return;
    const view = { mapping: mappingForm.mapping(), window: mappingForm.window() };
    onRecord(() => worker.run('compare', { ...view, request })).then(
      (c) => {
        comparison = c;
        computeError.textContent = '';
        compared.update(c);
        identify.offer(c.channels.map((ch) => ch.characteristic));
        host.redraw();
      },
      (err: unknown) => {
        // The last good comparison stays on screen.
        if (!(err instanceof Cancelled)) computeError.textContent = errorMessage(err);
      },
    );
  };

  const mappingForm = createMappingForm(compare);
  const identify = createIdentifyPanel({
    parameters: () => {
      const s = host.state();
      return plantParameters(s, profileOf(host.catalogue, s.model), host.catalogue);
    },
    problem: () => {
      const request = host.request();
      if (!kept) return 'import a record first';
      if (!request) return t('measured.noDesign');
      return { design: request.design, command: request.command, nonlinear: request.nonlinear ?? false };
    },
    run: (problem, onProgress) =>
      onRecord(() => worker.run('fit', { mapping: mappingForm.mapping(), window: mappingForm.window(), problem }, onProgress)),
    cancel: () => worker.cancel(),
    apply: (values) => {
      const s = host.state();
      values.forEach(({ key, value }) => setDesignValue(s, key, value));
      host.applied(false);
    },
  });

  const load = async (file: Blob, name: string, example: Example | null): Promise<void> => {
    importError.textContent = '';
    try {
      const summary = await importFile(file, name);
      kept = { summary, file, name };
      comparison = null;
      mappingForm.show(summary, { ...summary.mapping, ...(example?.mapping ?? {}) });
      if (example) useExample(example);
      compare();
    } catch (err) {
      importError.textContent = `${name}: ${errorMessage(err)}`;
      importStatus.textContent = kept ? t('measured.kept') : '';
      importProgress.value = 0;
    }
  };

  /** The instrument takes the example's set-up: its drive alone (no law, open), its command. */
  const useExample = (example: Example): void => {
    const s = host.state();
    const structural = s.model !== example.model;
    s.model = example.model;
    s.params = { ...example.params };
    s.controller = { ...s.controller, law: 'none' };
    s.loop = 'open';
    s.command = { ...s.command, ...example.command, t_end: 0 };
    importStatus.textContent += t('measured.nowShows', { model: coreText(`model.${example.model}`, profileOf(host.catalogue, example.model).label) });
    host.applied(structural);
  };

  fileInput.addEventListener('change', () => {
    const file = fileInput.files?.[0];
    if (file) void load(file, file.name, null);
    fileInput.value = '';
  });
  drop.addEventListener('dragover', (event) => {
    event.preventDefault();
    drop.classList.add('dragging');
  });
  drop.addEventListener('dragleave', () => drop.classList.remove('dragging'));
  drop.addEventListener('drop', (event) => {
    event.preventDefault();
    drop.classList.remove('dragging');
    const file = event.dataTransfer?.files[0];
    if (file) void load(file, file.name, null);
  });
  exampleButton.addEventListener('click', () => {
    const example = EXAMPLES[Number(exampleSelect.value)];
    if (!example) return;
    fetchExample(example).then(
      (blob) => load(blob, example.file, example),
      (err: unknown) => { importError.textContent = errorMessage(err); },
    );
  });

  root.replaceChildren(
    el('h2', {}, t('measured.record')),
    el('p', { class: 'hint' }, t('measured.hint')),
    el('div', { class: 'measured-import' }, drop,
      el('div', { class: 'examples' },
        el('span', { class: 'synthetic', title: t('measured.syntheticTitle') }, t('measured.synthetic')),
        ` ${t('measured.examples')} `, exampleSelect, exampleButton),
      importProgress, importStatus, importError),
    el('details', { class: 'measured-box' }, el('summary', {}, t('measured.columns')), mappingForm.element),
    computeError,
    el('section', { class: 'measured-box' }, el('h3', {}, t('measured.against')), compared.element),
    el('section', { class: 'measured-box' }, el('h3', {}, t('measured.identify')), identify.element),
  );

  return {
    overlay: () => {
      const o = comparison?.overlay;
      return o ? { t: o.t, z: o.displacement ?? undefined, v: o.velocity ?? undefined, a: o.acceleration ?? undefined } : null;
    },
    horizon: () => comparison?.t_end ?? null,
    designChanged: compare,
  };
}
