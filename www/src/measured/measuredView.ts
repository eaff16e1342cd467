// The measured-data view (issue 7): import a CSV/TSV record (file picker, drag and drop, or a
// SYNTHETIC example) in a worker with a progress bar, map its columns, shift and trim it,
// compare it with the simulated drive, and identify the drive's parameters. A failed import or
// computation shows the core's message and leaves everything the user had in place.
import './measured.css';

import type { Characteristic, ColumnMapping, ImportedTable, LabCore, MeasuredFigures } from '../core';
import { errorMessage, loadLabCore } from '../core';
import { el } from '../dom';
import { t } from '../i18n';
import { formatNumber } from '../format';
import { createJobClient } from '../instrument/jobs';
import { createComparisonView } from './comparison';
import { EXAMPLES, fetchExample } from './examples';
import { createIdentifyPanel } from './identifyPanel';
import { createMappingForm } from './mappingForm';
import { defaultSetup, type SimulationSetup } from './setup';
import { createSetupForm } from './setupForm';
import { simulateForRecord } from './simulated';

const CHARACTERISTICS: readonly Characteristic[] = ['displacement', 'velocity', 'acceleration'];

/** Load the full core (measured data is not in the first screen's module), then mount the view
 *  into `root`; a failure to load is shown in `root`. */
export function mountMeasuredView(root: HTMLElement): void {
  loadLabCore().then(
    (core) => mountWithCore(root, core),
    (err: unknown) => {
      root.textContent = `The measured-data view could not load the WebAssembly core: ${errorMessage(err)}`;
    },
  );
}

/** Mount the view into `root`, computing with `core` (imports and fits run in a worker). */
export function mountWithCore(root: HTMLElement, core: LabCore): void {
  const worker = createJobClient(undefined, 'lab');
  const specs = core.lpmParameters();
  let table: ImportedTable | null = null;
  let setup: SimulationSetup = defaultSetup();

  const fileInput = el('input', { type: 'file', id: 'measured-file', accept: '.csv,.tsv,.txt,text/csv,text/tab-separated-values,text/plain', 'aria-label': t('measured.file') });
  const drop = el('div', { class: 'drop-zone', id: 'measured-drop' }, 'Drop a CSV/TSV file here, or choose one: ', fileInput);
  const exampleSelect = el(
    'select',
    { id: 'example-select', 'aria-label': 'example data set' },
    ...EXAMPLES.map((e, k) => el('option', { value: String(k) }, `${e.label} (${e.file})`)),
  );
  const exampleButton = el('button', { type: 'button', id: 'example-load' }, 'Load example');
  const importProgress = el('progress', { id: 'import-progress', max: 1, value: 0 });
  const importStatus = el('p', { class: 'status', id: 'import-status', 'aria-live': 'polite' });
  const importError = el('p', { class: 'field-error', id: 'import-error', role: 'alert' });
  const computeError = el('p', { class: 'field-error', id: 'compute-error', role: 'alert' });

  const compute = (): void => {
    if (!table) return;
    try {
      const mapping = mappingForm.mapping();
      const window = mappingForm.window();
      setup = setupForm.setup();
      const record = core.measurement(table, mapping, window);
      const sim = simulateForRecord(core, setup, record);
      const figures = (f: () => MeasuredFigures): MeasuredFigures | string => {
        try {
          return f();
        } catch (err) {
          return errorMessage(err);
        }
      };
      const measuredFigures = figures(() => core.measuredFigures(table as ImportedTable, mapping, window));
      const simulatedFigures = figures(() => core.simulatedFigures(sim.t, sim.displacement, sim.acceleration));
      comparison.update(record, sim, measuredFigures, simulatedFigures);
      computeError.textContent = '';
      identify.reset(CHARACTERISTICS.filter((c) => record[c] !== null), setup);
    } catch (err) {
      computeError.textContent = errorMessage(err);
    }
  };

  const mappingForm = createMappingForm(compute);
  const setupForm = createSetupForm(specs, compute);
  const comparison = createComparisonView(core);
  const identify = createIdentifyPanel(specs, {
    current: () => {
      if (!table) return 'import a record first';
      if (setup.model !== 'lpm') return 'identification fits the pneumatic motor (LPM) only';
      const record = core.measurement(table, mappingForm.mapping(), mappingForm.window());
      return { setup, characteristics: CHARACTERISTICS.filter((c) => record[c] !== null) };
    },
    run: (problem, onProgress) => {
      if (!table) return Promise.reject(new Error('import a record first'));
      return worker.run('fit', { table, mapping: mappingForm.mapping(), window: mappingForm.window(), problem }, onProgress);
    },
    cancel: () => worker.cancel(),
    apply: (values) => {
      setupForm.show({ ...setup, params: { ...setup.params, ...values } });
      compute();
    },
  });

  const load = async (file: Blob, name: string, overrides: Partial<ColumnMapping>, newSetup: SimulationSetup | null): Promise<void> => {
    importError.textContent = '';
    importStatus.textContent = `importing ${name}…`;
    importProgress.value = 0;
    try {
      const imported = await worker.run('import', { file, options: {} }, (p) => {
        importProgress.value = p.total > 0 ? p.bytes / p.total : 0;
        importStatus.textContent = `importing ${name}: ${formatNumber(p.bytes / 1e6, 'MB', 3)} of ${formatNumber(p.total / 1e6, 'MB', 3)}, ${p.rows} rows`;
      });
      importProgress.value = 1;
      table = imported.table;
      const rows = table.lines.length;
      const d = table.dialect;
      const delimiter = d.delimiter === '\t' ? 'tab' : `'${d.delimiter}'`;
      importStatus.textContent = `${name}: ${rows} rows × ${table.columns.length} columns, separator ${delimiter}${d.decimal_comma ? ', comma read as decimal mark' : ''}, ${d.header_rows} header row(s); imported in ${formatNumber(imported.ms, 'ms', 3)}`;
      importStatus.dataset['rows'] = String(rows);
      importStatus.dataset['ms'] = String(imported.ms);
      mappingForm.show(table, { ...core.guessMapping(table), ...overrides });
      if (newSetup) setupForm.show(newSetup);
      compute();
    } catch (err) {
      // The previous table, mapping and plots stay as they were.
      importError.textContent = `${name}: ${errorMessage(err)}`;
      importStatus.textContent = table ? 'the previous record is kept' : '';
      importProgress.value = 0;
    }
  };

  fileInput.addEventListener('change', () => {
    const file = fileInput.files?.[0];
    if (file) void load(file, file.name, {}, null);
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
    if (file) void load(file, file.name, {}, null);
  });
  exampleButton.addEventListener('click', () => {
    const example = EXAMPLES[Number(exampleSelect.value)];
    if (!example) return;
    fetchExample(example).then(
      (blob) => load(blob, example.file, example.mapping ?? {}, example.setup),
      (err: unknown) => {
        importError.textContent = errorMessage(err);
      },
    );
  });

  setupForm.show(setup);
  root.replaceChildren(
    el('h2', {}, 'Measured against simulated'),
    el(
      'div',
      { class: 'measured-import' },
      drop,
      el(
        'div',
        { class: 'examples' },
        el('span', { class: 'synthetic', title: 'simulated by servodyn with noise and a small unmodelled effect, not measured' }, 'SYNTHETIC'),
        ' examples: ',
        exampleSelect,
        exampleButton,
      ),
      importProgress,
      importStatus,
      importError,
    ),
    el(
      'div',
      { class: 'measured-grid' },
      el('section', { class: 'measured-box' }, el('h3', {}, 'Columns and time window'), mappingForm.element),
      el('section', { class: 'measured-box' }, el('h3', {}, 'Simulated drive'), setupForm.element),
    ),
    computeError,
    el('section', { class: 'measured-box' }, el('h3', {}, 'Comparison'), comparison.element),
    el('section', { class: 'measured-box' }, el('h3', {}, 'Identify'), identify.element),
  );
}


