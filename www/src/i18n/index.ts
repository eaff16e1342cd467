// The languages of the UI. `en.ts` (with `en-exercise.ts`, `en-help.ts`, `en-measured.ts`, `en-optimise.ts`, `en-sweep.ts`) defines every message key with its English text; each file
// in `locales/` is one more language, named by its BCP 47 code (`ro.ts`), typed `Locale` so that
// a missing or misspelt key does not compile. Only the English catalogue is in the first
// screen's code; another language's file is fetched (a dynamic import) when a state asks for it.
// Labels that come from the core's catalogue (models, laws, blocks, parameters, figures) are
// translated by their core id in `Locale.core`; without an entry the core's English stays.
// The core's error messages stay English (docs/access.md).
import { en } from './en';
import type { enExercise } from './en-exercise';
import type { enHelp } from './en-help';
import type { enMeasured } from './en-measured';
import type { enOptimise } from './en-optimise';
import type { enSweep } from './en-sweep';

/** A message key of the UI: the first screen's (en.ts), and those of the exercises
 *  (en-exercise.ts), the help overlay (en-help.ts), the measured record (en-measured.ts) and the
 *  optimiser (en-optimise.ts) and the sweeps (en-sweep.ts), added to English when their
 *  modules load. */
export type MessageKey = keyof typeof en | keyof typeof enExercise | keyof typeof enHelp | keyof typeof enMeasured | keyof typeof enOptimise | keyof typeof enSweep;

/** One language's catalogue. */
export interface Locale {
  /** Every message of `en.ts`, translated; `{name}` placeholders as in English. */
  messages: Record<MessageKey, string>;
  /** The core's labels by id (`model.lpm`, `law.pid`, `param.A`, `param.A.description`, …). */
  core: Readonly<Record<string, string>>;
}

const loaders = import.meta.glob<{ default: Locale }>('./locales/*.ts');
const codeOf = (path: string): string => path.slice('./locales/'.length, -'.ts'.length);

/** The codes of every language the build has, English first. */
export const LANGUAGES: readonly string[] = ['en', ...Object.keys(loaders).map(codeOf).sort()];

/** English: the first screen's messages, and the exercises' once their modules have loaded. */
const english: Partial<Record<MessageKey, string>> = { ...en };
const ENGLISH: Locale = { messages: english as Record<MessageKey, string>, core: {} };

/** Add English messages kept outside the first screen (en-exercise.ts calls it on load). */
export function addEnglish(messages: Partial<Record<MessageKey, string>>): void {
  Object.assign(english, messages);
}
let code = 'en';
let active: Locale = ENGLISH;
const loaded = new Map<string, Locale>([['en', ENGLISH]]);

/** The language in force (a code of `LANGUAGES`). */
export function language(): string {
  return code;
}

/** Load (once) and switch to `lang`; an unknown code switches to English. */
export async function setLanguage(lang: string): Promise<void> {
  const path = `./locales/${lang}.ts`;
  let locale = loaded.get(lang);
  if (!locale && loaders[path]) {
    locale = (await loaders[path]()).default;
    loaded.set(lang, locale);
  }
  code = locale ? lang : 'en';
  active = locale ?? ENGLISH;
}

/** The first of the browser's preferred languages that the build has (by primary subtag), else English. */
export function browserLanguage(): string {
  const wanted = typeof navigator === 'undefined' ? [] : [...(navigator.languages ?? []), navigator.language];
  for (const tag of wanted) {
    const primary = tag?.toLowerCase().split('-')[0];
    if (primary && LANGUAGES.includes(primary)) return primary;
  }
  return 'en';
}

/** The message `key` in the language in force, with `{name}` placeholders filled from `params`. */
export function t(key: MessageKey, params: Readonly<Record<string, string>> = {}): string {
  // A language's file has every key (tsc checks it); English has a module's once it has loaded.
  const text = active.messages[key] ?? english[key] ?? key;
  return text.replace(/\{(\w+)\}/g, (whole, name: string) => params[name] ?? whole);
}

/** A label of the core's catalogue by its id (`model.lpm`, `param.A`), or `fallback` (the core's English). */
export function coreText(id: string, fallback: string): string {
  return active.core[id] ?? fallback;
}

/** Numbers inside a sentence of the core (`±5 %`, `step of 50`, `1.4`), as JavaScript writes them. */
const CORE_NUMBER = /-?\d+(?:\.\d+)?(?:e[+-]?\d+)?/g;

/**
 * A sentence the core wrote with numbers in it (a figure's definition, a reason): translated by
 * its pattern, the English text with each number replaced by `{}` (the core's own format
 * string), its numbers put back in order with the language's decimal separator; without an
 * entry the core's English stays.
 */
export function coreSentence(text: string): string {
  const numbers = text.match(CORE_NUMBER) ?? [];
  const pattern = active.core[`sentence.${text.replace(CORE_NUMBER, '{}')}`];
  if (pattern === undefined) return text;
  let i = 0;
  const separator = decimalSeparator();
  return pattern.replace(/\{\}/g, () => (numbers[i++] ?? '').replace('.', separator));
}

/** A parameter's name and description from the core, translated: by `owner.key` (`model.lpm.A`,
 *  `law.pid.K_P`, `block.pt2.T`: keys repeat with other meanings across owners), else `param.key`. */
export function coreParam(owner: string, spec: { key: string; name: string; description: string }): { name: string; description: string } {
  const id = (suffix: string): string | undefined => active.core[`${owner}.${spec.key}${suffix}`] ?? active.core[`param.${spec.key}${suffix}`];
  return { name: id('') ?? spec.name, description: id('.description') ?? spec.description };
}

/** A language's own name for itself (`română`), capitalised, for the language switch. */
export function languageName(lang: string): string {
  let name = lang;
  try {
    name = new Intl.DisplayNames([lang], { type: 'language' }).of(lang) ?? lang;
  } catch {
    // an engine without DisplayNames: the code itself
  }
  return name.charAt(0).toLocaleUpperCase(lang) + name.slice(1);
}

const separators = new Map<string, string>();

/** The decimal separator of the language in force (`,` in Romanian). */
export function decimalSeparator(): string {
  let separator = separators.get(code);
  if (separator === undefined) {
    separator = new Intl.NumberFormat(code).formatToParts(1.5).find((p) => p.type === 'decimal')?.value ?? '.';
    separators.set(code, separator);
  }
  return separator;
}

/** Fill every `[data-i18n]` element under `root` with its message (static text of the pages). */
export function translatePage(root: ParentNode = document): void {
  for (const node of root.querySelectorAll<HTMLElement>('[data-i18n]')) {
    const key = node.dataset['i18n'] as MessageKey;
    if (key in english) node.textContent = t(key);
  }
  if (root === document) document.documentElement.lang = code;
}
