// Messages about the instrument itself (a link or file that could not be read, a new version,
// a copied link): a small live region above the panel. Text only, never HTML.
import { el } from '../dom';
import { t } from '../i18n';

/** An optional button next to a message. */
export interface NoticeAction {
  label: string;
  run: () => void;
}

/** The message area; `show` replaces any message of the same `topic`. */
export interface Notices {
  readonly element: HTMLElement;
  show(topic: string, text: string, kind: 'error' | 'info', action?: NoticeAction): void;
  clear(topic: string): void;
}

/** Build an empty message area. */
export function createNotices(): Notices {
  const element = el('div', { class: 'servodyn-notices', 'aria-live': 'polite' });
  const clear = (topic: string): void => {
    element.querySelector(`[data-topic="${CSS.escape(topic)}"]`)?.remove();
  };
  return {
    element,
    clear,
    show: (topic, text, kind, action) => {
      clear(topic);
      const close = el('button', { type: 'button', class: 'notice-close', 'aria-label': t('notice.dismiss') }, '×');
      const message = el(
        'div',
        { class: `notice notice-${kind}`, role: kind === 'error' ? 'alert' : 'status', 'data-topic': topic },
        el('span', { class: 'notice-text' }, text),
      );
      if (action) {
        const button = el('button', { type: 'button', class: 'notice-action' }, action.label);
        button.addEventListener('click', action.run);
        message.append(button);
      }
      close.addEventListener('click', () => message.remove());
      message.append(close);
      element.append(message);
    },
  };
}
