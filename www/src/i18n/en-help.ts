// The English messages of the keyboard help overlay (www/src/access/help.ts), kept out of the
// first screen's catalogue: the overlay's module imports this file when it first opens.
import { addEnglish } from '.';

export const enHelp = {
  'help.close': 'Close',
  'help.pageKeys': 'On the page (not while typing in a field)',
  'help.controlKeys': 'On the controls',
  'help.toView': 'go to the {view} view',
  'help.toParameters': 'go to the first control of the parameters',
  'help.toLanguage': 'go to the language menu',
  'help.tab': 'next / previous control',
  'help.arrows': 'move a slider by a small step; choose in a menu',
  'help.page': 'move a slider by a large step',
  'help.homeEnd': "a slider's smallest / largest value",
  'help.enter': 'press a button, tick a box, open a plot menu (⋯)',
  'help.escape': 'close this help or an open plot menu',
  'help.open': 'open this help',
  'help.plots': 'Each plot is described in words for screen readers (what it shows, its key figures and verdicts); its numbers are also in the Figures view and in the CSV of its menu.',
} satisfies Record<string, string>;

addEnglish(enHelp);
