// TEMPORARY bridge until the panel branch lands www/src/panel.ts: the existing first page
// (views/transferFunctionPage.ts) behind the `MountPanel` interface of panelState.ts, so the
// platform layer (URL, autosave, files, element, embed, standalone) runs and is tested end to
// end today. Only `tf.num` and `tf.den` are shown by that page; the rest of the state is kept as
// data. Delete this file and switch mountPanel.ts to `export { mountPanel } from '../panel'`.
import { errorMessage, loadCore } from '../core';
import { defaultPanelState } from '../panelState';
import type { MountPanel, PanelState } from '../panelState';
import { mountTransferFunctionPage } from '../views/transferFunctionPage';

const copy = (s: PanelState): PanelState => JSON.parse(JSON.stringify(s)) as PanelState;

/** Mount the first page into `root`; its numerator and denominator fields carry `tf`. */
export const mountPanel: MountPanel = (root, initial) => {
  let state: PanelState = { ...defaultPanelState(), ...(initial ? copy(initial as PanelState) : {}) };
  const listeners: ((s: PanelState) => void)[] = [];
  let applying = false;
  const field = (name: 'num' | 'den'): HTMLInputElement | null => root.querySelector(`#tf-${name}`);
  const show = (): void => {
    const num = field('num');
    const den = field('den');
    if (!num || !den) return; // not mounted yet: shown once the core has loaded
    applying = true;
    num.value = state.tf.num;
    den.value = state.tf.den;
    num.dispatchEvent(new Event('input', { bubbles: true }));
    applying = false;
  };
  root.addEventListener('input', () => {
    const num = field('num');
    const den = field('den');
    if (applying || !num || !den) return;
    state = { ...state, tf: { num: num.value, den: den.value } };
    listeners.forEach((cb) => cb(copy(state)));
  });
  loadCore().then(
    (core) => {
      mountTransferFunctionPage(root, core);
      // Without a given tf, the page's own example is the state (the smoke test checks it).
      if (initial?.tf) show();
      else state = { ...state, tf: { num: field('num')?.value ?? '', den: field('den')?.value ?? '' } };
    },
    (err: unknown) => {
      root.textContent = `The WebAssembly core could not be loaded: ${errorMessage(err)}`;
      throw err;
    },
  );
  return {
    getState: () => copy(state),
    setState: (s) => {
      state = copy(s);
      show();
    },
    onChange: (cb) => listeners.push(cb),
  };
};
