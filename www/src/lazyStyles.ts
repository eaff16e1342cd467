// Style sheets of code fetched after the first screen (the measured record's drawer, the help
// overlay): the module imports its CSS as text (`?inline`) and applies it here as a constructed
// style sheet. A lazily loaded chunk's own CSS file would be a `<link>` that Vite adds to the
// document when the chunk loads, which a host page's strict CSP blocks (and which would miss the
// custom element's shadow root); a constructed sheet is allowed wherever the script runs, and
// its bytes stay out of the first screen (README, "Weight and load time").

const applied = new Set<string>();

/** Apply `css` to the page `near` is shown in (once per text). Inside a shadow root nothing is
 *  done: the custom element (platform/element.ts) adopts every style sheet of the UI itself. */
export function adoptStyles(near: Node, css: string): void {
  if (near.getRootNode() instanceof ShadowRoot || applied.has(css)) return;
  applied.add(css);
  const sheet = new CSSStyleSheet();
  sheet.replaceSync(css);
  document.adoptedStyleSheets = [...document.adoptedStyleSheets, sheet];
}
