// A tiny DOM builder. Text always goes in as text nodes (never parsed as HTML), so user input,
// URL fragments or file contents can be shown safely.

type Attrs = Record<string, string | number | boolean | undefined>;
type Child = Node | string | number;

/** Create an element with attributes (false/undefined are omitted) and children. */
export function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attrs: Attrs = {},
  ...children: Child[]
): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  for (const [name, value] of Object.entries(attrs)) {
    if (value === undefined || value === false) continue;
    node.setAttribute(name, value === true ? '' : String(value));
  }
  for (const child of children) {
    node.append(child instanceof Node ? child : document.createTextNode(String(child)));
  }
  return node;
}
