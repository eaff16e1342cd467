// The requests the page's first frame sends for the default design (`defaultPanelState`): the
// frame, then the figure table the core deferred (frameLoop.ts, `askFigures`). Evaluated at build
// time (www/vite.config.ts, `warmUpRequests`) into the first script (boot.ts), which warms the
// core up with them before the page's scripts run; derived here so that they follow the
// defaults, the catalogue and the panel's request as those change.
import type { FrameRequest } from '../core';
import { defaultPanelState } from '../panelState';
import { catalogue } from '../state/catalogue';
import { FRAME_VIEWS, panelFrameRequest } from './panelRequest';

/** The default design's first frame request and its deferred figures' request. */
export function warmUpRequests(): FrameRequest[] {
  const s = defaultPanelState();
  const request = panelFrameRequest(catalogue, s, s, FRAME_VIEWS);
  return [request, { ...request, views: ['figures'], interactive: false }];
}
