// The frame request of the panel's state: what the instrument asks the core for in every
// animation frame (frameLoop.ts), what the benchmark page times (benchPanel.ts) and what the
// first script warms the core up with (boot.ts, through warmUp.ts at build time). Pure: no DOM.
import type { Catalogue, FigureCatalogue, FigureDefinitions, FrameRequest, FrameView, ResponseTimeDef } from '../core';
import type { DesignState, FigureChoice, PanelState } from '../panelState';
import { frameRequest } from './design';
import { profileOf } from './profiles';

/** The views a frame draws (the sweep view is the worker's families, not part of a frame). */
export const FRAME_VIEWS: FrameView[] = ['time', 'bode', 'nyquist', 'roots', 'figures'];

/** The core's definitions for a panel choice (only the fields the user chose; the rest default;
 *  the step amplitude is the frame's command's); a definition's other parameters are the
 *  catalogue's defaults. */
export function definitionsOf(figures: FigureCatalogue, choice: FigureChoice | undefined): Partial<FigureDefinitions> {
  if (!choice) return {};
  const info = figures.response_time.find((r) => r.kind === choice.responseTime);
  const params = Object.fromEntries((info?.params ?? []).map((p) => [p.key, p.default]));
  const response_time = { ...params, ...(choice.responseTime === 'settling' ? { band: choice.responseBand } : {}), kind: choice.responseTime } as ResponseTimeDef;
  return { response_time, settling_band: choice.settlingBand, critical_frequency: choice.criticalFrequency };
}

/** The interactive frame request of design `d` under the panel's state `s` (its units and figure
 *  definitions), for `views`; `horizon` (s): a measured record's span, when one is shown. */
export function panelFrameRequest(catalogue: Catalogue, s: PanelState, d: DesignState, views: FrameView[], horizon?: number | null): FrameRequest {
  return frameRequest(d, profileOf(catalogue, d.model), {
    units: s.units, views, definitions: definitionsOf(catalogue.figures, s.definitions), interactive: true, horizon,
  });
}
