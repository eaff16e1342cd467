// Entry of index.html: load the core, mount the page; a failure to load is shown, not hidden.
import 'uplot/dist/uPlot.min.css';
import './styles.css';

import { errorMessage, loadCore } from './core';
import { mountTransferFunctionPage } from './views/transferFunctionPage';

const root = document.getElementById('app');
if (!root) throw new Error('index.html has no #app element');

loadCore().then(
  (core) => mountTransferFunctionPage(root, core),
  (err: unknown) => {
    root.textContent = `The WebAssembly core could not be loaded: ${errorMessage(err)}`;
    throw err;
  },
);

// Issue 7 (dataui): the measured-data view (www/src/measured/), mounted below the page until the
// lead wires it into the panel. It loads the core itself.
import { mountMeasuredView } from './measured/measuredView';
mountMeasuredView(document.body.appendChild(Object.assign(document.createElement('section'), { id: 'measured' })));
