// Shared by www/vite.config.ts and www/vite.standalone.config.ts: the wasm-bindgen glues
// (www/pkg/servodyn.js and www/pkg-lab/servodyn.js) without their default module URL. The UI
// always starts a glue from a module it compiled (src/core.ts), so the default is dead code,
// and left in it would make a worker's bundle name (and a bundler emit or inline) the full
// module as if the first screen used it.
import type { Plugin } from 'vite';

/** The glue's default location of its module (wasm-bindgen 0.2.130, pinned in crate/Cargo.toml). */
const GLUE_DEFAULT = "new URL('servodyn_bg.wasm', import.meta.url)";

/** Replace the glues' default module URL with an error (it is never reached). */
export function glueWithoutDefaultUrl(): Plugin {
  return {
    name: 'servodyn-glue-without-default-url',
    enforce: 'pre',
    transform(code, id) {
      if (!/\/pkg(-lab)?\/servodyn\.js$/.test(id)) return null;
      if (!code.includes(GLUE_DEFAULT)) throw new Error(`${id}: the wasm-bindgen glue no longer contains ${GLUE_DEFAULT}`);
      return code.replace(GLUE_DEFAULT, "(() => { throw new Error('servodyn: the core starts from its compiled module'); })()");
    },
  };
}
