// Entry of index.html: mount the instrument into #app.
import 'uplot/dist/uPlot.min.css';
import './styles.css';

import { mountPanel } from './panel';

const root = document.getElementById('app');
if (!root) throw new Error('index.html has no #app element');
mountPanel(root);
