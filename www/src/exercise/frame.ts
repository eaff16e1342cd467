// Entry of exercise.html, the page for an exercise in an <iframe>:
// `exercise.html?exercise=exercises/root-locus-gain.json&parent=https://course.example`.
// The exercise's URL is relative to this page (or `#x1=…` carries the whole document, from
// the authoring view's "Copy link"); attempts and the solution are posted to the
// parent window, only at the origin `parent` names (report.ts). Progress is autosaved under the
// exercise's id in this page's storage.
import 'uplot/dist/uPlot.min.css';
import '../styles.css';
import '../platform/platform.css';
import './exercise.css';

import { el } from '../dom';
import { installShortcuts } from '../access/keys';
import { browserLanguage, LANGUAGES, setLanguage, t, translatePage } from '../i18n';
import '../i18n/en-exercise';
import { documentFromFragment } from './author';
import { frameReporter } from './report';
import { mountExercise } from './student';

const root = document.getElementById('app');
if (!root) throw new Error('exercise.html has no #app element');
const query = new URLSearchParams(location.search);
// `&lang=ro` chooses the language (a course page's own); else the browser's.
const lang = LANGUAGES.includes(query.get('lang') ?? '') ? (query.get('lang') ?? 'en') : browserLanguage();
await setLanguage(lang);
translatePage();
installShortcuts();
const exercise = query.get('exercise');
const inline = documentFromFragment(location.hash);
if (inline !== null) {
  // A link made by "Copy link" in the authoring view carries the whole document.
  const reporter = frameReporter(query.get('parent'));
  mountExercise(root, { text: inline }, reporter ? [reporter] : [], lang);
} else if (exercise === null) {
  root.replaceChildren(el('p', { class: 'field-error exercise-error', role: 'alert' },
    t('exercise.noFile')));
} else {
  const reporter = frameReporter(query.get('parent'));
  mountExercise(root, { url: new URL(exercise, location.href).href }, reporter ? [reporter] : [], lang);
}
