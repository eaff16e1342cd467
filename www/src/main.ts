// Entry of index.html: mount the instrument into #app with the platform around it (URL state,
// autosave, project files, sharing, service worker), and the measured-data view below it.
import 'uplot/dist/uPlot.min.css';
import './styles.css';

// Issue 7 (dataui): the measured-data view (www/src/measured/), mounted below the panel until the
// lead wires it into the panel. It loads the core itself.
import { mountMeasuredView } from './measured/measuredView';
import { mountPanel } from './panel';
import { startPlatform } from './platform/app';

const root = document.getElementById('app');
if (!root) throw new Error('index.html has no #app element');
void startPlatform(root, mountPanel);
mountMeasuredView(document.body.appendChild(Object.assign(document.createElement('section'), { id: 'measured' })));
