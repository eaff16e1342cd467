#!/usr/bin/env bash
# Stage: Playwright smoke test of the built site (www/dist) in the system Chromium, then the
# platform test (tests/e2e/platform.mjs).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
cd "$ROOT"
[[ -f www/dist/index.html ]] || die "www/dist is not built: run npm run build first"
status=0
node tests/e2e/smoke.mjs || status=1
node tests/e2e/platform.mjs || status=1 # URL, autosave, project files, offline, standalone, embedding
exit "$status"
