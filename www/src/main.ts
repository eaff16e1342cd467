// Entry of index.html: mount the instrument into #app with the platform around it (URL state,
// autosave, project files, sharing, service worker), and the measured-data view in a drawer.
import 'uplot/dist/uPlot.min.css';
import './styles.css';

import { mountPanel } from './panel';
import { startPlatform } from './platform/app';
import { afterFirstFigures } from './platform/firstFigures';
import { t } from './i18n';

const root = document.getElementById('app');
if (!root) throw new Error('index.html has no #app element');
// The measured-data view (www/src/measured/) opens as a drawer beside the plots. It needs the
// full core, so its code and the second module are fetched once the first figures are on screen
// and the page is idle.
void startPlatform(root, mountPanel).then((panel) => {
  const measured = Object.assign(document.createElement('section'), { id: 'measured' });
  measured.append(t('measured.loading'));
  panel.addDrawer('measured', t('drawers.measured'), measured, true);
  afterFirstFigures(() => void import('./measured/measuredView').then((view) => view.mountMeasuredView(measured)));
});
