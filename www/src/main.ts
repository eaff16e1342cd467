// Entry of index.html: mount the instrument into #app with the platform around it (URL state,
// autosave, project files, sharing, service worker); the measured record is a drawer of the panel.
import 'uplot/dist/uPlot.min.css';
import './styles.css';

import { mountPanel } from './panel';
import { startPlatform } from './platform/app';

const root = document.getElementById('app');
if (!root) throw new Error('index.html has no #app element');
void startPlatform(root, mountPanel);
