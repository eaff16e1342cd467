// Entry of index.html: mount the instrument into #app with the platform around it (URL state,
// autosave, project files, sharing, service worker), and the measured-data view below it.
import 'uplot/dist/uPlot.min.css';
import './styles.css';

import { mountPanel } from './panel';
import { startPlatform } from './platform/app';
import { afterFirstFigures } from './platform/firstFigures';

const root = document.getElementById('app');
if (!root) throw new Error('index.html has no #app element');
void startPlatform(root, mountPanel);
// Issue 7 (dataui): the measured-data view (www/src/measured/), mounted below the panel until the
// lead wires it into the panel. It needs the full core, so its code and the second module are
// fetched once the first figures are on screen and the page is idle.
const measured = document.body.appendChild(Object.assign(document.createElement('section'), { id: 'measured' }));
afterFirstFigures(() => void import('./measured/measuredView').then((view) => view.mountMeasuredView(measured)));
