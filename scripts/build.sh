#!/usr/bin/env bash
# `npm run build`: the static site in www/dist/ (relative URLs only, copy it under any sub-path):
# the pages and the custom element (Vite), the single-file servodyn-standalone.html, and last
# the service worker sw.js, whose precache list covers every file written before it.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$ROOT"
bash scripts/build-wasm.sh
vite build --config www/vite.config.ts --logLevel warn
vite build --config www/vite.standalone.config.ts --logLevel warn
node scripts/build-standalone.mjs
node scripts/build-sw.mjs
say "site written to www/dist/ ($(du -sh www/dist | cut -f1); wasm $(stat -c %s www/dist/assets/*.wasm | head -1) bytes)"
