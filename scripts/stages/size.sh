#!/usr/bin/env bash
# Stage: the size budgets on the built site (www/dist): the first screen of index.html and of
# embed.html gzip ≤ 300 kB, one WebAssembly module on it, servodyn-standalone.html ≤ 1.5 MB with
# the core inlined once (scripts/size-check.mjs; sizes are deterministic).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
cd "$ROOT"
[[ -f www/dist/index.html ]] || die "www/dist is not built: run npm run build first"
node scripts/size-check.mjs
