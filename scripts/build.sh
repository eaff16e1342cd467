#!/usr/bin/env bash
# `npm run build`: the static site in www/dist/ (relative URLs only, copy it under any sub-path).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$ROOT"
bash scripts/build-wasm.sh
vite build --config www/vite.config.ts --logLevel warn
say "site written to www/dist/ ($(du -sh www/dist | cut -f1); wasm $(stat -c %s www/dist/assets/*.wasm | head -1) bytes)"
