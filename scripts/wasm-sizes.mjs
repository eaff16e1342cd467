// Where a WebAssembly module's bytes go: every section's size, and the code section's function
// bodies summed by the crate (or crate::module) their name belongs to, largest first. Function
// names come from the module's `name` section, so profile a build that keeps it (the release
// build before wasm-opt, target/wasm32-unknown-unknown/release/servodyn.wasm; wasm-opt and
// wasm-bindgen strip it). Node built-ins only.
//
//   node scripts/wasm-sizes.mjs FILE.wasm [TOP] [--depth=2]
import { readFileSync } from 'node:fs';

const SECTIONS = ['custom', 'type', 'import', 'function', 'table', 'memory', 'global', 'export', 'start', 'element', 'code', 'data', 'data count'];

/** Read an unsigned LEB128 at `pos`; returns [value, next position]. */
function uleb(bytes, pos) {
  let value = 0;
  let shift = 0;
  for (;;) {
    const byte = bytes[pos++];
    value += (byte & 0x7f) * 2 ** shift;
    if (byte < 0x80) return [value, pos];
    shift += 7;
  }
}

/** The module's sections: `{ id, name, start, end }` (payload bounds). */
function sections(bytes) {
  if (bytes.readUInt32LE(0) !== 0x6d736100) throw new Error('not a WebAssembly module');
  const out = [];
  let pos = 8;
  while (pos < bytes.length) {
    const id = bytes[pos];
    const [size, start] = uleb(bytes, pos + 1);
    let name = SECTIONS[id] ?? `unknown ${id}`;
    if (id === 0) {
      const [length, at] = uleb(bytes, start);
      name = `custom "${bytes.subarray(at, at + length).toString('utf8')}"`;
    }
    out.push({ id, name, start, end: start + size, total: start + size - pos });
    pos = start + size;
  }
  return out;
}

/** Body sizes of the defined functions, in index order after the imported ones. */
function bodies(bytes, code) {
  const sizes = [];
  let [count, pos] = uleb(bytes, code.start);
  while (count-- > 0) {
    const [size, at] = uleb(bytes, pos);
    sizes.push(size + (at - pos));
    pos = at + size;
  }
  return sizes;
}

/** Number of imported functions (they come first in the function index space). */
function importedFunctions(bytes, section) {
  if (!section) return 0;
  let [count, pos] = uleb(bytes, section.start);
  let functions = 0;
  const skipName = (p) => {
    const [length, at] = uleb(bytes, p);
    return at + length;
  };
  while (count-- > 0) {
    pos = skipName(skipName(pos));
    const kind = bytes[pos++];
    if (kind === 0) {
      functions += 1;
      pos = uleb(bytes, pos)[1];
    } else if (kind === 1) {
      pos += 1; // reftype
      const flags = bytes[pos++];
      pos = uleb(bytes, pos)[1];
      if (flags & 1) pos = uleb(bytes, pos)[1];
    } else if (kind === 2) {
      const flags = bytes[pos++];
      pos = uleb(bytes, pos)[1];
      if (flags & 1) pos = uleb(bytes, pos)[1];
    } else if (kind === 3) {
      pos += 2; // valtype, mutability
    } else {
      pos = uleb(bytes, pos + 1)[1]; // tag: attribute, type index
    }
  }
  return functions;
}

/** Function names by index from the `name` section (subsection 1). */
function functionNames(bytes, section) {
  const names = new Map();
  if (!section) return names;
  let pos = uleb(bytes, section.start)[1];
  pos += bytes[section.start]; // skip the custom section's own name ("name")
  while (pos < section.end) {
    const id = bytes[pos];
    const [size, start] = uleb(bytes, pos + 1);
    if (id === 1) {
      let [count, p] = uleb(bytes, start);
      while (count-- > 0) {
        const [index, q] = uleb(bytes, p);
        const [length, r] = uleb(bytes, q);
        names.set(index, bytes.subarray(r, r + length).toString('utf8'));
        p = r + length;
      }
    }
    pos = start + size;
  }
  return names;
}

/** Length-prefixed identifiers read one after another from `pos` (`<len>[_]<ident>`…). */
function lengthPrefixed(text, pos = 0) {
  const out = [];
  for (;;) {
    const m = /^(\d+)(_?)/.exec(text.slice(pos));
    if (!m) return out;
    const start = pos + m[0].length;
    out.push(text.slice(start, start + Number(m[1])));
    pos = start + Number(m[1]);
  }
}

/** Identifiers of a mangled Rust symbol from its crate root outwards: legacy (`_ZN…E`, where
 *  `<T as Trait>` impls start with `$LT$` and name T's path) or v0 (`_R…`, where the crate is
 *  `C<disambiguator>_<len><name>` and the path follows it). */
function segments(name) {
  const legacy = /^_ZN(.*)E$/.exec(name);
  if (legacy) {
    const parts = lengthPrefixed(legacy[1]);
    const first = parts[0] ?? '';
    if (!first.startsWith('$LT$')) return parts;
    return first.slice(4).split(/\$u20\$|\$GT\$|\$LT\$|\$C\$/)[0].split('..');
  }
  if (name.startsWith('_R')) {
    const crate = /C(?:s[0-9A-Za-z]*_)?(?=\d)/.exec(name);
    if (crate) return lengthPrefixed(name, crate.index + crate[0].length);
  }
  return [name];
}

/** The owner of a function name: its first `depth` path segments (crate, module, …). */
export function owner(name, depth) {
  return segments(name).slice(0, depth).join('::') || '(unnamed)';
}

const file = process.argv[2];
if (!file) {
  console.error('usage: node scripts/wasm-sizes.mjs FILE.wasm [TOP] [--depth=N]');
  process.exit(2);
}
const top = Number(process.argv.find((a, i) => i > 2 && /^\d+$/.test(a)) ?? 25);
const depth = Number(/^--depth=(\d+)$/.exec(process.argv.find((a) => a.startsWith('--depth=')) ?? '')?.[1] ?? 1);
const bytes = readFileSync(file);
const all = sections(bytes);
const kb = (n) => `${(n / 1024).toFixed(1).padStart(8)} KiB`;
console.log(`${file}: ${kb(bytes.length)}`);
for (const s of all) console.log(`  section ${s.name.padEnd(28)} ${kb(s.total)}`);
const code = all.find((s) => s.id === 10);
const names = functionNames(bytes, all.find((s) => s.name === 'custom "name"'));
if (!code || names.size === 0) {
  console.log('  (no name section: function owners unknown)');
} else {
  const offset = importedFunctions(bytes, all.find((s) => s.id === 2));
  const byOwner = new Map();
  bodies(bytes, code).forEach((size, k) => {
    const key = owner(names.get(k + offset) ?? '(unnamed)', depth);
    const entry = byOwner.get(key) ?? { size: 0, count: 0 };
    entry.size += size;
    entry.count += 1;
    byOwner.set(key, entry);
  });
  console.log(`  code by owner (depth ${depth}), top ${top}:`);
  for (const [key, { size, count }] of [...byOwner].sort((a, b) => b[1].size - a[1].size).slice(0, top)) {
    console.log(`  ${kb(size)}  ${String(count).padStart(5)} fns  ${key}`);
  }
}
