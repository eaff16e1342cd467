// Entry of index.html: mount the panel with the platform around it (URL state, autosave,
// project files, sharing, service worker); a failure to load the core is shown, not hidden.
import 'uplot/dist/uPlot.min.css';
import './styles.css';

import { startPlatform } from './platform/app';
import { mountPanel } from './platform/mountPanel';

const root = document.getElementById('app');
if (!root) throw new Error('index.html has no #app element');

void startPlatform(root, mountPanel);
