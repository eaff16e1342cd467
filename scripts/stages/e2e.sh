#!/usr/bin/env bash
# Stage: Playwright smoke test of the built site (www/dist) in the system Chromium.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
cd "$ROOT"
[[ -f www/dist/index.html ]] || die "www/dist is not built: run npm run build first"
node tests/e2e/smoke.mjs
node tests/e2e/panel.mjs
node tests/e2e/measured.mjs
