#!/usr/bin/env bash
# Stage: the sizes of the built site (www/dist) against issue 13's budgets — the first screen of
# index.html and of embed.html gzip ≤ 300 kB, one WebAssembly module on it, servodyn-standalone.html
# ≤ 1.5 MB with the core inlined once. Every run prints the distance to each budget (`OVER …`);
# it fails above the ceilings in scripts/size-check.mjs (the first screen's at today's size,
# until its budget holds again; the standalone file's are the budgets) and when the first screen loads more than one module. Sizes are deterministic.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
cd "$ROOT"
[[ -f www/dist/index.html ]] || die "www/dist is not built: run npm run build first"
node scripts/size-check.mjs
