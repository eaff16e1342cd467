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
